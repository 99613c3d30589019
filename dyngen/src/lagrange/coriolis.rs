//! C(q, qd) in O(N^2) from composite quantities: Echeandia and Wensing's factorisation, with
//! its composite B matrices written through the composite inertias' rates and the composite
//! momenta, so that nothing wider than a pseudo-inertia or a force is carried up the tree.
//!
//! With `J_k` the twists per coordinate of body k and `B_k = (İ_k + h_k x̄) / 2`, where
//! `İ_k = v_k x* I_k - I_k v_k x` is the rate of its inertia, `h_k = I_k v_k` its momentum and
//! `h x̄` the map `u -> u x* h`, the Christoffel-consistent C is `sum_k J_k^T (I_k J̇_k + B_k J_k)`
//! (its `Ḋ - 2C` is skew). A joint's axis `S_j` is a column of `J_k` for every k in j's subtree,
//! with rate `Ṡ_j = v_j x S_j`, so the sum over bodies becomes, for i supporting j (i = j
//! included), with the composites `I^C`, `İ^C` and `h^C` of j's subtree:
//!
//! ```text
//! C_ij = S_i . U_j,                  U_j = I^C_j Ṡ_j + (İ^C_j S_j + S_j x* h^C_j) / 2,
//! C_ji = Ṡ_i . (I^C_j S_j) + S_i . W_j,   W_j = (İ^C_j S_j - S_j x* h^C_j) / 2   (i ≠ j),
//! ```
//!
//! using `S_j . (S_i x* h) = -S_i . (S_j x* h)` and the symmetry of `I^C` and `İ^C`. The three
//! forces `U_j`, `W_j` and `I^C_j S_j` are carried towards the base as the composite-rigid-body
//! recursion carries its one. A rate `İ` is the pseudo-inertia's `J̇ = V J + J V^T` with
//! `V = [[w x, v], [0, 0]]` the body's twist, and composites like a pseudo-inertia.

use super::kinematics::add;
use super::kinematics::{SMat, SSym, V3, cross};
use super::mass::composites;
use super::momentum::{composite_momenta, velocities, velocities_from};
use super::spatial::{
    self, Force, Motion, along, axis, cross_force, cross_motion, force_to_parent, momentum, power, unit_momentum,
};
use super::types::{Input, Matrix};
use crate::robot::{JointKind, Topology};
use crate::sym::{Graph, Id, Mode};

/// What the factorisation carries per joint: the composite inertias, half their rates and
/// half the composite momenta of the subtrees, and the rates of the joints' axes.
struct Composites {
    inertia: Vec<SSym>,
    rate: Vec<SSym>,
    momenta: Vec<Force>,
    rates_of_axes: Vec<Motion>,
}

impl Composites {
    /// The composites of a tree whose bodies move with the twists `vel`.
    fn of(
        g: &mut Graph,
        kinds: &[JointKind],
        topology: &Topology,
        steps: &[SMat],
        pseudo: &[SSym],
        vel: &[Motion],
    ) -> Self {
        let n = kinds.len();
        let inertia = composites(g, topology, steps, pseudo);
        // The halves of U and W come from half the inertias: constants, when they are.
        let halves: Vec<SSym> = pseudo.iter().map(|j| half(g, j)).collect();
        let own_rates: Vec<SSym> = (0..n).map(|k| pseudo_rate(g, &halves[k], &vel[k])).collect();
        let rate = composites(g, topology, steps, &own_rates);
        let momenta = composite_momenta(g, topology, steps, &halves, vel);
        let rates_of_axes: Vec<Motion> = (0..n).map(|k| cross_motion(g, &vel[k], &axis(g, kinds[k]))).collect();
        Composites { inertia, rate, momenta, rates_of_axes }
    }

