//! D(q) in the lecture's trace form, through composite pseudo-inertias, and the kinetic energy
//! written on it.
//!
//! With `U_ji = Q_i Fr[i][j]` and `U_jk = Fr[i][k] Q_k Fr[k][j]` in `F_i`, the cyclic trace
//! regroups the sum over links into the composite pseudo-inertia of links k..N:
//!
//! ```text
//! d_ik = sum_{j>=k} Trace(U_jk J'_j U_ji^T) = Trace(Q_k Jc_k X_ik),
//! Jc_k = sum_{j>=k} Fr[k][j] J'_j Fr[k][j]^T,   X_ik = A^T Q_i^T A with A = Fr[i][k].
//! ```
//!
//! `Jc_k` depends on `q_{k+1}..q_N` and `X_ik` on `q_{i+1}..q_k`: the dependency rule
//! `d_ik = f(q_{min(i,k)+1} .. q_N)` holds by construction.

use super::Matrix;
use super::frames::Frames;
use super::kinematics::{self, SSym};
use crate::robot::JointKind;
use crate::sym::{Graph, Id, Mode};

/// How far products of sums are distributed while D is built: far enough for
/// `sin^2 + cos^2` to meet inside its entries (the derivatives built on D stay factored).
const D_EXPAND_LIMIT: usize = 2;

/// D(q) with the rotors' reflected inertia `rotor[i]` on the diagonal, full and symmetric
/// (`[i][k]` and `[k][i]` share one id). Canonical: its entries are printed, and the
/// dependency rule is read off them.
pub fn mass_matrix(
    g: &mut Graph,
    kinds: &[JointKind],
    frames: &Frames,
    pseudo: &[[[f64; 4]; 4]],
    rotor: &[f64],
) -> Matrix {
    g.in_mode(Mode::CANONICAL.expanding(D_EXPAND_LIMIT), |g| {
        let n = kinds.len();
        let zero = g.zero();
        let mut composite: Vec<SSym> = vec![SSym::zero(g); n];
        for k in (0..n).rev() {
            let own = SSym::constant(g, &pseudo[k]);
            composite[k] = if k + 1 < n {
                let moved = kinematics::congruence(g, frames.fr(k, k + 1), &composite[k + 1]);
                own.add(g, &moved)
            } else {
                own
            };
        }
        let mut d = vec![vec![zero; n]; n];
        for k in 0..n {
            for i in 0..=k {
                let x = kinematics::q_in_frame(g, kinds[i], frames.fr(i, k));
                let mut entry = kinematics::trace_q_jx(g, kinds[k], &composite[k], &x);
                if i == k {
                    entry = g.linear([(entry, 1.0)], rotor[i]);
                }
                d[i][k] = entry;
                d[k][i] = entry;
            }
        }
        d
    })
}

/// `K = qd^T D qd / 2`.
pub fn kinetic_energy(g: &mut Graph, d: &Matrix, qd: &[Id]) -> Id {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = qd.len();
        let mut terms = Vec::new();
        for i in 0..n {
            for k in i..n {
                let t = g.product([d[i][k], qd[i], qd[k]]);
                terms.push((t, if i == k { 0.5 } else { 1.0 }));
            }
        }
        g.linear(terms, 0.0)
    })
}
