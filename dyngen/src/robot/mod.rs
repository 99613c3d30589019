//! The robot description: a serial chain of joints, each with the fixed transforms around
//! its motion and the inertial data of the link it moves.
//!
//! Every joint is written in one general form, `A_i = P_i * M_i(q_i) * S_i`, where `M_i` is a
//! rotation about, or a translation along, the local z axis, and `P_i`, `S_i` are fixed
//! homogeneous transforms. Standard and modified DH are two ways to fill it in.

mod angle;
pub mod expr;
mod inertia;
#[cfg(feature = "urdf")]
mod mjcf;
mod toml;
mod topology;
#[cfg(feature = "urdf")]
mod urdf;
mod validate;

pub use angle::Angle;
pub use inertia::{Axis, Shape, combine};
#[cfg(feature = "urdf")]
pub use mjcf::parse_mjcf;
pub(crate) use toml::did_you_mean;
pub use toml::{parse_toml, parse_toml_in};
pub use topology::{Ancestors, Topology};
#[cfg(feature = "urdf")]
pub use urdf::parse_urdf;
pub use validate::{MAX_COM_DISTANCE, MAX_FLOATING_JOINTS, MAX_JOINTS, floating_size};

use crate::error::Diagnostic;

/// Gravity when a file or option does not say: 9.81 m/s^2 along -z of the base frame.
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// The default of [`UrdfOptions::snap_tolerance`].
pub const DEFAULT_SNAP_TOLERANCE: f64 = 1e-9;

/// Snap tolerances must lie in `[0, MAX_SNAP_TOLERANCE)`: larger ones would change geometry.
pub const MAX_SNAP_TOLERANCE: f64 = 1e-3;

/// How to cut a chain out of a URDF tree.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfOptions {
    /// The link the chain starts from; the tree's root by default.
    pub base: Option<String>,
    /// The link the chain ends at. Without it the tree must be a chain (branches through
    /// fixed joints only).
    pub tip: Option<String>,
    /// Gravity in the base frame.
    pub gravity: [f64; 3],
    /// Entries of fixed transforms this close to 0, +-1, +-1/2, +-sqrt(2)/2 or +-sqrt(3)/2
    /// snap to them (URDF files often write pi/2 to 11 digits), a rotation only as a whole
    /// (it stays a rotation). `None`, the default, is [`DEFAULT_SNAP_TOLERANCE`], and warns
    /// when it moves a constant by more than rounding (1e-12); a tolerance the user gives is
    /// theirs, and is quiet (`dyngen check` lists what it snapped either way).
    pub snap_tolerance: Option<f64>,
    /// Whether the physical-consistency checks (triangle inequality, a centre of mass far out,
    /// a slightly indefinite tensor, a joint that moves no mass) are errors, or only warnings
    /// (the default: a URDF is someone else's file, to be taken as it is; a TOML file, the
    /// user's own, keeps them as errors unless it relaxes them).
    pub strict_consistency: bool,
    /// Whether `<mimic>` joints are modelled as independent joints (Pinocchio's `mimic=False`)
    /// rather than coupled to their primaries.
    pub mimic_independent: bool,
    /// Whether the joints' `<dynamics damping friction>` enter the model (on by default):
    /// off, b(qd) has only what a TOML file's actuators add.
    pub joint_friction: bool,
    /// Whether the base floats (Pinocchio's free flyer): a robot may then have no movable
    /// joint at all, a single rigid body. Off by default. A TOML file floats by its own
    /// `floating_base = true` too.
    pub floating_base: bool,
    /// The links whose frames `frame_poses` and `frame_jacobians` give, in this order, any
    /// link that moves (links welded by fixed joints included); by default, on a tree, each
    /// leaf joint's deepest welded link (a foot below the calf), and none on a chain.
    pub frames: Option<Vec<String>>,
    /// The frames whose contacts hold the whole motion (Pinocchio's CONTACT_6D: a sole, a
    /// palm), each one of the frames; the others are points (CONTACT_3D). Empty by default.
    pub surface_contacts: Vec<String>,
}

impl Default for UrdfOptions {
    fn default() -> Self {
        UrdfOptions {
            base: None,
            tip: None,
            gravity: DEFAULT_GRAVITY,
            snap_tolerance: None,
            strict_consistency: false,
            mimic_independent: false,
            joint_friction: true,
            floating_base: false,
            frames: None,
            surface_contacts: Vec::new(),
        }
    }
}

