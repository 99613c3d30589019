//! The chain's frames as graph expressions: each joint's step `C_k M_k(q_k)` from the frame
//! after the previous motion, `F_{k-1}`, to `F_k`, and their products.

use super::kinematics::{self, SMat};
use crate::robot::JointKind;
use crate::sym::Graph;

/// The frames of a chain: `steps[k]` maps `F_k` coordinates to `F_{k-1}` (`F_{-1}` the base),
/// `base[k]` maps `F_k` to the base, and `fr(m, k)` maps `F_k` to `F_m` for `m <= k`.
#[derive(Clone, Debug)]
pub struct Frames {
    /// `C_k M_k(q_k)`.
    pub steps: Vec<SMat>,
    /// `steps[0] .. steps[k]`.
    pub base: Vec<SMat>,
    rel: Vec<Vec<SMat>>,
}

impl Frames {
    /// The transform from `F_k` to `F_m`, `m <= k` (the identity for `m = k`).
    pub fn fr(&self, m: usize, k: usize) -> &SMat {
        &self.rel[m][k - m]
    }
}

/// Builds the frames from the constant links `C_k` (`C_0 = P_0`, `C_k = S_{k-1} P_k`) and the
/// joint kinds, in the graph's current mode.
pub fn frames(g: &mut Graph, kinds: &[JointKind], links: &[SMat]) -> Frames {
    let n = kinds.len();
    let steps: Vec<SMat> = (0..n)
        .map(|k| {
            let m = kinematics::motion(g, kinds[k], k as u8);
            kinematics::mul(g, &links[k], &m)
        })
        .collect();
    let mut base: Vec<SMat> = Vec::with_capacity(n);
    for k in 0..n {
        let b = if k == 0 { steps[0] } else { kinematics::mul(g, &base[k - 1], &steps[k]) };
        base.push(b);
    }
    let mut rel: Vec<Vec<SMat>> = Vec::with_capacity(n);
    for m in 0..n {
        let mut row = vec![kinematics::identity(g)];
        for k in m + 1..n {
            let next = kinematics::mul(g, &row[k - m - 1], &steps[k]);
            row.push(next);
        }
        rel.push(row);
    }
    Frames { steps, base, rel }
}
