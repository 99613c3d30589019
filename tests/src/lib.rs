//! Test support: an independent numeric reference for robot dynamics.
//!
//! [`rne`] is a recursive Newton-Euler written from the DH table directly, in world
//! coordinates with nalgebra, sharing nothing with dyngen's symbolic path but the parsed
//! description. The mass matrix, gravity, Coriolis terms and energies are derived from it.

// Index loops mirror the joint subscripts of the Newton-Euler recursion.
#![allow(clippy::needless_range_loop)]

pub mod synthetic;

use dyngen::robot::{DhConvention, JointKind, Robot};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Vector3};

/// The A_i matrix of joint i at position q, straight from the DH row.
pub fn dh_transform(robot: &Robot, i: usize, q: f64) -> Matrix4<f64> {
    let j = &robot.joints[i];
    let dh = j.dh.expect("a DH robot");
    let (theta, d) = match j.kind {
        JointKind::Revolute => (dh.theta.radians + q, dh.d),
        JointKind::Prismatic => (dh.theta.radians, dh.d + q),
    };
    let rz = rot(Vector3::z(), theta);
    let rx = rot(Vector3::x(), dh.alpha.radians);
    let tz = trans(Vector3::new(0.0, 0.0, d));
    let tx = trans(Vector3::new(dh.a, 0.0, 0.0));
    match robot.convention.expect("a DH robot") {
        DhConvention::Standard => rz * tz * tx * rx,
        DhConvention::Modified => rx * tx * rz * tz,
    }
}

fn frame(f: &dyngen::robot::Frame) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| f[i][j])
}

fn rot(axis: Vector3<f64>, angle: f64) -> Matrix4<f64> {
    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle).to_homogeneous()
}

fn trans(v: Vector3<f64>) -> Matrix4<f64> {
    Matrix4::new_translation(&v)
}

fn origin(t: &Matrix4<f64>) -> Vector3<f64> {
    t.fixed_view::<3, 1>(0, 3).into_owned()
}

fn rotation(t: &Matrix4<f64>) -> Matrix3<f64> {
    t.fixed_view::<3, 3>(0, 0).into_owned()
}

/// World-frame kinematics of every link.
struct Kinematics {
    /// Link frames T_i.
    frames: Vec<Matrix4<f64>>,
    /// Joint axes and a point on each, in world coordinates.
    axes: Vec<(Vector3<f64>, Vector3<f64>)>,
}

fn kinematics(robot: &Robot, q: &[f64]) -> Kinematics {
    let mut frames = Vec::new();
    let mut axes = Vec::new();
    let mut t = Matrix4::identity();
    for (i, j) in robot.joints.iter().enumerate() {
        let (next, axis_frame) = match robot.convention {
            // DH robots straight from the table. Standard DH: joint i moves about z_{i-1};
            // modified DH: about z_i.
            Some(conv) => {
                let next = t * dh_transform(robot, i, q[i]);
                (next, if conv == DhConvention::Standard { t } else { next })
            }
            // Other robots from their fixed transforms: A_i = P_i M(q_i) S_i about P_i's z.
            None => {
                let before = t * frame(&j.before);
                let motion = match j.kind {
                    JointKind::Revolute => rot(Vector3::z(), q[i] + j.angle_offset),
                    JointKind::Prismatic => trans(Vector3::new(0.0, 0.0, q[i])),
                };
                (before * motion * frame(&j.after), before)
            }
        };
        axes.push((rotation(&axis_frame).column(2).into_owned(), origin(&axis_frame)));
        frames.push(next);
        t = next;
    }
    Kinematics { frames, axes }
}

/// Which terms [`rne`] includes.
#[derive(Clone, Copy)]
pub struct Terms {
    /// Gravity.
    pub gravity: bool,
    /// Friction b(qd).
    pub friction: bool,
}

