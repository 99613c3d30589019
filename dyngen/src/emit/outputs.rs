//! The one table of emitted functions. Each entry is a function's name, its arguments, the
//! shape of its result, its doc line and how it is computed; the module text, the nalgebra
//! wrappers, the error stub, the CLI's function list and `stats`, and the README's API list
//! (which a test checks) all come from it. Adding an output is one entry and its derivation.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::integrators;
pub use super::types::{Dim, Sizes, TypeNames};
use crate::lagrange::Model;
use crate::sym::Id;

/// An argument of an emitted function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arg {
    /// `p: &[f64; NPARAMS]`, the standard parameters (see [`crate::lagrange::regressor`]).
    P,
    /// `q: &[f64; NQ]`, the positions: the joints' (`NQ = DOF`), or on a floating base the
    /// base's position and unit quaternion `[x, y, z, qx, qy, qz, qw]` and then the joints'.
    Q,
    /// `qd: &[f64; DOF]`, joint velocities (on a floating base, the base's `[v, w]` in its own
    /// frame first).
    Qd,
    /// `qdd: &[f64; DOF]`, joint accelerations.
    Qdd,
    /// `tau: &[f64; DOF]`, joint torques and forces.
    Tau,
    /// `volts: &[f64; DOF]`, armature voltages.
    Volts,
    /// `dt: f64`, a time step.
    Dt,
    /// `mass: f64`, a payload's mass.
    Mass,
    /// `com: &[f64; 3]`, a payload's centre of mass.
    Com,
    /// `inertia_about_com: &[[f64; 3]; 3]`, a payload's inertia tensor about its centre of mass.
    InertiaAboutCom,
    /// `w: &[f64; 6]`, the external wrench on the tip frame: force then torque, base axes, at
    /// the frame's origin.
    TipWrench,
    /// `w: &[[f64; 6]; NFRAMES]`, the external wrench on each frame, as [`Arg::TipWrench`].
    Wrenches,
    /// `contacts: &[bool; NFRAMES]`, which frames touch the ground.
    Contacts,
    /// `restitution: f64`, an impact's coefficient of restitution e (0 a plastic impact, 1 an
    /// elastic one).
    Restitution,
    /// `references: &[[f64; 3]; NFRAMES]`, where each contact is to be held: a point in the
    /// axes and origin of `frame_poses` (the world's on a floating base).
    References,
    /// `kp: f64`, a Baumgarte position gain (1/s^2).
    Kp,
    /// `kd: f64`, a Baumgarte velocity gain (1/s).
    Kd,
}

/// The type of an argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArgType {
    /// `f64`.
    Scalar,
    /// `&[f64; n]`.
    Array(Dim),
    /// `&[[f64; c]; r]`, rows outer.
    Matrix(Dim, Dim),
    /// `&[bool; n]`.
    Flags(Dim),
}

impl Arg {
    /// The parameter's name.
    pub fn name(self) -> &'static str {
        match self {
            Arg::P => "p",
            Arg::Q => "q",
            Arg::Qd => "qd",
            Arg::Qdd => "qdd",
            Arg::Tau => "tau",
            Arg::Volts => "volts",
            Arg::Dt => "dt",
            Arg::Mass => "mass",
            Arg::Com => "com",
            Arg::InertiaAboutCom => "inertia_about_com",
            Arg::TipWrench | Arg::Wrenches => "w",
            Arg::Contacts => "contacts",
            Arg::Restitution => "restitution",
            Arg::References => "references",
            Arg::Kp => "kp",
            Arg::Kd => "kd",
        }
    }

    /// Its type.
    pub fn ty(self) -> ArgType {
        match self {
            Arg::P => ArgType::Array(Dim::Params),
            Arg::Q => ArgType::Array(Dim::Nq),
            Arg::Qd | Arg::Qdd | Arg::Tau | Arg::Volts => ArgType::Array(Dim::Dof),
            Arg::Dt | Arg::Mass | Arg::Restitution | Arg::Kp | Arg::Kd => ArgType::Scalar,
            Arg::Com => ArgType::Array(Dim::Fixed(3)),
            Arg::InertiaAboutCom => ArgType::Matrix(Dim::Fixed(3), Dim::Fixed(3)),
            Arg::TipWrench => ArgType::Array(Dim::Fixed(6)),
            Arg::Wrenches => ArgType::Matrix(Dim::Frames, Dim::Fixed(6)),
            Arg::Contacts => ArgType::Flags(Dim::Frames),
            Arg::References => ArgType::Matrix(Dim::Frames, Dim::Fixed(3)),
        }
    }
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
    /// `[[[f64; cols]; rows]; planes]`, as `Array3(planes, rows, cols)`.
    Array3(Dim, Dim, Dim),
    /// A tuple of shapes, such as the `(q, qd)` an integrator returns.
    Tuple(&'static [Shape]),
}

impl Shape {
    /// Whether a dimension of the shape is `d`.
    pub fn has(self, d: Dim) -> bool {
        match self {
            Shape::Scalar => false,
            Shape::Vector(n) => n == d,
            Shape::Matrix(r, c) => r == d || c == d,
            Shape::Array3(p, r, c) => p == d || r == d || c == d,
            Shape::Tuple(parts) => parts.iter().any(|p| p.has(d)),
        }
    }

    /// The number of `f64` entries.
    pub fn len(self, s: &Sizes) -> usize {
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => s.of(n),
            Shape::Matrix(r, c) => s.of(r) * s.of(c),
            Shape::Array3(p, r, c) => s.of(p) * s.of(r) * s.of(c),
            Shape::Tuple(parts) => parts.iter().map(|p| p.len(s)).sum(),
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
    /// them equal), the cheapest is emitted. The roots are in the graph of the model that
    /// [`Output::model`] names.
    Graph(fn(&mut Model) -> Vec<Form>),
    /// Rust over other outputs (the integrators and the motor functions), given the types
    /// (the entry type, and whether the base floats).
    Rust(fn(&TypeNames) -> TokenStream),
}

/// When a module has an output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Needs {
    /// Always.
    Always,
    /// When every joint has DC-motor constants.
    Motors,
    /// When a joint has a spring.
    Springs,
    /// Unless identification is switched off ([`super::Options::identification`]).
    Identification,
    /// Unless the derivatives are switched off ([`super::Options::derivatives`]).
    Derivatives,
    /// When the joints form one chain, which has one tip.
    Chain,
    /// When the robot names frames (a tree's leaves).
    Frames,
    /// When the joints form one chain and the robot names no frames: the tip is then the one
    /// frame external wrenches act on.
    Tip,
    /// When the base floats.
    Floating,
    /// With the derivatives, or on a floating base with frames (whose `contact_dynamics`
    /// calls it).
    Inverse,
    /// With frames, on either base: the contact points.
    Contacts,
    /// With frames and `contact_derivatives` on.
    FrameDerivatives,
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
    /// Which model's graph the forms are in.
    pub model: Which,
    /// Which bases' modules have it ([`Model::floating`] for a floating base).
    pub bases: Bases,
}

