//! Two lanes over mirrored limbs.
//!
//! A humanoid's left and right legs (and arms), and a quadruped's left and right legs, compute
//! the same expressions with the other side's sines, velocities and constants. This pass pairs
//! such statements of a written body into statements over two-lane values (`F64x2`, of
//! `kernel_lanes.rs`): SSE2 and FMA on x86-64, NEON on aarch64, a pair of numbers elsewhere.
//!
//! Two statements pair when their expression trees have one shape up to signs (negations, `+`
//! against `-`) and read the same operands up to the lanes (the other limb's inputs and sines,
//! values paired already), constants free. A sign that differs goes into a constant's lane, or
//! flips one lane (a xor of its sign bit). Each lane then computes exactly its own statement's
//! operations: the results are the scalar body's, bit for bit, but for the sign of an exact
//! zero. Statements of neither limb pair when they differ in constants only (the limbs'
//! attachments). What stays scalar: sums whose terms were ordered otherwise on the two sides,
//! calls other than `fma`, and whatever mixes the limbs (the base, a torso).
//!
//! The pairs are found on the body's written expressions (`expr.rs`), after scheduling: the
//! statements as they will run, each the tree the writer built, with what it reads; nothing
//! is read back from printed text.

use std::cmp::Reverse;
use std::collections::{BTreeSet, BinaryHeap, HashMap, HashSet};

use proc_macro2::TokenStream;
use quote::quote;

use super::blocks::Stmt;
use super::expr::{Binding, Expr, Leaf, Name};
use crate::sym::Var;

/// Which inputs and atoms of one limb stand for which of its mirror's: a substitution on the
/// graph's variables.
pub(super) struct Mirror {
    /// The right lane's variable (`Qd(18)`, `Sin(18)`) to the left lane's.
    right_to_left: HashMap<Var, Var>,
    /// The left lane's variables.
    left: HashSet<Var>,
}

impl Mirror {
    /// The lanes of paired graph coordinates `(left, right)` ([`crate::lagrange::Model::mirrored_coordinates`]),
    /// or None when there are none.
    pub fn new(pairs: &[(u8, u8)]) -> Option<Mirror> {
        if pairs.is_empty() {
            return None;
        }
        let mut right_to_left = HashMap::new();
        for &(l, r) in pairs {
            let of = |j: u8| [Var::Qd(j), Var::Qdd(j), Var::Tau(j), Var::Q(j), Var::Sin(j), Var::Cos(j)];
            for (a, b) in of(l).into_iter().zip(of(r)) {
                right_to_left.insert(b, a);
            }
        }
        let left = right_to_left.values().copied().collect();
        Some(Mirror { right_to_left, left })
    }
}

/// The tree without signs, as text: negations dropped, `-` as `+`, constants as `C`, each
/// other leaf's key through `name`; parentheses are not part of the tree.
fn shape(t: &Expr, name: &impl Fn(&Leaf) -> String, out: &mut String) {
    match t {
        Expr::Leaf(Leaf::Const(..)) => out.push('C'),
        Expr::Leaf(l) => out.push_str(&name(l)),
        Expr::Neg(e) | Expr::Paren(e) => shape(e, name, out),
        Expr::Bin(op, a, b) => {
            out.push('(');
            shape(a, name, out);
            out.push(if *op == '-' { '+' } else { *op });
            shape(b, name, out);
            out.push(')');
        }
        Expr::Call(f, args) => {
            out.push_str(f);
            out.push('(');
            for a in args {
                shape(a, name, out);
                out.push(',');
            }
            out.push(')');
        }
        Expr::Method(x, m) => {
            out.push('.');
            out.push_str(m);
            out.push('(');
            shape(x, name, out);
            out.push_str(",)");
        }
    }
}

fn key(l: &Leaf) -> String {
    match l {
        Leaf::Temp(s) => format!("t{}", s + 1),
        Leaf::Const(k, _) => k.clone(),
        Leaf::Input(v, _) => format!("{v:?}"),
        Leaf::Other(ts) => ts.to_string(),
    }
}

/// The tree without its outer parentheses.
fn inner(t: &Expr) -> &Expr {
    match t {
        Expr::Paren(x) => inner(x),
        other => other,
    }
}

