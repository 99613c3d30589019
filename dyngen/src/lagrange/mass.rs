//! D(q) in the lecture's trace form, through composite pseudo-inertias, and the kinetic energy
//! written on it.
//!
//! With `U_ji = Q_i Fr[i][j]` and `U_jk = Fr[i][k] Q_k Fr[k][j]` in `F_i` (i supporting k), the
//! cyclic trace regroups the sum over links into the composite pseudo-inertia of k's subtree:
//!
//! ```text
//! d_ik = sum_{j in sub(k)} Trace(U_jk J'_j U_ji^T) = Trace(Q_k Jc_k X_ik),
//! Jc_k = sum_{j in sub(k)} Fr[k][j] J'_j Fr[k][j]^T,   X_ik = A^T Q_i^T A with A = Fr[i][k],
//! ```
//!
//! and `d_ik = 0` exactly when neither joint supports the other. `Jc_k` depends on the joints
//! strictly below k and `X_ik` on those from i (excluded) to k: the dependency rule
//! ([`Topology::moves`]; on a chain `d_ik = f(q_{min(i,k)+1} .. q_N)`) holds by construction.
//!
//! The same D also comes from the composite-rigid-body recursion: the momentum `Jc_k S_k` of
//! k's subtree moving with joint k alone, carried joint by joint towards the base, gives
//! `d_ik` as its component along each joint i it passes. That form shares every carried
//! vector between the entries of a column, and costs about 30 multiplications per entry where
//! the geometry is general (the trace form's entries grow with the chain's length).

use super::frames::Frames;
use super::kinematics::{self, SMat, SSym, cross};
use super::root::Root;
use super::spatial::{self, along, force_to_parent, unit_momentum};
use super::types::Matrix;
use crate::robot::{JointKind, Topology};
use crate::sym::{Graph, Id, Mode};

/// How far products of sums are distributed while D is built: far enough for
/// `sin^2 + cos^2` to meet inside its entries (the derivatives built on D stay factored).
const D_EXPAND_LIMIT: usize = 2;

/// D(q) with the rotors' reflected inertia `rotor[i]` on the diagonal, full and symmetric
/// (`[i][k]` and `[k][i]` share one id). Canonical: its entries are printed, and the
/// dependency rule is read off them.
pub fn mass_matrix(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    frames: &Frames,
    pseudo: &[SSym],
    rotor: &[Id],
) -> Matrix {
    g.in_mode(Mode::CANONICAL.expanding(D_EXPAND_LIMIT), |g| {
        let n = kinds.len();
        let zero = g.zero();
        let composite = composites(g, topology, &frames.steps, pseudo);
        let mut d = vec![vec![zero; n]; n];
        for k in 0..n {
            // d_ik = 0 exactly unless i supports k.
            for i in topology.support(k) {
                let x = kinematics::q_in_frame(g, kinds[i], frames.fr(i, k));
                let mut entry = kinematics::trace_q_jx(g, kinds[k], &composite[k], &x);
                if i == k {
                    entry = g.add(entry, rotor[i]);
                }
                d[i][k] = entry;
                d[k][i] = entry;
            }
        }
        d
    })
}

/// `K = qd^T D qd / 2`.
pub fn kinetic_energy(g: &mut Graph, d: &Matrix, qd: &[Id]) -> Id {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = qd.len();
        let mut terms = Vec::new();
        for i in 0..n {
            for k in i..n {
                let t = g.product([d[i][k], qd[i], qd[k]]);
                terms.push((t, if i == k { 0.5 } else { 1.0 }));
            }
        }
        g.linear(terms, 0.0)
    })
}

/// The composite pseudo-inertia of the links in k's subtree, in `F_k`, for every k, in the
/// graph's mode.
pub(super) fn composites(g: &mut Graph, topology: &Topology, steps: &[SMat], pseudo: &[SSym]) -> Vec<SSym> {
    let n = pseudo.len();
    let mut composite: Vec<SSym> = vec![SSym::zero(g); n];
    for k in (0..n).rev() {
        let mut total = pseudo[k].clone();
        for &c in topology.children(k) {
            let moved = kinematics::congruence(g, &steps[c], &composite[c]);
            total = total.add(g, &moved);
        }
        composite[k] = total;
    }
    composite
}

/// The whole robot's mass: the base body's, then each link's in order, one sum for every output
/// that reads it. Summed up the tree as the composites are, a numeric model's total came out a
/// bit away from the centre of mass's for some masses (the floating Talos's with one link at
/// 3.02437 kg, not at 3.02436): the module then held the mass, or `1/m`, as two constants where
/// it had held one, and the renumbering changed the tokens of every function after them, so a
/// mass edit rebuilt the whole module instead of its constants.
pub(super) fn total_mass(g: &mut Graph, base: &SSym, pseudo: &[SSym]) -> Id {
    total_mass_of(g, std::iter::once(base).chain(pseudo).map(|p| p.0[3][3]).collect())
}

/// [`total_mass`] from the masses, the base body's first.
pub(super) fn total_mass_of(g: &mut Graph, masses: Vec<Id>) -> Id {
    g.sum(masses)
}

