//! The tree's root joint: what joins the base body to the world, one joint model among the
//! tree's (Pinocchio's `JointModelFreeFlyer`, spatial_v2's `floatingBaseJoint`).
//!
//! Every stage is written once over the tree and asks the root for its part: its coordinates
//! (`nv` velocities at the head of the coordinates, `nq` positions), the base body's motion in
//! its own frame for given coordinate rates, the base body (none for a fixed base), and the
//! rows of the root's coordinates in a wrench. A fixed base has no coordinates: the world at
//! rest, accelerating with -g. The free flyer has six velocities, `[v, w]` of the base frame in
//! its own axes (linear first, as Pinocchio's), and seven positions (the base's origin and a
//! unit quaternion); its orientation enters the dynamics only through gravity in the base
//! frame, `Var::Gravity`.
//!
//! A new multi-DOF joint (the spherical joint next) is a new variant here, with its own `nq`,
//! `nv`, motion and axes; the stages do not change.

use super::kinematics::{SSym, V3};
use super::newton_euler::{BodyMotion, base_motion, resting};
use super::spatial::{self, Force, Motion};
use crate::sym::{Graph, Id, Mode, Var};

/// The free flyer's velocity coordinates: six (linear, then angular).
pub const FREE_FLYER_NV: usize = 6;

/// The root joint.
#[derive(Clone, Debug)]
pub enum Root {
    /// A fixed base: no coordinates.
    Fixed,
    /// Pinocchio's free flyer, six velocities and seven positions, carrying the base body:
    /// its pseudo-inertia in the base frame (the root link with the links welded to it).
    FreeFlyer {
        /// The base body's pseudo-inertia.
        body: SSym,
    },
}

impl Root {
    /// Its velocity coordinates, at the head of the model's.
    pub fn nv(&self) -> usize {
        match self {
            Root::Fixed => 0,
            Root::FreeFlyer { .. } => FREE_FLYER_NV,
        }
    }

    /// Its position coordinates: the origin and a unit quaternion for the free flyer.
    pub fn nq(&self) -> usize {
        match self {
            Root::Fixed => 0,
            Root::FreeFlyer { .. } => FREE_FLYER_NV + 1,
        }
    }

    /// Whether the base moves (a free flyer).
    pub fn moves(&self) -> bool {
        self.nv() > 0
    }

    /// The base body the root carries, when it carries one.
    pub fn body(&self) -> Option<&SSym> {
        match self {
            Root::Fixed => None,
            Root::FreeFlyer { body } => Some(body),
        }
    }

    /// The base body's motion in its own frame for the coordinates' rates `qd` and `qdd` (the
    /// root's first), gravity folded in as an acceleration `-g` when it is given: a fixed base
    /// at rest, a free flyer with `w = ω`, `dw = ω̇` and `a = v̇ + ω × v - g`.
    pub fn motion(&self, g: &mut Graph, qd: &[Id], qdd: &[Id], gravity: Option<[Id; 3]>) -> BodyMotion {
        match self {
            Root::Fixed => resting(g, gravity),
            Root::FreeFlyer { .. } => base_motion(g, qd, qdd, gravity),
        }
    }

    /// Its motion subspace: the base's twist per unit rate of each of its coordinates.
    pub fn axes(&self, g: &Graph) -> Vec<Motion> {
        match self {
            Root::Fixed => Vec::new(),
            Root::FreeFlyer { .. } => spatial::base_axes(g).to_vec(),
        }
    }

    /// Its coordinates' share of a wrench on the base body: `S^T w`, which for the free
    /// flyer's unit axes is the wrench itself, `[f, n]`.
    pub fn rows(&self, w: &Force) -> Vec<Id> {
        match self {
            Root::Fixed => Vec::new(),
            Root::FreeFlyer { .. } => w.f.into_iter().chain(w.n).collect(),
        }
    }

    /// The base frame's orientation in the world, R (base to world, `[row][col]`), the inputs
    /// `Var::Rotation` (what the emitted code computes from the quaternion); none on a fixed
    /// base, whose frame is the world's.
    pub fn orientation(&self, g: &mut Graph) -> Option<[[Id; 3]; 3]> {
        self.moves().then(|| std::array::from_fn(|r| std::array::from_fn(|c| g.var(Var::Rotation((3 * r + c) as u8)))))
    }

    /// The base frame's origin in the world, the root's first three positions; none on a fixed
    /// base.
    pub fn position(&self, g: &mut Graph) -> Option<V3> {
        self.moves().then(|| std::array::from_fn(|a| g.var(Var::Q(a as u8))))
    }

    /// The root's motion for its coordinates' values `x` (the coordinates' rates, a twist, or
    /// their accelerations), `S x`: zero on a fixed base.
    pub fn motion_of(&self, g: &Graph, x: &[Id]) -> Motion {
        match self {
            Root::Fixed => Motion { w: [g.zero(); 3], v: [g.zero(); 3] },
            Root::FreeFlyer { .. } => Motion { w: [x[3], x[4], x[5]], v: [x[0], x[1], x[2]] },
        }
    }

    /// The root's coordinates' accelerations from `x`, its acceleration relative to gravity's
    /// (the articulated-body algorithm carries every body's acceleration less `(0, g)`): the
    /// free flyer's linear ones get gravity back.
    pub fn with_gravity(&self, g: &mut Graph, x: &[Id], gravity: &[Id; 3]) -> Vec<Id> {
        match self {
            Root::Fixed => Vec::new(),
            Root::FreeFlyer { .. } => (0..3).map(|a| g.add(x[a], gravity[a])).chain(x[3..].iter().copied()).collect(),
        }
    }

