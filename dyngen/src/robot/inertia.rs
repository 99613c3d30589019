//! Inertia tensors: from shapes with the textbook formulas, rigid combination of bodies, and
//! the physical checks.

use super::{Frame, Inertial};

/// An axis of the link frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl Axis {
    /// 0, 1 or 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// A solid whose inertia about its centre of mass is known in closed form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A slender rod of the given length along `axis`.
    Rod {
        /// The rod's direction.
        axis: Axis,
        /// Its length.
        length: f64,
    },
    /// A rectangular box: `length` along `axis`, `width` along the next axis (x->y->z->x),
    /// `height` along the one after.
    Box {
        /// The length direction.
        axis: Axis,
        /// Extent along `axis`.
        length: f64,
        /// Extent along the next axis.
        width: f64,
        /// Extent along the axis after that.
        height: f64,
    },
    /// A solid cylinder along `axis`.
    Cylinder {
        /// The cylinder's axis.
        axis: Axis,
        /// Radius.
        radius: f64,
        /// Length.
        length: f64,
    },
}

impl Shape {
    /// The inertia tensor about the centre of mass, in link-frame axes.
    pub fn inertia(&self, mass: f64) -> [[f64; 3]; 3] {
        // Principal moments about (axis, next, after).
        let (axis, moments) = match *self {
            Shape::Rod { axis, length } => {
                let perp = mass * length * length / 12.0;
                (axis, [0.0, perp, perp])
            }
            Shape::Box { axis, length, width, height } => {
                let (l2, a2, b2) = (length * length, width * width, height * height);
                (axis, [mass * (a2 + b2) / 12.0, mass * (b2 + l2) / 12.0, mass * (a2 + l2) / 12.0])
            }
            Shape::Cylinder { axis, radius, length } => {
                let perp = mass * (3.0 * radius * radius + length * length) / 12.0;
                (axis, [mass * radius * radius / 2.0, perp, perp])
            }
        };
        let mut out = [[0.0; 3]; 3];
        for (k, m) in moments.iter().enumerate() {
            let i = (axis.index() + k) % 3;
            out[i][i] = *m;
        }
        out
    }
}

/// Principal moments of a symmetric inertia tensor, ascending: the eigenvalues of a
/// symmetric 3x3 matrix by cyclic Jacobi rotations, which converge to rounding even for
/// repeated moments (a rod, a cylinder). Small enough to keep a linear-algebra crate out of
/// the generator's build.
pub fn principal_moments(a: &[[f64; 3]; 3]) -> [f64; 3] {
    let mut ev = principal_axes(a).0;
    ev.sort_by(f64::total_cmp);
    ev
}

