//! Test support: an independent numeric reference for robot dynamics.
//!
//! [`rne`] is a recursive Newton-Euler written from the DH table directly, in world
//! coordinates with nalgebra, sharing nothing with dyngen's symbolic path but the parsed
//! description. The mass matrix, gravity, Coriolis terms and energies are derived from it.

// Index loops mirror the joint subscripts of the Newton-Euler recursion.
#![allow(clippy::needless_range_loop)]

pub mod chains;
pub mod derivatives;
pub mod pinocchio;
pub mod synthetic;
pub mod targets;

/// The Rust blocks of the README and the guide, compiled and run as this crate's doctests (the
/// robot paths are the test crate's, `tests/robots/`).
// The build.rs example is a build script, whose `fn main` is the point of it.
#[allow(clippy::needless_doctest_main)]
pub mod docs {
    #[doc = include_str!("../../README.md")]
    pub mod readme {}
    #[doc = include_str!("../../docs/guide/using-it.md")]
    pub mod using_it {}
    #[doc = include_str!("../../docs/guide/derivatives.md")]
    pub mod derivatives {}
    #[doc = include_str!("../../docs/guide/floating-base.md")]
    pub mod floating_base {}
    #[doc = include_str!("../../docs/guide/targets.md")]
    pub mod targets {}
    #[doc = include_str!("../../docs/guide/mjcf.md")]
    pub mod mjcf {}
}

pub use nalgebra;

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
        // Khalil and Kleinfinger's tree rows start with Rz(gamma) Tz(b) (both 0 on a chain).
        DhConvention::Modified => {
            rot(Vector3::z(), dh.gamma.radians) * trans(Vector3::new(0.0, 0.0, dh.b)) * rx * tx * rz * tz
        }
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
    let mut frames: Vec<Matrix4<f64>> = Vec::new();
    let mut axes = Vec::new();
    for (i, j) in robot.joints.iter().enumerate() {
        // The frame the joint hangs from: its parent's link frame, or the base.
        let t = j.parent.map_or_else(Matrix4::identity, |p| frames[p]);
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
    }
    Kinematics { frames, axes }
}

/// Each joint's link frame in the base frame, straight from the description (the frame a
/// tree's `frame_poses` gives for a leaf joint of a TOML file).
pub fn link_frames(robot: &Robot, q: &[f64]) -> Vec<Matrix4<f64>> {
    kinematics(robot, q).frames
}

/// Which terms [`rne`] includes.
#[derive(Clone, Copy)]
pub struct Terms {
    /// Gravity.
    pub gravity: bool,
    /// Friction b(qd), and the joints' springs with it.
    pub friction: bool,
}

/// Friction at the joints, as the robot file defines it: the motor's reflected through the
/// gear (Robotics Toolbox convention) plus the joint's own (URDF `<dynamics>`). Coulomb
/// friction takes the level c+ for qd > 0 and c- for qd < 0 (0 at rest); in the smooth form of
/// scale s, the weights t (1 + t) / 2 and t (t - 1) / 2 of t = tanh(qd / s), as the README
/// defines it.
pub fn friction(robot: &Robot, qd: &[f64]) -> DVector<f64> {
    DVector::from_fn(robot.dof(), |i, _| {
        let j = &robot.joints[i];
        let a = &j.actuator;
        let n = a.gear_ratio;
        let (pos, neg) = match robot.smooth_coulomb {
            None if qd[i] > 0.0 => (1.0, 0.0),
            None if qd[i] < 0.0 => (0.0, 1.0),
            None => (0.0, 0.0),
            Some(s) => {
                let t = (qd[i] / s).tanh();
                (t * (1.0 + t) / 2.0, t * (t - 1.0) / 2.0)
            }
        };
        let motor = a.coulomb[0] * pos + a.coulomb[1] * neg;
        (n * n * a.viscous + j.friction.viscous) * qd[i] + n.abs() * motor + j.friction.coulomb * (pos - neg)
    })
}

/// Recursive Newton-Euler inverse dynamics in world coordinates, with the reflected rotor
/// inertia N^2 J_m qdd_i added at each joint. Each joint hangs from its `parent` (the previous
/// joint on a chain); forces pass from every child to its parent.
pub fn rne(robot: &Robot, q: &[f64], qd: &[f64], qdd: &[f64], terms: Terms) -> DVector<f64> {
    rne_external(robot, q, qd, qdd, terms, &[])
}

/// [`rne`] with external wrenches: each `(body, point, [force, torque])` acts on joint `body`'s
/// link at `point`, world coordinates and axes. The body's own force and moment requirement
/// drops by what the environment supplies.
pub fn rne_external(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    terms: Terms,
    external: &[(usize, Vector3<f64>, [f64; 6])],
) -> DVector<f64> {
    let n = robot.dof();
    let k = kinematics(robot, q);
    let g = Vector3::from(robot.gravity);
    // Reference point of each body: its joint axis point. The base: at rest at the origin,
    // accelerating with -g.
    let base =
        (Vector3::zeros(), Vector3::zeros(), Vector3::zeros(), if terms.gravity { -g } else { Vector3::zeros() });
    // Per body: angular velocity and acceleration, reference point, its acceleration.
    type Moving = (Vector3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>);
    let mut moving: Vec<Moving> = Vec::with_capacity(n);
    let mut bodies = Vec::with_capacity(n);
    for i in 0..n {
        let (w, dw, o_prev, a_prev) = robot.joints[i].parent.map_or(base, |p| moving[p]);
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
        moving.push((w_i, dw_i, e, a_i));
    }
    // Each body's force and moment about its reference point, the children's included.
    let mut transmitted: Vec<(Vector3<f64>, Vector3<f64>)> =
        bodies.iter().map(|(_, rc, force, torque, _)| (*force, torque + rc.cross(force))).collect();
    for (body, point, w) in external {
        let (f, m) = (Vector3::new(w[0], w[1], w[2]), Vector3::new(w[3], w[4], w[5]));
        let e = bodies[*body].0;
        transmitted[*body].0 -= f;
        transmitted[*body].1 -= m + (point - e).cross(&f);
    }
    let mut tau = DVector::zeros(n);
    for i in (0..n).rev() {
        let (e, _, _, _, z) = bodies[i];
        let (f, m) = transmitted[i];
        let a = &robot.joints[i].actuator;
        tau[i] = match robot.joints[i].kind {
            JointKind::Revolute => z.dot(&m),
            JointKind::Prismatic => z.dot(&f),
        } + a.reflected_inertia() * qdd[i];
        if let Some(p) = robot.joints[i].parent {
            let e_p = bodies[p].0;
            transmitted[p].0 += f;
            transmitted[p].1 += m + (e - e_p).cross(&f);
        }
    }
    if terms.friction {
        tau += friction(robot, qd) + spring(robot, q);
    }
    tau
}

