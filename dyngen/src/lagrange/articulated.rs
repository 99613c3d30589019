//! The articulated-body algorithm (Featherstone, RBDA 7.3), unrolled symbolically: the forward
//! dynamics in O(N), without forming M.
//!
//! Written in [`spatial`](super::spatial)'s vocabulary: motions `(w, v)` and forces `(f, n)` in
//! each joint frame `F_k`, about its origin. A spatial inertia maps a motion to a force,
//! `n = ww w + wv v`, `f = wv^T w + vv v`, with `ww` and `vv` symmetric; a rigid body's is
//! `ww = I`, `wv = [h]x`, `vv = m 1` (its pseudo-inertia read as [`spatial::momentum`] does).
//!
//! Three passes over the tree, with gravity folded in as an acceleration of every body
//! (`a - a_g` is what the passes carry, `a_g = (0, g)`):
//! - outwards, each body's velocity `v_k = X_k v_λ + s_k qd_k`, its velocity-product
//!   acceleration `c_k = v_k x s_k qd_k` and bias force `p_k = v_k x* I_k v_k`;
//! - inwards, each body's articulated inertia and bias: `U = I^A s`, `D = s^T U` (plus the
//!   rotor's reflected inertia), `u = tau - b - s^T p^A`, then `I^a = I^A - U U^T / D` and
//!   `p^a = p^A + I^a c + U u / D` carried to the parent, `I^A_λ += X^T I^a X`;
//! - outwards again, `a' = X_k a_λ + c_k`, `qdd_k = (u - U^T a') / D`, `a_k = a' + s_k qdd_k`.
//!
//! On a floating base the root is the base body itself: its articulated inertia (the whole
//! robot's, 6x6) is solved for its acceleration by a dense LDL^T.

use super::Model;
use super::kinematics::{SMat, SSym, V3};
use super::root::Root;
use super::spatial::{Force, Motion, along, cross_force, cross_motion, motion_to_child, origin, rotational_inertia};
use crate::robot::{JointKind, Topology};
use crate::sym::{Graph, Id, Mode, Var};

impl Model {
    /// The forward dynamics by the articulated-body algorithm, `qdd` for torque inputs
    /// `Var::Tau` (a moving root's first), friction and rotors included: the same as
    /// [`Model::forward_dynamics_crba`], in O(N) without forming D. A fixed base is at rest,
    /// accelerating with -g; a moving root is the base body, whose articulated inertia is
    /// solved for its acceleration (gravity carried as every body's acceleration less
    /// `(0, g_base)`, which the base's linear acceleration gets back at the end). None with
    /// mimic joints (a joint's rate is then not its own coordinate).
    pub fn forward_dynamics_aba(&mut self) -> Option<Vec<Id>> {
        if self.coupled() {
            return None;
        }
        let f = self.frames();
        let qd = self.qd();
        let rates = self.at_joints(&qd);
        let friction = self.passive_at_joints();
        let tau: Vec<Id> = (0..self.dof).map(|k| self.graph.var(Var::Tau(k as u8))).collect();
        let (i, nv) = (&self.input, self.input.root.nv());
        Some(self.graph.in_mode(Mode::RECURSIVE, |g| {
            let root_velocity = i.root.motion_of(g, &qd);
            let out = outward(g, &i.kinds, &i.topology, &f.steps, &i.pseudo, &root_velocity, &rates);
            let torques: Vec<Id> = (0..rates.len()).map(|k| g.sub(tau[nv + k], friction[k])).collect();
            let root = i.root.body().map(|body| {
                let base = Inertia::rigid(g, body);
                let momentum = base.times(g, &root_velocity);
                (base, cross_force(g, &root_velocity, &momentum))
            });
            let inward = inward(g, &i.kinds, &i.topology, &f.steps, &out, &i.rotor, &torques, root);
            let Some((ia, pa)) = inward.root.as_ref() else {
                let zero = g.zero();
                let falling = Motion { w: [zero; 3], v: i.gravity.map(|x| g.neg(x)) };
                return accelerations(g, &i.kinds, &i.topology, &f.steps, &out, &inward, &falling);
            };
            // The root: S^T I^A S a = tau_root - S^T p^A.
            let m = root_block(g, &i.root, ia);
            let bias = i.root.rows(pa);
            let rhs: Vec<Id> = (0..nv).map(|r| g.sub(tau[r], bias[r])).collect();
            let x = super::solve::ldlt_solve(g, &Topology::chain(nv), &m, &rhs);
            let root_acceleration = i.root.motion_of(g, &x);
            let joints = accelerations(g, &i.kinds, &i.topology, &f.steps, &out, &inward, &root_acceleration);
            let mut all = i.root.with_gravity(g, &x, &i.gravity);
            all.extend(joints);
            all
        }))
    }

