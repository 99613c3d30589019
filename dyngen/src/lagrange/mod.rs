//! The model: the robot's equations of motion as expressions of one graph, derived in stages.
//!
//! With `A_i = P_i M_i(q_i) S_i`, let `F_i` be the frame right after joint i's motion
//! (`frames`). The stages, each a function of named inputs:
//! - `mass`: D through composite pseudo-inertias, the lecture's trace form, and K on it;
//! - `christoffel`: the symbols `c_kij` from dD/dq, then C and C qd;
//! - `gravity`: `G_i = -sum_p m_p g^T U_pi r_p` and P;
//! - `newton_euler`: a symbolic recursive Newton-Euler pass, for tau, C qd, h and G;
//! - `solve`: the forward dynamics by an unrolled LDL^T.
//!
//! [`Model`] builds a stage the first time an output needs it, so a build pays only for what
//! it emits, and the tests' cross-checks ask for the forms they compare.

mod articulated;
pub mod base;
mod christoffel;
mod coriolis;
mod derivatives;
pub mod floating;
mod frames;
mod gravity;
mod grouping;
mod inertia;
mod kinematics;
mod mass;
mod momentum;
mod newton_euler;
pub mod recursion;
pub mod regressor;
mod regular;
mod solve;
mod spatial;
mod symbolic;
#[cfg(test)]
mod tests;
mod tip;

pub use inertia::pseudo_inertia;

use std::rc::Rc;

use crate::robot::{JointKind, Robot, Topology, frame_mul};
use crate::sym::{Graph, Id, Mode, Var};
use frames::Frames;
use kinematics::{SMat, SSym};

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
    /// The mimic joints (`MIMIC_JOINTS`): name, primary, multiplier, offset.
    pub mimics: Vec<(String, String, f64, f64)>,
    /// Where each joint is written in its file, for messages.
    pub joint_locations: Vec<Option<(usize, usize)>>,
    /// Whether a singular D(q) is an error ([`Robot::strict_consistency`]) or a warning.
    pub strict_consistency: bool,
    /// Joint limits, where given (rad or m).
    pub limits: Vec<Option<[f64; 2]>>,
    /// Velocity limits, where given (rad/s or m/s).
    pub velocity_limits: Vec<Option<f64>>,
    /// Effort limits, where given (N·m or N).
    pub effort_limits: Vec<Option<f64>>,
    /// The DC motors, when every joint has one.
    pub motors: Option<Vec<MotorConstants>>,
    /// The robot file's parameters, names and values; a symbolic model's `Var::Param(k)` is
    /// the k-th.
    pub parameters: Vec<(String, f64)>,
    /// Whether the parameters are symbols in the graph ([`Model::symbolic`]).
    pub symbolic: bool,
    /// The standard parameters' names and this robot's values (see [`regressor`]).
    pub standard: Vec<(String, f64)>,
    /// The chain's lengths by name (`a2`, `d3` of a DH table; `x2`, `y2`, `z2` for the origin of
    /// a URDF joint), which the base parameters' coefficients are written in.
    pub lengths: Vec<(String, f64)>,
    /// The lengths whose name is not one DH entry's: a file parameter's (`hb`), or one that
    /// stands for several entries of equal value; each with the entries (`a3`, `d1`).
    pub length_legend: Vec<(String, f64, Vec<String>)>,
    /// On a floating base ([`Model::floating`]), gravity in the world frame, which the emitted
    /// code turns into the base frame's from q's quaternion; none for a fixed base.
    pub world_gravity: Option<[f64; 3]>,
}

/// What the stages are built from, format-neutral, as graph expressions: constants for a
/// numeric model, expressions of the parameters for a symbolic one.
#[derive(Clone, Debug)]
struct Input {
    kinds: Vec<JointKind>,
    /// Which joint each joint hangs from. Joints here are the tree's bodies: a mimic joint is
    /// one, though not a coordinate.
    topology: Topology,
    /// Each joint's coordinate and multiplier ([`Robot::coupling`]).
    coupling: Vec<(usize, f64)>,
    /// `C_k = S_λ(k) P_k` (`P_k` for a joint on the base): the constant transforms from the
    /// parent's motion to each joint's.
    links: Vec<SMat>,
    /// The pseudo-inertia of each link in its frame `F_k`.
    pseudo: Vec<SSym>,
    /// The pseudo-inertia of each link in its own link frame (the DH frame i, a URDF child
    /// link's frame), `J = ∫ r r^T dm`: the lecture's J_i, for printing.
    link_pseudo: Vec<SSym>,
    /// Each body's mass, centre of mass in `F_k` and inertia about it in `F_k`'s axes: the
    /// Newton-Euler recursion as the lectures print it ([`recursion`]).
    bodies: Vec<recursion::BodyInertia>,
    /// Each link's first moment in `F_k`, homogeneous: `m [c, 1]` for its centre of mass c
    /// (the last column of its pseudo-inertia).
    moment: Vec<[Id; 4]>,
    /// `N^2 J_m` per joint.
    rotor: Vec<Id>,
    /// Viscous friction per joint, joint-side.
    viscous: Vec<Id>,
    /// Coulomb levels for qd > 0 and qd < 0, joint-side.
    coulomb: Vec<[Id; 2]>,
    /// In a symbolic model whose every joint has DC-motor constants, each joint's
    /// `[R / (N K_T), N K_E]` as expressions of the file's parameters: `V = R / (N K_T) tau +
    /// N K_E qd`. None otherwise (a numeric model's are [`Description::motors`]).
    voltage: Option<Vec<[Id; 2]>>,
    /// A floating base's body, its pseudo-inertia in the base frame ([`floating`]); none for a
    /// fixed base.
    floating: Option<SSym>,
    /// The velocity scale of Coulomb friction's smooth form ([`Robot::smooth_coulomb`]), or
    /// none for the sign form.
    smooth_coulomb: Option<f64>,
    gravity: [Id; 3],
    /// The tip frame in `F_{N-1}`: the last joint's `S` and the robot's tip offset.
    tip: SMat,
    /// The named frames: each one's joint, and the frame in that joint's `F_k`.
    frames: Vec<(usize, SMat)>,
    /// Each joint's `S_k`, ending in the link frame the standard parameters are written in.
    afters: Vec<crate::robot::Frame>,
}