    /// Joint j's entries with the joints supporting it, at `c[at + i][at + j]` and
    /// `c[at + j][at + i]`, and its three forces `(U_j, W_j, I^C_j S_j)` carried to the frame
    /// of its root joint, which is returned with them.
    fn joint(
        &self,
        g: &mut Graph,
        (kinds, topology, steps): (&[JointKind], &Topology, &[SMat]),
        j: usize,
        c: &mut Matrix,
        at: usize,
    ) -> (Force, Force, Force, usize) {
        let s = axis(g, kinds[j]);
        let a = momentum(g, &self.inertia[j], &self.rates_of_axes[j]);
        // İ^C S / 2 and S x* h^C / 2.
        let y = unit_momentum(g, kinds[j], &self.rate[j]);
        let x = cross_force(g, &s, &self.momenta[j]);
        let mut u = combine(g, &a, &y, &x, 1.0);
        let zero = Force { f: [g.zero(); 3], n: [g.zero(); 3] };
        let mut w = combine(g, &zero, &y, &x, -1.0);
        let mut column = unit_momentum(g, kinds[j], &self.inertia[j]);
        c[at + j][at + j] = along(kinds[j], &u);
        let mut below = j;
        for i in topology.ancestors(j) {
            u = force_to_parent(g, &steps[below], &u);
            w = force_to_parent(g, &steps[below], &w);
            column = force_to_parent(g, &steps[below], &column);
            c[at + i][at + j] = along(kinds[i], &u);
            let spin = power(g, &self.rates_of_axes[i], &column);
            let own = along(kinds[i], &w);
            c[at + j][at + i] = g.add(spin, own);
            below = i;
        }
        (u, w, column, below)
    }
}

/// Half a pseudo-inertia.
fn half(g: &mut Graph, j: &SSym) -> SSym {
    SSym(j.0.map(|row| row.map(|e| g.scale(e, 0.5))))
}

/// C(q, qd), `[i][j]`, of a fixed-base tree, over the joints' rates `qd`.
pub fn coriolis_matrix(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    steps: &[SMat],
    pseudo: &[SSym],
    qd: &[Id],
) -> Matrix {
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = kinds.len();
        let vel = velocities(g, kinds, topology, steps, qd);
        let terms = Composites::of(g, kinds, topology, steps, pseudo, &vel);
        let mut c = vec![vec![g.zero(); n]; n];
        for j in 0..n {
            terms.joint(g, (kinds, topology, steps), j, &mut c, 0);
        }
        c
    })
}