/// Friction at the joints, as the robot file defines it: the motor's reflected through the
/// gear (Robotics Toolbox convention) plus the joint's own (URDF `<dynamics>`).
pub fn friction(robot: &Robot, qd: &[f64]) -> DVector<f64> {
    DVector::from_fn(robot.dof(), |i, _| {
        let j = &robot.joints[i];
        let a = &j.actuator;
        let n = a.gear_ratio;
        let sign = if qd[i] > 0.0 {
            1.0
        } else if qd[i] < 0.0 {
            -1.0
        } else {
            0.0
        };
        let motor = if sign > 0.0 {
            a.coulomb[0]
        } else if sign < 0.0 {
            a.coulomb[1]
        } else {
            0.0
        };
        (n * n * a.viscous + j.friction.viscous) * qd[i] + n.abs() * motor + j.friction.coulomb * sign
    })
}

/// Recursive Newton-Euler inverse dynamics in world coordinates, with the reflected rotor
/// inertia N^2 J_m qdd_i added at each joint.
pub fn rne(robot: &Robot, q: &[f64], qd: &[f64], qdd: &[f64], terms: Terms) -> DVector<f64> {
    let n = robot.dof();
    let k = kinematics(robot, q);
    let g = Vector3::from(robot.gravity);
    // Reference point of each body: its joint axis point.
    let (mut w, mut dw) = (Vector3::zeros(), Vector3::zeros());
    let mut o_prev = Vector3::zeros();
    let mut a_prev = if terms.gravity { -g } else { Vector3::zeros() };
    let mut bodies = Vec::with_capacity(n);
    for i in 0..n {
        let (z, e) = k.axes[i];
        let r = e - o_prev;
        let a_e = a_prev + dw.cross(&r) + w.cross(&w.cross(&r));
        let (w_i, dw_i, a_i) = match robot.joints[i].kind {
            JointKind::Revolute => (w + z * qd[i], dw + z * qdd[i] + w.cross(&(z * qd[i])), a_e),
            JointKind::Prismatic => (w, dw, a_e + z * qdd[i] + 2.0 * w.cross(&(z * qd[i]))),
        };
        let link = &robot.joints[i].inertial;
        let rot = rotation(&k.frames[i]);
        let c = k.frames[i].transform_point(&nalgebra::Point3::from(Vector3::from(link.com))).coords;
        let rc = c - e;
        let a_c = a_i + dw_i.cross(&rc) + w_i.cross(&w_i.cross(&rc));
        let inertia = rot * Matrix3::from_fn(|a, b| link.inertia[a][b]) * rot.transpose();
        let force = link.mass * a_c;
        let torque = inertia * dw_i + w_i.cross(&(inertia * w_i));
        bodies.push((e, rc, force, torque, z));
        w = w_i;
        dw = dw_i;
        a_prev = a_i;
        o_prev = e;
    }
    let mut tau = DVector::zeros(n);
    let (mut f_next, mut n_next, mut e_next) = (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
    for i in (0..n).rev() {
        let (e, rc, force, torque, z) = bodies[i];
        let f = force + f_next;
        let m = torque + rc.cross(&force) + n_next + (e_next - e).cross(&f_next);
        let a = &robot.joints[i].actuator;
        tau[i] = match robot.joints[i].kind {
            JointKind::Revolute => z.dot(&m),
            JointKind::Prismatic => z.dot(&f),
        } + a.reflected_inertia() * qdd[i];
        f_next = f;
        n_next = m;
        e_next = e;
    }
    if terms.friction {
        tau += friction(robot, qd);
    }
    tau
}

const BARE: Terms = Terms { gravity: false, friction: false };

/// D(q), column by column from RNE with unit accelerations.
pub fn mass_matrix(robot: &Robot, q: &[f64]) -> DMatrix<f64> {
    let n = robot.dof();
    let zero = vec![0.0; n];
    let mut m = DMatrix::zeros(n, n);
    for j in 0..n {
        let mut e = zero.clone();
        e[j] = 1.0;
        m.set_column(j, &rne(robot, q, &zero, &e, BARE));
    }
    m
}

/// G(q).
pub fn gravity(robot: &Robot, q: &[f64]) -> DVector<f64> {
    let zero = vec![0.0; robot.dof()];
    rne(robot, q, &zero, &zero, Terms { gravity: true, friction: false })
}

/// C(q, qd) qd.
pub fn coriolis(robot: &Robot, q: &[f64], qd: &[f64]) -> DVector<f64> {
    let zero = vec![0.0; robot.dof()];
    rne(robot, q, qd, &zero, BARE)
}

/// tau with every term.
pub fn inverse_dynamics(robot: &Robot, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
    rne(robot, q, qd, qdd, Terms { gravity: true, friction: true })
}

/// qdd = D^-1 (tau - C qd - G - b), solved with nalgebra.
pub fn forward_dynamics(robot: &Robot, q: &[f64], qd: &[f64], tau: &[f64]) -> DVector<f64> {
    let zero = vec![0.0; robot.dof()];
    let h = inverse_dynamics(robot, q, qd, &zero);
    let rhs = DVector::from_column_slice(tau) - h;
    mass_matrix(robot, q).cholesky().expect("D is positive definite").solve(&rhs)
}

/// Kinetic energy from the link velocities (translation, rotation and rotors).
pub fn kinetic_energy(robot: &Robot, q: &[f64], qd: &[f64]) -> f64 {
    let k = kinematics(robot, q);
    let (mut w, mut v_prev, mut o_prev) = (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
    let mut energy = 0.0;
    for i in 0..robot.dof() {
        let (z, e) = k.axes[i];
        let v_e = v_prev + w.cross(&(e - o_prev));
        let (w_i, v_i) = match robot.joints[i].kind {
            JointKind::Revolute => (w + z * qd[i], v_e),
            JointKind::Prismatic => (w, v_e + z * qd[i]),
        };
        let link = &robot.joints[i].inertial;
        let rot = rotation(&k.frames[i]);
        let c = k.frames[i].transform_point(&nalgebra::Point3::from(Vector3::from(link.com))).coords;
        let v_c = v_i + w_i.cross(&(c - e));
        let inertia = rot * Matrix3::from_fn(|a, b| link.inertia[a][b]) * rot.transpose();
        energy += 0.5 * link.mass * v_c.norm_squared() + 0.5 * w_i.dot(&(inertia * w_i));
        energy += 0.5 * robot.joints[i].actuator.reflected_inertia() * qd[i] * qd[i];
        w = w_i;
        v_prev = v_i;
        o_prev = e;
    }
    energy
}

/// Potential energy -sum m g^T c, zero at the base origin.
pub fn potential_energy(robot: &Robot, q: &[f64]) -> f64 {
    let k = kinematics(robot, q);
    let g = Vector3::from(robot.gravity);
    (0..robot.dof())
        .map(|i| {
            let link = &robot.joints[i].inertial;
            let c = k.frames[i].transform_point(&nalgebra::Point3::from(Vector3::from(link.com))).coords;
            -link.mass * g.dot(&c)
        })
        .sum()
}

/// A small deterministic generator (SplitMix64) for random states.
pub struct Rng(u64);

impl Rng {
    /// Seeded.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// A vector of uniform values.
    pub fn vec(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(lo, hi)).collect()
    }
    /// Positions within the joint limits where given, else in [-pi, pi].
    pub fn positions(&mut self, robot: &Robot) -> Vec<f64> {
        robot
            .joints
            .iter()
            .map(|j| match j.limits {
                Some([lo, hi]) => self.uniform(lo, hi),
                None => match j.kind {
                    JointKind::Revolute => self.uniform(-std::f64::consts::PI, std::f64::consts::PI),
                    JointKind::Prismatic => self.uniform(0.1, 1.0),
                },
            })
            .collect()
    }
}

/// The relative error ||a - b|| / max(||b||, floor).
pub fn rel_err(a: &[f64], b: &[f64], floor: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt();
    let norm: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    diff / norm.max(floor)
}

/// The chain options each robot file of `robots/` is used with (the Panda ends at its hand,
/// its fingers welded).
pub fn options(file: &str) -> dyngen::UrdfOptions {
    match file {
        "panda.urdf" => dyngen::UrdfOptions { tip: Some("panda_hand".into()), ..Default::default() },
        "testarm.urdf" => dyngen::UrdfOptions { tip: Some("link5".into()), ..Default::default() },
        _ => dyngen::UrdfOptions::default(),
    }
}

/// Loads a robot from the workspace's `robots/` folder.
pub fn robot(file: &str) -> Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
    dyngen::load_with(&path, file, &options(file)).unwrap_or_else(|e| panic!("{e}"))
}
