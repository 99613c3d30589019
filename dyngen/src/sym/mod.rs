//! The expression graph: a hash-consed arena of canonical nodes.
//!
//! Nodes live in one `Vec`, children before parents, and equal nodes are stored once, so
//! equality is an id comparison and common subexpressions are shared from the start (the
//! egg `RecExpr` idea). Every constructor canonicalises: constants fold, exact zeros and
//! ones vanish, sums collect like terms with sorted operands, products merge powers, and
//! `X cos^2 q + X sin^2 q` collapses to `X`. Products of small sums are distributed when the
//! result stays below [`Mode::expand_limit`] terms, which is where trigonometric identities
//! show up; larger products are kept factored, so nothing is ever expanded as a tree.
//!
//! With [`Mode::flatten`] off, sums and products that already exist stay single operands of
//! the sums and products built on them: the graph then mirrors a numeric recursion's reuse of
//! its intermediate values, at the price of canonical equality (`a + (b + c)` and `(a + b) + c`
//! are different nodes). The constructors still fold constants and drop exact zeros.
//!
//! The mode is an argument of a construction, [`Graph::in_mode`], never a setting left behind.

mod diff;
mod eval;
pub mod nearest;
pub mod poly;

pub use diff::Wrt;
pub use eval::{Env, Evaluator};
pub use nearest::{Nearest, SAME};

use std::collections::{BTreeMap, HashMap};

/// A set of joints, bit j for joint j: [`crate::robot::MAX_JOINTS`] fits in it.
pub type Mask = u128;

/// A node's index in its graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(u32);

impl Id {
    /// The index into the node arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An f64 that can be hashed: its bits, with -0.0 stored as 0.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Coef(u64);

impl Coef {
    /// Wraps a value. Inputs are validated finite, but products of extreme ones can overflow;
    /// such constants are kept and reported by [`crate::Model::check_regular`].
    pub fn new(v: f64) -> Coef {
        Coef(if v == 0.0 { 0 } else { v.to_bits() })
    }
    /// The value.
    pub fn get(self) -> f64 {
        f64::from_bits(self.0)
    }
}

/// The inputs an expression can depend on. Joints are 0-based here.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Var {
    /// Joint position q_j.
    Q(u8),
    /// Joint velocity.
    Qd(u8),
    /// Joint acceleration.
    Qdd(u8),
    /// Joint torque or force.
    Tau(u8),
    /// sin(q_j + offset_j), one atom per revolute joint.
    Sin(u8),
    /// cos(q_j + offset_j).
    Cos(u8),
    /// A parameter of the model (a named value of the robot file, in a symbolic model): a
    /// constant that stays a symbol.
    Param(u16),
    /// Component k (force, then torque) of the external wrench on frame f, `Wrench(f, k)`; the
    /// tip's on a chain without named frames is `Wrench(TIP, k)`.
    Wrench(u8, u8),
    /// Component k of gravity in the base frame: a floating base's input, which the
    /// orientation enters the dynamics through alone.
    Gravity(u8),
    /// Entry `3 r + c` of a floating base's orientation R (base to world, row r, column c): an
    /// input of what the world sees, the frames and the centroidal quantities.
    Rotation(u8),
}

/// The frame index of the tip's external wrench ([`Var::Wrench`]).
pub const TIP: u8 = u8::MAX;

