//! Symbolic homogeneous transforms: the joint motions `M_i(q_i)`, products of transforms,
//! and the derivative operator `Q_i` applied to them.

use crate::robot::{Frame, JointKind};
use crate::sym::{Graph, Id, Var};

/// A symbolic 4x4 matrix, row-major.
pub type SMat = [[Id; 4]; 4];

/// A constant matrix as graph nodes.
pub fn constant(g: &mut Graph, f: &Frame) -> SMat {
    f.map(|row| row.map(|v| g.constant(v)))
}

/// The motion of joint j: Rz(q_j + offset) through its sin/cos atoms, or Tz(q_j).
pub fn motion(g: &mut Graph, kind: JointKind, j: u8) -> SMat {
    let (z, o) = (g.zero(), g.one());
    match kind {
        JointKind::Revolute => {
            let c = g.var(Var::Cos(j));
            let s = g.var(Var::Sin(j));
            let ms = g.neg(s);
            [[c, ms, z, z], [s, c, z, z], [z, z, o, z], [z, z, z, o]]
        }
        JointKind::Prismatic => {
            let q = g.var(Var::Q(j));
            [[o, z, z, z], [z, o, z, z], [z, z, o, q], [z, z, z, o]]
        }
    }
}

/// The identity.
pub fn identity(g: &Graph) -> SMat {
    let (z, o) = (g.zero(), g.one());
    [[o, z, z, z], [z, o, z, z], [z, z, o, z], [z, z, z, o]]
}

/// `a * b`, skipping exact zeros.
pub fn mul(g: &mut Graph, a: &SMat, b: &SMat) -> SMat {
    let zero = g.zero();
    let mut out = [[zero; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            let terms: Vec<Id> =
                (0..4).filter(|&k| a[i][k] != zero && b[k][j] != zero).map(|k| g.mul(a[i][k], b[k][j])).collect();
            out[i][j] = g.sum(terms);
        }
    }
    out
}

/// `Q_j * x`: the derivative of a joint's motion, which commutes with the motion itself.
/// For a revolute joint Q = [[0,-1,0,0],[1,0,0,0],0,0]; for a prismatic one Q has a single 1 at (2,3).
pub fn apply_q(g: &mut Graph, kind: JointKind, x: &SMat) -> SMat {
    let zero = g.zero();
    let mut out = [[zero; 4]; 4];
    match kind {
        JointKind::Revolute => {
            out[0] = x[1].map(|v| g.neg(v));
            out[1] = x[0];
        }
        JointKind::Prismatic => out[2] = x[3],
    }
    out
}

/// `m * v` for a homogeneous vector.
pub fn mul_vec(g: &mut Graph, m: &SMat, v: &[Id; 4]) -> [Id; 4] {
    let zero = g.zero();
    let mut out = [zero; 4];
    for (i, o) in out.iter_mut().enumerate() {
        let terms: Vec<Id> =
            (0..4).filter(|&k| m[i][k] != zero && v[k] != zero).map(|k| g.mul(m[i][k], v[k])).collect();
        *o = g.sum(terms);
    }
    out
}

/// `Trace(a * j * b^T)` for a constant symmetric `j`.
pub fn trace_ajbt(g: &mut Graph, a: &SMat, j: &[[f64; 4]; 4], b: &SMat) -> Id {
    let zero = g.zero();
    let mut terms = Vec::new();
    for r in 0..4 {
        for (x, jrow) in j.iter().enumerate() {
            if a[r][x] == zero {
                continue;
            }
            for (y, &jxy) in jrow.iter().enumerate() {
                if jxy == 0.0 || b[r][y] == zero {
                    continue;
                }
                let p = g.mul(a[r][x], b[r][y]);
                terms.push((p, jxy));
            }
        }
    }
    g.linear(terms, 0.0)
}
