//! Emission: the model as a Rust module of closed-form functions.

mod program;
mod rust;
pub mod text;

pub use program::Ops;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::lagrange::Model;
use crate::robot::Robot;
use crate::sym::Id;
use rust::Param;

/// What to emit besides the core API.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Also emit a `na` submodule with nalgebra-typed wrappers (the user crate then needs
    /// nalgebra as a dependency).
    pub nalgebra: bool,
}

/// One emitted function: its name and operation counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FnStats {
    /// The function's name.
    pub name: &'static str,
    /// Its operation counts.
    pub ops: Ops,
}

/// The emitted module: items and statistics.
pub struct Module {
    /// The items, to be placed inside a `mod`.
    pub tokens: TokenStream,
    /// Per-function operation counts.
    pub stats: Vec<FnStats>,
}

/// The shape of a function's result.
#[derive(Clone, Copy)]
enum Shape {
    Scalar,
    Vector,
    Matrix,
    Tensor3,
}

impl Shape {
    fn ty(self) -> TokenStream {
        match self {
            Shape::Scalar => quote!(f64),
            Shape::Vector => quote!([f64; DOF]),
            Shape::Matrix => quote!([[f64; DOF]; DOF]),
            Shape::Tensor3 => quote!([[[f64; DOF]; DOF]; DOF]),
        }
    }
}

struct FnSpec {
    name: &'static str,
    doc: &'static str,
    params: &'static [Param],
    shape: Shape,
}

const FUNCTIONS: [FnSpec; 10] = [
    FnSpec {
        name: "mass_matrix",
        doc: "D(q): the joint-space inertia matrix, with the reflected rotor inertia N^2 J_m on the diagonal.",
        params: &[Param::Q],
        shape: Shape::Matrix,
    },
    FnSpec {
        name: "christoffel",
        doc: "The Christoffel symbols of the first kind, `[k][i][j]` = c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2.",
        params: &[Param::Q],
        shape: Shape::Tensor3,
    },
    FnSpec {
        name: "coriolis_matrix",
        doc: "C(q, qd) with C_kj = sum_i c_kij qd_i, so that Ddot - 2C is skew-symmetric.",
        params: &[Param::Q, Param::Qd],
        shape: Shape::Matrix,
    },
    FnSpec {
        name: "coriolis",
        doc: "C(q, qd) qd: the Coriolis and centrifugal torques.",
        params: &[Param::Q, Param::Qd],
        shape: Shape::Vector,
    },
    FnSpec {
        name: "gravity",
        doc: "G(q) = -sum_p m_p g^T U_pi r_p: the gravity torques.",
        params: &[Param::Q],
        shape: Shape::Vector,
    },
    FnSpec {
        name: "friction",
        doc: "b(qd) = N^2 B_m qd + |N| c(sign qd): viscous and Coulomb friction at the joints (Coulomb is 0 at qd = 0).",
        params: &[Param::Qd],
        shape: Shape::Vector,
    },
    FnSpec {
        name: "inverse_dynamics",
        doc: "tau = D(q) qdd + C(q, qd) qd + G(q) + b(qd).",
        params: &[Param::Q, Param::Qd, Param::Qdd],
        shape: Shape::Vector,
    },
    FnSpec {
        name: "forward_dynamics",
        doc: "qdd = D(q)^-1 (tau - C(q, qd) qd - G(q) - b(qd)), solved by an unrolled LDL^T of D.",
        params: &[Param::Q, Param::Qd, Param::Tau],
        shape: Shape::Vector,
    },
    FnSpec {
        name: "kinetic_energy",
        doc: "K = qd^T D(q) qd / 2 (including the rotors' reflected inertia).",
        params: &[Param::Q, Param::Qd],
        shape: Shape::Scalar,
    },
    FnSpec {
        name: "potential_energy",
        doc: "P = -sum_j m_j g^T T_j r_j: gravitational potential energy, zero at the base origin.",
        params: &[Param::Q],
        shape: Shape::Scalar,
    },
];

