//! The inverse dynamics' derivatives by Carpentier and Mansard's identities ("Analytical
//! derivatives of rigid body dynamics algorithms", RSS 2018; Pinocchio's
//! `computeRNEADerivatives`), written out over the tree instead of differentiating τ's graph.
//!
//! Everything is in the base frame at this instant, about its origin (on a floating base a
//! frame that coincides with the base's now and stays still). A joint's rate turns or slides
//! everything below it about its axis `S_j`, so every quantity of a body below j changes with
//! q_j as `S_j ×` it, and what is left over comes from the velocities and accelerations that
//! j's motion does not carry. With `v_λ`, `a_λ` the motion of j's parent body (gravity as
//! the world's acceleration `-g`), the per-joint vectors are
//!
//! ```text
//! dV_j = v_λ × S_j                   (dv_k/dq_j, less S_j × v_k, for every k below j)
//! dA_j = a_λ × S_j + v_λ × dV_j      (da_k/dq_j, less the same turn and D's share)
//! ```
//!
//! and, with `I_x`, `D_x`, `F_x` the composite inertia, momentum variation and force of the
//! subtree of body x (`D u = Σ_k v_k ×* I_k u - I_k (v_k × u) + u ×* I_k v_k`, which is
//! `I_x' u + u ×* H_x` with `I_x'` the composite inertia's rate and `H_x` its momentum),
//!
//! ```text
//! dτ_i/dq_j  = S_i · (I_i dA_j + D_i dV_j)                 i at or below j
//!            = S_i · (S_j ×* F_j + I_j dA_j + D_j dV_j)    i above j
//! dτ_i/dqd_j = S_i · (I_i dW_j + D_i S_j)                  i at or below j
//!            = S_i · (I_j dW_j + D_j S_j)                  i above j
//! ```
//!
//! with `dW_j = 2 dV_j` for a joint (its axis fixed in its parent) and `v_b × S_j` for the free
//! flyer's axes, which turn with the base's own velocity `v_b`.
//!
//! and zero for joints on different branches. `S_i · I_i x = (I_i S_i) · x` and
//! `S_i · D_i x = (D_i^T S_i) · x`, with `D_i^T S_i = I_i' S_i - S_i ×* H_i`, turn the first
//! rows into two six-term dot products per entry, those two vectors computed once per joint. The free flyer is one joint
//! of six unit axes hung from the world at rest; its turns move the robot against gravity,
//! which gives the orientation's columns. Friction and springs, which act per joint on its own
//! coordinate, are differentiated in the graph; a mimic joint's entries are summed onto its
//! coordinate times the multipliers.
//!
//! A wrench `(f, n)` fixed in world axes at a frame's origin p adds `-S_i · (f, n + p × f)` to
//! each axis above the frame. Turning with S_j turns the wrench's point, not the wrench: at or
//! below j the axes turn along and `S_i · (ω_j × f, ω_j × n + p × (ω_j × f))` remains; above
//! j, `-S_i · (0, dp_j × f)` with `dp_j = S_j.v + S_j.w × p` the point's motion.

use super::Model;
use super::derivatives;
use super::kinematics::{self, SMat, SSym, V3, cross};
use super::spatial::{Force, Motion, add_forces, cross_force, cross_motion, momentum, power};
use super::types::{Input, Matrix};
use crate::robot::JointKind;
use crate::sym::{Graph, Id, Mode, Var};

/// A body of the tree in the base frame: the root's (`None`) or a joint's.
type Body = Option<usize>;

/// What a subtree sums: its inertia and that inertia's rate (pseudo-inertias), its momentum
/// and the force it needs.
#[derive(Clone)]
struct Composite {
    inertia: SSym,
    rate: SSym,
    momentum: Force,
    force: Force,
}

/// One velocity coordinate of the tree, a joint's or one of the root's: its axis, the body it
/// moves (the root's, `None`, for the free flyer's six) and its parent body's velocity and
/// acceleration.
struct Axis {
    s: Motion,
    body: Body,
    parent_v: Motion,
    parent_a: Motion,
}

fn add_motions(g: &mut Graph, a: &Motion, b: &Motion) -> Motion {
    Motion { w: std::array::from_fn(|k| g.add(a.w[k], b.w[k])), v: std::array::from_fn(|k| g.add(a.v[k], b.v[k])) }
}

