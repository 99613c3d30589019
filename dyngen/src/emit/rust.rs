//! Rust emission: straight-line, allocation-free functions over fixed-size arrays.

use std::collections::{BTreeMap, BTreeSet};

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::constants::Constants;
use super::expr::{Binding, Expr, Name};
use super::outputs::Arg;
use super::program::{Ops, Roots, Schedule, schedule};
use super::words::Positions;
use crate::sym::{Graph, Id, Node, Var};

/// A function body: its statements, its result expressions and what it costs.
pub struct Body {
    /// The batched sine and cosine, when the body needs them.
    prelude: Option<TokenStream>,
    /// The bound values, in order.
    bindings: Vec<Binding>,
    /// One expression per root: the name it is bound to, or an input or a number in place.
    pub results: Vec<TokenStream>,
    /// The values the results read.
    result_reads: BTreeSet<Name>,
    /// Per root, the slot of the binding that holds it, if one does.
    slots: Vec<Option<usize>>,
    /// Per root, whether it is the number 0.
    zeros: Vec<bool>,
    /// Whether the results are to be stored where they are computed: see `in_place`.
    pub in_place: bool,
    /// Operation counts.
    pub ops: Ops,
    /// Which of q, qd, qdd, tau, p and w the body reads.
    reads: [bool; 6],
    /// Whether it reads gravity in the base frame, `gravity_base`, which a floating base's
    /// function computes from q's quaternion before the body.
    pub reads_gravity: bool,
    /// Whether it reads the base's orientation, `rotation` (`[[_; 3]; 3]`), likewise.
    pub reads_rotation: bool,
}

impl Body {
    /// The statements that bind every result, for a tail that reads [`Body::results`].
    pub fn stmts(&self) -> Vec<TokenStream> {
        self.stmts_with(None).0
    }

    /// [`Body::stmts`], with the statements of mirrored limbs paired into two-lane ones under
    /// a `mirror` (`mirror.rs`), and the count of bindings paired.
    pub(super) fn stmts_with(&self, mirror: Option<&super::mirror::Mirror>) -> (Vec<TokenStream>, usize) {
        let mut stmts: Vec<TokenStream> = self.prelude.iter().cloned().collect();
        let paired = match mirror {
            Some(m) => {
                let (paired, count) = super::mirror::pair(self.bindings.clone(), m, &self.result_reads);
                stmts.extend(super::blocks::nest_stmts(paired, &self.result_reads));
                count
            }
            None => {
                stmts.extend(super::blocks::nest(self.bindings.clone(), &self.result_reads));
                0
            }
        };
        (stmts, paired)
    }

    /// The statements that bind every result, each bound result `k` handed to `store(k)` in
    /// the statement right after its binding, and none kept for a tail: the results are
    /// written where they are computed. A long function whose results are all read at its end
    /// keeps every one of them (or, inline, every operand of them) alive to the end, and spills
    /// them.
    ///
    /// With a `mirror`, the statements of mirrored limbs are paired into two-lane ones
    /// (`mirror.rs`); the count of bindings paired comes with the statements.
    pub(super) fn stmts_storing(
        &self,
        store: impl Fn(usize) -> TokenStream,
        mirror: Option<&super::mirror::Mirror>,
    ) -> (Vec<TokenStream>, usize) {
        let mut bindings = self.bindings.clone();
        for (k, slot) in self.slots.iter().enumerate() {
            if let Some(s) = slot {
                bindings[*s].after.push(store(k));
            }
        }
        let mut stmts: Vec<TokenStream> = self.prelude.iter().cloned().collect();
        let paired = match mirror {
            Some(m) => {
                let (paired, count) = super::mirror::pair(bindings, m, &BTreeSet::new());
                stmts.extend(super::blocks::nest_stmts(paired, &BTreeSet::new()));
                count
            }
            None => {
                stmts.extend(super::blocks::nest(bindings, &BTreeSet::new()));
                0
            }
        };
        (stmts, paired)
    }

    /// Whether result `k` is held by a binding (else it is an input or a number in place).
    pub fn is_bound(&self, k: usize) -> bool {
        self.slots[k].is_some()
    }

