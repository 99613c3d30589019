//! The forward dynamics, `qdd = D^-1 (tau - h)`, and `D^-1`, through an unrolled factorisation
//! of D: LDL^T on a chain, and on a tree Featherstone's `L^T D L` (LTDL), which eliminates from
//! the leaves towards the root so that L keeps D's own pattern (`l_ki != 0` only for i
//! supporting k): no fill-in between branches.

use super::types::Matrix;
use crate::robot::Topology;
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

/// `a = L^T D L` of a symmetric positive-definite `a` whose pattern is a tree's (`a_ij = 0`
/// unless one of i, j supports the other), unrolled from the leaves (Featherstone, RBDA 6.5):
/// for each k from the last, `l_ki = h_ki / h_kk` for each i supporting k, and
/// `h_ij -= l_ki h_kj` for each j supporting i. Only the entries on a path to the base are
/// ever touched.
struct Ltdl<'t> {
    topology: &'t Topology,
    /// `l[k][i]` for i a strict ancestor of k.
    l: Matrix,
    /// `1 / d_k`.
    inv_d: Vec<Id>,
}

impl<'t> Ltdl<'t> {
    fn of(g: &mut Graph, a: &Matrix, topology: &'t Topology) -> Ltdl<'t> {
        g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
            let n = a.len();
            let mut h = a.clone();
            let mut inv_d = vec![g.zero(); n];
            for k in (0..n).rev() {
                inv_d[k] = g.inv(h[k][k]);
                let support: Vec<usize> = topology.ancestors(k).collect();
                for &i in &support {
                    let l = g.mul(h[k][i], inv_d[k]);
                    for j in std::iter::once(i).chain(topology.ancestors(i)) {
                        let t = g.mul(l, h[k][j]);
                        h[i][j] = g.linear([(h[i][j], 1.0), (t, -1.0)], 0.0);
                    }
                    h[k][i] = l;
                }
            }
            Ltdl { topology, l: h, inv_d }
        })
    }

    /// `x` with `a x = b`: `L^T z = b` from the leaves, then `L x = D^-1 z` from the root.
    fn solve(&self, g: &mut Graph, b: &[Id]) -> Vec<Id> {
        g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
            let (n, t, l) = (b.len(), self.topology, &self.l);
            let mut z = vec![g.zero(); n];
            for i in (0..n).rev() {
                let mut terms = vec![(b[i], 1.0)];
                for &k in &t.subtree(i)[1..] {
                    let p = g.mul(l[k][i], z[k]);
                    terms.push((p, -1.0));
                }
                z[i] = g.linear(terms, 0.0);
            }
            let mut x = vec![g.zero(); n];
            for k in 0..n {
                let w = g.mul(z[k], self.inv_d[k]);
                let mut terms = vec![(w, 1.0)];
                for i in t.ancestors(k) {
                    let p = g.mul(l[k][i], x[i]);
                    terms.push((p, -1.0));
                }
                x[k] = g.linear(terms, 0.0);
            }
            x
        })
    }
}

/// Solves `a x = b` symbolically for a symmetric positive-definite `a` with the tree's
/// pattern: LDL^T on a chain, LTDL on a tree.
pub fn ldlt_solve(g: &mut Graph, topology: &Topology, a: &Matrix, b: &[Id]) -> Vec<Id> {
    if topology.is_chain() { Ldlt::of(g, a).solve(g, b, 0) } else { Ltdl::of(g, a, topology).solve(g, b) }
}

/// The LTDL factorisation of a symmetric positive-definite `a` with the tree's pattern,
/// `a = L^T D L` (Featherstone's, from the leaves), as one matrix: `[k][k]` is `1 / d_k`, `[k][i]`
/// is `l_ki` for `i` a strict ancestor of `k`, every other entry zero. What a solve at run time
/// reads (`emit::integrators`): multiplications by `1 / d_k`, no division.
pub fn ltdl_factor(g: &mut Graph, topology: &Topology, a: &Matrix) -> Matrix {
    let n = a.len();
    let f = Ltdl::of(g, a, topology);
    let zero = g.zero();
    (0..n)
        .map(|k| {
            let mut row = vec![zero; n];
            row[k] = f.inv_d[k];
            for i in topology.ancestors(k) {
                row[i] = f.l[k][i];
            }
            row
        })
        .collect()
}