fn scaled(g: &mut Graph, m: &Motion, x: Id) -> Motion {
    Motion { w: m.w.map(|a| g.mul(a, x)), v: m.v.map(|a| g.mul(a, x)) }
}

fn sum_forces(g: &mut Graph, parts: &[(&Force, f64)]) -> Force {
    let f = std::array::from_fn(|k| g.linear(parts.iter().map(|(x, c)| (x.f[k], *c)), 0.0));
    let n = std::array::from_fn(|k| g.linear(parts.iter().map(|(x, c)| (x.n[k], *c)), 0.0));
    Force { f, n }
}

/// The rate of a pseudo-inertia `J` moving with the twist `v = (w, v_O)`: each point moves
/// as `w × r + v_O`, so `J' = X J + J X^T` with `X = [[w×, v_O], [0, 0]]`. As a spatial
/// inertia it is `v ×* I - I v×`, symmetric, and its mass entry is zero.
fn rate(g: &mut Graph, j: &SSym, v: &Motion) -> SSym {
    let j = &j.0;
    // (X J) column c, its first three rows: w × J[..3][c] + v_O J[3][c].
    let xj: [[Id; 3]; 4] = std::array::from_fn(|c| {
        let column = [j[0][c], j[1][c], j[2][c]];
        let turn = cross(g, &v.w, &column);
        std::array::from_fn(|r| {
            let shift = g.mul(v.v[r], j[3][c]);
            g.add(turn[r], shift)
        })
    });
    let zero = g.zero();
    let mut out = [[zero; 4]; 4];
    for r in 0..3 {
        for c in r..3 {
            out[r][c] = g.add(xj[c][r], xj[r][c]);
            out[c][r] = out[r][c];
        }
        out[r][3] = xj[3][r];
        out[3][r] = out[r][3];
    }
    SSym(out)
}

fn add_composite(g: &mut Graph, a: &Composite, b: &Composite) -> Composite {
    Composite {
        inertia: a.inertia.add(g, &b.inertia),
        rate: a.rate.add(g, &b.rate),
        momentum: add_forces(g, &a.momentum, &b.momentum),
        force: add_forces(g, &a.force, &b.force),
    }
}

/// The tree's motion in the base frame: every axis, and each joint's body's velocity and
/// acceleration (the world's acceleration `world` carried in), the root body's apart.
struct Tree {
    axes: Vec<Axis>,
    v: Vec<Motion>,
    a: Vec<Motion>,
    root_v: Motion,
    root_a: Motion,
}

/// [`Tree`] at the coordinates' rates and accelerations `qd`, `qdd` (the joints' `rates` and
/// `accelerations`, multipliers applied), from the base-to-joint transforms `chain`: a
/// joint's axis is its frame's z, `(z, p × z)` for a turn about it through the origin p and
/// `(0, z)` for a slide; `v_k = v_λ + S_k qd_k`, `a_k = a_λ + S_k qdd_k + v_k × S_k qd_k`.
#[allow(clippy::too_many_arguments)]
fn tree(
    g: &mut Graph,
    i: &Input,
    chain: &[SMat],
    qd: &[Id],
    qdd: &[Id],
    rates: &[Id],
    accelerations: &[Id],
    world: Motion,
) -> Tree {
    let zero = g.zero();
    let rest = Motion { w: [zero; 3], v: [zero; 3] };
    let mut axes: Vec<Axis> = Vec::new();
    let (mut root_v, mut root_a) = (rest, world);
    if i.root.body().is_some() {
        root_v = i.root.motion_of(g, qd);
        let acc = i.root.motion_of(g, qdd);
        root_a = add_motions(g, &acc, &world);
        for s in i.root.axes(g) {
            axes.push(Axis { s, body: None, parent_v: rest, parent_a: world });
        }
    }
    let joints = i.kinds.len();
    let (mut v, mut a): (Vec<Motion>, Vec<Motion>) = (Vec::with_capacity(joints), Vec::with_capacity(joints));
    for k in 0..joints {
        let t = &chain[k];
        let z = [t[0][2], t[1][2], t[2][2]];
        let s = match i.kinds[k] {
            JointKind::Revolute => Motion { w: z, v: cross(g, &[t[0][3], t[1][3], t[2][3]], &z) },
            JointKind::Prismatic => Motion { w: [zero; 3], v: z },
        };
        let (parent_v, parent_a) = match i.topology.parent(k) {
            Some(p) => (v[p], a[p]),
            None => (root_v, root_a),
        };
        let sv = scaled(g, &s, rates[k]);
        let vk = add_motions(g, &parent_v, &sv);
        let sa = scaled(g, &s, accelerations[k]);
        let turn = cross_motion(g, &vk, &sv);
        let ak = add_motions(g, &parent_a, &sa);
        v.push(vk);
        a.push(add_motions(g, &ak, &turn));
        axes.push(Axis { s, body: Some(k), parent_v, parent_a });
    }
    Tree { axes, v, a, root_v, root_a }
}