/// D(q) by the composite-rigid-body recursion, with the rotors' `rotor[i]` on the diagonal:
/// the joints' block (per body), and on a moving root its rows (see [`RootRows`]). Built
/// keeping sums and products as operands, so that each carried momentum is computed once.
pub(super) fn mass_matrix_crba(
    g: &mut Graph,
    (kinds, topology, steps): (&[JointKind], &Topology, &[SMat]),
    root: &Root,
    pseudo: &[SSym],
    rotor: &[Id],
) -> (Matrix, Option<RootRows>) {
    g.in_mode(Mode::RECURSIVE, |g| {
        let composite = composites(g, topology, steps, pseudo);
        let (joints, at_roots) = carried_momenta(g, kinds, topology, steps, &composite, rotor);
        let rows = root.body().map(|body| {
            // Each joint's unit momentum across its root joint's step into the base frame, as
            // the root's coordinates see it.
            let joints: Vec<Vec<Id>> = at_roots
                .iter()
                .map(|(first, momentum)| root.rows(&force_to_parent(g, &steps[*first], momentum)))
                .collect();
            // The whole robot's composite inertia moving with each of the root's axes.
            let whole = whole_robot(g, topology, steps, &composite, body, pseudo);
            let block = root.axes(g).iter().map(|unit| root.rows(&spatial::momentum(g, &whole, unit))).collect();
            RootRows { block, joints }
        });
        (joints, rows)
    })
}

/// A moving root's rows of D: its own block `block[c][r]` (column c, row r, the upper triangle
/// read), and each body's column of them, `joints[k][r]`, to be projected onto the joints'
/// coordinates.
pub(super) struct RootRows {
    pub(super) block: Matrix,
    pub(super) joints: Matrix,
}

/// The CRBA's sweep over composites `composite`: D (with `rotor` on the diagonal), and for each
/// joint k its unit momentum carried down to the frame of the root joint above it, with that
/// root (what a floating base's rows take on across the root's step).
pub(super) fn carried_momenta(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    composite: &[SSym],
    rotor: &[Id],
) -> (Matrix, Vec<(usize, spatial::Force)>) {
    let n = kinds.len();
    let mut d = vec![vec![g.zero(); n]; n];
    let mut at_roots = Vec::with_capacity(n);
    for k in 0..n {
        let mut momentum = unit_momentum(g, kinds[k], &composite[k]);
        let own = along(kinds[k], &momentum);
        d[k][k] = g.add(own, rotor[k]);
        // Carried towards the base: its component along each joint that supports k.
        let mut below = k;
        for i in topology.ancestors(k) {
            momentum = force_to_parent(g, &steps[below], &momentum);
            let entry = along(kinds[i], &momentum);
            d[i][k] = entry;
            d[k][i] = entry;
            below = i;
        }
        at_roots.push((below, momentum));
    }
    (d, at_roots)
}

/// `K = sum_k (m_k v_k.v_k + 2 v_k.(w_k x h_k) + w_k.I_k w_k) / 2 + sum_i N_i^2 J_m,i qd_i^2 / 2`,
/// from each body's velocity `(w_k, v_k)` at the origin of `F_k`, carried out from the base as
/// in the Newton-Euler pass: O(N) where `qd^T D qd / 2` is O(N^2).
pub fn kinetic_energy_rne(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    rotor: &[Id],
    qd: &[Id],
) -> Id {
    g.in_mode(Mode::RECURSIVE, |g| {
        let vel = super::momentum::velocities(g, kinds, topology, steps, qd);
        let mut twice = Vec::new();
        for (k, spatial::Motion { w, v }) in vel.iter().enumerate() {
            let j = &pseudo[k].0;
            let (mass, h) = (j[3][3], [j[0][3], j[1][3], j[2][3]]);
            // m v.v + 2 v.(w x h) + w.I w, with I = tr(Sigma) 1 - Sigma.
            let mut terms: Vec<(Id, f64)> = Vec::new();
            for a in 0..3 {
                let vv = g.product([mass, v[a], v[a]]);
                terms.push((vv, 1.0));
            }
            let wh = cross(g, w, &h);
            for a in 0..3 {
                let t = g.mul(v[a], wh[a]);
                terms.push((t, 2.0));
            }
            for a in 0..3 {
                for b in a..3 {
                    let coef = if a == b {
                        let (x, y) = ((a + 1) % 3, (a + 2) % 3);
                        g.add(j[x][x], j[y][y])
                    } else {
                        g.scale(j[a][b], -2.0)
                    };
                    if coef != g.zero() {
                        let t = g.product([coef, w[a], w[b]]);
                        terms.push((t, 1.0));
                    }
                }
            }
            twice.push(g.linear(terms, 0.0));
        }
        let mut terms: Vec<(Id, f64)> = twice.into_iter().map(|t| (t, 0.5)).collect();
        for (i, &r) in rotor.iter().enumerate() {
            if r != g.zero() {
                let sq = g.product([r, qd[i], qd[i]]);
                terms.push((sq, 0.5));
            }
        }
        g.linear(terms, 0.0)
    })
}

/// The whole robot's pseudo-inertia about the base origin in base axes: the base body's own
/// and each root joint's composite carried across its step, with the mass of
/// [`total_mass`].
pub(super) fn whole_robot(
    g: &mut Graph,
    topology: &Topology,
    steps: &[SMat],
    composite: &[SSym],
    base: &SSym,
    pseudo: &[SSym],
) -> SSym {
    let mut whole = base.clone();
    for root in (0..composite.len()).filter(|&k| topology.parent(k).is_none()) {
        let moved = kinematics::congruence(g, &steps[root], &composite[root]);
        whole = whole.add(g, &moved);
    }
    whole.0[3][3] = total_mass(g, base, pseudo);
    whole
}
