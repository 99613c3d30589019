//! The Christoffel symbols of the first kind, from the derivatives of D or from spatial
//! quantities, and the Coriolis terms built on them.
//!
//! In the spatial form, with `s_i` joint i's motion axis, `Ic_k` the composite inertia of k's
//! subtree and `x` the spatial cross product of motion vectors, every derivative of
//! `d_ab = s_a^T Ic_b s_b` (a supporting b) is one or two pairings of a motion vector with a
//! momentum:
//!
//! ```text
//! dd_ab/dq_c = 0                                               c not strictly below a, or off b's path and subtree
//!            = (s_a x s_c)^T (Ic_b s_b)                        c on the path from a (excluded) to b
//!            = (s_a x s_c)^T (Ic_c s_b) + (Ic_c s_a)^T (s_b x s_c)   c strictly below b
//! ```
//!
//! (from `ds_a/dq_c = s_c x s_a` for c supporting a and `dIc/dq_c = s_c x* Ic - Ic s_c x`). Each
//! is evaluated in the frame `F_c`, where `s_c` is a unit axis: `Ic_b s_b` there is the momentum
//! the composite-rigid-body recursion carries, `s_a` comes out from `F_a` joint by joint, and
//! `Ic_c s_b` is one product per pair. So the symbols cost O(N^3) pairings of six terms over
//! O(N^2) carried vectors, where differentiating D's entries costs as much as the entries
//! themselves once per symbol. On a chain, "strictly below a" is `c > a` and "on the path to b"
//! is `c <= b`.

use super::frames::Frames;
use super::kinematics::SSym;
use super::mass::composites;
use super::spatial::{self, Force, Motion, cross_motion, force_to_parent, motion_to_child, power, unit_momentum};
use super::types::{Matrix, Tensor};
use crate::robot::JointKind;
use crate::robot::Topology;
use crate::sym::{Graph, Id, Mode};

/// `c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2`, indexed `[k][i][j]`, with the
/// dependency rule of `topology` ([`Topology::moves`]; `c <= min(a, b)` on a chain): the
/// derivatives it makes zero are never formed (without a topology, the graph finds them). Built keeping each derivative and sum as one operand, which measured
/// 20-40 % fewer multiplications than the canonical form in the symbols and C.
pub fn christoffel(g: &mut Graph, topology: Option<&Topology>, d: &Matrix) -> Tensor {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = d.len();
        let dd = |g: &mut Graph, a: usize, b: usize, c: usize| -> Id {
            if topology.is_none_or(|t| t.moves(a, b, c)) { g.diff(d[a][b], c as u8) } else { g.zero() }
        };
        symbols(g, n, dd)
    })
}

/// The Christoffel symbols from the spatial form of the derivatives (see the module
/// documentation), indexed `[k][i][j]`.
pub fn spatial(g: &mut Graph, kinds: &[JointKind], topology: &Topology, frames: &Frames, pseudo: &[SSym]) -> Tensor {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = kinds.len();
        let composite = composites(g, topology, &frames.steps, pseudo);
        // axis[a][c] = s_a in F_c, for c in a's subtree.
        let mut axis: Vec<Vec<Option<Motion>>> = vec![vec![None; n]; n];
        for a in 0..n {
            axis[a][a] = Some(spatial::axis(g, kinds[a]));
            for &c in &topology.subtree(a)[1..] {
                let up = axis[a][topology.parent(c).expect("below a")].expect("parents come first");
                axis[a][c] = Some(motion_to_child(g, &frames.steps[c], &up));
            }
        }
        let s = |a: usize, c: usize| axis[a][c].expect("c lies in a's subtree");
        // carried[b][c] = Ic_b s_b in F_c, for c supporting b: the composite-rigid-body momenta.
        let mut carried: Vec<Vec<Option<Force>>> = vec![vec![None; n]; n];
        for b in 0..n {
            let mut f = unit_momentum(g, kinds[b], &composite[b]);
            carried[b][b] = Some(f);
            let mut below = b;
            for c in topology.ancestors(b) {
                f = force_to_parent(g, &frames.steps[below], &f);
                carried[b][c] = Some(f);
                below = c;
            }
        }
        let f = |b: usize, c: usize| carried[b][c].expect("c supports b");
        let mut crossed: Vec<Vec<Option<Motion>>> = vec![vec![None; n]; n];
        let mut pushed: Vec<Vec<Option<Force>>> = vec![vec![None; n]; n];
        let mut dd_memo: Vec<Vec<Vec<Option<Id>>>> = vec![vec![vec![None; n]; n]; n];
        // dd_ab/dq_c for any order of a and b.
        let dd = |g: &mut Graph, a: usize, b: usize, c: usize| -> Id {
            let (a, b) = (a.min(b), a.max(b));
            if !topology.moves(a, b, c) {
                return g.zero();
            }
            if let Some(v) = dd_memo[a][b][c] {
                return v;
            }
            let mut x = |g: &mut Graph, i: usize| -> Motion {
                *crossed[i][c].get_or_insert_with(|| {
                    let axis_c = spatial::axis(g, kinds[c]);
                    cross_motion(g, &s(i, c), &axis_c)
                })
            };
            let v = if topology.is_ancestor(c, b) {
                let xa = x(g, a);
                power(g, &xa, &f(b, c))
            } else {
                let (xa, xb) = (x(g, a), x(g, b));
                let mut push = |g: &mut Graph, i: usize| -> Force {
                    *pushed[c][i].get_or_insert_with(|| spatial::momentum(g, &composite[c], &s(i, c)))
                };
                let (pa, pb) = (push(g, a), push(g, b));
                let (u, w) = (power(g, &xa, &pb), power(g, &xb, &pa));
                g.add(u, w)
            };
            dd_memo[a][b][c] = Some(v);
            v
        };
        symbols(g, n, dd)
    })
}

/// `c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2` for every k and i <= j (mirrored in
/// i, j), from `dd(a, b, c) = dd_ab/dq_c`: the assembly both forms share.
fn symbols(g: &mut Graph, n: usize, mut dd: impl FnMut(&mut Graph, usize, usize, usize) -> Id) -> Tensor {
    let zero = g.zero();
    let mut out = vec![vec![vec![zero; n]; n]; n];
    for k in 0..n {
        for i in 0..n {
            for j in i..n {
                let t1 = dd(g, k, j, i);
                let t2 = dd(g, k, i, j);
                let t3 = dd(g, i, j, k);
                let v = g.linear([(t1, 0.5), (t2, 0.5), (t3, -0.5)], 0.0);
                out[k][i][j] = v;
                out[k][j][i] = v;
            }
        }
    }
    out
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
