//! Symbolic spatial algebra: the one vocabulary every stage is written in (Featherstone's, as
//! spatial_v2, RBDL and Pinocchio have it).
//!
//! Vectors are written in a joint frame `F_k`, about its origin:
//! - a [`Motion`] `(w, v)`: angular velocity, and the velocity of the point at the origin;
//! - a [`Force`] `(f, n)`: force, and moment about the origin (a momentum is a force too).
//!
//! A `step = C_k M_k(q_k)` maps `F_k` coordinates to its parent's `F_λ(k)`, with rotation R
//! and the origin of `F_k` at p. Across it:
//! - a motion moves to the child as `w' = R^T w`, `v' = R^T (v + w x p)` ([`motion_to_child`]);
//! - a force moves to the parent as `f' = R f`, `n' = R n + p x f'` ([`force_to_parent`]).
//!
//! Rigid-body inertias are pseudo-inertias `J = [[Sigma, h], [h^T, m]]` about the origin, with
//! `I = tr(Sigma) 1 - Sigma` the rotational inertia and `h = m c` the first moment.

use super::kinematics::{SMat, SSym, V3, add, cross, mat_times, rotate};
use crate::robot::JointKind;
use crate::sym::{Graph, Id};

/// A motion vector: angular velocity and the velocity of the frame's origin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Motion {
    /// Angular part.
    pub w: V3,
    /// Linear part, at the origin.
    pub v: V3,
}

/// A force vector: force and its moment about the frame's origin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Force {
    /// Linear part.
    pub f: V3,
    /// Moment about the origin.
    pub n: V3,
}

/// The origin of `F_k` in its parent's frame: the translation of `step`.
pub fn origin(step: &SMat) -> V3 {
    [step[0][3], step[1][3], step[2][3]]
}

/// A motion of the parent's frame written in the child's, across `step`:
/// `w' = R^T w`, `v' = R^T (v + w x p)`.
pub fn motion_to_child(g: &mut Graph, step: &SMat, m: &Motion) -> Motion {
    let wp = cross(g, &m.w, &origin(step));
    let at = add(g, &m.v, &wp);
    let v = rotate(g, step, &at, true);
    let w = rotate(g, step, &m.w, true);
    Motion { w, v }
}

/// A force of the child's frame written in the parent's, across `step`: `f' = R f`,
/// `n' = R n + p x f'`.
pub fn force_to_parent(g: &mut Graph, step: &SMat, x: &Force) -> Force {
    let (rf, rn, prf) = parent_parts(g, step, x);
    Force { f: rf, n: add(g, &rn, &prf) }
}

/// `own + X^T child`: a child's force carried to the parent's frame and added to the parent's
/// own, as the backward pass of Newton-Euler sums them (`(n + R n_c) + p x R f_c`).
pub fn add_from_child(g: &mut Graph, own: &Force, step: &SMat, child: &Force) -> Force {
    let (rf, rn, prf) = parent_parts(g, step, child);
    let f = add(g, &own.f, &rf);
    let n = add(g, &own.n, &rn);
    Force { f, n: add(g, &n, &prf) }
}

/// `R f`, `R n` and `p x R f` of a force carried to the parent's frame.
fn parent_parts(g: &mut Graph, step: &SMat, x: &Force) -> (V3, V3, V3) {
    let rf = rotate(g, step, &x.f, false);
    let rn = rotate(g, step, &x.n, false);
    let prf = cross(g, &origin(step), &rf);
    (rf, rn, prf)
}

/// The sum of two forces.
pub fn add_forces(g: &mut Graph, a: &Force, b: &Force) -> Force {
    Force { f: add(g, &a.f, &b.f), n: add(g, &a.n, &b.n) }
}

/// `a x b` for motion vectors: `(wa x wb, wa x vb + va x wb)`.
pub fn cross_motion(g: &mut Graph, a: &Motion, b: &Motion) -> Motion {
    let w = cross(g, &a.w, &b.w);
    let (x, y) = (cross(g, &a.w, &b.v), cross(g, &a.v, &b.w));
    Motion { w, v: add(g, &x, &y) }
}

/// `m x* f` of a motion and a force: `(w x f, w x n + v x f)`.
pub fn cross_force(g: &mut Graph, m: &Motion, x: &Force) -> Force {
    let f = cross(g, &m.w, &x.f);
    let (a, b) = (cross(g, &m.w, &x.n), cross(g, &m.v, &x.f));
    Force { f, n: add(g, &a, &b) }
}

/// `m . f`: the power of a force along a motion.
pub fn power(g: &mut Graph, m: &Motion, x: &Force) -> Id {
    let terms: Vec<Id> = (0..3).flat_map(|a| [(m.w[a], x.n[a]), (m.v[a], x.f[a])]).map(|(p, q)| g.mul(p, q)).collect();
    g.sum(terms)
}

/// A floating base's six unit twists in its own frame, linear first (`v = e_r`, then
/// `w = e_{r-3}`), as its velocities are ordered.
pub fn base_axes(g: &Graph) -> [Motion; 6] {
    let (zero, one) = (g.zero(), g.one());
    std::array::from_fn(|r| {
        let mut e = Motion { w: [zero; 3], v: [zero; 3] };
        if r < 3 {
            e.v[r] = one;
        } else {
            e.w[r - 3] = one;
        }
        e
    })
}

