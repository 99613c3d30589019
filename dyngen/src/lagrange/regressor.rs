//! The dynamics as linear in the inertial and actuator parameters, `tau = Y(q, qd, qdd) pi`.
//!
//! The standard parameter vector `pi` has ten entries per body, then four per joint:
//! - body i (what joint i moves, welded children included): `[m, m cx, m cy, m cz, Ixx, Ixy,
//!   Iyy, Ixz, Iyz, Izz]`, with c and I in the body's link frame and I about that frame's
//!   origin (tensor elements: `Ixy = -integral x y dm`), Pinocchio's dynamic parameters;
//! - joint i: `[Ia, fv, fc+, fc-]`, the reflected rotor inertia `N^2 J_m`, the joint-side
//!   viscous coefficient and the Coulomb levels for qd > 0 and qd < 0.
//!
//! Y's body columns come from the Newton-Euler pass: body j's wrench is linear in its
//! pseudo-inertia, so the column of its k-th parameter is the wrench of the k-th basis
//! pseudo-inertia, and its torque at each joint i supporting j is that wrench paired with joint
//! i's axis carried to `F_j` (a motion vector, `s_i^(j)`). The forward pass is τ's own, shared.

use super::kinematics::{self, SMat, SSym};
use super::newton_euler;
use super::spatial::{self, Motion, motion_to_child, power};
use crate::robot::Topology;
use crate::robot::{Inertial, JointKind, Robot};
use crate::sym::{Graph, Id, Var};

/// Parameters per body.
pub const PER_BODY: usize = 10;
/// A floating base's rows of the regressor: its wrench, force then moment.
const BASE_ROWS: usize = 6;
/// Parameters per joint.
pub const PER_JOINT: usize = 4;

/// The names of a body's parameters, without the body's number.
pub const BODY_NAMES: [&str; PER_BODY] = ["m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"];
/// The names of a joint's parameters, without the joint's number: `fcp` and `fcn` are the
/// Coulomb levels for positive and negative velocity.
pub const JOINT_NAMES: [&str; PER_JOINT] = ["Ia", "fv", "fcp", "fcn"];

/// Where each standard parameter sits: on a fixed base ten per joint's body, then four per
/// joint; on a floating base the base body's ten come first (body 0, Pinocchio's free flyer's
/// body), then the same.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Whether the base floats: a body of its own, with the first ten parameters.
    pub floating: bool,
    /// The joints of the tree (mimic joints included): a body and four parameters each.
    pub joints: usize,
}

impl Layout {
    /// A robot's layout, on a floating base or a fixed one.
    pub fn new(robot: &Robot, floating: bool) -> Layout {
        Layout { floating, joints: robot.joints.len() }
    }

    /// The bodies with parameters: the joints', and a floating base's.
    pub fn bodies(&self) -> usize {
        self.joints + usize::from(self.floating)
    }

    /// The number of standard parameters.
    pub fn count(&self) -> usize {
        PER_BODY * self.bodies() + PER_JOINT * self.joints
    }

    /// The index of joint j's body's first parameter.
    pub fn body(&self, j: usize) -> usize {
        PER_BODY * (j + usize::from(self.floating))
    }

    /// The index of joint i's first actuator parameter.
    pub fn joint(&self, i: usize) -> usize {
        PER_BODY * self.bodies() + PER_JOINT * i
    }

    /// The standard parameters' names: 1-based joint numbers (`m1`, `Izz3`, `Ia2`), and a
    /// floating base's body numbered 0 (`m0`, `Izz0`).
    pub fn names(&self) -> Vec<String> {
        let first = usize::from(!self.floating);
        let bodies = (first..=self.joints).flat_map(|i| BODY_NAMES.iter().map(move |n| format!("{n}{i}")));
        let joints = (1..=self.joints).flat_map(|i| JOINT_NAMES.iter().map(move |n| format!("{n}{i}")));
        bodies.chain(joints).collect()
    }

