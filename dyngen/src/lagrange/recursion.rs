//! The recursive Newton-Euler algorithm as the lectures write it, for printing
//! (`dyngen equations --newton-euler`): Craig's outward pass over each body's angular velocity
//! ω, angular acceleration ω̇, the acceleration v̇ of its frame's origin and v̇_c of its centre of
//! mass, the force F = m v̇_c and moment N = I_c ω̇ + ω × I_c ω; then the inward pass over the
//! force f and moment n the parent exerts on it, and the joint torque τ.
//!
//! Everything is in the joint frames F_k of the model (z is the joint axis), with `R_k`, `p_k`
//! the rotation and origin of F_k in its parent's frame, `z` = (0, 0, 1):
//!
//! ```text
//! ω_k   = R_kᵀ ω_p + q̇_k z                                   (revolute; ω_k = R_kᵀ ω_p prismatic)
//! ω̇_k   = R_kᵀ ω̇_p + (R_kᵀ ω_p) × q̇_k z + q̈_k z               (revolute; R_kᵀ ω̇_p prismatic)
//! v̇_k   = R_kᵀ (ω̇_p × p_k + ω_p × (ω_p × p_k) + v̇_p)  [+ 2 ω_k × q̇_k z + q̈_k z prismatic]
//! v̇_ck  = ω̇_k × c_k + ω_k × (ω_k × c_k) + v̇_k
//! F_k   = m_k v̇_ck,   N_k = I_ck ω̇_k + ω_k × I_ck ω_k
//! f_k   = F_k + Σ_children R_j f_j
//! n_k   = N_k + c_k × F_k + Σ_children (R_j n_j + p_j × R_j f_j)
//! τ_k   = n_k · z (revolute) or f_k · z (prismatic), + N² J_m q̈_k + b_k(q̇_k)
//! ```
//!
//! with the base at rest, accelerating with v̇_0 = −g (gravity through the base, as the
//! lectures do it). Each printed quantity is a new symbol that the lines after it use, so the
//! listing reads as the recursion and evaluates line by line to [`Model::inverse_dynamics`].

use super::Model;
use super::kinematics::{V3, cross, mat_times, rotate};
pub use super::types::BodyInertia;
use crate::robot::JointKind;
use crate::sym::{Graph, Id, Var};

/// What a line of the recursion gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Angular velocity ω.
    AngularVelocity,
    /// Angular acceleration ω̇.
    AngularAcceleration,
    /// Acceleration of the frame's origin v̇.
    Acceleration,
    /// Acceleration of the centre of mass v̇_c.
    ComAcceleration,
    /// Inertial force F = m v̇_c.
    InertialForce,
    /// Inertial moment N about the centre of mass.
    InertialMoment,
    /// Force f on the body from its parent.
    Force,
    /// Moment n on the body from its parent, about the frame's origin.
    Moment,
    /// The joint torque τ.
    Torque,
}

/// One printed line: a quantity's component of one body (0 is the base, 1 the first joint's).
#[derive(Clone, Copy, Debug)]
pub struct Line {
    /// What it is.
    pub quantity: Quantity,
    /// Whose: 0 for the base, k + 1 for joint k's body.
    pub body: usize,
    /// The component x, y, z (0, 1, 2), or none for a torque.
    pub axis: Option<usize>,
    /// Its value, over the symbols of the lines before it.
    pub value: Id,
}

/// The lines, and the symbol each one's value goes by in the lines after it.
struct Lines<'g> {
    g: &'g mut Graph,
    first: u16,
    out: Vec<Line>,
}

impl Lines<'_> {
    /// Adds a vector's three lines; returns what later lines read: the symbols, or the values
    /// themselves where they are constants (an exact zero stays a zero).
    fn vector(&mut self, quantity: Quantity, body: usize, value: V3) -> V3 {
        std::array::from_fn(|a| {
            let v = value[a];
            let at = self.first as usize + self.out.len();
            self.out.push(Line { quantity, body, axis: Some(a), value: v });
            if self.g.as_const(v).is_some() {
                v
            } else {
                self.g.var(Var::Param(u16::try_from(at).expect("fewer than 65536 lines")))
            }
        })
    }
}

fn sum3(g: &mut Graph, parts: &[V3]) -> V3 {
    std::array::from_fn(|a| {
        let terms: Vec<Id> = parts.iter().map(|p| p[a]).collect();
        g.sum(terms)
    })
}