/// Whether `scale` can be Coulomb friction's smoothing scale ([`Robot::smooth_coulomb`]): a
/// positive finite velocity; the error says what it is otherwise.
pub fn check_smooth_coulomb(scale: f64) -> Result<(), String> {
    if scale > 0.0 && scale.is_finite() {
        Ok(())
    } else {
        Err(format!(
            "`smooth_coulomb` is the velocity scale of Coulomb friction's smooth form, tanh(qd / s) (rad/s, or m/s for a prismatic joint): a positive finite number, found {scale}"
        ))
    }
}

/// A 4x4 homogeneous transform, row-major.
pub type Frame = [[f64; 4]; 4];

/// Revolute or prismatic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the joint's z axis.
    Revolute,
    /// Translation along the joint's z axis.
    Prismatic,
}

/// Which Denavit-Hartenberg convention a file uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DhConvention {
    /// `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`.
    Standard,
    /// Craig's: `A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`.
    Modified,
}

/// One row of a DH table, as written in the file. For a revolute joint `theta` is the offset
/// added to q; for a prismatic joint `d` is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dh {
    /// Link length.
    pub a: f64,
    /// Link twist.
    pub alpha: Angle,
    /// Link offset.
    pub d: f64,
    /// Joint angle (offset for revolute joints).
    pub theta: Angle,
    /// Khalil and Kleinfinger's rotation about the parent's z before `alpha` (modified DH; zero
    /// on a chain).
    pub gamma: Angle,
    /// Khalil and Kleinfinger's offset along the parent's z before `alpha` (modified DH).
    pub b: f64,
}

/// Mass, centre of mass and inertia of one link, in its link frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass in kg.
    pub mass: f64,
    /// Centre of mass in the link frame.
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass, link-frame axes (tensor elements, so the
    /// off-diagonal entries are minus the products of inertia).
    pub inertia: [[f64; 3]; 3],
}

impl Inertial {
    /// No mass at all.
    pub const ZERO: Inertial = Inertial { mass: 0.0, com: [0.0; 3], inertia: [[0.0; 3]; 3] };
}

/// The motor and gear behind a joint, motor-side values (Robotics Toolbox convention).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuator {
    /// Rotor inertia J_m.
    pub rotor_inertia: f64,
    /// Gear ratio N, with q_motor = N q. May be negative.
    pub gear_ratio: f64,
    /// Viscous friction B_m.
    pub viscous: f64,
    /// Coulomb friction for qd > 0 and for qd < 0.
    pub coulomb: [f64; 2],
    /// The DC motor's electrical constants, when given.
    pub motor: Option<Motor>,
}

/// A permanent-magnet DC motor with its armature inductance neglected (L/R << J_m/B_m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motor {
    /// Armature resistance R (ohm).
    pub resistance: f64,
    /// Torque constant K_T (N m / A).
    pub torque_constant: f64,
    /// Back-EMF constant K_E (V s / rad).
    pub back_emf: f64,
}

impl Default for Actuator {
    fn default() -> Self {
        Actuator { rotor_inertia: 0.0, gear_ratio: 1.0, viscous: 0.0, coulomb: [0.0, 0.0], motor: None }
    }
}

impl Actuator {
    /// N^2 J_m, added to d_ii.
    pub fn reflected_inertia(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.rotor_inertia
    }
    /// N^2 B_m, the joint-side viscous coefficient.
    pub fn joint_viscous(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.viscous
    }
    /// |N| c, the joint-side Coulomb levels for qd > 0 and qd < 0.
    pub fn joint_coulomb(&self) -> [f64; 2] {
        let n = self.gear_ratio.abs();
        [n * self.coulomb[0], n * self.coulomb[1]]
    }
    /// Whether this actuator adds any friction.
    pub fn has_friction(&self) -> bool {
        self.viscous != 0.0 || self.coulomb != [0.0, 0.0]
    }
}

