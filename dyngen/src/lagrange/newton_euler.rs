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
use super::spatial::{Force, add_from_child, along, origin, rotational_inertia};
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
pub struct Motion {
    /// Angular velocity.
    pub w: V3,
    /// Angular acceleration.
    pub dw: V3,
    /// Acceleration of the origin of `F_k` (gravity included as a base acceleration).
    pub a: V3,
    /// Khalil and Kleinfinger's U of this body.
    pub u: [V3; 3],
}

/// The forward pass: every body's [`Motion`] for the given velocity and acceleration
/// expressions, with gravity or without.
pub fn motions(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    gravity: Option<[Id; 3]>,
    qd: &[Id],
    qdd: &[Id],
) -> Vec<Motion> {
    let zero = g.zero();
    // The fixed base: at rest, accelerating with -g, and U = 0.
    let base = Motion {
        w: [zero; 3],
        dw: [zero; 3],
        a: match gravity {
            Some(gr) => gr.map(|v| g.neg(v)),
            None => [zero; 3],
        },
        u: [[zero; 3]; 3],
    };
    motions_from(g, kinds, topology, steps, &base, qd, qdd)
}

/// [`motions`] with the base moving as `base` says (a floating base's own motion, gravity
/// folded into its acceleration).
pub fn motions_from(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    base: &Motion,
    qd: &[Id],
    qdd: &[Id],
) -> Vec<Motion> {
    let n = kinds.len();
    let base = *base;
    let mut out: Vec<Motion> = Vec::with_capacity(n);
    for k in 0..n {
        let Motion { w, dw, a, u } = topology.parent(k).map_or(base, |p| out[p]);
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
        out.push(Motion { w: w_k, dw: dw_k, a: a_k, u });
    }
    out
}

/// The force and moment about `F_k`'s origin that move a body with pseudo-inertia `pseudo`
/// (in `F_k`) as `m` says: `f = m a + U h`, `n = I dw + w x I w + h x a`. Linear in the
/// pseudo-inertia, which is what the regressor's columns are.
///
/// `I dw + w x I w` is written in whichever of two forms adds fewer operations to the graph
/// (each builds on what is there; the other's nodes go unused): that, with `I = tr(Sigma) 1 -
/// Sigma`; or the sum over the body's mass of `r x U r`, whose component a is
/// `(U Sigma)[c][b] - (U Sigma)[b][c]` for (a, b, c) cyclic, from U's rows and Sigma's columns
/// and U already built for the accelerations. The second is cheaper where Sigma is sparse and
/// the body's motion general (the Panda's, a floating base's), the first where the rotational
/// inertia is (a PUMA's diagonal one).
pub fn wrench(g: &mut Graph, m: &Motion, pseudo: &SSym) -> Force {
    // The inertial data about F_k's origin.
    let j = &pseudo.0;
    let mass = j[3][3];
    let h: V3 = [j[0][3], j[1][3], j[2][3]];
    let ma: V3 = std::array::from_fn(|i| g.mul(m.a[i], mass));
    let uh = mat_times(g, &m.u, &h);
    let force = add(g, &ma, &uh);
    let (euler, second) = rotation_moments(g, m, pseudo);
    let ha = cross(g, &h, &m.a);
    // Compared whole, with what they are built of: each function is written on its own, so
    // that a node another output made first is no cheaper here. A sum's terms merge into the
    // sums they are added to.
    let (euler, second) = (add(g, &euler, &ha), add(g, &second, &ha));
    let cost = |g: &Graph, n: &V3| g.cost_since(&[force.as_slice(), n.as_slice()].concat(), 0);
    let n = if cost(g, &second) < cost(g, &euler) { second } else { euler };
    Force { f: force, n }
}