/// The symbolic model of a robot: one graph, many outputs, each built when first asked for.
/// Indices are 0-based.
#[derive(Clone, Debug)]
pub struct Model {
    /// The expression graph holding every output built so far.
    pub graph: Graph,
    /// Number of joints.
    pub dof: usize,
    /// Names, limits and motors, for emission and messages.
    pub description: Description,
    input: Input,
    built: Built,
    /// The same robot with its standard parameters as the symbols `Var::Param(k)`, for the
    /// functions that take them at run time (`*_with`); its kinematics are this model's.
    runtime: Option<Box<Model>>,
}

/// The model's stages, each declared once: the declaration gives the stage's cache slot in
/// `Built` and its accessor, which returns the stage's value, building it (and what it needs)
/// the first time (as rustc's queries and salsa declare a query once).
macro_rules! stages {
    ($($(#[$doc:meta])* $name:ident -> $ty:ty, |$m:ident| $body:expr;)*) => {
        /// The stages built so far: one slot per stage.
        #[derive(Clone, Debug, Default)]
        struct Built {
            $($name: Option<$ty>,)*
        }

        impl Model {
            $(
                $(#[$doc])*
                pub fn $name(&mut self) -> $ty {
                    if let Some(v) = &self.built.$name {
                        return v.clone();
                    }
                    let $m = &mut *self;
                    let v: $ty = $body;
                    self.built.$name = Some(v.clone());
                    v
                }
            )*
        }
    };
}

impl Description {
    fn of(robot: &Robot) -> Description {
        let lengths = lengths(robot);
        let motors = robot
            .independent()
            .map(|j| {
                let (n, m) = (j.actuator.gear_ratio, j.actuator.motor?);
                Some(MotorConstants {
                    gain: n * m.torque_constant / m.resistance,
                    emf: n * m.back_emf,
                    damping: n * n * m.torque_constant * m.back_emf / m.resistance,
                })
            })
            .collect();
        Description {
            name: robot.name.clone(),
            source: robot.source.clone(),
            joint_names: robot.independent().map(|j| j.name.clone()).collect(),
            frame_names: robot.frames.iter().map(|f| f.name.clone()).collect(),
            mimics: robot
                .joints
                .iter()
                .filter_map(|j| {
                    j.mimic.map(|m| (j.name.clone(), robot.joints[m.primary].name.clone(), m.multiplier, m.offset))
                })
                .collect(),
            joint_locations: robot.independent().map(|j| j.location).collect(),
            strict_consistency: robot.strict_consistency,
            limits: robot.independent().map(|j| j.limits).collect(),
            velocity_limits: robot.independent().map(|j| j.velocity_limit).collect(),
            effort_limits: robot.independent().map(|j| j.effort_limit).collect(),
            motors,
            parameters: robot.parameters.iter().map(|p| (p.name.clone(), p.value)).collect(),
            symbolic: false,
            standard: standard_parameters(robot, regressor::Layout::new(robot, false)),
            lengths: lengths.iter().map(|l| (l.name.clone(), l.value)).collect(),
            length_legend: lengths
                .into_iter()
                .filter(|l| l.stands_for.len() > 1 || l.stands_for[0] != l.name)
                .map(|l| (l.name, l.value, l.stands_for))
                .collect(),
            world_gravity: None,
        }
    }
}

/// The standard parameters' names and a robot's values in a layout.
fn standard_parameters(robot: &Robot, layout: regressor::Layout) -> Vec<(String, f64)> {
    layout.names().into_iter().zip(layout.values(robot)).collect()
}

/// One length the base parameters' coefficients are written in.
struct Length {
    /// Its name: the file's parameter where a DH entry is one (`hb`), else `a2`, `d3`, `z4`.
    name: String,
    value: f64,
    /// The chain's entries of this value (`a3`, `d1`), in order.
    stands_for: Vec<String>,
}

/// The chain's lengths: see [`Description::lengths`]. Entries of equal value are one length,
/// named by the file's own parameter when a DH entry is written as one, else by the first entry.
fn lengths(robot: &Robot) -> Vec<Length> {
    let mut out: Vec<Length> = Vec::new();
    for (k, j) in robot.joints.iter().enumerate() {
        // (DH name, the file's parameter it is written as, value)
        let named: Vec<(String, Option<String>, f64)> = match j.dh {
            Some(dh) => {
                let param = |e: Option<&crate::robot::expr::Expr>| match e {
                    Some(crate::robot::expr::Expr::Param(p)) => robot.parameters.get(*p).map(|p| p.name.clone()),
                    _ => None,
                };
                let s = j.symbolic.as_deref();
                let d = if j.kind == JointKind::Revolute { dh.d } else { 0.0 };
                vec![
                    (format!("a{}", k + 1), param(s.map(|s| &s.a)), dh.a),
                    (format!("d{}", k + 1), param(s.map(|s| &s.d)), d),
                ]
            }
            None => ["x", "y", "z"]
                .iter()
                .enumerate()
                .map(|(a, n)| (format!("{n}{}", k + 1), None, j.before[a][3]))
                .collect(),
        };
        for (entry, param, value) in named.into_iter().filter(|(_, _, v)| v.abs() > 1e-12) {
            match out.iter_mut().find(|l| l.value == value) {
                Some(l) => {
                    // The file's own name wins over a DH entry's.
                    if let Some(p) = param.filter(|_| l.name == l.stands_for[0]) {
                        l.name = p;
                    }
                    l.stands_for.push(entry);
                }
                None => {
                    out.push(Length { name: param.unwrap_or_else(|| entry.clone()), value, stands_for: vec![entry] })
                }
            }
        }
    }
    out
}

/// What multiplies the Coulomb levels c+ and c- at velocity `qd`: the Iverson brackets
/// [qd > 0] and [qd < 0] of the sign form, or with a smoothing scale s the weights
/// t (1 + t) / 2 and t (t - 1) / 2 of `t = tanh(qd / s)`, which tend to the brackets as |qd|
/// grows past s. Either way `c+ w+ + c- w-` opposes the motion (c+ >= 0 >= c-).
pub(crate) fn coulomb_weights(g: &mut Graph, qd: Id, smooth: Option<f64>) -> [Id; 2] {
    match smooth {
        None => [g.coulomb(qd, 1.0, 0.0), g.coulomb(qd, 0.0, 1.0)],
        Some(scale) => {
            let t = tanh_of(g, qd, scale);
            let sq = g.product([t, t]);
            [g.linear([(t, 0.5), (sq, 0.5)], 0.0), g.linear([(t, -0.5), (sq, 0.5)], 0.0)]
        }
    }
}

/// `tanh(qd / scale)`.
fn tanh_of(g: &mut Graph, qd: Id, scale: f64) -> Id {
    let x = g.scale(qd, 1.0 / scale);
    g.tanh(x)
}

/// Coulomb friction `c+ w+ + c- w-` ([`coulomb_weights`]). Numeric levels make one node in
/// the sign form (`coulomb(qd, c+, c-)`), and `a t + b t^2` with a = (c+ - c-)/2 and
/// b = (c+ + c-)/2 in the smooth one: `c tanh(qd / s)` for symmetric levels.
fn coulomb_friction(g: &mut Graph, qd: Id, [plus, minus]: [Id; 2], smooth: Option<f64>) -> Id {
    match (g.as_const(plus), g.as_const(minus), smooth) {
        (Some(p), Some(n), None) => g.coulomb(qd, p, n),
        (Some(p), Some(n), Some(_)) if p == 0.0 && n == 0.0 => g.zero(),
        (Some(p), Some(n), Some(scale)) => {
            let t = tanh_of(g, qd, scale);
            let sq = g.product([t, t]);
            g.linear([(t, (p - n) / 2.0), (sq, (p + n) / 2.0)], 0.0)
        }
        _ => {
            let [pos, neg] = coulomb_weights(g, qd, smooth);
            let (a, b) = (g.mul(pos, plus), g.mul(neg, minus));
            g.add(a, b)
        }
    }
}

/// `C_k`, the constant transform from the motion frame of joint k's parent to joint k's: its
/// `P_k` on the base, else the parent's `S` then `P_k`.
fn step(robot: &Robot, k: usize) -> crate::robot::Frame {
    let joints = &robot.joints;
    match joints[k].parent {
        None => joints[k].before,
        Some(p) => frame_mul(&joints[p].after, &joints[k].before),
    }
}

/// The pseudo-inertia of joint k's body in its frame `F_k`.
fn body_pseudo(robot: &Robot, k: usize) -> [[f64; 4]; 4] {
    let j = &robot.joints[k];
    let p = pseudo_inertia(j.inertial.mass, &j.inertial.com, &j.inertial.inertia);
    inertia::transform_pseudo_inertia(&j.after, &p)
}

/// The input of a numeric model: the robot's numbers as constants.
fn numeric_input(g: &mut Graph, robot: &Robot) -> Input {
    // Per joint of the tree, mimic joints included.
    let n = robot.joints.len();
    let joints = &robot.joints;
    let links = (0..n).map(|k| kinematics::constant(g, &step(robot, k))).collect();
    let pseudo = (0..n).map(|k| SSym::constant(g, &body_pseudo(robot, k))).collect();
    let link_pseudo = joints
        .iter()
        .map(|j| SSym::constant(g, &pseudo_inertia(j.inertial.mass, &j.inertial.com, &j.inertial.inertia)))
        .collect();
    let bodies = joints.iter().map(|j| recursion::BodyInertia::numeric(g, &j.inertial, &j.after)).collect();
    let moment = joints
        .iter()
        .map(|j| {
            let (c, s) = (j.inertial.com, &j.after);
            let mut p = [0.0, 0.0, 0.0, 1.0];
            for (a, pa) in p.iter_mut().enumerate().take(3) {
                *pa = s[a][3] + (0..3).map(|b| s[a][b] * c[b]).sum::<f64>();
            }
            let mass = g.constant(j.inertial.mass);
            p.map(|v| {
                let v = g.constant(v);
                g.mul(mass, v)
            })
        })
        .collect();
    // A floating rigid body without joints has its tip on the base.
    let tip = kinematics::constant(g, &joints.last().map_or(robot.tip, |j| frame_mul(&j.after, &robot.tip)));
    let frames = robot
        .frames
        .iter()
        .map(|f| (f.joint, kinematics::constant(g, &frame_mul(&joints[f.joint].after, &f.offset))))
        .collect();
    Input {
        kinds: joints.iter().map(|j| j.kind).collect(),
        topology: robot.topology(),
        coupling: robot.coupling(),
        links,
        pseudo,
        link_pseudo,
        bodies,
        moment,
        rotor: joints.iter().map(|j| g.constant(j.actuator.reflected_inertia())).collect(),
        viscous: joints.iter().map(|j| g.constant(j.viscous())).collect(),
        coulomb: joints.iter().map(|j| j.coulomb().map(|c| g.constant(c))).collect(),
        voltage: None,
        floating: None,
        smooth_coulomb: robot.smooth_coulomb,
        gravity: robot.gravity.map(|v| g.constant(v)),
        tip,
        frames,
        afters: joints.iter().map(|j| j.after).collect(),
    }
}

/// The input of the runtime-parameter model: the numeric input with every inertial and
/// actuator value replaced by its standard parameter's symbol.
fn runtime_input(g: &mut Graph, robot: &Robot, layout: regressor::Layout) -> Input {
    let mut input = numeric_input(g, robot);
    let n = robot.joints.len();
    input.pseudo = regressor::symbolic_pseudo(g, robot, layout);
    input.moment = input.pseudo.iter().map(|p| std::array::from_fn(|r| p.0[r][3])).collect();
    for i in 0..n {
        let [ia, fv, plus, minus] = regressor::symbolic_joint(g, layout, i);
        input.rotor[i] = ia;
        input.viscous[i] = fv;
        input.coulomb[i] = [plus, minus];
    }
    input
}

impl Model {
    /// The model of a robot, with nothing built yet. Every value is a number: this is the
    /// model that is emitted.
    pub fn new(robot: &Robot) -> Model {
        let mut graph = Graph::new(robot.independent().map(|j| j.angle_offset).collect());
        let input = numeric_input(&mut graph, robot);
        let description = Description::of(robot);
        let mut runtime_graph = Graph::new(robot.independent().map(|j| j.angle_offset).collect());
        let runtime_input = runtime_input(&mut runtime_graph, robot, regressor::Layout::new(robot, false));
        let runtime = Model {
            graph: runtime_graph,
            dof: robot.dof(),
            description: description.clone(),
            input: runtime_input,
            built: Built::default(),
            runtime: None,
        };
        Model { graph, dof: robot.dof(), description, input, built: Built::default(), runtime: Some(Box::new(runtime)) }
    }

    /// The model with the standard parameters as symbols, whose outputs the `*_with` functions
    /// are emitted from.
    pub fn runtime(&mut self) -> &mut Model {
        self.runtime.as_deref_mut().expect("a numeric model has a runtime model")
    }

    /// The model with the robot file's named parameters kept as symbols (`Var::Param(k)` for
    /// the k-th), for reading the equations in symbols. A number written as a number stays a
    /// number. `None` for a robot that is not a DH table (a URDF has no parameters).
    pub fn symbolic(robot: &Robot) -> Option<Model> {
        let mut graph = Graph::new(robot.independent().map(|j| j.angle_offset).collect());
        let params: Vec<Id> = (0..robot.parameters.len()).map(|k| graph.var(Var::Param(k as u16))).collect();
        let input = symbolic::input(&mut graph, robot, &params)?;
        let mut description = Description::of(robot);
        description.symbolic = true;
        Some(Model { graph, dof: robot.dof(), description, input, built: Built::default(), runtime: None })
    }

    /// A symbolic model's motor coefficients `[R / (N K_T), N K_E]` per joint, as expressions
    /// of the file's parameters, when every joint has a DC motor; None in a numeric model.
    pub fn voltage_coefficients(&self) -> Option<&[[Id; 2]]> {
        self.input.voltage.as_deref()
    }

    /// Each link's pseudo-inertia `J_i = ∫ r r^T dm` in its own link frame (the DH frame i, a
    /// URDF child link's frame), `[row][col]`: numbers, or in a symbolic model expressions of
    /// the file's parameters. Indexed by body (a mimic joint's link included).
    pub fn pseudo_inertias(&self) -> Vec<[[Id; 4]; 4]> {
        self.input.link_pseudo.iter().map(|j| j.0).collect()
    }

    /// Which joint each joint hangs from.
    pub fn topology(&self) -> &Topology {
        &self.input.topology
    }

    /// The coordinates of mirrored limbs, paired ([`Topology::mirrored`] over joints of one
    /// kind), as the graph numbers them (a floating base's joints after its six): the lanes the
    /// emitter may compute two at a time. A mimic joint pairs through its coordinate; pairs
    /// that would share a coordinate are dropped.
    pub fn mirrored_coordinates(&self) -> Vec<(u8, u8)> {
        let (kinds, coupling) = (&self.input.kinds, &self.input.coupling);
        let mut pairs: Vec<(u8, u8)> = self
            .input
            .topology
            .mirrored(|a, b| kinds[a] == kinds[b])
            .into_iter()
            .map(|(a, b)| (coupling[a].0 as u8, coupling[b].0 as u8))
            .filter(|(a, b)| a != b)
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        let mut seen = std::collections::BTreeMap::new();
        for &(a, b) in &pairs {
            *seen.entry(a).or_insert(0) += 1;
            *seen.entry(b).or_insert(0) += 1;
        }
        pairs.retain(|(a, b)| seen[a] == 1 && seen[b] == 1);
        pairs
    }

    fn qd(&mut self) -> Vec<Id> {
        (0..self.dof).map(|j| self.graph.var(Var::Qd(j as u8))).collect()
    }

    fn qdd(&mut self) -> Vec<Id> {
        (0..self.dof).map(|j| self.graph.var(Var::Qdd(j as u8))).collect()
    }

    /// Whether D is factored from the leaves (LTDL, on a tree without mimic joints) rather than
    /// by LDL^T, for the forms' names.
    pub fn factored_from_leaves(&self) -> bool {
        !self.solve_topology().is_chain()
    }

    /// The pattern D's factorisation may rely on: the tree's, or on coupled coordinates none
    /// (a dense LDL^T).
    fn solve_topology(&self) -> Topology {
        if self.coupled() { Topology::chain(self.dof) } else { self.input.topology.clone() }
    }

    /// Whether some joint is a mimic joint: then the bodies outnumber the coordinates, and
    /// what the stages compute per body is projected onto the coordinates.
    /// Where the standard parameters sit.
    pub fn layout(&self) -> regressor::Layout {
        regressor::Layout { floating: self.is_floating(), joints: self.input.kinds.len() }
    }

    fn coupled(&self) -> bool {
        self.input.coupling.len() != self.dof
    }

    /// The joints' rates from the coordinates' (`G v`, with G the coupling's matrix).
    fn at_joints(&mut self, v: &[Id]) -> Vec<Id> {
        if !self.coupled() {
            return v.to_vec();
        }
        let coupling = self.input.coupling.clone();
        coupling.iter().map(|&(c, k)| if k == 1.0 { v[c] } else { self.graph.scale(v[c], k) }).collect()
    }

    /// The coordinates' share of per-joint forces (`G^T f`): each mimic joint's adds to its
    /// primary's, times the multiplier (virtual work).
    fn project(&mut self, f: Vec<Id>) -> Vec<Id> {
        if !self.coupled() {
            return f;
        }
        let (n, coupling) = (self.dof, self.input.coupling.clone());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..n)
                .map(|c| {
                    let terms: Vec<(Id, f64)> =
                        coupling.iter().zip(&f).filter(|((k, _), _)| *k == c).map(|((_, m), &x)| (x, *m)).collect();
                    g.linear(terms, 0.0)
                })
                .collect()
        })
    }

    /// `G^T a G` of a per-joint matrix, exactly symmetric when `a` is: the lower triangle then
    /// mirrors the upper.
    fn project_matrix(&mut self, a: Matrix) -> Matrix {
        if !self.coupled() {
            return a;
        }
        let rows: Vec<Vec<Id>> = (0..a.len()).map(|r| a.iter().map(|row| row[r]).collect()).collect();
        let cols: Vec<Vec<Id>> = rows.into_iter().map(|col| self.project(col)).collect();
        // cols[j][c] = (G^T a)[c][j]; project each row of that.
        let n = self.dof;
        let half: Vec<Vec<Id>> = (0..n).map(|c| cols.iter().map(|col| col[c]).collect()).collect();
        let mut out: Matrix = half.into_iter().map(|row| self.project(row)).collect();
        let symmetric = (0..a.len()).all(|i| (0..i).all(|j| a[i][j] == a[j][i]));
        if symmetric {
            for i in 0..n {
                for j in 0..i {
                    out[i][j] = out[j][i];
                }
            }
        }
        out
    }

    /// `J G`: a per-joint Jacobian's columns summed onto the coordinates.
    fn project_columns(&mut self, j: Matrix) -> Matrix {
        j.into_iter().map(|row| self.project(row)).collect()
    }

    /// The Christoffel symbols of the coordinates, `c_kij = sum G_ak G_bi G_cj c_abc`.
    fn project_tensor(&mut self, t: Tensor) -> Tensor {
        if !self.coupled() {
            return t;
        }
        let n = self.dof;
        // Project the last two indices of each plane, then the first across planes.
        let planes: Vec<Matrix> = t.into_iter().map(|plane| self.project_matrix(plane)).collect();
        let mut out = vec![vec![vec![self.graph.zero(); n]; n]; n];
        for i in 0..n {
            for j in 0..n {
                let column: Vec<Id> = planes.iter().map(|p| p[i][j]).collect();
                for (k, v) in self.project(column).into_iter().enumerate() {
                    out[k][i][j] = v;
                }
            }
        }
        out
    }

    /// `dtau/dqd` from a Coriolis matrix `c` built on the Christoffel symbols: the velocity
    /// terms `h_k = sum_ij c_kij qd_i qd_j` are quadratic in qd with `c_kij = c_kji`, so
    /// `dh_k/dqd_j = 2 sum_i c_kij qd_i = 2 C_kj`; friction adds its diagonal `db_k/dqd_k`
    /// (b_k depends on qd_k alone): the viscous coefficients (summed as m^2 fv over the joints
    /// that move with a coordinate), and the smooth Coulomb form's slope.
    pub fn velocity_jacobian(&mut self, c: &Matrix) -> Matrix {
        let friction = self.friction();
        let viscous: Vec<Id> = self
            .graph
            .in_mode(Mode::RECURSIVE, |g| friction.iter().enumerate().map(|(k, &b)| g.diff_qd(b, k as u8)).collect());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..c.len())
                .map(|k| {
                    (0..c.len())
                        .map(|j| {
                            let twice = g.scale(c[k][j], 2.0);
                            if k == j { g.add(twice, viscous[k]) } else { twice }
                        })
                        .collect()
                })
                .collect()
        })
    }

    /// `roots` with each torque `tau_j` replaced by `tau_j + extra_j`.
    pub(super) fn shifted_torques(&mut self, roots: &[Id], extra: &[Id]) -> Vec<Id> {
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let shifted: Vec<Id> = extra
                .iter()
                .enumerate()
                .map(|(j, &e)| {
                    let tau = g.var(Var::Tau(j as u8));
                    g.add(tau, e)
                })
                .collect();
            g.substitute(roots, |v| match v {
                Var::Tau(j) => Some(shifted[usize::from(j)]),
                _ => None,
            })
        })
    }

    /// A Newton-Euler pass (no rotor inertia, no friction) for the given velocity and
    /// acceleration expressions, with gravity or without.
    /// What each stage of [`Model::inverse_dynamics`]'s Newton-Euler pass computes, in order:
    /// the joints' transforms (sines and cosines included), the bodies' angular velocities,
    /// their accelerations (angular, linear, and Khalil and Kleinfinger's U), and the wrenches
    /// each joint carries. The rest of τ is the projection on the joint axes, with the rotors
    /// and friction. The values are the nodes τ is built of, so that counting what each stage
    /// adds (`emit::inverse_dynamics_stages`) shares out τ's operations.
    pub fn inverse_dynamics_stages(&mut self) -> Vec<(&'static str, Vec<Id>)> {
        let f = self.frames();
        let (qd, qdd) = (self.qd(), self.qdd());
        let (qd, qdd) = (self.at_joints(&qd), self.at_joints(&qdd));
        let gravity = Some(self.input.gravity);
        let i = &self.input;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let motions = newton_euler::motions(g, &i.kinds, &i.topology, &f.steps, gravity, &qd, &qdd);
            let wrenches = newton_euler::subtree_wrenches(g, &i.topology, &f.steps, &i.pseudo, &motions);
            let steps: Vec<Id> = f.steps.iter().flatten().flatten().copied().collect();
            let velocities: Vec<Id> = motions.iter().flat_map(|m| m.w).collect();
            let accelerations: Vec<Id> =
                motions.iter().flat_map(|m| m.dw.into_iter().chain(m.a).chain(m.u.into_iter().flatten())).collect();
            let forces: Vec<Id> = wrenches.iter().flat_map(|w| w.f.into_iter().chain(w.n)).collect();
            vec![
                ("kinematics", steps),
                ("velocities", velocities),
                ("accelerations", accelerations),
                ("forces", forces),
            ]
        })
    }

    fn rnea(&mut self, f: &Frames, gravity: Option<[Id; 3]>, qd: &[Id], qdd: &[Id]) -> Vec<Id> {
        let (qd, qdd) = (&self.at_joints(qd), &self.at_joints(qdd));
        let i = &self.input;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let motions = newton_euler::motions(g, &i.kinds, &i.topology, &f.steps, gravity, qd, qdd);
            newton_euler::rnea(g, &i.kinds, &i.topology, &f.steps, &i.pseudo, &motions)
        })
    }
}