    /// [`Model::forward_dynamics_aba`] at `tau + J^T w`, the external wrenches' torques added.
    pub fn forward_dynamics_external_aba(&mut self) -> Option<Vec<Id>> {
        let a = self.forward_dynamics_aba()?;
        let ext = self.external_torques();
        Some(self.shifted_torques(&a, &ext))
    }
}

/// The root's block of its articulated inertia, `S^T I^A S` for its axes S, `[row][column]`.
fn root_block(g: &mut Graph, root: &Root, ia: &Inertia) -> Vec<Vec<Id>> {
    let axes = root.axes(g);
    let columns: Vec<Vec<Id>> = axes.iter().map(|s| root.rows(&ia.times(g, s))).collect();
    (0..axes.len()).map(|r| columns.iter().map(|c| c[r]).collect()).collect()
}

/// A 3x3 block of symbolic entries.
type Block = [V3; 3];

/// A spatial inertia: `n = ww w + wv v`, `f = wv^T w + vv v` (`ww`, `vv` symmetric, stored
/// whole with their mirrored entries the same nodes).
#[derive(Clone, Copy, Debug)]
pub struct Inertia {
    /// Moment from angular velocity.
    pub ww: Block,
    /// Moment from linear velocity (its transpose: force from angular velocity).
    pub wv: Block,
    /// Force from linear velocity.
    pub vv: Block,
}

impl Inertia {
    /// A rigid body's, from its pseudo-inertia about the frame's origin:
    /// `ww = I`, `wv = [h]x`, `vv = m 1`.
    pub fn rigid(g: &mut Graph, j: &SSym) -> Inertia {
        let ww = rotational_inertia(g, j);
        let zero = g.zero();
        let (m, h) = (j.0[3][3], [j.0[0][3], j.0[1][3], j.0[2][3]]);
        let neg: V3 = h.map(|x| g.neg(x));
        let wv = [[zero, neg[2], h[1]], [h[2], zero, neg[0]], [neg[1], h[0], zero]];
        let vv = [[m, zero, zero], [zero, m, zero], [zero, zero, m]];
        Inertia { ww, wv, vv }
    }

    /// `I m`.
    pub fn times(&self, g: &mut Graph, m: &Motion) -> Force {
        let wv_t = transpose(&self.wv);
        let n = [mat_vec(g, &self.ww, &m.w), mat_vec(g, &self.wv, &m.v)];
        let f = [mat_vec(g, &wv_t, &m.w), mat_vec(g, &self.vv, &m.v)];
        Force { f: add3(g, &f[0], &f[1]), n: add3(g, &n[0], &n[1]) }
    }

    /// The sum of two.
    pub fn add(&self, g: &mut Graph, other: &Inertia) -> Inertia {
        let mut sum = |a: &Block, b: &Block| -> Block {
            std::array::from_fn(|r| std::array::from_fn(|c| g.add(a[r][c], b[r][c])))
        };
        Inertia { ww: sum(&self.ww, &other.ww), wv: sum(&self.wv, &other.wv), vv: sum(&self.vv, &other.vv) }
    }

