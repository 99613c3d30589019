//! The forward dynamics: `qdd = D^-1 (tau - h)` through an unrolled LDL^T of D.

use super::Matrix;
use crate::sym::{Graph, Id, Mode};

/// Solves `a x = b` symbolically for a symmetric positive-definite `a` by LDL^T:
/// `e_ij = a_ij - sum_{k<j} l_ik e_jk` (= l_ij d_j), `l_ij = e_ij / d_j`, `d_j = a_jj - sum l_jk e_jk`.
/// Nothing is distributed: the factors stay products of the entries of `a`.
pub fn ldlt_solve(g: &mut Graph, a: &Matrix, b: &[Id]) -> Vec<Id> {
    g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
        let n = b.len();
        let zero = g.zero();
        let mut l = vec![vec![zero; n]; n];
        let mut e = vec![vec![zero; n]; n];
        let mut inv_d = vec![zero; n];
        for j in 0..n {
            for i in j..n {
                let mut terms = vec![(a[i][j], 1.0)];
                for k in 0..j {
                    let t = g.mul(l[i][k], e[j][k]);
                    terms.push((t, -1.0));
                }
                e[i][j] = g.linear(terms, 0.0);
            }
            inv_d[j] = g.inv(e[j][j]);
            for i in j + 1..n {
                l[i][j] = g.mul(e[i][j], inv_d[j]);
            }
        }
        // L z = b, then x = L^-T D^-1 z.
        let mut z = vec![zero; n];
        for i in 0..n {
            let mut terms = vec![(b[i], 1.0)];
            for k in 0..i {
                let t = g.mul(l[i][k], z[k]);
                terms.push((t, -1.0));
            }
            z[i] = g.linear(terms, 0.0);
        }
        let mut x = vec![zero; n];
        for i in (0..n).rev() {
            let mut terms = vec![];
            let w = g.mul(z[i], inv_d[i]);
            terms.push((w, 1.0));
            for k in i + 1..n {
                let t = g.mul(l[k][i], x[k]);
                terms.push((t, -1.0));
            }
            x[i] = g.linear(terms, 0.0);
        }
        x
    })
}

/// `tau - h` for torque inputs `tau_j`.
pub fn forward_dynamics(g: &mut Graph, d: &Matrix, h: &[Id]) -> Vec<Id> {
    let rhs: Vec<Id> = g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
        (0..h.len())
            .map(|i| {
                let tau = g.var(crate::sym::Var::Tau(i as u8));
                g.sub(tau, h[i])
            })
            .collect()
    });
    ldlt_solve(g, d, &rhs)
}
