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

/// The motion of a joint moving with coordinate j times `multiplier` (1 but for a mimic
/// joint): Rz(±(q_j + offset)) through j's sin/cos atoms for a multiplier of 1 or -1,
/// Rz(multiplier q_j) through `sin` and `cos` of the scaled coordinate for any other (a hand's
/// coupled finger joint), or Tz(multiplier q_j).
pub fn motion(g: &mut Graph, kind: JointKind, j: u8, multiplier: f64) -> SMat {
    let (z, o) = (g.zero(), g.one());
    match kind {
        JointKind::Revolute if multiplier.abs() != 1.0 => {
            let q = g.var(Var::Q(j));
            let angle = g.scale(q, multiplier);
            let (c, s) = (g.cos(angle), g.sin(angle));
            let ms = g.neg(s);
            [[c, ms, z, z], [s, c, z, z], [z, z, o, z], [z, z, z, o]]
        }
        JointKind::Revolute => {
            let c = g.var(Var::Cos(j));
            let s = g.var(Var::Sin(j));
            let (s, ms) = if multiplier < 0.0 { (g.neg(s), s) } else { (s, g.neg(s)) };
            [[c, ms, z, z], [s, c, z, z], [z, z, o, z], [z, z, z, o]]
        }
        JointKind::Prismatic => {
            let q = g.var(Var::Q(j));
            let q = if multiplier == 1.0 { q } else { g.scale(q, multiplier) };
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

/// A symmetric symbolic 4x4 matrix (a pseudo-inertia), stored whole.
#[derive(Clone, Debug)]
pub struct SSym(pub SMat);

impl SSym {
    /// All zeros.
    pub fn zero(g: &Graph) -> SSym {
        SSym([[g.zero(); 4]; 4])
    }
    /// A constant matrix.
    pub fn constant(g: &mut Graph, m: &[[f64; 4]; 4]) -> SSym {
        SSym(m.map(|row| row.map(|v| g.constant(v))))
    }
    /// The sum of two.
    pub fn add(&self, g: &mut Graph, other: &SSym) -> SSym {
        let mut out = self.0;
        for r in 0..4 {
            for c in 0..4 {
                out[r][c] = g.add(self.0[r][c], other.0[r][c]);
            }
        }
        SSym(out)
    }
}

/// `a j a^T` for a transform `a` and a symmetric `j`: the pseudo-inertia `j` expressed in the
/// frame `a` maps from. Only the upper triangle is computed.
pub fn congruence(g: &mut Graph, a: &SMat, j: &SSym) -> SSym {
    let zero = g.zero();
    // t = a j
    let mut t = [[zero; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            let terms: Vec<Id> =
                (0..4).filter(|&k| a[r][k] != zero && j.0[k][c] != zero).map(|k| g.mul(a[r][k], j.0[k][c])).collect();
            t[r][c] = g.sum(terms);
        }
    }
    let mut out = [[zero; 4]; 4];
    for r in 0..4 {
        for c in r..4 {
            let terms: Vec<Id> =
                (0..4).filter(|&k| t[r][k] != zero && a[c][k] != zero).map(|k| g.mul(t[r][k], a[c][k])).collect();
            out[r][c] = g.sum(terms);
            out[c][r] = out[r][c];
        }
    }
    SSym(out)
}

/// `X = A^T Q_i^T A`: joint i's derivative operator seen from the frame `A` leads to.
pub fn q_in_frame(g: &mut Graph, kind: JointKind, a: &SMat) -> SMat {
    let zero = g.zero();
    // Y = Q_i^T A has two nonzero rows (revolute: row0 = A row1, row1 = -A row0) or one
    // (prismatic: row3 = A row2).
    let rows: Vec<(usize, [Id; 4], f64)> = match kind {
        JointKind::Revolute => vec![(0, a[1], 1.0), (1, a[0], -1.0)],
        JointKind::Prismatic => vec![(3, a[2], 1.0)],
    };
    let mut x = [[zero; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            // X[r][c] = sum_m A[m][r] Y[m][c]
            let terms: Vec<(Id, f64)> = rows
                .iter()
                .filter(|(m, y, _)| a[*m][r] != zero && y[c] != zero)
                .map(|(m, y, sign)| (g.mul(a[*m][r], y[c]), *sign))
                .collect();
            x[r][c] = g.linear(terms, 0.0);
        }
    }
    x
}

/// `Trace(Q_k j x)`: for a revolute joint `(j x)[0][1] - (j x)[1][0]` (Q has -1 at (0,1) and
/// 1 at (1,0)), for a prismatic one `(j x)[3][2]`.
pub fn trace_q_jx(g: &mut Graph, kind: JointKind, j: &SSym, x: &SMat) -> Id {
    let zero = g.zero();
    let entry = |g: &mut Graph, r: usize, c: usize| -> Id {
        let terms: Vec<Id> =
            (0..4).filter(|&m| j.0[r][m] != zero && x[m][c] != zero).map(|m| g.mul(j.0[r][m], x[m][c])).collect();
        g.sum(terms)
    };
    match kind {
        JointKind::Revolute => {
            let a = entry(g, 0, 1);
            let b = entry(g, 1, 0);
            g.sub(a, b)
        }
        JointKind::Prismatic => entry(g, 3, 2),
    }
}

/// A symbolic 3-vector.
pub type V3 = [Id; 3];

/// `a x b`.
pub fn cross(g: &mut Graph, a: &V3, b: &V3) -> V3 {
    let mut out = [g.zero(); 3];
    for (i, o) in out.iter_mut().enumerate() {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let x = g.mul(a[j], b[k]);
        let y = g.mul(a[k], b[j]);
        *o = g.sub(x, y);
    }
    out
}

/// `a + b`.
pub fn add(g: &mut Graph, a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| g.add(a[i], b[i]))
}

/// `R v` for the rotation block of a transform, or `R^T v` when `transposed`.
pub fn rotate(g: &mut Graph, t: &SMat, v: &V3, transposed: bool) -> V3 {
    let r: [V3; 3] = std::array::from_fn(|i| std::array::from_fn(|k| if transposed { t[k][i] } else { t[i][k] }));
    mat_times(g, &r, v)
}

/// `M v` for a symbolic 3x3 and a vector, skipping exact zeros.
pub fn mat_times(g: &mut Graph, m: &[V3; 3], v: &V3) -> V3 {
    let zero = g.zero();
    std::array::from_fn(|i| {
        let terms: Vec<Id> =
            (0..3).filter(|&j| m[i][j] != zero && v[j] != zero).map(|j| g.mul(m[i][j], v[j])).collect();
        g.sum(terms)
    })
}
