//! The model's types, at the bottom of `lagrange/`: the expressions' arrays, what the stages
//! are built from ([`Input`]) and what the description carries beyond the dynamics.

use super::kinematics::{SMat, SSym, V3};
use super::root::Root;
use crate::robot::{Frame, Inertial, JointKind, Topology};
use crate::sym::{Graph, Id};

/// A matrix of expressions, `[row][column]`.
pub type Matrix = Vec<Vec<Id>>;
/// A 3-index array of expressions, `[k][i][j]`.
pub type Tensor = Vec<Vec<Vec<Id>>>;

/// A joint's DC motor, reflected to the joint: `tau = gain V - damping qd`, `V = tau / gain +
/// emf qd`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorConstants {
    /// `N K_T / R`, torque per volt.
    pub gain: f64,
    /// `N K_E`, volts per unit joint velocity.
    pub emf: f64,
    /// `N^2 K_T K_E / R`, the electrical damping.
    pub damping: f64,
}

/// What the robot's description says beyond its dynamics, carried for emission and messages.
#[derive(Clone, Debug)]
pub struct Description {
    /// The robot's name.
    pub name: String,
    /// The file it came from, as the user named it.
    pub source: String,
    /// The joint names, base to tip.
    pub joint_names: Vec<String>,
    /// The named frames' names (`FRAMES`), in the order `frame_poses` gives them.
    pub frame_names: Vec<String>,
    /// Which of them hold surface contacts (CONTACT_6D), `SURFACE_CONTACTS`.
    pub surfaces: Vec<bool>,
    /// The mimic joints (`MIMIC_JOINTS`): name, primary, multiplier, offset.
    pub mimics: Vec<(String, String, f64, f64)>,
    /// Where each joint is written in its file, for messages.
    pub joint_locations: Vec<Option<(usize, usize)>>,
    /// Whether a singular D(q) is an error ([`crate::Robot::strict_consistency`]) or a warning.
    pub strict_consistency: bool,
    /// Joint limits, where given (rad or m).
    pub limits: Vec<Option<[f64; 2]>>,
    /// Velocity limits, where given (rad/s or m/s).
    pub velocity_limits: Vec<Option<f64>>,
    /// Effort limits, where given (N·m or N).
    pub effort_limits: Vec<Option<f64>>,
    /// The DC motors, when every joint has one.
    pub motors: Option<Vec<MotorConstants>>,
    /// Whether a joint has a spring (the `spring` function is emitted then).
    pub springs: bool,
    /// The robot file's parameters, names and values; a symbolic model's `Var::Param(k)` is
    /// the k-th.
    pub parameters: Vec<(String, f64)>,
    /// Whether the parameters are symbols in the graph ([`super::Model::symbolic`]).
    pub symbolic: bool,
    /// The standard parameters' names and this robot's values (see [`super::regressor`]).
    pub standard: Vec<(String, f64)>,
    /// The chain's lengths by name (`a2`, `d3` of a DH table; `x2`, `y2`, `z2` for the origin of
    /// a URDF joint), which the base parameters' coefficients are written in.
    pub lengths: Vec<(String, f64)>,
    /// The lengths whose name is not one DH entry's: a file parameter's (`hb`), or one that
    /// stands for several entries of equal value; each with the entries (`a3`, `d1`).
    pub length_legend: Vec<(String, f64, Vec<String>)>,
    /// On a floating base ([`super::Model::floating`]), gravity in the world frame, which the emitted
    /// code turns into the base frame's from q's quaternion; none for a fixed base.
    pub world_gravity: Option<[f64; 3]>,
}

