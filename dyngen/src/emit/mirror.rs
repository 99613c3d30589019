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
//! The pairs are found on the written tokens of the body, after scheduling: the statements as
//! they will run, not the graph.

use std::cmp::Reverse;
use std::collections::{BTreeSet, BinaryHeap, HashMap, HashSet};

use proc_macro2::{Delimiter, TokenStream, TokenTree};
use quote::quote;

use super::blocks::{Name, Stmt, reads};
use super::words::{Binding, Positions};

/// Which inputs and atoms of one limb stand for which of its mirror's.
pub(super) struct Mirror {
    /// The right lane's leaf (`qd[18]`, `s19`) to the left lane's.
    right_to_left: HashMap<String, String>,
    /// The left lane's leaves.
    left: HashSet<String>,
}

impl Mirror {
    /// The lanes of paired graph coordinates `(left, right)` ([`crate::lagrange::Model::mirrored_coordinates`]),
    /// or None when there are none.
    pub fn new(pairs: &[(u8, u8)], positions: Positions) -> Option<Mirror> {
        if pairs.is_empty() {
            return None;
        }
        let mut right_to_left = HashMap::new();
        for &(l, r) in pairs {
            let leaves = |j: u8| {
                let k = usize::from(j);
                [
                    format!("qd[{k}]"),
                    format!("qdd[{k}]"),
                    format!("tau[{k}]"),
                    format!("q[{}]", positions.index(j)),
                    format!("s{}", k + 1),
                    format!("c{}", k + 1),
                ]
            };
            for (a, b) in leaves(l).into_iter().zip(leaves(r)) {
                right_to_left.insert(b, a);
            }
        }
        let left = right_to_left.values().cloned().collect();
        Some(Mirror { right_to_left, left })
    }
}

/// A leaf of an expression, keyed by its text.
#[derive(Clone, Debug)]
enum Leaf {
    /// A temporary `t<slot + 1>`.
    Temp(usize),
    /// A number: a literal, or a named constant `K<i>`.
    Const(String, TokenStream),
    /// An input or an atom: `qd[3]`, `s7`, `gravity_base[0]`.
    Atom(String, TokenStream),
}

/// An expression as the body writer writes them.
#[derive(Clone, Debug)]
enum Tree {
    Leaf(Leaf),
    Neg(Box<Tree>),
    Bin(char, Box<Tree>, Box<Tree>),
    Call(String, Vec<Tree>),
}

/// Reads the tokens of one expression; None for anything the writer does not write in the
/// bodies this pass pairs (the statement then stays as it is).
fn parse(ts: &TokenStream) -> Option<Tree> {
    let toks: Vec<TokenTree> = ts.clone().into_iter().collect();
    let mut at = 0;
    let tree = binary(&toks, &mut at, 0)?;
    (at == toks.len()).then_some(tree)
}

fn punct(t: Option<&TokenTree>) -> Option<char> {
    match t {
        Some(TokenTree::Punct(p)) => Some(p.as_char()),
        _ => None,
    }
}

fn precedence(c: char) -> u8 {
    match c {
        '+' | '-' => 1,
        '*' | '/' => 2,
        _ => 0,
    }
}

fn binary(toks: &[TokenTree], at: &mut usize, least: u8) -> Option<Tree> {
    let mut left = primary(toks, at)?;
    while let Some(op) = punct(toks.get(*at)).filter(|&c| precedence(c) > least) {
        *at += 1;
        let right = binary(toks, at, precedence(op))?;
        left = Tree::Bin(op, Box::new(left), Box::new(right));
    }
    Some(left)
}