/// The joints' springs, `k (q - q_ref)` (zero where a joint has none): with friction, the
/// passive terms [`Terms::friction`] adds.
pub fn spring(robot: &Robot, q: &[f64]) -> DVector<f64> {
    DVector::from_fn(robot.dof(), |i, _| robot.joints[i].spring.map_or(0.0, |s| s.stiffness * (q[i] - s.reference)))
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

/// tau with every term and the wrench `w` = [force, torque] (world axes) on the tip frame's
/// origin, a chain's last link: the tip is the last link frame times the robot's tip offset.
pub fn inverse_dynamics_tip_wrench(robot: &Robot, q: &[f64], qd: &[f64], qdd: &[f64], w: &[f64; 6]) -> DVector<f64> {
    let last = robot.dof() - 1;
    let tip = kinematics(robot, q).frames[last] * frame(&robot.tip);
    let all = Terms { gravity: true, friction: true };
    rne_external(robot, q, qd, qdd, all, &[(last, origin(&tip), *w)])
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
    let mut moving: Vec<(Vector3<f64>, Vector3<f64>, Vector3<f64>)> = Vec::new();
    let mut energy = 0.0;
    for i in 0..robot.dof() {
        let zero = Vector3::zeros();
        let (w, v_prev, o_prev) = robot.joints[i].parent.map_or((zero, zero, zero), |p| moving[p]);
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
        moving.push((w_i, v_i, e));
    }
    energy
}

/// Potential energy -sum m g^T c, zero at the base origin, and the springs'
/// `k (q - q_ref)^2 / 2`.
pub fn potential_energy(robot: &Robot, q: &[f64]) -> f64 {
    let k = kinematics(robot, q);
    let g = Vector3::from(robot.gravity);
    (0..robot.dof())
        .map(|i| {
            let j = &robot.joints[i];
            let link = &j.inertial;
            let c = k.frames[i].transform_point(&nalgebra::Point3::from(Vector3::from(link.com))).coords;
            let stretch = j.spring.map_or(0.0, |s| s.stiffness * (q[i] - s.reference).powi(2) / 2.0);
            -link.mass * g.dot(&c) + stretch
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
    /// Positions of the independent joints (the coordinates: mimic joints follow theirs) within
    /// the joint limits where given, else in [-pi, pi].
    pub fn positions(&mut self, robot: &Robot) -> Vec<f64> {
        robot
            .independent()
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

/// Relative error the reference comparisons allow.
pub const TOL: f64 = 1e-10;
/// Norms below this count as this, so that exact zeros compare against rounding noise.
pub const FLOOR: f64 = 1e-3;

/// Asserts that `ours` is within relative error `bound` of `theirs` ([`rel_err`] with
/// [`FLOOR`]): the one tolerance check of the comparisons with Pinocchio, the Robotics Toolbox
/// and the references of this crate.
#[track_caller]
pub fn assert_close(what: &str, ours: &[f64], theirs: &[f64], bound: f64) {
    let e = rel_err(ours, theirs, FLOOR);
    assert!(e < bound, "{what}: relative error {e:e}\nours {ours:?}\ntheirs {theirs:?}");
}

/// A committed fixture of `tests/fixtures/` (Pinocchio's or the Robotics Toolbox's values, made
/// by the `make_*.py` scripts beside it), read as JSON: the one fixture loader.
pub fn fixture(name: &str) -> serde_json::Value {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures").join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A fixture's value as an array of `N` numbers.
#[track_caller]
pub fn array<const N: usize>(v: &serde_json::Value) -> [f64; N] {
    numbers(v).try_into().unwrap_or_else(|v: Vec<f64>| panic!("{} numbers, not {N}", v.len()))
}

/// Every number of a fixture's value, nested arrays flattened in order.
pub fn numbers(v: &serde_json::Value) -> Vec<f64> {
    match v {
        serde_json::Value::Array(items) => items.iter().flat_map(numbers).collect(),
        x => vec![x.as_f64().unwrap_or_else(|| panic!("a number, not {x}"))],
    }
}

/// Compares a generated module `$m` with the independent Newton-Euler reference of this crate
/// for the robot `$robot`, on `$states` random states: D, G, C qd, b, tau, the forward
/// dynamics and both energies, relative error below [`TOL`].
#[macro_export]
macro_rules! check_against_reference {
    ($m:ident, $robot:expr, $states:expr) => {{
        let r = $robot;
        assert_eq!($m::DOF, r.dof());
        let names: Vec<&str> = r.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!($m::JOINT_NAMES.to_vec(), names);
        let mut rng = $crate::Rng::new(0x5eed ^ $m::DOF as u64);
        let n = $m::DOF;
        for _ in 0..$states {
            let q: [f64; $m::DOF] = rng.positions(&r).try_into().unwrap();
            let qd: [f64; $m::DOF] = rng.vec(n, -2.0, 2.0).try_into().unwrap();
            let qdd: [f64; $m::DOF] = rng.vec(n, -3.0, 3.0).try_into().unwrap();
            let tau: [f64; $m::DOF] = rng.vec(n, -20.0, 20.0).try_into().unwrap();

            let d = $m::mass_matrix(&q);
            let d_ref = $crate::mass_matrix(&r, &q);
            let flat: Vec<f64> = d.iter().flatten().copied().collect();
            let flat_ref: Vec<f64> = d_ref.transpose().iter().copied().collect();
            assert!($crate::rel_err(&flat, &flat_ref, $crate::FLOOR) < $crate::TOL, "D at {q:?}: {d:?} vs {d_ref}");

            let g = $m::gravity(&q);
            let g_ref = $crate::gravity(&r, &q);
            assert!($crate::rel_err(&g, g_ref.as_slice(), $crate::FLOOR) < $crate::TOL, "G at {q:?}: {g:?} vs {g_ref}");

            let c = $m::coriolis(&q, &qd);
            let c_ref = $crate::coriolis(&r, &q, &qd);
            assert!(
                $crate::rel_err(&c, c_ref.as_slice(), $crate::FLOOR) < $crate::TOL,
                "C qd at {q:?}, {qd:?}: {c:?} vs {c_ref}"
            );

            let b = $m::friction(&qd);
            let b_ref = $crate::friction(&r, &qd);
            assert!($crate::rel_err(&b, b_ref.as_slice(), $crate::FLOOR) < $crate::TOL, "b: {b:?} vs {b_ref}");

            let t = $m::inverse_dynamics(&q, &qd, &qdd);
            let t_ref = $crate::inverse_dynamics(&r, &q, &qd, &qdd);
            assert!($crate::rel_err(&t, t_ref.as_slice(), $crate::FLOOR) < $crate::TOL, "tau: {t:?} vs {t_ref}");

            let a = $m::forward_dynamics(&q, &qd, &tau);
            let a_ref = $crate::forward_dynamics(&r, &q, &qd, &tau);
            // The solve amplifies rounding by cond(D); compare through the residual too.
            assert!($crate::rel_err(&a, a_ref.as_slice(), $crate::FLOOR) < 1e3 * $crate::TOL, "qdd: {a:?} vs {a_ref}");
            // The residual of a backward-stable solve is small next to |D| |qdd|, which exceeds
            // |tau| by up to cond(D) on a long chain.
            let back = $m::inverse_dynamics(&q, &qd, &a);
            let d_norm = flat_ref.iter().map(|v| v * v).sum::<f64>().sqrt();
            let scale = (d_norm * a.iter().map(|v| v * v).sum::<f64>().sqrt())
                .max(tau.iter().map(|v| v * v).sum::<f64>().sqrt());
            let residual = back.iter().zip(&tau).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt();
            assert!(residual < $crate::TOL * scale, "D qdd + h = tau: {back:?} vs {tau:?}");

            let k = $m::kinetic_energy(&q, &qd);
            let k_ref = $crate::kinetic_energy(&r, &q, &qd);
            assert!($crate::rel_err(&[k], &[k_ref], $crate::FLOOR) < $crate::TOL, "K: {k} vs {k_ref}");

            let p = $m::potential_energy(&q);
            let p_ref = $crate::potential_energy(&r, &q);
            assert!($crate::rel_err(&[p], &[p_ref], $crate::FLOOR) < $crate::TOL, "P: {p} vs {p_ref}");
        }
    }};
}

/// The properties every correct model has, on `$states` random states of `$robot`: D
/// symmetric to the bit and positive definite, `Ddot - 2C` skew-symmetric, the Christoffel
/// symbols, C and C qd consistent, and the forward dynamics inverting the inverse dynamics.
#[macro_export]
macro_rules! check_properties {
    ($m:ident, $robot:expr, $states:expr) => {{
        const N: usize = $m::DOF;
        let r = $robot;
        let mut rng = $crate::Rng::new(11);
        for _ in 0..$states {
            let q: [f64; N] = rng.positions(&r).try_into().unwrap();
            let qd: [f64; N] = rng.vec(N, -2.0, 2.0).try_into().unwrap();
            let d = $m::mass_matrix(&q);
            // Symmetric to the bit, and positive definite.
            for i in 0..N {
                for j in 0..N {
                    assert_eq!(d[i][j].to_bits(), d[j][i].to_bits());
                }
            }
            let dm = $crate::nalgebra::DMatrix::from_fn(N, N, |i, j| d[i][j]);
            assert!(dm.clone().cholesky().is_some(), "D not positive definite at {q:?}");

            // Ddot along qd by central differences; N = Ddot - 2C must be skew.
            let h = 1e-5;
            let shift = |s: f64| -> [f64; N] { std::array::from_fn(|i| q[i] + s * h * qd[i]) };
            let (dp, dn) = ($m::mass_matrix(&shift(1.0)), $m::mass_matrix(&shift(-1.0)));
            let c = $m::coriolis_matrix(&q, &qd);
            let scale = dm.norm() * qd.iter().map(|v| v.abs()).fold(1.0, f64::max);
            for i in 0..N {
                for j in 0..N {
                    let n_ij = (dp[i][j] - dn[i][j]) / (2.0 * h) - 2.0 * c[i][j];
                    let n_ji = (dp[j][i] - dn[j][i]) / (2.0 * h) - 2.0 * c[j][i];
                    assert!((n_ij + n_ji).abs() < 1e-7 * scale, "Ddot - 2C not skew at ({i},{j}): {n_ij} + {n_ji}");
                }
            }

            // C qd from the matrix, from the symbols, and from coriolis agree.
            let cq = $m::coriolis(&q, &qd);
            let sym = $m::christoffel(&q);
            for k in 0..N {
                let from_matrix: f64 = (0..N).map(|j| c[k][j] * qd[j]).sum();
                let mut from_symbols = 0.0;
                for i in 0..N {
                    for j in 0..N {
                        assert_eq!(sym[k][i][j], sym[k][j][i], "c_kij symmetric in i, j");
                        from_symbols += sym[k][i][j] * qd[i] * qd[j];
                    }
                }
                let tol = 1e-10 * cq.iter().map(|v| v.abs()).fold(1e-3, f64::max);
                assert!((from_matrix - cq[k]).abs() < tol, "C qd: {from_matrix} vs {}", cq[k]);
                assert!((from_symbols - cq[k]).abs() < tol, "c_kij qd_i qd_j: {from_symbols} vs {}", cq[k]);
            }

            // forward_dynamics inverts inverse_dynamics.
            let qdd: [f64; N] = rng.vec(N, -3.0, 3.0).try_into().unwrap();
            let tau = $m::inverse_dynamics(&q, &qd, &qdd);
            let back = $m::forward_dynamics(&q, &qd, &tau);
            let cond = {
                let ev = dm.symmetric_eigenvalues();
                ev.max() / ev.min()
            };
            assert!(
                $crate::rel_err(&back, &qdd, 1e-3) < 1e-12 * cond.max(1.0),
                "forward(inverse(qdd)) = {back:?}, qdd = {qdd:?}"
            );
        }
    }};
}

/// Loads one of this crate's own robots, in `tests/robots/`.
pub fn test_robot(file: &str) -> Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots").join(file);
    // The Allegro hand as tests/tests/trees.rs builds it: four of its links break the triangle
    // inequality, and its thumb's 9e-10 rpy entries are kept as written.
    let options = match file {
        "allegro_right_hand.urdf" => {
            dyngen::UrdfOptions { strict_consistency: false, snap_tolerance: Some(0.0), ..Default::default() }
        }
        _ => dyngen::UrdfOptions::default(),
    };
    dyngen::load_with(&path, file, &options).unwrap_or_else(|e| panic!("{e}"))
}

/// The standard parameters of a robot as identification writes them, computed here from the
/// description: per body `[m, m c, I about the link frame's origin]` (`Ixx, Ixy, Iyy, Ixz, Iyz,
/// Izz`, tensor elements), then per joint `[N^2 J_m, viscous, Coulomb for qd > 0, for qd < 0]`
/// at the joint.
pub fn standard_parameters(robot: &Robot) -> Vec<f64> {
    let mut p = Vec::new();
    for j in &robot.joints {
        let l = &j.inertial;
        let c = Vector3::from(l.com);
        let ic = Matrix3::from_fn(|a, b| l.inertia[a][b]);
        // Parallel axes: I_o = I_c + m (c.c 1 - c c^T).
        let io = ic + l.mass * (Matrix3::identity() * c.dot(&c) - c * c.transpose());
        p.extend([l.mass, l.mass * c.x, l.mass * c.y, l.mass * c.z]);
        p.extend([io[(0, 0)], io[(0, 1)], io[(1, 1)], io[(0, 2)], io[(1, 2)], io[(2, 2)]]);
    }
    for j in &robot.joints {
        let a = &j.actuator;
        let n = a.gear_ratio;
        p.extend([
            n * n * a.rotor_inertia,
            n * n * a.viscous + j.friction.viscous,
            n.abs() * a.coulomb[0] + j.friction.coulomb,
            n.abs() * a.coulomb[1] - j.friction.coulomb,
        ]);
    }
    p
}

/// The same chain with random inertial and actuator data: masses in [0.5, 4) kg, centres of
/// mass within 0.15 m of the link frame, inertias `R diag R^T` of random orientation, rotors,
/// gears and friction of both signs' levels.
pub fn randomize(robot: &Robot, rng: &mut Rng) -> Robot {
    let mut r = robot.clone();
    for j in &mut r.joints {
        let axis = Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(0.1, 1.0));
        let rot = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), rng.uniform(-3.0, 3.0));
        let (a, b) = (rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1));
        // Principal moments that satisfy the triangle inequality.
        let diag = Matrix3::from_diagonal(&Vector3::new(a, b, rng.uniform((a - b).abs() + 0.001, a + b)));
        let inertia = rot.matrix() * diag * rot.matrix().transpose();
        j.inertial = dyngen::robot::Inertial {
            mass: rng.uniform(0.5, 4.0),
            com: [rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15)],
            inertia: std::array::from_fn(|x| std::array::from_fn(|y| inertia[(x, y)])),
        };
        let sign = if rng.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
        j.actuator = dyngen::robot::Actuator {
            rotor_inertia: rng.uniform(0.0, 1e-4),
            gear_ratio: sign * rng.uniform(10.0, 100.0),
            viscous: rng.uniform(0.0, 1e-3),
            coulomb: [rng.uniform(0.0, 0.05), -rng.uniform(0.0, 0.05)],
            motor: None,
        };
        j.friction = dyngen::robot::JointFriction { viscous: rng.uniform(0.0, 0.5), coulomb: rng.uniform(0.0, 0.5) };
    }
    r
}