/// Whether body x is body y or below it (every body is below the root's).
fn below(i: &Input, x: Body, y: Body) -> bool {
    match (x, y) {
        (_, None) => true,
        (None, Some(_)) => false,
        (Some(a), Some(b)) => i.topology.is_ancestor(b, a),
    }
}

/// `m` onto the coordinates: a joint's columns (and rows, when `rows`) times its multiplier,
/// summed onto its coordinate; `index[k]` is axis k's coordinate and multiplier.
fn onto_coordinates(g: &mut Graph, m: &Matrix, index: &[(usize, f64)], n: usize, rows: bool) -> Matrix {
    let zero = g.zero();
    let height = if rows { n } else { m.len() };
    let mut terms = vec![vec![Vec::new(); n]; height];
    for (r, row) in m.iter().enumerate() {
        let (cr, mr) = if rows { index[r] } else { (r, 1.0) };
        for (c, &x) in row.iter().enumerate().filter(|(_, x)| **x != zero) {
            let (cc, mc) = index[c];
            terms[cr][cc].push((x, mr * mc));
        }
    }
    terms.into_iter().map(|row| row.into_iter().map(|t| g.linear(t, 0.0)).collect()).collect()
}

/// `a + b`, entry by entry, each sum one operand.
fn add_matrices(g: &mut Graph, a: &Matrix, b: &Matrix) -> Matrix {
    g.in_mode(Mode::RECURSIVE, |g| {
        a.iter().zip(b).map(|(x, y)| x.iter().zip(y).map(|(&x, &y)| g.add(x, y)).collect()).collect()
    })
}

