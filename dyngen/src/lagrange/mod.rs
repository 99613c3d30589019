//! The Lagrange-Euler model, as the lecture notes write it.
//!
//! With `A_i = P_i M_i(q_i) S_i`, let `F_i` be the frame right after joint i's motion and
//! `Fr[m][k]` the transform from `F_m` to `F_k`. Because `Q_i` commutes with `M_i` and the
//! trace is invariant under rotation, every term of `d_ik` (i <= k) can be computed in `F_i`:
//!
//! ```text
//! U_ji = Q_i Fr[i][j],   U_jk = Fr[i][k] Q_k Fr[k][j],
//! d_ik = sum_{j >= k} Trace(U_jk J'_j U_ji^T) + [i = k] N_i^2 J_m,i
//! ```
//!
//! where `J'_j = S_j J_j S_j^T` is the pseudo-inertia of link j in `F_j`. By the trace's
//! cyclicity the sum over j folds into a composite pseudo-inertia per joint (the
//! Lagrange-Euler counterpart of the composite-rigid-body algorithm), so D costs O(N^2)
//! small products instead of O(N^3) matrix products. `Fr[i][*]` depends on `q_{i+1}..q_N`
//! only, so the dependency rule `d_ik = f(q_{min(i,k)+1} .. q_N)` holds by construction.
//! The Christoffel symbols, Coriolis terms, gravity and energies follow.

mod kinematics;
mod newton_euler;

use crate::robot::{Frame, JointKind, Robot, frame_mul};
use crate::sym::{Graph, Id, Var};
use kinematics::SMat;

/// How far products of sums are distributed while D is built (see [`Graph::expand_limit`]).
const D_EXPAND_LIMIT: usize = 2;

/// The symbolic model of a robot: one graph, many outputs. Indices are 0-based.
#[derive(Clone, Debug)]
pub struct Model {
    /// The expression graph holding every output.
    pub graph: Graph,
    /// Number of joints.
    pub dof: usize,
    /// D(q), full and symmetric (entry `[i][k]` and `[k][i]` share one id).
    pub mass_matrix: Vec<Vec<Id>>,
    /// c_kij, indexed `[k][i][j]`.
    pub christoffel: Vec<Vec<Vec<Id>>>,
    /// C(q, qd) with C_kj = sum_i c_kij qd_i.
    pub coriolis_matrix: Vec<Vec<Id>>,
    /// C(q, qd) qd from the Christoffel symbols.
    pub coriolis: Vec<Id>,
    /// C(q, qd) qd from the Newton-Euler pass: the same values, fewer operations; emitted.
    pub coriolis_rne: Vec<Id>,
    /// G(q), the Lagrange-Euler form `-sum_p m_p g^T U_pi r_p` (printed by the equations view).
    pub gravity: Vec<Id>,
    /// G(q) from the Newton-Euler pass with qd = qdd = 0: the same values; emitted.
    pub gravity_rne: Vec<Id>,
    /// b(qd).
    pub friction: Vec<Id>,
    /// D qdd + C qd + G + b, through the symbolic Newton-Euler pass (emitted).
    pub inverse_dynamics: Vec<Id>,
    /// The same from the Lagrange-Euler terms, `sum_k d_ik qdd_k + (C qd)_i + G_i + b_i`.
    pub inverse_dynamics_lagrange: Vec<Id>,
    /// D^-1 (tau - C qd - G - b), through an unrolled LDL^T.
    pub forward_dynamics: Vec<Id>,
    /// 1/2 qd^T D qd.
    pub kinetic_energy: Id,
    /// -sum m_j g^T T_j r_j, zero at the base origin.
    pub potential_energy: Id,
}

/// The pseudo-inertia `J = [[Sigma, m c], [m c^T, m]]` of a link about its frame origin,
/// with `Sigma = integral r r^T dm = (tr(I)/2) 1 - I + m c c^T` for the COM tensor I.
pub fn pseudo_inertia(mass: f64, com: &[f64; 3], inertia: &[[f64; 3]; 3]) -> [[f64; 4]; 4] {
    let half_trace = 0.5 * (inertia[0][0] + inertia[1][1] + inertia[2][2]);
    let mut j = [[0.0; 4]; 4];
    for a in 0..3 {
        for b in 0..3 {
            let diag = if a == b { half_trace } else { 0.0 };
            j[a][b] = diag - inertia[a][b] + mass * com[a] * com[b];
        }
        j[a][3] = mass * com[a];
        j[3][a] = mass * com[a];
    }
    j[3][3] = mass;
    j
}

