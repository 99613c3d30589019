//! The generalized momentum `p = D(q) qd` by recursion, and the Coriolis matrix from it in
//! O(N^2):
//!
//! ```text
//! C_kj = sum_i c_kij qd_i = (Ddot_kj + dp_k/dq_j - dp_j/dq_k) / 2,
//! ```
//!
//! since `sum_i qd_i dd_ki/dq_j = d(D qd)_k/dq_j`. This is the Christoffel matrix itself, so
//! `Ddot - 2C = P^T - P` is skew with `P = dp/dq`. `Ddot` is the rate of D's entries along qd,
//! `P` the derivatives of the N momenta: O(N^2) operations where summing the symbols is O(N^3).

use super::kinematics::{SMat, SSym};
use super::spatial::{self, Force, Motion, add_forces, along, force_to_parent, motion_to_child};
use super::types::Matrix;
use crate::robot::JointKind;
use crate::robot::Topology;
use crate::sym::{Graph, Id, Mode};

/// The velocity of each body at the origin of its frame `F_k`, in `F_k`, carried out from the
/// fixed base as in the Newton-Euler pass.
pub(super) fn velocities(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    qd: &[Id],
) -> Vec<Motion> {
    let zero = g.zero();
    let at_rest = Motion { w: [zero; 3], v: [zero; 3] };
    velocities_from(g, kinds, topology, steps, at_rest, qd)
}

/// [`velocities`] with the base moving with the twist `base` (a floating base's), in its frame.
pub(super) fn velocities_from(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    base: Motion,
    qd: &[Id],
) -> Vec<Motion> {
    let mut out: Vec<Motion> = Vec::with_capacity(kinds.len());
    for k in 0..kinds.len() {
        let from = topology.parent(k).map_or(base, |p| out[p]);
        let mut m = motion_to_child(g, &steps[k], &from);
        match kinds[k] {
            JointKind::Revolute => m.w[2] = g.add(m.w[2], qd[k]),
            JointKind::Prismatic => m.v[2] = g.add(m.v[2], qd[k]),
        }
        out.push(m);
    }
    out
}

/// `p = D(q) qd`: each body's momentum, summed from the leaves into composite momenta, and
/// each composite's component along its joint, plus the rotor's `N^2 J_m qd`.
pub fn momentum(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    rotor: &[Id],
    qd: &[Id],
) -> Vec<Id> {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = kinds.len();
        let vel = velocities(g, kinds, topology, steps, qd);
        let composite = composite_momenta(g, topology, steps, pseudo, &vel);
        let mut p = vec![g.zero(); n];
        for k in (0..n).rev() {
            let component = along(kinds[k], &composite[k]);
            let spin = g.mul(qd[k], rotor[k]);
            p[k] = g.add(component, spin);
        }
        p
    })
}

/// Each subtree's momentum `h^C_k` in `F_k`: the bodies' momenta (with velocities `vel`)
/// summed from the leaves.
pub(super) fn composite_momenta(
    g: &mut Graph,
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    vel: &[Motion],
) -> Vec<Force> {
    let mut out: Vec<Force> = Vec::with_capacity(pseudo.len());
    for k in (0..pseudo.len()).rev() {
        let mut total = spatial::momentum(g, &pseudo[k], &vel[k]);
        for &c in topology.children(k) {
            // Children come after their parent: out holds them, last first.
            let child = out[pseudo.len() - 1 - c];
            let moved = force_to_parent(g, &steps[c], &child);
            total = add_forces(g, &total, &moved);
        }
        out.push(total);
    }
    out.reverse();
    out
}

/// `C = (Ddot + P - P^T) / 2` with `P_kj = dp_k/dq_j`, for the D and p of one model.
pub fn coriolis_matrix(g: &mut Graph, d: &Matrix, p: &[Id]) -> Matrix {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = p.len();
        let dp: Vec<Vec<Id>> = (0..n).map(|k| (0..n).map(|j| g.diff(p[k], j as u8)).collect()).collect();
        let mut c = vec![vec![g.zero(); n]; n];
        for k in 0..n {
            for j in 0..n {
                let rate = g.rate(d[k][j]);
                c[k][j] = g.linear([(rate, 0.5), (dp[k][j], 0.5), (dp[j][k], -0.5)], 0.0);
            }
        }
        c
    })
}