    /// dtau/dq's columns of the root's orientation, given the rest of dtau/dq (`dq`), M and
    /// gravity in the base frame: the free flyer's orientation enters tau only through
    /// `g_b = R^T g`, which a turn `δθ` of the base changes by `g_b x δθ`. Gravity enters the
    /// pass as the base's acceleration `-g_b`, so `dtau/dg_b` is minus M's linear base columns,
    /// and the turn's columns are `-M[.., 0..3] [g_b]x`. A fixed base has no such columns.
    pub fn orientation_columns(&self, g: &mut Graph, dq: &mut [Vec<Id>], m: &[Vec<Id>], gravity: &[Id; 3]) {
        if !self.moves() {
            return;
        }
        g.in_mode(Mode::RECURSIVE, |g| {
            for (i, row) in dq.iter_mut().enumerate() {
                for a in 0..3 {
                    // ([g_b]x)_{k a} = eps_{k b a} g_b: column a of the cross-product matrix.
                    let terms: Vec<(Id, f64)> = (0..3)
                        .filter_map(|k| {
                            let (b, sign) = match (k, a) {
                                (0, 1) => (2, -1.0),
                                (0, 2) => (1, 1.0),
                                (1, 0) => (2, 1.0),
                                (1, 2) => (0, -1.0),
                                (2, 0) => (1, -1.0),
                                (2, 1) => (0, 1.0),
                                _ => return None,
                            };
                            Some((g.mul(m[i][k], gravity[b]), -sign))
                        })
                        .collect();
                    row[3 + a] = g.linear(terms, 0.0);
                }
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{Env, Evaluator};

    fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    }

    fn times(m: [[f64; 3]; 3], x: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|r| (0..3).map(|c| m[r][c] * x[c]).sum())
    }

    #[test]
    fn a_fixed_base_has_no_coordinates_and_falls_with_gravity() {
        let mut g = Graph::new(Vec::new());
        let gravity = [g.constant(0.5), g.constant(-1.0), g.constant(-9.81)];
        let m = Root::Fixed.motion(&mut g, &[], &[], Some(gravity));
        let value = |id: Id| g.as_const(id).expect("a number");
        assert_eq!(m.a.map(value), [-0.5, 1.0, 9.81]);
        assert_eq!(m.w.map(value), [0.0; 3]);
        assert_eq!((Root::Fixed.nv(), Root::Fixed.nq(), Root::Fixed.moves()), (0, 0, false));
        assert!(Root::Fixed.axes(&g).is_empty() && Root::Fixed.body().is_none());
        assert!(Root::Fixed.orientation(&mut g).is_none() && Root::Fixed.position(&mut g).is_none());
    }

    /// One rigid body on a free flyer: the root's rows of the Newton-Euler pass are the wrench
    /// that moves it, `f = m (a_c - g)` and `n = I_c ω̇ + ω × I_c ω + c × f` about the base
    /// origin, with `a_c = v̇ + ω × v + ω̇ × c + ω × (ω × c)` the centre of mass's acceleration:
    /// computed here apart from the graph.
    #[test]
    fn the_free_flyer_carries_the_rigid_bodys_newton_euler_equations() {
        let src = "name = \"body\"\ndh = \"standard\"\ngravity = [0, 0, -9.81]\nfloating_base = true\n[base]\nmass = 2.5\ncom = [0.1, -0.2, 0.05]\ninertia = { xx = 0.3, yy = 0.4, zz = 0.5, xy = 0.01, xz = -0.02, yz = 0.03 }\n";
        let robot = crate::parse(src, "body.toml").unwrap();
        let mut model = crate::Model::floating(&robot);
        assert_eq!((model.dof, model.nq()), (6, 7));
        let qd: Vec<Id> = (0..6).map(|k| model.graph.var(Var::Qd(k))).collect();
        let qdd: Vec<Id> = (0..6).map(|k| model.graph.var(Var::Qdd(k))).collect();
        let tau = model.rnea(&qd, &qdd, true);
        let (m, c) = (2.5, [0.1, -0.2, 0.05]);
        let ic = [[0.3, 0.01, -0.02], [0.01, 0.4, 0.03], [-0.02, 0.03, 0.5]];
        for k in 0..3 {
            let wave = |i: usize| ((7 * i + 5 * k) as f64 * 0.41 + 0.3).sin();
            let (v, w) = ([wave(0), wave(1), wave(2)], [wave(3), wave(4), wave(5)]);
            let (dv, dw) = ([wave(6), wave(7), wave(8)], [wave(9), wave(10), wave(11)]);
            let gravity = [wave(12), wave(13), -9.81];
            let (rates, accelerations) = ([v, w].concat(), [dv, dw].concat());
            let env = Env { qd: &rates, qdd: &accelerations, gravity: &gravity, ..Env::default() };
            let ours = Evaluator::new(&model.graph, &tau).eval(&model.graph, &env);
            let add = |a: [f64; 3], b: [f64; 3]| -> [f64; 3] { std::array::from_fn(|r| a[r] + b[r]) };
            let a_origin = add(dv, cross(w, v));
            let a_c = add(add(a_origin, cross(dw, c)), cross(w, cross(w, c)));
            let f: [f64; 3] = std::array::from_fn(|r| m * (a_c[r] - gravity[r]));
            let n = add(add(times(ic, dw), cross(w, times(ic, w))), cross(c, f));
            let want = [f, n].concat();
            for (x, y) in ours.iter().zip(&want) {
                assert!((x - y).abs() < 1e-12 * y.abs().max(1.0), "{ours:?} vs {want:?}");
            }
        }
    }
}