/// `a^-1` of a symmetric positive-definite `a`: column `c` solves `a x = e_c` (on a chain
/// only the entries at and below `c` are computed: the zeros of `e_c` make `z` sparse by
/// themselves); the upper triangle mirrors the lower, so the result is exactly symmetric.
pub fn inverse(g: &mut Graph, topology: &Topology, a: &Matrix) -> Matrix {
    let n = a.len();
    if !topology.is_chain() {
        let f = Ltdl::of(g, a, topology);
        let (zero, one) = (g.zero(), g.one());
        let mut inv = vec![vec![zero; n]; n];
        for c in 0..n {
            let e: Vec<Id> = (0..n).map(|i| if i == c { one } else { zero }).collect();
            let x = f.solve(g, &e);
            for i in c..n {
                inv[i][c] = x[i];
                inv[c][i] = x[i];
            }
        }
        return inv;
    }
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

/// `qdd = D^-1 (tau - h)` for torque inputs `tau_j`.
pub fn forward_dynamics(g: &mut Graph, topology: &Topology, d: &Matrix, h: &[Id]) -> Vec<Id> {
    let rhs: Vec<Id> = g.in_mode(Mode::RECURSIVE.expanding(0), |g| {
        (0..h.len())
            .map(|i| {
                let tau = g.var(crate::sym::Var::Tau(i as u8));
                g.sub(tau, h[i])
            })
            .collect()
    });
    ldlt_solve(g, topology, d, &rhs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric positive-definite matrix with the pattern of the tree 0 - 1 - 2, 0 - 3 - 4.
    fn tree_matrix() -> (Topology, Vec<Vec<f64>>) {
        let t = Topology::new(vec![None, Some(0), Some(1), Some(0), Some(3)]);
        let mut a = vec![vec![0.0; 5]; 5];
        for i in 0..5 {
            for j in 0..5 {
                if t.related(i, j) {
                    a[i][j] = if i == j { 4.0 + i as f64 } else { 0.3 + 0.1 * (i + j) as f64 };
                }
            }
        }
        (t, a)
    }

    #[test]
    fn ltdl_solves_without_fill_in() {
        let (t, a) = tree_matrix();
        let mut g = Graph::new(vec![0.0; 5]);
        let sym: Matrix = a.iter().map(|r| r.iter().map(|&v| g.constant(v)).collect()).collect();
        let f = Ltdl::of(&mut g, &sym, &t);
        // L keeps the tree's pattern: nothing between the branches.
        for k in 0..5 {
            for i in 0..k {
                if !t.is_ancestor(i, k) {
                    assert_eq!(f.l[k][i], g.zero(), "fill-in at ({k}, {i})");
                }
            }
        }
        let b: Vec<f64> = vec![1.0, -2.0, 0.5, 3.0, -1.5];
        let rhs: Vec<Id> = b.iter().map(|&v| g.constant(v)).collect();
        let x: Vec<f64> = f.solve(&mut g, &rhs).iter().map(|&id| g.as_const(id).expect("constant")).collect();
        for i in 0..5 {
            let ax: f64 = (0..5).map(|j| a[i][j] * x[j]).sum();
            assert!((ax - b[i]).abs() < 1e-12, "row {i}: {ax} vs {}", b[i]);
        }
        // The inverse through it is exactly symmetric and inverts a.
        let inv = inverse(&mut g, &t, &sym);
        for i in 0..5 {
            for j in 0..5 {
                assert_eq!(inv[i][j], inv[j][i]);
                let e: f64 = (0..5).map(|k| g.as_const(inv[i][k]).unwrap() * a[k][j]).sum();
                assert!((e - f64::from(u8::from(i == j))).abs() < 1e-12);
            }
        }
    }
}
