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

#[cfg(test)]
mod tests {
    use super::*;

    /// The pseudo-inertia's rotational part about the origin, `tr(Sigma) 1 - Sigma`, is the
    /// centre-of-mass inertia moved by the parallel-axis theorem; carried through a rigid
    /// transform, the mass stays, the first moment is the moved centre of mass, and the inertia
    /// turns with the frame.
    #[test]
    fn a_pseudo_inertia_holds_the_parallel_axis_theorem() {
        let (m, c) = (2.5, [0.1, -0.2, 0.05]);
        let ic = [[0.3, 0.01, -0.02], [0.01, 0.4, 0.03], [-0.02, 0.03, 0.5]];
        let j = pseudo_inertia(m, &c, &ic);
        let trace = j[0][0] + j[1][1] + j[2][2];
        let c2: f64 = c.iter().map(|x| x * x).sum();
        for a in 0..3 {
            for b in 0..3 {
                let delta = if a == b { 1.0 } else { 0.0 };
                let about_origin = delta * trace - j[a][b];
                let parallel = ic[a][b] + m * (c2 * delta - c[a] * c[b]);
                assert!((about_origin - parallel).abs() < 1e-15, "[{a}][{b}]");
            }
            assert!((j[a][3] - m * c[a]).abs() < 1e-15 && j[3][a] == j[a][3]);
        }
        // A quarter turn about z and a shift.
        let s = [[0.0, -1.0, 0.0, 0.4], [1.0, 0.0, 0.0, -0.3], [0.0, 0.0, 1.0, 0.2], [0.0, 0.0, 0.0, 1.0]];
        let moved = transform_pseudo_inertia(&s, &j);
        assert_eq!(moved[3][3], m);
        let c_moved = [-c[1] + 0.4, c[0] - 0.3, c[2] + 0.2];
        let ic_moved =
            [[ic[1][1], -ic[1][0], -ic[1][2]], [-ic[0][1], ic[0][0], ic[0][2]], [-ic[2][1], ic[2][0], ic[2][2]]];
        let want = pseudo_inertia(m, &c_moved, &ic_moved);
        for a in 0..4 {
            for b in 0..4 {
                assert!((moved[a][b] - want[a][b]).abs() < 1e-14, "[{a}][{b}]: {} vs {}", moved[a][b], want[a][b]);
            }
        }
    }
}
