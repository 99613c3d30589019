//! The module's numeric constants as named items, `K0`, `K1`, .., which the function bodies
//! read.
//!
//! A robot's masses, lengths and inertias, and every number the derivation folds from them,
//! reach the bodies as `K<i>` rather than as literals: the body writer asks [`Constants`] for
//! each number. A function's tokens then depend on the model's structure, not on the
//! parameters' values: after a mass is edited, a debug build's incremental compilation finds
//! every function unchanged and rebuilds the table alone (the fixed-base Talos's module: 1.8 s
//! against 11 s with the literals in place, macro aside; see the README). The numbers 0.5, 1
//! and 2 stay in place, for reading.
//!
//! Numbers within [`crate::sym::SAME`] of each other, relatively, are one constant ([`Nearest`]): the
//! first met stands for the others, so that an edit of a mass cannot make two roundings of
//! one number meet or part and renumber the constants after them.

use std::collections::HashMap;

use proc_macro2::TokenStream;
use quote::quote;

use super::options::Scalar;
use crate::sym::Nearest;

/// The constants met so far, each once, in the order of first use.
#[derive(Clone)]
pub(super) struct Constants {
    scalar: Scalar,
    /// Whether numbers become constants at all; off, every number is a literal in place.
    named: bool,
    /// The position of each value (its bits in the scalar type) in `values`.
    index: HashMap<u64, usize>,
    /// The numbers met, each to the one that stands for it.
    nearest: Nearest,
    values: Vec<f64>,
}

impl Constants {
    /// A table for a module's functions.
    pub fn new(scalar: Scalar) -> Constants {
        Constants { scalar, named: true, index: HashMap::new(), nearest: Nearest::default(), values: Vec::new() }
    }

    /// No table: every number a literal (for helpers whose numbers are not the robot's).
    pub fn in_place(scalar: Scalar) -> Constants {
        Constants { named: false, ..Constants::new(scalar) }
    }

    /// A number of a body, not negative: `K<i>`, or a literal when it is 0.5, 1 or 2 (the
    /// derivation's own numbers, kept for reading; a robot's 2 kg mass is one too, so an edit
    /// to or from such a value changes the functions once), or not finite.
    pub fn number(&mut self, v: f64) -> TokenStream {
        if !self.named || matches!(v, 0.0 | 0.5 | 1.0 | 2.0) || !v.is_finite() {
            return super::words::float(v, self.scalar);
        }
        let v = self.nearest.of(v);
        let bits = match self.scalar {
            Scalar::F64 => v.to_bits(),
            Scalar::F32 => u64::from((v as f32).to_bits()),
        };
        let next = self.values.len();
        let i = *self.index.entry(bits).or_insert(next);
        if i == next {
            self.values.push(v);
        }
        let name = name(i);
        quote!(#name)
    }

    /// The table's items, none when it is empty.
    pub fn items(&self) -> TokenStream {
        if self.values.is_empty() {
            return TokenStream::new();
        }
        let ty = self.scalar.ty();
        let names: Vec<proc_macro2::Ident> = (0..self.values.len()).map(name).collect();
        let values = self.values.iter().map(|&v| super::words::float(v, self.scalar));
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::SAME;

    #[test]
    fn numbers_become_named_constants_each_once() {
        let mut k = Constants::new(Scalar::F64);
        let written: Vec<String> =
            [0.25, 0.5, 1e-7, 0.25, 2.0, 1.5, 1.0].iter().map(|&v| k.number(v).to_string()).collect();
        assert_eq!(written, ["K0", "0.5", "K1", "K0", "2.0", "K2", "1.0"]);
        let items = k.items().to_string();
        assert!(items.contains("pub const K0 : f64 = 0.25 ;"), "{items}");
        assert!(items.contains("pub const K1 : f64 = 1e-7 ;"), "{items}");
        assert!(items.contains("pub static K2 : f64 = super :: K2 ;"), "{items}");
        // In place: literals, and no table.
        let mut k = Constants::in_place(Scalar::F32);
        assert_eq!(k.number(0.1).to_string(), "0.1");
        assert!(k.items().is_empty());
        // An f32 table keys on the f32 value: two f64s that round to one f32 are one constant.
        let mut k = Constants::new(Scalar::F32);
        assert_eq!([k.number(0.1), k.number(0.1 + 1e-12)].map(|t| t.to_string()), ["K0", "K0"]);
    }

    #[test]
    fn numbers_a_rounding_apart_are_one_constant() {
        let mut k = Constants::new(Scalar::F64);
        // 0.1 + 0.2 + 0.3 summed in two orders: 0.6000000000000001 and 0.6.
        let (a, b) = ((0.1 + 0.2) + 0.3, 0.1 + (0.2 + 0.3));
        assert_ne!(a, b);
        let c = 0.6 * (1.0 + 10.0 * SAME);
        let written: Vec<String> = [a, b, c, 3.0, 3.0 + 1e-15, b].iter().map(|&v| k.number(v).to_string()).collect();
        assert_eq!(written, ["K0", "K0", "K1", "K2", "K2", "K0"]);
        // The first met stands for the others.
        let items = k.items().to_string();
        assert!(items.contains("pub const K0 : f64 = 0.6000000000000001 ;"), "{items}");
        assert!(items.contains("pub const K1 : f64 = 0.600000000006 ;"), "{items}");
        assert!(!items.contains("K3"), "{items}");
        // Of two within reach, the nearer.
        let mut k = Constants::new(Scalar::F64);
        let written: Vec<String> = [1.5, 1.5 * (1.0 + 1.5 * SAME), 1.5 * (1.0 + 0.6 * SAME), 1.5 * (1.0 + 1.4 * SAME)]
            .iter()
            .map(|&v| k.number(v).to_string())
            .collect();
        assert_eq!(written, ["K0", "K1", "K0", "K1"]);
    }

    #[test]
    fn an_empty_table_emits_nothing() {
        assert!(Constants::new(Scalar::F32).items().is_empty());
    }
}