/// C(q, v), `[i][j]`, of a tree on a floating base: the same factorisation with the base as a
/// body of six axes at the root, its unit twists `E_r` (linear first) constant in its own
/// frame, so that their rates are `v_b x E_r` for the base's twist `v_b = (v[3..6], v[0..3])`.
/// `v` holds the base's six velocities, then the joints' rates; `base` is the base body's
/// pseudo-inertia. Pairs of the base's own axes share its subtree (the whole robot):
/// `C_rs = E_r . U_s`.
pub(super) fn floating_coriolis_matrix(
    g: &mut Graph,
    (kinds, topology, steps): (&[JointKind], &Topology, &[SMat]),
    pseudo: &[SSym],
    base: &SSym,
    v: &[Id],
) -> Matrix {
    const B: usize = 6;
    g.in_mode(Mode::RECURSIVE, |g| {
        let n = kinds.len();
        let zero = g.zero();
        let twist = Motion { w: [v[3], v[4], v[5]], v: [v[0], v[1], v[2]] };
        let vel = velocities_from(g, kinds, topology, steps, twist, &v[B..]);
        let terms = Composites::of(g, kinds, topology, steps, pseudo, &vel);
        // The base's composites: its own, and its children's carried to it.
        let base_half = half(g, base);
        let (mut base_inertia, mut base_rate) = (base.clone(), pseudo_rate(g, &base_half, &twist));
        let mut base_momentum = momentum(g, &base_half, &twist);
        for k in (0..n).filter(|&k| topology.parent(k).is_none()) {
            let moved = super::kinematics::congruence(g, &steps[k], &terms.inertia[k]);
            base_inertia = base_inertia.add(g, &moved);
            let moved = super::kinematics::congruence(g, &steps[k], &terms.rate[k]);
            base_rate = base_rate.add(g, &moved);
            let moved = force_to_parent(g, &steps[k], &terms.momenta[k]);
            base_momentum = super::spatial::add_forces(g, &base_momentum, &moved);
        }
        base_inertia.0[3][3] = super::mass::total_mass(g, base, pseudo);
        let units = super::spatial::base_axes(g);
        let base_rates: Vec<Motion> = units.iter().map(|e| cross_motion(g, &twist, e)).collect();
        let mut c = vec![vec![zero; B + n]; B + n];
        for s in 0..B {
            let a = momentum(g, &base_inertia, &base_rates[s]);
            let y = momentum(g, &base_rate, &units[s]);
            let x = cross_force(g, &units[s], &base_momentum);
            let u = combine(g, &a, &y, &x, 1.0);
            for r in 0..B {
                c[r][s] = power(g, &units[r], &u);
            }
        }
        for j in 0..n {
            let (u, w, column, root) = terms.joint(g, (kinds, topology, steps), j, &mut c, B);
            // On to the base, whose six axes support every joint.
            let u = force_to_parent(g, &steps[root], &u);
            let w = force_to_parent(g, &steps[root], &w);
            let column = force_to_parent(g, &steps[root], &column);
            for r in 0..B {
                c[r][B + j] = power(g, &units[r], &u);
                let spin = power(g, &base_rates[r], &column);
                let own = power(g, &units[r], &w);
                c[B + j][r] = g.add(spin, own);
            }
        }
        c
    })
}

