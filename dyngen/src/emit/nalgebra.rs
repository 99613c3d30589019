//! The `na` submodule: every function of the module over nalgebra's fixed-size types.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::outputs::{ArgType, Dim, Output, Shape, TypeNames};

/// The nalgebra type of a result, and the conversion of the array value `x` to it.
fn convert(shape: Shape, x: TokenStream, n: &TypeNames) -> (TokenStream, TokenStream) {
    let r = &n.real;
    match shape {
        Shape::Scalar => (r.clone(), x),
        Shape::Vector(Dim::Dof) => (quote!(Vector), quote!(Vector::from(#x))),
        Shape::Vector(d) => {
            let d = n.dim(d);
            (quote!(::nalgebra::SVector<#r, #d>), quote!(::nalgebra::SVector::<#r, #d>::from(#x)))
        }
        Shape::Matrix(Dim::Dof, Dim::Dof) => (quote!(Matrix), quote!(mat(#x))),
        Shape::Matrix(rows, c) => {
            let (rows, c) = (n.dim(rows), n.dim(c));
            let ty = quote!(::nalgebra::SMatrix<#r, #rows, #c>);
            (ty, quote!({ let m = #x; ::nalgebra::SMatrix::<#r, #rows, #c>::from_fn(|i, j| m[i][j]) }))
        }
        Shape::Array3(Dim::Dof, Dim::Dof, Dim::Dof) => (quote!([Matrix; DOF]), quote!(#x.map(mat))),
        Shape::Array3(p, rows, c) => {
            let (p, rows, c) = (n.dim(p), n.dim(rows), n.dim(c));
            let ty = quote!(::nalgebra::SMatrix<#r, #rows, #c>);
            let each = quote!(|m| ::nalgebra::SMatrix::<#r, #rows, #c>::from_fn(|i, j| m[i][j]));
            (quote!([#ty; #p]), quote!(#x.map(#each)))
        }
        Shape::Tuple(parts) => {
            let names: Vec<_> = (0..parts.len()).map(|k| format_ident!("x{k}")).collect();
            let (types, values): (Vec<_>, Vec<_>) =
                parts.iter().zip(&names).map(|(p, name)| convert(*p, quote!(#name), n)).unzip();
            (quote!((#(#types),*)), quote!({ let (#(#names),*) = #x; (#(#values),*) }))
        }
    }
}

/// The `na` submodule with a wrapper for each of `outputs`.
pub fn items(outputs: &[&Output], types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let wrappers = outputs.iter().map(|o| {
        let name = format_ident!("{}", o.name);
        let params = o.args.iter().map(|a| {
            let n = format_ident!("{}", a.name());
            match a.ty() {
                ArgType::Scalar => quote!(#n: #r),
                ArgType::Array(Dim::Dof) => quote!(#n: &Vector),
                ArgType::Array(d) => {
                    let d = types.dim(d);
                    quote!(#n: &::nalgebra::SVector<#r, #d>)
                }
                ArgType::Matrix(Dim::Fixed(3), Dim::Fixed(3)) => quote!(#n: &::nalgebra::Matrix3<#r>),
                // Other matrices (the wrenches, one row per frame) stay arrays.
                ArgType::Matrix(rows, cols) => {
                    let (rows, cols) = (types.dim(rows), types.dim(cols));
                    quote!(#n: &[[#r; #cols]; #rows])
                }
                ArgType::Flags(d) => {
                    let d = types.dim(d);
                    quote!(#n: &[bool; #d])
                }
            }
        });
        let call_args = o.args.iter().map(|a| {
            let n = format_ident!("{}", a.name());
            match a.ty() {
                ArgType::Scalar => quote!(#n),
                ArgType::Array(_) => quote!(&::core::array::from_fn(|i| #n[i])),
                ArgType::Matrix(Dim::Fixed(3), Dim::Fixed(3)) => {
                    quote!(&::core::array::from_fn(|i| ::core::array::from_fn(|j| #n[(i, j)])))
                }
                ArgType::Matrix(..) | ArgType::Flags(_) => quote!(#n),
            }
        });
        let (ret, value) = convert(o.shape, quote!(super::#name(#(#call_args),*)), types);
        let doc = match o.shape {
            Shape::Array3(..) => format!(" See [`super::{}`]: element `k` is the matrix `[i][j]` of index k.", o.name),
            _ => format!(" See [`super::{}`].", o.name),
        };
        quote! {
            #[doc = #doc]
            #[must_use]
            #[allow(clippy::type_complexity)]
            pub fn #name(#(#params),*) -> #ret {
                #value
            }
        }
    });
    quote! {
        /// The same functions over nalgebra's fixed-size types.
        pub mod na {
            #[allow(unused_imports)]
            use super::*;
            /// A joint-space vector.
            pub type Vector = ::nalgebra::SVector<#r, DOF>;
            /// A joint-space matrix.
            pub type Matrix = ::nalgebra::SMatrix<#r, DOF, DOF>;
            #[allow(dead_code)]
            fn mat(m: [[#r; DOF]; DOF]) -> Matrix {
                Matrix::from_fn(|i, j| m[i][j])
            }
            #(#wrappers)*
        }
    }
}
