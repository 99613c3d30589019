//! Gravity in the lecture's form, `G_i = -sum_p m_p g^T U_pi r_p`, and the potential energy.

use super::frames::Frames;
use super::kinematics;
use crate::robot::JointKind;
use crate::robot::Topology;
use crate::sym::{Graph, Id, Mode};

/// `G_i = -g^T R(F_i) Q_i sum_{j in subtree(i)} Fr[i][j] m_j p_j`, with `m_j p_j` the first
/// moment of link j in `F_j` (homogeneous); on a chain the subtree of i is `j >= i`.
/// Canonical: here flattening measured cheaper.
pub fn gravity(
    g: &mut Graph,
    kinds: &[JointKind],
    topology: &Topology,
    frames: &Frames,
    moment: &[[Id; 4]],
    grav: [Id; 3],
) -> Vec<Id> {
    g.in_mode(Mode::CANONICAL, |g| {
        let n = kinds.len();
        let zero = g.zero();
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let mut total = [zero; 4];
            for &j in topology.subtree(i) {
                if moment[j] == [zero; 4] {
                    continue;
                }
                let h = kinematics::mul_vec(g, frames.fr(i, j), &moment[j]);
                for a in 0..4 {
                    total[a] = g.add(total[a], h[a]);
                }
            }
            // Q_i applied to the moment, then rotated to the base.
            let qm = match kinds[i] {
                JointKind::Revolute => [g.neg(total[1]), total[0], zero],
                JointKind::Prismatic => [zero, zero, total[3]],
            };
            let mut terms = Vec::new();
            for (a, &ga) in grav.iter().enumerate() {
                for (b, &qb) in qm.iter().enumerate() {
                    if ga != zero {
                        let t = g.product([frames.base[i][a][b], qb, ga]);
                        terms.push((t, -1.0));
                    }
                }
            }
            out.push(g.linear(terms, 0.0));
        }
        out
    })
}

/// `P = -sum_j g^T (T_j m_j r_j)`, zero at the base origin.
pub fn potential_energy(g: &mut Graph, frames: &Frames, moment: &[[Id; 4]], grav: [Id; 3]) -> Id {
    g.in_mode(Mode::CANONICAL, |g| {
        let zero = g.zero();
        let mut terms = Vec::new();
        for j in 0..moment.len() {
            if moment[j] == [zero; 4] {
                continue;
            }
            let pos = kinematics::mul_vec(g, &frames.base[j], &moment[j]);
            for a in 0..3 {
                if grav[a] != zero {
                    let t = g.mul(pos[a], grav[a]);
                    terms.push((t, -1.0));
                }
            }
        }
        g.linear(terms, 0.0)
    })
}
