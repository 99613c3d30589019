//! The Christoffel symbols from spatial quantities, without differentiating D.
//!
//! With `s_i` joint i's motion axis, `Ic_k` the composite inertia of bodies k..N and `x` the
//! spatial cross product of motion vectors, every derivative of `d_ab = s_a^T Ic_b s_b`
//! (`a <= b`) is one or two pairings of a motion vector with a momentum:
//!
//! ```text
//! dd_ab/dq_c = 0                                               c <= a
//!            = (s_a x s_c)^T (Ic_b s_b)                        a < c <= b
//!            = (s_a x s_c)^T (Ic_c s_b) + (Ic_c s_a)^T (s_b x s_c)   c > b
//! ```
//!
//! (from `ds_a/dq_c = s_c x s_a` for `c < a` and `dIc/dq_c = s_c x* Ic - Ic s_c x`). Each is
//! evaluated in the frame `F_c`, where `s_c` is a unit axis: `Ic_b s_b` there is the momentum
//! the composite-rigid-body recursion carries, `s_a` comes out from `F_a` joint by joint, and
//! `Ic_c s_b` is one product per pair. So the symbols cost O(N^3) pairings of six terms over
//! O(N^2) carried vectors, where differentiating D's entries costs as much as the entries
//! themselves once per symbol.

use super::Tensor;
use super::frames::Frames;
use super::kinematics::{SMat, SSym, V3, add, cross, mat_times, rotate};
use super::mass::{carry, composites, unit_momentum};
use crate::robot::JointKind;
use crate::sym::{Graph, Id, Mode};

/// A motion vector: angular velocity and the velocity of the frame's origin.
type Motion = (V3, V3);
/// A momentum (or force): its linear part and its moment about the frame's origin.
type Momentum = (V3, V3);

/// Joint k's unit axis in its own frame.
fn unit_axis(g: &Graph, kind: JointKind) -> Motion {
    let (z, o) = (g.zero(), g.one());
    match kind {
        JointKind::Revolute => ([z, z, o], [z; 3]),
        JointKind::Prismatic => ([z; 3], [z, z, o]),
    }
}

/// A motion vector of `F_{k-1}` written in `F_k`, across `step = steps[k]`:
/// `w' = R^T w`, `v' = R^T (v + w x p)`.
fn motion_into(g: &mut Graph, step: &SMat, (w, v): &Motion) -> Motion {
    let p: V3 = [step[0][3], step[1][3], step[2][3]];
    let wp = cross(g, w, &p);
    let at = add(g, v, &wp);
    (rotate(g, step, w, true), rotate(g, step, &at, true))
}

/// `a x b` for motion vectors: `(wa x wb, wa x vb + va x wb)`.
fn motion_cross(g: &mut Graph, (wa, va): &Motion, (wb, vb): &Motion) -> Motion {
    let w = cross(g, wa, wb);
    let (x, y) = (cross(g, wa, vb), cross(g, va, wb));
    (w, add(g, &x, &y))
}

/// The momentum of a pseudo-inertia moving with `(w, v)`: `f = m v + w x h`,
/// `n = I w + h x v` with `I = tr(Sigma) 1 - Sigma`.
pub(super) fn momentum(g: &mut Graph, j: &SSym, (w, v): &Motion) -> Momentum {
    let j = &j.0;
    let (mass, h): (Id, V3) = (j[3][3], [j[0][3], j[1][3], j[2][3]]);
    let sigma: [V3; 3] = std::array::from_fn(|a| std::array::from_fn(|b| j[a][b]));
    let mv: V3 = std::array::from_fn(|a| g.mul(mass, v[a]));
    let wh = cross(g, w, &h);
    let f = add(g, &mv, &wh);
    let trace = g.sum([j[0][0], j[1][1], j[2][2]]);
    let sw = mat_times(g, &sigma, w);
    let iw: V3 = std::array::from_fn(|a| {
        let tw = g.mul(trace, w[a]);
        g.sub(tw, sw[a])
    });
    let hv = cross(g, &h, v);
    (f, add(g, &iw, &hv))
}

/// `m^T f`: the power of a momentum along a motion.
fn pair(g: &mut Graph, (w, v): &Motion, (f, n): &Momentum) -> Id {
    let terms: Vec<Id> = (0..3).flat_map(|a| [(w[a], n[a]), (v[a], f[a])]).map(|(x, y)| g.mul(x, y)).collect();
    g.sum(terms)
}

/// The Christoffel symbols `c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2`, indexed
/// `[k][i][j]`, from the spatial form of the derivatives (see the module documentation).
pub fn christoffel(g: &mut Graph, kinds: &[JointKind], frames: &Frames, pseudo: &[SSym]) -> Tensor {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = kinds.len();
        let composite = composites(g, &frames.steps, pseudo);
        // axis[a][c] = s_a in F_c, for a <= c.
        let mut axis: Vec<Vec<Motion>> = Vec::with_capacity(n);
        for a in 0..n {
            let mut row = vec![unit_axis(g, kinds[a])];
            for c in a + 1..n {
                let next = motion_into(g, &frames.steps[c], &row[c - a - 1]);
                row.push(next);
            }
            axis.push(row);
        }
        let s = |a: usize, c: usize| axis[a][c - a];
        // carried[b][c] = Ic_b s_b in F_c, for c <= b: the composite-rigid-body momenta.
        let mut carried: Vec<Vec<Momentum>> = Vec::with_capacity(n);
        for b in 0..n {
            let mut col = vec![unit_momentum(g, kinds[b], &composite[b])];
            for c in (0..b).rev() {
                let next = carry(g, &frames.steps[c + 1], &col[b - c - 1]);
                col.push(next);
            }
            carried.push(col);
        }
        let f = |b: usize, c: usize| carried[b][b - c];
        let mut crossed: Vec<Vec<Option<Motion>>> = vec![vec![None; n]; n];
        let mut pushed: Vec<Vec<Option<Momentum>>> = vec![vec![None; n]; n];
        let mut dd_memo: Vec<Vec<Vec<Option<Id>>>> = vec![vec![vec![None; n]; n]; n];
        // dd_ab/dq_c for any order of a and b.
        let mut dd = |g: &mut Graph, a: usize, b: usize, c: usize| -> Id {
            let (a, b) = (a.min(b), a.max(b));
            if c <= a {
                return g.zero();
            }
            if let Some(v) = dd_memo[a][b][c] {
                return v;
            }
            let mut x = |g: &mut Graph, i: usize| -> Motion {
                *crossed[i][c].get_or_insert_with(|| {
                    let axis_c = unit_axis(g, kinds[c]);
                    motion_cross(g, &s(i, c), &axis_c)
                })
            };
            let v = if c <= b {
                let xa = x(g, a);
                pair(g, &xa, &f(b, c))
            } else {
                let (xa, xb) = (x(g, a), x(g, b));
                let mut push = |g: &mut Graph, i: usize| -> Momentum {
                    *pushed[c][i].get_or_insert_with(|| momentum(g, &composite[c], &s(i, c)))
                };
                let (pa, pb) = (push(g, a), push(g, b));
                let (u, w) = (pair(g, &xa, &pb), pair(g, &xb, &pa));
                g.add(u, w)
            };
            dd_memo[a][b][c] = Some(v);
            v
        };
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
    })
}
