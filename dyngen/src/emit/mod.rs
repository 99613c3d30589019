//! Emission: the model as a Rust module of closed-form functions.

mod blocks;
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
    /// The result type over arrays of length `n` (`DOF`, or a stub's generic `N`).
    fn ty(self, n: &TokenStream) -> TokenStream {
        match self {
            Shape::Scalar => quote!(f64),
            Shape::Vector => quote!([f64; #n]),
            Shape::Matrix => quote!([[f64; #n]; #n]),
            Shape::Tensor3 => quote!([[[f64; #n]; #n]; #n]),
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

/// The names of the ten dynamics functions every module has, in the order they are emitted.
pub fn function_names() -> impl Iterator<Item = &'static str> {
    FUNCTIONS.iter().map(|f| f.name)
}

/// The forms a function can be emitted from, each a list of roots. Where there are two, tests
/// check them equal and the cheaper is emitted: gravity's Newton-Euler pass (cheapest for general
/// geometry, the Panda's) and its Lagrange-Euler sum (cheapest for arms whose axes are parallel
/// or perpendicular).
fn forms(model: &Model, name: &str) -> Vec<Vec<Id>> {
    let flat = |m: &Vec<Vec<Id>>| m.iter().flatten().copied().collect::<Vec<Id>>();
    let one = match name {
        "mass_matrix" => flat(&model.mass_matrix),
        "christoffel" => model.christoffel.iter().flatten().flatten().copied().collect(),
        "coriolis_matrix" => flat(&model.coriolis_matrix),
        "coriolis" => model.coriolis_rne.clone(),
        "gravity" => return vec![model.gravity_rne.clone(), model.gravity.clone()],
        "friction" => model.friction.clone(),
        "inverse_dynamics" => model.inverse_dynamics.clone(),
        "forward_dynamics" => model.forward_dynamics.clone(),
        "kinetic_energy" => vec![model.kinetic_energy],
        "potential_energy" => vec![model.potential_energy],
        _ => unreachable!("unknown function {name}"),
    };
    vec![one]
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
        let body = forms(model, spec.name)
            .iter()
            .map(|roots| rust::body(&model.graph, roots))
            .min_by_key(|body| body.ops.total())
            .expect("every function has a form");
        let name = format_ident!("{}", spec.name);
        let params = rust::params(spec.params, &body.reads);
        let ret = spec.shape.ty(&quote!(DOF));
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
    tokens.extend(kernel_items());
    tokens.extend(simulation_items());
    if let Some(motor) = motor_items(robot) {
        tokens.extend(motor);
    }
    if options.nalgebra {
        tokens.extend(nalgebra_items());
    }
    Module { tokens, stats }
}

/// The same API with stub bodies, emitted after a compile error so that the error is the only
/// one. `DOF` is the chain's when it is known (0 otherwise); the functions are generic over the
/// array length, so calls with any DOF type-check.
pub fn stub(dof: Option<usize>) -> TokenStream {
    let names: Vec<String> = (1..=dof.unwrap_or(0)).map(|i| format!("q{i}")).collect();
    let mut tokens = header_items("(invalid robot file)", &names);
    for spec in &FUNCTIONS {
        let name = format_ident!("{}", spec.name);
        let params = spec.params.iter().map(|p| {
            let p = format_ident!("_{}", p.name());
            quote!(#p: &[f64; N])
        });
        let ret = spec.shape.ty(&quote!(N));
        tokens.extend(quote! {
            #[allow(clippy::all, missing_docs)]
            pub fn #name<const N: usize>(#(#params),*) -> #ret {
                ::core::panic!("dyngen: the robot file has errors")
            }
        });
    }
    tokens.extend(quote! {
        #[allow(clippy::all, missing_docs)]
        pub fn rk4_step<const N: usize>(_q: &[f64; N], _qd: &[f64; N], _tau: &[f64; N], _dt: f64) -> ([f64; N], [f64; N]) {
            ::core::panic!("dyngen: the robot file has errors")
        }
        #[allow(clippy::all, missing_docs)]
        pub fn rk4_step_frictionless<const N: usize>(_q: &[f64; N], _qd: &[f64; N], _tau: &[f64; N], _dt: f64) -> ([f64; N], [f64; N]) {
            ::core::panic!("dyngen: the robot file has errors")
        }
        #[allow(clippy::all, missing_docs)]
        pub fn semi_implicit_euler_step<const N: usize>(_q: &[f64; N], _qd: &[f64; N], _tau: &[f64; N], _dt: f64) -> ([f64; N], [f64; N]) {
            ::core::panic!("dyngen: the robot file has errors")
        }
        #[allow(clippy::all, missing_docs)]
        pub fn semi_implicit_euler_step_frictionless<const N: usize>(_q: &[f64; N], _qd: &[f64; N], _tau: &[f64; N], _dt: f64) -> ([f64; N], [f64; N]) {
            ::core::panic!("dyngen: the robot file has errors")
        }
        #[allow(clippy::all, missing_docs)]
        pub fn motor_voltages<const N: usize>(_q: &[f64; N], _qd: &[f64; N], _qdd: &[f64; N]) -> [f64; N] {
            ::core::panic!("dyngen: the robot file has errors")
        }
        #[allow(clippy::all, missing_docs)]
        pub fn forward_dynamics_voltage<const N: usize>(_q: &[f64; N], _qd: &[f64; N], _volts: &[f64; N]) -> [f64; N] {
            ::core::panic!("dyngen: the robot file has errors")
        }
    });
    tokens
}

/// The helpers the function bodies call: `fma` and the batched `sin_cos` of `kernel.rs`.
fn kernel_items() -> TokenStream {
    include_str!("kernel.rs").parse().expect("kernel.rs is valid Rust")
}

/// Integrators over `forward_dynamics`: allocation-free, no dependency.
fn simulation_items() -> TokenStream {
    quote! {
        /// One classical Runge-Kutta step of `dt` under the constant torque `tau`, friction
        /// included: returns the new `(q, qd)`.
        #[must_use]
        pub fn rk4_step(q: &[f64; DOF], qd: &[f64; DOF], tau: &[f64; DOF], dt: f64) -> ([f64; DOF], [f64; DOF]) {
            rk4(q, qd, dt, |q, qd| forward_dynamics(q, qd, tau))
        }
        /// [`rk4_step`] with friction switched off: b(qd) is added back to the torque at every
        /// stage, so it cancels exactly.
        #[must_use]
        pub fn rk4_step_frictionless(q: &[f64; DOF], qd: &[f64; DOF], tau: &[f64; DOF], dt: f64) -> ([f64; DOF], [f64; DOF]) {
            rk4(q, qd, dt, |q, qd| forward_dynamics(q, qd, &without_friction(qd, tau)))
        }
        /// One semi-implicit (symplectic) Euler step: qd' = qd + dt qdd(q, qd), q' = q + dt qd'.
        #[must_use]
        pub fn semi_implicit_euler_step(q: &[f64; DOF], qd: &[f64; DOF], tau: &[f64; DOF], dt: f64) -> ([f64; DOF], [f64; DOF]) {
            let qdd = forward_dynamics(q, qd, tau);
            let qd1: [f64; DOF] = ::core::array::from_fn(|i| qd[i] + dt * qdd[i]);
            (::core::array::from_fn(|i| q[i] + dt * qd1[i]), qd1)
        }
        /// [`semi_implicit_euler_step`] with friction switched off.
        #[must_use]
        pub fn semi_implicit_euler_step_frictionless(q: &[f64; DOF], qd: &[f64; DOF], tau: &[f64; DOF], dt: f64) -> ([f64; DOF], [f64; DOF]) {
            semi_implicit_euler_step(q, qd, &without_friction(qd, tau), dt)
        }
        fn without_friction(qd: &[f64; DOF], tau: &[f64; DOF]) -> [f64; DOF] {
            let b = friction(qd);
            ::core::array::from_fn(|i| tau[i] + b[i])
        }
        fn rk4(q: &[f64; DOF], qd: &[f64; DOF], dt: f64, qdd: impl Fn(&[f64; DOF], &[f64; DOF]) -> [f64; DOF]) -> ([f64; DOF], [f64; DOF]) {
            let step = |x: &[f64; DOF], d: &[f64; DOF], h: f64| -> [f64; DOF] { ::core::array::from_fn(|i| x[i] + h * d[i]) };
            let a1 = qdd(q, qd);
            let (q2, v2) = (step(q, qd, dt / 2.0), step(qd, &a1, dt / 2.0));
            let a2 = qdd(&q2, &v2);
            let (q3, v3) = (step(q, &v2, dt / 2.0), step(qd, &a2, dt / 2.0));
            let a3 = qdd(&q3, &v3);
            let (q4, v4) = (step(q, &v3, dt), step(qd, &a3, dt));
            let a4 = qdd(&q4, &v4);
            (
                ::core::array::from_fn(|i| q[i] + dt / 6.0 * (qd[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i])),
                ::core::array::from_fn(|i| qd[i] + dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i])),
            )
        }
    }
}

/// The DC-motor functions, when every joint has its electrical constants. With the armature
/// inductance neglected, at joint i: `(N K_T / R) V = tau + (N^2 K_T K_E / R) qd`, where
/// `tau` is the full inverse dynamics (rotor inertia and friction included).
fn motor_items(robot: &Robot) -> Option<TokenStream> {
    let motors: Vec<(f64, crate::robot::Motor)> =
        robot.joints.iter().map(|j| j.actuator.motor.map(|m| (j.actuator.gear_ratio, m))).collect::<Option<_>>()?;
    // V = tau / gain + emf qd, and tau = gain V - back qd.
    let gain: Vec<TokenStream> =
        motors.iter().map(|(n, m)| rust::float_signed(n * m.torque_constant / m.resistance)).collect();
    let emf: Vec<TokenStream> = motors.iter().map(|(n, m)| rust::float_signed(n * m.back_emf)).collect();
    let back: Vec<TokenStream> =
        motors.iter().map(|(n, m)| rust::float_signed(n * n * m.torque_constant * m.back_emf / m.resistance)).collect();
    Some(quote! {
        /// Joint-side DC-motor gain N K_T / R per joint (torque per volt).
        pub const MOTOR_GAIN: [f64; DOF] = [#(#gain),*];
        /// Back-EMF per joint velocity, N K_E (volt per rad/s or per m/s).
        pub const MOTOR_EMF: [f64; DOF] = [#(#emf),*];
        /// Electrical damping N^2 K_T K_E / R per joint.
        pub const MOTOR_DAMPING: [f64; DOF] = [#(#back),*];
        /// The armature voltages that produce `qdd` at `(q, qd)`:
        /// `V_i = (tau_i + N^2 K_T K_E / R qd_i) R / (N K_T)` with tau from [`inverse_dynamics`].
        #[must_use]
        pub fn motor_voltages(q: &[f64; DOF], qd: &[f64; DOF], qdd: &[f64; DOF]) -> [f64; DOF] {
            let tau = inverse_dynamics(q, qd, qdd);
            ::core::array::from_fn(|i| tau[i] / MOTOR_GAIN[i] + MOTOR_EMF[i] * qd[i])
        }
        /// The joint accelerations under armature voltages `volts`:
        /// [`forward_dynamics`] of `tau_i = (N K_T / R) V_i - (N^2 K_T K_E / R) qd_i`.
        #[must_use]
        pub fn forward_dynamics_voltage(q: &[f64; DOF], qd: &[f64; DOF], volts: &[f64; DOF]) -> [f64; DOF] {
            let tau: [f64; DOF] = ::core::array::from_fn(|i| MOTOR_GAIN[i] * volts[i] - MOTOR_DAMPING[i] * qd[i]);
            forward_dynamics(q, qd, &tau)
        }
    })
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
    let file: syn::File =
        syn::parse2(tokens.clone()).unwrap_or_else(|e| panic!("emitted tokens parse as a Rust file: {e}"));
    let body = prettyplease::unparse(&file);
    format!(
        "// @generated by dyngen {} from `{}`. DO NOT EDIT.\n// Closed-form Lagrange-Euler dynamics; regenerate by rebuilding.\n\n{}",
        env!("CARGO_PKG_VERSION"),
        source,
        body
    )
}

#[cfg(test)]
mod kernel {
    include!("kernel.rs");

    /// Magnitudes from small angles to the fast path's limit and past it.
    fn samples() -> impl Iterator<Item = f64> {
        let mut x: u64 = 0x2545_f491_4f6c_dd1d;
        (0..400_000).map(move |i| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let u = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            u * [1e-9, 0.7, 4.0, 100.0, 1e4, 1e6, 3e6][i % 7]
        })
    }

    #[test]
    fn sin_cos_is_within_an_ulp_of_std() {
        let xs: Vec<f64> = samples().collect();
        for chunk in xs.chunks_exact(7) {
            let batch: [f64; 7] = chunk.try_into().expect("whole chunks");
            for (x, (s, c)) in batch.iter().zip(sin_cos(batch)) {
                let (s0, c0) = x.sin_cos();
                // One ulp of 1 bounds the absolute error; the reduction adds about |x| 1e-27.
                assert!(
                    (s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON,
                    "x = {x:e}: ({s}, {c}) vs ({s0}, {c0})"
                );
            }
        }
    }

    #[test]
    fn sin_cos_edges() {
        // Quadrant boundaries, signed zeros, the limit, and non-finite inputs.
        let pio2 = std::f64::consts::FRAC_PI_2;
        for k in -8..=8 {
            for d in [-1e-12, 0.0, 1e-12] {
                let x = k as f64 * pio2 + d;
                let [(s, c)] = sin_cos([x]);
                let (s0, c0) = x.sin_cos();
                assert!((s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON, "x = {x}");
            }
        }
        assert_eq!(sin_cos([0.0]), [(0.0, 1.0)]);
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let [(s, c)] = sin_cos([x]);
            assert!(s.is_nan() && c.is_nan(), "{x}");
            let [(s, c), _] = sin_cos([0.5, x]);
            assert_eq!((s, c), 0.5f64.sin_cos(), "a non-finite neighbour sends the batch to std");
        }
        for x in [1e6, -1e6, 1e6 + 1.0, 1e300] {
            let [(s, c)] = sin_cos([x]);
            let (s0, c0) = x.sin_cos();
            assert!((s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON, "x = {x}");
        }
    }

    #[test]
    fn fma_is_a_multiply_add() {
        assert_eq!(fma(3.0, 4.0, 5.0), 17.0);
        assert_eq!(fma(-0.5, 2.0, 1.0), 0.0);
    }
}