/// One joint of the chain and the link it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The name in `JOINT_NAMES`.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The joint this one hangs from (its index, always smaller), or `None` for a joint on the
    /// base: the previous joint on a chain.
    pub parent: Option<usize>,
    /// For a URDF `<mimic>` joint, the joint it follows: it is not a coordinate of its own.
    pub mimic: Option<Mimic>,
    /// `P_i`: the fixed transform before the joint motion, from the parent's link frame (the
    /// base frame for a joint on the base).
    pub before: Frame,
    /// For revolute joints, a constant added to q inside sin and cos (quarter turns are
    /// folded exactly into `before` instead).
    pub angle_offset: f64,
    /// `S_i`: the fixed transform after the joint motion, ending in the link frame.
    pub after: Frame,
    /// The DH row this joint came from (robots described by DH only).
    pub dh: Option<Dh>,
    /// Joint limits (rad or m), documentation only: the functions are pure.
    pub limits: Option<[f64; 2]>,
    /// A URDF `continuous` joint: revolute without limits. Its q is the angle here, where
    /// Pinocchio stores `(cos q, sin q)`, two entries.
    pub continuous: bool,
    /// The velocity limit (rad/s or m/s), where given (a URDF's `<limit velocity>`).
    pub velocity_limit: Option<f64>,
    /// The effort limit (N·m or N), where given (a URDF's `<limit effort>`).
    pub effort_limit: Option<f64>,
    /// The link moved by this joint, in the link frame.
    pub inertial: Inertial,
    /// Motor, gear and friction.
    pub actuator: Actuator,
    /// Joint-side friction, such as URDF's `<dynamics damping friction>`.
    pub friction: JointFriction,
    /// A spring at the joint (MJCF's `stiffness` and `springref`, a TOML joint's `spring`):
    /// `tau` gains `k (q - q_ref)`, the potential energy `k (q - q_ref)^2 / 2`.
    pub spring: Option<Spring>,
    /// Line and column of the joint in its file, for messages about it.
    pub location: Option<(usize, usize)>,
    /// What a DH file writes for the joint, as expressions (none for a URDF joint).
    pub symbolic: Option<Box<Symbolic>>,
}

/// A joint coupled to another, `q = multiplier q_primary` (a URDF `<mimic>`; its offset is folded
/// into the joint's `before`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic {
    /// The index of the joint it follows, itself not a mimic joint.
    pub primary: usize,
    /// `dq / dq_primary`: any value but 0 (a revolute joint with one other than 1 or -1 turns by
    /// `sin(m q)` and `cos(m q)` of its own, rather than its primary's atoms).
    pub multiplier: f64,
    /// The offset the file gives, for `MIMIC_JOINTS` (the model has it in `before`).
    pub offset: f64,
}

/// A named value of a file's `[parameters]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Its name, as expressions write it.
    pub name: String,
    /// Its value.
    pub value: f64,
}

/// What a TOML file writes for a joint, as expressions over its parameters (a number is an
/// expression too): what the symbolic model is built from. The joint's numbers are these
/// expressions' values.
#[derive(Clone, Debug, PartialEq)]
pub struct Symbolic {
    /// DH link length.
    pub a: expr::Expr,
    /// DH link offset.
    pub d: expr::Expr,
    /// Khalil and Kleinfinger's offset `b` (zero but in a tree's modified DH rows).
    pub b: expr::Expr,
    /// The link's mass.
    pub mass: expr::Expr,
    /// Its centre of mass in the link frame.
    pub com: [expr::Expr; 3],
    /// Its inertia tensor about the centre of mass, link-frame axes.
    pub inertia: [[expr::Expr; 3]; 3],
    /// The motor-side rotor inertia J_m.
    pub rotor_inertia: expr::Expr,
    /// The gear ratio N.
    pub gear_ratio: expr::Expr,
    /// The motor-side viscous friction B_m.
    pub viscous: expr::Expr,
    /// The motor-side Coulomb levels for qd > 0 and qd < 0.
    pub coulomb: [expr::Expr; 2],
    /// The DC motor's resistance, torque constant and back-EMF constant, when it has them.
    pub motor: Option<[expr::Expr; 3]>,
}

/// A linear spring at a joint: the torque (or force) `stiffness (q - reference)` that the
/// joint needs to hold against it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spring {
    /// N·m/rad, or N/m for a prismatic joint; not negative.
    pub stiffness: f64,
    /// The coordinate at which the spring is relaxed (rad or m).
    pub reference: f64,
}

/// Friction acting directly at a joint (not through the gear).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointFriction {
    /// Viscous coefficient: torque per unit velocity.
    pub viscous: f64,
    /// Coulomb level, the same in both directions.
    pub coulomb: f64,
}

