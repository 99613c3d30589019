//! MJCF's geometry: the five ways it writes an orientation, and the mass and inertia of its
//! primitive geoms as MuJoCo computes them (uniform density, solid).

use super::super::{Frame, IDENTITY, Inertial};

/// A rotation matrix, row-major.
pub type Rot = [[f64; 3]; 3];

/// The rotation of a quaternion written `w x y z` (MJCF's order), normalised; `None` for a
/// zero one.
pub fn quat_wxyz([w, x, y, z]: [f64; 4]) -> Option<Rot> {
    let n = (w * w + x * x + y * y + z * z).sqrt();
    if n == 0.0 {
        return None;
    }
    let (w, x, y, z) = (w / n, x / n, y / n, z / n);
    Some([
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
    ])
}

/// The rotation by `angle` (radians) about `axis`, normalised; `None` for a zero axis.
pub fn axis_angle(axis: [f64; 3], angle: f64) -> Option<Rot> {
    let n = norm(axis);
    if n == 0.0 {
        return None;
    }
    let [x, y, z] = axis.map(|a| a / n);
    let (s, c) = (angle / 2.0).sin_cos();
    quat_wxyz([c, s * x, s * y, s * z])
}

/// MJCF's `euler`: three rotations about the axes `seq` names, each by its angle (radians);
/// a lower-case letter turns about the axis as already turned (intrinsic), an upper-case one
/// about the fixed frame's (extrinsic), as MuJoCo composes them.
pub fn euler(angles: [f64; 3], seq: [u8; 3]) -> Rot {
    let mut r = identity();
    for (k, &letter) in seq.iter().enumerate() {
        let axis = match letter.to_ascii_lowercase() {
            b'x' => [1.0, 0.0, 0.0],
            b'y' => [0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 1.0],
        };
        let turn = axis_angle(axis, angles[k]).unwrap_or_else(identity);
        r = if letter.is_ascii_lowercase() { mul(&r, &turn) } else { mul(&turn, &r) };
    }
    r
}

/// MJCF's `xyaxes`: the frame's x axis, and its y axis made orthogonal to x; z = x × y. `None`
/// when x is zero or y is parallel to it.
pub fn xy_axes(x: [f64; 3], y: [f64; 3]) -> Option<Rot> {
    let nx = norm(x);
    if nx == 0.0 {
        return None;
    }
    let x = x.map(|v| v / nx);
    let d = dot(x, y);
    let y = [y[0] - d * x[0], y[1] - d * x[1], y[2] - d * x[2]];
    let ny = norm(y);
    if ny < 1e-12 {
        return None;
    }
    let y = y.map(|v| v / ny);
    let z = cross(x, y);
    Some(std::array::from_fn(|i| [x[i], y[i], z[i]]))
}

/// MJCF's `zaxis`: the smallest rotation that takes z to the given direction. `None` for a
/// zero one.
pub fn z_axis(v: [f64; 3]) -> Option<Rot> {
    let n = norm(v);
    if n == 0.0 {
        return None;
    }
    let v = v.map(|a| a / n);
    let z = [0.0, 0.0, 1.0];
    let axis = cross(z, v);
    let s = norm(axis);
    if s < 1e-14 {
        // Along z already, or opposite: a half turn about x, as MuJoCo turns it.
        return Some(if v[2] > 0.0 { identity() } else { axis_angle([1.0, 0.0, 0.0], std::f64::consts::PI)? });
    }
    axis_angle(axis, s.atan2(dot(z, v)))
}

/// The frame of a position and a rotation.
pub fn frame(pos: [f64; 3], r: &Rot) -> Frame {
    let mut t = IDENTITY;
    for i in 0..3 {
        t[i][..3].copy_from_slice(&r[i]);
        t[i][3] = pos[i];
    }
    t
}

/// The identity rotation.
pub fn identity() -> Rot {
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
}