/// Joint k's motion axis in its own frame: a unit rotation or translation along z.
pub fn axis(g: &Graph, kind: JointKind) -> Motion {
    let (z, o) = (g.zero(), g.one());
    match kind {
        JointKind::Revolute => Motion { w: [z, z, o], v: [z; 3] },
        JointKind::Prismatic => Motion { w: [z; 3], v: [z, z, o] },
    }
}

/// `s^T f` for a joint's unit axis `s` in its frame: the moment about z, or the force along it.
pub fn along(kind: JointKind, x: &Force) -> Id {
    match kind {
        JointKind::Revolute => x.n[2],
        JointKind::Prismatic => x.f[2],
    }
}

/// `I s`: the momentum of a pseudo-inertia moving with unit speed along a joint's axis. For a
/// rotation about z, `f = z x h` and `n = I z`; for a translation, `f = m z` and `n = h x z`.
pub fn unit_momentum(g: &mut Graph, kind: JointKind, j: &SSym) -> Force {
    let j = &j.0;
    let zero = g.zero();
    match kind {
        JointKind::Revolute => {
            let f = [g.neg(j[1][3]), j[0][3], zero];
            let n = [g.neg(j[0][2]), g.neg(j[1][2]), g.add(j[0][0], j[1][1])];
            Force { f, n }
        }
        JointKind::Prismatic => Force { f: [zero, zero, j[3][3]], n: [j[1][3], g.neg(j[0][3]), zero] },
    }
}

/// `I m`: the momentum of a pseudo-inertia moving with `m`, `f = m v + w x h`,
/// `n = I w + h x v`.
pub fn momentum(g: &mut Graph, j: &SSym, m: &Motion) -> Force {
    let j = &j.0;
    let (mass, h): (Id, V3) = (j[3][3], [j[0][3], j[1][3], j[2][3]]);
    let sigma: [V3; 3] = std::array::from_fn(|a| std::array::from_fn(|b| j[a][b]));
    let mv: V3 = std::array::from_fn(|a| g.mul(mass, m.v[a]));
    let wh = cross(g, &m.w, &h);
    let f = add(g, &mv, &wh);
    let trace = g.sum([j[0][0], j[1][1], j[2][2]]);
    let sw = mat_times(g, &sigma, &m.w);
    let iw: V3 = std::array::from_fn(|a| {
        let tw = g.mul(trace, m.w[a]);
        g.sub(tw, sw[a])
    });
    let hv = cross(g, &h, &m.v);
    Force { f, n: add(g, &iw, &hv) }
}

/// The rotational inertia about the origin, `I = tr(Sigma) 1 - Sigma`, from a pseudo-inertia.
pub fn rotational_inertia(g: &mut Graph, j: &SSym) -> [V3; 3] {
    let j = &j.0;
    std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            if r != c { g.neg(j[r][c]) } else { g.add(j[(r + 1) % 3][(r + 1) % 3], j[(r + 2) % 3][(r + 2) % 3]) }
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A step's two maps are each other's duals: the power of a motion and a force is the same
    /// seen from either frame, `(X m) . f = m . (X^* f)`, and a motion carried to the child and a
    /// force carried back keep their parts as the formulas say, for a step that turns about an
    /// unaligned axis and moves its origin.
    #[test]
    fn motions_and_forces_cross_a_step_keeping_their_power() {
        let mut g = Graph::new(Vec::new());
        let (c, s) = (0.6f64.cos(), 0.6f64.sin());
        let u = [0.48, 0.6, 0.64];
        let skew = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
        let mut step = [[0.0; 4]; 4];
        for r in 0..3 {
            for col in 0..3 {
                step[r][col] = c * f64::from(u8::from(r == col)) + s * skew[r][col] + (1.0 - c) * u[r] * u[col];
            }
        }
        (step[0][3], step[1][3], step[2][3], step[3][3]) = (0.3, -0.1, 0.25, 1.0);
        let step = super::super::kinematics::constant(&mut g, &step);
        let numbers = |g: &mut Graph, v: [f64; 3]| v.map(|x| g.constant(x));
        let m = Motion { w: numbers(&mut g, [0.4, -0.7, 1.1]), v: numbers(&mut g, [-0.2, 0.9, 0.5]) };
        let f = Force { f: numbers(&mut g, [1.5, 0.3, -0.8]), n: numbers(&mut g, [-0.6, 0.2, 0.7]) };
        let child = motion_to_child(&mut g, &step, &m);
        let parent = force_to_parent(&mut g, &step, &f);
        let (in_child, in_parent) = (power(&mut g, &child, &f), power(&mut g, &m, &parent));
        let (a, b) = (g.as_const(in_child).unwrap(), g.as_const(in_parent).unwrap());
        assert!((a - b).abs() < 1e-14 && a.abs() > 0.1, "{a} vs {b}");
        // The linear part carried to the child is R^T (v + w x p).
        let value = |id: Id| g.as_const(id).unwrap();
        let (w, v, p) = ([0.4, -0.7, 1.1], [-0.2, 0.9, 0.5], [0.3, -0.1, 0.25]);
        let at = [v[0] + w[1] * p[2] - w[2] * p[1], v[1] + w[2] * p[0] - w[0] * p[2], v[2] + w[0] * p[1] - w[1] * p[0]];
        let rotation = |r: usize, col: usize| value(step[r][col]);
        for k in 0..3 {
            let want: f64 = (0..3).map(|r| rotation(r, k) * at[r]).sum();
            assert!((value(child.v[k]) - want).abs() < 1e-14);
        }
    }
}