    /// The inertia in the parent's frame across `step` (`X^T I X`, X the motion transform to
    /// the child): turned by R, `B -> R B R^T` for each block, then moved from the child's
    /// origin p to the parent's, with `P = [p]x`:
    /// `vv' = vv`, `wv' = wv + P vv`, `ww' = ww - Z - Z^T - P vv P` for `Z = wv P`.
    pub fn in_parent(&self, g: &mut Graph, step: &SMat) -> Inertia {
        let r: Block = std::array::from_fn(|i| std::array::from_fn(|k| step[i][k]));
        let ww = congruent(g, &r, &self.ww, true);
        let wv = congruent(g, &r, &self.wv, false);
        let vv = congruent(g, &r, &self.vv, true);
        let p = skew(g, &origin(step));
        let pvv = mat_mul(g, &p, &vv);
        let z = mat_mul(g, &wv, &p);
        let pvvp = mat_mul(g, &pvv, &p);
        let wv2: Block = std::array::from_fn(|i| std::array::from_fn(|k| g.add(wv[i][k], pvv[i][k])));
        let ww2 = symmetric(g, |g, i, k| {
            g.linear([(ww[i][k], 1.0), (z[i][k], -1.0), (z[k][i], -1.0), (pvvp[i][k], -1.0)], 0.0)
        });
        Inertia { ww: ww2, wv: wv2, vv }
    }
}

/// One body's share of the inward pass: `U = I^A s`, `1 / D` and `I^a = I^A - U U^T / D`.
pub struct Projection {
    /// `I^A s`.
    pub u: Force,
    /// `U / D`.
    pub u_d: Force,
    /// `1 / D`, `D = s^T I^A s + rotor`.
    pub inv_d: Id,
    /// `I^A - U U^T / D`.
    pub articulated: Inertia,
}

/// [`Projection`] of a body's articulated inertia on its joint's axis.
pub fn project(g: &mut Graph, kind: JointKind, ia: &Inertia, rotor: Id) -> Projection {
    let col = |b: &Block, c: usize| -> V3 { [b[0][c], b[1][c], b[2][c]] };
    let (u, d) = match kind {
        // s = (e_z, 0): the third columns of ww and of wv^T.
        JointKind::Revolute => (Force { n: col(&ia.ww, 2), f: ia.wv[2] }, ia.ww[2][2]),
        // s = (0, e_z): the third columns of wv and vv.
        JointKind::Prismatic => (Force { n: col(&ia.wv, 2), f: col(&ia.vv, 2) }, ia.vv[2][2]),
    };
    let d = g.add(d, rotor);
    let inv_d = g.inv(d);
    let u_d = Force { f: u.f.map(|x| g.mul(x, inv_d)), n: u.n.map(|x| g.mul(x, inv_d)) };
    // I^a s = U - U (D - rotor) / D = rotor U / D exactly: the entries along the axis are
    // written so, which makes them exact zeros without a rotor (what the transform to the
    // parent then skips), not differences that round to about zero.
    let rest = Force { f: u_d.f.map(|x| g.mul(x, rotor)), n: u_d.n.map(|x| g.mul(x, rotor)) };
    let (on_w, on_v) = match kind {
        JointKind::Revolute => (true, false),
        JointKind::Prismatic => (false, true),
    };
    let less = |g: &mut Graph, a: Id, x: Id, y: Id| {
        let t = g.mul(x, y);
        g.sub(a, t)
    };
    // ww[i][k]: moment i from angular velocity k; column 2 is I^a s's moment for a revolute.
    let ww = symmetric(g, |g, i, k| match (on_w, i == 2, k == 2) {
        (true, _, true) => rest.n[i],
        (true, true, _) => rest.n[k],
        _ => less(g, ia.ww[i][k], u.n[i], u_d.n[k]),
    });
    // vv[i][k]: force i from linear velocity k; column 2 is I^a s's force for a prismatic.
    let vv = symmetric(g, |g, i, k| match (on_v, i == 2, k == 2) {
        (true, _, true) => rest.f[i],
        (true, true, _) => rest.f[k],
        _ => less(g, ia.vv[i][k], u.f[i], u_d.f[k]),
    });
    // wv[i][k]: moment i from linear velocity k, and force k from angular velocity i. Row 2
    // is I^a s's force for a revolute; column 2 its moment for a prismatic.
    let wv = std::array::from_fn(|i| {
        std::array::from_fn(|k| match (on_w && i == 2, on_v && k == 2) {
            (true, _) => rest.f[k],
            (_, true) => rest.n[i],
            _ => less(g, ia.wv[i][k], u.n[i], u_d.f[k]),
        })
    });
    Projection { u, u_d, inv_d, articulated: Inertia { ww, wv, vv } }
}

