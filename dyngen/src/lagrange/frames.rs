//! The tree's frames as graph expressions: each joint's step `C_k M_k(q_k)` from its parent's
//! frame `F_λ(k)` (the base for a joint on the base) to `F_k`, and their products.

use super::kinematics::{self, SMat, SSym};
use crate::robot::JointKind;
use crate::robot::Topology;
use crate::sym::Graph;

/// The frames of a tree: `steps[k]` maps `F_k` coordinates to `F_λ(k)`, `base[k]` maps `F_k`
/// to the base, and `fr(m, k)` maps `F_k` to `F_m` for `m` an ancestor of k (or k itself).
#[derive(Clone, Debug)]
pub struct Frames {
    /// `C_k M_k(q_k)`.
    pub steps: Vec<SMat>,
    /// The steps from the base to k multiplied out.
    pub base: Vec<SMat>,
    /// `rel[m][k]`, for k in the subtree of m.
    rel: Vec<Vec<Option<SMat>>>,
    /// The factors of each step: the constant link `C_k` and the motion `M_k(q_k)`.
    factors: Vec<(SMat, SMat)>,
}

impl Frames {
    /// The transform from `F_k` to `F_m`, `m` an ancestor of k or k (the identity for `m = k`).
    pub fn fr(&self, m: usize, k: usize) -> &SMat {
        self.rel[m][k].as_ref().expect("fr(m, k) needs m to be an ancestor of k")
    }

    /// `step_k j step_k^T`: a pseudo-inertia (or its rate) of `F_k` written in `F_λ(k)`. With
    /// `factored`, and where the link is axis-aligned, the congruence is taken in two factors,
    /// the motion's first (a revolute one through the double angle,
    /// [`kinematics::congruence_about_z`]) and then the link's, which only renames entries and
    /// adds its translation; otherwise by the step multiplied out. The factored form takes
    /// fewer operations when every entry of the result is used; when only some are, the whole
    /// step can take fewer.
    pub fn inertia_to_parent(&self, g: &mut Graph, k: usize, j: &SSym, factored: bool) -> SSym {
        let (link, motion) = &self.factors[k];
        if !factored || !kinematics::axis_aligned(g, link) {
            return kinematics::congruence(g, &self.steps[k], j);
        }
        let turned = if motion[0][0] == g.one() {
            kinematics::congruence(g, motion, j)
        } else {
            kinematics::congruence_about_z(g, (motion[0][0], motion[1][0]), j)
        };
        kinematics::congruence(g, link, &turned)
    }
}

/// Builds the frames from the constant links `C_k` (`C_k = S_λ(k) P_k`, `P_k` on the base),
/// the joint kinds and the coordinate each joint moves with, in the graph's current mode.
pub fn frames(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    coupling: &[(usize, f64)],
    links: &[SMat],
) -> Frames {
    let n = kinds.len();
    let factors: Vec<(SMat, SMat)> = (0..n)
        .map(|k| {
            let (coordinate, multiplier) = coupling[k];
            (links[k], kinematics::motion(g, kinds[k], coordinate as u8, multiplier))
        })
        .collect();
    let steps: Vec<SMat> = factors.iter().map(|(link, m)| kinematics::mul(g, link, m)).collect();
    let mut base: Vec<SMat> = Vec::with_capacity(n);
    for k in 0..n {
        let b = match topology.parent(k) {
            None => steps[k],
            Some(p) => kinematics::mul(g, &base[p], &steps[k]),
        };
        base.push(b);
    }
    let mut rel: Vec<Vec<Option<SMat>>> = Vec::with_capacity(n);
    for m in 0..n {
        let mut row = vec![None; n];
        row[m] = Some(kinematics::identity(g));
        for &k in &topology.subtree(m)[1..] {
            let up = row[topology.parent(k).expect("below m")].expect("parents come first");
            row[k] = Some(kinematics::mul(g, &up, &steps[k]));
        }
        rel.push(row);
    }
    Frames { steps, base, rel, factors }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Frame;
    use crate::sym::{Env, Evaluator, Var};

    /// A symmetric 4x4 of parameters, so that nothing folds.
    fn symbolic(g: &mut Graph, mass: bool) -> SSym {
        let zero = g.zero();
        let mut j = [[zero; 4]; 4];
        let mut k = 0;
        for r in 0..4 {
            for c in r..4 {
                if r == 3 && c == 3 && !mass {
                    continue;
                }
                j[r][c] = g.var(Var::Param(k));
                j[c][r] = j[r][c];
                k += 1;
            }
        }
        SSym(j)
    }

    fn entries(j: &SSym) -> Vec<crate::sym::Id> {
        j.0.iter().flatten().copied().collect()
    }

    /// The factored congruence (the motion's through the double angle, then the link's) and
    /// the step's multiplied out give the same matrix, for revolute and prismatic joints,
    /// mimic signs, links with quarter turns and translations, and a link that is not aligned
    /// (which takes the whole step either way).
    #[test]
    fn factored_congruences_equal_the_whole_steps() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let links: [Frame; 3] = [
            [[1.0, 0.0, 0.0, 0.1], [0.0, 0.0, -1.0, -0.3], [0.0, 1.0, 0.0, 0.2], [0.0, 0.0, 0.0, 1.0]],
            [[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.4], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
            [[h, -h, 0.0, 0.05], [h, h, 0.0, 0.0], [0.0, 0.0, 1.0, -0.1], [0.0, 0.0, 0.0, 1.0]],
        ];
        for kind in [JointKind::Revolute, JointKind::Prismatic] {
            for multiplier in [1.0, -1.0] {
                for (l, link) in links.iter().enumerate() {
                    let mut g = Graph::new(vec![0.0; 1]);
                    let c = kinematics::constant(&mut g, link);
                    assert_eq!(kinematics::axis_aligned(&g, &c), l < 2);
                    let f = frames(&mut g, &[kind], &Topology::chain(1), &[(0, multiplier)], &[c]);
                    for mass in [true, false] {
                        let j = symbolic(&mut g, mass);
                        let split = entries(&f.inertia_to_parent(&mut g, 0, &j, true));
                        let whole = entries(&f.inertia_to_parent(&mut g, 0, &j, false));
                        let params: Vec<f64> = (0..10).map(|k| 0.3 + 0.17 * k as f64 - 0.01 * (k * k) as f64).collect();
                        for q in [0.0, 0.7, -2.3] {
                            let env = Env { q: &[q], params: &params, ..Env::default() };
                            let a = Evaluator::new(&g, &split).eval(&g, &env);
                            let b = Evaluator::new(&g, &whole).eval(&g, &env);
                            for (x, y) in a.iter().zip(&b) {
                                assert!(
                                    (x - y).abs() <= 1e-14 * (1.0 + y.abs()),
                                    "{kind:?} {multiplier} link {l}: {a:?} vs {b:?}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