/// `S J S^T` for a homogeneous transform S: the pseudo-inertia expressed in another frame.
/// Each entry is summed with the magnitude of its parts, and a sum that cancels down to rounding
/// noise is an exact zero (a COM at -a on the x axis, moved by Tx(a), is exactly at 0).
fn transform_pseudo_inertia(s: &Frame, j: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut out = [[0.0; 4]; 4];
    for a in 0..4 {
        for b in a..4 {
            let (mut sum, mut mag) = (0.0, 0.0);
            for k in 0..4 {
                for l in 0..4 {
                    let t = s[a][k] * j[k][l] * s[b][l];
                    sum += t;
                    mag += t.abs();
                }
            }
            let v = if sum.abs() <= 1e-13 * mag { 0.0 } else { sum };
            out[a][b] = v;
            out[b][a] = v;
        }
    }
    out
}

impl Model {
    /// Derives the whole model of a robot.
    pub fn new(robot: &Robot) -> Model {
        let n = robot.dof();
        let offsets = robot.joints.iter().map(|j| j.angle_offset).collect();
        let mut g = Graph::new(offsets);
        let kinds: Vec<JointKind> = robot.joints.iter().map(|j| j.kind).collect();

        // Constant links between consecutive motions: C_0 = P_0, C_k = S_{k-1} P_k.
        let steps: Vec<SMat> = (0..n)
            .map(|k| {
                let c = if k == 0 {
                    robot.joints[0].before
                } else {
                    frame_mul(&robot.joints[k - 1].after, &robot.joints[k].before)
                };
                let c = kinematics::constant(&mut g, &c);
                let m = kinematics::motion(&mut g, kinds[k], k as u8);
                kinematics::mul(&mut g, &c, &m)
            })
            .collect();
        // Base to F_k, and F_m to F_k for m <= k.
        let mut base: Vec<SMat> = Vec::with_capacity(n);
        for k in 0..n {
            let b = if k == 0 { steps[0] } else { kinematics::mul(&mut g, &base[k - 1], &steps[k]) };
            base.push(b);
        }
        let mut rel: Vec<Vec<SMat>> = Vec::with_capacity(n);
        for m in 0..n {
            let mut row = vec![kinematics::identity(&g)];
            for k in m + 1..n {
                let next = kinematics::mul(&mut g, &row[k - m - 1], &steps[k]);
                row.push(next);
            }
            rel.push(row);
        }
        let fr = |m: usize, k: usize| -> &SMat { &rel[m][k - m] };

        // Inertial data of link j in F_j.
        let pseudo: Vec<[[f64; 4]; 4]> = robot
            .joints
            .iter()
            .map(|j| {
                let p = pseudo_inertia(j.inertial.mass, &j.inertial.com, &j.inertial.inertia);
                transform_pseudo_inertia(&j.after, &p)
            })
            .collect();

        // D, upper triangle. With U_ji = Q_i Fr[i][j] and U_jk = Fr[i][k] Q_k Fr[k][j] in F_i, the
        // cyclic trace regroups the sum over j into the composite pseudo-inertia of links k..N:
        //   d_ik = sum_{j>=k} Trace(U_jk J'_j U_ji^T) = Trace(Q_k Jc_k X_ik),
        //   Jc_k = sum_{j>=k} Fr[k][j] J'_j Fr[k][j]^T,   X_ik = A^T Q_i^T A with A = Fr[i][k].
        // Jc_k depends on q_{k+1}..q_N and X_ik on q_{i+1}..q_k: the rule holds by construction.
        let zero = g.zero();
        // Distributing small products here lets sin^2 + cos^2 meet inside the entries of D;
        // the derivatives and everything built on them stay factored.
        g.expand_limit = D_EXPAND_LIMIT;
        let mut composite: Vec<kinematics::SSym> = vec![kinematics::SSym::zero(&g); n];
        for k in (0..n).rev() {
            let own = kinematics::SSym::constant(&mut g, &pseudo[k]);
            composite[k] = if k + 1 < n {
                let moved = kinematics::congruence(&mut g, fr(k, k + 1), &composite[k + 1]);
                own.add(&mut g, &moved)
            } else {
                own
            };
        }
        let mut d = vec![vec![zero; n]; n];
        for k in 0..n {
            for i in 0..=k {
                let x = kinematics::q_in_frame(&mut g, kinds[i], fr(i, k));
                let mut entry = kinematics::trace_q_jx(&mut g, kinds[k], &composite[k], &x);
                if i == k {
                    let rotor = robot.joints[i].actuator.reflected_inertia();
                    entry = g.linear([(entry, 1.0)], rotor);
                }
                d[i][k] = entry;
                d[k][i] = entry;
            }
        }

        g.expand_limit = crate::sym::DEFAULT_EXPAND_LIMIT;
        // D stays canonical (its equations are printed, and the dependency rule is read off it).
        // What is built on it keeps each derivative and sum it computes as one operand, which
        // measured 20-40 % fewer multiplications in the Christoffel symbols and C.
        g.flatten = false;

        // Christoffel symbols c_kij = (dd_kj/dq_i + dd_ki/dq_j - dd_ij/dq_k) / 2, with the
        // dependency rule: dd_ab/dq_c = 0 for c <= min(a, b), never formed.
        let dd = |g: &mut Graph, a: usize, b: usize, c: usize| -> Id {
            if c <= a.min(b) { g.zero() } else { g.diff(d[a][b], c as u8) }
        };
        let mut christoffel = vec![vec![vec![zero; n]; n]; n];
        for k in 0..n {
            for i in 0..n {
                for j in i..n {
                    let t1 = dd(&mut g, k, j, i);
                    let t2 = dd(&mut g, k, i, j);
                    let t3 = dd(&mut g, i, j, k);
                    let c = g.linear([(t1, 0.5), (t2, 0.5), (t3, -0.5)], 0.0);
                    christoffel[k][i][j] = c;
                    christoffel[k][j][i] = c;
                }
            }
        }
        let qd: Vec<Id> = (0..n).map(|j| g.var(Var::Qd(j as u8))).collect();
        let qdd: Vec<Id> = (0..n).map(|j| g.var(Var::Qdd(j as u8))).collect();
        let mut coriolis_matrix = vec![vec![zero; n]; n];
        for k in 0..n {
            for j in 0..n {
                let terms: Vec<Id> = (0..n).map(|i| g.mul(christoffel[k][i][j], qd[i])).collect();
                coriolis_matrix[k][j] = g.sum(terms);
            }
        }
        // (C qd)_k = sum_ij c_kij qd_i qd_j, pairing (i, j) and (j, i).
        let coriolis: Vec<Id> = (0..n)
            .map(|k| {
                let mut terms = Vec::new();
                for i in 0..n {
                    for j in i..n {
                        let w = if i == j { 1.0 } else { 2.0 };
                        let t = g.product([christoffel[k][i][j], qd[i], qd[j]]);
                        terms.push((t, w));
                    }
                }
                g.linear(terms, 0.0)
            })
            .collect();

        // G_i = -g^T R(F_i) Q_i sum_{j >= i} m_j Fr[i][j] p_j, p_j the COM in F_j. Canonical
        // again: here flattening measured cheaper.
        g.flatten = true;
        let grav = robot.gravity;
        let com_in_f: Vec<[f64; 4]> = robot
            .joints
            .iter()
            .map(|j| {
                let c = j.inertial.com;
                let s = &j.after;
                let mut p = [0.0, 0.0, 0.0, 1.0];
                for (a, pa) in p.iter_mut().enumerate().take(3) {
                    *pa = s[a][3] + (0..3).map(|b| s[a][b] * c[b]).sum::<f64>();
                }
                p
            })
            .collect();
        let mut gravity = Vec::with_capacity(n);
        for i in 0..n {
            let mut moment = [zero; 4];
            for j in i..n {
                let m = robot.joints[j].inertial.mass;
                if m == 0.0 {
                    continue;
                }
                let p = com_in_f[j].map(|v| g.constant(m * v));
                let h = kinematics::mul_vec(&mut g, fr(i, j), &p);
                for a in 0..4 {
                    moment[a] = g.add(moment[a], h[a]);
                }
            }
            // Q_i applied to the moment, then rotated to the base.
            let qm = match kinds[i] {
                JointKind::Revolute => [g.neg(moment[1]), moment[0], zero],
                JointKind::Prismatic => [zero, zero, moment[3]],
            };
            let mut terms = Vec::new();
            for (a, &ga) in grav.iter().enumerate() {
                for (b, &qb) in qm.iter().enumerate() {
                    if ga != 0.0 {
                        let t = g.mul(base[i][a][b], qb);
                        terms.push((t, -ga));
                    }
                }
            }
            gravity.push(g.linear(terms, 0.0));
        }

        // P = -sum m_j g^T (T_j r_j).
        let mut pe_terms = Vec::new();
        for j in 0..n {
            let m = robot.joints[j].inertial.mass;
            if m == 0.0 {
                continue;
            }
            let p = com_in_f[j].map(|v| g.constant(v));
            let pos = kinematics::mul_vec(&mut g, &base[j], &p);
            for a in 0..3 {
                if grav[a] != 0.0 {
                    pe_terms.push((pos[a], -m * grav[a]));
                }
            }
        }
        let potential_energy = g.linear(pe_terms, 0.0);

        g.flatten = false;
        // K = 1/2 qd^T D qd.
        let mut ke_terms = Vec::new();
        for i in 0..n {
            for k in i..n {
                let t = g.product([d[i][k], qd[i], qd[k]]);
                ke_terms.push((t, if i == k { 0.5 } else { 1.0 }));
            }
        }
        let kinetic_energy = g.linear(ke_terms, 0.0);

        // b_i = (N^2 B_m + B_joint) qd_i + |N| c(sign qd_i) + c_joint sign qd_i.
        let friction: Vec<Id> = robot
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| {
                let [plus, minus] = j.coulomb();
                let coulomb = g.coulomb(qd[i], plus, minus);
                g.linear([(qd[i], j.viscous()), (coulomb, 1.0)], 0.0)
            })
            .collect();