/// The robot with a rigid payload fixed to its last body (centre of mass and inertia about it
/// in that body's link frame), merged into one body here.
pub fn with_payload(robot: &Robot, mass: f64, com: [f64; 3], inertia: [[f64; 3]; 3]) -> Robot {
    let mut r = robot.clone();
    let l = &mut r.joints.last_mut().expect("a joint").inertial;
    let (c1, c2) = (Vector3::from(l.com), Vector3::from(com));
    let total = l.mass + mass;
    let c = (l.mass * c1 + mass * c2) / total;
    let shift = |m: f64, d: Vector3<f64>| m * (Matrix3::identity() * d.dot(&d) - d * d.transpose());
    let i = Matrix3::from_fn(|a, b| l.inertia[a][b])
        + Matrix3::from_fn(|a, b| inertia[a][b])
        + shift(l.mass, c1 - c)
        + shift(mass, c2 - c);
    *l = dyngen::robot::Inertial {
        mass: total,
        com: [c.x, c.y, c.z],
        inertia: std::array::from_fn(|a| std::array::from_fn(|b| i[(a, b)])),
    };
    r
}

/// Identification on a generated module `$m` for the robot `$robot`:
/// - `PARAMS` are the file's standard parameters;
/// - on robots with the same chain and random inertial and actuator data, `regressor * p`,
///   `base_regressor * base_parameters(p)` and `inverse_dynamics_with(p)` equal the reference
///   tau, and `mass_matrix_with`, `gravity_with`, `forward_dynamics_with` the reference's;
/// - at `PARAMS` the three forms of tau equal `inverse_dynamics` to 1e-11 relative to the
///   largest torque (the baked tau runs on grouped inertias, rounded apart from the standard
///   parameters'; or `$base_tol` for the base form, where given: its coefficients are computed
///   in f64 from the stacked regressor, which long chains condition less well);
/// - `add_payload` against the reference with the payload merged into the last body.
#[macro_export]
macro_rules! check_identification {
    ($m:ident, $robot:expr, $states:expr) => {
        $crate::check_identification!($m, $robot, $states, 1e-11)
    };
    ($m:ident, $robot:expr, $states:expr, $base_tol:expr) => {{
        const N: usize = $m::DOF;
        const P: usize = $m::NPARAMS;
        let r = $robot;
        assert_eq!(P, 14 * N);
        assert_eq!($m::PARAM_NAMES.len(), P);
        let own = $crate::standard_parameters(&r);
        assert!($crate::rel_err(&$m::PARAMS, &own, $crate::FLOOR) < 1e-14, "PARAMS {:?} vs {own:?}", $m::PARAMS);
        let mut rng = $crate::Rng::new(0x1d ^ N as u64);
        let dot = |y: &[f64], p: &[f64]| -> f64 { y.iter().zip(p).map(|(a, b)| a * b).sum() };
        let states = |rng: &mut $crate::Rng| -> ([f64; N], [f64; N], [f64; N], [f64; N]) {
            let q: [f64; N] = rng.positions(&r).try_into().unwrap();
            let qd: [f64; N] = rng.vec(N, -2.0, 2.0).try_into().unwrap();
            let qdd: [f64; N] = rng.vec(N, -3.0, 3.0).try_into().unwrap();
            let tau: [f64; N] = rng.vec(N, -20.0, 20.0).try_into().unwrap();
            (q, qd, qdd, tau)
        };
        for _ in 0..3 {
            let other = $crate::randomize(&r, &mut rng);
            let p: [f64; P] = $crate::standard_parameters(&other).try_into().unwrap();
            let beta = $m::base_parameters(&p);
            for _ in 0..$states {
                let (q, qd, qdd, tau) = states(&mut rng);
                let tau_ref = $crate::inverse_dynamics(&other, &q, &qd, &qdd);
                let y = $m::regressor(&q, &qd, &qdd);
                let yb = $m::base_regressor(&q, &qd, &qdd);
                let full: Vec<f64> = y.iter().map(|row| dot(row, &p)).collect();
                let base: Vec<f64> = yb.iter().map(|row| dot(row, &beta)).collect();
                let tol = $crate::TOL;
                assert!(
                    $crate::rel_err(&full, tau_ref.as_slice(), $crate::FLOOR) < tol,
                    "Y p at {q:?}: {full:?} vs {tau_ref}"
                );
                assert!(
                    $crate::rel_err(&base, tau_ref.as_slice(), $crate::FLOOR) < tol,
                    "Y_B beta at {q:?}: {base:?} vs {tau_ref}"
                );
                let with = $m::inverse_dynamics_with(&p, &q, &qd, &qdd);
                assert!($crate::rel_err(&with, tau_ref.as_slice(), $crate::FLOOR) < tol, "tau_with at {q:?}");
                let d: Vec<f64> = $m::mass_matrix_with(&p, &q).iter().flatten().copied().collect();
                let d_ref: Vec<f64> = $crate::mass_matrix(&other, &q).transpose().iter().copied().collect();
                assert!($crate::rel_err(&d, &d_ref, $crate::FLOOR) < tol, "D_with at {q:?}");
                let g_ref = $crate::gravity(&other, &q);
                assert!(
                    $crate::rel_err(&$m::gravity_with(&p, &q), g_ref.as_slice(), $crate::FLOOR) < tol,
                    "G_with at {q:?}"
                );
                let fd_ref = $crate::forward_dynamics(&other, &q, &qd, &tau);
                let fd = $m::forward_dynamics_with(&p, &q, &qd, &tau);
                assert!(
                    $crate::rel_err(&fd, fd_ref.as_slice(), $crate::FLOOR) < 1e3 * tol,
                    "qdd_with at {q:?}: {fd:?} vs {fd_ref}"
                );
            }
        }
        // At the robot's own parameters, all three forms are the baked tau.
        let beta = $m::base_parameters(&$m::PARAMS);
        for _ in 0..$states {
            let (q, qd, qdd, _) = states(&mut rng);
            let tau = $m::inverse_dynamics(&q, &qd, &qdd);
            let scale = tau.iter().fold(1e-3f64, |a, t| a.max(t.abs()));
            let y = $m::regressor(&q, &qd, &qdd);
            let yb = $m::base_regressor(&q, &qd, &qdd);
            let with = $m::inverse_dynamics_with(&$m::PARAMS, &q, &qd, &qdd);
            for i in 0..N {
                let (full, base) = (dot(&y[i], &$m::PARAMS), dot(&yb[i], &beta));
                // The baked tau runs on the grouped inertias (dyngen's `lagrange/grouping.rs`),
                // whose rounding differs from the standard parameters' by up to 7e-12 of the
                // largest torque on the 12-joint chain.
                for (what, v, tol) in
                    [("Y PARAMS", full, 1e-11), ("Y_B beta", base, $base_tol), ("tau_with", with[i], 1e-11)]
                {
                    assert!((v - tau[i]).abs() <= tol * scale, "{what} at {q:?}, joint {i}: {v} vs {}", tau[i]);
                }
            }
        }
        // A payload on the last body.
        let (mass, com, inertia) =
            (2.3, [0.02, -0.04, 0.09], [[0.02, 0.001, -0.003], [0.001, 0.017, 0.002], [-0.003, 0.002, 0.011]]);
        let loaded = $m::add_payload(&$m::PARAMS, mass, &com, &inertia);
        let other = $crate::with_payload(&r, mass, com, inertia);
        for _ in 0..$states {
            let (q, qd, qdd, _) = states(&mut rng);
            let tau_ref = $crate::inverse_dynamics(&other, &q, &qd, &qdd);
            let with = $m::inverse_dynamics_with(&loaded, &q, &qd, &qdd);
            assert!($crate::rel_err(&with, tau_ref.as_slice(), $crate::FLOOR) < $crate::TOL, "payload at {q:?}");
        }
    }};
}