/// One canonical node.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant.
    Const(Coef),
    /// An input.
    Var(Var),
    /// `constant + sum coef_k * term_k`: at least two parts, terms sorted by id and distinct,
    /// no term is a constant or a product with a coefficient other than 1, and (when built
    /// with [`Mode::flatten`] on) none is a sum.
    Add(Box<[(Id, Coef)]>, Coef),
    /// `coef * prod factor_k ^ power_k`: factors sorted and distinct, none a constant, and
    /// (with [`Mode::flatten`] on) none a product.
    Mul(Box<[(Id, u32)]>, Coef),
    /// `1 / x`, kept opaque.
    Inv(Id),
    /// Coulomb friction of a velocity: `plus` if x > 0, `minus` if x < 0, else 0.
    Coulomb(Id, Coef, Coef),
    /// `tanh x`, kept opaque: Coulomb friction's smooth form.
    Tanh(Id),
    /// `|x|`, kept opaque: the size of a gear ratio given as a symbol.
    Abs(Id),
    /// `sin x` of an expression, kept opaque: a coupled joint's `sin(m q)` for a multiplier other
    /// than 1 or -1 (a coordinate's own sine is the atom `Var::Sin`).
    Sin(Id),
    /// `cos x` of an expression, as [`Node::Sin`].
    Cos(Id),
}

/// The arena. See the module documentation.
#[derive(Clone, Debug)]
pub struct Graph {
    nodes: Vec<Node>,
    memo: HashMap<Node, Id>,
    /// Bit j set when a node depends on q_j.
    deps: Vec<Mask>,
    /// Bit j set when a node depends on qd_j.
    velocity_deps: Vec<Mask>,
    diff_memo: HashMap<(Id, Wrt), Id>,
    rate_memo: HashMap<Id, Id>,
    angle_offsets: Vec<f64>,
    mode: Mode,
    /// The coefficients met, each to the one that stands for it ([`Graph::canonical`]).
    coefs: Nearest,
}

/// How the constructors canonicalise, for one construction ([`Graph::in_mode`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mode {
    /// Whether sums are opened into the sums they are terms of, and products into products
    /// (the canonical form). Off, an existing sum or product stays one operand, so a value
    /// computed once is reused as it is: what a numeric recursion wants.
    pub flatten: bool,
    /// Products of sums are distributed when they give at most this many terms.
    pub expand_limit: usize,
}

impl Mode {
    /// Canonical sums and products, nothing distributed: the graph's default.
    pub const CANONICAL: Mode = Mode { flatten: true, expand_limit: DEFAULT_EXPAND_LIMIT };
    /// Existing sums and products kept as operands, nothing distributed: for recursions.
    pub const RECURSIVE: Mode = Mode { flatten: false, expand_limit: DEFAULT_EXPAND_LIMIT };

    /// The same mode, distributing products of sums up to `limit` terms.
    pub const fn expanding(self, limit: usize) -> Mode {
        Mode { expand_limit: limit, ..self }
    }
}

/// A sum of coefficients this small relative to the sum of their magnitudes is rounding
/// noise of an exact cancellation, and becomes 0.
const CANCELLATION: f64 = 1e-13;

/// The default of [`Mode::expand_limit`]: distribution off. Measured on the six robots of
/// `robots/`, distributing products of sums cost more operations than the identities it
/// exposed saved (the Pythagorean rule still applies wherever products of atoms meet in a sum).
pub const DEFAULT_EXPAND_LIMIT: usize = 1;

impl Graph {
    /// An empty graph for a robot whose revolute atoms are `sin(q_j + offsets[j])`.
    pub fn new(angle_offsets: Vec<f64>) -> Graph {
        let mut g = Graph {
            nodes: Vec::new(),
            memo: HashMap::new(),
            deps: Vec::new(),
            velocity_deps: Vec::new(),
            diff_memo: HashMap::new(),
            rate_memo: HashMap::new(),
            angle_offsets,
            mode: Mode::CANONICAL,
            coefs: Nearest::default(),
        };
        g.constant(0.0);
        g.constant(1.0);
        // Simple values stand for their neighbours, whichever is met first.
        for v in [1.0, 2.0, 0.5, 0.25, 4.0] {
            g.canonical(v);
            g.canonical(-v);
        }
        g
    }

    /// Runs a construction with the constructors in `mode`, and restores the mode after it.
    pub fn in_mode<T>(&mut self, mode: Mode, build: impl FnOnce(&mut Graph) -> T) -> T {
        let saved = std::mem::replace(&mut self.mode, mode);
        let out = build(self);
        self.mode = saved;
        out
    }

