//! The one table of emitted functions. Each entry is a function's name, its arguments, the
//! shape of its result, its doc line and how it is computed; the module text, the nalgebra
//! wrappers, the error stub, the CLI's function list and `stats`, and the README's API list
//! (which a test checks) all come from it. Adding an output is one entry and its derivation.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::integrators;
use crate::lagrange::Model;
use crate::sym::Id;

/// An argument of an emitted function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arg {
    /// `q: &[f64; DOF]`, joint positions.
    Q,
    /// `qd: &[f64; DOF]`, joint velocities.
    Qd,
    /// `qdd: &[f64; DOF]`, joint accelerations.
    Qdd,
    /// `tau: &[f64; DOF]`, joint torques and forces.
    Tau,
    /// `volts: &[f64; DOF]`, armature voltages.
    Volts,
    /// `dt: f64`, a time step.
    Dt,
}

impl Arg {
    /// The parameter's name.
    pub fn name(self) -> &'static str {
        match self {
            Arg::Q => "q",
            Arg::Qd => "qd",
            Arg::Qdd => "qdd",
            Arg::Tau => "tau",
            Arg::Volts => "volts",
            Arg::Dt => "dt",
        }
    }

    /// Whether it is a joint-space array (else a scalar).
    pub fn is_array(self) -> bool {
        self != Arg::Dt
    }
}

/// A dimension of a result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// The number of joints.
    Dof,
    /// A fixed size, such as 4 for a homogeneous transform.
    Fixed(usize),
}

/// The shape of a result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `f64`.
    Scalar,
    /// `[f64; n]`.
    Vector(Dim),
    /// `[[f64; cols]; rows]`, as `Matrix(rows, cols)`.
    Matrix(Dim, Dim),
    /// `[[[f64; DOF]; DOF]; DOF]`.
    Tensor3,
    /// A tuple of shapes, such as the `(q, qd)` an integrator returns.
    Tuple(&'static [Shape]),
}

impl Shape {
    /// The number of `f64` entries, for `dof` joints.
    pub fn len(self, dof: usize) -> usize {
        let d = |d: Dim| match d {
            Dim::Dof => dof,
            Dim::Fixed(n) => n,
        };
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => d(n),
            Shape::Matrix(r, c) => d(r) * d(c),
            Shape::Tensor3 => dof * dof * dof,
            Shape::Tuple(parts) => parts.iter().map(|p| p.len(dof)).sum(),
        }
    }
}

/// One derivation of an output: its name, as `dyngen stats` reports it, and the result's
/// entries in row-major order.
pub struct Form {
    /// What the derivation is, in a few words.
    pub name: &'static str,
    /// The entries.
    pub roots: Vec<Id>,
}

fn form(name: &'static str, roots: Vec<Id>) -> Form {
    Form { name, roots }
}

/// How an output is computed.
#[derive(Clone, Copy)]
pub enum Body {
    /// Expressions of the model, in one or more forms; where there are several (tests check
    /// them equal), the cheapest is emitted.
    Graph(fn(&mut Model) -> Vec<Form>),
    /// Rust over other outputs (the integrators and the motor functions).
    Rust(fn() -> TokenStream),
}

/// When a module has an output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Needs {
    /// Always.
    Always,
    /// When every joint has DC-motor constants.
    Motors,
}

/// One emitted function.
#[derive(Clone, Copy)]
pub struct Output {
    /// The function's name.
    pub name: &'static str,
    /// Its doc line.
    pub doc: &'static str,
    /// Its arguments, in order.
    pub args: &'static [Arg],
    /// The shape of its result.
    pub shape: Shape,
    /// How it is computed.
    pub body: Body,
    /// When a module has it.
    pub needs: Needs,
}

const Q: &[Arg] = &[Arg::Q];
const Q_QD: &[Arg] = &[Arg::Q, Arg::Qd];
const STEP: &[Arg] = &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Dt];
const VECTOR: Shape = Shape::Vector(Dim::Dof);
const MATRIX: Shape = Shape::Matrix(Dim::Dof, Dim::Dof);
const STATE: Shape = Shape::Tuple(&[VECTOR, VECTOR]);

fn flat(m: Vec<Vec<Id>>) -> Vec<Id> {
    m.into_iter().flatten().collect()
}