/// What the stages are built from, format-neutral, as graph expressions: constants for a
/// numeric model, expressions of the parameters for a symbolic one.
#[derive(Clone, Debug)]
pub(super) struct Input {
    pub(super) kinds: Vec<JointKind>,
    /// Which joint each joint hangs from. Joints here are the tree's bodies: a mimic joint is
    /// one, though not a coordinate.
    pub(super) topology: Topology,
    /// Each joint's coordinate and multiplier ([`crate::Robot::coupling`]).
    pub(super) coupling: Vec<(usize, f64)>,
    /// `C_k = S_λ(k) P_k` (`P_k` for a joint on the base): the constant transforms from the
    /// parent's motion to each joint's.
    pub(super) links: Vec<SMat>,
    /// The pseudo-inertia of each link in its frame `F_k`.
    pub(super) pseudo: Vec<SSym>,
    /// The pseudo-inertia of each link in its own link frame (the DH frame i, a URDF child
    /// link's frame), `J = ∫ r r^T dm`: the lecture's J_i, for printing.
    pub(super) link_pseudo: Vec<SSym>,
    /// Each body's mass, centre of mass in `F_k` and inertia about it in `F_k`'s axes: the
    /// Newton-Euler recursion as the lectures print it ([`super::recursion`]).
    pub(super) bodies: Vec<BodyInertia>,
    /// Each link's first moment in `F_k`, homogeneous: `m [c, 1]` for its centre of mass c
    /// (the last column of its pseudo-inertia).
    pub(super) moment: Vec<[Id; 4]>,
    /// `N^2 J_m` per joint.
    pub(super) rotor: Vec<Id>,
    /// Viscous friction per joint, joint-side.
    pub(super) viscous: Vec<Id>,
    /// Coulomb levels for qd > 0 and qd < 0, joint-side.
    pub(super) coulomb: Vec<[Id; 2]>,
    /// Each joint's spring, `(stiffness, reference)`, where it has one.
    pub(super) springs: Vec<Option<(Id, Id)>>,
    /// In a symbolic model whose every joint has DC-motor constants, each joint's
    /// `[R / (N K_T), N K_E]` as expressions of the file's parameters: `V = R / (N K_T) tau +
    /// N K_E qd`. None otherwise (a numeric model's are [`Description::motors`]).
    pub(super) voltage: Option<Vec<[Id; 2]>>,
    /// The tree's root joint: a fixed base, or a free flyer with the base body
    /// ([`super::root`]).
    pub(super) root: Root,
    /// The velocity scale of Coulomb friction's smooth form ([`crate::Robot::smooth_coulomb`]), or
    /// none for the sign form.
    pub(super) smooth_coulomb: Option<f64>,
    pub(super) gravity: [Id; 3],
    /// The tip frame in `F_{N-1}`: the last joint's `S` and the robot's tip offset.
    pub(super) tip: SMat,
    /// The named frames: each one's joint, and the frame in that joint's `F_k`.
    pub(super) frames: Vec<(Option<usize>, SMat)>,
    /// Each joint's `S_k`, ending in the link frame the standard parameters are written in.
    pub(super) afters: Vec<crate::robot::Frame>,
}

/// A body's mass, centre of mass and inertia about the centre of mass, in `F_k`.
#[derive(Clone, Copy, Debug)]
pub struct BodyInertia {
    /// The mass m.
    pub mass: Id,
    /// The centre of mass c in `F_k`.
    pub com: V3,
    /// The inertia tensor about the centre of mass, in `F_k`'s axes.
    pub inertia: [V3; 3],
}

impl BodyInertia {
    /// From a link's inertial data in its link frame, `after` = `S_k` the link frame in `F_k`.
    pub(super) fn numeric(g: &mut Graph, inertial: &Inertial, after: &Frame) -> BodyInertia {
        let r = |a: usize, b: usize| after[a][b];
        let com: [f64; 3] =
            std::array::from_fn(|a| after[a][3] + (0..3).map(|b| r(a, b) * inertial.com[b]).sum::<f64>());
        let inertia: [[f64; 3]; 3] = std::array::from_fn(|a| {
            std::array::from_fn(|b| {
                (0..3)
                    .flat_map(|k| (0..3).map(move |l| (k, l)))
                    .map(|(k, l)| r(a, k) * inertial.inertia[k][l] * r(b, l))
                    .sum()
            })
        });
        BodyInertia {
            mass: g.constant(inertial.mass),
            com: com.map(|v| g.constant(v)),
            inertia: inertia.map(|row| row.map(|v| g.constant(v))),
        }
    }

    /// From expressions: mass, centre of mass and inertia in the link frame, `after` = `S_k`.
    pub(super) fn in_frame(g: &mut Graph, mass: Id, com: &V3, inertia: &[V3; 3], after: &SMat) -> BodyInertia {
        let one = g.one();
        let c = super::kinematics::mul_vec(g, after, &[com[0], com[1], com[2], one]);
        // R I R^T, row by row.
        let ri: [V3; 3] = std::array::from_fn(|a| {
            std::array::from_fn(|l| {
                let terms: Vec<Id> = (0..3).map(|k| g.mul(after[a][k], inertia[k][l])).collect();
                g.sum(terms)
            })
        });
        let rir: [V3; 3] = std::array::from_fn(|a| {
            std::array::from_fn(|b| {
                let terms: Vec<Id> = (0..3).map(|l| g.mul(ri[a][l], after[b][l])).collect();
                g.sum(terms)
            })
        });
        BodyInertia { mass, com: [c[0], c[1], c[2]], inertia: rir }
    }
}

/// What an entry of D is ([`super::Model::mass_matrix_pattern`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassEntry {
    /// Zero because its two coordinates are on different branches of the tree.
    Branches,
    /// Zero, though its coordinates are related (a rotor-free joint pair whose axes are
    /// orthogonal, for example).
    Zero,
    /// A nonzero constant.
    Constant,
    /// Varies with these joints' angles (bit k for joint k of `JOINT_NAMES`).
    Varies(crate::sym::Mask),
}

impl MassEntry {
    /// One character for a text picture: `x` varies, `c` a nonzero constant, `0` a constant
    /// zero, `.` a zero of the topology.
    pub fn symbol(self) -> char {
        match self {
            MassEntry::Branches => '.',
            MassEntry::Zero => '0',
            MassEntry::Constant => 'c',
            MassEntry::Varies(_) => 'x',
        }
    }
}
