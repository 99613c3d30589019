//! Kinematics the dynamics already builds: the tip frame's pose and its geometric Jacobian.

use super::kinematics::{self, SMat, V3, cross};
use crate::robot::JointKind;
use crate::robot::Topology;
use crate::sym::{Graph, Id};

/// The tip frame in the base frame, `base[N-1] * tip` with `tip` the constant offset from
/// `F_{N-1}` to the tip frame (`S_N` for a DH table).
pub fn pose(g: &mut Graph, base: &[SMat], tip: &SMat) -> SMat {
    kinematics::mul(g, base.last().expect("a chain has a joint"), tip)
}

/// The joints that move the tip: those supporting the last joint (all of them on a chain).
pub fn tip_support(topology: &Topology) -> Vec<usize> {
    topology.support(topology.len() - 1)
}

/// The geometric Jacobian of the tip frame's origin, `[row][joint]`, rows `[vx, vy, vz, wx,
/// wy, wz]` in base-frame axes: column j is `[z_j x (p - p_j); z_j]` for a revolute joint and
/// `[z_j; 0]` for a prismatic one, with `z_j` and `p_j` the axis and origin of `F_j` (the
/// joint's axis is its z) and `p` the tip's origin. Columns of joints outside `support` (the
/// joints that move the frame) are zero.
pub fn jacobian(g: &mut Graph, kinds: &[JointKind], support: &[usize], base: &[SMat], pose: &SMat) -> Vec<Vec<Id>> {
    let n = kinds.len();
    let zero = g.zero();
    let tip: V3 = [pose[0][3], pose[1][3], pose[2][3]];
    let mut j = vec![vec![zero; n]; 6];
    for &k in support {
        let b = &base[k];
        let z: V3 = [b[0][2], b[1][2], b[2][2]];
        let (v, w) = match kinds[k] {
            JointKind::Revolute => {
                let r: V3 = std::array::from_fn(|a| g.sub(tip[a], b[a][3]));
                (cross(g, &z, &r), z)
            }
            JointKind::Prismatic => (z, [zero; 3]),
        };
        for a in 0..3 {
            j[a][k] = v[a];
            j[a + 3][k] = w[a];
        }
    }
    j
}