/// The modules an output is in, by their robot's base.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bases {
    /// Fixed bases only.
    Fixed,
    /// Floating bases only (where a fixed base has an entry of the same name written otherwise).
    Floating,
    /// Both.
    Both,
}

impl Bases {
    /// Whether a module whose base floats (or not) has the output.
    pub fn has(self, floating: bool) -> bool {
        match self {
            Bases::Fixed => !floating,
            Bases::Floating => floating,
            Bases::Both => true,
        }
    }
}

/// Which model an output's expressions belong to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// The robot's own numbers, baked in as constants.
    Baked,
    /// The standard parameters as `p[k]`, read at run time ([`Model::runtime`]).
    Runtime,
}

const Q: &[Arg] = &[Arg::Q];
const Q_QD: &[Arg] = &[Arg::Q, Arg::Qd];
/// `[[[f64; DOF]; CONTACT_ROWS]; NFRAMES]`: a derivative of each frame's contact rows (its
/// three linear ones, or its six with surface contacts).
const FRAME_ROWS: Shape = Shape::Array3(Dim::Frames, Dim::ContactRows, Dim::Dof);
/// `[[f64; CONTACT_ROWS]; NFRAMES]`: each contact's force (and torque, with surface contacts).
const CONTACT_FORCES: Shape = Shape::Matrix(Dim::Frames, Dim::ContactRows);
const STEP: &[Arg] = &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Dt];
const VECTOR: Shape = Shape::Vector(Dim::Dof);
const MATRIX: Shape = Shape::Matrix(Dim::Dof, Dim::Dof);
const STATE: Shape = Shape::Tuple(&[Shape::Vector(Dim::Nq), VECTOR]);

/// The forms an output has on one kind of root alone: `fixed` on a fixed base, `moving` on a
/// moving root (a free flyer). The one place `emit/outputs.rs` asks which base the model has.
fn by_root(
    m: &mut Model,
    fixed: impl FnOnce(&mut Model) -> Vec<Form>,
    moving: impl FnOnce(&mut Model) -> Vec<Form>,
) -> Vec<Form> {
    if m.is_floating() { moving(m) } else { fixed(m) }
}

/// The forms an output has on a fixed base alone: the Lagrange-Euler trace forms, and those
/// on the Christoffel symbols, the momentum, the recursive chain and the bodies' velocities,
/// which are written for a root that does not move.
fn on_a_fixed_base(m: &mut Model, forms: impl FnOnce(&mut Model) -> Vec<Form>) -> Vec<Form> {
    by_root(m, forms, |_| Vec::new())
}

/// The forward dynamics: through the factored trace D (a fixed base's), through the factored
/// recursive D (on a floating base, the base's coordinates a chain at the root), and (without
/// mimic joints) by the articulated-body algorithm, which needs no D; the cheapest is emitted
/// (the last on the Talos humanoid, the second on solo12).
fn forward_dynamics_forms(m: &mut Model) -> Vec<Form> {
    let [trace, recursive] = factored(m);
    let mut forms = on_a_fixed_base(m, |m| vec![form(trace, m.forward_dynamics())]);
    forms.push(form(recursive, m.forward_dynamics_crba()));
    with_articulated_body(forms, m.forward_dynamics_aba())
}

/// The forward dynamics under external wrenches: [`forward_dynamics_forms`]'s forms at the wrenches'
/// torques added to tau.
fn external_forward_dynamics_forms(m: &mut Model) -> Vec<Form> {
    let [trace, recursive] = factored(m);
    let mut forms = on_a_fixed_base(m, |m| vec![form(trace, m.forward_dynamics_external())]);
    forms.push(form(recursive, m.forward_dynamics_external_crba()));
    with_articulated_body(forms, m.forward_dynamics_external_aba())
}

/// `forms` and, where it can be built, the articulated-body one.
fn with_articulated_body(mut forms: Vec<Form>, aba: Option<Vec<Id>>) -> Vec<Form> {
    forms.extend(aba.map(|roots| form("articulated-body", roots)));
    forms
}

/// The names of the two factored forms: LDL^T on a chain, LTDL (from the leaves) on a tree.
fn factored(m: &Model) -> [&'static str; 2] {
    if m.factored_from_leaves() {
        ["ltdl of trace D", "ltdl of recursive D"]
    } else {
        ["ldlt of trace D", "ldlt of recursive D"]
    }
}

fn flat(m: Vec<Vec<Id>>) -> Vec<Id> {
    m.into_iter().flatten().collect()
}