/// C(q, v), `[i][j]`, with `C v` the Coriolis and centrifugal terms and `Ṁ - 2 C`
/// skew-symmetric: the Christoffel-consistent C, in Echeandia and Wensing's form (as
/// Pinocchio's `computeCoriolisMatrix`), on a floating or a fixed base:
/// `C = sum_k J_k^T (I_k J̇_k + B'_k J_k)` over the bodies (a floating base's included),
/// with `J_k` the body's twist per coordinate in its own frame (which depends on the joint
/// angles alone, so `J̇_k` is its rate) and, in the body frame,
/// `B'(v) u = (I (v x u) + v x* (I u) + u x* (I v)) / 2`. The reflected rotor inertias are
/// constant in D, so they add nothing.
pub(super) fn twists(g: &mut Graph, i: &Input, steps: &[SMat], qd: &[Id], nv: usize) -> Matrix {
    let base_pseudo = i.root.body();
    let n = i.kinds.len();
    g.in_mode(Mode::RECURSIVE, |g| {
        let zero = g.zero();
        let none = spatial::Motion { w: [zero; 3], v: [zero; 3] };
        // The base's twist per coordinate: the root's axes (none on a fixed base), zero for
        // every joint's.
        let axes = i.root.axes(g);
        let base: Vec<spatial::Motion> = (0..nv).map(|c| axes.get(c).copied().unwrap_or(none)).collect();
        // Each body's twist per unit coordinate velocity, in its frame; the base's first.
        let mut columns: Vec<Vec<spatial::Motion>> = vec![base];
        for k in 0..n {
            let parent = i.topology.parent(k).map_or(0, |p| p + 1);
            let mut own: Vec<spatial::Motion> =
                (0..nv).map(|c| spatial::motion_to_child(g, &steps[k], &columns[parent][c])).collect();
            let (c, multiplier) = i.coupling[k];
            let axis = spatial::axis(g, i.kinds[k]);
            let u = &mut own[c];
            for a in 0..3 {
                u.w[a] = g.linear([(u.w[a], 1.0), (axis.w[a], multiplier)], 0.0);
                u.v[a] = g.linear([(u.v[a], 1.0), (axis.v[a], multiplier)], 0.0);
            }
            columns.push(own);
        }
        let pseudos: Vec<Option<&SSym>> = std::iter::once(base_pseudo).chain(i.pseudo.iter().map(Some)).collect();
        let mut c_matrix = vec![vec![zero; nv]; nv];
        for (body, us) in columns.iter().enumerate() {
            // A fixed base is not a body of the sum.
            let Some(inertia) = pseudos[body] else { continue };
            let scale = |g: &mut Graph, m: &spatial::Motion, x: Id| spatial::Motion {
                w: m.w.map(|e| g.mul(e, x)),
                v: m.v.map(|e| g.mul(e, x)),
            };
            let mut v = none;
            for (c, u) in us.iter().enumerate() {
                let part = scale(g, u, qd[c]);
                v = spatial::Motion { w: add(g, &v.w, &part.w), v: add(g, &v.v, &part.v) };
            }
            let iv = spatial::momentum(g, inertia, &v);
            let forces: Vec<spatial::Force> = us
                .iter()
                .map(|u| {
                    let rate = spatial::Motion { w: u.w.map(|e| g.rate(e)), v: u.v.map(|e| g.rate(e)) };
                    let vu = spatial::cross_motion(g, &v, u);
                    let a = spatial::momentum(g, inertia, &rate);
                    let b = spatial::momentum(g, inertia, &vu);
                    let iu = spatial::momentum(g, inertia, u);
                    let c = spatial::cross_force(g, &v, &iu);
                    let d = spatial::cross_force(g, u, &iv);
                    let bc = spatial::add_forces(g, &b, &c);
                    let half = spatial::add_forces(g, &bc, &d);
                    spatial::Force {
                        f: std::array::from_fn(|e| g.linear([(a.f[e], 1.0), (half.f[e], 0.5)], 0.0)),
                        n: std::array::from_fn(|e| g.linear([(a.n[e], 1.0), (half.n[e], 0.5)], 0.0)),
                    }
                })
                .collect();
            for (r, ur) in us.iter().enumerate() {
                if *ur == none {
                    continue;
                }
                for (col, force) in forces.iter().enumerate() {
                    let p = spatial::power(g, ur, force);
                    c_matrix[r][col] = g.add(c_matrix[r][col], p);
                }
            }
        }
        c_matrix
    })
}

/// `a + y + sign x`, component by component.
fn combine(g: &mut Graph, a: &Force, y: &Force, x: &Force, sign: f64) -> Force {
    let mut part = |a: &V3, y: &V3, x: &V3| -> V3 {
        std::array::from_fn(|r| g.linear([(a[r], 1.0), (y[r], 1.0), (x[r], sign)], 0.0))
    };
    Force { f: part(&a.f, &y.f, &x.f), n: part(&a.n, &y.n, &x.n) }
}

/// The rate of a body's pseudo-inertia seen from its own frame as the body moves with twist
/// `(w, v)`: `J̇ = V J + J V^T`, `V = [[w x, v], [0, 0]]` (the mass's entry stays zero).
fn pseudo_rate(g: &mut Graph, j: &SSym, twist: &Motion) -> SSym {
    let j = &j.0;
    let zero = g.zero();
    // m = V J: its row 3 is zero, its column c is w x J[0..3][c] + v J[3][c].
    let mut m = [[zero; 4]; 3];
    for c in 0..4 {
        let column: V3 = [j[0][c], j[1][c], j[2][c]];
        let turned = cross(g, &twist.w, &column);
        for r in 0..3 {
            let moved = g.mul(twist.v[r], j[3][c]);
            m[r][c] = g.add(turned[r], moved);
        }
    }
    let mut out = [[zero; 4]; 4];
    for r in 0..3 {
        for c in r..3 {
            out[r][c] = g.add(m[r][c], m[c][r]);
            out[c][r] = out[r][c];
        }
        out[r][3] = m[r][3];
        out[3][r] = m[r][3];
    }
    SSym(out)
}