    /// Whether result `k` is the number 0.
    pub fn is_zero(&self, k: usize) -> bool {
        self.zeros[k]
    }

    /// Whether the body reads an argument.
    pub fn reads(&self, arg: Arg) -> bool {
        match arg {
            Arg::Q => self.reads[0] || self.reads_gravity || self.reads_rotation,
            Arg::Qd => self.reads[1],
            Arg::Qdd => self.reads[2],
            Arg::Tau => self.reads[3],
            Arg::P => self.reads[4],
            Arg::TipWrench | Arg::Wrenches => self.reads[5],
            Arg::Volts
            | Arg::Dt
            | Arg::Mass
            | Arg::Com
            | Arg::InertiaAboutCom
            | Arg::Contacts
            | Arg::Restitution
            | Arg::References
            | Arg::Kp
            | Arg::Kd => false,
        }
    }
}

struct Writer<'g> {
    g: &'g Graph,
    /// Where the numbers go: named constants, or literals in place.
    constants: &'g mut Constants,
    /// Where the positions sit in `q`: see [`Positions`].
    positions: Positions,
    plan: Schedule,
    names: Vec<Option<Expr>>,
    /// The slot each bound node's binding has, indexed by node id.
    slots: Vec<Option<usize>>,
    ops: Ops,
    /// The sin/cos batch, when the body needs one.
    prelude: Option<TokenStream>,
    /// Bound values so far (partial sums among them), each `t<slot + 1> = expr`.
    stmts: Vec<Binding>,
}

/// Sums longer than this are split into running partial sums: rustc's recursion over a long
/// chain of `+` can overflow its stack.
const MAX_SUM_TERMS: usize = 24;

/// The longest chain of dependent `fma` calls one sum is written as.
const FMA_CHAIN: usize = 4;

/// Whether a function's results go into its output where they are computed
/// ([`Body::stmts_storing`]), each bound by a `let` of its own, rather than into one array at
/// the end. Written at the end, every result stays alive to the end (or, inline, every operand
/// of it), and a long function spills them: in one program, the floating humanoid's
/// `centroidal_momentum_matrix` took 872 ns that way and 715 in place, its `inverse_dynamics`
/// 837 and 765 (AVX2, the same operations).
///
/// Only for outputs of 2 to [`IN_PLACE_MAX`] entries, no more than a quarter of them zeros.
/// The zero fill of `out` writes the zeros once more (the humanoid's mass matrix, 1444
/// entries and half zeros, took 957 ns at the end and 973 in place). And a store per entry
/// costs a debug build: with the 36-joint chain's Christoffel symbols in place (46,656
/// entries, 44,555 stores) its module took 6.6 GB to compile with full debug info.
fn in_place(zeros: &[bool]) -> bool {
    let count = zeros.iter().filter(|&&z| z).count();
    (2..=IN_PLACE_MAX).contains(&zeros.len()) && 4 * count <= zeros.len()
}

/// The most entries an output stored in place has: see `in_place`. The largest measured to
/// gain was the humanoid's A_G (228 entries); its mass matrix (1444) did not.
pub const IN_PLACE_MAX: usize = 1024;