/// Every function a module can have, in the order they are emitted.
pub const OUTPUTS: &[Output] = &[
    Output {
        name: "mass_matrix",
        doc: "D(q): the joint-space inertia matrix, with the reflected rotor inertia N^2 J_m on the diagonal.",
        args: Q,
        shape: MATRIX,
        // The trace form shares the entries' common factors where axes are parallel or
        // perpendicular; the composite-rigid-body recursion is cheaper for general geometry.
        body: Body::Graph(|m| {
            vec![form("trace", flat(m.mass_matrix())), form("composite-rigid-body", flat(m.mass_matrix_crba()))]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "christoffel",
        doc: "The Christoffel symbols of the first kind, `[k][i][j]` = c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2.",
        args: Q,
        shape: Shape::Tensor3,
        // Differentiating D is cheapest where D's entries are small; the spatial form, where the
        // geometry is general.
        body: Body::Graph(|m| {
            let tensor = |t: crate::lagrange::Tensor| t.into_iter().flatten().flatten().collect();
            vec![form("derivatives of D", tensor(m.christoffel())), form("spatial", tensor(m.christoffel_spatial()))]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "coriolis_matrix",
        doc: "C(q, qd) with C_kj = sum_i c_kij qd_i, so that Ddot - 2C is skew-symmetric.",
        args: Q_QD,
        shape: MATRIX,
        body: Body::Graph(|m| {
            vec![
                form("derivatives of D", flat(m.coriolis_matrix())),
                form("spatial", flat(m.coriolis_matrix_spatial())),
                form("momentum", flat(m.coriolis_matrix_momentum())),
            ]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "coriolis",
        doc: "C(q, qd) qd: the Coriolis and centrifugal torques.",
        args: Q_QD,
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("newton-euler", m.coriolis_rne())]),
        needs: Needs::Always,
    },
    Output {
        name: "gravity",
        doc: "G(q) = -sum_p m_p g^T U_pi r_p: the gravity torques.",
        args: Q,
        shape: VECTOR,
        // The Newton-Euler pass is cheapest for general geometry (the Panda's), the
        // Lagrange-Euler sum for arms whose axes are parallel or perpendicular.
        body: Body::Graph(|m| vec![form("newton-euler", m.gravity_rne()), form("lagrange", m.gravity())]),
        needs: Needs::Always,
    },
    Output {
        name: "friction",
        doc: "b(qd) = N^2 B_m qd + |N| c(sign qd): viscous and Coulomb friction at the joints (Coulomb is 0 at qd = 0).",
        args: &[Arg::Qd],
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("joints", m.friction())]),
        needs: Needs::Always,
    },
    Output {
        name: "inverse_dynamics",
        doc: "tau = D(q) qdd + C(q, qd) qd + G(q) + b(qd).",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("newton-euler", m.inverse_dynamics())]),
        needs: Needs::Always,
    },
    Output {
        name: "forward_dynamics",
        doc: "qdd = D(q)^-1 (tau - C(q, qd) qd - G(q) - b(qd)), solved by an unrolled LDL^T of D.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau],
        shape: VECTOR,
        body: Body::Graph(|m| {
            vec![form("ldlt of trace D", m.forward_dynamics()), form("ldlt of recursive D", m.forward_dynamics_crba())]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "kinetic_energy",
        doc: "K = qd^T D(q) qd / 2 (including the rotors' reflected inertia).",
        args: Q_QD,
        shape: Shape::Scalar,
        body: Body::Graph(|m| {
            vec![form("qd D qd", vec![m.kinetic_energy()]), form("velocities", vec![m.kinetic_energy_rne()])]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "potential_energy",
        doc: "P = -sum_j m_j g^T T_j r_j: gravitational potential energy, zero at the base origin.",
        args: Q,
        shape: Shape::Scalar,
        body: Body::Graph(|m| vec![form("frames", vec![m.potential_energy()])]),
        needs: Needs::Always,
    },
    Output {
        name: "end_effector_pose",
        doc: "The homogeneous transform of the tip frame in the base frame: A_1 .. A_N for a DH table; for a URDF, the `tip` link's frame, or the child link of the last movable joint.",
        args: Q,
        shape: Shape::Matrix(Dim::Fixed(4), Dim::Fixed(4)),
        body: Body::Graph(|m| {
            let rows = |t: [[Id; 4]; 4]| t.into_iter().flatten().collect();
            vec![
                form("frames", rows(m.end_effector_pose())),
                form("recursive frames", rows(m.end_effector_pose_recursive())),
            ]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "jacobian",
        doc: "The geometric Jacobian of the tip frame's origin, `[row][joint]` with rows [vx, vy, vz, wx, wy, wz] in base-frame axes (Pinocchio's LOCAL_WORLD_ALIGNED, the Robotics Toolbox's jacob0).",
        args: Q,
        shape: Shape::Matrix(Dim::Fixed(6), Dim::Dof),
        body: Body::Graph(|m| {
            vec![form("frames", flat(m.jacobian())), form("recursive frames", flat(m.jacobian_recursive()))]
        }),
        needs: Needs::Always,
    },
    Output {
        name: "rk4_step",
        doc: "One classical Runge-Kutta step of `dt` under the constant torque `tau`, friction included: returns the new `(q, qd)`.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::rk4_step),
        needs: Needs::Always,
    },
    Output {
        name: "rk4_step_frictionless",
        doc: "[`rk4_step`] with friction switched off: b(qd) is added back to the torque at every stage, so it cancels exactly.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::rk4_step_frictionless),
        needs: Needs::Always,
    },
    Output {
        name: "semi_implicit_euler_step",
        doc: "One semi-implicit (symplectic) Euler step: qd' = qd + dt qdd(q, qd), q' = q + dt qd'.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::semi_implicit_euler_step),
        needs: Needs::Always,
    },
    Output {
        name: "semi_implicit_euler_step_frictionless",
        doc: "[`semi_implicit_euler_step`] with friction switched off.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::semi_implicit_euler_step_frictionless),
        needs: Needs::Always,
    },
    Output {
        name: "motor_voltages",
        doc: "The armature voltages that produce `qdd` at `(q, qd)`: `V_i = (tau_i + N^2 K_T K_E / R qd_i) R / (N K_T)` with tau from [`inverse_dynamics`].",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: VECTOR,
        body: Body::Rust(integrators::motor_voltages),
        needs: Needs::Motors,
    },
    Output {
        name: "forward_dynamics_voltage",
        doc: "The joint accelerations under armature voltages `volts`: [`forward_dynamics`] of `tau_i = (N K_T / R) V_i - (N^2 K_T K_E / R) qd_i`.",
        args: &[Arg::Q, Arg::Qd, Arg::Volts],
        shape: VECTOR,
        body: Body::Rust(integrators::forward_dynamics_voltage),
        needs: Needs::Motors,
    },
];

/// The names of the functions computed from the model's expressions, in emission order: what
/// `dyngen stats` counts.
pub fn function_names() -> impl Iterator<Item = &'static str> {
    OUTPUTS.iter().filter(|o| matches!(o.body, Body::Graph(_))).map(|o| o.name)
}

/// The Rust type of a shape, with `n` for the joint count (`DOF`, or a stub's `N`).
pub fn rust_type(shape: Shape, n: &TokenStream) -> TokenStream {
    let dim = |d: Dim| match d {
        Dim::Dof => n.clone(),
        Dim::Fixed(k) => {
            let k = proc_macro2::Literal::usize_unsuffixed(k);
            quote!(#k)
        }
    };
    match shape {
        Shape::Scalar => quote!(f64),
        Shape::Vector(d) => {
            let d = dim(d);
            quote!([f64; #d])
        }
        Shape::Matrix(r, c) => {
            let (r, c) = (dim(r), dim(c));
            quote!([[f64; #c]; #r])
        }
        Shape::Tensor3 => quote!([[[f64; #n]; #n]; #n]),
        Shape::Tuple(parts) => {
            let parts = parts.iter().map(|p| rust_type(*p, n));
            quote!((#(#parts),*))
        }
    }
}

/// The parameter list over arrays of length `n`; parameters named in `unread` get a `_`.
pub fn parameters(args: &[Arg], n: &TokenStream, unread: impl Fn(Arg) -> bool) -> TokenStream {
    let list = args.iter().map(|&a| {
        let name = if unread(a) { format_ident!("_{}", a.name()) } else { format_ident!("{}", a.name()) };
        if a.is_array() { quote!(#name: &[f64; #n]) } else { quote!(#name: f64) }
    });
    quote!(#(#list),*)
}

/// A shape written as Rust, for documentation: `[[f64; DOF]; DOF]`.
pub fn type_text(shape: Shape) -> String {
    let dim = |d: Dim| match d {
        Dim::Dof => "DOF".to_string(),
        Dim::Fixed(k) => k.to_string(),
    };
    match shape {
        Shape::Scalar => "f64".into(),
        Shape::Vector(d) => format!("[f64; {}]", dim(d)),
        Shape::Matrix(r, c) => format!("[[f64; {}]; {}]", dim(c), dim(r)),
        Shape::Tensor3 => "[[[f64; DOF]; DOF]; DOF]".into(),
        Shape::Tuple(parts) => format!("({})", parts.iter().map(|p| type_text(*p)).collect::<Vec<_>>().join(", ")),
    }
}

impl Output {
    /// The signature as the README lists it: `pub fn name(q: &[f64; DOF]) -> [f64; DOF];`.
    pub fn signature(&self) -> String {
        let params: Vec<String> = self
            .args
            .iter()
            .map(|a| if a.is_array() { format!("{}: &[f64; DOF]", a.name()) } else { format!("{}: f64", a.name()) })
            .collect();
        format!("pub fn {}({}) -> {};", self.name, params.join(", "), type_text(self.shape))
    }
}
