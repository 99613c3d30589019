//! The words the written Rust is made of, at the bottom of `emit/`: how positions are read
//! from `q`, the temporaries' names and float literals. `rust.rs` writes bodies with them;
//! `expr.rs`, `blocks.rs`, `mirror.rs` and `constants.rs` hold, nest, pair and name what it
//! wrote.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::options::Scalar;

/// How the graph's positions `Var::Q(j)` map to `q`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Positions {
    /// `q[j]`.
    Joints,
    /// A floating base's: `Var::Q(0..3)` are the base's position `q[0..3]`, the joints'
    /// `Var::Q(6 + k)` are `q[7 + k]`, after the quaternion `q[3..7]`.
    Floating,
}

impl Positions {
    /// The index in `q` of coordinate j.
    pub(super) fn index(self, j: u8) -> usize {
        match self {
            Positions::Floating if j >= 6 => usize::from(j) + 1,
            _ => usize::from(j),
        }
    }
}

/// The name of the temporary in a slot: `t1`, `t2`, ...
pub(super) fn temporary(slot: usize) -> proc_macro2::Ident {
    format_ident!("t{}", slot + 1)
}

/// A float literal: for f64, one that reads back to the same value (the shortest round-trip
/// form); for f32, the value rounded once to f32, in the shortest form that reads back to that.
pub fn float(v: f64, scalar: Scalar) -> TokenStream {
    let ty = scalar.ty();
    let text = match scalar {
        Scalar::F64 => format!("{v:?}"),
        Scalar::F32 => format!("{:?}", v as f32),
    };
    match text.as_str() {
        "NaN" => quote!(#ty::NAN),
        "inf" => quote!(#ty::INFINITY),
        "-inf" => quote!((-#ty::INFINITY)),
        _ => {
            let lit: Literal = text.parse().expect("float Debug output is a valid literal");
            quote!(#lit)
        }
    }
}

/// A float literal with its sign, for constants in emitted tables.
pub fn float_signed(v: f64, scalar: Scalar) -> TokenStream {
    signed(v, scalar)
}

fn signed(v: f64, scalar: Scalar) -> TokenStream {
    let lit = float(v.abs(), scalar);
    if v < 0.0 { quote!(-#lit) } else { lit }
}