/// A joint's motion `s qd` in its frame.
pub fn joint_motion(g: &Graph, kind: JointKind, rate: Id) -> Motion {
    let z = g.zero();
    match kind {
        JointKind::Revolute => Motion { w: [z, z, rate], v: [z; 3] },
        JointKind::Prismatic => Motion { w: [z; 3], v: [z, z, rate] },
    }
}

/// What the outward velocity pass leaves for each body.
pub struct Outward {
    /// Velocity-product accelerations `c_k`.
    pub c: Vec<Motion>,
    /// Rigid inertias `I_k`.
    pub inertia: Vec<Inertia>,
    /// Bias forces `v_k x* I_k v_k`.
    pub bias: Vec<Force>,
}

/// The outward pass from a root moving with `root`: each body's `c`, `I` and bias force.
pub fn outward(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    root: &Motion,
    rates: &[Id],
) -> Outward {
    let n = kinds.len();
    let mut v: Vec<Motion> = Vec::with_capacity(n);
    let mut out = Outward { c: Vec::with_capacity(n), inertia: Vec::with_capacity(n), bias: Vec::with_capacity(n) };
    for k in 0..n {
        let parent = topology.parent(k).map_or(*root, |p| v[p]);
        let moved = motion_to_child(g, &steps[k], &parent);
        let s = joint_motion(g, kinds[k], rates[k]);
        let vk = Motion { w: add3(g, &moved.w, &s.w), v: add3(g, &moved.v, &s.v) };
        out.c.push(cross_motion(g, &vk, &s));
        let inertia = Inertia::rigid(g, &pseudo[k]);
        let momentum = inertia.times(g, &vk);
        out.bias.push(cross_force(g, &vk, &momentum));
        out.inertia.push(inertia);
        v.push(vk);
    }
    out
}

/// What the inward pass leaves: each body's projection and `u`, and the root's
/// articulated inertia and bias force.
pub struct Inward {
    /// Each body's projection on its axis.
    pub projections: Vec<Projection>,
    /// `u_k = tau_k - s^T p^A_k`.
    pub u: Vec<Id>,
    /// The articulated inertia and the bias force the root carries (a floating base's).
    pub root: Option<(Inertia, Force)>,
}

/// The inward pass, each joint driven by `torques[k]` (friction already taken off). A
/// floating base's body starts the root's articulated inertia and bias force (`root`); a
/// fixed base carries none.
#[allow(clippy::too_many_arguments)]
pub fn inward(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    outward: &Outward,
    rotor: &[Id],
    torques: &[Id],
    mut root: Option<(Inertia, Force)>,
) -> Inward {
    let n = kinds.len();
    let mut ia = outward.inertia.clone();
    let mut pa = outward.bias.clone();
    let mut projections = Vec::with_capacity(n);
    let mut u = vec![g.zero(); n];
    for k in (0..n).rev() {
        let pr = project(g, kinds[k], &ia[k], rotor[k]);
        let own = pa[k];
        u[k] = g.sub(torques[k], along(kinds[k], &own));
        // What the body carries to its parent; a fixed base takes it without a trace.
        let target = match topology.parent(k) {
            Some(p) => Some((&mut ia[p], &mut pa[p])),
            None => root.as_mut().map(|(inertia, bias)| (inertia, bias)),
        };
        if let Some((inertia, bias)) = target {
            let ic = pr.articulated.times(g, &outward.c[k]);
            let scaled = g.mul(u[k], pr.inv_d);
            let uu = Force { f: pr.u.f.map(|x| g.mul(x, scaled)), n: pr.u.n.map(|x| g.mul(x, scaled)) };
            let carried = Force { f: sum3(g, [&own.f, &ic.f, &uu.f]), n: sum3(g, [&own.n, &ic.n, &uu.n]) };
            let moved = pr.articulated.in_parent(g, &steps[k]);
            *inertia = inertia.add(g, &moved);
            *bias = super::spatial::add_from_child(g, bias, &steps[k], &carried);
        }
        projections.push(pr);
    }
    projections.reverse();
    Inward { projections, u, root }
}