impl Model {
    /// `(dtau/dq, dtau/dqd)` by the identities above of the Newton-Euler pass at the rates
    /// `qd` and accelerations `qdd` (expressions), with gravity or without, and with the
    /// friction and springs or without: [`Model::inverse_dynamics`]'s with every one
    /// ([`Model::inverse_dynamics_derivatives_analytic`]).
    pub(super) fn derivatives_by_identities(
        &mut self,
        qd: &[Id],
        qdd: &[Id],
        gravity: bool,
        passive: bool,
        wrenches: bool,
    ) -> (Matrix, Matrix) {
        let chain = self.chain_recursive();
        let poses = wrenches.then(|| self.frame_poses_recursive());
        let r = self.input.root.orientation(&mut self.graph);
        let (rates, accelerations) = (self.at_joints(qd), self.at_joints(qdd));
        let passive = passive.then(|| {
            let b = self.passive_at_joints();
            let b = self.project(b);
            derivatives::jacobians(&mut self.graph, &b)
        });
        let (n, nv, coupling) = (self.dof, self.root_nv(), self.input.coupling.clone());
        let i = &self.input;
        let (rigid_dq, rigid_dqd) = self.graph.in_mode(Mode::RECURSIVE, |g| {
            let zero = g.zero();
            let world = Motion { w: [zero; 3], v: i.gravity.map(|x| if gravity { g.neg(x) } else { zero }) };
            // The bodies' motions, inertias and forces in the base frame.
            let own = |g: &mut Graph, inertia: SSym, v: Motion, a: Motion| {
                let h = momentum(g, &inertia, &v);
                let ia = momentum(g, &inertia, &a);
                let vh = cross_force(g, &v, &h);
                let force = add_forces(g, &ia, &vh);
                let rate = rate(g, &inertia, &v);
                Composite { inertia, rate, momentum: h, force }
            };
            let Tree { axes, v, a, root_v, root_a } = tree(g, i, &chain, qd, qdd, &rates, &accelerations, world);
            let root = i.root.body().map(|body| own(g, body.clone(), root_v, root_a));
            let mut bodies: Vec<Composite> = (0..i.kinds.len())
                .map(|k| {
                    let inertia = super::kinematics::congruence(g, &chain[k], &i.pseudo[k]);
                    own(g, inertia, v[k], a[k])
                })
                .collect();
            let joints = i.kinds.len();
            // The subtrees' sums, children before parents; the root's is the whole tree's.
            for k in (0..joints).rev() {
                for &c in i.topology.children(k) {
                    bodies[k] = add_composite(g, &bodies[k], &bodies[c]);
                }
            }
            let root = root.map(|mut r| {
                for k in (0..joints).filter(|&k| i.topology.parent(k).is_none()) {
                    r = add_composite(g, &r, &bodies[k]);
                }
                r
            });
            let composite = |body: Body| -> &Composite {
                match body {
                    Some(k) => &bodies[k],
                    None => root.as_ref().expect("a root axis has the root's body"),
                }
            };
            // Per axis: dV, dA, dW, I_x S, D_x^T S, and the columns above it. D is the
            // composite inertia's rate and its momentum's cross term, D u = I' u + u ×* H, so
            // that D^T S = I' S - S ×* H.
            struct Columns {
                dv: Motion,
                da: Motion,
                dw: Motion,
                alpha: Force,
                beta: Force,
                phi: Force,
                psi: Force,
            }
            let columns: Vec<Columns> = axes
                .iter()
                .map(|x| {
                    let c = composite(x.body);
                    let dv = cross_motion(g, &x.parent_v, &x.s);
                    let turn = cross_motion(g, &x.parent_a, &x.s);
                    let carried = cross_motion(g, &x.parent_v, &dv);
                    let da = add_motions(g, &turn, &carried);
                    // da/dqd_j's share that D does not carry, v_λ × S_j + v_j × S_j: both are
                    // dV_j for a joint, whose axis is fixed in its parent; the free flyer's axes
                    // turn with the base, at rest in the world, as v_b × S_j.
                    let dw = match x.body {
                        Some(_) => Motion { w: dv.w.map(|a| g.scale(a, 2.0)), v: dv.v.map(|a| g.scale(a, 2.0)) },
                        None => cross_motion(g, &root_v, &x.s),
                    };
                    let alpha = momentum(g, &c.inertia, &x.s);
                    let (rs, sh) = (momentum(g, &c.rate, &x.s), cross_force(g, &x.s, &c.momentum));
                    let beta = sum_forces(g, &[(&rs, 1.0), (&sh, -1.0)]);
                    let sf = cross_force(g, &x.s, &c.force);
                    let ida = momentum(g, &c.inertia, &da);
                    let rdv = momentum(g, &c.rate, &dv);
                    let dvh = cross_force(g, &dv, &c.momentum);
                    let phi = sum_forces(g, &[(&sf, 1.0), (&ida, 1.0), (&rdv, 1.0), (&dvh, 1.0)]);
                    let idw = momentum(g, &c.inertia, &dw);
                    let psi = sum_forces(g, &[(&idw, 1.0), (&rs, 1.0), (&sh, 1.0)]);
                    Columns { dv, da, dw, alpha, beta, phi, psi }
                })
                .collect();
            let count = axes.len();
            let mut dq = vec![vec![zero; count]; count];
            let mut dqd = vec![vec![zero; count]; count];
            for (r, x) in axes.iter().enumerate() {
                for (c, y) in axes.iter().enumerate() {
                    let (ci, cj) = (&columns[r], &columns[c]);
                    if below(i, x.body, y.body) {
                        let (p, q) = (power(g, &cj.da, &ci.alpha), power(g, &cj.dv, &ci.beta));
                        dq[r][c] = g.add(p, q);
                        let (p, q) = (power(g, &cj.dw, &ci.alpha), power(g, &y.s, &ci.beta));
                        dqd[r][c] = g.add(p, q);
                    } else if below(i, y.body, x.body) {
                        dq[r][c] = power(g, &x.s, &cj.phi);
                        dqd[r][c] = power(g, &x.s, &cj.psi);
                    }
                }
            }
            // The frames' wrenches, fixed in world axes at the frames' origins: each adds
            // -S_i . (f, n + p × f) to the torques of the axes i above its frame.
            if let Some(poses) = &poses {
                for (f, (t, (body, _))) in poses.iter().zip(&i.frames).enumerate() {
                    let p = [t[0][3], t[1][3], t[2][3]];
                    let w: [Id; 6] = std::array::from_fn(|k| g.var(Var::Wrench(f as u8, k as u8)));
                    let (mut force, mut torque) = ([w[0], w[1], w[2]], [w[3], w[4], w[5]]);
                    if let Some(r) = &r {
                        // From world axes to the base's: R^T.
                        let back: [V3; 3] = std::array::from_fn(|a| std::array::from_fn(|b| r[b][a]));
                        force = kinematics::mat_times(g, &back, &force);
                        torque = kinematics::mat_times(g, &back, &torque);
                    }
                    let support: Vec<usize> = (0..count).filter(|&k| below(i, *body, axes[k].body)).collect();
                    for &c in &support {
                        let y = &axes[c];
                        // Turning with S_j turns the wrench and moves its point by dp:
                        // at or below j the axes turn along, and S_i . G_j remains; above j,
                        // -S_i . (0, dp × f).
                        let (wf, wn) = (cross(g, &y.s.w, &force), cross(g, &y.s.w, &torque));
                        let pwf = cross(g, &p, &wf);
                        let turned = Force { f: wf, n: kinematics::add(g, &wn, &pwf) };
                        let sp = cross(g, &y.s.w, &p);
                        let dp = kinematics::add(g, &y.s.v, &sp);
                        let moment = Force { f: [zero; 3], n: cross(g, &dp, &force) };
                        for &row in &support {
                            let x = &axes[row];
                            let term = if below(i, x.body, y.body) {
                                power(g, &x.s, &turned)
                            } else {
                                let m = power(g, &x.s, &moment);
                                g.neg(m)
                            };
                            dq[row][c] = g.add(dq[row][c], term);
                        }
                    }
                }
            }
            // Onto the coordinates: a joint's entries times its multiplier, summed.
            let index: Vec<(usize, f64)> = (0..nv).map(|c| (c, 1.0)).chain(coupling.iter().copied()).collect();
            (onto_coordinates(g, &dq, &index, n, true), onto_coordinates(g, &dqd, &index, n, true))
        });
        match passive {
            Some((dq, dqd)) => {
                (add_matrices(&mut self.graph, &rigid_dq, &dq), add_matrices(&mut self.graph, &rigid_dqd, &dqd))
            }
            None => (rigid_dq, rigid_dqd),
        }
    }