    /// A robot's own standard parameters, in the order of [`Layout::names`].
    pub fn values(&self, robot: &Robot) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.count());
        if self.floating {
            out.extend(body_values(&robot.base_inertial));
        }
        for j in &robot.joints {
            out.extend(body_values(&j.inertial));
        }
        for j in &robot.joints {
            let [plus, minus] = j.coulomb();
            out.extend([j.actuator.reflected_inertia(), j.viscous(), plus, minus]);
        }
        out
    }
}

/// A body's ten parameters `[m, m c, I about the link frame's origin]`.
fn body_values(inertial: &Inertial) -> [f64; PER_BODY] {
    let (m, c, ic) = (inertial.mass, inertial.com, inertial.inertia);
    // I about the link frame's origin: I_c + m (|c|^2 1 - c c^T).
    let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    let io = |a: usize, b: usize| ic[a][b] + m * (if a == b { cc } else { 0.0 } - c[a] * c[b]);
    [m, m * c[0], m * c[1], m * c[2], io(0, 0), io(0, 1), io(1, 1), io(0, 2), io(1, 2), io(2, 2)]
}

/// The pseudo-inertia `[[Sigma, h], [h^T, m]]` about the link frame's origin of the body whose
/// parameters are `p` (`[m, h, I]` in the order of [`BODY_NAMES`]), with `Sigma = tr(I)/2 1 - I`.
pub fn pseudo_of(p: &[f64; PER_BODY]) -> [[f64; 4]; 4] {
    let [m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz] = *p;
    let inertia = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]];
    let half = 0.5 * (ixx + iyy + izz);
    let h = [hx, hy, hz];
    let mut j = [[0.0; 4]; 4];
    for a in 0..3 {
        for b in 0..3 {
            j[a][b] = if a == b { half } else { 0.0 } - inertia[a][b];
        }
        j[a][3] = h[a];
        j[3][a] = h[a];
    }
    j[3][3] = m;
    j
}

/// The pseudo-inertia of the k-th body parameter set to 1 and the others to 0.
fn basis(k: usize) -> [[f64; 4]; 4] {
    let mut p = [0.0; PER_BODY];
    p[k] = 1.0;
    pseudo_of(&p)
}

/// A body's pseudo-inertia in its link frame with its ten parameters the symbols
/// `Var::Param(first ..)`, linear in them.
fn symbolic_body(g: &mut Graph, bases: &[[[f64; 4]; 4]], first: usize) -> SSym {
    let params: Vec<Id> = (0..PER_BODY).map(|k| g.var(Var::Param((first + k) as u16))).collect();
    SSym(std::array::from_fn(|r| {
        std::array::from_fn(|c| g.linear((0..PER_BODY).map(|k| (params[k], bases[k][r][c])), 0.0))
    }))
}

/// Each joint body's pseudo-inertia in `F_k` with its ten parameters as the symbols
/// `Var::Param(layout.body(k) ..)`: `S_k J(pi_k) S_k^T`, linear in them.
pub fn symbolic_pseudo(g: &mut Graph, robot: &Robot, layout: Layout) -> Vec<SSym> {
    let bases: Vec<[[f64; 4]; 4]> = (0..PER_BODY).map(basis).collect();
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(b, j)| {
            let own = symbolic_body(g, &bases, layout.body(b));
            let after = kinematics::constant(g, &j.after);
            kinematics::congruence(g, &after, &own)
        })
        .collect()
}

/// A floating base body's pseudo-inertia in the base frame with its ten parameters the
/// symbols `Var::Param(0..10)`.
pub fn symbolic_base(g: &mut Graph) -> SSym {
    let bases: Vec<[[f64; 4]; 4]> = (0..PER_BODY).map(basis).collect();
    symbolic_body(g, &bases, 0)
}

