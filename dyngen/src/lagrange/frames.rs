//! The tree's frames as graph expressions: each joint's step `C_k M_k(q_k)` from its parent's
//! frame `F_λ(k)` (the base for a joint on the base) to `F_k`, and their products.

use super::kinematics::{self, SMat};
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
}

impl Frames {
    /// The transform from `F_k` to `F_m`, `m` an ancestor of k or k (the identity for `m = k`).
    pub fn fr(&self, m: usize, k: usize) -> &SMat {
        self.rel[m][k].as_ref().expect("fr(m, k) needs m to be an ancestor of k")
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
    let steps: Vec<SMat> = (0..n)
        .map(|k| {
            let (coordinate, multiplier) = coupling[k];
            let m = kinematics::motion(g, kinds[k], coordinate as u8, multiplier);
            kinematics::mul(g, &links[k], &m)
        })
        .collect();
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
    Frames { steps, base, rel }
}
