//! Straight-line code as nested blocks of bounded size.
//!
//! Every `let` opens a lexical scope nested inside the one before it, and debug info nests its
//! scopes the same way. LLVM walks them recursively (`DwarfCompileUnit::createAndAddScopeChildren`)
//! and overflows rustc's stack at about 2,500 levels (measured), so a long function written as
//! one run of `let`s crashes every build with debug info. Here the bindings are grouped into
//! blocks of at most [`FANOUT`] statements, each block evaluating to the values used after it,
//! and the blocks into blocks in turn:
//!
//! ```text
//! let (t3, t7) = {
//!     let t1 = ..;
//!     ..
//!     (t3, t7)
//! };
//! ```
//!
//! The nesting depth is then at most `FANOUT` per level, and the levels grow with the
//! logarithm of the size. The values stay plain `let`
//! bindings, which rustc and LLVM handle as cheaply as before (a work array, which also bounds
//! the depth, measured 3 to 13 times slower to compile in release).

use std::collections::{BTreeSet, HashMap};

use proc_macro2::TokenStream;
use quote::quote;

use super::expr::Binding;
pub(super) use super::expr::Name;
use super::words::temporary;

/// The most statements or blocks one block holds. A function with up to this many bindings is
/// written flat; 3 levels hold 16.7 million, at most 768 scopes deep, well below the ~2,500
/// that crash.
pub const FANOUT: usize = 256;

/// One statement of a body, or a few that go together: what it binds, what it reads (from the
/// expressions it was written from, not its text), and its tokens.
pub(super) struct Stmt {
    pub defines: Vec<Name>,
    pub reads: BTreeSet<Name>,
    /// Whether it has statements other than bindings (results stored in place).
    pub stores: bool,
    pub tokens: TokenStream,
}

