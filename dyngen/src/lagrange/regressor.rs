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
use crate::robot::{JointKind, Robot};
use crate::sym::{Graph, Id, Var};

/// Parameters per body.
pub const PER_BODY: usize = 10;
/// Parameters per joint.
pub const PER_JOINT: usize = 4;

/// The names of a body's parameters, without the body's number.
pub const BODY_NAMES: [&str; PER_BODY] = ["m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"];
/// The names of a joint's parameters, without the joint's number: `fcp` and `fcn` are the
/// Coulomb levels for positive and negative velocity.
pub const JOINT_NAMES: [&str; PER_JOINT] = ["Ia", "fv", "fcp", "fcn"];

/// The number of standard parameters of a chain of `dof` joints.
pub fn count(dof: usize) -> usize {
    (PER_BODY + PER_JOINT) * dof
}

/// The standard parameters' names (1-based body and joint numbers: `m1`, `Izz3`, `Ia2`).
pub fn names(dof: usize) -> Vec<String> {
    let bodies = (1..=dof).flat_map(|i| BODY_NAMES.iter().map(move |n| format!("{n}{i}")));
    let joints = (1..=dof).flat_map(|i| JOINT_NAMES.iter().map(move |n| format!("{n}{i}")));
    bodies.chain(joints).collect()
}

/// A robot's own standard parameters, in the order of [`names`].
pub fn values(robot: &Robot) -> Vec<f64> {
    let mut out = Vec::with_capacity(count(robot.joints.len()));
    for j in &robot.joints {
        let (m, c, ic) = (j.inertial.mass, j.inertial.com, j.inertial.inertia);
        // I about the link frame's origin: I_c + m (|c|^2 1 - c c^T).
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        let io = |a: usize, b: usize| ic[a][b] + m * (if a == b { cc } else { 0.0 } - c[a] * c[b]);
        out.extend([m, m * c[0], m * c[1], m * c[2], io(0, 0), io(0, 1), io(1, 1), io(0, 2), io(1, 2), io(2, 2)]);
    }
    for j in &robot.joints {
        let [plus, minus] = j.coulomb();
        out.extend([j.actuator.reflected_inertia(), j.viscous(), plus, minus]);
    }
    out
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

/// Each body's pseudo-inertia in `F_k` with its ten parameters as the symbols
/// `Var::Param(10 k ..)`: `S_k J(pi_k) S_k^T`, linear in them.
pub fn symbolic_pseudo(g: &mut Graph, robot: &Robot) -> Vec<SSym> {
    let bases: Vec<[[f64; 4]; 4]> = (0..PER_BODY).map(basis).collect();
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(b, j)| {
            let params: Vec<Id> = (0..PER_BODY).map(|k| g.var(Var::Param((PER_BODY * b + k) as u16))).collect();
            let own = SSym(std::array::from_fn(|r| {
                std::array::from_fn(|c| g.linear((0..PER_BODY).map(|k| (params[k], bases[k][r][c])), 0.0))
            }));
            let after = kinematics::constant(g, &j.after);
            kinematics::congruence(g, &after, &own)
        })
        .collect()
}

/// Joint i's parameter symbols `[Ia, fv, fc+, fc-]`.
pub fn symbolic_joint(g: &mut Graph, dof: usize, i: usize) -> [Id; PER_JOINT] {
    std::array::from_fn(|k| g.var(Var::Param((PER_BODY * dof + PER_JOINT * i + k) as u16)))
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

/// Y, `[joint][parameter]`, for a chain with the given constant transforms, in the graph's
/// current mode. `afters` are the link frames `S_k`, in which the parameters are written.
pub fn regressor(
    g: &mut Graph,
    chain: &Chain,
    gravity: [Id; 3],
    (qd, qdd): (&[Id], &[Id]),
    smooth_coulomb: Option<f64>,
) -> Vec<Vec<Id>> {
    let Chain { kinds, topology, steps, afters } = *chain;
    let n = kinds.len();
    let zero = g.zero();
    let mut y = vec![vec![zero; count(n)]; n];
    let motions = newton_euler::motions(g, kinds, topology, steps, Some(gravity), qd, qdd);
    // axes[j]: the axes of the joints supporting body j, carried to F_j, base first.
    let mut axes: Vec<Vec<(usize, Motion)>> = Vec::with_capacity(n);
    for j in 0..n {
        let mut here: Vec<(usize, Motion)> = match topology.parent(j) {
            Some(p) => axes[p].iter().map(|(i, s)| (*i, motion_to_child(g, &steps[j], s))).collect(),
            None => Vec::new(),
        };
        here.push((j, spatial::axis(g, kinds[j])));
        for k in 0..PER_BODY {
            let pseudo = SSym::constant(g, &super::inertia::transform_pseudo_inertia(&afters[j], &basis(k)));
            let w = newton_euler::wrench(g, &motions[j], &pseudo);
            for (i, s) in &here {
                y[*i][PER_BODY * j + k] = power(g, s, &w);
            }
        }
        axes.push(here);
    }
    for i in 0..n {
        let col = PER_BODY * n + PER_JOINT * i;
        y[i][col] = qdd[i];
        y[i][col + 1] = qd[i];
        [y[i][col + 2], y[i][col + 3]] = super::coulomb_weights(g, qd[i], smooth_coulomb);
    }
    y
}