        // The Lagrange-Euler form of tau, kept for the equations and for checking.
        let h_lagrange: Vec<Id> = (0..n).map(|i| g.sum([coriolis[i], gravity[i], friction[i]])).collect();
        let inverse_dynamics_lagrange: Vec<Id> = (0..n)
            .map(|i| {
                let mut terms: Vec<Id> = (0..n).map(|k| g.mul(d[i][k], qdd[k])).collect();
                terms.push(h_lagrange[i]);
                g.sum(terms)
            })
            .collect();

        // What is emitted goes through a symbolic Newton-Euler pass, which is much cheaper; the
        // rotors' reflected inertia and the friction are added per joint.
        let rotor: Vec<f64> = robot.joints.iter().map(|j| j.actuator.reflected_inertia()).collect();
        let rne = newton_euler::rnea(&mut g, &kinds, &steps, &pseudo, Some(robot.gravity), &qd, &qdd);
        let inverse_dynamics: Vec<Id> =
            (0..n).map(|i| g.linear([(rne[i], 1.0), (qdd[i], rotor[i]), (friction[i], 1.0)], 0.0)).collect();
        let zeros = vec![zero; n];
        let rne_h = newton_euler::rnea(&mut g, &kinds, &steps, &pseudo, Some(robot.gravity), &qd, &zeros);
        let h: Vec<Id> = (0..n).map(|i| g.add(rne_h[i], friction[i])).collect();
        let coriolis_rne = newton_euler::rnea(&mut g, &kinds, &steps, &pseudo, None, &qd, &zeros);
        let gravity_rne = newton_euler::rnea(&mut g, &kinds, &steps, &pseudo, Some(robot.gravity), &zeros, &zeros);

