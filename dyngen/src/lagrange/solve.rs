//! The forward dynamics, `qdd = D^-1 (tau - h)`, and `D^-1`, through an unrolled LDL^T of D.

use super::Matrix;
use crate::sym::{Graph, Id, Mode};

/// `a = L D L^T` of a symmetric positive-definite `a`, unrolled:
/// `e_ij = a_ij - sum_{k<j} l_ik e_jk` (= l_ij d_j), `l_ij = e_ij / d_j`, `d_j = e_jj`.
/// Nothing is distributed: the factors stay products of the entries of `a`. Built twice on
/// the same `a`, it is the same nodes (the graph is hash-consed), so the forward dynamics,
/// `D^-1` and the derivatives share one factorisation.
struct Ldlt {
    /// The unit lower triangle's entries below the diagonal.
    l: Matrix,
    /// `1 / d_j`.
    inv_d: Vec<Id>,
}

impl Ldlt {
    fn of(g: &mut Graph, a: &Matrix) -> Ldlt {
        g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
            let n = a.len();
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
            Ldlt { l, inv_d }
        })
    }

    /// `x` with `a x = b`: `L z = b`, then `x = L^-T D^-1 z`. Only `x[from..]` is computed
    /// (the others are left 0): back substitution needs no more for those.
    fn solve(&self, g: &mut Graph, b: &[Id], from: usize) -> Vec<Id> {
        g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
            let (n, l) = (b.len(), &self.l);
            let zero = g.zero();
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
            for i in (from..n).rev() {
                let w = g.mul(z[i], self.inv_d[i]);
                let mut terms = vec![(w, 1.0)];
                for k in i + 1..n {
                    let t = g.mul(l[k][i], x[k]);
                    terms.push((t, -1.0));
                }
                x[i] = g.linear(terms, 0.0);
            }
            x
        })
    }
}

/// Solves `a x = b` symbolically for a symmetric positive-definite `a` by LDL^T.
pub fn ldlt_solve(g: &mut Graph, a: &Matrix, b: &[Id]) -> Vec<Id> {
    Ldlt::of(g, a).solve(g, b, 0)
}

/// `a^-1` of a symmetric positive-definite `a`, by LDL^T: column `c` solves `a x = e_c`, of
/// which only the entries at and below `c` are computed (the zeros of `e_c` make `z` sparse
/// by themselves); the upper triangle mirrors the lower, so the result is exactly symmetric.
pub fn inverse(g: &mut Graph, a: &Matrix) -> Matrix {
    let n = a.len();
    let f = Ldlt::of(g, a);
    let (zero, one) = (g.zero(), g.one());
    let mut inv = vec![vec![zero; n]; n];
    for c in 0..n {
        let e: Vec<Id> = (0..n).map(|i| if i == c { one } else { zero }).collect();
        let x = f.solve(g, &e, c);
        for i in c..n {
            inv[i][c] = x[i];
            inv[c][i] = x[i];
        }
    }
    inv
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