/// Writes the body that evaluates `roots`, its numbers through `constants` (in its scalar type).
pub fn body(g: &Graph, roots: &[Id], positions: Positions, constants: &mut Constants) -> Body {
    let zeros: Vec<bool> = roots.iter().map(|&r| matches!(g.node(r), Node::Const(c) if c.get() == 0.0)).collect();
    let in_place = in_place(&zeros);
    let plan = schedule(g, roots, if in_place { Roots::Bound } else { Roots::Inline });
    let mut w = Writer {
        g,
        constants,
        positions,
        names: vec![None; g.len()],
        slots: vec![None; g.len()],
        ops: Ops::default(),
        plan,
        prelude: None,
        stmts: Vec::new(),
    };
    // Every sine and cosine in one batched call, which the compiler vectorises.
    let mut pairs = Vec::new();
    let mut args = Vec::new();
    for &(j, sin, cos) in &w.plan.atoms.clone() {
        let name =
            |used: bool, prefix: &str| if used { format_ident!("{prefix}{}", j + 1) } else { format_ident!("_") };
        let (s, c) = (name(sin, "s"), name(cos, "c"));
        pairs.push(quote!((#s, #c)));
        let idx = Literal::usize_unsuffixed(positions.index(j));
        let offset = g.angle_offset(j);
        args.push(if offset == 0.0 {
            quote!(q[#idx])
        } else {
            w.ops.add += 1;
            let lit = w.float(offset.abs());
            if offset > 0.0 { quote!(q[#idx] + #lit) } else { quote!(q[#idx] - #lit) }
        });
        w.ops.sin += 1;
        w.ops.cos += 1;
    }
    if !pairs.is_empty() {
        w.prelude = Some(quote!(let [#(#pairs),*] = sin_cos([#(#args),*]);));
    }
    for &id in &w.plan.bound.clone() {
        let expr = w.expr(id);
        let name = w.bind(expr);
        w.names[id.index()] = Some(name);
        w.slots[id.index()] = Some(w.stmts.len() - 1);
    }
    let results: Vec<Expr> = roots.iter().map(|&r| w.operand(r)).collect();
    let mut result_reads = BTreeSet::new();
    for r in &results {
        r.reads(&mut result_reads);
    }
    let results: Vec<TokenStream> = results.iter().map(|r| quote!(#r)).collect();
    let slots = roots.iter().map(|r| w.slots[r.index()]).collect();
    let [q, qd, qdd, tau] = w.plan.reads.map(|m| m != 0);
    let reads = [q, qd, qdd, tau, w.plan.reads_params, w.plan.reads_wrenches];
    Body {
        prelude: w.prelude.take(),
        bindings: std::mem::take(&mut w.stmts),
        results,
        result_reads,
        slots,
        zeros,
        in_place,
        ops: w.ops,
        reads,
        reads_gravity: w.plan.reads_gravity,
        reads_rotation: w.plan.reads_rotation,
    }
}

impl Writer<'_> {
    /// A number of the body, not negative.
    fn float(&mut self, v: f64) -> Expr {
        Expr::constant(self.constants.number(v))
    }

    /// A number with its sign.
    fn signed(&mut self, v: f64) -> Expr {
        let n = self.float(v.abs());
        if v < 0.0 { n.neg() } else { n }
    }

    /// A node as an operand: its name, an input, a literal, or its inline expression.
    fn operand(&mut self, id: Id) -> Expr {
        if let Some(name) = &self.names[id.index()] {
            return name.clone();
        }
        match self.g.node(id) {
            Node::Const(c) => self.signed(c.get()),
            Node::Var(v) => var(*v, self.positions),
            _ => {
                debug_assert!(!self.plan.is_bound[id.index()], "bound nodes are named before use");
                self.expr(id)
            }
        }
    }

    /// An operand placed next to `*`: sums get parentheses.
    fn factor(&mut self, id: Id) -> Expr {
        let inner = self.operand(id);
        let named = self.names[id.index()].is_some();
        match self.g.node(id) {
            // A sum written as an `fma(..)` call needs none.
            Node::Add(..) if !named && !inner.has_top_level_sign() => inner,
            Node::Add(..) | Node::Inv(_) | Node::Mul(..) if !named => Expr::paren(inner),
            Node::Const(c) if c.get() < 0.0 => Expr::paren(inner),
            _ => inner,
        }
    }

    fn expr(&mut self, id: Id) -> Expr {
        match self.g.node(id).clone() {
            Node::Const(_) | Node::Var(_) => self.operand(id),
            Node::Add(terms, k) => {
                let terms: Vec<(Id, f64)> = terms.iter().map(|(t, c)| (*t, c.get())).collect();
                self.sum(&terms, k.get())
            }
            Node::Mul(factors, k) => {
                let k = k.get();
                let mut parts: Vec<Expr> = Vec::new();
                let mut divisors: Vec<Expr> = Vec::new();
                for (f, p) in factors.iter() {
                    let inline_inv = match self.g.node(*f) {
                        Node::Inv(x) if self.names[f.index()].is_none() => Some(*x),
                        _ => None,
                    };
                    match inline_inv {
                        Some(x) => {
                            let d = self.factor(x);
                            for _ in 0..*p {
                                divisors.push(d.clone());
                            }
                        }
                        None => {
                            let t = self.factor(*f);
                            for _ in 0..*p {
                                parts.push(t.clone());
                            }
                        }
                    }
                }
                let mag = k.abs();
                if mag != 1.0 || parts.is_empty() {
                    parts.insert(0, self.float(mag));
                }
                self.ops.mul += parts.len() as u32 - 1;
                self.ops.div += divisors.len() as u32;
                let mut out = Expr::product(parts);
                for d in divisors {
                    out = Expr::bin('/', out, d);
                }
                if k < 0.0 {
                    if mag == 1.0 {
                        self.ops.neg += 1;
                    }
                    out.neg()
                } else {
                    out
                }
            }
            Node::Inv(x) => {
                self.ops.div += 1;
                let d = self.factor(x);
                Expr::bin('/', Expr::constant(quote!(1.0)), d)
            }
            Node::Coulomb(x, plus, minus) => {
                let x = self.operand(x);
                let (p, m) = (self.signed(plus.get()), self.signed(minus.get()));
                // The kernel's `coulomb`, a branch per level (a select per lane in a batch).
                Expr::Call("coulomb", vec![x, p, m])
            }
            Node::Abs(x) => {
                let x = self.factor(x);
                Expr::Method(Box::new(x), "abs")
            }
            Node::Sin(x) | Node::Cos(x) => {
                let sine = matches!(self.g.node(id), Node::Sin(_));
                if sine {
                    self.ops.sin += 1;
                } else {
                    self.ops.cos += 1;
                }
                self.ops.trig += 1;
                let x = self.operand(x);
                // The kernel's `sin_cos` of one angle (`trig_items`).
                Expr::Call(if sine { "sin_of" } else { "cos_of" }, vec![x])
            }
            Node::Tanh(x) => {
                self.ops.tanh += 1;
                let x = self.operand(x);
                // The kernel's `tanh`: std's, or a core-only one (`kernel_tanh.rs`).
                Expr::Call("tanh", vec![x])
            }
        }
    }

    /// A sum. Plain terms come first (positive, then negative, then the constant); each term
    /// that is a product is then folded in as `fma(lhs, rhs, acc)`, so that a target with FMA
    /// does the multiply and the add in one instruction, shallowest first. Plain terms deeper
    /// than every product are added at the end. Long sums are split into running partial sums:
    /// rustc's recursion over a deeply nested expression can overflow its stack.
    fn sum(&mut self, terms: &[(Id, f64)], constant: f64) -> Expr {
        let mut plain: Vec<(Id, f64)> = Vec::new();
        let mut products: Vec<(u32, Vec<Expr>, bool)> = Vec::new();
        // Terms whose coefficients share a magnitude other than 1 are one product: `k a + k b`
        // is `k (a + b)`, one multiplication fewer (and the inner sum a value of the body's
        // where the graph has it).
        let mut shared: BTreeMap<u64, Vec<(Id, f64)>> = BTreeMap::new();
        for &(t, c) in terms {
            if c.abs() != 1.0 {
                shared.entry(c.abs().to_bits()).or_default().push((t, c));
            }
        }
        shared.retain(|_, group| group.len() > 1);
        let factored: BTreeSet<Id> = shared.values().flatten().map(|(t, _)| *t).collect();
        for (bits, group) in shared {
            let mag = f64::from_bits(bits);
            // The inner sum's signs: the product is negative when every term is.
            let negative = group.iter().all(|(_, c)| *c < 0.0);
            let inner: Vec<(Id, f64)> =
                group.iter().map(|&(t, c)| (t, if (c < 0.0) != negative { -1.0 } else { 1.0 })).collect();
            let latency = group.iter().map(|(t, _)| self.plan.latency[t.index()]).max().unwrap_or(0);
            let found = self.g.find_sum(&inner).and_then(|id| self.names[id.index()].clone());
            let operand = match found {
                Some(name) => name,
                None => {
                    let e = self.sum(&inner, 0.0);
                    if e.has_top_level_sign() { Expr::paren(e) } else { e }
                }
            };
            products.push((latency, vec![self.float(mag), operand], negative));
        }
        for &(t, c) in terms {
            if factored.contains(&t) {
                continue;
            }
            match self.product_parts(t, c.abs()) {
                Some(parts) => products.push((self.plan.latency[t.index()], parts, c < 0.0)),
                None => plain.push((t, c)),
            }
        }
        // The operands that are ready last join the sum last, so that a recursion's critical
        // path (the previous body's force, say) goes through one operation here, not all.
        products.sort_by_key(|(d, _, _)| *d);
        let deepest_product = products.last().map_or(0, |(d, _, _)| *d);
        let long = terms.len() + usize::from(constant != 0.0) > MAX_SUM_TERMS;
        let (mut plain, mut late): (Vec<_>, Vec<_>) = plain
            .into_iter()
            .partition(|(t, _)| long || products.is_empty() || self.plan.latency[t.index()] <= deepest_product);
        plain.sort_by_key(|(_, c)| *c < 0.0);
        late.sort_by_key(|(t, _)| self.plan.latency[t.index()]);
        let mut acc: Option<Expr> = None;
        let mut constant = constant;
        // Every plain term negative and the constant positive: the constant opens the sum
        // (`k - a`, not `-a + k`): one negation fewer, the same bits for one term (the
        // constant is added first rather than last when there are more).
        if constant > 0.0 && plain.first().is_some_and(|(_, c)| *c < 0.0) {
            acc = Some(self.float(constant));
            constant = 0.0;
        }
        // `-t` alone, then a positive product folded in first: `fma(l, r, -t)` is `l r - t`, one
        // multiplication and one subtraction (an fmsub), not a negation besides.
        let absorbed = acc.is_none()
            && constant == 0.0
            && plain.len() == 1
            && plain[0].1 < 0.0
            && products.first().is_some_and(|(_, _, negative)| !negative);
        for (written, (t, c)) in plain.into_iter().enumerate() {
            acc = Some(self.plain_term(acc, t, c));
            if long {
                self.split_partial(&mut acc, written + 1);
            }
        }
        if constant != 0.0 {
            let lit = self.float(constant.abs());
            acc = Some(match acc {
                None if constant < 0.0 => lit.neg(),
                None => lit,
                Some(a) if constant > 0.0 => {
                    self.ops.add += 1;
                    Expr::bin('+', a, lit)
                }
                Some(a) => {
                    self.ops.sub += 1;
                    Expr::bin('-', a, lit)
                }
            });
        }
        let products: Vec<(Vec<Expr>, bool)> = products.into_iter().map(|(_, p, n)| (p, n)).collect();
        let sum = if products.is_empty() {
            acc.expect("a sum has two parts or more")
        } else {
            self.fold_products(acc, products, long)
        };
        if absorbed {
            self.ops.neg -= 1;
            self.ops.add -= 1;
            self.ops.sub += 1;
        }
        late.into_iter().fold(sum, |acc, (t, c)| self.plain_term(Some(acc), t, c))
    }

    /// `acc ± t` for a term with coefficient ±1, or `±t` when it opens the sum.
    fn plain_term(&mut self, acc: Option<Expr>, t: Id, c: f64) -> Expr {
        let body = match self.g.node(t) {
            // A sum as a term (graphs built without flattening) keeps its parentheses, unless
            // it opens the sum with a plus sign.
            Node::Add(..) if acc.is_some() || c < 0.0 => self.factor(t),
            _ => self.operand(t),
        };
        match (acc, c < 0.0) {
            (None, false) => body,
            (None, true) => {
                self.ops.neg += 1;
                body.neg()
            }
            (Some(a), false) => {
                self.ops.add += 1;
                Expr::bin('+', a, body)
            }
            (Some(a), true) => {
                self.ops.sub += 1;
                Expr::bin('-', a, body)
            }
        }
    }

    /// Folds products into `acc` (see [`Writer::sum`]).
    fn fold_products(&mut self, mut acc: Option<Expr>, products: Vec<(Vec<Expr>, bool)>, long: bool) -> Expr {
        // Products are folded in chains of at most FMA_CHAIN, and the chains added pairwise:
        // one chain through a long sum would make its latency grow with every term.
        let mut chains: Vec<Expr> = Vec::new();
        let mut rest = products.into_iter().peekable();
        while rest.peek().is_some() {
            let chunk: Vec<_> = rest.by_ref().take(FMA_CHAIN).collect();
            let chain = self.fma_chain(if chains.is_empty() { acc.take() } else { None }, chunk);
            chains.push(chain);
        }
        if long {
            for chain in &mut chains {
                *chain = self.bind(chain.clone());
            }
        }
        while chains.len() > 1 {
            let mut next = Vec::with_capacity(chains.len().div_ceil(2));
            let mut it = chains.into_iter();
            while let Some(a) = it.next() {
                next.push(match it.next() {
                    Some(b) => {
                        self.ops.add += 1;
                        let both = Expr::bin('+', a, b);
                        if next.is_empty() && it.len() == 0 { both } else { Expr::paren(both) }
                    }
                    None => a,
                });
            }
            chains = next;
        }
        chains.pop().expect("one chain at least")
    }

    /// `fma(l_n, r_n, .. fma(l_1, r_1, acc))`, starting from `l_1 * r_1` when there is no `acc`.
    fn fma_chain(&mut self, mut acc: Option<Expr>, products: Vec<(Vec<Expr>, bool)>) -> Expr {
        for (mut parts, negative) in products {
            self.ops.mul += parts.len() as u32 - 1;
            if negative {
                let first = parts.remove(0);
                parts.insert(0, first.neg());
            }
            let mut rhs = parts.pop().expect("a product has two parts or more");
            if acc.is_some() {
                // Call arguments need no parentheses of their own.
                rhs = rhs.bare();
                if parts.len() == 1 && !negative {
                    let only = parts.remove(0);
                    parts.push(only.bare());
                }
            }
            let lhs = Expr::product(parts);
            acc = Some(match acc {
                None => Expr::bin('*', lhs, rhs),
                Some(a) => {
                    if negative {
                        self.ops.sub += 1;
                    } else {
                        self.ops.add += 1;
                    }
                    self.ops.fma += 1;
                    Expr::Call("fma", vec![lhs, rhs, a])
                }
            });
        }
        acc.expect("a chain has one product at least")
    }

    /// Binds a value to the next temporary `t<n>` and returns its name.
    fn bind(&mut self, expr: Expr) -> Expr {
        let slot = self.stmts.len();
        self.stmts.push(Binding { slot, expr, after: Vec::new() });
        Expr::temp(slot)
    }

    /// Binds the running sum to a partial-sum variable every [`MAX_SUM_TERMS`] terms.
    fn split_partial(&mut self, acc: &mut Option<Expr>, written: usize) {
        if written % MAX_SUM_TERMS == 0 {
            if let Some(a) = acc.take() {
                *acc = Some(self.bind(a));
            }
        }
    }

    /// The factors of `mag * t` when it is a product that can be fused into a sum: the
    /// literal (unless 1) and the operand, or the factors of an inline product.
    fn product_parts(&mut self, t: Id, mag: f64) -> Option<Vec<Expr>> {
        let inline_factors = match self.g.node(t) {
            Node::Mul(fs, _) if self.names[t.index()].is_none() => {
                let has_inv =
                    fs.iter().any(|(f, _)| matches!(self.g.node(*f), Node::Inv(_)) && self.names[f.index()].is_none());
                if has_inv {
                    return if mag == 1.0 { None } else { Some(vec![self.float(mag), self.factor(t)]) };
                }
                Some(fs.clone())
            }
            _ => None,
        };
        let mut parts = Vec::new();
        if mag != 1.0 {
            parts.push(self.float(mag));
        }
        match inline_factors {
            Some(fs) => {
                for (f, p) in fs.iter() {
                    let operand = self.factor(*f);
                    for _ in 0..*p {
                        parts.push(operand.clone());
                    }
                }
            }
            None if mag == 1.0 => return None,
            None => parts.push(self.factor(t)),
        }
        Some(parts)
    }
}

/// An input or an atom as an expression: one index or none is an atom keyed by its text; two
/// indices (the base's orientation, a frame's wrench) are neither limb's.
fn var(v: Var, positions: Positions) -> Expr {
    let tokens = var_tokens(v, positions);
    match v {
        Var::Rotation(_) => Expr::other(tokens),
        Var::Wrench(f, _) if f != crate::sym::TIP => Expr::other(tokens),
        _ => Expr::input(v, tokens),
    }
}

fn var_tokens(v: Var, positions: Positions) -> TokenStream {
    let (param, j) = match v {
        Var::Q(j) => {
            let idx = Literal::usize_unsuffixed(positions.index(j));
            return quote!(q[#idx]);
        }
        Var::Qd(j) => (Arg::Qd, j),
        Var::Qdd(j) => (Arg::Qdd, j),
        Var::Tau(j) => (Arg::Tau, j),
        Var::Sin(j) => {
            let s = format_ident!("s{}", j + 1);
            return quote!(#s);
        }
        Var::Cos(j) => {
            let c = format_ident!("c{}", j + 1);
            return quote!(#c);
        }
        // A parameter read at run time, `p[k]`.
        Var::Param(k) => {
            let idx = Literal::usize_unsuffixed(k as usize);
            return quote!(p[#idx]);
        }
        // Gravity in the base frame, bound by a floating base's prologue.
        Var::Gravity(k) => {
            let k = Literal::usize_unsuffixed(usize::from(k));
            return quote!(gravity_base[#k]);
        }
        // The base's orientation, bound by a floating base's prologue.
        Var::Rotation(k) => {
            let (r, c) = (Literal::usize_unsuffixed(usize::from(k / 3)), Literal::usize_unsuffixed(usize::from(k % 3)));
            return quote!(rotation[#r][#c]);
        }
        // An external wrench's component: `w[k]` at the tip, `w[f][k]` on frame f.
        Var::Wrench(f, k) => {
            let k = Literal::usize_unsuffixed(usize::from(k));
            if f == crate::sym::TIP {
                return quote!(w[#k]);
            }
            let f = Literal::usize_unsuffixed(usize::from(f));
            return quote!(w[#f][#k]);
        }
    };
    let name = format_ident!("{}", param.name());
    let idx = Literal::usize_unsuffixed(j as usize);
    quote!(#name[#idx])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::Scalar;
    use crate::sym::Mode;

    /// The body of `roots` as a formatted function, for snapshots.
    fn written(g: &Graph, roots: &[Id]) -> String {
        let b = body(g, roots, Positions::Joints, &mut Constants::in_place(Scalar::F64));
        let (stmts, results) = (&b.stmts(), &b.results);
        let file: syn::File = syn::parse2(quote! {
            fn f(q: &[f64; 2], qd: &[f64; 2], qdd: &[f64; 2]) -> [f64; 2] {
                #(#stmts)*
                [#(#results),*]
            }
        })
        .expect("valid Rust");
        format!("// {}\n{}", b.ops, prettyplease::unparse(&file))
    }

    #[test]
    fn products_join_sums_as_fused_multiply_adds() {
        // tau = 2 q1 qdd1 + qd1 qd2 - 0.5: the products fold into fma, the constant first.
        let mut g = Graph::new(vec![0.0; 2]);
        let (q, qd1, qd2, qdd) = (g.var(Var::Q(0)), g.var(Var::Qd(0)), g.var(Var::Qd(1)), g.var(Var::Qdd(0)));
        let a = g.product([q, qdd]);
        let b = g.product([qd1, qd2]);
        let e = g.linear([(a, 2.0), (b, 1.0)], -0.5);
        let zero = g.zero();
        insta::assert_snapshot!(written(&g, &[e, zero]));
    }

    /// `k a + k b` is written `k (a + b)`: one multiplication where the distributed sum takes
    /// two, and none more where `a + b` is already a value of the body.
    #[test]
    fn shared_coefficients_are_multiplied_once() {
        let mut g = Graph::new(vec![0.0; 2]);
        let (a, b, c) = (g.var(Var::Qd(0)), g.var(Var::Qd(1)), g.var(Var::Qdd(0)));
        let spread = g.in_mode(Mode::RECURSIVE, |g| g.linear([(a, 2.5), (b, -2.5), (c, 1.0)], 0.0));
        let ops = body(&g, &[spread, g.zero()], Positions::Joints, &mut Constants::in_place(Scalar::F64)).ops;
        assert_eq!((ops.mul, ops.add + ops.sub), (1, 2), "{ops}");
        // With a - b a value of its own written before the sum (bound: two products read it,
        // and the sum reads one of them), the factored sum reads it: three multiplications,
        // the subtraction that binds it and one addition. (A value the body writes only later
        // is not waited for: the inner sum is then written out.)
        let diff = g.in_mode(Mode::RECURSIVE, |g| g.sub(a, b));
        let (x, y) = g.in_mode(Mode::RECURSIVE, |g| (g.mul(diff, c), g.mul(diff, a)));
        let after = g.in_mode(Mode::RECURSIVE, |g| g.linear([(a, 2.5), (b, -2.5), (x, 1.0)], 0.0));
        let ops = body(&g, &[after, y], Positions::Joints, &mut Constants::in_place(Scalar::F64)).ops;
        assert_eq!((ops.mul, ops.add + ops.sub), (3, 2), "{ops}\n{}", written(&g, &[after, y]));
    }

    #[test]
    fn shared_values_are_bound_once_and_angles_batched() {
        // (s1 c2 + c1 s2) appears in both results: one `let`; the sines and cosines of both
        // joints come from one sin_cos call, the offset of joint 2 inside it.
        let mut g = Graph::new(vec![0.0, 0.25]);
        let (s1, c1, s2, c2) = (g.var(Var::Sin(0)), g.var(Var::Cos(0)), g.var(Var::Sin(1)), g.var(Var::Cos(1)));
        let shared = g.in_mode(Mode::RECURSIVE, |g| {
            let x = g.mul(s1, c2);
            let y = g.mul(c1, s2);
            g.add(x, y)
        });
        let (qd1, qd2) = (g.var(Var::Qd(0)), g.var(Var::Qd(1)));
        let (r1, r2) = g.in_mode(Mode::RECURSIVE, |g| (g.mul(shared, qd1), g.mul(shared, qd2)));
        insta::assert_snapshot!(written(&g, &[r1, r2]));
    }

    #[test]
    fn negative_openings_cost_no_negation() {
        // 0.5 - q1 - qd1: the constant opens the sum; qd1 qd2 - q1: the negated term is the
        // fma's addend (an fmsub). Neither needs a negation of its own.
        let mut g = Graph::new(vec![0.0; 2]);
        let (q, qd1, qd2) = (g.var(Var::Q(0)), g.var(Var::Qd(0)), g.var(Var::Qd(1)));
        let a = g.linear([(q, -1.0), (qd1, -1.0)], 0.5);
        let p = g.product([qd1, qd2]);
        let b = g.linear([(q, -1.0), (p, 1.0)], 0.0);
        let w = body(&g, &[a, b], Positions::Joints, &mut Constants::in_place(Scalar::F64));
        let text = w.stmts().iter().chain(&w.results).map(|r| r.to_string()).collect::<Vec<_>>().join("; ");
        assert!(text.contains("0.5 - q [0] - qd [0]"), "{text}");
        assert!(text.contains("fma (qd [0] , qd [1] , - q [0])"), "{text}");
        assert_eq!((w.ops.neg, w.ops.add, w.ops.sub, w.ops.mul, w.ops.fma), (0, 0, 3, 1, 1), "{text}");
        // A negated product's addend keeps its negation: -(qd1 qd2) - q1.
        let n = g.linear([(q, -1.0), (p, -1.0)], 0.0);
        assert_eq!(body(&g, &[n], Positions::Joints, &mut Constants::in_place(Scalar::F64)).ops.neg, 1);
    }

    #[test]
    fn coulomb_friction_and_division() {
        let mut g = Graph::new(vec![0.0; 2]);
        let (qd, q) = (g.var(Var::Qd(1)), g.var(Var::Q(0)));
        let b = g.coulomb(qd, 0.4, -0.3);
        let den = g.linear([(q, 1.0)], 2.0);
        let inv = g.inv(den);
        let r = g.mul(qd, inv);
        insta::assert_snapshot!(written(&g, &[b, r]));
    }
}
