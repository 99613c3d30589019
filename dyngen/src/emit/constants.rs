//! The module's numeric constants as named items, `K0`, `K1`, .., which the function bodies
//! read.
//!
//! A robot's masses, lengths and inertias, and every number the derivation folds from them,
//! reach the bodies as `K<i>` rather than as literals. A function's tokens then do not depend
//! on the parameters' values, only on the model's structure: after a mass is edited, a debug
//! build's incremental compilation finds every function unchanged and rebuilds the table
//! alone. (The fixed-base Talos: a rebuild of its module after such an edit, macro aside, takes
//! about 1.8 s this way, against 11 s with the literals in place; see the README.) The numbers
//! 0.5, 1 and 2 stay in place, for reading.

use std::collections::HashMap;

use proc_macro2::{Group, Literal, TokenStream, TokenTree};
use quote::quote;

use super::Scalar;
use super::rust::Body;

/// The constants met so far, each once, in the order of first use.
pub(super) struct Constants {
    scalar: Scalar,
    /// The position of each literal's text in `values`.
    index: HashMap<String, usize>,
    values: Vec<Literal>,
}

impl Constants {
    pub fn new(scalar: Scalar) -> Constants {
        Constants { scalar, index: HashMap::new(), values: Vec::new() }
    }

    /// Rewrites a written body's float literals into `K<i>`, all but the small exact ones.
    pub fn tabulate(&mut self, body: &mut Body) {
        for s in &mut body.stmts {
            *s = self.rewrite(std::mem::take(s));
        }
        for r in &mut body.results {
            *r = self.rewrite(std::mem::take(r));
        }
    }

    fn rewrite(&mut self, tokens: TokenStream) -> TokenStream {
        let mut out = TokenStream::new();
        for t in tokens {
            match t {
                TokenTree::Group(g) => {
                    let mut inner = Group::new(g.delimiter(), self.rewrite(g.stream()));
                    inner.set_span(g.span());
                    out.extend([TokenTree::Group(inner)]);
                }
                TokenTree::Literal(lit) if tabulated(&lit) => {
                    let next = self.values.len();
                    let i = *self.index.entry(lit.to_string()).or_insert(next);
                    if i == next {
                        self.values.push(lit);
                    }
                    out.extend([TokenTree::Ident(name(i))]);
                }
                other => out.extend([other]),
            }
        }
        out
    }

    /// The table's items, none when it is empty.
    pub fn items(&self) -> TokenStream {
        if self.values.is_empty() {
            return TokenStream::new();
        }
        let ty = self.scalar.ty();
        let names: Vec<proc_macro2::Ident> = (0..self.values.len()).map(name).collect();
        let values = &self.values;
        quote! {
            #[cfg(debug_assertions)]
            #[allow(unused_imports)]
            use self::constants::statics::*;
            #[cfg(not(debug_assertions))]
            #[allow(unused_imports)]
            use self::constants::*;

            /// The numeric constants the functions read, `K0`, `K1`, ..: the robot's parameters
            /// and the numbers the derivation folds from them. A debug build reads the statics
            /// of `statics`, whose values stay out of the functions' compiled code, so that
            /// after a parameter is edited incremental compilation rebuilds this module alone;
            /// an optimised build reads these consts, which fold into each use as literals do.
            #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
            mod constants {
                #(pub const #names: #ty = #values;)*

                /// The same constants as statics, for a debug build.
                #[cfg(debug_assertions)]
                pub mod statics {
                    #(pub static #names: #ty = super::#names;)*
                }
            }
        }
    }
}

/// The name of constant i: `K<i>`.
fn name(i: usize) -> proc_macro2::Ident {
    quote::format_ident!("K{i}")
}

/// Whether a literal goes into the table: a float literal, unless 0.5, 1 or 2 (the
/// derivation's own numbers, kept for reading; a robot's 2 kg mass is one too, so an edit to or
/// from such a value changes the functions once).
fn tabulated(lit: &Literal) -> bool {
    let text = lit.to_string();
    let float = text.starts_with(|c: char| c.is_ascii_digit()) && text.contains(['.', 'e', 'E']);
    match text.parse::<f64>() {
        Ok(v) if float => !matches!(v, 0.0 | 0.5 | 1.0 | 2.0),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_become_table_entries_each_once() {
        let mut k = Constants::new(Scalar::F64);
        let ts: TokenStream = "fma(0.25, q[3], 0.5 * (x - 0.25)) + 2.0 * 1e-7 + 1.5".parse().unwrap();
        let out = k.rewrite(ts).to_string();
        assert_eq!(out, "fma (K0 , q [3] , 0.5 * (x - K0)) + 2.0 * K1 + K2");
        assert_eq!(k.values.len(), 3);
        let items = k.items().to_string();
        assert!(items.contains("pub const K1 : f64 = 1e-7 ;"), "{items}");
        assert!(items.contains("pub static K2 : f64 = super :: K2 ;"), "{items}");
    }

    #[test]
    fn an_empty_table_emits_nothing() {
        assert!(Constants::new(Scalar::F32).items().is_empty());
    }
}