/// The eigenvalues of a symmetric 3x3 matrix and its eigenvectors (the columns of the second),
/// `a = V diag(λ) V^T`, by the cyclic Jacobi rotations of `principal_moments`, unsorted.
pub fn principal_axes(a: &[[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut m = *a;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let scale: f64 = m.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
    for _sweep in 0..64 {
        let off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
        if off <= (f64::EPSILON * scale).powi(2) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if m[p][q] == 0.0 {
                continue;
            }
            // The rotation in the (p, q) plane that zeroes m[p][q] (Golub & Van Loan 8.5.2).
            let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            let mut j = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            j[p][p] = c;
            j[q][q] = c;
            j[p][q] = s;
            j[q][p] = -s;
            let mut next = [[0.0; 3]; 3];
            for r in 0..3 {
                for k in 0..3 {
                    next[r][k] = (0..3)
                        .flat_map(|x| (0..3).map(move |y| (x, y)))
                        .map(|(x, y)| j[x][r] * m[x][y] * j[y][k])
                        .sum();
                }
            }
            m = next;
            v = std::array::from_fn(|r| std::array::from_fn(|k| (0..3).map(|x| v[r][x] * j[x][k]).sum()));
        }
    }
    ([m[0][0], m[1][1], m[2][2]], v)
}

/// The inertial data of bodies welded together, in a common frame: `parts` holds each body's
/// data in its own frame and the transform from that frame to the common one. Masses add,
/// first moments add, and second moments add about the common origin (parallel axes).
pub fn combine(parts: &[(Frame, Inertial)]) -> Inertial {
    let mut mass = 0.0;
    let mut moment = [0.0; 3];
    // Rotational inertia about the common origin, tensor form.
    let mut about_origin = [[0.0; 3]; 3];
    for (t, body) in parts {
        let r = |i: usize, j: usize| t[i][j];
        let c: [f64; 3] = std::array::from_fn(|i| t[i][3] + (0..3).map(|k| r(i, k) * body.com[k]).sum::<f64>());
        let m = body.mass;
        mass += m;
        for i in 0..3 {
            moment[i] += m * c[i];
        }
        let c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        for i in 0..3 {
            for j in 0..3 {
                let rotated: f64 = (0..3)
                    .flat_map(|a| (0..3).map(move |b| (a, b)))
                    .map(|(a, b)| r(i, a) * body.inertia[a][b] * r(j, b))
                    .sum();
                let shift = m * (if i == j { c2 } else { 0.0 } - c[i] * c[j]);
                about_origin[i][j] += rotated + shift;
            }
        }
    }
    let com = if mass > 0.0 { moment.map(|h| h / mass) } else { [0.0; 3] };
    let c2 = com[0] * com[0] + com[1] * com[1] + com[2] * com[2];
    let inertia = std::array::from_fn(|i| {
        std::array::from_fn(|j| about_origin[i][j] - mass * (if i == j { c2 } else { 0.0 } - com[i] * com[j]))
    });
    Inertial { mass, com, inertia }
}

/// The tolerance for "negative" moments and triangle violations, relative to the largest moment.
const REL_TOL: f64 = 1e-9;

/// Moments this small (kg m^2) are zero written with rounding noise, whatever the others are:
/// files write a massless link's tensor as `1e-35`s of both signs.
const ABS_TOL: f64 = 1e-15;

/// Whether the tensor is positive semi-definite (up to rounding).
pub fn is_positive_semidefinite(moments: &[f64; 3]) -> bool {
    let scale = moments.iter().fold(0.0_f64, |a, m| a.max(m.abs()));
    moments[0] >= -(REL_TOL * scale + ABS_TOL)
}

/// The first triangle inequality the principal moments violate, as text.
pub fn triangle_violation(moments: &[f64; 3]) -> Option<String> {
    let scale = moments.iter().fold(0.0_f64, |a, m| a.max(m.abs()));
    // A tensor within rounding of zero (a massless link written as `1e-35`s) is no body's.
    if scale <= ABS_TOL {
        return None;
    }
    let [a, b, c] = *moments;
    // Sorted ascending, so only the largest can exceed the sum of the other two.
    (c > a + b + REL_TOL * scale).then(|| {
        format!("its principal moments ({a}, {b}, {c}) violate the triangle inequality: {c} > {a} + {b}, which no real body has")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn textbook_shapes() {
        let rod = Shape::Rod { axis: Axis::X, length: 2.0 }.inertia(3.0);
        assert_eq!(rod, [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        let cyl = Shape::Cylinder { axis: Axis::Z, radius: 1.0, length: 2.0 }.inertia(12.0);
        assert_eq!(cyl, [[7.0, 0.0, 0.0], [0.0, 7.0, 0.0], [0.0, 0.0, 6.0]]);
        // Box 1 (along y) x 2 (along z) x 3 (along x): Ixx = m(b^2 + c^2)/12 with b, c the other sides.
        let b = Shape::Box { axis: Axis::Y, length: 1.0, width: 2.0, height: 3.0 }.inertia(12.0);
        assert_eq!(b, [[5.0, 0.0, 0.0], [0.0, 13.0, 0.0], [0.0, 0.0, 10.0]]);
    }

    #[test]
    fn combining_bodies_uses_parallel_axes() {
        use super::super::{IDENTITY, frame_mul, rot_z, translate};
        // Two 1 kg point masses at x = +-1: mass 2, COM 0, Iyy = Izz = 2.
        let point = Inertial { mass: 1.0, com: [0.0; 3], inertia: [[0.0; 3]; 3] };
        let both = combine(&[(translate(1.0, 0.0, 0.0), point), (translate(-1.0, 0.0, 0.0), point)]);
        assert_eq!(both.mass, 2.0);
        assert_eq!(both.com, [0.0; 3]);
        assert_eq!(both.inertia, [[0.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]);
        // A rod along x, turned 90 degrees about z, lies along y: its Ixx and Iyy swap.
        let rod = Inertial {
            mass: 3.0,
            com: [0.5, 0.0, 0.0],
            inertia: Shape::Rod { axis: Axis::X, length: 2.0 }.inertia(3.0),
        };
        let turned = combine(&[(frame_mul(&rot_z((0.0, 1.0)), &IDENTITY), rod)]);
        assert_eq!(turned.com, [0.0, 0.5, 0.0]);
        assert_eq!(turned.inertia[0][0], 1.0);
        assert_eq!(turned.inertia[1][1], 0.0);
        // Off-diagonal products keep their sign convention (tensor elements) when shifted back.
        let skew = Inertial {
            mass: 2.0,
            com: [0.1, 0.2, 0.0],
            inertia: [[1.0, -0.1, 0.0], [-0.1, 2.0, 0.0], [0.0, 0.0, 2.5]],
        };
        let same = combine(&[(IDENTITY, skew)]);
        for i in 0..3 {
            for j in 0..3 {
                assert!((same.inertia[i][j] - skew.inertia[i][j]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn checks() {
        let m = principal_moments(&[[1.0, 0.5, 0.0], [0.5, 1.0, 0.0], [0.0, 0.0, 1.5]]);
        assert!((m[0] - 0.5).abs() < 1e-12 && (m[1] - 1.5).abs() < 1e-12 && (m[2] - 1.5).abs() < 1e-12, "{m:?}");
        // A rotated diag(1, 2, 3): R diag R^T with R about (1, 1, 1) / sqrt 3 by 0.7 rad.
        let (c, s) = (0.7f64.cos(), 0.7f64.sin());
        let u = [1.0 / 3f64.sqrt(); 3];
        let r = |i: usize, j: usize| {
            let cross = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
            f64::from(u8::from(i == j)) * c + s * cross[i][j] + (1.0 - c) * u[i] * u[j]
        };
        let mut a = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = (0..3).map(|k| r(i, k) * (k as f64 + 1.0) * r(j, k)).sum();
            }
        }
        let m = principal_moments(&a);
        for (got, want) in m.iter().zip([1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-12, "{m:?}");
        }
        assert!(is_positive_semidefinite(&m));
        assert!(triangle_violation(&m).is_none());
        assert!(!is_positive_semidefinite(&principal_moments(&[[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]])));
        assert!(triangle_violation(&[0.0, 0.0, 0.35]).is_some());
    }
}