fn mul(a: &Rot, b: &Rot) -> Rot {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

pub fn norm(v: [f64; 3]) -> f64 {
    dot(v, v).sqrt()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// A primitive geom's type, with its sizes as MuJoCo reads them (half-lengths).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Primitive {
    /// Radius.
    Sphere(f64),
    /// Radius and half-length of the cylinder between the caps, along z.
    Capsule(f64, f64),
    /// Radius and half-length, along z.
    Cylinder(f64, f64),
    /// The three semi-axes.
    Ellipsoid([f64; 3]),
    /// The three half-sizes.
    Box([f64; 3]),
}

impl Primitive {
    /// The volume.
    pub fn volume(self) -> f64 {
        use std::f64::consts::PI;
        match self {
            Primitive::Sphere(r) => 4.0 / 3.0 * PI * r * r * r,
            Primitive::Capsule(r, h) => 4.0 / 3.0 * PI * r * r * r + PI * r * r * 2.0 * h,
            Primitive::Cylinder(r, h) => PI * r * r * 2.0 * h,
            Primitive::Ellipsoid([a, b, c]) => 4.0 / 3.0 * PI * a * b * c,
            Primitive::Box([a, b, c]) => 8.0 * a * b * c,
        }
    }

    /// The principal moments about the centre (the geom's axes) of the solid of this `density`,
    /// with its mass: MuJoCo's formulas, the capsule as a cylinder and two hemispheres.
    pub fn inertia(self, density: f64) -> (f64, [f64; 3]) {
        use std::f64::consts::PI;
        let mass = density * self.volume();
        let moments = match self {
            Primitive::Sphere(r) => [2.0 / 5.0 * mass * r * r; 3],
            Primitive::Capsule(r, half) => {
                let h = 2.0 * half;
                let spheres = density * 4.0 / 3.0 * PI * r * r * r;
                let cylinder = density * PI * r * r * h;
                let across = cylinder * (3.0 * r * r + h * h) / 12.0
                    + spheres * (2.0 * r * r / 5.0 + h * h / 4.0 + 3.0 * h * r / 8.0);
                [across, across, cylinder * r * r / 2.0 + spheres * 2.0 * r * r / 5.0]
            }
            Primitive::Cylinder(r, half) => {
                let h = 2.0 * half;
                let across = mass * (3.0 * r * r + h * h) / 12.0;
                [across, across, mass * r * r / 2.0]
            }
            Primitive::Ellipsoid([a, b, c]) => {
                [mass * (b * b + c * c) / 5.0, mass * (a * a + c * c) / 5.0, mass * (a * a + b * b) / 5.0]
            }
            Primitive::Box([a, b, c]) => {
                [mass * (b * b + c * c) / 3.0, mass * (a * a + c * c) / 3.0, mass * (a * a + b * b) / 3.0]
            }
        };
        (mass, moments)
    }

    /// The inertial data of the solid in its own frame.
    pub fn inertial(self, density: f64) -> Inertial {
        let (mass, [a, b, c]) = self.inertia(density);
        Inertial { mass, com: [0.0; 3], inertia: [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]] }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Rot, b: &Rot) -> bool {
        (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() < 1e-12))
    }

    /// The five forms agree on the same turn: a quarter turn about z.
    #[test]
    fn the_orientation_forms_agree() {
        let h = std::f64::consts::FRAC_PI_2;
        let want = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert!(close(&quat_wxyz([s, 0.0, 0.0, s]).unwrap(), &want));
        assert!(close(&axis_angle([0.0, 0.0, 2.0], h).unwrap(), &want));
        assert!(close(&euler([0.0, 0.0, h], *b"xyz"), &want));
        assert!(close(&xy_axes([0.0, 1.0, 0.0], [-1.0, 0.3, 0.0]).unwrap(), &want));
        // zaxis turns z onto x by a quarter turn about y.
        let zx = z_axis([1.0, 0.0, 0.0]).unwrap();
        assert!((zx[0][2] - 1.0).abs() < 1e-12 && (zx[1][1] - 1.0).abs() < 1e-12);
    }

    /// Intrinsic x then y is extrinsic y then x: `xyz` is `ZYX` read backwards.
    #[test]
    fn intrinsic_euler_is_extrinsic_reversed() {
        let a = [0.3, -0.7, 1.1];
        assert!(close(&euler(a, *b"xyz"), &euler([a[2], a[1], a[0]], *b"ZYX")));
        assert!(!close(&euler(a, *b"xyz"), &euler(a, *b"XYZ")));
    }

    /// The capsule of zero length is the sphere; the box's moments are the textbook's.
    #[test]
    fn primitive_inertias() {
        let (m, s) = Primitive::Sphere(0.1).inertia(1000.0);
        let (mc, c) = Primitive::Capsule(0.1, 0.0).inertia(1000.0);
        assert!((m - mc).abs() < 1e-12 && (0..3).all(|k| (s[k] - c[k]).abs() < 1e-12));
        let (mb, b) = Primitive::Box([0.1, 0.2, 0.3]).inertia(1.0);
        assert!((mb - 0.048).abs() < 1e-15);
        assert!((b[0] - mb * (0.16 + 0.36) / 12.0).abs() < 1e-15);
    }
}
