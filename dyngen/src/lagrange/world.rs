//! What the world sees of the tree: the named frames' poses, Jacobians and drifts in world
//! axes. On a fixed base the world is the base frame; a moving root places the base frame in
//! the world by its pose ([`Root::orientation`](super::root::Root::orientation)), the orientation R an input (`Var::Rotation`) and the
//! origin the root's first positions.

use super::Model;
use super::kinematics::{SMat, V3, add, cross};
use super::spatial;
use super::types::Matrix;
use crate::sym::{Graph, Id, Mode, Var};

impl Model {
    /// The base's orientation R (base to world) as the inputs `Var::Rotation`, `[row][col]`: a
    /// moving root's.
    pub(super) fn rotation(&mut self) -> [[Id; 3]; 3] {
        self.input.root.orientation(&mut self.graph).expect("a moving root has an orientation")
    }

    /// `R x`, in the graph's current mode.
    pub(super) fn to_world(g: &mut Graph, r: &[[Id; 3]; 3], x: &V3) -> V3 {
        std::array::from_fn(|a| {
            let terms: Vec<Id> = (0..3).map(|b| g.mul(r[a][b], x[b])).collect();
            g.sum(terms)
        })
    }

    /// Each named frame's pose in the world, `[frame]` of `[row][col]`: `[R R_f, x + R p_f]` for
    /// the frame's pose `(R_f, p_f)` in the base frame.
    pub fn world_frame_poses(&mut self) -> Vec<SMat> {
        let poses = self.frame_poses();
        let Some(r) = self.input.root.orientation(&mut self.graph) else { return poses };
        let x = self.input.root.position(&mut self.graph).expect("a moving root has a position");
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            poses
                .iter()
                .map(|t| {
                    let mut out = *t;
                    for col in 0..4 {
                        let v: V3 = [t[0][col], t[1][col], t[2][col]];
                        let w = Self::to_world(g, &r, &v);
                        for row in 0..3 {
                            out[row][col] = if col == 3 { g.add(w[row], x[row]) } else { w[row] };
                        }
                    }
                    out
                })
                .collect()
        })
    }

    /// Each named frame's Jacobian at its origin, `[frame]` of `[row][coordinate]`, rows
    /// `[v, w]` in world axes (Pinocchio's LOCAL_WORLD_ALIGNED): the frame's origin moves
    /// with `R (v + w x p + J_v qd)` and turns with `R (w + J_w qd)`, for its origin p and its
    /// Jacobian J in the base frame.
    pub fn world_frame_jacobians(&mut self) -> Vec<Matrix> {
        let (poses, jacobians) = (self.frame_poses(), self.frame_jacobians());
        let Some(r) = self.input.root.orientation(&mut self.graph) else { return jacobians };
        let (nv, root) = (self.dof, &self.input.root);
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            poses
                .iter()
                .zip(&jacobians)
                .map(|(t, j)| {
                    let p: V3 = [t[0][3], t[1][3], t[2][3]];
                    let axes = root.axes(g);
                    let columns: Vec<[Id; 6]> = (0..nv)
                        .map(|c| {
                            // A root's axis moves the frame's origin by `v + w x p`.
                            let (lin, ang): (V3, V3) = match axes.get(c) {
                                Some(e) => {
                                    let wp = cross(g, &e.w, &p);
                                    (add(g, &e.v, &wp), e.w)
                                }
                                None => ([j[0][c], j[1][c], j[2][c]], [j[3][c], j[4][c], j[5][c]]),
                            };
                            let (l, a) = (Self::to_world(g, &r, &lin), Self::to_world(g, &r, &ang));
                            [l[0], l[1], l[2], a[0], a[1], a[2]]
                        })
                        .collect();
                    (0..6).map(|row| columns.iter().map(|col| col[row]).collect()).collect()
                })
                .collect()
        })
    }

    /// Each named frame's classical acceleration at zero acceleration, `[frame]` of
    /// `[a, dw]` (`J̇ qd`, Pinocchio's `getFrameClassicalAcceleration` in LOCAL_WORLD_ALIGNED
    /// at a = 0): in base axes on a fixed base, `[p̈, ẇ_rel]`; on a floating base in world axes,
    /// with `u = v + w x p + ṗ` the origin's velocity in base axes, `R (w x u + w x ṗ + p̈)` and
    /// `R (w x w_rel + ẇ_rel)`. Here p is the frame's origin in the base frame, and ṗ, p̈, w_rel
    /// and ẇ_rel its motion relative to the base at the joints' rates (the second rates at zero
    /// joint acceleration).
    pub fn frame_drifts(&mut self) -> Vec<Vec<Id>> {
        let (poses, jacobians) = (self.frame_poses(), self.frame_jacobians());
        let qd = self.qd();
        let (first, root) = (self.root_nv(), self.input.root.clone());
        let r = root.orientation(&mut self.graph).unwrap_or_else(|| {
            let (zero, one) = (self.graph.zero(), self.graph.one());
            std::array::from_fn(|a| std::array::from_fn(|b| if a == b { one } else { zero }))
        });
        let nv = self.dof;
        let mut out = Vec::new();
        for (t, j) in poses.iter().zip(&jacobians) {
            let p: V3 = [t[0][3], t[1][3], t[2][3]];
            // The relative motion: J qd over the joints' columns, then its rate.
            let rel: [Id; 6] = self.graph.in_mode(Mode::RECURSIVE, |g| {
                std::array::from_fn(|row| {
                    let terms: Vec<Id> = (first..nv).map(|c| g.mul(j[row][c], qd[c])).collect();
                    g.sum(terms)
                })
            });
            let rates: [Id; 6] = std::array::from_fn(|row| self.graph.rate(rel[row]));
            let drift = self.graph.in_mode(Mode::RECURSIVE, |g| {
                let spatial::Motion { w, v } = root.motion_of(g, &qd);
                let (pd, w_rel): (V3, V3) = ([rel[0], rel[1], rel[2]], [rel[3], rel[4], rel[5]]);
                let (pdd, dw_rel): (V3, V3) = ([rates[0], rates[1], rates[2]], [rates[3], rates[4], rates[5]]);
                let wp = cross(g, &w, &p);
                let vw = add(g, &v, &wp);
                let u = add(g, &vw, &pd);
                let wu = cross(g, &w, &u);
                let wpd = cross(g, &w, &pd);
                let both = add(g, &wu, &wpd);
                let lin = add(g, &both, &pdd);
                let ww = cross(g, &w, &w_rel);
                let ang = add(g, &ww, &dw_rel);
                let (l, a) = (Self::to_world(g, &r, &lin), Self::to_world(g, &r, &ang));
                vec![l[0], l[1], l[2], a[0], a[1], a[2]]
            });
            out.push(drift);
        }
        out
    }

    /// The rows per named frame of the frame derivatives: the linear three, or all six when a
    /// frame holds a surface contact ([`super::Description::surfaces`]).
    pub(super) fn frame_rows(&self) -> usize {
        if self.description.surfaces.contains(&true) { 6 } else { 3 }
    }

    /// Each named frame's first [`Model::frame_rows`] rows of its Jacobian in world axes times
    /// `x`, plus the same rows of `drifts` when they are given, frame after frame: the twists
    /// `J qd`, or the classical accelerations `J qdd + drift`.
    pub(super) fn frame_rows_times(&mut self, x: &[Id], drifts: Option<&[Vec<Id>]>) -> Vec<Id> {
        let (jacobians, rows) = (self.world_frame_jacobians(), self.frame_rows());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let mut out = Vec::with_capacity(jacobians.len() * rows);
            for (f, j) in jacobians.iter().enumerate() {
                for row in 0..rows {
                    let mut terms: Vec<Id> = x.iter().enumerate().map(|(c, &v)| g.mul(j[row][c], v)).collect();
                    terms.extend(drifts.map(|d| d[f][row]));
                    out.push(g.sum(terms));
                }
            }
            out
        })
    }

    /// d/dq, `[row][coordinate]`, of world vectors given three rows at a time (each frame's
    /// linear, then angular, rows of [`Model::frame_rows`]). On a floating base, a turn
    /// `R exp([e_a]x)` of the base turns each world vector: its column 3 + a is `r_a x` the
    /// vector, r_a column a of R (the base's position moves none of them).
    pub(super) fn world_vectors_dq(&mut self, vectors: &[Id]) -> Matrix {
        let (n, r) = (self.dof, self.input.root.orientation(&mut self.graph));
        let mut dq = super::derivatives::q_jacobian(&mut self.graph, vectors, n);
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            if let Some(r) = r {
                for (k, rows) in dq.chunks_mut(3).enumerate() {
                    let vector: V3 = std::array::from_fn(|row| vectors[3 * k + row]);
                    for a in 0..3 {
                        let turned = cross(g, &[r[0][a], r[1][a], r[2][a]], &vector);
                        for (row, x) in rows.iter_mut().zip(turned) {
                            row[3 + a] = x;
                        }
                    }
                }
            }
            dq
        })
    }

    /// The orientation's columns of `dq`, the q-derivatives of torques under wrenches fixed in
    /// world axes (`Var::Wrench`), on a floating base (a fixed base's `dq` is returned as it
    /// is): a turn `R exp([e_a]x)` of the base moves the torques through gravity, when the
    /// torques hold it ([`super::root::Root::orientation_columns`]), and through the
    /// Jacobians' axes, `J_w^T (r_a x w)` per force and torque, with `r_a` column a of R.
    pub(super) fn external_orientation_columns(&mut self, mut dq: Matrix, gravity: bool) -> Matrix {
        let Some(r) = self.input.root.orientation(&mut self.graph) else { return dq };
        let (mass, jacobians) = (self.mass_matrix_crba(), self.world_frame_jacobians());
        let zero = self.graph.zero();
        let g_b = if gravity { self.input.gravity } else { [zero; 3] };
        self.input.root.orientation_columns(&mut self.graph, &mut dq, &mass, &g_b);
        let n = self.dof;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            for a in 0..3 {
                let axis: V3 = [r[0][a], r[1][a], r[2][a]];
                let mut extra = vec![Vec::new(); n];
                for (f, j) in jacobians.iter().enumerate() {
                    let f = u8::try_from(f).expect("at most 254 frames");
                    let w: [Id; 6] = std::array::from_fn(|k| g.var(Var::Wrench(f, k as u8)));
                    let (force, torque) = (cross(g, &axis, &[w[0], w[1], w[2]]), cross(g, &axis, &[w[3], w[4], w[5]]));
                    let u = [force[0], force[1], force[2], torque[0], torque[1], torque[2]];
                    for (i, terms) in extra.iter_mut().enumerate() {
                        for row in (0..6).filter(|&row| j[row][i] != zero) {
                            terms.push(g.mul(j[row][i], u[row]));
                        }
                    }
                }
                for (row, terms) in dq.iter_mut().zip(extra) {
                    let column = 3 + a;
                    let mut all = terms;
                    all.push(row[column]);
                    row[column] = g.sum(all);
                }
            }
        });
        dq
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::BRANCHED;
    use crate::sym::{Env, Evaluator, Var};

    /// The frames' drifts are `J̇ qd`: against the Jacobians differenced along the motion, on the
    /// spatial tree (unaligned axes, a prismatic joint, branches off branches); and on a fixed
    /// base the world's frames are the base frame's, the same expressions.
    #[test]
    fn the_drifts_are_the_jacobians_rates() {
        let robot = crate::parse(BRANCHED, "robot.toml").unwrap();
        let mut m = crate::Model::new(&robot);
        assert!(!robot.frames.is_empty(), "a tree names its leaves");
        assert_eq!(m.world_frame_poses(), m.frame_poses());
        assert_eq!(m.world_frame_jacobians(), m.frame_jacobians());
        let jacobians: Vec<_> = m.frame_jacobians().into_iter().flatten().flatten().collect();
        let drifts: Vec<_> = m.frame_drifts().into_iter().flatten().collect();
        let n = m.dof;
        let q: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9 + 0.2).sin()).collect();
        let qd: Vec<f64> = (0..n).map(|i| (i as f64 * 1.7 + 0.5).cos()).collect();
        let h = 1e-6;
        let at = |s: f64| -> Vec<f64> {
            let moved: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + s * b).collect();
            Evaluator::new(&m.graph, &jacobians).eval(&m.graph, &Env::positions(&moved))
        };
        let (ahead, behind) = (at(h), at(-h));
        let rate: Vec<f64> = ahead.iter().zip(&behind).map(|(a, b)| (a - b) / (2.0 * h)).collect();
        let ours = Evaluator::new(&m.graph, &drifts).eval(&m.graph, &Env { q: &q, qd: &qd, ..Env::default() });
        for (f, drift) in ours.chunks(6).enumerate() {
            for (row, &d) in drift.iter().enumerate() {
                let j_dot_qd: f64 = (0..n).map(|c| rate[(f * 6 + row) * n + c] * qd[c]).sum();
                assert!((d - j_dot_qd).abs() < 1e-7, "frame {f} row {row}: {d} vs {j_dot_qd}");
            }
        }
    }

    /// On a free flyer each frame's world pose is the base's pose times its pose in the base
    /// frame, `[R R_f, x + R p_f]`.
    #[test]
    fn a_floating_frames_world_pose_is_the_bases_times_its_own() {
        let body = "[base]\nmass = 3.0\ncom = [0, 0, 0]\ninertia = { xx = 0.04, yy = 0.05, zz = 0.06 }\n\n[[joints]]";
        let src = BRANCHED.replacen("[[joints]]", body, 1).replacen(
            "dh = \"modified\"",
            "dh = \"modified\"\nfloating_base = true",
            1,
        );
        let mut m = crate::Model::floating(&crate::parse(&src, "robot.toml").unwrap());
        let world: Vec<_> = m.world_frame_poses().into_iter().flatten().flatten().collect();
        let local: Vec<_> = m.frame_poses().into_iter().flatten().flatten().collect();
        // A rotation about a unit axis, and a position.
        let (c, s) = (0.7f64.cos(), 0.7f64.sin());
        let u = [0.48, 0.6, 0.64];
        let rotation: Vec<f64> = (0..9)
            .map(|k| {
                let (r, col) = (k / 3, k % 3);
                let cross = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]][r][col];
                let identity = if r == col { 1.0 } else { 0.0 };
                c * identity + s * cross + (1.0 - c) * u[r] * u[col]
            })
            .collect();
        let mut q = vec![0.3, -1.2, 0.8, 0.0, 0.0, 0.0];
        q.extend((6..m.dof).map(|i| (i as f64).sin()));
        let env = Env { q: &q, rotation: &rotation, ..Env::default() };
        let world = Evaluator::new(&m.graph, &world).eval(&m.graph, &env);
        let local = Evaluator::new(&m.graph, &local).eval(&m.graph, &env);
        assert_eq!(m.graph.var(Var::Q(0)), m.input.root.position(&mut m.graph).unwrap()[0]);
        for (w, t) in world.chunks(16).zip(local.chunks(16)) {
            for r in 0..3 {
                for col in 0..4 {
                    let turned: f64 = (0..3).map(|k| rotation[3 * r + k] * t[4 * k + col]).sum();
                    let want = if col == 3 { turned + q[r] } else { turned };
                    assert!((w[4 * r + col] - want).abs() < 1e-12, "{w:?} vs {t:?}");
                }
            }
        }
    }
}