    /// The mode the constructors are in.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the graph has no nodes (never true: 0 and 1 are always there).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id.index()]
    }

    /// The offset inside sin/cos of joint j.
    pub fn angle_offset(&self, joint: u8) -> f64 {
        self.angle_offsets.get(joint as usize).copied().unwrap_or(0.0)
    }

    /// The joints (bit j for q_j) an expression depends on.
    pub fn deps(&self, id: Id) -> Mask {
        self.deps[id.index()]
    }

    /// The joint velocities (bit j for qd_j) an expression depends on.
    pub fn velocity_deps(&self, id: Id) -> Mask {
        self.velocity_deps[id.index()]
    }

    /// The value of a constant node.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(c) => Some(c.get()),
            _ => None,
        }
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let deps = match &node {
            Node::Const(_) => 0,
            Node::Var(Var::Q(j) | Var::Sin(j) | Var::Cos(j)) => 1 << j,
            Node::Var(_) => 0,
            Node::Add(terms, _) => terms.iter().fold(0, |m, (t, _)| m | self.deps[t.index()]),
            Node::Mul(factors, _) => factors.iter().fold(0, |m, (f, _)| m | self.deps[f.index()]),
            Node::Inv(x) | Node::Coulomb(x, ..) | Node::Tanh(x) | Node::Abs(x) | Node::Sin(x) | Node::Cos(x) => {
                self.deps[x.index()]
            }
        };
        let velocity_deps = match &node {
            Node::Var(Var::Qd(j)) => 1 << j,
            _ => children(&node).fold(0, |m, c| m | self.velocity_deps[c.index()]),
        };
        let id = Id(u32::try_from(self.nodes.len()).expect("expression graph exceeds 2^32 nodes"));
        debug_assert!(children(&node).all(|c| c < id), "children must precede parents");
        self.nodes.push(node.clone());
        self.deps.push(deps);
        self.velocity_deps.push(velocity_deps);
        self.memo.insert(node, id);
        id
    }

    /// A constant.
    pub fn constant(&mut self, v: f64) -> Id {
        let v = self.canonical(v);
        self.intern(Node::Const(Coef::new(v)))
    }

    /// The value that stands for `v` in the graph's nodes: the first value met within
    /// [`SAME`] of it, relative (the nearest where there are two), else `v` itself. One
    /// quantity reached by two computations differs by roundings that move with the robot's
    /// numbers; kept apart, the two values would make two nodes at one value of a mass and one
    /// node at another (where they happen to round alike), and the emitted functions would
    /// change their statements, not only their constants, when a mass is edited.
    pub fn canonical(&mut self, v: f64) -> f64 {
        self.coefs.of(v)
    }

    /// 0.
    pub fn zero(&self) -> Id {
        Id(0)
    }

    /// 1.
    pub fn one(&self) -> Id {
        Id(1)
    }

    /// An input.
    pub fn var(&mut self, v: Var) -> Id {
        self.intern(Node::Var(v))
    }

    /// `a + b`.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        self.linear([(a, 1.0), (b, 1.0)], 0.0)
    }

    /// `a - b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        self.linear([(a, 1.0), (b, -1.0)], 0.0)
    }

    /// `-a`.
    pub fn neg(&mut self, a: Id) -> Id {
        self.scale(a, -1.0)
    }

    /// `c * a`.
    pub fn scale(&mut self, a: Id, c: f64) -> Id {
        self.linear([(a, c)], 0.0)
    }

    /// The sum of many expressions.
    pub fn sum(&mut self, items: impl IntoIterator<Item = Id>) -> Id {
        self.linear(items.into_iter().map(|i| (i, 1.0)), 0.0)
    }

    /// `constant + sum c_k x_k`, canonicalised.
    pub fn linear(&mut self, items: impl IntoIterator<Item = (Id, f64)>, constant: f64) -> Id {
        // Each coefficient is summed with the magnitude of its parts, so that a cancellation
        // down to rounding noise (0.002 - 0.001 - 0.001 = 2e-19) becomes an exact zero.
        let mut constant = (constant, constant.abs());
        let mut sums: BTreeMap<Id, (f64, f64)> = BTreeMap::new();
        let add = |acc: &mut (f64, f64), v: f64| {
            acc.0 += v;
            acc.1 += v.abs();
        };
        let mut work: Vec<(Id, f64)> = items.into_iter().collect();
        while let Some((id, c)) = work.pop() {
            if c == 0.0 {
                continue;
            }
            match self.node(id) {
                Node::Const(v) => add(&mut constant, c * v.get()),
                Node::Add(ts, k) if self.mode.flatten => {
                    add(&mut constant, c * k.get());
                    for (t, ct) in ts.iter() {
                        add(sums.entry(*t).or_insert((0.0, 0.0)), c * ct.get());
                    }
                }
                Node::Mul(fs, k) if k.get() != 1.0 => {
                    let k = k.get();
                    let unit = self.monomial(fs.to_vec(), 1.0);
                    // The unit part may itself be a sum (k * (a + b)): open it on the next round.
                    work.push((unit, c * k));
                }
                _ => add(sums.entry(id).or_insert((0.0, 0.0)), c),
            }
        }
        let snap = |(sum, mag): (f64, f64)| if sum.abs() <= CANCELLATION * mag { 0.0 } else { sum };
        let mut constant = snap(constant);
        let mut terms: BTreeMap<Id, f64> = sums.into_iter().map(|(t, acc)| (t, snap(acc))).collect();
        terms.retain(|_, c| *c != 0.0);
        constant += self.pythagoras(&mut terms);
        let constant = self.canonical(constant);
        for c in terms.values_mut() {
            *c = self.canonical(*c);
        }
        match (terms.len(), constant) {
            (0, _) => self.constant(constant),
            (1, 0.0) => {
                let (&t, &c) = terms.iter().next().expect("one term");
                self.scaled_term(t, c)
            }
            _ => {
                let terms: Box<[(Id, Coef)]> = terms.into_iter().map(|(t, c)| (t, Coef::new(c))).collect();
                self.intern(Node::Add(terms, Coef::new(constant)))
            }
        }
    }

    /// `c * t` for a term of a sum (never a constant, a sum or a scaled product).
    fn scaled_term(&mut self, t: Id, c: f64) -> Id {
        if c == 1.0 {
            return t;
        }
        match self.node(t).clone() {
            Node::Mul(fs, _) => self.monomial(fs.to_vec(), c),
            _ => self.intern(Node::Mul(Box::new([(t, 1)]), Coef::new(c))),
        }
    }

    /// Applies `a X cos^2 + b X sin^2 = a X + (b - a) X sin^2` wherever both terms are present.
    /// Returns the constant that appears when X = 1.
    fn pythagoras(&mut self, terms: &mut BTreeMap<Id, f64>) -> f64 {
        let mut constant = 0.0;
        loop {
            let mut rewrite = None;
            'search: for (&t, &a) in terms.iter() {
                let Node::Mul(fs, _) = self.node(t) else {
                    continue;
                };
                for (k, &(f, p)) in fs.iter().enumerate() {
                    let Node::Var(Var::Cos(j)) = *self.node(f) else {
                        continue;
                    };
                    if p < 2 {
                        continue;
                    }
                    let Some(&sin) = self.memo.get(&Node::Var(Var::Sin(j))) else {
                        continue;
                    };
                    let mut rest = fs.to_vec();
                    rest[k].1 -= 2;
                    let mut partner = rest.clone();
                    match partner.iter_mut().find(|(g, _)| *g == sin) {
                        Some(entry) => entry.1 += 2,
                        None => partner.push((sin, 2)),
                    }
                    let Some(partner) = self.lookup_monomial(partner) else {
                        continue;
                    };
                    if let Some(&b) = terms.get(&partner) {
                        rewrite = Some((t, a, rest, partner, b));
                        break 'search;
                    }
                }
            }
            let Some((t, a, rest, partner, b)) = rewrite else {
                return constant;
            };
            terms.remove(&t);
            *terms.get_mut(&partner).expect("partner present") = b - a;
            let x = self.monomial(rest, 1.0);
            if x == self.one() {
                constant += a;
            } else {
                *terms.entry(x).or_insert(0.0) += a;
            }
            terms.retain(|_, c| *c != 0.0);
        }
    }

    /// The node of the sum `sum c_k x_k` (no constant, coefficients exact), if the graph holds
    /// one: terms as [`Graph::linear`] keeps them, none a constant, a sum or a scaled product.
    pub fn find_sum(&self, terms: &[(Id, f64)]) -> Option<Id> {
        let mut terms: Vec<(Id, Coef)> = terms.iter().map(|&(t, c)| (t, Coef::new(c))).collect();
        terms.sort_by_key(|(t, _)| *t);
        self.memo.get(&Node::Add(terms.into_boxed_slice(), Coef::new(0.0))).copied()
    }

    fn lookup_monomial(&self, mut factors: Vec<(Id, u32)>) -> Option<Id> {
        factors.retain(|(_, p)| *p > 0);
        factors.sort();
        match factors.as_slice() {
            [] => Some(self.one()),
            [(f, 1)] => Some(*f),
            _ => self.memo.get(&Node::Mul(factors.into_boxed_slice(), Coef::new(1.0))).copied(),
        }
    }

    /// `coef * prod f^p` for factors that are neither constants nor products.
    fn monomial(&mut self, mut factors: Vec<(Id, u32)>, coef: f64) -> Id {
        let coef = self.canonical(coef);
        factors.retain(|(_, p)| *p > 0);
        factors.sort();
        debug_assert!(factors.windows(2).all(|w| w[0].0 != w[1].0));
        match (factors.as_slice(), coef) {
            (_, 0.0) => self.zero(),
            ([], _) => self.constant(coef),
            ([(f, 1)], 1.0) => *f,
            _ => self.intern(Node::Mul(factors.into_boxed_slice(), Coef::new(coef))),
        }
    }

    /// `a * b`.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        self.product([a, b])
    }

    /// The product of many expressions, canonicalised, with small sums distributed.
    pub fn product(&mut self, items: impl IntoIterator<Item = Id>) -> Id {
        let (coef, factors) = self.collect_factors(items);
        if coef == 0.0 {
            return self.zero();
        }
        // c * (a + b) is the sum c a + c b: one canonical form for scaled sums.
        if let [(f, 1)] = factors.as_slice() {
            if matches!(self.node(*f), Node::Add(..)) {
                return self.linear([(*f, coef)], 0.0);
            }
        }
        // Sizes of the sums among the factors, counting a constant as a term.
        let mut combos = 1usize;
        let mut has_sum = false;
        for (f, p) in &factors {
            if let Node::Add(ts, k) = self.node(*f) {
                has_sum = true;
                let n = ts.len() + usize::from(k.get() != 0.0);
                for _ in 0..*p {
                    combos = combos.saturating_mul(n);
                }
            }
        }
        // Distributing only pays when factors share a joint: then sin^2 + cos^2 can meet.
        let mut shared = false;
        let mut seen: Mask = 0;
        for (f, p) in &factors {
            let d = self.deps(*f);
            shared |= seen & d != 0 || (*p > 1 && d != 0);
            seen |= d;
        }
        if !has_sum || !shared || combos > self.mode.expand_limit {
            return self.monomial(factors, coef);
        }
        // Distribute: start from the monomial part, multiply in each sum term by term.
        let mut partial: Vec<(Vec<(Id, u32)>, f64)> = vec![(Vec::new(), coef)];
        for (f, p) in factors {
            let node = self.node(f).clone();
            match node {
                Node::Add(ts, k) => {
                    for _ in 0..p {
                        let mut next = Vec::with_capacity(partial.len() * (ts.len() + 1));
                        for (fs, c) in &partial {
                            if k.get() != 0.0 {
                                next.push((fs.clone(), c * k.get()));
                            }
                            for (t, ct) in ts.iter() {
                                let mut g = fs.clone();
                                self.push_factor(&mut g, *t, 1);
                                next.push((g, c * ct.get()));
                            }
                        }
                        partial = next;
                    }
                }
                _ => {
                    for (fs, _) in &mut partial {
                        self.push_factor(fs, f, p);
                    }
                }
            }
        }
        let terms: Vec<(Id, f64)> = partial.into_iter().map(|(fs, c)| (self.monomial(fs, 1.0), c)).collect();
        self.linear(terms, 0.0)
    }

    /// Adds `f^p` to a factor list, opening up products (terms of sums are unit products or atoms).
    fn push_factor(&self, fs: &mut Vec<(Id, u32)>, f: Id, p: u32) {
        let put = |fs: &mut Vec<(Id, u32)>, f: Id, p: u32| match fs.iter_mut().find(|(g, _)| *g == f) {
            Some(e) => e.1 += p,
            None => fs.push((f, p)),
        };
        match self.node(f) {
            Node::Mul(inner, k) if self.mode.flatten => {
                debug_assert_eq!(k.get(), 1.0);
                for (g, q) in inner.iter() {
                    put(fs, *g, q * p);
                }
            }
            _ => put(fs, f, p),
        }
    }

    fn collect_factors(&mut self, items: impl IntoIterator<Item = Id>) -> (f64, Vec<(Id, u32)>) {
        let mut coef = 1.0;
        let mut factors: Vec<(Id, u32)> = Vec::new();
        for id in items {
            match self.node(id) {
                Node::Const(v) => coef *= v.get(),
                Node::Mul(fs, k) if self.mode.flatten || k.get() != 1.0 => {
                    coef *= k.get();
                    let fs = fs.clone();
                    if self.mode.flatten {
                        for (f, p) in fs.iter() {
                            self.push_factor(&mut factors, *f, *p);
                        }
                    } else {
                        let unit = self.monomial(fs.to_vec(), 1.0);
                        self.push_factor(&mut factors, unit, 1);
                    }
                }
                _ => self.push_factor(&mut factors, id, 1),
            }
        }
        (coef, factors)
    }

    /// `1 / x`.
    pub fn inv(&mut self, x: Id) -> Id {
        match self.node(x) {
            // 1/0 stays a node: the model is singular there, which the regularity check reports.
            Node::Const(v) if v.get() != 0.0 => {
                let v = v.get();
                self.constant(1.0 / v)
            }
            _ => self.intern(Node::Inv(x)),
        }
    }

    /// Coulomb friction levels of a velocity: `plus` for x > 0, `minus` for x < 0, 0 at 0.
    pub fn coulomb(&mut self, x: Id, plus: f64, minus: f64) -> Id {
        if plus == 0.0 && minus == 0.0 {
            return self.zero();
        }
        let (plus, minus) = (self.canonical(plus), self.canonical(minus));
        self.intern(Node::Coulomb(x, Coef::new(plus), Coef::new(minus)))
    }

    /// `sin x` (a constant folds).
    pub fn sin(&mut self, x: Id) -> Id {
        match self.node(x) {
            Node::Const(v) => {
                let v = v.get().sin();
                self.constant(v)
            }
            _ => self.intern(Node::Sin(x)),
        }
    }

    /// `cos x` (a constant folds).
    pub fn cos(&mut self, x: Id) -> Id {
        match self.node(x) {
            Node::Const(v) => {
                let v = v.get().cos();
                self.constant(v)
            }
            _ => self.intern(Node::Cos(x)),
        }
    }

    /// `tanh x`.
    pub fn tanh(&mut self, x: Id) -> Id {
        match self.node(x) {
            Node::Const(v) if v.get() == 0.0 => self.zero(),
            _ => self.intern(Node::Tanh(x)),
        }
    }

    /// `|x|`; `|k y| = |k| |y|` for a constant factor k.
    pub fn abs(&mut self, x: Id) -> Id {
        match self.node(x).clone() {
            Node::Const(v) => {
                let v = v.get().abs();
                self.constant(v)
            }
            Node::Mul(factors, k) if k.get() != 1.0 => {
                let items: Vec<Id> = factors.iter().flat_map(|&(f, p)| std::iter::repeat_n(f, p as usize)).collect();
                let rest = self.product(items);
                let size = self.intern(Node::Abs(rest));
                self.scale(size, k.get().abs())
            }
            _ => self.intern(Node::Abs(x)),
        }
    }

    /// Every node reachable from `roots`, in ascending id order (children first).
    pub fn reachable(&self, roots: &[Id]) -> Vec<Id> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            stack.extend(children(self.node(id)));
        }
        seen.iter().enumerate().filter(|(_, s)| **s).map(|(i, _)| Id(i as u32)).collect()
    }
}