/// Every function a module can have, in the order they are emitted.
pub const OUTPUTS: &[Output] = &[
    Output {
        name: "mass_matrix",
        doc: "D(q), `[i][j]` = d_ij: the joint-space inertia matrix, symmetric, with the reflected rotor inertia N^2 J_m on the diagonal.",
        args: Q,
        shape: MATRIX,
        // The trace form shares the entries' common factors where axes are parallel or
        // perpendicular; the composite-rigid-body recursion is cheaper for general geometry.
        body: Body::Graph(|m| {
            let mut forms = on_a_fixed_base(m, |m| vec![form("trace", flat(m.mass_matrix()))]);
            forms.push(form("composite-rigid-body", flat(m.mass_matrix_crba())));
            forms
        }),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "christoffel",
        doc: "The Christoffel symbols of the first kind, `[k][i][j]` = c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2.",
        args: Q,
        shape: Shape::Array3(Dim::Dof, Dim::Dof, Dim::Dof),
        // Differentiating D is cheapest where D's entries are small; the spatial form, where the
        // geometry is general.
        body: Body::Graph(|m| {
            let tensor = |t: crate::lagrange::Tensor| t.into_iter().flatten().flatten().collect();
            vec![form("derivatives of D", tensor(m.christoffel())), form("spatial", tensor(m.christoffel_spatial()))]
        }),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "coriolis_matrix",
        doc: "C(q, qd), `[k][j]` = C_kj = sum_i c_kij qd_i, so that Ddot - 2C is skew-symmetric.",
        args: Q_QD,
        shape: MATRIX,
        body: Body::Graph(|m| {
            // On a fixed base, the Christoffel symbols' forms; on a moving root, the bodies'
            // twists (Pinocchio's form), which on a fixed base the tests compare alone.
            let mut forms = by_root(
                m,
                |m| {
                    vec![
                        form("derivatives of D", flat(m.coriolis_matrix())),
                        form("spatial", flat(m.coriolis_matrix_spatial())),
                        form("momentum", flat(m.coriolis_matrix_momentum())),
                    ]
                },
                |m| vec![form("bodies' twists (Echeandia-Wensing)", flat(m.coriolis_matrix_twists()))],
            );
            forms.extend(m.coriolis_matrix_composite().map(|c| form("composite (Echeandia-Wensing)", flat(c))));
            forms
        }),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "coriolis",
        doc: "C(q, qd) qd: the Coriolis and centrifugal torques.",
        args: Q_QD,
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("newton-euler", m.coriolis_rne())]),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "gravity",
        doc: "G(q) = -sum_p m_p g^T U_pi r_p: the gravity torques.",
        args: Q,
        shape: VECTOR,
        // The Newton-Euler pass is cheapest for general geometry (the Panda's), the
        // Lagrange-Euler sum for arms whose axes are parallel or perpendicular.
        body: Body::Graph(|m| {
            let mut forms = vec![form("newton-euler", m.gravity_rne())];
            forms.extend(on_a_fixed_base(m, |m| vec![form("lagrange", m.gravity())]));
            forms
        }),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "friction",
        doc: "b(qd) = N^2 B_m qd + |N| c(sign qd): viscous and Coulomb friction at the joints (Coulomb is 0 at qd = 0; in its smooth form, `smooth_coulomb = s`, c tanh(qd / s) for symmetric levels).",
        args: &[Arg::Qd],
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("joints", m.friction())]),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "spring",
        doc: "s(q) = k (q - q_ref): the joints' springs (MJCF's `stiffness` and `springref`, a TOML joint's `spring`), zero at a joint without one; part of [`inverse_dynamics`], and their energy of [`potential_energy`]; not part of [`gravity`] or [`friction`], nor of the regressor's parameters (`inverse_dynamics` is `regressor(..) * PARAMS + spring(q)`).",
        args: Q,
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("joints", m.spring())]),
        needs: Needs::Springs,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "inverse_dynamics",
        doc: "tau = D(q) qdd + C(q, qd) qd + G(q) + b(qd).",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("newton-euler", m.inverse_dynamics())]),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "forward_dynamics",
        doc: "qdd = D(q)^-1 (tau - C(q, qd) qd - G(q) - b(qd)), solved by an unrolled LDL^T of D, or by the articulated-body algorithm (which never forms D) where that takes fewer operations; `dyngen stats` names the form.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau],
        shape: VECTOR,
        body: Body::Graph(forward_dynamics_forms),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "inverse_dynamics_external",
        doc: "tau = D(q) qdd + C(q, qd) qd + G(q) + b(qd) - J(q)^T w: the torques that produce `qdd` while the environment applies the wrench `w` = [force, torque] on the tip frame, in base-frame axes at its origin (Pinocchio's `rnea` with `fext`). With `w` = 0 it is [`inverse_dynamics`].",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd, Arg::TipWrench],
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("newton-euler", m.inverse_dynamics_external())]),
        needs: Needs::Tip,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "inverse_dynamics_external",
        doc: "tau = D(q) qdd + C(q, qd) qd + G(q) + b(qd) - sum_i J_i(q)^T w_i: the torques that produce `qdd` while the environment applies the wrench `w[i]` = [force, torque] on frame `FRAMES[i]`, in base-frame axes at its origin (Pinocchio's `rnea` with `fext`; on a floating base, world axes). With `w` = 0 it is [`inverse_dynamics`].",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd, Arg::Wrenches],
        shape: VECTOR,
        body: Body::Graph(|m| vec![form("newton-euler", m.inverse_dynamics_external())]),
        needs: Needs::Frames,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "forward_dynamics_external",
        doc: "qdd under the torques `tau` and the wrench `w` on the tip frame (as [`inverse_dynamics_external`]): [`forward_dynamics`] at tau + J(q)^T w.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau, Arg::TipWrench],
        shape: VECTOR,
        body: Body::Graph(external_forward_dynamics_forms),
        needs: Needs::Tip,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "forward_dynamics_external",
        doc: "qdd under the torques `tau` and the wrenches `w` on the frames (as [`inverse_dynamics_external`]): [`forward_dynamics`] at tau + sum_i J_i(q)^T w_i.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Wrenches],
        shape: VECTOR,
        body: Body::Graph(external_forward_dynamics_forms),
        needs: Needs::Frames,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "kinetic_energy",
        doc: "K = qd^T D(q) qd / 2 (including the rotors' reflected inertia).",
        args: Q_QD,
        shape: Shape::Scalar,
        body: Body::Graph(|m| {
            let mut forms = vec![form("qd D qd", vec![m.kinetic_energy()])];
            forms.extend(on_a_fixed_base(m, |m| vec![form("velocities", vec![m.kinetic_energy_rne()])]));
            forms
        }),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "potential_energy",
        doc: "P = -sum_j m_j g^T T_j r_j: gravitational potential energy, zero at the base origin (on a floating base, at the world's origin).",
        args: Q,
        shape: Shape::Scalar,
        body: Body::Graph(|m| vec![form("frames", vec![m.potential_energy_world()])]),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "end_effector_pose",
        doc: "The homogeneous transform of the tip frame in the base frame, `[row][col]`: the rotation in rows and columns 0..3, the position in column 3, `[0, 0, 0, 1]` below; A_1 .. A_N for a DH table; for a URDF, the `tip` link's frame, or the child link of the last movable joint.",
        args: Q,
        shape: Shape::Matrix(Dim::Fixed(4), Dim::Fixed(4)),
        body: Body::Graph(|m| {
            let rows = |t: [[Id; 4]; 4]| t.into_iter().flatten().collect();
            vec![
                form("frames", rows(m.end_effector_pose())),
                form("recursive frames", rows(m.end_effector_pose_recursive())),
            ]
        }),
        needs: Needs::Chain,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "jacobian",
        doc: "The geometric Jacobian of the tip frame's origin, `[row][joint]` with rows [vx, vy, vz, wx, wy, wz] in base-frame axes (Pinocchio's LOCAL_WORLD_ALIGNED, the Robotics Toolbox's jacob0).",
        args: Q,
        shape: Shape::Matrix(Dim::Fixed(6), Dim::Dof),
        body: Body::Graph(|m| {
            vec![form("frames", flat(m.jacobian())), form("recursive frames", flat(m.jacobian_recursive()))]
        }),
        needs: Needs::Chain,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "frame_poses",
        doc: "The homogeneous transform of each frame of `FRAMES` in the base frame (on a floating base, in the world), `[frame][row][col]`: each the rotation in rows and columns 0..3, the position in column 3.",
        args: Q,
        shape: Shape::Array3(Dim::Frames, Dim::Fixed(4), Dim::Fixed(4)),
        body: Body::Graph(|m| {
            let rows = |ts: Vec<[[Id; 4]; 4]>| ts.into_iter().flatten().flatten().collect();
            let mut forms = vec![form("frames", rows(m.world_frame_poses()))];
            forms.extend(on_a_fixed_base(m, |m| vec![form("recursive frames", rows(m.frame_poses_recursive()))]));
            forms
        }),
        needs: Needs::Frames,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "frame_jacobians",
        doc: "The geometric Jacobian of each frame of `FRAMES` at its origin, `[frame][row][joint]` with rows [vx, vy, vz, wx, wy, wz] in base-frame axes (on a floating base, world axes, and the base's six columns first: Pinocchio's LOCAL_WORLD_ALIGNED); the columns of joints that do not move the frame are zero.",
        args: Q,
        shape: Shape::Array3(Dim::Frames, Dim::Fixed(6), Dim::Dof),
        body: Body::Graph(|m| {
            let all = |js: Vec<Vec<Vec<Id>>>| js.into_iter().flatten().flatten().collect();
            let mut forms = vec![form("frames", all(m.world_frame_jacobians()))];
            forms.extend(on_a_fixed_base(m, |m| vec![form("recursive frames", all(m.frame_jacobians_recursive()))]));
            forms
        }),
        needs: Needs::Frames,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "frame_drifts",
        doc: "Each frame's classical acceleration at zero acceleration, `[frame]` of [ax, ay, az, dwx, dwy, dwz] (J̇ qd, in the axes of `frame_jacobians`: Pinocchio's `getFrameClassicalAcceleration` in LOCAL_WORLD_ALIGNED at qdd = 0), so that the frame's acceleration is `frame_jacobians(q)[f] qdd + frame_drifts(q, qd)[f]`: what a contact constraint needs.",
        args: Q_QD,
        shape: Shape::Matrix(Dim::Frames, Dim::Fixed(6)),
        body: Body::Graph(|m| vec![form("rates of the frames", flat(m.frame_drifts()))]),
        needs: Needs::Frames,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "center_of_mass",
        doc: "The whole robot's centre of mass in the world, the base body's included.",
        args: Q,
        shape: Shape::Vector(Dim::Fixed(3)),
        body: Body::Graph(|m| vec![form("first moments", m.floating_center_of_mass())]),
        needs: Needs::Floating,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "com_jacobian",
        doc: "The Jacobian of the centre of mass, `[row][coordinate]` in world axes (Pinocchio's `jacobianCenterOfMass`).",
        args: Q,
        shape: Shape::Matrix(Dim::Fixed(3), Dim::Dof),
        body: Body::Graph(|m| vec![form("first moments differentiated", flat(m.floating_com_jacobian()))]),
        needs: Needs::Floating,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "centroidal_momentum_matrix",
        doc: "Orin's centroidal momentum matrix A_G, `[row][coordinate]`: A_G qd is the momentum about the centre of mass in world axes, linear then angular (Pinocchio's `computeCentroidalMap`).",
        args: Q,
        shape: Shape::Matrix(Dim::Fixed(6), Dim::Dof),
        body: Body::Graph(|m| {
            // Fewer operations either way, as the tree is deep or shallow: the composites turned
            // to the world once per joint (the Talos's 4087 operations where M's rows take
            // 5485), or M's base rows, each carried down through the joints below it (solo12's
            // 1468 where the other takes 1532, and 226 ns where it takes 367).
            vec![
                form("composites turned to the world", flat(m.floating_centroidal_momentum_matrix())),
                form(
                    "base rows of M at the centre of mass",
                    flat(m.floating_centroidal_momentum_matrix_from_mass_matrix()),
                ),
            ]
        }),
        needs: Needs::Floating,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "centroidal_momentum_drift",
        doc: "dA_G/dt qd: the rate of the centroidal momentum at zero acceleration, linear then angular (Pinocchio's `dhg` at a = 0).",
        args: Q_QD,
        shape: Shape::Vector(Dim::Fixed(6)),
        body: Body::Graph(|m| vec![form("newton-euler at the centre of mass", m.floating_centroidal_momentum_drift())]),
        needs: Needs::Floating,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "contact_dynamics",
        doc: "The forward dynamics with a rigid contact at each frame whose flag is set: M qdd + h = tau + sum_i J_i^T f_i and J_i qdd + drift_i = 0, J_i the rows of `frame_jacobians` the contact holds and drift_i those of `frame_drifts` (a point, CONTACT_3D: the three linear rows, the origin's classical acceleration held at 0; a surface of `SURFACE_CONTACTS`, CONTACT_6D: all six, the frame's spatial acceleration held at 0, p'' - w x p' = 0 and w' = 0, as Pinocchio holds it in LOCAL_WORLD_ALIGNED); returns qdd and each contact's force on the robot in world axes, `CONTACT_ROWS` per frame (with surfaces, force then torque about the frame's origin, a point's torque 0), zero where the flag is off. Solved through M^-1 (the tree's factorisation) and the small contact system `J M^-1 J^T f = -(J qdd_free + drift)` by LDL^T; redundant contacts (more rows than the coordinates they block, or dependent ones) make that system singular: a pivot below 1e-12 of its largest drops its direction, so qdd meets every contact and the forces are one of the many sets that do.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Contacts],
        shape: Shape::Tuple(&[VECTOR, CONTACT_FORCES]),
        body: Body::Rust(integrators::contact_dynamics),
        needs: Needs::Contacts,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "contact_dynamics_stabilised",
        doc: "[`contact_dynamics`] with Baumgarte stabilisation (Pinocchio's `BaumgarteCorrectorParameters` (Kp, Kd) in LOCAL_WORLD_ALIGNED, Crocoddyl's contact gains): each active contact's linear acceleration is held at `-kp (p_i - references[i]) - kd v_i` rather than 0, p_i the frame's origin (as `frame_poses` has it) and v_i its velocity (the linear rows of `frame_jacobians` times qd), so that a contact that drifted from its reference is brought back; a surface's angular acceleration is held at `-kd w_i`, its turn damped but not drawn back to an orientation (Pinocchio's CONTACT_6D with the reference turned as the frame is). With kp = kd = 0 it is `contact_dynamics`.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Contacts, Arg::References, Arg::Kp, Arg::Kd],
        shape: Shape::Tuple(&[VECTOR, CONTACT_FORCES]),
        body: Body::Rust(integrators::contact_dynamics_stabilised),
        needs: Needs::Contacts,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "impulse_dynamics",
        doc: "The velocity jump of an impact at each frame whose flag is set (Pinocchio's `impulseDynamics`): M (qd_after - qd) = sum_i J_i^T L_i and J_i qd_after = -restitution J_i qd (J_i the rows of `frame_jacobians` the contact holds, as in [`contact_dynamics`]: a point's linear three, a surface's six); returns qd_after and each contact's impulse on the robot in world axes, `CONTACT_ROWS` per frame as the forces of [`contact_dynamics`], zero where the flag is off. With restitution 0 the contacts end at rest; with 1 a single contact keeps the kinetic energy. Solved through M^-1 and the small contact system `J M^-1 J^T L = -(1 + restitution) J qd` by LDL^T, redundant contacts handled as in [`contact_dynamics`].",
        args: &[Arg::Q, Arg::Qd, Arg::Contacts, Arg::Restitution],
        shape: Shape::Tuple(&[VECTOR, CONTACT_FORCES]),
        body: Body::Rust(integrators::impulse_dynamics),
        needs: Needs::Contacts,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "inverse_dynamics_derivatives",
        doc: "(dtau/dq, dtau/dqd), each `[i][j]` = d tau_i / d x_j, of [`inverse_dynamics`]. dtau/dqd includes the friction's diagonal: the viscous coefficients, and the slope of Coulomb friction's smooth form when it has one; the sign form is piecewise constant in qd, so its derivative is 0 away from qd = 0 (and is taken as 0 there).",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: Shape::Tuple(&[MATRIX, MATRIX]),
        // tau's own graph differentiated (Newton-Euler); dtau/dqd also as 2 C + fv.
        body: Body::Graph(|m| {
            let pair = |(a, b): (crate::lagrange::Matrix, crate::lagrange::Matrix)| {
                flat(a).into_iter().chain(flat(b)).collect()
            };
            let mut forms = vec![
                form("newton-euler differentiated", pair(m.inverse_dynamics_derivatives())),
                form("carpentier-mansard identities", pair(m.inverse_dynamics_derivatives_analytic())),
            ];
            forms.extend(on_a_fixed_base(m, |m| {
                vec![
                    form("dq differentiated, dqd = 2 C (spatial) + fv", pair(m.inverse_dynamics_derivatives_spatial())),
                    form(
                        "dq differentiated, dqd = 2 C (momentum) + fv",
                        pair(m.inverse_dynamics_derivatives_momentum()),
                    ),
                ]
            }));
            let composite = m.inverse_dynamics_derivatives_composite();
            forms.extend(composite.map(|d| form("dq differentiated, dqd = 2 C (composite) + fv", pair(d))));
            forms
        }),
        needs: Needs::Derivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "forward_dynamics_derivatives",
        doc: "(dqdd/dq, dqdd/dqd, dqdd/dtau = D^-1), each `[i][j]` = d qdd_i / d x_j, at qdd = [`forward_dynamics`]`(q, qd, tau)`: dqdd/dx = -D^-1 dtau/dx, on the LDL^T the forward dynamics uses. Friction as in [`inverse_dynamics_derivatives`].",
        args: &[Arg::Q, Arg::Qd, Arg::Tau],
        shape: Shape::Tuple(&[MATRIX, MATRIX, MATRIX]),
        body: Body::Graph(|m| {
            let triple = |(a, b, c): (crate::lagrange::Matrix, crate::lagrange::Matrix, crate::lagrange::Matrix)| {
                flat(a).into_iter().chain(flat(b)).chain(flat(c)).collect()
            };
            let identities = if m.factored_from_leaves() {
                "ltdl of recursive D, dtau by identities"
            } else {
                "ldlt of recursive D, dtau by identities"
            };
            vec![
                form(factored(m)[0], triple(m.forward_dynamics_derivatives())),
                form(factored(m)[1], triple(m.forward_dynamics_derivatives_crba())),
                form(identities, triple(m.forward_dynamics_derivatives_analytic())),
            ]
            .into_iter()
            .chain(m.forward_dynamics_derivatives_crba_coriolis().map(|d| {
                let name = if m.factored_from_leaves() {
                    "ltdl of recursive D, dtau/dqd = 2 C + fv"
                } else {
                    "ldlt of recursive D, dtau/dqd = 2 C + fv"
                };
                form(name, triple(d))
            }))
            .collect()
        }),
        needs: Needs::Derivatives,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    // On a floating base M^-1 is dense (the base couples every joint), so the straight-line
    // -M^-1 dtau/dx has no zeros to skip: it is solved at run time instead, each row of the
    // right-hand sides a vector, through the tree-sparse factorisation of M.
    Output {
        name: "forward_dynamics_derivatives",
        doc: "(dqdd/dq, dqdd/dqd, dqdd/dtau = D^-1), each `[i][j]` = d qdd_i / d x_j, at qdd = [`forward_dynamics`]`(q, qd, tau)`, in the tangent space as [`inverse_dynamics_derivatives`] (Pinocchio's `computeABADerivatives`): dqdd/dx = -D^-1 dtau/dx, solved at run time through the LTDL factorisation of [`mass_matrix`] along [`PARENTS`], every right-hand side at once. Friction as in [`inverse_dynamics_derivatives`].",
        args: &[Arg::Q, Arg::Qd, Arg::Tau],
        shape: Shape::Tuple(&[MATRIX, MATRIX, MATRIX]),
        body: Body::Rust(integrators::floating_forward_dynamics_derivatives),
        needs: Needs::Derivatives,
        model: Which::Baked,
        bases: Bases::Floating,
    },
    Output {
        name: "mass_matrix_factor",
        doc: "M(q) factored as L^T D L along [`PARENTS`] (Featherstone's LTDL, from the leaves; rotor inertia included), in one matrix: `[k][k]` = 1 / D_k, `[k][i]` = L_ki for i an ancestor of k (L's unit diagonal implied), every other entry 0. [`mass_matrix_inverse`] and [`forward_dynamics_derivatives`] solve through it at run time.",
        args: Q,
        shape: MATRIX,
        body: Body::Graph(|m| vec![form("ltdl of recursive D", flat(m.mass_matrix_factor()))]),
        needs: Needs::Inverse,
        model: Which::Baked,
        bases: Bases::Floating,
    },
    Output {
        name: "mass_matrix_inverse",
        doc: "D(q)^-1, `[i][j]` (rotor inertia included), by an unrolled LDL^T of D; exactly symmetric.",
        args: Q,
        shape: MATRIX,
        body: Body::Graph(|m| {
            vec![
                form(factored(m)[0], flat(m.mass_matrix_inverse())),
                form(factored(m)[1], flat(m.mass_matrix_inverse_crba())),
            ]
        }),
        needs: Needs::Inverse,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "mass_matrix_inverse",
        doc: "M(q)^-1, `[i][j]` (rotor inertia included), solved at run time through the LTDL factorisation of [`mass_matrix`] along [`PARENTS`]; exactly symmetric.",
        args: Q,
        shape: MATRIX,
        body: Body::Rust(integrators::floating_mass_matrix_inverse),
        needs: Needs::Inverse,
        model: Which::Baked,
        bases: Bases::Floating,
    },
    Output {
        name: "inverse_dynamics_external_derivatives",
        doc: "(dtau/dq, dtau/dqd), each `[i][j]`, of [`inverse_dynamics_external`] at the accelerations `qdd` and the wrenches `w` (Pinocchio's `computeRNEADerivatives` with `fext`, in LOCAL_WORLD_ALIGNED); on a floating base the q-derivatives are in the tangent space, the wrenches fixed in world axes.",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd, Arg::Wrenches],
        shape: Shape::Tuple(&[MATRIX, MATRIX]),
        // The wrenches do not enter dtau/dqd, which is then inverse_dynamics_derivatives' own,
        // 2 C + fv where the composite C is cheaper than the pass differentiated.
        body: Body::Graph(|m| {
            let (dq, dqd) = m.inverse_dynamics_external_derivatives();
            let mut forms =
                vec![form("newton-euler differentiated", flat(dq.clone()).into_iter().chain(flat(dqd)).collect())];
            let (a, b) = m.inverse_dynamics_external_derivatives_analytic();
            forms.push(form(
                "carpentier-mansard identities, wrenches differentiated",
                flat(a).into_iter().chain(flat(b)).collect(),
            ));
            if let Some((_, dqd)) = m.inverse_dynamics_derivatives_composite() {
                forms.push(form(
                    "dq differentiated, dqd = 2 C (composite) + fv",
                    flat(dq).into_iter().chain(flat(dqd)).collect(),
                ));
            }
            forms
        }),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "frame_acceleration_derivatives",
        doc: "(d/dq, d/dqd), `[frame][row][coordinate]`, of each frame's classical acceleration `frame_jacobians(q)[f] qdd + frame_drifts(q, qd)[f]` at the accelerations `qdd`, its first `CONTACT_ROWS` rows (the linear three, or all six with surface contacts): what the derivatives of a contact need.",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: Shape::Tuple(&[FRAME_ROWS, FRAME_ROWS]),
        body: Body::Graph(|m| {
            let (dq, dqd) = m.frame_acceleration_derivatives();
            let (a, b) = m.frame_acceleration_derivatives_analytic();
            vec![
                form("frame accelerations differentiated", flat(dq).into_iter().chain(flat(dqd)).collect()),
                form("turns of the axes above", flat(a).into_iter().chain(flat(b)).collect()),
            ]
        }),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "frame_velocity_derivatives",
        doc: "d/dq, `[frame][row][coordinate]`, of each frame's twist `frame_jacobians(q)[f] qd` (world axes, at the frame's origin: LOCAL_WORLD_ALIGNED), its first `CONTACT_ROWS` rows as [`frame_acceleration_derivatives`]'; its d/dqd is the Jacobian itself. What a contact's velocity gain, a surface's spin and an impact's target velocity are differentiated with.",
        args: &[Arg::Q, Arg::Qd],
        shape: FRAME_ROWS,
        body: Body::Graph(|m| {
            vec![
                form("frame twists differentiated", flat(m.frame_velocity_derivatives())),
                form("turns of the axes above", flat(m.frame_velocity_derivatives_analytic())),
            ]
        }),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "impulse_torque_derivatives",
        doc: "d/dq, `[i][j]`, of `M(q) qdd - sum_i J_i(q)^T w_i`: [`inverse_dynamics_external_derivatives`]' d/dq at rest and without gravity, built without their terms (in the tangent space, the wrenches fixed in world axes). With a velocity jump for qdd and impulses for w, the q-derivative of an impact's momentum balance, as [`impulse_dynamics_derivatives`] uses it.",
        args: &[Arg::Q, Arg::Qdd, Arg::Wrenches],
        shape: MATRIX,
        body: Body::Graph(|m| {
            vec![
                form("newton-euler at rest differentiated", flat(m.impulse_torque_derivatives())),
                form("carpentier-mansard identities at rest", flat(m.impulse_torque_derivatives_analytic())),
            ]
        }),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "contact_dynamics_derivatives",
        doc: "(dqdd/dq, dqdd/dqd, dqdd/dtau, df/dq, df/dqd, df/dtau) of [`contact_dynamics`] (Pinocchio's `computeConstraintDynamicsDerivatives` for 3D and 6D contacts in LOCAL_WORLD_ALIGNED): the `dqdd` are `[i][j]`, the `df` `[frame][row][j]` over the `CONTACT_ROWS` rows of the forces, zero for the frames whose flag is off. By the KKT identity, not by differentiating a solver: at (qdd, f), M dqdd - J^T df = dtau/dx - d(inverse_dynamics_external)/dx and J dqdd = -d(J qdd + drift)/dx (the spatial acceleration's on a surface), solved through M^-1 and the contact system of [`contact_dynamics`] (redundant contacts as there).",
        args: &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Contacts],
        shape: Shape::Tuple(&[MATRIX, MATRIX, MATRIX, FRAME_ROWS, FRAME_ROWS, FRAME_ROWS]),
        body: Body::Rust(integrators::contact_dynamics_derivatives),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "contact_dynamics_stabilised_derivatives",
        doc: "The derivatives of [`contact_dynamics_stabilised`], shaped as [`contact_dynamics_derivatives`]': the gains enter the constraint's right-hand side, `-kp J` (the contact point moves with J) and `-kd d(J qd)/dx`.",
        args: &[Arg::Q, Arg::Qd, Arg::Tau, Arg::Contacts, Arg::References, Arg::Kp, Arg::Kd],
        shape: Shape::Tuple(&[MATRIX, MATRIX, MATRIX, FRAME_ROWS, FRAME_ROWS, FRAME_ROWS]),
        body: Body::Rust(integrators::contact_dynamics_stabilised_derivatives),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "impulse_dynamics_derivatives",
        doc: "(dqd_after/dq, dqd_after/dqd, dL/dq, dL/dqd) of [`impulse_dynamics`] at the same restitution: the first two `[i][j]`, the impulses' `[frame][row][j]` as [`contact_dynamics_derivatives`]', zero for the frames whose flag is off. Pinocchio's `computeImpulseDynamicsDerivatives` gives the same dq columns; its `ddq_dv` is the derivative of the jump qd_after - qd, which is dqd_after/dqd minus the identity. By the KKT identity: M dqd_after - J^T dL = -d(M u - J^T L)/dq at u = qd_after - qd (or M for dqd), and J dqd_after = -d(J (qd_after + e qd))/dq (or -e J).",
        args: &[Arg::Q, Arg::Qd, Arg::Contacts, Arg::Restitution],
        shape: Shape::Tuple(&[MATRIX, MATRIX, FRAME_ROWS, FRAME_ROWS]),
        body: Body::Rust(integrators::impulse_dynamics_derivatives),
        needs: Needs::FrameDerivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "regressor",
        doc: "Y(q, qd, qdd), `[joint][parameter]`: tau = Y pi, linear in the standard parameters (`PARAM_NAMES`); `inverse_dynamics` is `regressor(..) * PARAMS`.",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: Shape::Matrix(Dim::Dof, Dim::Params),
        body: Body::Graph(|m| vec![form("newton-euler wrenches", flat(m.regressor()))]),
        needs: Needs::Identification,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "base_regressor",
        doc: "The regressor's columns of the base parameters (`BASE_PARAM_NAMES`), `[joint][base parameter]`: tau = base_regressor(..) * base_parameters(pi).",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: Shape::Matrix(Dim::Dof, Dim::Base),
        body: Body::Graph(|m| vec![form("regressor columns", flat(m.base_regressor()))]),
        needs: Needs::Identification,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "base_parameters",
        doc: "The base parameters of the standard parameters `p`: the combinations the joint torques determine, as `BASE_PARAM_NAMES` writes them.",
        args: &[Arg::P],
        shape: Shape::Vector(Dim::Base),
        body: Body::Graph(|m| vec![form("combinations", m.base_parameter_combinations())]),
        needs: Needs::Identification,
        model: Which::Runtime,
        bases: Bases::Both,
    },
    Output {
        name: "inverse_dynamics_with",
        doc: "[`inverse_dynamics`] with the standard parameters `p` read at run time (the kinematics stay baked in).",
        args: &[Arg::P, Arg::Q, Arg::Qd, Arg::Qdd],
        shape: VECTOR,
        body: Body::Graph(|m| {
            let r = m.runtime();
            vec![form("newton-euler", r.inverse_dynamics())]
        }),
        needs: Needs::Identification,
        model: Which::Runtime,
        bases: Bases::Both,
    },
    Output {
        name: "mass_matrix_with",
        doc: "[`mass_matrix`] (`[i][j]`) with the standard parameters `p` read at run time.",
        args: &[Arg::P, Arg::Q],
        shape: MATRIX,
        body: Body::Graph(|m| {
            let r = m.runtime();
            vec![form("composite-rigid-body", flat(r.mass_matrix_crba()))]
        }),
        needs: Needs::Identification,
        model: Which::Runtime,
        bases: Bases::Both,
    },
    Output {
        name: "gravity_with",
        doc: "[`gravity`] with the standard parameters `p` read at run time.",
        args: &[Arg::P, Arg::Q],
        shape: VECTOR,
        body: Body::Graph(|m| {
            let r = m.runtime();
            let mut forms = vec![form("newton-euler", r.gravity_rne())];
            forms.extend(on_a_fixed_base(r, |r| vec![form("lagrange", r.gravity())]));
            forms
        }),
        needs: Needs::Identification,
        model: Which::Runtime,
        bases: Bases::Both,
    },
    Output {
        name: "forward_dynamics_with",
        doc: "[`forward_dynamics`] with the standard parameters `p` read at run time.",
        args: &[Arg::P, Arg::Q, Arg::Qd, Arg::Tau],
        shape: VECTOR,
        body: Body::Graph(|m| {
            let recursive = vec![form(factored(m)[1], m.runtime().forward_dynamics_crba())];
            with_articulated_body(recursive, m.runtime().forward_dynamics_aba())
        }),
        needs: Needs::Identification,
        model: Which::Runtime,
        bases: Bases::Both,
    },
    Output {
        name: "add_payload",
        doc: "The standard parameters `p` with a rigid payload added to the last body: `mass`, its centre of mass `com` and its inertia tensor about that centre, both in the last body's link frame (the frame of its ten parameters). On a floating base without joints, the last body is the base.",
        args: &[Arg::P, Arg::Mass, Arg::Com, Arg::InertiaAboutCom],
        shape: Shape::Vector(Dim::Params),
        body: Body::Rust(integrators::add_payload),
        needs: Needs::Identification,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "integrate",
        doc: "q moved along the velocity `qd` for a time `dt`, as Pinocchio's `integrate(q, qd dt)`: the base by the SE(3) exponential of its twist (v, w) dt in its own frame, its quaternion renormalised to first order (it stays unit), the joints by qd dt.",
        args: &[Arg::Q, Arg::Qd, Arg::Dt],
        shape: Shape::Vector(Dim::Nq),
        body: Body::Rust(integrators::integrate),
        needs: Needs::Floating,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "integrate_jacobians",
        doc: "The Jacobians of [`integrate`]`(q, qd, dt)` in the tangent spaces (Pinocchio's `dIntegrate`): with respect to q (ARG0), and to qd (ARG1 times dt), each `[i][j]`.",
        args: &[Arg::Q, Arg::Qd, Arg::Dt],
        shape: Shape::Tuple(&[MATRIX, MATRIX]),
        body: Body::Rust(integrators::integrate_jacobians),
        needs: Needs::Floating,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "rk4_step",
        doc: "One classical Runge-Kutta step of `dt` under the constant torque `tau`, friction included: returns the new `(q, qd)`.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::rk4_step),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "rk4_step_frictionless",
        doc: "[`rk4_step`] with friction switched off: b(qd) is added back to the torque at every stage, so it cancels exactly.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::rk4_step_frictionless),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "semi_implicit_euler_step",
        doc: "One semi-implicit (symplectic) Euler step: qd' = qd + dt qdd(q, qd), q' = q + dt qd'.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::semi_implicit_euler_step),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "semi_implicit_euler_step_frictionless",
        doc: "[`semi_implicit_euler_step`] with friction switched off.",
        args: STEP,
        shape: STATE,
        body: Body::Rust(integrators::semi_implicit_euler_step_frictionless),
        needs: Needs::Always,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "semi_implicit_euler_jacobians",
        doc: "The Jacobians of [`semi_implicit_euler_step`], x' = f(x, tau) with x = (q, qd): A = dx'/dx (`[2 DOF][2 DOF]`) and B = dx'/dtau (`[2 DOF][DOF]`), from [`forward_dynamics_derivatives`].",
        args: STEP,
        shape: Shape::Tuple(&[Shape::Matrix(Dim::State, Dim::State), Shape::Matrix(Dim::State, Dim::Dof)]),
        body: Body::Rust(integrators::semi_implicit_euler_jacobians),
        needs: Needs::Derivatives,
        model: Which::Baked,
        bases: Bases::Both,
    },
    Output {
        name: "motor_voltages",
        doc: "The armature voltages that produce `qdd` at `(q, qd)`: `V_i = (tau_i + N^2 K_T K_E / R qd_i) R / (N K_T)` with tau from [`inverse_dynamics`].",
        args: &[Arg::Q, Arg::Qd, Arg::Qdd],
        shape: VECTOR,
        body: Body::Rust(integrators::motor_voltages),
        needs: Needs::Motors,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
    Output {
        name: "forward_dynamics_voltage",
        doc: "The joint accelerations under armature voltages `volts`: [`forward_dynamics`] of `tau_i = (N K_T / R) V_i - (N^2 K_T K_E / R) qd_i`.",
        args: &[Arg::Q, Arg::Qd, Arg::Volts],
        shape: VECTOR,
        body: Body::Rust(integrators::forward_dynamics_voltage),
        needs: Needs::Motors,
        model: Which::Baked,
        bases: Bases::Fixed,
    },
];