        // Forward dynamics through an unrolled LDL^T of D, without distributing products.
        let saved = g.expand_limit;
        g.expand_limit = 0;
        let tau: Vec<Id> = (0..n).map(|j| g.var(Var::Tau(j as u8))).collect();
        let rhs: Vec<Id> = (0..n).map(|i| g.sub(tau[i], h[i])).collect();
        let forward_dynamics = ldlt_solve(&mut g, &d, &rhs);
        g.expand_limit = saved;

        Model {
            graph: g,
            dof: n,
            mass_matrix: d,
            christoffel,
            coriolis_matrix,
            coriolis,
            coriolis_rne,
            gravity,
            gravity_rne,
            friction,
            inverse_dynamics,
            inverse_dynamics_lagrange,
            forward_dynamics,
            kinetic_energy,
            potential_energy,
        }
    }
}

impl Model {
    /// Checks that D(q) is positive definite at sampled states: a joint that moves neither
    /// mass nor rotor inertia makes it singular, and `forward_dynamics` would divide by zero.
    pub fn check_regular(&self, robot: &Robot) -> Result<(), crate::Error> {
        let n = self.dof;
        let flat: Vec<Id> = self.mass_matrix.iter().flatten().copied().collect();
        let mut outputs = flat.clone();
        outputs.extend(&self.inverse_dynamics);
        outputs.push(self.potential_energy);
        let overflow = self.graph.reachable(&outputs).into_iter().any(|id| match self.graph.node(id) {
            crate::sym::Node::Const(c) => !c.get().is_finite(),
            crate::sym::Node::Add(ts, k) => !k.get().is_finite() || ts.iter().any(|(_, c)| !c.get().is_finite()),
            crate::sym::Node::Mul(_, k) => !k.get().is_finite(),
            _ => false,
        });
        if overflow {
            let msg = "the model's constants overflow f64: masses, lengths or inertias are too large to compute with";
            return Err(crate::Diagnostic::file(&robot.source, msg).into());
        }
        let ev = crate::sym::Evaluator::new(&self.graph, &flat);
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = |lo: f64, hi: f64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        for _ in 0..8 {
            let q: Vec<f64> = robot
                .joints
                .iter()
                .map(|j| match j.limits {
                    Some([lo, hi]) => uniform(lo, hi),
                    None => uniform(-std::f64::consts::PI, std::f64::consts::PI),
                })
                .collect();
            let d = ev.eval(&self.graph, &crate::sym::Env::positions(&q));
            let scale = (0..n).map(|i| d[i * n + i].abs()).fold(0.0, f64::max);
            // LDL^T pivots; the first one that vanishes names the joint that adds no inertia.
            let mut l = vec![0.0; n * n];
            let mut pivots = vec![0.0; n];
            for j in 0..n {
                let mut p = d[j * n + j];
                for k in 0..j {
                    p -= l[j * n + k] * l[j * n + k] * pivots[k];
                }
                pivots[j] = p;
                if p.is_nan() || p <= 1e-12 * scale.max(f64::MIN_POSITIVE) {
                    let joint = &robot.joints[j];
                    return Err(crate::Diagnostic {
                        severity: crate::Severity::Error,
                        file: robot.source.clone(),
                        location: joint.location,
                        message: format!(
                            "joint `{}` moves no mass or rotor inertia that the joints before it do not already move: D(q) is singular (pivot {p:e} at q = {q:?}), so the forward dynamics is undefined; give its link mass or inertia, or a rotor inertia",
                            joint.name
                        ),
                    }
                    .into());
                }
                for i in j + 1..n {
                    let mut v = d[i * n + j];
                    for k in 0..j {
                        v -= l[i * n + k] * l[j * n + k] * pivots[k];
                    }
                    l[i * n + j] = v / p;
                }
            }
        }
        Ok(())
    }