impl Joint {
    /// The total viscous coefficient at the joint: N^2 B_m plus the joint's own.
    pub fn viscous(&self) -> f64 {
        self.actuator.joint_viscous() + self.friction.viscous
    }
    /// The total Coulomb levels at the joint for qd > 0 and qd < 0.
    pub fn coulomb(&self) -> [f64; 2] {
        let [p, m] = self.actuator.joint_coulomb();
        [p + self.friction.coulomb, m - self.friction.coulomb]
    }
    /// Whether the joint has any friction at all.
    pub fn has_friction(&self) -> bool {
        self.viscous() != 0.0 || self.coulomb() != [0.0, 0.0]
    }
}

/// A named frame fixed to one body: a link of the URDF (its own frame), for `frame_poses` and
/// `frame_jacobians`.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedFrame {
    /// The link's name.
    pub name: String,
    /// The joint that moves it (its body), or none for a link welded to a floating base's
    /// body, which moves with the base.
    pub joint: Option<usize>,
    /// The frame in that joint's link frame (the frame its `S` ends in).
    pub offset: Frame,
    /// Whether its contact is a surface's, holding the frame's whole motion (Pinocchio's
    /// CONTACT_6D), rather than a point's ([`UrdfOptions::surface_contacts`]).
    pub surface: bool,
}

/// A validated robot: a chain, or a tree of joints each hanging from its `parent`.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// The robot's name.
    pub name: String,
    /// The file it came from, as the user named it.
    pub source: String,
    /// The DH convention, for robots described by a DH table.
    pub convention: Option<DhConvention>,
    /// Gravitational acceleration in the base frame.
    pub gravity: [f64; 3],
    /// Gravity as a DH file writes it, as expressions (none for a URDF).
    pub symbolic_gravity: Option<[expr::Expr; 3]>,
    /// The file's `[parameters]`, in the order written.
    pub parameters: Vec<Parameter>,
    /// The joints from base to tip.
    pub joints: Vec<Joint>,
    /// The tip frame in the frame the last joint's `S` ends in: the identity for a DH table
    /// (the tip frame is `A_1 .. A_N`) and for a URDF chain without a tip (the child link of the
    /// last movable joint); for a URDF tip below it, the fixed offsets down to the tip link.
    pub tip: Frame,
    /// The frames `frame_poses` and `frame_jacobians` give, in order: on a tree, by default,
    /// for every joint with no joint below it the deepest link welded to its child link (the
    /// child link when none is); none on a chain.
    pub frames: Vec<NamedFrame>,
    /// Warnings found while loading (relaxed checks, for example).
    pub warnings: Vec<Diagnostic>,
    /// Whether the physical-consistency checks are errors (the default) or warnings
    /// (`physical_consistency = "warn"`, [`UrdfOptions::strict_consistency`]); a singular D(q)
    /// is one of them ([`crate::Model::check_regular`]).
    pub strict_consistency: bool,
    /// Coulomb friction's form: none for the sign form (a level `c+` for qd > 0, `c-` for
    /// qd < 0, 0 at rest), or the velocity scale s (rad/s, m/s for a prismatic joint) of the
    /// smooth form `c+ t (1 + t) / 2 + c- t (t - 1) / 2` with `t = tanh(qd / s)`, which is
    /// `c tanh(qd / s)` for symmetric levels. From a TOML file's `smooth_coulomb = s`, or the
    /// `smooth_coulomb` option ([`crate::Options::smooth_coulomb`]).
    pub smooth_coulomb: Option<f64>,
    /// The base body's inertial data in the base link's frame: a URDF's root link with the
    /// links welded to it, a DH table's `[base]` (zero without one). A fixed base ignores it; a floating base
    /// moves it ([`crate::Model::floating`]).
    pub base_inertial: Inertial,
    /// Whether the base floats (Pinocchio's free flyer, [`crate::Model::floating`]): from the
    /// `floating_base` option ([`UrdfOptions::floating_base`]), a TOML file's own
    /// `floating_base = true`, or a URDF whose root link hangs from a `world` link by a
    /// `floating` joint. `q` then starts with the base's position and
    /// unit quaternion in the world, and gravity is the world's.
    pub floating_base: bool,
    /// Links welded to the chain at their joints' zero position, with how they were attached.
    pub welded: Vec<String>,
    /// Constants of the fixed transforms that were snapped to exact values.
    pub snapped: Vec<String>,
    /// Every file the description was read from, as opened: the robot file itself when it was
    /// loaded from one, and the URDF a TOML file refers to. Generated code must be rebuilt
    /// when any of them changes.
    pub files: Vec<std::path::PathBuf>,
    /// What reading the file noted, for `dyngen check` to list: what it has that does not enter
    /// the equations of motion and was passed over (an MJCF's contacts, actuators, sensors), and
    /// the names given to what it leaves unnamed.
    pub notes: Vec<String>,
}

