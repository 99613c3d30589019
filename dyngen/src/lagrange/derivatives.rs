//! Derivatives for optimal control: the partial derivatives of the inverse dynamics, and of the
//! forward dynamics through `dqdd/dx = -D^-1 dtau/dx` at `qdd = FD(q, qd, tau)` (on a fixed
//! base: a floating base's is solved at run time, `emit::integrators`).
//!
//! Both come from the memoised differentiation of tau's own graph ([`Graph::diff`],
//! [`Graph::diff_qd`]): each derivative reuses tau's subexpressions, and whatever does not
//! depend on a joint is an exact zero found by the graph, never assumed.

use super::types::Matrix;
use crate::sym::{Graph, Id, Mode, Var};

/// `(dtau/dq, dtau/dqd)`, `[i][j] = d tau_i / d x_j`, of the expressions `tau` (which read
/// q, qd and the accelerations as inputs).
pub fn jacobians(g: &mut Graph, tau: &[Id]) -> (Matrix, Matrix) {
    let n = tau.len();
    let dq = q_jacobian(g, tau, n);
    let dqd =
        g.in_mode(Mode::RECURSIVE, |g| tau.iter().map(|&t| (0..n).map(|j| g.diff_qd(t, j as u8)).collect()).collect());
    (dq, dqd)
}

/// d/dq, `[i][j] = d e_i / d q_j` over the first `n` coordinates, of the expressions `e` (the
/// velocities and accelerations in them held fixed).
pub fn q_jacobian(g: &mut Graph, e: &[Id], n: usize) -> Matrix {
    g.in_mode(Mode::RECURSIVE, |g| e.iter().map(|&t| (0..n).map(|j| g.diff(t, j as u8)).collect()).collect())
}

/// `(dqdd/dq, dqdd/dqd, dqdd/dtau)` from tau's derivatives `dq`, `dqd` (in the acceleration
/// inputs), the forward dynamics `qdd` and `D^-1`: the accelerations in tau's derivatives are
/// replaced by `qdd`, and both are multiplied by `-D^-1`; dqdd/dtau is `D^-1` itself.
pub fn forward(g: &mut Graph, qdd: &[Id], minv: &Matrix, dq: &Matrix, dqd: &Matrix) -> (Matrix, Matrix, Matrix) {
    let n = qdd.len();
    g.in_mode(Mode::RECURSIVE, |g| {
        let flat: Vec<Id> = dq.iter().chain(dqd).flatten().copied().collect();
        let at = g.substitute(&flat, |v| match v {
            Var::Qdd(k) => Some(qdd[k as usize]),
            _ => None,
        });
        let times_minus_minv = |g: &mut Graph, m: &[Id]| -> Matrix {
            (0..n)
                .map(|i| {
                    (0..n)
                        .map(|j| {
                            let terms: Vec<(Id, f64)> =
                                (0..n).map(|k| (g.mul(minv[i][k], m[k * n + j]), -1.0)).collect();
                            g.linear(terms, 0.0)
                        })
                        .collect()
                })
                .collect()
        };
        let a = times_minus_minv(g, &at[..n * n]);
        let b = times_minus_minv(g, &at[n * n..]);
        (a, b, minv.clone())
    })
}