/// The numerical rank of a module's regressor stacked over 200 random states, by SVD, and the
/// ratio of the singular values either side of the rank (the gap it is read from).
#[macro_export]
macro_rules! regressor_rank {
    ($m:ident, $robot:expr) => {{
        const N: usize = $m::DOF;
        let r = $robot;
        let mut rng = $crate::Rng::new(200);
        let states = 200;
        let mut w = $crate::nalgebra::DMatrix::<f64>::zeros(N * states, $m::NPARAMS);
        for s in 0..states {
            let q: [f64; N] = rng.positions(&r).try_into().unwrap();
            let qd: [f64; N] = rng.vec(N, -2.0, 2.0).try_into().unwrap();
            let qdd: [f64; N] = rng.vec(N, -3.0, 3.0).try_into().unwrap();
            let y = $m::regressor(&q, &qd, &qdd);
            for i in 0..N {
                for k in 0..$m::NPARAMS {
                    w[(s * N + i, k)] = y[i][k];
                }
            }
        }
        let mut sv: Vec<f64> = w.svd(false, false).singular_values.iter().copied().collect();
        sv.sort_by(|a, b| b.total_cmp(a));
        let rank = sv.iter().filter(|&&s| s > 1e-9 * sv[0]).count();
        let gap = if rank < sv.len() { sv[rank - 1] / sv[rank].max(1e-300) } else { f64::INFINITY };
        (rank, gap)
    }};
}

