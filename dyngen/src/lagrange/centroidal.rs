//! The centroidal quantities of a floating base: the centre of mass and its Jacobian, Orin's
//! centroidal momentum matrix A_G and its drift.

use super::kinematics::{V3, add, cross};
use super::mass::whole_robot;
use super::root::FREE_FLYER_NV;
use super::types::Matrix;
use super::{Model, spatial};
use crate::sym::{Graph, Id, Mode, Var};

impl Model {
    /// The whole robot's centre of mass in the base frame, `sum_k m_k p_k / m`, the base
    /// body's included, and the total mass m (a constant of a numeric model).
    pub fn floating_com_in_base(&mut self) -> (V3, Id) {
        let f = self.frames();
        let base = self.base_body().0;
        let moments = self.input.moment.clone();
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let mut first: Vec<V3> = vec![[base[0][3], base[1][3], base[2][3]]];
            let mut masses = vec![base[3][3]];
            for (k, moment) in moments.iter().enumerate() {
                let p = super::kinematics::mul_vec(g, &f.base[k], moment);
                first.push([p[0], p[1], p[2]]);
                masses.push(moment[3]);
            }
            let total = super::mass::total_mass_of(g, masses);
            let inverse = g.inv(total);
            let c = std::array::from_fn(|a| {
                let sum = g.sum(first.iter().map(|p| p[a]));
                g.mul(sum, inverse)
            });
            (c, total)
        })
    }

    /// The centre of mass in the world, `x + R c_b`.
    pub fn floating_center_of_mass(&mut self) -> Vec<Id> {
        let (c, _) = self.floating_com_in_base();
        let r = self.rotation();
        let x: V3 = std::array::from_fn(|a| self.graph.var(Var::Q(a as u8)));
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let rc = Self::to_world(g, &r, &c);
            add(g, &x, &rc).to_vec()
        })
    }

    /// The Jacobian of the centre of mass, `[row][coordinate]` in world axes: the CoM moves
    /// with `R (v + w x c_b + dc_b/dq qd)`, so the base's columns are `R` and `-R [c_b]x`.
    pub fn floating_com_jacobian(&mut self) -> Matrix {
        let (c, _) = self.floating_com_in_base();
        let nv = self.dof;
        let joints: Vec<V3> =
            (FREE_FLYER_NV..nv).map(|j| std::array::from_fn(|a| self.graph.diff(c[a], j as u8))).collect();
        let r = self.rotation();
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let mut columns: Vec<V3> = Vec::with_capacity(nv);
            for a in 0..3 {
                columns.push([r[0][a], r[1][a], r[2][a]]);
            }
            for a in 0..3 {
                // R (e_a x c_b).
                let mut e = [g.zero(); 3];
                e[a] = g.one();
                let ec = cross(g, &e, &c);
                columns.push(Self::to_world(g, &r, &ec));
            }
            for d in &joints {
                columns.push(Self::to_world(g, &r, d));
            }
            (0..3).map(|row| columns.iter().map(|col| col[row]).collect()).collect()
        })
    }

    /// Orin's centroidal momentum matrix A_G, `[row][coordinate]`: the momentum about the
    /// centre of mass in world axes, linear first (Pinocchio's `computeCentroidalMap`).
    ///
    /// The composite-rigid-body pass's composites, without carrying each joint's momentum
    /// down the tree as M does: joint k's column is its composite's unit momentum `[f, n]`
    /// (about k's origin, in k's axes) turned to the world once,
    /// `[E_k f, E_k n + (p_k - R c) x E_k f]`, with `E_k` k's orientation in the world and `p_k`
    /// its origin's offset from the base's in world axes, both carried out from the base
    /// (`E = R`, `p = 0`) one step per joint. The centre of mass c is subtracted last, as its
    /// own cross product: it needs the whole robot's composite, and with it inside `p_k` every
    /// column waited for that (solo12's A_G took 304-330 ns where it takes 250-255, in 1376
    /// operations where it takes 1532). The base's columns are the whole robot's: `[m R, 0]`
    /// for its linear velocity and `[-R [h]x, R I_G]` for its angular velocity, with `h = m c`
    /// and I_G the rotational inertia about the centre of mass.
    pub fn floating_centroidal_momentum_matrix(&mut self) -> Matrix {
        let base_pseudo = self.base_body();
        let f = self.frames();
        let r = self.rotation();
        let i = &self.input;
        let n = i.kinds.len();
        let (base, joints) = self.graph.in_mode(Mode::RECURSIVE, |g| {
            let composite = super::mass::composites(g, &i.topology, &f.steps, &i.pseudo);
            let whole = whole_robot(g, &i.topology, &f.steps, &composite, &base_pseudo, &i.pseudo);
            let j = &whole.0;
            let (mass, h): (Id, V3) = (j[3][3], [j[0][3], j[1][3], j[2][3]]);
            let inverse = g.inv(mass);
            let c: V3 = h.map(|x| g.mul(x, inverse));
            let zero = g.zero();
            let mut base: Vec<[Id; 6]> = Vec::with_capacity(FREE_FLYER_NV);
            for a in 0..3 {
                let l: V3 = std::array::from_fn(|row| g.mul(mass, r[row][a]));
                base.push([l[0], l[1], l[2], zero, zero, zero]);
            }
            // The whole robot about its centre of mass: Sigma less `h c^T`, mass and h unread.
            let mut about_centre = whole.clone();
            for a in 0..3 {
                for b in a..3 {
                    let hc = g.mul(h[a], c[b]);
                    about_centre.0[a][b] = g.sub(j[a][b], hc);
                    about_centre.0[b][a] = about_centre.0[a][b];
                }
            }
            let inertia = spatial::rotational_inertia(g, &about_centre);
            for a in 0..3 {
                let mut e = [zero; 3];
                e[a] = g.one();
                let eh = cross(g, &e, &h);
                let l = super::kinematics::mat_times(g, &r, &eh);
                let column: V3 = std::array::from_fn(|row| inertia[row][a]);
                let hg = super::kinematics::mat_times(g, &r, &column);
                base.push([l[0], l[1], l[2], hg[0], hg[1], hg[2]]);
            }
            let rc = super::kinematics::mat_times(g, &r, &c);
            let mut orientation: Vec<[V3; 3]> = Vec::with_capacity(n);
            let mut offset: Vec<V3> = Vec::with_capacity(n);
            let mut joints: Vec<[Id; 6]> = Vec::with_capacity(n);
            for k in 0..n {
                let (ep, dp) = match i.topology.parent(k) {
                    Some(p) => (orientation[p], offset[p]),
                    None => (r, [zero; 3]),
                };
                let step = &f.steps[k];
                // E_k = E_parent R_step, column by column.
                let columns: [V3; 3] = std::array::from_fn(|col| {
                    super::kinematics::mat_times(g, &ep, &[step[0][col], step[1][col], step[2][col]])
                });
                let ek: [V3; 3] = std::array::from_fn(|row| std::array::from_fn(|col| columns[col][row]));
                let moved = super::kinematics::mat_times(g, &ep, &spatial::origin(step));
                let dk = add(g, &dp, &moved);
                let unit = spatial::unit_momentum(g, i.kinds[k], &composite[k]);
                let fw = super::kinematics::mat_times(g, &ek, &unit.f);
                let nk = super::kinematics::mat_times(g, &ek, &unit.n);
                // About the base origin, then the centre of mass: `E_k n + p_k x f - R c x f`.
                let arm = cross(g, &dk, &fw);
                let at_base = add(g, &nk, &arm);
                let shift = cross(g, &rc, &fw);
                let nw: V3 = std::array::from_fn(|a| g.sub(at_base[a], shift[a]));
                joints.push([fw[0], fw[1], fw[2], nw[0], nw[1], nw[2]]);
                orientation.push(ek);
                offset.push(dk);
            }
            (base, joints)
        });
        let nv = self.dof;
        let mut out = vec![vec![self.graph.zero(); nv]; 6];
        for (c, column) in base.iter().enumerate() {
            for row in 0..6 {
                out[row][c] = column[row];
            }
        }
        for (row, line) in out.iter_mut().enumerate() {
            let per_body: Vec<Id> = joints.iter().map(|column| column[row]).collect();
            let projected = self.project(per_body);
            line[FREE_FLYER_NV..nv].copy_from_slice(&projected[FREE_FLYER_NV..nv]);
        }
        out
    }

    /// [`Model::floating_centroidal_momentum_matrix`] from M's base rows, the momentum `[L, H_o]`
    /// about the base origin in base axes: `H_G = H_o - c_b x L`, and both turn to the world by
    /// R. Fewer operations than the composites turned to the world where the legs are shallow
    /// (solo12's).
    pub fn floating_centroidal_momentum_matrix_from_mass_matrix(&mut self) -> Matrix {
        let m = self.mass_matrix_crba();
        let r = self.rotation();
        let nv = self.dof;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            // The centre of mass from M's base block, the whole robot's composite inertia about
            // the base origin: its linear-angular block is `-m [c]x`, so `m c` is
            // `(M[1][5], M[2][3], M[0][4])`, and M[0][0] the total mass (a constant).
            let inverse = g.inv(m[0][0]);
            let c: V3 = [m[1][5], m[2][3], m[0][4]].map(|x| g.mul(x, inverse));
            let columns: Vec<[Id; 6]> = (0..nv)
                .map(|j| {
                    let (l, h): (V3, V3) = ([m[0][j], m[1][j], m[2][j]], [m[3][j], m[4][j], m[5][j]]);
                    Self::centroidal(g, &r, &c, &l, &h)
                })
                .collect();
            (0..6).map(|row| columns.iter().map(|col| col[row]).collect()).collect()
        })
    }

    /// `[R l, R (h - c x l)]`: a wrench or momentum `[l, h]` about the base origin in base axes,
    /// taken to the centre of mass `c` in world axes.
    fn centroidal(g: &mut Graph, r: &[[Id; 3]; 3], c: &V3, l: &V3, h: &V3) -> [Id; 6] {
        let cl = cross(g, c, l);
        let hg: V3 = std::array::from_fn(|a| g.sub(h[a], cl[a]));
        let (lw, hw) = (Self::to_world(g, r, l), Self::to_world(g, r, &hg));
        [lw[0], lw[1], lw[2], hw[0], hw[1], hw[2]]
    }

    /// `dA_G/dt v`, the rate of the centroidal momentum at zero acceleration (Pinocchio's
    /// `dhg` at a = 0): the wrench the pass needs at a = 0 without gravity is the momentum's
    /// rate about the base origin, taken to the centre of mass as A_G's columns are.
    pub fn floating_centroidal_momentum_drift(&mut self) -> Vec<Id> {
        let qd = self.qd();
        let zeros = vec![self.graph.zero(); self.dof];
        let w = self.rnea(&qd, &zeros, false);
        let (c, _) = self.floating_com_in_base();
        let r = self.rotation();
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let (f, n): (V3, V3) = ([w[0], w[1], w[2]], [w[3], w[4], w[5]]);
            Self::centroidal(g, &r, &c, &f, &n).to_vec()
        })
    }
}