/// Joint i's parameter symbols `[Ia, fv, fc+, fc-]`.
pub fn symbolic_joint(g: &mut Graph, layout: Layout, i: usize) -> [Id; PER_JOINT] {
    std::array::from_fn(|k| g.var(Var::Param((layout.joint(i) + k) as u16)))
}

/// The tree the regressor is written for: its joints' kinds and parents, the constant
/// transforms between their motions, and the link frames `S_k`.
#[derive(Clone, Copy)]
pub struct Chain<'a> {
    /// Each joint's kind.
    pub kinds: &'a [JointKind],
    /// Which joint each hangs from.
    pub topology: &'a Topology,
    /// The constant transforms from each parent's motion to the joint's.
    pub steps: &'a [SMat],
    /// The link frames `S_k`.
    pub afters: &'a [[[f64; 4]; 4]],
}

/// What the tree hangs from.
pub enum Root {
    /// A fixed base, with gravity in its frame.
    Fixed([Id; 3]),
    /// A floating base moving as this motion (gravity folded into its acceleration), whose
    /// body has parameters of its own.
    Floating(newton_euler::BodyMotion),
}

/// Y for a tree with the given constant transforms, in the graph's current mode: on a fixed
/// base `[joint][parameter]`; on a floating one the base's six rows first (the wrench `[f, n]`
/// in its frame), then the joints'. `afters` are the link frames `S_k`, in which the
/// parameters are written (a floating base's in its own frame).
pub fn regressor(
    g: &mut Graph,
    chain: &Chain,
    root: &Root,
    layout: Layout,
    (qd, qdd): (&[Id], &[Id]),
    smooth_coulomb: Option<f64>,
) -> Vec<Vec<Id>> {
    let Chain { kinds, topology, steps, afters } = *chain;
    let n = kinds.len();
    let zero = g.zero();
    let base_rows = if layout.floating { BASE_ROWS } else { 0 };
    let mut y = vec![vec![zero; layout.count()]; base_rows + n];
    let (motions, base_axes) = match root {
        Root::Fixed(gravity) => (newton_euler::motions(g, kinds, topology, steps, Some(*gravity), qd, qdd), Vec::new()),
        Root::Floating(base) => {
            let motions = newton_euler::motions_from(g, kinds, topology, steps, base, qd, qdd);
            // The base's unit twists, linear first, and its own body's columns.
            let axes: Vec<(usize, Motion)> = spatial::base_axes(g).into_iter().enumerate().collect();
            for k in 0..PER_BODY {
                let pseudo = SSym::constant(g, &basis(k));
                let w = newton_euler::wrench(g, base, &pseudo);
                for (r, s) in &axes {
                    y[*r][k] = power(g, s, &w);
                }
            }
            (motions, axes)
        }
    };
    // axes[j]: the rows' axes of everything supporting body j, carried to F_j, base first.
    let mut axes: Vec<Vec<(usize, Motion)>> = Vec::with_capacity(n);
    for j in 0..n {
        let above = topology.parent(j).map_or(&base_axes, |p| &axes[p]);
        let mut here: Vec<(usize, Motion)> =
            above.iter().map(|(i, s)| (*i, motion_to_child(g, &steps[j], s))).collect();
        here.push((base_rows + j, spatial::axis(g, kinds[j])));
        for k in 0..PER_BODY {
            let pseudo = SSym::constant(g, &super::inertia::transform_pseudo_inertia(&afters[j], &basis(k)));
            let w = newton_euler::wrench(g, &motions[j], &pseudo);
            for (i, s) in &here {
                y[*i][layout.body(j) + k] = power(g, s, &w);
            }
        }
        axes.push(here);
    }
    for i in 0..n {
        let (col, row) = (layout.joint(i), &mut y[base_rows + i]);
        row[col] = qdd[i];
        row[col + 1] = qd[i];
        [row[col + 2], row[col + 3]] = super::friction::coulomb_weights(g, qd[i], smooth_coulomb);
    }
    y
}
