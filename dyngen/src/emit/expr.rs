//! The expressions a body's statements bind, as the writer builds them (`rust.rs`), before they
//! are printed: what a statement reads, and the trees the two-lane pass pairs (`mirror.rs`),
//! come from these, not from the printed text.
//!
//! The tree is the one the printed tokens stand for in Rust's grammar: a sign binds to the
//! operand it stands before (`-a * b` is `(-a) * b`, which [`Expr::neg`] builds), binary
//! operators associate to the left, and parentheses are nodes of their own ([`Expr::Paren`]),
//! which the pairing sees through.

use std::collections::BTreeSet;

use proc_macro2::TokenStream;
use quote::{ToTokens, format_ident, quote};

use super::words::temporary;
use crate::sym::Var;

/// A value a statement binds or reads: a temporary `t<slot + 1>`, or the two-lane value
/// `p<slot + 1>` of a pair of them (see `mirror`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(super) enum Name {
    Scalar(usize),
    Lanes(usize),
}

impl Name {
    pub fn ident(self) -> proc_macro2::Ident {
        match self {
            Name::Scalar(slot) => temporary(slot),
            Name::Lanes(slot) => format_ident!("p{}", slot + 1),
        }
    }
}

/// One bound value of a body: `let t<slot + 1> = expr;`, then the statements `after`, which
/// read this value (its result stored in place) and nothing else.
#[derive(Clone)]
pub(super) struct Binding {
    pub slot: usize,
    pub expr: Expr,
    pub after: Vec<TokenStream>,
}

impl Binding {
    /// What its statements read: its expression's temporaries (its `after` statements read its
    /// own value).
    pub fn reads(&self) -> BTreeSet<Name> {
        let mut out = BTreeSet::new();
        self.expr.reads(&mut out);
        out
    }
}

/// A leaf of an expression.
#[derive(Clone, Debug)]
pub(super) enum Leaf {
    /// A temporary `t<slot + 1>`.
    Temp(usize),
    /// A number: a literal, or a named constant `K<i>`; its text is its key.
    Const(String, TokenStream),
    /// An input or an atom of one index or none (`qd[3]`, `s7`, `gravity_base[0]`): the
    /// graph's variable, and how it is written.
    Input(Var, TokenStream),
    /// An input of two indices (`rotation[r][c]`, `w[f][k]`) or a number written as a path
    /// (`f64::NAN`): neither limb's, and a statement that reads one is not paired.
    Other(TokenStream),
}

