//! A symbolic recursive Newton-Euler pass over the same graph, used to emit the inverse
//! dynamics and the nonlinear terms: it takes far fewer operations than summing D qdd and the
//! Christoffel form, and tests check that both give the same numbers.
//!
//! Everything is written in the joint frames F_k, about their origins. With `R_k`, `p_k` the
//! rotation and origin of F_k seen from F_{k-1} and e_z the joint axis:
//!
//! ```text
//! w_k  = R_k^T w_{k-1} + e_z qd_k                                    (revolute)
//! dw_k = R_k^T dw_{k-1} + e_z qdd_k + (R_k^T w_{k-1}) x e_z qd_k
//! U_k  = [dw_k]x + [w_k]x [w_k]x                                   (Khalil and Kleinfinger)
//! a_k  = R_k^T (a_{k-1} + U_{k-1} p_k)                  [+ e_z qdd_k + 2 w_k x e_z qd_k]
//! f_k  = m a_k + U_k h + R_{k+1} f_{k+1}
//! n_k  = I dw_k + w_k x I w_k + h x a_k + R_{k+1} n_{k+1} + p_{k+1} x R_{k+1} f_{k+1}
//! ```
//!
//! with `h = m c` the first moment and `I` the rotational inertia about the origin of F_k,
//! both read off the pseudo-inertia (numbers, or expressions of a model's parameters). The
//! base moves with acceleration -g.

use super::kinematics::{SMat, SSym, V3, add, cross, mat_times, rotate};
use super::spatial::{Force, add_from_child, origin, rotational_inertia};
use crate::robot::JointKind;
use crate::robot::Topology;
use crate::sym::{Graph, Id};

/// Khalil and Kleinfinger's `U = [dw]x + [w]x[w]x`, so that `dw x v + w x (w x v) = U v`.
/// Its six products are shared by the acceleration passed on to the next body and by the
/// force of this one.
pub(super) fn u_matrix(g: &mut Graph, w: &V3, dw: &V3) -> [V3; 3] {
    let sq: V3 = std::array::from_fn(|i| g.mul(w[i], w[i]));
    let (w01, w02, w12) = (g.mul(w[0], w[1]), g.mul(w[0], w[2]), g.mul(w[1], w[2]));
    let diag = |g: &mut Graph, a: usize, b: usize| g.linear([(sq[a], -1.0), (sq[b], -1.0)], 0.0);
    [
        [diag(g, 1, 2), g.sub(w01, dw[2]), g.add(w02, dw[1])],
        [g.add(w01, dw[2]), diag(g, 0, 2), g.sub(w12, dw[0])],
        [g.sub(w02, dw[1]), g.add(w12, dw[0]), diag(g, 0, 1)],
    ]
}

/// How body k moves, in `F_k`: angular velocity and acceleration, the acceleration of the
/// frame's origin, and `U = [dw]x + [w]x[w]x`.
#[derive(Clone, Copy, Debug)]
pub struct BodyMotion {
    /// Angular velocity.
    pub w: V3,
    /// Angular acceleration.
    pub dw: V3,
    /// Acceleration of the origin of `F_k` (gravity included as a base acceleration).
    pub a: V3,
    /// Khalil and Kleinfinger's U of this body.
    pub u: [V3; 3],
}

/// The forward pass: every body's [`BodyMotion`] for the given velocity and acceleration
/// expressions, with gravity or without.
pub fn motions(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    gravity: Option<[Id; 3]>,
    qd: &[Id],
    qdd: &[Id],
) -> Vec<BodyMotion> {
    let base = resting(g, gravity);
    motions_from(g, kinds, topology, steps, &base, qd, qdd)
}

/// A fixed base's motion: at rest, accelerating with -g when gravity is given, and U = 0.
pub fn resting(g: &mut Graph, gravity: Option<[Id; 3]>) -> BodyMotion {
    let zero = g.zero();
    BodyMotion {
        w: [zero; 3],
        dw: [zero; 3],
        a: match gravity {
            Some(gr) => gr.map(|v| g.neg(v)),
            None => [zero; 3],
        },
        u: [[zero; 3]; 3],
    }
}

