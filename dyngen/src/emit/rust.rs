//! Rust emission: straight-line, allocation-free functions over fixed-size arrays.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::program::{Ops, Schedule, schedule};
use crate::sym::{Graph, Id, Node, Var};

/// The inputs a function takes, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// `q`
    Q,
    /// `qd`
    Qd,
    /// `qdd`
    Qdd,
    /// `tau`
    Tau,
}

impl Param {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Param::Q => "q",
            Param::Qd => "qd",
            Param::Qdd => "qdd",
            Param::Tau => "tau",
        }
    }
    fn slot(self) -> usize {
        self as usize
    }
}

/// A function body: its statements, its result expressions and what it costs.
pub struct Body {
    /// `let` statements.
    pub stmts: Vec<TokenStream>,
    /// One expression per root.
    pub results: Vec<TokenStream>,
    /// Operation counts.
    pub ops: Ops,
    /// Which parameters the body reads.
    pub reads: [bool; 4],
}

struct Writer<'g> {
    g: &'g Graph,
    plan: Schedule,
    names: Vec<Option<TokenStream>>,
    ops: Ops,
    /// Statements written so far, partial sums among them.
    stmts: Vec<TokenStream>,
    partials: usize,
}

/// Sums longer than this are split into running partial sums: rustc's recursion over a long
/// chain of `+` can overflow its stack.
const MAX_SUM_TERMS: usize = 24;