/// A state of the contact fixture (`pinocchio_contacts.json`): `(q, v, tau)`.
pub fn contact_state<const NQ: usize, const NV: usize>(state: &serde_json::Value) -> ([f64; NQ], [f64; NV], [f64; NV]) {
    (array(&state["q"]), array(&state["v"]), array(&state["tau"]))
}

/// A state's Baumgarte case of the contact fixture: `(references, kp, kd)`.
pub fn baumgarte<const F: usize>(held: &serde_json::Value) -> ([[f64; 3]; F], f64, f64) {
    let references = std::array::from_fn(|i| array(&held["references"][i]));
    (references, held["kp"].as_f64().unwrap(), held["kd"].as_f64().unwrap())
}

/// The active frames' rows of a per-frame derivative `[frame][row][coordinate]`, stacked as
/// Pinocchio stacks its active contacts: a point's three linear rows, a surface's six.
pub fn active_rows<const D: usize, const R: usize, const F: usize>(
    ours: &[[[f64; D]; R]; F],
    flags: &[bool; F],
    surfaces: &[bool; F],
) -> Vec<f64> {
    (0..F)
        .filter(|&i| flags[i])
        .flat_map(|i| ours[i][..if surfaces[i] { R } else { 3 }].as_flattened().to_vec())
        .collect()
}