impl Robot {
    /// Number of independent joints: the coordinates, `DOF`. Mimic joints are bodies of the
    /// tree but not coordinates.
    pub fn dof(&self) -> usize {
        self.joints.iter().filter(|j| j.mimic.is_none()).count()
    }

    /// For each joint, the coordinate it moves with and the multiplier: itself and 1, or for
    /// a mimic joint its primary's coordinate and its multiplier. Coordinates number the
    /// independent joints in order.
    pub fn coupling(&self) -> Vec<(usize, f64)> {
        let mut coordinate = vec![0; self.joints.len()];
        let mut next = 0;
        for (k, j) in self.joints.iter().enumerate() {
            if j.mimic.is_none() {
                coordinate[k] = next;
                next += 1;
            }
        }
        self.joints
            .iter()
            .enumerate()
            .map(|(k, j)| match j.mimic {
                None => (coordinate[k], 1.0),
                Some(m) => (coordinate[m.primary], m.multiplier),
            })
            .collect()
    }

    /// The independent joints, in order: `JOINT_NAMES`.
    pub fn independent(&self) -> impl Iterator<Item = &Joint> {
        self.joints.iter().filter(|j| j.mimic.is_none())
    }

    /// Which joint each joint hangs from.
    pub fn topology(&self) -> Topology {
        Topology::new(self.joints.iter().map(|j| j.parent).collect())
    }
}

/// Identity transform.
pub const IDENTITY: Frame = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// Product of two transforms.
pub fn frame_mul(a: &Frame, b: &Frame) -> Frame {
    let mut out = [[0.0; 4]; 4];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            // Skip exact zeros so that exact entries stay exact (0 * inf never arises: inputs are finite).
            *v = (0..4).filter(|&k| a[i][k] != 0.0 && b[k][j] != 0.0).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// Rotation about z by an angle given as (cos, sin).
pub fn rot_z((c, s): (f64, f64)) -> Frame {
    [[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
}

/// Rotation about x by an angle given as (cos, sin).
pub fn rot_x((c, s): (f64, f64)) -> Frame {
    [[1.0, 0.0, 0.0, 0.0], [0.0, c, -s, 0.0], [0.0, s, c, 0.0], [0.0, 0.0, 0.0, 1.0]]
}

/// Translation.
pub fn translate(x: f64, y: f64, z: f64) -> Frame {
    [[1.0, 0.0, 0.0, x], [0.0, 1.0, 0.0, y], [0.0, 0.0, 1.0, z], [0.0, 0.0, 0.0, 1.0]]
}

impl Joint {
    /// Builds `P`, the angle offset and `S` of a joint from its DH row.
    ///
    /// In modified DH a row holds `alpha_{i-1}`, `a_{i-1}`, `theta_i`, `d_i` (Craig's table),
    /// after Khalil and Kleinfinger's `Rz(gamma) Tz(b)` where a tree's joint needs them.
    pub fn dh_frames(convention: DhConvention, kind: JointKind, dh: &Dh) -> (Frame, f64, Frame) {
        // Tx(a) and Rx(alpha) commute, so one product serves both conventions.
        let mut link = frame_mul(&translate(dh.a, 0.0, 0.0), &rot_x(dh.alpha.cos_sin()));
        if dh.gamma.radians != 0.0 || dh.b != 0.0 {
            link = frame_mul(&frame_mul(&rot_z(dh.gamma.cos_sin()), &translate(0.0, 0.0, dh.b)), &link);
        }
        let (motion_before, offset, motion_after) = match kind {
            // Rz(theta + q) = Rz(k pi/2) Rz(q + rest): the exact quarter turns go into P.
            JointKind::Revolute => {
                let (quarters, rest) = dh.theta.split_quarters();
                (rot_z(Angle::quarters(quarters).cos_sin()), rest, translate(0.0, 0.0, dh.d))
            }
            // Rz(theta) Tz(d + q) = Rz(theta) Tz(d) Tz(q).
            JointKind::Prismatic => (frame_mul(&rot_z(dh.theta.cos_sin()), &translate(0.0, 0.0, dh.d)), 0.0, IDENTITY),
        };
        match convention {
            DhConvention::Standard => (motion_before, offset, frame_mul(&motion_after, &link)),
            DhConvention::Modified => (frame_mul(&link, &motion_before), offset, motion_after),
        }
    }
}