fn roots(model: &Model, name: &str) -> Vec<Id> {
    let flat = |m: &Vec<Vec<Id>>| m.iter().flatten().copied().collect::<Vec<Id>>();
    match name {
        "mass_matrix" => flat(&model.mass_matrix),
        "christoffel" => model.christoffel.iter().flatten().flatten().copied().collect(),
        "coriolis_matrix" => flat(&model.coriolis_matrix),
        "coriolis" => model.coriolis.clone(),
        "gravity" => model.gravity.clone(),
        "friction" => model.friction.clone(),
        "inverse_dynamics" => model.inverse_dynamics.clone(),
        "forward_dynamics" => model.forward_dynamics.clone(),
        "kinetic_energy" => vec![model.kinetic_energy],
        "potential_energy" => vec![model.potential_energy],
        _ => unreachable!("unknown function {name}"),
    }
}

/// Nests a flat list of results into array literals of the given shape.
fn nest(shape: Shape, n: usize, flat: Vec<TokenStream>) -> TokenStream {
    fn group(items: Vec<TokenStream>, n: usize) -> Vec<TokenStream> {
        items.chunks(n).map(|c| quote!([#(#c),*])).collect()
    }
    match shape {
        Shape::Scalar => flat.into_iter().next().expect("one result"),
        Shape::Vector => quote!([#(#flat),*]),
        Shape::Matrix => {
            let rows = group(flat, n);
            quote!([#(#rows),*])
        }
        Shape::Tensor3 => {
            let rows = group(group(flat, n), n);
            quote!([#(#rows),*])
        }
    }
}

/// The module's header items: DOF and JOINT_NAMES.
fn header_items(robot_name: &str, names: &[String]) -> TokenStream {
    let dof = Literal::usize_unsuffixed(names.len());
    let doc = format!(" Degrees of freedom of `{robot_name}`.");
    quote! {
        #[doc = #doc]
        pub const DOF: usize = #dof;
        /// The joint names, from base to tip.
        pub const JOINT_NAMES: [&str; DOF] = [#(#names),*];
    }
}

/// Emits every function of the API for a model.
pub fn module(robot: &Robot, model: &Model, options: &Options) -> Module {
    let names: Vec<String> = robot.joints.iter().map(|j| j.name.clone()).collect();
    let mut tokens = header_items(&robot.name, &names);
    let mut stats = Vec::new();
    for spec in &FUNCTIONS {
        let body = rust::body(&model.graph, &roots(model, spec.name));
        let name = format_ident!("{}", spec.name);
        let params = rust::params(spec.params, &body.reads);
        let ret = spec.shape.ty();
        let result = nest(spec.shape, model.dof, body.results);
        let stmts = body.stmts;
        let doc = format!(" {}", spec.doc);
        let ops = format!(" Cost: {}.", body.ops);
        tokens.extend(quote! {
            #[doc = #doc]
            #[doc = ""]
            #[doc = #ops]
            #[must_use]
            pub fn #name(#params) -> #ret {
                #(#stmts)*
                #result
            }
        });
        stats.push(FnStats { name: spec.name, ops: body.ops });
    }
    if options.nalgebra {
        tokens.extend(nalgebra_items());
    }
    Module { tokens, stats }
}

/// The same API with stub bodies, emitted after a compile error so that the error is the only
/// one. The functions are generic over the array length, so calls with any DOF type-check.
pub fn stub(dof: usize) -> TokenStream {
    let names: Vec<String> = (1..=dof).map(|i| format!("q{i}")).collect();
    let mut tokens = header_items("(invalid robot file)", &names);
    for spec in &FUNCTIONS {
        let name = format_ident!("{}", spec.name);
        let params = spec.params.iter().map(|p| {
            let p = format_ident!("_{}", p.name());
            quote!(#p: &[f64; N])
        });
        let ret = match spec.shape {
            Shape::Scalar => quote!(f64),
            Shape::Vector => quote!([f64; N]),
            Shape::Matrix => quote!([[f64; N]; N]),
            Shape::Tensor3 => quote!([[[f64; N]; N]; N]),
        };
        tokens.extend(quote! {
            #[allow(clippy::all, missing_docs)]
            pub fn #name<const N: usize>(#(#params),*) -> #ret {
                ::core::panic!("dyngen: the robot file has errors")
            }
        });
    }
    tokens
}

fn nalgebra_items() -> TokenStream {
    quote! {
        /// The same functions over nalgebra's fixed-size types.
        pub mod na {
            use super::DOF;
            /// A joint-space vector.
            pub type Vector = ::nalgebra::SVector<f64, DOF>;
            /// A joint-space matrix.
            pub type Matrix = ::nalgebra::SMatrix<f64, DOF, DOF>;
            fn arr(v: &Vector) -> [f64; DOF] {
                ::core::array::from_fn(|i| v[i])
            }
            fn mat(m: [[f64; DOF]; DOF]) -> Matrix {
                Matrix::from_fn(|i, j| m[i][j])
            }
            /// See [`super::mass_matrix`].
            #[must_use]
            pub fn mass_matrix(q: &Vector) -> Matrix {
                mat(super::mass_matrix(&arr(q)))
            }
            /// See [`super::christoffel`]: element `k` is the matrix `[i][j]` of c_kij.
            #[must_use]
            pub fn christoffel(q: &Vector) -> [Matrix; DOF] {
                super::christoffel(&arr(q)).map(mat)
            }
            /// See [`super::coriolis_matrix`].
            #[must_use]
            pub fn coriolis_matrix(q: &Vector, qd: &Vector) -> Matrix {
                mat(super::coriolis_matrix(&arr(q), &arr(qd)))
            }
            /// See [`super::coriolis`].
            #[must_use]
            pub fn coriolis(q: &Vector, qd: &Vector) -> Vector {
                Vector::from(super::coriolis(&arr(q), &arr(qd)))
            }
            /// See [`super::gravity`].
            #[must_use]
            pub fn gravity(q: &Vector) -> Vector {
                Vector::from(super::gravity(&arr(q)))
            }
            /// See [`super::friction`].
            #[must_use]
            pub fn friction(qd: &Vector) -> Vector {
                Vector::from(super::friction(&arr(qd)))
            }
            /// See [`super::inverse_dynamics`].
            #[must_use]
            pub fn inverse_dynamics(q: &Vector, qd: &Vector, qdd: &Vector) -> Vector {
                Vector::from(super::inverse_dynamics(&arr(q), &arr(qd), &arr(qdd)))
            }
            /// See [`super::forward_dynamics`].
            #[must_use]
            pub fn forward_dynamics(q: &Vector, qd: &Vector, tau: &Vector) -> Vector {
                Vector::from(super::forward_dynamics(&arr(q), &arr(qd), &arr(tau)))
            }
            /// See [`super::kinetic_energy`].
            #[must_use]
            pub fn kinetic_energy(q: &Vector, qd: &Vector) -> f64 {
                super::kinetic_energy(&arr(q), &arr(qd))
            }
            /// See [`super::potential_energy`].
            #[must_use]
            pub fn potential_energy(q: &Vector) -> f64 {
                super::potential_energy(&arr(q))
            }
        }
    }
}

/// The module as formatted source text with its `@generated` header, as `dyngen::Builder`
/// writes it.
pub fn format_file(source: &str, tokens: &TokenStream) -> String {
    let file: syn::File = syn::parse2(tokens.clone()).expect("emitted tokens parse as a Rust file");
    let body = prettyplease::unparse(&file);
    format!(
        "// @generated by dyngen {} from `{}`. DO NOT EDIT.\n// Closed-form Lagrange-Euler dynamics; regenerate by rebuilding.\n\n{}",
        env!("CARGO_PKG_VERSION"),
        source,
        body
    )
}