/// An expression: Rust's grammar for what the writer writes.
#[derive(Clone, Debug)]
pub(super) enum Expr {
    Leaf(Leaf),
    /// `-x`.
    Neg(Box<Expr>),
    /// `a op b` for `+`, `-`, `*` and `/`.
    Bin(char, Box<Expr>, Box<Expr>),
    /// `(x)`.
    Paren(Box<Expr>),
    /// `f(args)`: `fma`, `coulomb`, `tanh`.
    Call(&'static str, Vec<Expr>),
    /// `x.m()`: `abs`.
    Method(Box<Expr>, &'static str),
}

impl Expr {
    /// A temporary.
    pub fn temp(slot: usize) -> Expr {
        Expr::Leaf(Leaf::Temp(slot))
    }

    /// A number's tokens (a literal or a `K<i>`, one token; anything longer is kept whole).
    pub fn constant(tokens: TokenStream) -> Expr {
        if tokens.clone().into_iter().count() == 1 {
            Expr::Leaf(Leaf::Const(tokens.to_string(), tokens))
        } else {
            Expr::Leaf(Leaf::Other(tokens))
        }
    }

    /// An input or an atom: the graph's variable, written as `tokens`.
    pub fn input(v: Var, tokens: TokenStream) -> Expr {
        Expr::Leaf(Leaf::Input(v, tokens))
    }

    /// An input of two indices.
    pub fn other(tokens: TokenStream) -> Expr {
        Expr::Leaf(Leaf::Other(tokens))
    }

    /// `a op b`.
    pub fn bin(op: char, a: Expr, b: Expr) -> Expr {
        Expr::Bin(op, Box::new(a), Box::new(b))
    }

    /// `(x)`.
    pub fn paren(x: Expr) -> Expr {
        Expr::Paren(Box::new(x))
    }

    /// `-x` as the tokens `- x` read: the sign on the leftmost operand of a binary chain.
    pub fn neg(self) -> Expr {
        match self {
            Expr::Bin(op, a, b) => Expr::Bin(op, Box::new(a.neg()), b),
            other => Expr::Neg(Box::new(other)),
        }
    }

    /// `a * b * ..`.
    pub fn product(parts: Vec<Expr>) -> Expr {
        parts.into_iter().reduce(|a, b| Expr::bin('*', a, b)).expect("a product has a part")
    }

    /// Whether a `+` or `-` stands outside any parentheses or call.
    pub fn has_top_level_sign(&self) -> bool {
        match self {
            Expr::Neg(_) => true,
            Expr::Bin(op, a, b) => *op == '+' || *op == '-' || a.has_top_level_sign() || b.has_top_level_sign(),
            Expr::Leaf(_) | Expr::Paren(_) | Expr::Call(..) | Expr::Method(..) => false,
        }
    }

    /// The expression without its outer parentheses.
    pub fn bare(self) -> Expr {
        match self {
            Expr::Paren(x) => *x,
            other => other,
        }
    }

    /// The leaves, left to right.
    pub fn leaves<'e>(&'e self, out: &mut Vec<&'e Leaf>) {
        match self {
            Expr::Leaf(l) => out.push(l),
            Expr::Neg(x) | Expr::Paren(x) | Expr::Method(x, _) => x.leaves(out),
            Expr::Bin(_, a, b) => {
                a.leaves(out);
                b.leaves(out);
            }
            Expr::Call(_, args) => args.iter().for_each(|a| a.leaves(out)),
        }
    }

    /// The temporaries it reads.
    pub fn reads(&self, out: &mut BTreeSet<Name>) {
        let mut leaves = Vec::new();
        self.leaves(&mut leaves);
        out.extend(leaves.into_iter().filter_map(|l| match l {
            Leaf::Temp(s) => Some(Name::Scalar(*s)),
            _ => None,
        }));
    }

    /// Whether the two-lane pass can read it: no input of two indices, no number written as a
    /// path.
    pub fn pairable(&self) -> bool {
        let mut leaves = Vec::new();
        self.leaves(&mut leaves);
        !leaves.iter().any(|l| matches!(l, Leaf::Other(_)))
    }
}

impl ToTokens for Leaf {
    fn to_tokens(&self, out: &mut TokenStream) {
        match self {
            Leaf::Temp(s) => temporary(*s).to_tokens(out),
            Leaf::Const(_, ts) | Leaf::Input(_, ts) | Leaf::Other(ts) => out.extend(ts.clone()),
        }
    }
}

impl ToTokens for Expr {
    fn to_tokens(&self, out: &mut TokenStream) {
        out.extend(match self {
            Expr::Leaf(l) => quote!(#l),
            Expr::Neg(x) => quote!(-#x),
            Expr::Bin(op, a, b) => match op {
                '+' => quote!(#a + #b),
                '-' => quote!(#a - #b),
                '*' => quote!(#a * #b),
                _ => quote!(#a / #b),
            },
            Expr::Paren(x) => quote!((#x)),
            Expr::Call(f, args) => {
                let f = format_ident!("{f}");
                quote!(#f(#(#args),*))
            }
            Expr::Method(x, m) => {
                let m = format_ident!("{m}");
                quote!(#x.#m())
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tree the printed tokens stand for, as syn reads them (parentheses kept as nodes).
    fn read(e: &syn::Expr) -> String {
        match e {
            syn::Expr::Unary(u) => format!("neg({})", read(&u.expr)),
            syn::Expr::Binary(b) => {
                let op = quote::ToTokens::to_token_stream(&b.op).to_string();
                format!("({} {op} {})", read(&b.left), read(&b.right))
            }
            syn::Expr::Paren(p) => format!("paren({})", read(&p.expr)),
            syn::Expr::Call(c) => {
                let args: Vec<String> = c.args.iter().map(read).collect();
                format!("{}({})", quote::ToTokens::to_token_stream(&c.func), args.join(", "))
            }
            syn::Expr::MethodCall(m) => format!("{}.{}()", read(&m.receiver), m.method),
            other => quote::ToTokens::to_token_stream(other).to_string().replace(' ', ""),
        }
    }

    /// The same for the expression as built.
    fn tree(e: &Expr) -> String {
        match e {
            Expr::Leaf(l) => quote!(#l).to_string().replace(' ', ""),
            Expr::Neg(x) => format!("neg({})", tree(x)),
            Expr::Bin(op, a, b) => format!("({} {op} {})", tree(a), tree(b)),
            Expr::Paren(x) => format!("paren({})", tree(x)),
            Expr::Call(f, args) => format!("{f}({})", args.iter().map(tree).collect::<Vec<_>>().join(", ")),
            Expr::Method(x, m) => format!("{}.{m}()", tree(x)),
        }
    }

    fn atom(text: &str) -> Expr {
        Expr::input(Var::Param(0), text.parse().expect("tokens"))
    }

    /// What the writer builds is what its printed tokens read as: the signs on the first
    /// operand, the operators to the left, the calls and parentheses where they are written.
    #[test]
    fn an_expression_is_the_tree_its_tokens_stand_for() {
        let (a, b, c) = (atom("qd[0]"), atom("s3"), Expr::temp(4));
        let k = Expr::constant(quote!(K2));
        let product = Expr::product(vec![k.clone(), a.clone(), b.clone()]).neg();
        let sum = Expr::bin(
            '-',
            Expr::bin('+', c.clone(), product.clone()),
            Expr::paren(Expr::bin('+', a.clone(), b.clone())),
        );
        let call = Expr::Call("fma", vec![k.clone().neg(), Expr::paren(sum.clone()), c.clone()]);
        let method = Expr::bin('*', Expr::Method(Box::new(c.clone()), "abs"), a.clone()).neg();
        let division = Expr::bin('/', Expr::constant(quote!(1.0)), Expr::paren(sum.clone()));
        for e in [product, sum, call, method, division] {
            let tokens = quote!(#e);
            let parsed: syn::Expr = syn::parse2(tokens.clone()).expect("valid Rust");
            assert_eq!(read(&parsed), tree(&e), "{tokens}");
        }
    }

    #[test]
    fn signs_stand_outside_parentheses_only() {
        let (a, b) = (atom("s1"), atom("c1"));
        assert!(Expr::bin('+', a.clone(), b.clone()).has_top_level_sign());
        assert!(Expr::bin('*', a.clone(), b.clone().neg()).has_top_level_sign());
        assert!(!Expr::bin('*', a.clone(), Expr::paren(Expr::bin('-', a.clone(), b.clone()))).has_top_level_sign());
        assert!(!Expr::Call("fma", vec![a.clone().neg(), b.clone(), a.clone()]).has_top_level_sign());
        let mut reads = BTreeSet::new();
        Expr::bin('+', Expr::temp(2), Expr::paren(Expr::bin('*', Expr::temp(0), a))).reads(&mut reads);
        assert_eq!(reads, BTreeSet::from([Name::Scalar(0), Name::Scalar(2)]));
    }
}
