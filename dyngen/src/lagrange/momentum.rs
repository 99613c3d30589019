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

use super::Matrix;
use super::kinematics::{SMat, SSym, V3, add, cross, rotate};
use super::mass::{along, carry};
use super::spatial;
use crate::robot::JointKind;
use crate::sym::{Graph, Id, Mode};

/// The velocity `(w, v)` of each body at the origin of its frame `F_k`, in `F_k`, carried out
/// from the fixed base as in the Newton-Euler pass.
pub(super) fn velocities(g: &mut Graph, kinds: &[JointKind], steps: &[SMat], qd: &[Id]) -> Vec<(V3, V3)> {
    let zero = g.zero();
    let (mut w, mut v): (V3, V3) = ([zero; 3], [zero; 3]);
    let mut out = Vec::with_capacity(kinds.len());
    for k in 0..kinds.len() {
        let t = &steps[k];
        let p: V3 = [t[0][3], t[1][3], t[2][3]];
        let wp = cross(g, &w, &p);
        let at = add(g, &v, &wp);
        v = rotate(g, t, &at, true);
        w = rotate(g, t, &w, true);
        match kinds[k] {
            JointKind::Revolute => w[2] = g.add(w[2], qd[k]),
            JointKind::Prismatic => v[2] = g.add(v[2], qd[k]),
        }
        out.push((w, v));
    }
    out
}

/// `p = D(q) qd`: each body's momentum, summed from the tip into composite momenta, and each
/// composite's component along its joint, plus the rotor's `N^2 J_m qd`.
pub fn momentum(
    g: &mut Graph,
    kinds: &[JointKind],
    steps: &[SMat],
    pseudo: &[SSym],
    rotor: &[Id],
    qd: &[Id],
) -> Vec<Id> {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = kinds.len();
        let vel = velocities(g, kinds, steps, qd);
        let mut p = vec![g.zero(); n];
        let mut composite: Option<(V3, V3)> = None;
        for k in (0..n).rev() {
            let own = spatial::momentum(g, &pseudo[k], &vel[k]);
            let total = match composite {
                Some(outer) => {
                    let moved = carry(g, &steps[k + 1], &outer);
                    (add(g, &own.0, &moved.0), add(g, &own.1, &moved.1))
                }
                None => own,
            };
            let component = along(kinds[k], &total);
            let spin = g.mul(qd[k], rotor[k]);
            p[k] = g.add(component, spin);
            composite = Some(total);
        }
        p
    })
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