fn primary(toks: &[TokenTree], at: &mut usize) -> Option<Tree> {
    let t = toks.get(*at)?.clone();
    *at += 1;
    let mut tree = match t {
        TokenTree::Punct(p) if p.as_char() == '-' => return Some(Tree::Neg(Box::new(primary(toks, at)?))),
        TokenTree::Group(g) if g.delimiter() == Delimiter::Parenthesis => parse(&g.stream())?,
        TokenTree::Literal(l) => {
            let text = l.to_string();
            Tree::Leaf(Leaf::Const(text, quote!(#l)))
        }
        TokenTree::Ident(i) => {
            let text = i.to_string();
            match toks.get(*at) {
                Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Parenthesis => {
                    *at += 1;
                    let mut args = Vec::new();
                    let inner: Vec<TokenTree> = g.stream().into_iter().collect();
                    for arg in inner.split(|t| punct(Some(t)) == Some(',')) {
                        if !arg.is_empty() {
                            args.push(parse(&arg.iter().cloned().collect())?);
                        }
                    }
                    Tree::Call(text, args)
                }
                Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Bracket => {
                    *at += 1;
                    let key = format!("{text}[{}]", g.stream());
                    Tree::Leaf(Leaf::Atom(key, quote!(#i #g)))
                }
                _ => {
                    let number = |prefix: char| text.strip_prefix(prefix).and_then(|d| d.parse::<usize>().ok());
                    if let Some(n) = number('t').filter(|&n| n > 0) {
                        Tree::Leaf(Leaf::Temp(n - 1))
                    } else if number('K').is_some() {
                        Tree::Leaf(Leaf::Const(text, quote!(#i)))
                    } else if number('p').is_some() {
                        return None;
                    } else {
                        Tree::Leaf(Leaf::Atom(text, quote!(#i)))
                    }
                }
            }
        }
        _ => return None,
    };
    // A method call, `x.abs()`, binds tighter than a sign.
    while punct(toks.get(*at)) == Some('.') {
        let (Some(TokenTree::Ident(m)), Some(TokenTree::Group(g))) = (toks.get(*at + 1), toks.get(*at + 2)) else {
            return None;
        };
        if g.delimiter() != Delimiter::Parenthesis || !g.stream().is_empty() {
            return None;
        }
        *at += 3;
        tree = Tree::Call(format!(".{m}"), vec![tree]);
    }
    Some(tree)
}

/// The leaves a tree reads.
fn leaves<'t>(t: &'t Tree, out: &mut Vec<&'t Leaf>) {
    match t {
        Tree::Leaf(l) => out.push(l),
        Tree::Neg(e) => leaves(e, out),
        Tree::Bin(_, a, b) => {
            leaves(a, out);
            leaves(b, out);
        }
        Tree::Call(_, args) => args.iter().for_each(|a| leaves(a, out)),
    }
}

/// The tree without signs, as text: negations dropped, `-` as `+`, constants as `C`, each
/// other leaf's key through `name`.
fn shape(t: &Tree, name: &impl Fn(&Leaf) -> String, out: &mut String) {
    match t {
        Tree::Leaf(Leaf::Const(..)) => out.push('C'),
        Tree::Leaf(l) => out.push_str(&name(l)),
        Tree::Neg(e) => shape(e, name, out),
        Tree::Bin(op, a, b) => {
            out.push('(');
            shape(a, name, out);
            out.push(if *op == '-' { '+' } else { *op });
            shape(b, name, out);
            out.push(')');
        }
        Tree::Call(f, args) => {
            out.push_str(f);
            out.push('(');
            for a in args {
                shape(a, name, out);
                out.push(',');
            }
            out.push(')');
        }
    }
}

fn key(l: &Leaf) -> String {
    match l {
        Leaf::Temp(s) => format!("t{}", s + 1),
        Leaf::Const(k, _) | Leaf::Atom(k, _) => k.clone(),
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
fn constant(t: &Tree) -> Option<TokenStream> {
    match t {
        Tree::Leaf(Leaf::Const(_, ts)) => Some(ts.clone()),
        Tree::Neg(e) => match &**e {
            Tree::Leaf(Leaf::Const(_, ts)) => Some(quote!(-#ts)),
            _ => None,
        },
        _ => None,
    }
}

/// Two-lane code for the left lane's tree `a` and the right one's `b`: (code, signs). None
/// where the two differ otherwise than in signs, constants and lanes. `pair` holds the left
/// temporaries paired so far, with their right partners.
fn lanes(a: &Tree, b: &Tree, pair: &HashMap<usize, usize>) -> Option<(TokenStream, Signs)> {
    if let (Some(x), Some(y)) = (constant(a), constant(b)) {
        // A constant takes its sign into its lane.
        let code = if x.to_string() == y.to_string() { quote!(F64x2::splat(#x)) } else { quote!(F64x2::new(#x, #y)) };
        return Some((code, [1, 1]));
    }
    if matches!(a, Tree::Neg(_)) || matches!(b, Tree::Neg(_)) {
        let strip = |t: &Tree| -> (Tree, i8) {
            match t {
                Tree::Neg(e) => ((**e).clone(), -1),
                other => (other.clone(), 1),
            }
        };
        let ((ia, sa), (ib, sb)) = (strip(a), strip(b));
        let (code, [u, v]) = lanes(&ia, &ib, pair)?;
        return Some((code, [u * sa, v * sb]));
    }
    match (a, b) {
        (Tree::Leaf(x), Tree::Leaf(y)) => {
            let scalar = |l: &Leaf| match l {
                Leaf::Temp(s) => {
                    let t = super::words::temporary(*s);
                    quote!(#t)
                }
                Leaf::Const(_, ts) | Leaf::Atom(_, ts) => ts.clone(),
            };
            match (x, y) {
                (Leaf::Temp(s), Leaf::Temp(r)) if pair.get(s) == Some(r) => {
                    let p = Name::Lanes(*s).ident();
                    Some((quote!(#p), [1, 1]))
                }
                (Leaf::Temp(s), _) if pair.contains_key(s) => None,
                (Leaf::Temp(s), Leaf::Temp(r)) if s == r => {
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
        (Tree::Bin(oa, la, ra), Tree::Bin(ob, lb, rb)) => {
            let products = |o: char| o == '*' || o == '/';
            if products(*oa) != products(*ob) || (products(*oa) && oa != ob) {
                return None;
            }
            let (lc, ls) = lanes(la, lb, pair)?;
            let (rc, rs) = lanes(ra, rb, pair)?;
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
        (Tree::Call(fa, xa), Tree::Call(fb, xb)) if fa == "fma" && fb == "fma" && xa.len() == 3 && xb.len() == 3 => {
            let (ac, sa) = lanes(&xa[0], &xb[0], pair)?;
            let (bc, sb) = lanes(&xa[1], &xb[1], pair)?;
            let (cc, sc) = lanes(&xa[2], &xb[2], pair)?;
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
pub(super) fn pair(bindings: Vec<Binding>, mirror: &Mirror, results: &[TokenStream]) -> (Vec<Stmt>, usize) {
    let n = bindings.len();
    let trees: Vec<Option<Tree>> = bindings.iter().map(|b| parse(&b.expr)).collect();
    let leaf_lists: Vec<Vec<&Leaf>> = trees
        .iter()
        .map(|t| {
            let mut out = Vec::new();
            if let Some(t) = t {
                leaves(t, &mut out);
            }
            out
        })
        .collect();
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
                    Leaf::Atom(k, _) => {
                        left[t] |= mirror.left.contains(k);
                        right[t] |= mirror.right_to_left.contains_key(k);
                    }
                    Leaf::Const(..) => {}
                }
            }
        }
        (left, right)
    };
    let accept = |a: usize,
                  b: usize,
                  pair: &mut HashMap<usize, usize>,
                  partner: &mut HashMap<usize, usize>,
                  code: &mut HashMap<usize, TokenStream>|
     -> bool {
        let (Some(x), Some(y)) = (&trees[a], &trees[b]) else { return false };
        match lanes(x, y, pair) {
            Some((c, s)) => {
                pair.insert(a, b);
                partner.insert(b, a);
                code.insert(a, flip(c, s));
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
        let Some(tree) = &trees[t] else { continue };
        if left[t] || right[t] || !leaf_lists[t].iter().any(|l| matches!(l, Leaf::Const(..))) {
            continue;
        }
        let mut sig = String::new();
        shape(tree, &plain, &mut sig);
        match pending.remove(&sig) {
            Some(other) if accept(other, t, &mut pair, &mut partner, &mut code) => {}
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
            let Some(tree) = &trees[t] else { continue };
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
                        _ => mirror.right_to_left.get(&key(l)).cloned().unwrap_or_else(|| key(l)),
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
            if !accept(a, b, &mut pair, &mut partner, &mut code) {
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
            reads(&bindings[m].expr, &mut read);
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
    // each with its members (one binding, or a pair).
    let mut drafts: Vec<(Vec<usize>, TokenStream, Vec<TokenStream>)> = Vec::with_capacity(order.len());
    for u in order {
        let members = &units[u];
        let taken: Vec<Binding> = members.iter().map(|&m| bindings[m].take().expect("each binding once")).collect();
        if let [one] = taken.as_slice() {
            let (name, expr) = (super::words::temporary(one.slot), &one.expr);
            drafts.push((members.clone(), quote!(let #name = #expr;), one.after.clone()));
        } else {
            let p = Name::Lanes(members[0]).ident();
            let c = &code[&members[0]];
            let after: Vec<TokenStream> = taken.iter().flat_map(|b| b.after.iter().cloned()).collect();
            drafts.push((members.clone(), quote!(let #p: F64x2 = #c;), after));
        }
    }
    let mut scalar_reads = BTreeSet::new();
    for r in results {
        reads(r, &mut scalar_reads);
    }
    for (_, tokens, after) in &drafts {
        reads(tokens, &mut scalar_reads);
        for a in after {
            reads(a, &mut scalar_reads);
        }
    }
    let paired = 2 * pair.len();
    let stmts = drafts
        .into_iter()
        .map(|(members, tokens, after)| {
            if let [slot] = members.as_slice() {
                return Stmt {
                    defines: vec![Name::Scalar(*slot)],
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
            Stmt { defines, stores: !after.is_empty(), tokens: quote!(#out #(#after)*) }
        })
        .collect();
    (stmts, paired)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binding(slot: usize, expr: TokenStream) -> Binding {
        Binding { slot, expr, after: Vec::new() }
    }

    #[test]
    fn expressions_parse_as_the_writer_writes_them() {
        let text = |ts: TokenStream| {
            let mut s = String::new();
            shape(&parse(&ts).expect("parses"), &key, &mut s);
            s
        };
        assert_eq!(text(quote!(fma(-K1, s38, K0 * c38))), "fma(C,s38,(C*c38),)");
        assert_eq!(text(quote!(t3 - qd[7] * -t2)), "(t3+(qd[7]*t2))");
        // A sign binds tighter than `*`, a method call tighter than a sign.
        assert_eq!(text(quote!(-t1.abs() * 2.0)), "(.abs(t1,)*C)");
        assert_eq!(text(quote!(1.0 / (t4 + t5))), "(C/(t4+t5))");
        for unread in [quote!(f64::NAN * t1), quote!(t1 as f64), quote!(t1+), quote!(p3 + t1)] {
            assert!(parse(&unread).is_none(), "{unread}");
        }
    }

    #[test]
    fn mirrored_statements_pair_up_to_signs_and_constants() {
        // Joints 1 and 2 (coordinates 0 and 1) mirrored; coordinate 2 is neither.
        let mirror = Mirror::new(&[(0, 1)], Positions::Joints).expect("a pair");
        let bindings = vec![
            binding(0, quote!(fma(K0, s1, qd[0]))),
            binding(1, quote!(fma(K1, s2, -qd[1]))),
            binding(2, quote!(t1 * c1)),
            binding(3, quote!(-(t2 * c2))),
            // Another shape: stays scalar.
            binding(4, quote!(t1 + s3)),
            // Mixes the two lanes: stays scalar, and reads t4 as a scalar.
            binding(5, quote!(t3 + t4 + t5)),
        ];
        let (stmts, paired) = pair(bindings, &mirror, &[]);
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
        assert!(code[2].starts_with("let t5 = t1 + s3"));
        assert!(code[3].starts_with("let t6 = t3 + t4 + t5"));
        // Nothing mirrored: the body as it was.
        let alone = Mirror::new(&[(2, 3)], Positions::Joints).expect("a pair");
        let (same, none) = pair(vec![binding(0, quote!(t1 * c1))], &alone, &[]);
        assert_eq!((same.len(), none), (1, 0));
    }
}
