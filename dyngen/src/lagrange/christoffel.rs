//! The Christoffel symbols of the first kind, from the derivatives of D, and the Coriolis
//! terms built on them.

use super::{Matrix, Tensor};
use crate::sym::{Graph, Id, Mode};

/// `c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2`, indexed `[k][i][j]`, with the
/// dependency rule: `dd_ab/dq_c = 0` for `c <= min(a, b)`, never formed. Built keeping each
/// derivative and sum as one operand, which measured 20-40 % fewer multiplications than the
/// canonical form in the symbols and C.
pub fn christoffel(g: &mut Graph, d: &Matrix) -> Tensor {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = d.len();
        let zero = g.zero();
        let dd = |g: &mut Graph, a: usize, b: usize, c: usize| -> Id {
            if c <= a.min(b) { g.zero() } else { g.diff(d[a][b], c as u8) }
        };
        let mut c = vec![vec![vec![zero; n]; n]; n];
        for k in 0..n {
            for i in 0..n {
                for j in i..n {
                    let t1 = dd(g, k, j, i);
                    let t2 = dd(g, k, i, j);
                    let t3 = dd(g, i, j, k);
                    let v = g.linear([(t1, 0.5), (t2, 0.5), (t3, -0.5)], 0.0);
                    c[k][i][j] = v;
                    c[k][j][i] = v;
                }
            }
        }
        c
    })
}

/// C(q, qd) with `C_kj = sum_i c_kij qd_i`, so that `Ddot - 2C` is skew-symmetric.
pub fn coriolis_matrix(g: &mut Graph, c: &Tensor, qd: &[Id]) -> Matrix {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = qd.len();
        let mut m = vec![vec![g.zero(); n]; n];
        for k in 0..n {
            for j in 0..n {
                let terms: Vec<Id> = (0..n).map(|i| g.mul(c[k][i][j], qd[i])).collect();
                m[k][j] = g.sum(terms);
            }
        }
        m
    })
}

/// `(C qd)_k = sum_ij c_kij qd_i qd_j`, pairing (i, j) with (j, i).
pub fn coriolis(g: &mut Graph, c: &Tensor, qd: &[Id]) -> Vec<Id> {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = qd.len();
        (0..n)
            .map(|k| {
                let mut terms = Vec::new();
                for i in 0..n {
                    for j in i..n {
                        let w = if i == j { 1.0 } else { 2.0 };
                        let t = g.product([c[k][i][j], qd[i], qd[j]]);
                        terms.push((t, w));
                    }
                }
                g.linear(terms, 0.0)
            })
            .collect()
    })
}