impl Model {
    /// The recursive Newton-Euler algorithm as lines (see the [module](self)), the value of
    /// line k going by `Var::Param(first + k)` in the lines after it. Joints are bodies in
    /// the file's order; a robot with mimic joints is refused (its bodies are not its
    /// coordinates).
    pub fn newton_euler_recursion(&mut self, first: u16) -> Result<Vec<Line>, String> {
        if self.coupled() {
            return Err("--newton-euler prints robots without <mimic> joints: a mimic joint's body moves with another joint's coordinate".into());
        }
        let f = self.frames();
        let friction = self.passive_at_joints();
        let (kinds, topology) = (self.input.kinds.clone(), self.input.topology.clone());
        let (bodies, rotor, gravity) = (self.input.bodies.clone(), self.input.rotor.clone(), self.input.gravity);
        let n = kinds.len();
        let mut l = Lines { g: &mut self.graph, first, out: Vec::new() };
        let zero = l.g.zero();
        let base_acc: V3 = gravity.map(|v| l.g.neg(v));
        let vd0 = l.vector(Quantity::Acceleration, 0, base_acc);
        let mut w: Vec<V3> = Vec::with_capacity(n);
        let mut wd: Vec<V3> = Vec::with_capacity(n);
        let mut vd: Vec<V3> = Vec::with_capacity(n);
        let mut force: Vec<V3> = Vec::with_capacity(n);
        let mut moment: Vec<V3> = Vec::with_capacity(n);
        for k in 0..n {
            let (wp, wdp, vdp) = match topology.parent(k) {
                Some(p) => (w[p], wd[p], vd[p]),
                None => ([zero; 3], [zero; 3], vd0),
            };
            let t = &f.steps[k];
            let p: V3 = [t[0][3], t[1][3], t[2][3]];
            let (qd, qdd) = (l.g.var(Var::Qd(k as u8)), l.g.var(Var::Qdd(k as u8)));
            let w_in = rotate(l.g, t, &wp, true);
            let wd_in = rotate(l.g, t, &wdp, true);
            // The parent's acceleration at this frame's origin, in this frame.
            let at_p = {
                let a = cross(l.g, &wdp, &p);
                let wp_p = cross(l.g, &wp, &p);
                let b = cross(l.g, &wp, &wp_p);
                sum3(l.g, &[a, b, vdp])
            };
            let mut vd_k = rotate(l.g, t, &at_p, true);
            let (w_k, wd_k) = match kinds[k] {
                JointKind::Revolute => {
                    let w_k = [w_in[0], w_in[1], l.g.add(w_in[2], qd)];
                    // (R^T w_p) x q̇ z = (w_y q̇, -w_x q̇, 0)
                    let (a, b) = (l.g.mul(w_in[1], qd), l.g.mul(w_in[0], qd));
                    (w_k, [l.g.add(wd_in[0], a), l.g.sub(wd_in[1], b), l.g.add(wd_in[2], qdd)])
                }
                JointKind::Prismatic => {
                    // + 2 ω × q̇ z + q̈ z = (2 w_y q̇, -2 w_x q̇, q̈)
                    let (a, b) = (l.g.mul(w_in[1], qd), l.g.mul(w_in[0], qd));
                    vd_k = [
                        l.g.linear([(vd_k[0], 1.0), (a, 2.0)], 0.0),
                        l.g.linear([(vd_k[1], 1.0), (b, -2.0)], 0.0),
                        l.g.add(vd_k[2], qdd),
                    ];
                    (w_in, wd_in)
                }
            };
            let body = k + 1;
            let w_k = l.vector(Quantity::AngularVelocity, body, w_k);
            let wd_k = l.vector(Quantity::AngularAcceleration, body, wd_k);
            let vd_k = l.vector(Quantity::Acceleration, body, vd_k);
            let BodyInertia { mass, com, inertia } = bodies[k];
            let vdc = {
                let a = cross(l.g, &wd_k, &com);
                let wc = cross(l.g, &w_k, &com);
                let b = cross(l.g, &w_k, &wc);
                sum3(l.g, &[a, b, vd_k])
            };
            let vdc = l.vector(Quantity::ComAcceleration, body, vdc);
            let big_f: V3 = vdc.map(|v| l.g.mul(mass, v));
            let big_f = l.vector(Quantity::InertialForce, body, big_f);
            let big_n = {
                let iwd = mat_times(l.g, &inertia, &wd_k);
                let iw = mat_times(l.g, &inertia, &w_k);
                let wiw = cross(l.g, &w_k, &iw);
                sum3(l.g, &[iwd, wiw])
            };
            let big_n = l.vector(Quantity::InertialMoment, body, big_n);
            w.push(w_k);
            wd.push(wd_k);
            vd.push(vd_k);
            force.push(big_f);
            moment.push(big_n);
        }
        // Inward: each body's f and n from its own F and N and its children's f and n.
        let mut f_sym: Vec<Option<V3>> = vec![None; n];
        let mut n_sym: Vec<Option<V3>> = vec![None; n];
        for k in (0..n).rev() {
            let mut fs = vec![force[k]];
            let c_f = cross(l.g, &bodies[k].com, &force[k]);
            let mut ns = vec![moment[k], c_f];
            for &c in topology.children(k) {
                let tc = &f.steps[c];
                let (fc, nc) = (f_sym[c].expect("children first"), n_sym[c].expect("children first"));
                let rf = rotate(l.g, tc, &fc, false);
                let rn = rotate(l.g, tc, &nc, false);
                let pc: V3 = [tc[0][3], tc[1][3], tc[2][3]];
                let prf = cross(l.g, &pc, &rf);
                fs.push(rf);
                ns.push(rn);
                ns.push(prf);
            }
            let fk = sum3(l.g, &fs);
            let nk = sum3(l.g, &ns);
            f_sym[k] = Some(l.vector(Quantity::Force, k + 1, fk));
            n_sym[k] = Some(l.vector(Quantity::Moment, k + 1, nk));
        }
        for k in 0..n {
            let along = match kinds[k] {
                JointKind::Revolute => n_sym[k].expect("every body")[2],
                JointKind::Prismatic => f_sym[k].expect("every body")[2],
            };
            let qdd = l.g.var(Var::Qdd(k as u8));
            let inertial = l.g.mul(rotor[k], qdd);
            let tau = l.g.sum([along, inertial, friction[k]]);
            l.out.push(Line { quantity: Quantity::Torque, body: k + 1, axis: None, value: tau });
        }
        Ok(l.out)
    }
}