/// [`motions`] with the base moving as `base` says (a floating base's own motion, gravity
/// folded into its acceleration).
pub fn motions_from(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    base: &BodyMotion,
    qd: &[Id],
    qdd: &[Id],
) -> Vec<BodyMotion> {
    let n = kinds.len();
    let base = *base;
    let mut out: Vec<BodyMotion> = Vec::with_capacity(n);
    for k in 0..n {
        let BodyMotion { w, dw, a, u } = topology.parent(k).map_or(base, |p| out[p]);
        let t = &steps[k];
        let p = origin(t);
        // Acceleration of F_k's origin as a point of the parent body, a + U p, then in F_k.
        let up = mat_times(g, &u, &p);
        let acc = add(g, &a, &up);
        let mut a_k = rotate(g, t, &acc, true);
        let w_in = rotate(g, t, &w, true);
        let dw_in = rotate(g, t, &dw, true);
        let (w_k, dw_k) = match kinds[k] {
            JointKind::Revolute => {
                let w_k = [w_in[0], w_in[1], g.add(w_in[2], qd[k])];
                // (R^T w) x e_z qd = (w_y qd, -w_x qd, 0)
                let c0 = g.mul(w_in[1], qd[k]);
                let c1 = g.mul(w_in[0], qd[k]);
                let dw_k = [g.add(dw_in[0], c0), g.sub(dw_in[1], c1), g.add(dw_in[2], qdd[k])];
                (w_k, dw_k)
            }
            JointKind::Prismatic => {
                // + e_z qdd + 2 w x e_z qd = (2 w_y qd, -2 w_x qd, qdd)
                let c0 = g.mul(w_in[1], qd[k]);
                let c1 = g.mul(w_in[0], qd[k]);
                a_k = [
                    g.linear([(a_k[0], 1.0), (c0, 2.0)], 0.0),
                    g.linear([(a_k[1], 1.0), (c1, -2.0)], 0.0),
                    g.add(a_k[2], qdd[k]),
                ];
                (w_in, dw_in)
            }
        };
        let u = u_matrix(g, &w_k, &dw_k);
        out.push(BodyMotion { w: w_k, dw: dw_k, a: a_k, u });
    }
    out
}

/// The force and moment about `F_k`'s origin that move a body with pseudo-inertia `pseudo`
/// (in `F_k`) as `m` says: `f = m a + U h`, `n = I dw + w x I w + h x a`. Linear in the
/// pseudo-inertia, which is what the regressor's columns are.
pub fn wrench(g: &mut Graph, m: &BodyMotion, pseudo: &SSym) -> Force {
    // The inertial data about F_k's origin.
    let j = &pseudo.0;
    let mass = j[3][3];
    let h: V3 = [j[0][3], j[1][3], j[2][3]];
    let inertia = rotational_inertia(g, pseudo);
    let ma: V3 = std::array::from_fn(|i| g.mul(m.a[i], mass));
    let uh = mat_times(g, &m.u, &h);
    let force = add(g, &ma, &uh);
    let idw = mat_times(g, &inertia, &m.dw);
    let iw = mat_times(g, &inertia, &m.w);
    let wiw = cross(g, &m.w, &iw);
    let ha = cross(g, &h, &m.a);
    let moment = add(g, &idw, &wiw);
    Force { f: force, n: add(g, &moment, &ha) }
}

/// The backward pass: each body's wrench plus what its children transmit, from the leaves,
/// in `F_k` about its origin: what the joint above body k carries.
pub fn subtree_wrenches(
    g: &mut Graph,
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    motions: &[BodyMotion],
) -> Vec<Force> {
    let n = motions.len();
    let mut wrenches: Vec<Force> = (0..n).map(|k| wrench(g, &motions[k], &pseudo[k])).collect();
    for k in (0..n).rev() {
        let mut total = wrenches[k];
        for &c in topology.children(k) {
            total = add_from_child(g, &total, &steps[c], &wrenches[c]);
        }
        wrenches[k] = total;
    }
    wrenches
}

/// The base body's motion for the velocity and acceleration expressions `qd` and `qdd` (base
/// first): `w = ω`, `dw = ω̇` and its origin's classical acceleration `v̇ + ω × v`, less gravity
/// in the base frame when it is given.
pub fn base_motion(g: &mut Graph, qd: &[Id], qdd: &[Id], gravity: Option<[Id; 3]>) -> BodyMotion {
    let v: V3 = [qd[0], qd[1], qd[2]];
    let w: V3 = [qd[3], qd[4], qd[5]];
    let dv: V3 = [qdd[0], qdd[1], qdd[2]];
    let dw: V3 = [qdd[3], qdd[4], qdd[5]];
    let wv = cross(g, &w, &v);
    let mut a = add(g, &dv, &wv);
    if let Some(gravity) = gravity {
        a = std::array::from_fn(|k| g.sub(a[k], gravity[k]));
    }
    let u = u_matrix(g, &w, &dw);
    BodyMotion { w, dw, a, u }
}