    /// `dq` plus the q-derivatives of a chain's tip wrench torques (`-J^T w` of
    /// [`Model::external_torques`] without named frames), differentiated in the graph with
    /// their orientation columns: the wrench the identities do not carry.
    pub(super) fn with_tip_wrench(&mut self, dq: Matrix) -> Matrix {
        let ext = self.external_torques();
        let minus: Vec<Id> = ext.iter().map(|&e| self.graph.neg(e)).collect();
        let wrenches = derivatives::q_jacobian(&mut self.graph, &minus, self.dof);
        let wrenches = self.external_orientation_columns(wrenches, false);
        add_matrices(&mut self.graph, &dq, &wrenches)
    }
    /// Each named frame's rows of d/dq and d/dqd of its classical acceleration `[a_p; ẇ]` in
    /// world axes (`acceleration`; [`Model::frame_acceleration_derivatives`]'), or d/dq of its
    /// twist `[v_p; w]` ([`Model::frame_velocity_derivatives`]'), by the same turns: with
    /// `(w, v)` and `(ẇ, a)` the body's twist and spatial acceleration in the base frame and p
    /// the frame's origin, `v_p = v + w × p`, `a_p = a + ẇ × p + w × v_p`, and for an axis
    /// S_j above the body `dv = S_j × (v - v_λ)`, `da = S_j × (a - a_λ) + dV_j × (v - v_λ)`,
    /// `dp = S_j.v + S_j.w × p`; for its rate `dv = S_j`, `da = S_j × v + dW_j`, `dp = 0`. A
    /// floating base's turns are axes like the joints', its orientation R applied last.
    pub(super) fn frame_derivatives_by_identities(&mut self, acceleration: bool) -> (Matrix, Matrix) {
        let (chain, poses) = (self.chain_recursive(), self.frame_poses_recursive());
        let (qd, qdd) = (self.qd(), self.qdd());
        let (rates, accelerations) = (self.at_joints(&qd), self.at_joints(&qdd));
        let (rows, r) = (self.frame_rows(), self.input.root.orientation(&mut self.graph));
        let (n, nv, coupling) = (self.dof, self.root_nv(), self.input.coupling.clone());
        let i = &self.input;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let zero = g.zero();
            let rest = Motion { w: [zero; 3], v: [zero; 3] };
            let Tree { axes, v, a, root_v, root_a } = tree(g, i, &chain, &qd, &qdd, &rates, &accelerations, rest);
            let index: Vec<(usize, f64)> = (0..nv).map(|c| (c, 1.0)).chain(coupling.iter().copied()).collect();
            let world = |g: &mut Graph, x: [Id; 6]| -> Vec<Id> {
                let (lin, ang) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
                let (lin, ang) = match &r {
                    Some(r) => (Model::to_world(g, r, &lin), Model::to_world(g, r, &ang)),
                    None => (lin, ang),
                };
                lin.into_iter().chain(ang).take(rows).collect()
            };
            let (mut dq, mut dqd): (Matrix, Matrix) = (Vec::new(), Vec::new());
            for (f, (joint, _)) in i.frames.iter().enumerate() {
                let (vb, ab) = match *joint {
                    Some(k) => (v[k], a[k]),
                    None => (root_v, root_a),
                };
                let t = &poses[f];
                let p = [t[0][3], t[1][3], t[2][3]];
                let wp = cross(g, &vb.w, &p);
                let vp = kinematics::add(g, &vb.v, &wp);
                // The point's velocity and acceleration moved by (dv, da, dp).
                let moved = |g: &mut Graph, dv: &Motion, da: &Motion, dp: Option<V3>| -> [Id; 6] {
                    let mut lin = vec![dv.v, cross(g, &dv.w, &p)];
                    if let Some(dp) = dp {
                        lin.push(cross(g, &vb.w, &dp));
                    }
                    let dvp: V3 = std::array::from_fn(|k| g.sum(lin.iter().map(|x| x[k])));
                    if !acceleration {
                        return [dvp[0], dvp[1], dvp[2], dv.w[0], dv.w[1], dv.w[2]];
                    }
                    let mut terms = vec![da.v, cross(g, &da.w, &p), cross(g, &dv.w, &vp), cross(g, &vb.w, &dvp)];
                    if let Some(dp) = dp {
                        terms.push(cross(g, &ab.w, &dp));
                    }
                    let dap: V3 = std::array::from_fn(|k| g.sum(terms.iter().map(|x| x[k])));
                    [dap[0], dap[1], dap[2], da.w[0], da.w[1], da.w[2]]
                };
                let (mut q_cols, mut qd_cols) = (Vec::new(), Vec::new());
                for x in &axes {
                    if !below(i, *joint, x.body) {
                        q_cols.push(vec![zero; rows]);
                        qd_cols.push(vec![zero; rows]);
                        continue;
                    }
                    let rel_v = Motion {
                        w: std::array::from_fn(|k| g.sub(vb.w[k], x.parent_v.w[k])),
                        v: std::array::from_fn(|k| g.sub(vb.v[k], x.parent_v.v[k])),
                    };
                    let rel_a = Motion {
                        w: std::array::from_fn(|k| g.sub(ab.w[k], x.parent_a.w[k])),
                        v: std::array::from_fn(|k| g.sub(ab.v[k], x.parent_a.v[k])),
                    };
                    let dv = cross_motion(g, &x.s, &rel_v);
                    let big_dv = cross_motion(g, &x.parent_v, &x.s);
                    let (turn, carried) = (cross_motion(g, &x.s, &rel_a), cross_motion(g, &big_dv, &rel_v));
                    let da = add_motions(g, &turn, &carried);
                    let sp = cross(g, &x.s.w, &p);
                    let dp = kinematics::add(g, &x.s.v, &sp);
                    let column = moved(g, &dv, &da, Some(dp));
                    q_cols.push(world(g, column));
                    if acceleration {
                        let dw = match x.body {
                            Some(_) => {
                                Motion { w: big_dv.w.map(|c| g.scale(c, 2.0)), v: big_dv.v.map(|c| g.scale(c, 2.0)) }
                            }
                            None => cross_motion(g, &root_v, &x.s),
                        };
                        let sv = cross_motion(g, &x.s, &vb);
                        let da = add_motions(g, &sv, &dw);
                        let column = moved(g, &x.s, &da, None);
                        qd_cols.push(world(g, column));
                    }
                }
                for row in 0..rows {
                    dq.push(q_cols.iter().map(|c| c[row]).collect());
                    if acceleration {
                        dqd.push(qd_cols.iter().map(|c| c[row]).collect());
                    }
                }
            }
            (onto_coordinates(g, &dq, &index, n, false), onto_coordinates(g, &dqd, &index, n, false))
        })
    }
}
