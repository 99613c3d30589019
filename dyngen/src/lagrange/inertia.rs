//! Link inertias as the model uses them: the pseudo-inertia `J` of each link in the frame right
//! after its joint's motion.

use crate::robot::Frame;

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
pub fn transform_pseudo_inertia(s: &Frame, j: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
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