/// The names of the functions computed from the model's expressions, in emission order: what
/// `dyngen stats` counts.
pub fn function_names() -> impl Iterator<Item = &'static str> {
    OUTPUTS.iter().filter(|o| matches!(o.body, Body::Graph(_))).map(|o| o.name)
}

/// The Rust type of a shape.
pub fn rust_type(shape: Shape, n: &TypeNames) -> TokenStream {
    let r = &n.real;
    match shape {
        Shape::Scalar => r.clone(),
        Shape::Vector(d) => {
            let d = n.dim(d);
            quote!([#r; #d])
        }
        Shape::Matrix(rows, c) => {
            let (rows, c) = (n.dim(rows), n.dim(c));
            quote!([[#r; #c]; #rows])
        }
        Shape::Array3(p, rows, c) => {
            let (p, rows, c) = (n.dim(p), n.dim(rows), n.dim(c));
            quote!([[[#r; #c]; #rows]; #p])
        }
        Shape::Tuple(parts) => {
            let parts = parts.iter().map(|p| rust_type(*p, n));
            quote!((#(#parts),*))
        }
    }
}

/// The type of an argument.
pub fn arg_type(a: Arg, n: &TypeNames) -> TokenStream {
    let r = &n.real;
    match a.ty() {
        ArgType::Scalar => r.clone(),
        ArgType::Array(d) => {
            let d = n.dim(d);
            quote!(&[#r; #d])
        }
        ArgType::Matrix(rows, cols) => {
            let (rows, cols) = (n.dim(rows), n.dim(cols));
            quote!(&[[#r; #cols]; #rows])
        }
        ArgType::Flags(d) => {
            let d = n.dim(d);
            quote!(&[bool; #d])
        }
    }
}

/// The parameter list; parameters named in `unread` get a `_`.
pub fn parameters(args: &[Arg], n: &TypeNames, unread: impl Fn(Arg) -> bool) -> TokenStream {
    let list = args.iter().map(|&a| {
        let name = if unread(a) { format_ident!("_{}", a.name()) } else { format_ident!("{}", a.name()) };
        let ty = arg_type(a, n);
        quote!(#name: #ty)
    });
    quote!(#(#list),*)
}

fn dim_text(d: Dim) -> String {
    match d {
        Dim::Dof => "DOF".to_string(),
        Dim::Nq => "NQ".to_string(),
        Dim::Params => "NPARAMS".to_string(),
        Dim::Base => "NBASE".to_string(),
        Dim::Fixed(k) => k.to_string(),
        Dim::State => "2 * DOF".to_string(),
        Dim::Frames => "NFRAMES".to_string(),
        Dim::ContactRows => "CONTACT_ROWS".to_string(),
    }
}

/// A shape written as Rust, for documentation: `[[f64; DOF]; DOF]`.
pub fn type_text(shape: Shape) -> String {
    match shape {
        Shape::Scalar => "f64".into(),
        Shape::Vector(d) => format!("[f64; {}]", dim_text(d)),
        Shape::Matrix(r, c) => format!("[[f64; {}]; {}]", dim_text(c), dim_text(r)),
        Shape::Array3(p, r, c) => format!("[[[f64; {}]; {}]; {}]", dim_text(c), dim_text(r), dim_text(p)),
        Shape::Tuple(parts) => format!("({})", parts.iter().map(|p| type_text(*p)).collect::<Vec<_>>().join(", ")),
    }
}

impl Output {
    /// The signature as the README lists it: `pub fn name(q: &[f64; DOF]) -> [f64; DOF];`.
    pub fn signature(&self) -> String {
        let params: Vec<String> = self
            .args
            .iter()
            .map(|a| match a.ty() {
                ArgType::Scalar => format!("{}: f64", a.name()),
                ArgType::Array(d) => format!("{}: &[f64; {}]", a.name(), dim_text(d)),
                ArgType::Matrix(r, c) => format!("{}: &[[f64; {}]; {}]", a.name(), dim_text(c), dim_text(r)),
                ArgType::Flags(d) => format!("{}: &[bool; {}]", a.name(), dim_text(d)),
            })
            .collect();
        format!("pub fn {}({}) -> {};", self.name, params.join(", "), type_text(self.shape))
    }
}