impl Stmt {
    /// `let t<slot + 1> = expr;` and the statements after it.
    pub fn binding(b: Binding) -> Stmt {
        let reads = b.reads();
        let (name, expr, after) = (temporary(b.slot), b.expr, b.after);
        Stmt {
            defines: vec![Name::Scalar(b.slot)],
            reads,
            stores: !after.is_empty(),
            tokens: quote!(let #name = #expr; #(#after)*),
        }
    }
}

/// A run of statements that binds some values and leaves `defines` visible after it.
struct Unit {
    /// The first statement after it, as an index into the statements.
    end: usize,
    /// The values it leaves bound, in order.
    defines: Vec<Name>,
    /// Whether it has statements other than bindings (results stored in place).
    stores: bool,
    tokens: TokenStream,
}

/// The statements that bind `bindings` (in order, each reading only earlier ones), nested so
/// that every value the results read (`results`) is bound at the top level.
pub fn nest(bindings: Vec<Binding>, results: &BTreeSet<Name>) -> Vec<TokenStream> {
    debug_assert!(bindings.iter().enumerate().all(|(k, b)| b.slot == k), "bindings are numbered in order");
    nest_stmts(bindings.into_iter().map(Stmt::binding).collect(), results)
}

/// [`nest`] for statements that may bind several values each, in any order of slots.
pub(super) fn nest_stmts(stmts: Vec<Stmt>, results: &BTreeSet<Name>) -> Vec<TokenStream> {
    let n = stmts.len();
    // The last statement that reads each value; n for the results.
    let mut last_use: HashMap<Name, usize> = HashMap::new();
    for (k, s) in stmts.iter().enumerate() {
        for &name in &s.reads {
            let e = last_use.entry(name).or_insert(0);
            *e = (*e).max(k);
        }
    }
    for &name in results {
        last_use.insert(name, n);
    }
    let mut units: Vec<Unit> = stmts
        .into_iter()
        .enumerate()
        .map(|(k, s)| Unit { end: k + 1, defines: s.defines, stores: s.stores, tokens: s.tokens })
        .collect();
    while units.len() > FANOUT {
        let mut grouped = Vec::with_capacity(units.len().div_ceil(FANOUT));
        let mut rest = units.into_iter().peekable();
        while rest.peek().is_some() {
            let chunk: Vec<Unit> = rest.by_ref().take(FANOUT).collect();
            let end = chunk.last().expect("a chunk holds a unit").end;
            let defines: Vec<Name> = chunk
                .iter()
                .flat_map(|u| &u.defines)
                .copied()
                .filter(|s| last_use.get(s).is_some_and(|&l| l >= end))
                .collect();
            let names: Vec<_> = defines.iter().map(|s| s.ident()).collect();
            let stores = chunk.iter().any(|u| u.stores);
            let body = chunk.into_iter().map(|u| u.tokens);
            let tokens = match names.as_slice() {
                // A block that only stores results.
                [] if stores => quote!({ #(#body)* }),
                // Every bound value is read somewhere; a block whose values all die inside it
                // and that stores nothing computes nothing anyone reads.
                [] => TokenStream::new(),
                [one] => quote!(let #one = { #(#body)* #one };),
                _ => quote!(let (#(#names),*) = { #(#body)* (#(#names),*) };),
            };
            grouped.push(Unit { end, defines, stores, tokens });
        }
        units = grouped;
    }
    units.into_iter().map(|u| u.tokens).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::expr::Expr;
    use proc_macro2::TokenTree;

    /// A tiny interpreter of what `nest` writes: `let` of a name or a tuple, blocks with a tail,
    /// `a + b`, names and literals. A read of a name that is not in scope fails the test.
    fn eval(e: &syn::Expr, scopes: &mut Vec<HashMap<String, f64>>) -> Vec<f64> {
        match e {
            syn::Expr::Lit(l) => match &l.lit {
                syn::Lit::Float(f) => vec![f.base10_parse().unwrap()],
                other => panic!("unexpected literal {}", quote!(#other)),
            },
            syn::Expr::Path(p) => {
                let name = p.path.get_ident().unwrap().to_string();
                let v = scopes
                    .iter()
                    .rev()
                    .find_map(|s| s.get(&name))
                    .unwrap_or_else(|| panic!("`{name}` read out of scope"));
                vec![*v]
            }
            syn::Expr::Binary(b) => vec![eval(&b.left, scopes)[0] + eval(&b.right, scopes)[0]],
            syn::Expr::Tuple(t) => t.elems.iter().map(|x| eval(x, scopes)[0]).collect(),
            syn::Expr::Block(b) => block(&b.block, scopes),
            other => panic!("unexpected expression {}", quote!(#other)),
        }
    }

    fn block(b: &syn::Block, scopes: &mut Vec<HashMap<String, f64>>) -> Vec<f64> {
        scopes.push(HashMap::new());
        let mut value = Vec::new();
        for stmt in &b.stmts {
            match stmt {
                syn::Stmt::Local(l) => {
                    let v = eval(&l.init.as_ref().unwrap().expr, scopes);
                    let names: Vec<String> = match &l.pat {
                        syn::Pat::Ident(i) => vec![i.ident.to_string()],
                        syn::Pat::Tuple(t) => t.elems.iter().map(|p| quote!(#p).to_string()).collect(),
                        other => panic!("unexpected pattern {}", quote!(#other)),
                    };
                    assert_eq!(names.len(), v.len());
                    scopes.last_mut().unwrap().extend(names.into_iter().zip(v));
                }
                syn::Stmt::Expr(e, None) => value = eval(e, scopes),
                other => panic!("unexpected statement {}", quote!(#other)),
            }
        }
        scopes.pop();
        value
    }

    fn depth(ts: &TokenStream) -> usize {
        ts.clone()
            .into_iter()
            .map(|t| match t {
                TokenTree::Group(g) if g.delimiter() == proc_macro2::Delimiter::Brace => 1 + depth(&g.stream()),
                TokenTree::Group(g) => depth(&g.stream()),
                _ => 0,
            })
            .max()
            .unwrap_or(0)
    }

    // Three tests, for the test threads to share out: the largest sizes take seconds each.
    #[test]
    fn nested_blocks_compute_what_the_flat_bindings_compute() {
        nested_blocks_compute_the_flat_bindings(&[1, 2, 255, 256, 257, 65535]);
    }

    #[test]
    fn nested_blocks_three_levels_deep_compute_what_the_flat_bindings_compute() {
        nested_blocks_compute_the_flat_bindings(&[65537]);
    }

    #[test]
    fn nested_blocks_beyond_a_full_level_compute_what_the_flat_bindings_compute() {
        nested_blocks_compute_the_flat_bindings(&[70000]);
    }

    #[test]
    fn blocks_that_only_store_results_are_kept() {
        // Bindings that each store themselves and are read by nothing after: every block's
        // values die inside it, and the stores are all that is left of them.
        let n = 3 * FANOUT + 5;
        let bindings: Vec<Binding> = (0..n)
            .map(|k| {
                let (t, i) = (temporary(k), proc_macro2::Literal::usize_unsuffixed(k));
                Binding { slot: k, expr: Expr::constant(quote!(1.0)), after: vec![quote!(out[#i] = #t;)] }
            })
            .collect();
        let code: TokenStream = nest(bindings, &BTreeSet::new()).into_iter().collect();
        let text = code.to_string();
        for k in [0, FANOUT - 1, FANOUT, n - 1] {
            assert!(text.contains(&format!("out [{k}] = t{} ;", k + 1)), "store {k} kept");
        }
        assert_eq!(text.matches("out [").count(), n);
        syn::parse2::<syn::Block>(quote!({ let mut out = [0.0; #n]; #code out })).expect("valid Rust");
    }

    /// Nests `n` chained bindings for each `n` of `sizes`, and checks the nesting's depth and the
    /// values it computes against the flat bindings'.
    fn nested_blocks_compute_the_flat_bindings(sizes: &[usize]) {
        for &n in sizes {
            // t_k = t_{k-1} + t_{k/2}: reads reach back both near and far.
            let mut flat = vec![1.0f64];
            let bindings: Vec<Binding> = (0..n)
                .map(|k| {
                    let expr = if k == 0 {
                        Expr::constant(quote!(1.0))
                    } else {
                        flat.push(flat[k - 1] + flat[k / 2]);
                        Expr::bin('+', Expr::temp(k - 1), Expr::temp(k / 2))
                    };
                    Binding { slot: k, expr, after: Vec::new() }
                })
                .collect();
            let (last, first, mid) = (temporary(n - 1), temporary(0), temporary(n / 3));
            let results = [quote!(#last), quote!(#first), quote!(#mid)];
            let read = BTreeSet::from([Name::Scalar(n - 1), Name::Scalar(0), Name::Scalar(n / 3)]);
            let stmts = nest(bindings, &read);
            assert!(stmts.len() <= FANOUT, "n = {n}");
            let code = quote!({ #(#stmts)* (#(#results),*) });
            let levels = if n <= FANOUT {
                1
            } else if n <= FANOUT * FANOUT {
                2
            } else {
                3
            };
            assert_eq!(depth(&code), levels, "n = {n}: nesting grows with the logarithm of the size");
            let parsed: syn::Block = syn::parse2(code).expect("valid Rust");
            let got = block(&parsed, &mut Vec::new());
            assert_eq!(got, vec![flat[n - 1], flat[0], flat[n / 3]], "n = {n}");
        }
    }
}
