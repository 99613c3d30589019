//! Gravity in the lecture's form, `G_i = -sum_p m_p g^T U_pi r_p`, and the potential energy.

use super::frames::Frames;
use super::kinematics;
use crate::robot::JointKind;
use crate::sym::{Graph, Id, Mode};

/// `G_i = -g^T R(F_i) Q_i sum_{j >= i} m_j Fr[i][j] p_j`, with `p_j` the centre of mass of link
/// j in `F_j` (homogeneous). Canonical: here flattening measured cheaper.
pub fn gravity(
    g: &mut Graph,
    kinds: &[JointKind],
    frames: &Frames,
    mass: &[Id],
    com: &[[Id; 4]],
    grav: [Id; 3],
) -> Vec<Id> {
    g.in_mode(Mode::CANONICAL, |g| {
        let n = kinds.len();
        let zero = g.zero();
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let mut moment = [zero; 4];
            for j in i..n {
                if mass[j] == zero {
                    continue;
                }
                let p = com[j].map(|v| g.mul(mass[j], v));
                let h = kinematics::mul_vec(g, frames.fr(i, j), &p);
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

/// `P = -sum_j m_j g^T (T_j r_j)`, zero at the base origin.
pub fn potential_energy(g: &mut Graph, frames: &Frames, mass: &[Id], com: &[[Id; 4]], grav: [Id; 3]) -> Id {
    g.in_mode(Mode::CANONICAL, |g| {
        let zero = g.zero();
        let mut terms = Vec::new();
        for j in 0..mass.len() {
            if mass[j] == zero {
                continue;
            }
            let pos = kinematics::mul_vec(g, &frames.base[j], &com[j]);
            for a in 0..3 {
                if grav[a] != zero {
                    let t = g.product([pos[a], mass[j], grav[a]]);
                    terms.push((t, -1.0));
                }
            }
        }
        g.linear(terms, 0.0)
    })
}