/// The children of a node.
pub fn children(node: &Node) -> impl Iterator<Item = Id> + '_ {
    let terms = match node {
        Node::Add(ts, _) => &ts[..],
        _ => &[],
    };
    let factors = match node {
        Node::Mul(fs, _) => &fs[..],
        _ => &[],
    };
    let single = match node {
        Node::Inv(x) | Node::Coulomb(x, ..) | Node::Tanh(x) | Node::Abs(x) | Node::Sin(x) | Node::Cos(x) => Some(*x),
        _ => None,
    };
    terms.iter().map(|(t, _)| *t).chain(factors.iter().map(|(f, _)| *f)).chain(single)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_consing_and_folding() {
        let mut g = Graph::new(vec![0.0; 2]);
        let x = g.var(Var::Q(0));
        let y = g.var(Var::Q(1));
        let a = g.add(x, y);
        let b = g.add(y, x);
        assert_eq!(a, b, "commutative operands are sorted");
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let six = g.mul(two, three);
        assert_eq!(g.as_const(six), Some(6.0));
        let z = g.sub(a, b);
        assert_eq!(z, g.zero());
        let x2 = g.add(x, x);
        assert_eq!(x2, g.scale(x, 2.0));
        let one = g.one();
        assert_eq!(g.mul(x, one), x);
        let zero = g.zero();
        assert_eq!(g.mul(x, zero), zero);
        let sq = g.product([x, x]);
        assert_eq!(g.mul(x, x), sq);
    }

    #[test]
    fn pythagoras_applies() {
        let mut g = Graph::new(vec![0.0; 2]);
        let s = g.var(Var::Sin(0));
        let c = g.var(Var::Cos(0));
        let x = g.var(Var::Q(1));
        let s2 = g.product([s, s]);
        let c2 = g.product([c, c]);
        let sum = g.add(s2, c2);
        assert_eq!(g.as_const(sum), Some(1.0));
        // 3 x c^2 + 3 x s^2 = 3 x
        let t1 = g.product([x, c, c]);
        let t2 = g.product([x, s, s]);
        let e = g.linear([(t1, 3.0), (t2, 3.0)], 0.0);
        let x3 = g.scale(x, 3.0);
        assert_eq!(e, x3);
        // With distribution on, (c + s)^2 expands to 1 + 2 s c.
        let cs = g.add(c, s);
        let sq = g.in_mode(Mode::CANONICAL.expanding(4), |g| g.mul(cs, cs));
        let sc = g.mul(s, c);
        let expect = g.linear([(sc, 2.0)], 1.0);
        assert_eq!(sq, expect);
    }
}