/// Lane signs: lane i of the code is `signs[i]` times lane i's value.
type Signs = [i8; 2];

/// `code` with the lanes whose sign is negative negated.
fn flip(code: TokenStream, s: Signs) -> TokenStream {
    match s {
        [1, 1] => code,
        [-1, -1] => quote!((-#code)),
        [a, b] => {
            let (a, b) = (a < 0, b < 0);
            quote!(#code.flip(#a, #b))
        }
    }
}

/// A constant leaf, or the negation of one: its tokens, with the sign.
fn constant(t: &Expr) -> Option<TokenStream> {
    match inner(t) {
        Expr::Leaf(Leaf::Const(_, ts)) => Some(ts.clone()),
        Expr::Neg(e) => match inner(e) {
            Expr::Leaf(Leaf::Const(_, ts)) => Some(quote!(-#ts)),
            _ => None,
        },
        _ => None,
    }
}

/// Two-lane code for the left lane's tree `a` and the right one's `b`: (code, signs). None
/// where the two differ otherwise than in signs, constants and lanes. `pair` holds the left
/// temporaries paired so far, with their right partners.
fn lanes(a: &Expr, b: &Expr, pair: &HashMap<usize, usize>, reads: &mut BTreeSet<Name>) -> Option<(TokenStream, Signs)> {
    let (a, b) = (inner(a), inner(b));
    if let (Some(x), Some(y)) = (constant(a), constant(b)) {
        // A constant takes its sign into its lane.
        let code = if x.to_string() == y.to_string() { quote!(F64x2::splat(#x)) } else { quote!(F64x2::new(#x, #y)) };
        return Some((code, [1, 1]));
    }
    if matches!(a, Expr::Neg(_)) || matches!(b, Expr::Neg(_)) {
        let strip = |t: &Expr| -> (Expr, i8) {
            match t {
                Expr::Neg(e) => ((**e).clone(), -1),
                other => (other.clone(), 1),
            }
        };
        let ((ia, sa), (ib, sb)) = (strip(a), strip(b));
        let (code, [u, v]) = lanes(&ia, &ib, pair, reads)?;
        return Some((code, [u * sa, v * sb]));
    }
    match (a, b) {
        (Expr::Leaf(x), Expr::Leaf(y)) => {
            let scalar = |l: &Leaf| quote!(#l);
            match (x, y) {
                (Leaf::Temp(s), Leaf::Temp(r)) if pair.get(s) == Some(r) => {
                    reads.insert(Name::Lanes(*s));
                    let p = Name::Lanes(*s).ident();
                    Some((quote!(#p), [1, 1]))
                }
                (Leaf::Temp(s), _) if pair.contains_key(s) => None,
                (Leaf::Temp(s), Leaf::Temp(r)) if s == r => {
                    reads.insert(Name::Scalar(*s));
                    let t = scalar(x);
                    Some((quote!(F64x2::splat(#t)), [1, 1]))
                }
                (Leaf::Temp(_), _) | (_, Leaf::Temp(_)) => None,
                _ if key(x) == key(y) => {
                    let t = scalar(x);
                    Some((quote!(F64x2::splat(#t)), [1, 1]))
                }
                _ => {
                    let (l, r) = (scalar(x), scalar(y));
                    Some((quote!(F64x2::new(#l, #r)), [1, 1]))
                }
            }
        }
        (Expr::Bin(oa, la, ra), Expr::Bin(ob, lb, rb)) => {
            let products = |o: char| o == '*' || o == '/';
            if products(*oa) != products(*ob) || (products(*oa) && oa != ob) {
                return None;
            }
            let (lc, ls) = lanes(la, lb, pair, reads)?;
            let (rc, rs) = lanes(ra, rb, pair, reads)?;
            if products(*oa) {
                let op = if *oa == '*' { quote!(*) } else { quote!(/) };
                return Some((quote!((#lc #op #rc)), [ls[0] * rs[0], ls[1] * rs[1]]));
            }
            // Lane i is ls_i L + o_i rs_i R = ls_i (L + t_i R).
            let o = [if *oa == '+' { 1 } else { -1 }, if *ob == '+' { 1 } else { -1 }];
            let t = [o[0] * rs[0] * ls[0], o[1] * rs[1] * ls[1]];
            let code = match t {
                [1, 1] => quote!((#lc + #rc)),
                [-1, -1] => quote!((#lc - #rc)),
                _ => {
                    let r = flip(rc, t);
                    quote!((#lc + #r))
                }
            };
            Some((code, ls))
        }
        (Expr::Call(fa, xa), Expr::Call(fb, xb)) if *fa == "fma" && *fb == "fma" && xa.len() == 3 && xb.len() == 3 => {
            let (ac, sa) = lanes(&xa[0], &xb[0], pair, reads)?;
            let (bc, sb) = lanes(&xa[1], &xb[1], pair, reads)?;
            let (cc, sc) = lanes(&xa[2], &xb[2], pair, reads)?;
            let p = [sa[0] * sb[0], sa[1] * sb[1]];
            let c = flip(cc, [sc[0] * p[0], sc[1] * p[1]]);
            Some((quote!(#ac.fma(#bc, #c)), p))
        }
        _ => None,
    }
}

/// The body's bindings as statements, with mirrored ones paired into two-lane statements, and
/// the number of bindings paired. Each pair is written where the later of its two was, once
/// what it reads is bound; a scalar of a pair is taken out of its lanes only where something
/// reads it as a scalar, the `results` read after the statements among them.
pub(super) fn pair(bindings: Vec<Binding>, mirror: &Mirror, results: &BTreeSet<Name>) -> (Vec<Stmt>, usize) {
    let n = bindings.len();
    // A statement that reads an input of two indices is neither limb's, and is not paired.
    let trees: Vec<Option<&Expr>> = bindings.iter().map(|b| b.expr.pairable().then_some(&b.expr)).collect();
    let leaf_lists: Vec<Vec<&Leaf>> = trees
        .iter()
        .map(|t| {
            let mut out = Vec::new();
            if let Some(t) = t {
                t.leaves(&mut out);
            }
            out
        })
        .collect();
    // What each pair's two-lane code reads.
    let mut pair_reads: HashMap<usize, BTreeSet<Name>> = HashMap::new();
    let mut pair: HashMap<usize, usize> = HashMap::new();
    let mut partner: HashMap<usize, usize> = HashMap::new();
    let mut code: HashMap<usize, TokenStream> = HashMap::new();
    // Which statements read the left limb (or the right), directly or through others.
    let sides = |pair: &HashMap<usize, usize>, partner: &HashMap<usize, usize>| -> (Vec<bool>, Vec<bool>) {
        let (mut left, mut right) = (vec![false; n], vec![false; n]);
        for s in pair.keys() {
            left[*s] = true;
        }
        for s in partner.keys() {
            right[*s] = true;
        }
        for t in 0..n {
            for l in &leaf_lists[t] {
                match l {
                    Leaf::Temp(s) => {
                        left[t] |= left[*s];
                        right[t] |= right[*s];
                    }
                    Leaf::Input(v, _) => {
                        left[t] |= mirror.left.contains(v);
                        right[t] |= mirror.right_to_left.contains_key(v);
                    }
                    Leaf::Const(..) | Leaf::Other(_) => {}
                }
            }
        }
        (left, right)
    };
    let accept = |a: usize,
                  b: usize,
                  pair: &mut HashMap<usize, usize>,
                  partner: &mut HashMap<usize, usize>,
                  code: &mut HashMap<usize, TokenStream>,
                  pair_reads: &mut HashMap<usize, BTreeSet<Name>>|
     -> bool {
        let (Some(x), Some(y)) = (trees[a], trees[b]) else { return false };
        let mut reads = BTreeSet::new();
        match lanes(x, y, pair, &mut reads) {
            Some((c, s)) => {
                pair.insert(a, b);
                partner.insert(b, a);
                code.insert(a, flip(c, s));
                pair_reads.insert(a, reads);
                true
            }
            None => false,
        }
    };
    let plain = |l: &Leaf| key(l);
    // Statements of neither limb that differ in constants only: the limbs' attachments.
    let (left, right) = sides(&pair, &partner);
    let mut pending: HashMap<String, usize> = HashMap::new();
    for t in 0..n {
        let Some(tree) = trees[t] else { continue };
        if left[t] || right[t] || !leaf_lists[t].iter().any(|l| matches!(l, Leaf::Const(..))) {
            continue;
        }
        let mut sig = String::new();
        shape(tree, &plain, &mut sig);
        match pending.remove(&sig) {
            Some(other) if accept(other, t, &mut pair, &mut partner, &mut code, &mut pair_reads) => {}
            _ => {
                pending.insert(sig, t);
            }
        }
    }
    // Then the limbs' own statements, until no more pair. A left statement's shape never
    // changes; a right one's changes as the temporaries it reads find partners, so it is kept
    // with the count of those it had.
    let (left, right) = sides(&pair, &partner);
    let mut shapes: Vec<Option<(String, usize)>> = vec![None; n];
    loop {
        let before = pair.len();
        let mut pending: HashMap<(bool, String), usize> = HashMap::new();
        for t in 0..n {
            let Some(tree) = trees[t] else { continue };
            if left[t] == right[t] || pair.contains_key(&t) || partner.contains_key(&t) {
                continue;
            }
            let partnered = if left[t] {
                0
            } else {
                leaf_lists[t].iter().filter(|l| matches!(l, Leaf::Temp(s) if partner.contains_key(s))).count()
            };
            if shapes[t].as_ref().is_none_or(|(_, count)| *count != partnered) {
                let mut sig = String::new();
                if left[t] {
                    shape(tree, &plain, &mut sig);
                } else {
                    let mapped = |l: &Leaf| match l {
                        Leaf::Temp(s) => partner.get(s).map_or_else(|| key(l), |p| format!("t{}", p + 1)),
                        Leaf::Input(v, _) => mirror.right_to_left.get(v).map_or_else(|| key(l), |m| format!("{m:?}")),
                        _ => key(l),
                    };
                    shape(tree, &mapped, &mut sig);
                }
                shapes[t] = Some((sig, partnered));
            }
            let sig = shapes[t].as_ref().map(|(s, _)| s.clone()).expect("just computed");
            let Some(other) = pending.remove(&(!left[t], sig.clone())) else {
                pending.entry((left[t], sig)).or_insert(t);
                continue;
            };
            let (a, b) = if left[t] { (t, other) } else { (other, t) };
            if !accept(a, b, &mut pair, &mut partner, &mut code, &mut pair_reads) {
                pending.entry((left[t], sig)).or_insert(t);
            }
        }
        if pair.len() == before {
            break;
        }
    }
    if pair.is_empty() {
        return (bindings.into_iter().map(Stmt::binding).collect(), 0);
    }
    // Units, each a binding or a pair, in an order that binds what each reads before it.
    let mut unit_of = vec![0usize; n];
    let mut units: Vec<Vec<usize>> = Vec::new();
    for t in 0..n {
        if partner.contains_key(&t) {
            continue;
        }
        let members = match pair.get(&t) {
            Some(&b) => vec![t, b],
            None => vec![t],
        };
        for &m in &members {
            unit_of[m] = units.len();
        }
        units.push(members);
    }
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); units.len()];
    let mut indegree = vec![0usize; units.len()];
    for (u, members) in units.iter().enumerate() {
        let mut read = BTreeSet::new();
        for &m in members {
            bindings[m].expr.reads(&mut read);
        }
        let deps: BTreeSet<usize> = read
            .into_iter()
            .filter_map(|name| match name {
                Name::Scalar(s) if s < n && unit_of[s] != u => Some(unit_of[s]),
                _ => None,
            })
            .collect();
        indegree[u] = deps.len();
        for d in deps {
            users[d].push(u);
        }
    }
    let last = |u: usize| units[u].iter().copied().max().expect("a unit has a member");
    let mut ready: BinaryHeap<Reverse<(usize, usize)>> =
        (0..units.len()).filter(|&u| indegree[u] == 0).map(|u| Reverse((last(u), u))).collect();
    let mut order = Vec::with_capacity(units.len());
    while let Some(Reverse((_, u))) = ready.pop() {
        order.push(u);
        for &v in &users[u] {
            indegree[v] -= 1;
            if indegree[v] == 0 {
                ready.push(Reverse((last(v), v)));
            }
        }
    }
    if order.len() != units.len() {
        // The pairs made a cycle (never seen): the body as it was.
        return (bindings.into_iter().map(Stmt::binding).collect(), 0);
    }
    let mut bindings: Vec<Option<Binding>> = bindings.into_iter().map(Some).collect();
    // The statements without the scalars taken out of the lanes, which wait for the reads:
    // each with its members (one binding, or a pair) and what it reads. A binding's `after`
    // statements read its own scalar.
    type Draft = (Vec<usize>, TokenStream, Vec<TokenStream>, BTreeSet<Name>);
    let mut drafts: Vec<Draft> = Vec::with_capacity(order.len());
    for u in order {
        let members = &units[u];
        let taken: Vec<Binding> = members.iter().map(|&m| bindings[m].take().expect("each binding once")).collect();
        let own: Vec<Name> = taken.iter().filter(|b| !b.after.is_empty()).map(|b| Name::Scalar(b.slot)).collect();
        if let [one] = taken.as_slice() {
            let (name, expr) = (super::words::temporary(one.slot), &one.expr);
            let mut read = one.reads();
            read.extend(own);
            drafts.push((members.clone(), quote!(let #name = #expr;), one.after.clone(), read));
        } else {
            let p = Name::Lanes(members[0]).ident();
            let c = &code[&members[0]];
            let after: Vec<TokenStream> = taken.iter().flat_map(|b| b.after.iter().cloned()).collect();
            let mut read = pair_reads.remove(&members[0]).unwrap_or_default();
            read.extend(own);
            drafts.push((members.clone(), quote!(let #p: F64x2 = #c;), after, read));
        }
    }
    let mut scalar_reads = results.clone();
    for (.., read) in &drafts {
        scalar_reads.extend(read);
    }
    let paired = 2 * pair.len();
    let stmts = drafts
        .into_iter()
        .map(|(members, tokens, after, reads)| {
            if let [slot] = members.as_slice() {
                return Stmt {
                    defines: vec![Name::Scalar(*slot)],
                    reads,
                    stores: !after.is_empty(),
                    tokens: quote!(#tokens #(#after)*),
                };
            }
            let p = Name::Lanes(members[0]).ident();
            let mut defines = vec![Name::Lanes(members[0])];
            let mut out = tokens;
            for (lane, &m) in members.iter().enumerate() {
                if scalar_reads.contains(&Name::Scalar(m)) {
                    let t = super::words::temporary(m);
                    out.extend(if lane == 0 { quote!(let #t = #p.lane0();) } else { quote!(let #t = #p.lane1();) });
                    defines.push(Name::Scalar(m));
                }
            }
            Stmt { defines, reads, stores: !after.is_empty(), tokens: quote!(#out #(#after)*) }
        })
        .collect();
    (stmts, paired)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binding(slot: usize, expr: Expr) -> Binding {
        Binding { slot, expr, after: Vec::new() }
    }

    /// An input or an atom, written as the writer writes it (on a fixed base).
    fn atom(text: &str) -> Expr {
        let index = |s: &str| s.trim_end_matches(']').parse::<u8>().expect("an index");
        let v = match text.split_once('[') {
            Some(("qd", k)) => Var::Qd(index(k)),
            Some(("qdd", k)) => Var::Qdd(index(k)),
            Some(("gravity_base", k)) => Var::Gravity(index(k)),
            _ if text.starts_with('s') => Var::Sin(text[1..].parse::<u8>().expect("an index") - 1),
            _ => Var::Cos(text[1..].parse::<u8>().expect("an index") - 1),
        };
        Expr::input(v, text.parse().expect("tokens"))
    }

    fn k(name: &str) -> Expr {
        Expr::constant(name.parse().expect("tokens"))
    }

    fn fma(a: Expr, b: Expr, c: Expr) -> Expr {
        Expr::Call("fma", vec![a, b, c])
    }

    #[test]
    fn shapes_drop_signs_parentheses_and_constants() {
        let text = |e: Expr| {
            let mut s = String::new();
            shape(&e, &key, &mut s);
            s
        };
        assert_eq!(
            text(fma(k("K1").neg(), atom("s38"), Expr::bin('*', k("K0"), atom("c38")))),
            "fma(C,Sin(37),(C*Cos(37)),)"
        );
        assert_eq!(
            text(Expr::bin('-', Expr::temp(2), Expr::bin('*', atom("qd[7]"), Expr::temp(1).neg()))),
            "(t3+(Qd(7)*t2))"
        );
        // A sign goes on the first operand of a product, a method call binds tighter than it.
        let abs = Expr::Method(Box::new(Expr::temp(0)), "abs");
        assert_eq!(text(Expr::product(vec![abs, k("2.0")]).neg()), "(.abs(t1,)*C)");
        let sum = Expr::paren(Expr::bin('+', Expr::temp(3), Expr::temp(4)));
        assert_eq!(text(Expr::bin('/', k("1.0"), sum)), "(C/(t4+t5))");
        // An input of two indices, or a number written as a path, is not paired.
        let rotation = Expr::other(quote!(rotation[1][2]));
        assert!(!Expr::bin('*', rotation, Expr::temp(0)).pairable());
        assert!(!Expr::bin('*', k("f64::NAN"), Expr::temp(0)).pairable());
        assert!(Expr::bin('*', atom("gravity_base[0]"), Expr::temp(0)).pairable());
    }

    #[test]
    fn mirrored_statements_pair_up_to_signs_and_constants() {
        // Joints 1 and 2 (coordinates 0 and 1) mirrored; coordinate 2 is neither.
        let mirror = Mirror::new(&[(0, 1)]).expect("a pair");
        let t = Expr::temp;
        let bindings = vec![
            binding(0, fma(k("K0"), atom("s1"), atom("qd[0]"))),
            binding(1, fma(k("K1"), atom("s2"), atom("qd[1]").neg())),
            binding(2, Expr::bin('*', t(0), atom("c1"))),
            binding(3, Expr::paren(Expr::bin('*', t(1), atom("c2"))).neg()),
            // Another shape: stays scalar.
            binding(4, Expr::bin('+', t(0), atom("s3"))),
            // Mixes the two lanes: stays scalar, and reads t4 as a scalar.
            binding(5, Expr::bin('+', Expr::bin('+', t(2), t(3)), t(4))),
        ];
        let (stmts, paired) = pair(bindings, &mirror, &BTreeSet::new());
        assert_eq!(paired, 4);
        let code: Vec<String> = stmts.iter().map(|s| s.tokens.to_string()).collect();
        assert_eq!(code.len(), 4, "{code:#?}");
        assert!(code[0].contains("F64x2 :: new (K0 , K1) . fma (F64x2 :: new (s1 , s2) , F64x2 :: new (qd [0] , qd [1]) . flip (false , true))"), "{}", code[0]);
        assert!(
            code[0].contains("let t1 = p1 . lane0 ()") && !code[0].contains("lane1"),
            "t1 is read as a scalar, t2 is not: {}",
            code[0]
        );
        // The second lane's sign goes into a flip of the product's result.
        assert!(code[1].contains("(p1 * F64x2 :: new (c1 , c2)) . flip (false , true)"), "{}", code[1]);
        assert!(code[1].contains("let t3 = p3 . lane0 () ; let t4 = p3 . lane1 ()"), "{}", code[1]);
        assert_eq!(stmts[1].defines, vec![Name::Lanes(2), Name::Scalar(2), Name::Scalar(3)]);
        // What each statement reads comes from the trees: the pair reads the pair before it.
        assert_eq!(stmts[1].reads, BTreeSet::from([Name::Lanes(0)]));
        assert!(code[2].starts_with("let t5 = t1 + s3"));
        assert!(code[3].starts_with("let t6 = t3 + t4 + t5"));
        assert_eq!(stmts[3].reads, BTreeSet::from([Name::Scalar(2), Name::Scalar(3), Name::Scalar(4)]));
        // Nothing mirrored: the body as it was.
        let alone = Mirror::new(&[(2, 3)]).expect("a pair");
        let (same, none) = pair(vec![binding(0, Expr::bin('*', t(0), atom("c1")))], &alone, &BTreeSet::new());
        assert_eq!((same.len(), none), (1, 0));
    }
}