/// The last outward pass from the root's acceleration (gravity taken off): each joint's qdd.
pub fn accelerations(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    outward: &Outward,
    inward: &Inward,
    root: &Motion,
) -> Vec<Id> {
    let n = kinds.len();
    let mut a: Vec<Motion> = Vec::with_capacity(n);
    let mut qdd = Vec::with_capacity(n);
    for k in 0..n {
        let parent = topology.parent(k).map_or(*root, |p| a[p]);
        let moved = motion_to_child(g, &steps[k], &parent);
        let c = &outward.c[k];
        let ak = Motion { w: add3(g, &moved.w, &c.w), v: add3(g, &moved.v, &c.v) };
        let pr = &inward.projections[k];
        let free = g.mul(inward.u[k], pr.inv_d);
        let pull = super::spatial::power(g, &ak, &pr.u_d);
        let x = g.sub(free, pull);
        let s = joint_motion(g, kinds[k], x);
        a.push(Motion { w: add3(g, &ak.w, &s.w), v: add3(g, &ak.v, &s.v) });
        qdd.push(x);
    }
    qdd
}

/// `R b R^T`, only the upper triangle computed when `b` is symmetric (the lower mirrors it).
fn congruent(g: &mut Graph, r: &Block, b: &Block, symmetric_input: bool) -> Block {
    let rb = mat_mul(g, r, b);
    let entry = |g: &mut Graph, i: usize, k: usize| {
        let zero = g.zero();
        let terms: Vec<Id> =
            (0..3).filter(|&m| rb[i][m] != zero && r[k][m] != zero).map(|m| g.mul(rb[i][m], r[k][m])).collect();
        g.sum(terms)
    };
    if symmetric_input { symmetric(g, entry) } else { std::array::from_fn(|i| std::array::from_fn(|k| entry(g, i, k))) }
}

/// A symmetric block from its upper triangle's entries.
fn symmetric(g: &mut Graph, mut entry: impl FnMut(&mut Graph, usize, usize) -> Id) -> Block {
    let mut out = [[g.zero(); 3]; 3];
    for i in 0..3 {
        for k in i..3 {
            out[i][k] = entry(g, i, k);
            out[k][i] = out[i][k];
        }
    }
    out
}

/// `a b`, skipping exact zeros.
fn mat_mul(g: &mut Graph, a: &Block, b: &Block) -> Block {
    let zero = g.zero();
    std::array::from_fn(|i| {
        std::array::from_fn(|k| {
            let terms: Vec<Id> =
                (0..3).filter(|&m| a[i][m] != zero && b[m][k] != zero).map(|m| g.mul(a[i][m], b[m][k])).collect();
            g.sum(terms)
        })
    })
}

/// `[p]x`.
fn skew(g: &mut Graph, p: &V3) -> Block {
    let zero = g.zero();
    let neg: V3 = p.map(|x| g.neg(x));
    [[zero, neg[2], p[1]], [p[2], zero, neg[0]], [neg[1], p[0], zero]]
}

fn transpose(b: &Block) -> Block {
    std::array::from_fn(|i| std::array::from_fn(|k| b[k][i]))
}

fn mat_vec(g: &mut Graph, b: &Block, v: &V3) -> V3 {
    super::kinematics::mat_times(g, b, v)
}

fn add3(g: &mut Graph, a: &V3, b: &V3) -> V3 {
    super::kinematics::add(g, a, b)
}

fn sum3(g: &mut Graph, parts: [&V3; 3]) -> V3 {
    std::array::from_fn(|i| g.sum(parts.map(|p| p[i])))
}