/// The six derivatives of a contact function, `(dqdd/dq, dqdd/dqd, dqdd/dtau, df/dq, df/dqd,
/// df/dtau)`.
pub type ContactDerivatives<const D: usize, const R: usize, const F: usize> =
    ([[f64; D]; D], [[f64; D]; D], [[f64; D]; D], [[[f64; D]; R]; F], [[[f64; D]; R]; F], [[[f64; D]; R]; F]);

/// A contact function's derivatives against Pinocchio's `computeConstraintDynamicsDerivatives`
/// (the fixture's `theirs`), each to 1e-8 relative: dqdd whole, and the active frames' force
/// rows as Pinocchio stacks them ([`active_rows`]); the frames off contact have zero rows.
pub fn check_contact_derivatives<const D: usize, const R: usize, const F: usize>(
    what: &dyn Fn(&str) -> String,
    (da_dq, da_dqd, da_dtau, df_dq, df_dqd, df_dtau): &ContactDerivatives<D, R, F>,
    theirs: &serde_json::Value,
    flags: &[bool; F],
    surfaces: &[bool; F],
) {
    for (name, ours, key) in
        [("dqdd/dq", da_dq, "ddq_dq"), ("dqdd/dqd", da_dqd, "ddq_dv"), ("dqdd/dtau", da_dtau, "ddq_dtau")]
    {
        assert_close(&what(name), ours.as_flattened(), &numbers(&theirs[key]), 1e-8);
    }
    for (name, ours, key) in
        [("df/dq", df_dq, "dlambda_dq"), ("df/dqd", df_dqd, "dlambda_dv"), ("df/dtau", df_dtau, "dlambda_dtau")]
    {
        assert_close(&what(name), &active_rows(ours, flags, surfaces), &numbers(&theirs[key]), 1e-8);
        for i in (0..F).filter(|&i| !flags[i]) {
            assert!(ours[i].as_flattened().iter().all(|x| *x == 0.0), "{}: no force off contact", what(name));
        }
    }
}

/// `contact_dynamics` and `impulse_dynamics` of module `$m` against Pinocchio 4.1's
/// `constraintDynamics` and `impulseDynamics` (`tests/fixtures/pinocchio_contacts.json`, made by
/// `make_pinocchio_contacts.py`: CONTACT_3D in LOCAL_WORLD_ALIGNED at the fixture's frames, each
/// active set of each state, restitution 0 and 0.5), to 1e-8 relative: the accelerations and
/// forces, the velocities after the impact and the impulses.
#[macro_export]
macro_rules! contacts_against_pinocchio {
    ($m:ident, $file:expr) => {{
        let fixture = $crate::fixture("pinocchio_contacts.json");
        let robot = &fixture["robots"][$file];
        let frames: Vec<&str> = robot["frames"].as_array().unwrap().iter().map(|f| f.as_str().unwrap()).collect();
        assert_eq!(frames, $m::FRAMES.to_vec(), "{}: the fixture's frames", $file);
        let surfaces = robot["surfaces"].as_array().unwrap();
        let surface: Vec<bool> = frames.iter().map(|f| surfaces.iter().any(|s| s == f)).collect();
        assert_eq!(surface, $m::SURFACE_CONTACTS.to_vec(), "{}: the fixture's surfaces", $file);
        let mut cases = 0;
        for state in robot["states"].as_array().unwrap() {
            let (q, v, tau) = $crate::contact_state::<{ $m::NQ }, { $m::NV }>(state);
            for case in state["cases"].as_array().unwrap() {
                let flags: [bool; $m::NFRAMES] = std::array::from_fn(|k| case["contacts"][k].as_bool().unwrap());
                let (a, f) = $m::contact_dynamics(&q, &v, &tau, &flags);
                $crate::assert_close(
                    &format!("{}: qdd, contacts {flags:?}", $file),
                    &a,
                    &$crate::numbers(&case["a"]),
                    1e-8,
                );
                let theirs = $crate::numbers(&case["forces"]);
                $crate::assert_close(
                    &format!("{}: forces, contacts {flags:?}", $file),
                    f.as_flattened(),
                    &theirs,
                    1e-8,
                );
                for impact in case["impulses"].as_array().unwrap() {
                    let e = impact["restitution"].as_f64().unwrap();
                    let (after, impulses) = $m::impulse_dynamics(&q, &v, &flags, e);
                    let what = format!("{}: contacts {flags:?}, restitution {e}", $file);
                    $crate::assert_close(
                        &format!("{what}: qd after"),
                        &after,
                        &$crate::numbers(&impact["v_after"]),
                        1e-8,
                    );
                    let theirs = $crate::numbers(&impact["impulses"]);
                    $crate::assert_close(&format!("{what}: impulses"), impulses.as_flattened(), &theirs, 1e-8);
                    cases += 1;
                }
            }
            // Baumgarte's correction: every frame held near a reference, kp = 7, kd = 3.
            let held = &state["stabilised"];
            let (references, kp, kd) = $crate::baumgarte::<{ $m::NFRAMES }>(held);
            let (a, f) = $m::contact_dynamics_stabilised(&q, &v, &tau, &[true; $m::NFRAMES], &references, kp, kd);
            $crate::assert_close(&format!("{}: stabilised qdd", $file), &a, &$crate::numbers(&held["a"]), 1e-8);
            $crate::assert_close(
                &format!("{}: stabilised forces", $file),
                f.as_flattened(),
                &$crate::numbers(&held["forces"]),
                1e-8,
            );
        }
        assert_eq!(cases, 16, "{}: 4 states, 2 contact sets, 2 restitutions", $file);
    }};
}