stages! {
    /// The chain's frames.
    frames -> Rc<Frames>,
    |m| {
        let i = &m.input;
        Rc::new(frames::frames(&mut m.graph, &i.kinds, &i.topology, &i.coupling, &i.links))
    };

    /// The base-to-`F_k` transforms multiplied out keeping each product as an operand,
    /// so that each is computed once on the way to the tip.
    chain_recursive -> Rc<Vec<SMat>>,
    |m| {
        let f = m.frames();
        let topology = &m.input.topology;
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            let mut base: Vec<SMat> = Vec::with_capacity(f.steps.len());
            for (k, step) in f.steps.iter().enumerate() {
                let next = match topology.parent(k) {
                    None => *step,
                    Some(p) => kinematics::mul(g, &base[p], step),
                };
                base.push(next);
            }
            Rc::new(base)
        })
    };

    /// The tip frame's pose in the base frame, `[row][column]` of the homogeneous transform.
    end_effector_pose -> SMat,
    |m| {
        let f = m.frames();
        tip::pose(&mut m.graph, &f.base, &m.input.tip)
    };

    /// The same pose on [`Model::chain_recursive`].
    end_effector_pose_recursive -> SMat,
    |m| {
        let base = m.chain_recursive();
        m.graph.in_mode(Mode::RECURSIVE, |g| tip::pose(g, &base, &m.input.tip))
    };

    /// The geometric Jacobian of the tip frame's origin, `[row][joint]`, rows
    /// `[vx, vy, vz, wx, wy, wz]` in base-frame axes.
    jacobian -> Matrix,
    |m| {
        let (f, pose) = (m.frames(), m.end_effector_pose());
        let support = tip::tip_support(&m.input.topology);
        let j = tip::jacobian(&mut m.graph, &m.input.kinds, &support, &f.base, &pose);
        m.project_columns(j)
    };

    /// The same Jacobian on [`Model::chain_recursive`].
    jacobian_recursive -> Matrix,
    |m| {
        let (base, pose) = (m.chain_recursive(), m.end_effector_pose_recursive());
        let (kinds, support) = (&m.input.kinds, tip::tip_support(&m.input.topology));
        let j = m.graph.in_mode(Mode::RECURSIVE, |g| tip::jacobian(g, kinds, &support, &base, &pose));
        m.project_columns(j)
    };

    /// Each named frame's pose in the base frame, `[row][column]` of its homogeneous
    /// transform.
    frame_poses -> Vec<SMat>,
    |m| {
        let f = m.frames();
        let named = m.input.frames.clone();
        named.iter().map(|(k, offset)| kinematics::mul(&mut m.graph, &f.base[*k], offset)).collect()
    };

    /// The same poses on [`Model::chain_recursive`].
    frame_poses_recursive -> Vec<SMat>,
    |m| {
        let base = m.chain_recursive();
        let named = m.input.frames.clone();
        m.graph.in_mode(Mode::RECURSIVE, |g| named.iter().map(|(k, offset)| kinematics::mul(g, &base[*k], offset)).collect())
    };

    /// Each named frame's geometric Jacobian, `[row][joint]` as [`Model::jacobian`]'s: the
    /// columns of the joints that do not support its body are zero.
    frame_jacobians -> Vec<Matrix>,
    |m| {
        let (f, poses) = (m.frames(), m.frame_poses());
        let named = m.input.frames.clone();
        let each: Vec<Matrix> = named
            .iter()
            .zip(&poses)
            .map(|((k, _), pose)| {
                let support = m.input.topology.support(*k);
                tip::jacobian(&mut m.graph, &m.input.kinds, &support, &f.base, pose)
            })
            .collect();
        each.into_iter().map(|j| m.project_columns(j)).collect()
    };

    /// The same Jacobians on [`Model::chain_recursive`].
    frame_jacobians_recursive -> Vec<Matrix>,
    |m| {
        let (base, poses) = (m.chain_recursive(), m.frame_poses_recursive());
        let named = m.input.frames.clone();
        let (kinds, topology) = (&m.input.kinds, &m.input.topology);
        let each: Vec<Matrix> = m.graph.in_mode(Mode::RECURSIVE, |g| {
            named
                .iter()
                .zip(&poses)
                .map(|((k, _), pose)| tip::jacobian(g, kinds, &topology.support(*k), &base, pose))
                .collect()
        });
        each.into_iter().map(|j| m.project_columns(j)).collect()
    };

    /// The joint torques of the external wrenches, `sum_i J_i^T w_i`: each named frame's
    /// geometric Jacobian (base axes, at its origin) against its wrench `Var::Wrench(i, ..)`,
    /// force then torque; on a chain without named frames, the tip's (`Var::Wrench(TIP, ..)`).
    /// The power of the wrench, `f . v + n . w`, is `tau . qd` of these torques.
    external_torques -> Vec<Id>,
    |m| {
        let jacobians: Vec<(u8, Matrix)> = if m.description.frame_names.is_empty() {
            vec![(crate::sym::TIP, m.jacobian_recursive())]
        } else {
            let each = m.frame_jacobians_recursive();
            each.into_iter().enumerate().map(|(f, j)| (u8::try_from(f).expect("at most 254 frames"), j)).collect()
        };
        let dof = m.dof;
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..dof)
                .map(|j| {
                    let mut terms = Vec::new();
                    for (f, jac) in &jacobians {
                        for (r, row) in jac.iter().enumerate() {
                            if row[j] != g.zero() {
                                let w = g.var(Var::Wrench(*f, r as u8));
                                terms.push(g.mul(row[j], w));
                            }
                        }
                    }
                    g.sum(terms)
                })
                .collect()
        })
    };

    /// `tau - sum_i J_i^T w_i`: the torques that produce `qdd` while the environment applies
    /// the wrenches ([`Model::external_torques`]).
    inverse_dynamics_external -> Vec<Id>,
    |m| {
        let (tau, ext) = (m.inverse_dynamics(), m.external_torques());
        m.graph.in_mode(Mode::RECURSIVE, |g| tau.iter().zip(&ext).map(|(&t, &e)| g.linear([(t, 1.0), (e, -1.0)], 0.0)).collect())
    };

    /// The forward dynamics under the torques and the external wrenches: `forward_dynamics` at
    /// `tau + sum_i J_i^T w_i`, from the LDL^T form.
    forward_dynamics_external -> Vec<Id>,
    |m| {
        let (a, ext) = (m.forward_dynamics(), m.external_torques());
        m.shifted_torques(&a, &ext)
    };

    /// The same from the CRBA form.
    forward_dynamics_external_crba -> Vec<Id>,
    |m| {
        let (a, ext) = (m.forward_dynamics_crba(), m.external_torques());
        m.shifted_torques(&a, &ext)
    };

    /// D(q), full and symmetric, with `N^2 J_m` on the diagonal.
    mass_matrix -> Matrix,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let d = mass::mass_matrix(&mut m.graph, &i.kinds, &i.topology, &f, &i.pseudo, &i.rotor);
        m.project_matrix(d)
    };

    /// D(q) by the composite-rigid-body recursion: the same values, and fewer operations
    /// where the geometry is general.
    mass_matrix_crba -> Matrix,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let d = mass::mass_matrix_crba(&mut m.graph, &i.kinds, &i.topology, &f, &i.pseudo, &i.rotor);
        m.project_matrix(d)
    };

    /// The Christoffel symbols `c_kij`, indexed `[k][i][j]`.
    christoffel -> Tensor,
    |m| {
        let d = m.mass_matrix();
        // The skip rule is the tree's; coupled coordinates have no tree of their own, and
        // the graph finds the zeros of their derivatives by itself.
        let topology = (!m.coupled()).then(|| m.input.topology.clone());
        christoffel::christoffel(&mut m.graph, topology.as_ref(), &d)
    };

    /// The Christoffel symbols from spatial quantities, without differentiating D: the
    /// same values, and far fewer operations where the geometry is general.
    christoffel_spatial -> Tensor,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let c = christoffel::spatial(&mut m.graph, &i.kinds, &i.topology, &f, &i.pseudo);
        m.project_tensor(c)
    };

    /// C(q, qd) on [`Model::christoffel_spatial`].
    coriolis_matrix_spatial -> Matrix,
    |m| {
        let (c, qd) = (m.christoffel_spatial(), m.qd());
        christoffel::coriolis_matrix(&mut m.graph, &c, &qd)
    };

    /// C(q, qd) from composite inertias, their rates and composite momenta (Echeandia and
    /// Wensing's factorisation, carried up the tree in O(N^2)).
    coriolis_matrix_composite -> Matrix,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let rates = m.at_joints(&qd);
        let i = &m.input;
        let c = coriolis::coriolis_matrix(&mut m.graph, &i.kinds, &i.topology, &f.steps, &i.pseudo, &rates);
        m.project_matrix(c)
    };

    /// The generalized momentum `p = D(q) qd`, by recursion.
    momentum -> Vec<Id>,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let rates = m.at_joints(&qd);
        let i = &m.input;
        let p = momentum::momentum(&mut m.graph, &i.kinds, &i.topology, &f.steps, &i.pseudo, &i.rotor, &rates);
        m.project(p)
    };

    /// C(q, qd) as `(Ddot + dp/dq - (dp/dq)^T) / 2`: the Christoffel matrix, in O(N^2).
    coriolis_matrix_momentum -> Matrix,
    |m| {
        let (d, p) = (m.mass_matrix_crba(), m.momentum());
        momentum::coriolis_matrix(&mut m.graph, &d, &p)
    };

    /// C(q, qd) with `C_kj = sum_i c_kij qd_i`.
    coriolis_matrix -> Matrix,
    |m| {
        let (c, qd) = (m.christoffel(), m.qd());
        christoffel::coriolis_matrix(&mut m.graph, &c, &qd)
    };

    /// C(q, qd) qd from the Christoffel symbols.
    coriolis -> Vec<Id>,
    |m| {
        let (c, qd) = (m.christoffel(), m.qd());
        christoffel::coriolis(&mut m.graph, &c, &qd)
    };

    /// C(q, qd) qd from the Newton-Euler pass: the same values, fewer operations.
    coriolis_rne -> Vec<Id>,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let zeros = vec![m.graph.zero(); m.dof];
        let rne = m.rnea(&f, None, &qd, &zeros);
        m.project(rne)
    };

    /// G(q) in the Lagrange-Euler form (printed by the equations view).
    gravity -> Vec<Id>,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let g = gravity::gravity(&mut m.graph, &i.kinds, &i.topology, &f, &i.moment, i.gravity);
        m.project(g)
    };

    /// G(q) from the Newton-Euler pass with qd = qdd = 0: the same values.
    gravity_rne -> Vec<Id>,
    |m| {
        let f = m.frames();
        let zeros = vec![m.graph.zero(); m.dof];
        let g = Some(m.input.gravity);
        let rne = m.rnea(&f, g, &zeros, &zeros);
        m.project(rne)
    };

    /// b(qd): `(N^2 B_m + B_joint) qd_i + |N| c(sign qd_i) + c_joint sign qd_i`.
    friction -> Vec<Id>,
    |m| {
        let b = m.friction_at_joints();
        m.project(b)
    };

    /// b at each joint, for its own rate (a mimic joint's included).
    friction_at_joints -> Vec<Id>,
    |m| {
        let qd = m.qd();
        let qd = m.at_joints(&qd);
        let i = &m.input;
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..qd.len())
                .map(|k| {
                    let coulomb = coulomb_friction(g, qd[k], i.coulomb[k], i.smooth_coulomb);
                    let viscous = g.mul(qd[k], i.viscous[k]);
                    g.add(viscous, coulomb)
                })
                .collect()
        })
    };

    /// `D qdd + C qd + G + b` through the Newton-Euler pass, rotor inertia and friction added
    /// per joint.
    inverse_dynamics -> Vec<Id>,
    |m| {
        let (f, qd, qdd, b) = (m.frames(), m.qd(), m.qdd(), m.friction_at_joints());
        let g = Some(m.input.gravity);
        let rne = m.rnea(&f, g, &qd, &qdd);
        let (rotor, qdd) = (m.input.rotor.clone(), m.at_joints(&qdd));
        let tau = m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..rne.len())
                .map(|i| {
                    let spin = g.mul(qdd[i], rotor[i]);
                    g.sum([rne[i], spin, b[i]])
                })
                .collect()
        });
        m.project(tau)
    };

    /// The same from the Lagrange-Euler terms, `sum_k d_ik qdd_k + (C qd)_i + G_i + b_i`.
    inverse_dynamics_lagrange -> Vec<Id>,
    |m| {
        let (d, c, gr, b, qdd) = (m.mass_matrix(), m.coriolis(), m.gravity(), m.friction(), m.qdd());
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..qdd.len())
                .map(|i| {
                    let h = g.sum([c[i], gr[i], b[i]]);
                    let mut terms: Vec<Id> = (0..qdd.len()).map(|k| g.mul(d[i][k], qdd[k])).collect();
                    terms.push(h);
                    g.sum(terms)
                })
                .collect()
        })
    };

    /// `h = C qd + G + b`, the torque at zero acceleration, through the Newton-Euler pass.
    nonlinear -> Vec<Id>,
    |m| {
        let (f, qd, b) = (m.frames(), m.qd(), m.friction_at_joints());
        let zeros = vec![m.graph.zero(); m.dof];
        let g = Some(m.input.gravity);
        let rne = m.rnea(&f, g, &qd, &zeros);
        let h = m.graph.in_mode(Mode::RECURSIVE, |g| (0..rne.len()).map(|i| g.add(rne[i], b[i])).collect());
        m.project(h)
    };

    /// `qdd = D^-1 (tau - h)`, through an unrolled LDL^T of D.
    forward_dynamics -> Vec<Id>,
    |m| {
        let (d, h) = (m.mass_matrix(), m.nonlinear());
        let t = m.solve_topology();
        solve::forward_dynamics(&mut m.graph, &t, &d, &h)
    };

    /// The forward dynamics solved on [`Model::mass_matrix_crba`].
    forward_dynamics_crba -> Vec<Id>,
    |m| {
        let (d, h) = (m.mass_matrix_crba(), m.nonlinear());
        let t = m.solve_topology();
        solve::forward_dynamics(&mut m.graph, &t, &d, &h)
    };

    /// `K` from the bodies' velocities, the rotors included: the same value, O(N).
    kinetic_energy_rne -> Id,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let rates = m.at_joints(&qd);
        let i = &m.input;
        mass::kinetic_energy_rne(&mut m.graph, &i.kinds, &i.topology, &f.steps, &i.pseudo, &i.rotor, &rates)
    };

    /// `K = qd^T D qd / 2`, the rotors included.
    kinetic_energy -> Id,
    |m| {
        let (d, qd) = (m.mass_matrix(), m.qd());
        mass::kinetic_energy(&mut m.graph, &d, &qd)
    };

    /// `P = -sum m_j g^T T_j r_j`, zero at the base origin.
    potential_energy -> Id,
    |m| {
        let f = m.frames();
        let i = &m.input;
        gravity::potential_energy(&mut m.graph, &f, &i.moment, i.gravity)
    };

    /// The regressor Y, `[coordinate][standard parameter]`, with `tau = Y pi`: on a floating
    /// base its six rows are the base's wrench, and its first ten columns the base body's.
    regressor -> Matrix,
    |m| {
        let (f, qd, qdd) = (m.frames(), m.qd(), m.qdd());
        let (rates, accelerations) = (m.at_joints(&qd), m.at_joints(&qdd));
        let layout = m.layout();
        let i = &m.input;
        let y = m.graph.in_mode(Mode::RECURSIVE, |g| {
            let root = match &i.floating {
                Some(_) => regressor::Root::Floating(floating::base_motion(g, &qd, &qdd, Some(i.gravity))),
                None => regressor::Root::Fixed(i.gravity),
            };
            let chain = regressor::Chain { kinds: &i.kinds, topology: &i.topology, steps: &f.steps, afters: &i.afters };
            regressor::regressor(g, &chain, &root, layout, (&rates, &accelerations), i.smooth_coulomb)
        });
        // The joints' rows projected onto the coordinates column by column; a floating base's
        // rows are its own.
        let base_rows = y.len() - i.kinds.len();
        let columns: Vec<Vec<Id>> = (0..layout.count())
            .map(|k| {
                let mut c = m.project(y[base_rows..].iter().map(|row| row[k]).collect());
                for (r, row) in y[..base_rows].iter().enumerate() {
                    c[r] = row[k];
                }
                c
            })
            .collect();
        (0..m.dof).map(|r| columns.iter().map(|c| c[r]).collect()).collect()
    };

    /// The same dtau/dq, with `dtau/dqd = 2 C + fv` on the composite form of C.
    inverse_dynamics_derivatives_composite -> (Matrix, Matrix),
    |m| {
        let ((dq, _), c) = (m.inverse_dynamics_derivatives(), m.coriolis_matrix_composite());
        (dq, m.velocity_jacobian(&c))
    };

    /// The base parameters, found on the regressor.
    base_parameters -> Rc<base::BaseParameters>,
    |m| {
        let y = m.regressor();
        let names: Vec<String> = m.description.standard.iter().map(|(n, _)| n.clone()).collect();
        Rc::new(base::base_parameters(&m.graph, &y, m.layout(), &names, &m.description.lengths))
    };

    /// The base regressor: the regressor's columns of the kept parameters.
    base_regressor -> Matrix,
    |m| {
        let (y, b) = (m.regressor(), m.base_parameters());
        y.iter().map(|row| b.kept.iter().map(|&k| row[k]).collect()).collect()
    };

    /// `(dtau/dq, dtau/dqd)` of the Newton-Euler tau, `[i][j]`: its own graph differentiated.
    inverse_dynamics_derivatives -> (Matrix, Matrix),
    |m| {
        let tau = m.inverse_dynamics();
        derivatives::jacobians(&mut m.graph, &tau)
    };

    /// The same dtau/dq, with `dtau/dqd = 2 C + fv` on the spatial Coriolis matrix.
    inverse_dynamics_derivatives_spatial -> (Matrix, Matrix),
    |m| {
        let ((dq, _), c) = (m.inverse_dynamics_derivatives(), m.coriolis_matrix_spatial());
        (dq, m.velocity_jacobian(&c))
    };

    /// The same dtau/dq, with `dtau/dqd = 2 C + fv` on the momentum form of C.
    inverse_dynamics_derivatives_momentum -> (Matrix, Matrix),
    |m| {
        let ((dq, _), c) = (m.inverse_dynamics_derivatives(), m.coriolis_matrix_momentum());
        (dq, m.velocity_jacobian(&c))
    };

    /// The base parameters as combinations of the standard parameters `Var::Param(k)`, in the
    /// runtime model's graph (which [`Model::runtime`] gives).
    base_parameter_combinations -> Vec<Id>,
    |m| {
        let base = m.base_parameters();
        let g = &mut m.runtime().graph;
        base.params
            .iter()
            .map(|b| {
                let terms: Vec<(Id, f64)> = b.terms.iter().map(|&(k, c)| (g.var(Var::Param(k as u16)), c)).collect();
                g.linear(terms, 0.0)
            })
            .collect()
    };

    /// `D^-1` from the LDL^T of the trace D.
    mass_matrix_inverse -> Matrix,
    |m| {
        let d = m.mass_matrix();
        let t = m.solve_topology();
        solve::inverse(&mut m.graph, &t, &d)
    };

    /// `D^-1` from the LDL^T of the composite-rigid-body D.
    mass_matrix_inverse_crba -> Matrix,
    |m| {
        let d = m.mass_matrix_crba();
        let t = m.solve_topology();
        solve::inverse(&mut m.graph, &t, &d)
    };

    /// `(dqdd/dq, dqdd/dqd, D^-1)` on the trace D's factorisation.
    forward_dynamics_derivatives -> (Matrix, Matrix, Matrix),
    |m| {
        let (qdd, minv, (dq, dqd)) = (m.forward_dynamics(), m.mass_matrix_inverse(), m.inverse_dynamics_derivatives());
        derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd)
    };

    /// The same on the composite-rigid-body D's factorisation.
    forward_dynamics_derivatives_crba -> (Matrix, Matrix, Matrix),
    |m| {
        let (qdd, minv, (dq, dqd)) =
            (m.forward_dynamics_crba(), m.mass_matrix_inverse_crba(), m.inverse_dynamics_derivatives());
        derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd)
    };

    /// The same on the composite-rigid-body D's factorisation, with `dtau/dqd = 2 C + fv`
    /// from the composite form of the Coriolis matrix.
    forward_dynamics_derivatives_crba_coriolis -> (Matrix, Matrix, Matrix),
    |m| {
        let (qdd, minv, (dq, _)) =
            (m.forward_dynamics_crba(), m.mass_matrix_inverse_crba(), m.inverse_dynamics_derivatives());
        let c = m.coriolis_matrix_composite();
        let dqd = m.velocity_jacobian(&c);
        derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd)
    };
}