    /// For every d_ij, the joints it depends on (bit k for q_k). Exact where the entry's
    /// reduced polynomial form fits in `cap` terms; the graph's structural set otherwise.
    pub fn mass_matrix_dependencies(&self, cap: usize) -> Vec<Vec<u64>> {
        let flat: Vec<Id> = self.mass_matrix.iter().flatten().copied().collect();
        let polys = crate::sym::poly::expand(&self.graph, &flat, cap);
        let n = self.dof;
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| polys[i * n + j].as_ref().map_or(self.graph.deps(self.mass_matrix[i][j]), |p| p.deps()))
                    .collect()
            })
            .collect()
    }
}

/// Solves `a x = b` symbolically for a symmetric positive-definite `a` by LDL^T:
/// `e_ij = a_ij - sum_{k<j} l_ik e_jk` (= l_ij d_j), `l_ij = e_ij / d_j`, `d_j = a_jj - sum l_jk e_jk`.
fn ldlt_solve(g: &mut Graph, a: &[Vec<Id>], b: &[Id]) -> Vec<Id> {
    let n = b.len();
    let zero = g.zero();
    let mut l = vec![vec![zero; n]; n];
    let mut e = vec![vec![zero; n]; n];
    let mut inv_d = vec![zero; n];
    for j in 0..n {
        for i in j..n {
            let mut terms = vec![(a[i][j], 1.0)];
            for k in 0..j {
                let t = g.mul(l[i][k], e[j][k]);
                terms.push((t, -1.0));
            }
            e[i][j] = g.linear(terms, 0.0);
        }
        inv_d[j] = g.inv(e[j][j]);
        for i in j + 1..n {
            l[i][j] = g.mul(e[i][j], inv_d[j]);
        }
    }
    // L z = b, then x = L^-T D^-1 z.
    let mut z = vec![zero; n];
    for i in 0..n {
        let mut terms = vec![(b[i], 1.0)];
        for k in 0..i {
            let t = g.mul(l[i][k], z[k]);
            terms.push((t, -1.0));
        }
        z[i] = g.linear(terms, 0.0);
    }
    let mut x = vec![zero; n];
    for i in (0..n).rev() {
        let mut terms = vec![];
        let w = g.mul(z[i], inv_d[i]);
        terms.push((w, 1.0));
        for k in i + 1..n {
            let t = g.mul(l[k][i], x[k]);
            terms.push((t, -1.0));
        }
        x[i] = g.linear(terms, 0.0);
    }
    x
}