/// `contact_dynamics_derivatives` of module `$m` against Pinocchio 4.1's
/// `computeConstraintDynamicsDerivatives` (the fixture's `derivatives`, which its script checks
/// against Pinocchio's own central differences first), to 1e-8 relative: dqdd/dq, dqdd/dqd,
/// dqdd/dtau, and the active frames' force rows of df/dq, df/dqd, df/dtau (Pinocchio stacks the
/// active contacts' forces; the inactive frames' rows are zero here); and
/// `impulse_dynamics_derivatives` against `computeImpulseDynamicsDerivatives` at restitution 0
/// and 0.5 the same way.
#[macro_export]
macro_rules! contact_derivatives_against_pinocchio {
    ($m:ident, $file:expr) => {{
        let fixture = $crate::fixture("pinocchio_contacts.json");
        let robot = &fixture["robots"][$file];
        let mut cases = 0;
        for state in robot["states"].as_array().unwrap() {
            let (q, v, tau) = $crate::contact_state::<{ $m::NQ }, { $m::NV }>(state);
            for case in state["cases"].as_array().unwrap() {
                let flags: [bool; $m::NFRAMES] = std::array::from_fn(|k| case["contacts"][k].as_bool().unwrap());
                let theirs = &case["derivatives"];
                let ours = $m::contact_dynamics_derivatives(&q, &v, &tau, &flags);
                let what = |name: &str| format!("{}: {name}, contacts {flags:?}", $file);
                $crate::check_contact_derivatives(&what, &ours, theirs, &flags, &$m::SURFACE_CONTACTS);
                for impact in case["impulses"].as_array().unwrap() {
                    let e = impact["restitution"].as_f64().unwrap();
                    let theirs = &impact["derivatives"];
                    let (dv_dq, dv_dqd, dl_dq, dl_dqd) = $m::impulse_dynamics_derivatives(&q, &v, &flags, e);
                    let what = |name: &str| format!("{}: {name}, contacts {flags:?}, restitution {e}", $file);
                    $crate::assert_close(
                        &what("dqd_after/dq"),
                        dv_dq.as_flattened(),
                        &$crate::numbers(&theirs["dv_dq"]),
                        1e-8,
                    );
                    // Pinocchio's ddq_dv is the jump's derivative: dqd_after/dqd minus the identity.
                    let jump: Vec<f64> = (0..$m::NV)
                        .flat_map(|i| (0..$m::NV).map(move |j| (i, j)))
                        .map(|(i, j)| dv_dqd[i][j] - if i == j { 1.0 } else { 0.0 })
                        .collect();
                    $crate::assert_close(
                        &what("dqd_after/dqd - 1"),
                        &jump,
                        &$crate::numbers(&theirs["dv_dv_minus_identity"]),
                        1e-8,
                    );
                    for (name, ours, key) in [("dL/dq", &dl_dq, "dimpulse_dq"), ("dL/dqd", &dl_dqd, "dimpulse_dv")] {
                        let active = $crate::active_rows(ours, &flags, &$m::SURFACE_CONTACTS);
                        $crate::assert_close(&what(name), &active, &$crate::numbers(&theirs[key]), 1e-8);
                    }
                }
                cases += 1;
            }
            // Pinocchio's CONTACT_6D corrector draws a surface back to the reference's
            // orientation, which dyngen's does not: with surfaces, the stabilised derivatives
            // are checked against central differences instead.
            if $m::SURFACE_CONTACTS.contains(&true) {
                assert!(state["stabilised"].get("derivatives").is_none());
                continue;
            }
            let held = &state["stabilised"];
            let (references, kp, kd) = $crate::baumgarte::<{ $m::NFRAMES }>(held);
            let theirs = &held["derivatives"];
            let all = [true; $m::NFRAMES];
            let ours = $m::contact_dynamics_stabilised_derivatives(&q, &v, &tau, &all, &references, kp, kd);
            let what = |name: &str| format!("{}: stabilised {name}", $file);
            $crate::check_contact_derivatives(&what, &ours, theirs, &all, &$m::SURFACE_CONTACTS);
        }
        assert_eq!(cases, 8, "{}: 4 states, 2 contact sets", $file);
    }};
}

/// The frame derivatives that the contact derivatives are built on, on module `$m` at
/// `($q, $qd)` with accelerations `$u` and wrenches `$w`, `$moved(q, c, h)` being q moved by h
/// along tangent coordinate c: `frame_velocity_derivatives` against central differences of
/// `frame_jacobians(q) qd` and `impulse_torque_derivatives` against central differences of
/// `mass_matrix(q) u - sum_i J_i^T w_i` (step 1e-5, to 1e-6 over each whole matrix); and each
/// against the output it specialises, to 1e-10: `frame_acceleration_derivatives` at rest with
/// qdd = qd (the drift is then 0), and `inverse_dynamics_external_derivatives` at rest less the
/// same at rest without accelerations or wrenches (gravity's part).
#[macro_export]
macro_rules! check_frame_derivatives {
    ($m:ident, $q:expr, $qd:expr, $u:expr, $w:expr, $moved:expr) => {{
        use $m as m;
        let (q, qd, u, w): ([f64; m::NQ], [f64; m::DOF], [f64; m::DOF], [[f64; 6]; m::NFRAMES]) = ($q, $qd, $u, $w);
        let moved = $moved;
        let eps = 1e-5;
        let twists = |q: &[f64; m::NQ]| -> Vec<f64> {
            let j = m::frame_jacobians(q);
            (0..m::NFRAMES)
                .flat_map(|i| (0..m::CONTACT_ROWS).map(move |r| (i, r)))
                .map(|(i, r)| (0..m::DOF).map(|k| j[i][r][k] * qd[k]).sum())
                .collect()
        };
        let balance = |q: &[f64; m::NQ]| -> Vec<f64> {
            let (d, j) = (m::mass_matrix(q), m::frame_jacobians(q));
            (0..m::DOF)
                .map(|k| {
                    let inertial: f64 = (0..m::DOF).map(|l| d[k][l] * u[l]).sum();
                    let external: f64 =
                        (0..m::NFRAMES).map(|i| (0..6).map(|r| j[i][r][k] * w[i][r]).sum::<f64>()).sum();
                    inertial - external
                })
                .collect()
        };
        // d/dq of `at`, `[row][column]` flattened, by central differences.
        let differences = |at: &dyn Fn(&[f64; m::NQ]) -> Vec<f64>| -> Vec<f64> {
            let columns: Vec<Vec<f64>> = (0..m::DOF)
                .map(|c| {
                    let (ahead, behind): (Vec<f64>, Vec<f64>) = (at(&moved(&q, c, eps)), at(&moved(&q, c, -eps)));
                    ahead.iter().zip(&behind).map(|(a, b)| (a - b) / (2.0 * eps)).collect()
                })
                .collect();
            (0..columns[0].len()).flat_map(|r| columns.iter().map(move |col| col[r])).collect()
        };
        let velocity = m::frame_velocity_derivatives(&q, &qd);
        let velocity = velocity.as_flattened().as_flattened();
        $crate::assert_close("frame_velocity_derivatives", velocity, &differences(&twists), 1e-6);
        let (at_rest, _) = m::frame_acceleration_derivatives(&q, &[0.0; m::DOF], &qd);
        $crate::assert_close("frame_velocity_derivatives", velocity, at_rest.as_flattened().as_flattened(), 1e-10);
        let impulse = m::impulse_torque_derivatives(&q, &u, &w);
        let impulse = impulse.as_flattened();
        $crate::assert_close("impulse_torque_derivatives", impulse, &differences(&balance), 1e-6);
        let rest = [0.0; m::DOF];
        let (with, _) = m::inverse_dynamics_external_derivatives(&q, &rest, &u, &w);
        let (gravity, _) = m::inverse_dynamics_external_derivatives(&q, &rest, &rest, &[[0.0; 6]; m::NFRAMES]);
        let less: Vec<f64> = with.as_flattened().iter().zip(gravity.as_flattened()).map(|(a, b)| a - b).collect();
        $crate::assert_close("impulse_torque_derivatives", impulse, &less, 1e-10);
    }};
}