/// Writes the body that evaluates `roots`.
pub fn body(g: &Graph, roots: &[Id]) -> Body {
    let plan = schedule(g, roots);
    let mut w = Writer { g, names: vec![None; g.len()], ops: Ops::default(), plan, stmts: Vec::new(), partials: 0 };
    for &(j, sin, cos) in &w.plan.atoms.clone() {
        let (s, c) = (format_ident!("s{}", j + 1), format_ident!("c{}", j + 1));
        let idx = Literal::usize_unsuffixed(j as usize);
        let offset = g.angle_offset(j);
        let arg = if offset == 0.0 {
            quote!(q[#idx])
        } else {
            w.ops.add += 1;
            let lit = float(offset.abs());
            if offset > 0.0 { quote!((q[#idx] + #lit)) } else { quote!((q[#idx] - #lit)) }
        };
        w.ops.sin += u32::from(sin);
        w.ops.cos += u32::from(cos);
        w.stmts.push(match (sin, cos) {
            (true, true) => quote!(let (#s, #c) = #arg.sin_cos();),
            (true, false) => quote!(let #s = #arg.sin();),
            _ => quote!(let #c = #arg.cos();),
        });
    }
    for (n, &id) in w.plan.bound.clone().iter().enumerate() {
        let name = format_ident!("t{}", n + 1);
        let expr = w.expr(id);
        w.stmts.push(quote!(let #name = #expr;));
        w.names[id.index()] = Some(quote!(#name));
    }
    let results = roots.iter().map(|&r| w.operand(r)).collect();
    let reads = w.plan.reads.map(|m| m != 0);
    Body { stmts: w.stmts, results, ops: w.ops, reads }
}

/// A float literal that reads back to the same f64 (shortest round-trip form).
pub fn float(v: f64) -> TokenStream {
    if v.is_nan() {
        return quote!(f64::NAN);
    }
    if v.is_infinite() {
        return if v > 0.0 { quote!(f64::INFINITY) } else { quote!((-f64::INFINITY)) };
    }
    let text = format!("{v:?}");
    let lit: Literal = text.parse().expect("f64 Debug output is a valid literal");
    quote!(#lit)
}

impl Writer<'_> {
    /// A node as an operand: its name, an input, a literal, or its inline expression.
    fn operand(&mut self, id: Id) -> TokenStream {
        if let Some(name) = &self.names[id.index()] {
            return name.clone();
        }
        match self.g.node(id) {
            Node::Const(c) => signed(c.get()),
            Node::Var(v) => var(*v),
            _ => {
                debug_assert!(!self.plan.is_bound[id.index()], "bound nodes are named before use");
                self.expr(id)
            }
        }
    }

    /// An operand placed next to `*`: sums get parentheses.
    fn factor(&mut self, id: Id) -> TokenStream {
        let inner = self.operand(id);
        let named = self.names[id.index()].is_some();
        match self.g.node(id) {
            Node::Add(..) | Node::Inv(_) | Node::Mul(..) if !named => quote!((#inner)),
            Node::Const(c) if c.get() < 0.0 => quote!((#inner)),
            _ => inner,
        }
    }

    fn expr(&mut self, id: Id) -> TokenStream {
        match self.g.node(id).clone() {
            Node::Const(_) | Node::Var(_) => self.operand(id),
            Node::Add(terms, k) => {
                // Positive terms first, then negative ones, the constant last.
                let mut ordered: Vec<(Id, f64)> = terms.iter().map(|(t, c)| (*t, c.get())).collect();
                ordered.sort_by_key(|(_, c)| *c < 0.0);
                let mut out = TokenStream::new();
                let mut written = 0;
                for chunk in ordered.chunks(MAX_SUM_TERMS) {
                    if written > 0 && ordered.len() > MAX_SUM_TERMS {
                        // Close the running partial sum in a statement of its own.
                        self.partials += 1;
                        let p = format_ident!("p{}", self.partials);
                        self.stmts.push(quote!(let #p = #out;));
                        out = quote!(#p);
                    }
                    for &(t, c) in chunk {
                        let mag = c.abs();
                        let body = if mag == 1.0 {
                            self.operand(t)
                        } else {
                            self.ops.mul += 1;
                            let lit = float(mag);
                            let f = self.mul_operand(t);
                            quote!(#lit * #f)
                        };
                        match (written, c < 0.0) {
                            (0, false) => out.extend(body),
                            (0, true) => {
                                self.ops.neg += 1;
                                out.extend(quote!(-#body));
                            }
                            (_, false) => {
                                self.ops.add += 1;
                                out.extend(quote!(+ #body));
                            }
                            (_, true) => {
                                self.ops.sub += 1;
                                out.extend(quote!(- #body));
                            }
                        }
                        written += 1;
                    }
                }
                let k = k.get();
                if k != 0.0 {
                    let lit = float(k.abs());
                    if k > 0.0 {
                        self.ops.add += 1;
                        out.extend(quote!(+ #lit));
                    } else {
                        self.ops.sub += 1;
                        out.extend(quote!(- #lit));
                    }
                }
                out
            }
            Node::Mul(factors, k) => {
                let k = k.get();
                let mut parts: Vec<TokenStream> = Vec::new();
                let mut divisors: Vec<TokenStream> = Vec::new();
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
                    parts.insert(0, float(mag));
                }
                self.ops.mul += parts.len() as u32 - 1;
                self.ops.div += divisors.len() as u32;
                let mut out = TokenStream::new();
                for (n, p) in parts.into_iter().enumerate() {
                    if n > 0 {
                        out.extend(quote!(*));
                    }
                    out.extend(p);
                }
                for d in divisors {
                    out.extend(quote!(/ #d));
                }
                if k < 0.0 {
                    if mag == 1.0 {
                        self.ops.neg += 1;
                    }
                    quote!(-#out)
                } else {
                    out
                }
            }
            Node::Inv(x) => {
                self.ops.div += 1;
                let d = self.factor(x);
                quote!(1.0 / #d)
            }
            Node::Coulomb(x, plus, minus) => {
                let x = self.operand(x);
                let (p, m) = (signed(plus.get()), signed(minus.get()));
                quote!((if #x > 0.0 { #p } else if #x < 0.0 { #m } else { 0.0 }))
            }
        }
    }

    /// The right operand of `coef *`: a product needs none, a sum does.
    fn mul_operand(&mut self, id: Id) -> TokenStream {
        match self.g.node(id) {
            Node::Mul(..) => self.operand(id),
            _ => self.factor(id),
        }
    }
}

/// A float literal with its sign, for constants in emitted tables.
pub fn float_signed(v: f64) -> TokenStream {
    signed(v)
}

fn signed(v: f64) -> TokenStream {
    let lit = float(v.abs());
    if v < 0.0 { quote!(-#lit) } else { lit }
}

fn var(v: Var) -> TokenStream {
    let (param, j) = match v {
        Var::Q(j) => (Param::Q, j),
        Var::Qd(j) => (Param::Qd, j),
        Var::Qdd(j) => (Param::Qdd, j),
        Var::Tau(j) => (Param::Tau, j),
        Var::Sin(j) => {
            let s = format_ident!("s{}", j + 1);
            return quote!(#s);
        }
        Var::Cos(j) => {
            let c = format_ident!("c{}", j + 1);
            return quote!(#c);
        }
    };
    let name = format_ident!("{}", param.name());
    let idx = Literal::usize_unsuffixed(j as usize);
    quote!(#name[#idx])
}

/// The parameter list: `q: &[f64; DOF]` and so on, with an underscore for unread ones.
pub fn params(params: &[Param], reads: &[bool; 4]) -> TokenStream {
    let list = params.iter().map(|p| {
        let name = if reads[p.slot()] { format_ident!("{}", p.name()) } else { format_ident!("_{}", p.name()) };
        quote!(#name: &[f64; DOF])
    });
    quote!(#(#list),*)
}