/// `I dw + w x I w` of a body moving as `m` says, in [`wrench`]'s two forms: with the
/// rotational inertia, and from U and Sigma.
fn rotation_moments(g: &mut Graph, m: &Motion, pseudo: &SSym) -> (V3, V3) {
    let j = &pseudo.0;
    let inertia = rotational_inertia(g, pseudo);
    let idw = mat_times(g, &inertia, &m.dw);
    let iw = mat_times(g, &inertia, &m.w);
    let wiw = cross(g, &m.w, &iw);
    let euler = add(g, &idw, &wiw);
    let zero = g.zero();
    let product = |g: &mut Graph, r: usize, c: usize| -> Vec<Id> {
        (0..3).filter(|&k| m.u[r][k] != zero && j[k][c] != zero).map(|k| g.mul(m.u[r][k], j[k][c])).collect()
    };
    let second: V3 = std::array::from_fn(|a| {
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        let plus = product(g, c, b);
        let minus = product(g, b, c);
        g.linear(plus.into_iter().map(|x| (x, 1.0)).chain(minus.into_iter().map(|x| (x, -1.0))), 0.0)
    });
    (euler, second)
}

/// The joint torques `tau = D qdd + C qd + G` (no friction, no rotor inertia) of bodies moving
/// as [`motions`] says.
pub fn rnea(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    motions: &[Motion],
) -> Vec<Id> {
    let wrenches = subtree_wrenches(g, topology, steps, pseudo, motions);
    (0..kinds.len()).map(|k| along(kinds[k], &wrenches[k])).collect()
}

/// The backward pass: each body's wrench plus what its children transmit, from the leaves,
/// in `F_k` about its origin: what the joint above body k carries.
pub fn subtree_wrenches(
    g: &mut Graph,
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    motions: &[Motion],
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{Env, Evaluator, Var};

    /// Both forms of `I dw + w x I w`, on a body with every product of inertia and its centre
    /// of mass off the origin, at general rates: the same numbers.
    #[test]
    fn the_two_rotation_moments_agree() {
        let mut g = Graph::new(vec![0.0; 3]);
        let w: V3 = std::array::from_fn(|a| g.var(Var::Qd(a as u8)));
        let dw: V3 = std::array::from_fn(|a| g.var(Var::Qdd(a as u8)));
        let zero = g.zero();
        let u = u_matrix(&mut g, &w, &dw);
        let motion = Motion { w, dw, a: [zero; 3], u };
        // Sigma about the origin: a body's second moment about its centre plus m c c^T.
        let (mass, c) = (2.5, [0.1, -0.2, 0.3]);
        let about_centre = [[0.02, 0.003, -0.001], [0.003, 0.03, 0.002], [-0.001, 0.002, 0.025]];
        let mut j = [[zero; 4]; 4];
        for r in 0..3 {
            for k in 0..3 {
                j[r][k] = g.constant(about_centre[r][k] + mass * c[r] * c[k]);
            }
            j[r][3] = g.constant(mass * c[r]);
            j[3][r] = j[r][3];
        }
        j[3][3] = g.constant(mass);
        let (euler, second) = rotation_moments(&mut g, &motion, &SSym(j));
        let roots: Vec<Id> = euler.iter().chain(&second).copied().collect();
        for (qd, qdd) in [([0.7, -1.3, 0.4], [2.0, 0.5, -1.1]), ([-2.2, 0.1, 1.9], [-0.3, 1.7, 0.8])] {
            let env = Env { qd: &qd, qdd: &qdd, ..Env::default() };
            let v = Evaluator::new(&g, &roots).eval(&g, &env);
            // The rotational inertia about the origin, I = tr(Sigma) 1 - Sigma, written out.
            let sigma: Vec<Vec<f64>> =
                (0..3).map(|r| (0..3).map(|k| about_centre[r][k] + mass * c[r] * c[k]).collect()).collect();
            let trace = sigma[0][0] + sigma[1][1] + sigma[2][2];
            let i = |r: usize, k: usize| if r == k { trace - sigma[r][k] } else { -sigma[r][k] };
            let iw: Vec<f64> = (0..3).map(|r| (0..3).map(|k| i(r, k) * qd[k]).sum()).collect();
            for a in 0..3 {
                let (b, cc) = ((a + 1) % 3, (a + 2) % 3);
                let idw: f64 = (0..3).map(|k| i(a, k) * qdd[k]).sum();
                let expected = idw + qd[b] * iw[cc] - qd[cc] * iw[b];
                assert!((v[a] - expected).abs() < 1e-12, "the inertia form, {a}: {} vs {expected}", v[a]);
                assert!((v[3 + a] - expected).abs() < 1e-12, "the U Sigma form, {a}: {} vs {expected}", v[3 + a]);
            }
        }
    }
}