/// Every contact derivative of module `$m` (a floating base, q moved by `integrate`, step 1e-5)
/// against central differences of its own functions, to 1e-6 over each whole matrix, at
/// `($q, $v, $tau)` with the contact flags `$flags`: the contact dynamics, the stabilised
/// contact dynamics (references 1 cm off the frames' origins, kp 7, kd 3; its surfaces'
/// orientation Pinocchio's corrector treats otherwise, so differences are its reference) and
/// the impact at restitution 0.5.
#[macro_export]
macro_rules! contact_derivatives_against_differences {
    ($m:ident, $q:expr, $v:expr, $tau:expr, $flags:expr) => {{
        use $m as m;
        type Flat<'a> = dyn Fn(&[f64; m::NQ], &[f64; m::NV], &[f64; m::NV]) -> Vec<f64> + 'a;
        let (q, v, tau, flags): ([f64; m::NQ], [f64; m::NV], [f64; m::NV], [bool; m::NFRAMES]) = ($q, $v, $tau, $flags);
        let poses = m::frame_poses(&q);
        let references: [[f64; 3]; m::NFRAMES] =
            std::array::from_fn(|i| std::array::from_fn(|r| poses[i][r][3] + 0.01 * (r as f64 - 1.0)));
        let (kp, kd) = (7.0, 3.0);
        let flat = |(a, f): ([f64; m::NV], [[f64; m::CONTACT_ROWS]; m::NFRAMES])| -> Vec<f64> {
            a.iter().chain(f.as_flattened()).copied().collect()
        };
        let eps = 1e-5;
        // Column c of d/dq (x = 0), d/dqd (1) or d/dtau (2) of `at`, by central differences.
        let column = |at: &Flat<'_>, x: usize, c: usize| {
            let step = |h: f64| {
                let (mut dq, mut v, mut tau) = ([0.0; m::NV], v, tau);
                [&mut dq, &mut v, &mut tau][x][c] += h;
                at(&m::integrate(&q, &dq, 1.0), &v, &tau)
            };
            let (ahead, behind) = (step(eps), step(-eps));
            ahead.iter().zip(behind).map(|(a, b)| (a - b) / (2.0 * eps)).collect::<Vec<f64>>()
        };
        let compare = |name: &str, at: &Flat<'_>, ours: &[Vec<f64>]| {
            for (x, derivative) in ours.iter().enumerate() {
                let mut differences = vec![0.0; derivative.len()];
                assert_eq!(derivative.len() % m::NV, 0);
                for c in 0..m::NV {
                    for (r, d) in column(at, x, c).into_iter().enumerate() {
                        differences[r * m::NV + c] = d;
                    }
                }
                $crate::assert_close(&format!("{name} d/d{}", ["q", "qd", "tau"][x]), derivative, &differences, 1e-6);
            }
        };
        // [dqdd; df] stacked as the function's results are, row by row.
        let stack = |da: &[[f64; m::NV]; m::NV], df: &[[[f64; m::NV]; m::CONTACT_ROWS]; m::NFRAMES]| -> Vec<f64> {
            da.as_flattened().iter().chain(df.as_flattened().as_flattened()).copied().collect()
        };
        let (a_q, a_v, a_t, f_q, f_v, f_t) = m::contact_dynamics_derivatives(&q, &v, &tau, &flags);
        let plain = |q: &[f64; m::NQ], v: &[f64; m::NV], t: &[f64; m::NV]| flat(m::contact_dynamics(q, v, t, &flags));
        compare("contact_dynamics", &plain, &[stack(&a_q, &f_q), stack(&a_v, &f_v), stack(&a_t, &f_t)]);
        let (a_q, a_v, a_t, f_q, f_v, f_t) =
            m::contact_dynamics_stabilised_derivatives(&q, &v, &tau, &flags, &references, kp, kd);
        let held = |q: &[f64; m::NQ], v: &[f64; m::NV], t: &[f64; m::NV]| {
            flat(m::contact_dynamics_stabilised(q, v, t, &flags, &references, kp, kd))
        };
        compare("contact_dynamics_stabilised", &held, &[stack(&a_q, &f_q), stack(&a_v, &f_v), stack(&a_t, &f_t)]);
        let (v_q, v_v, l_q, l_v) = m::impulse_dynamics_derivatives(&q, &v, &flags, 0.5);
        let jump = |q: &[f64; m::NQ], v: &[f64; m::NV], _: &[f64; m::NV]| flat(m::impulse_dynamics(q, v, &flags, 0.5));
        compare("impulse_dynamics", &jump, &[stack(&v_q, &l_q), stack(&v_v, &l_v)]);
    }};
}
