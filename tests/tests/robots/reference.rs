//! Every robot in robots/: the generated functions against the independent Newton-Euler
//! reference of the test crate, on random states. Relative error <= 1e-10.

use crate::robots::{panda, pendulum, planar2, puma560, sprung, stanford, testarm, ur5};
use dyngen_tests::{FLOOR, Rng, TOL, rel_err, robot};

const STATES: usize = 100;

/// The robot files these tests cover; a file added to robots/ must be added here.
const COVERED: [&str; 7] =
    ["panda.urdf", "pendulum.toml", "planar2.toml", "puma560.toml", "stanford.toml", "testarm.urdf", "ur5.urdf"];

#[test]
fn every_robot_file_is_covered() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml") || n.ends_with(".urdf"))
        .collect();
    files.sort();
    assert_eq!(files, COVERED, "add a module and a `check!` line for each robot file");
}

macro_rules! check {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            dyngen_tests::check_against_reference!($m, robot($file), STATES);
            external_wrench!($m, robot($file));
        }
    };
}

/// The external-wrench functions against the reference Newton-Euler with the wrench on the
/// tip link (at the tip's origin, world axes): tau, and qdd back through them.
macro_rules! external_wrench {
    ($m:ident, $robot:expr) => {{
        const N: usize = $m::DOF;
        let r = $robot;
        let mut rng = Rng::new(0xf0ce);
        for _ in 0..20 {
            let q: [f64; N] = rng.positions(&r).try_into().unwrap();
            let qd: [f64; N] = rng.vec(N, -2.0, 2.0).try_into().unwrap();
            let qdd: [f64; N] = rng.vec(N, -3.0, 3.0).try_into().unwrap();
            let w: [f64; 6] = rng.vec(6, -10.0, 10.0).try_into().unwrap();
            let tau = $m::inverse_dynamics_external(&q, &qd, &qdd, &w);
            let reference = dyngen_tests::inverse_dynamics_tip_wrench(&r, &q, &qd, &qdd, &w);
            assert!(rel_err(&tau, reference.as_slice(), FLOOR) < TOL, "tau with w: {tau:?} vs {reference}");
            let back = $m::forward_dynamics_external(&q, &qd, &tau, &w);
            assert!(rel_err(&back, &qdd, FLOOR) < 1e3 * TOL, "qdd back through the wrench: {back:?} vs {qdd:?}");
        }
    }};
}

check!(pendulum_matches_newton_euler, pendulum, "pendulum.toml");
check!(planar2_matches_newton_euler, planar2, "planar2.toml");
check!(puma560_matches_newton_euler, puma560, "puma560.toml");
check!(stanford_matches_newton_euler, stanford, "stanford.toml");
check!(ur5_matches_newton_euler, ur5, "ur5.urdf");
check!(panda_matches_newton_euler, panda, "panda.urdf");
check!(testarm_matches_newton_euler, testarm, "testarm.urdf");
// Springs at a revolute, a prismatic and a revolute joint (tests/robots/sprung.toml).
check!(sprung_matches_newton_euler, sprung, "../tests/robots/sprung.toml");

/// The symbolic model itself, evaluated in the graph, for every file found in robots/:
/// catches a robot file that has no compiled module yet.
#[test]
fn every_file_in_robots_matches_newton_euler_through_the_graph() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let mut files: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    for path in files.iter().filter(|p| p.extension().is_some_and(|e| e == "toml" || e == "urdf")) {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let r = robot(&name);
        let mut model = dyngen::Model::new(&r);
        let n = r.dof();
        let mut roots: Vec<dyngen::sym::Id> = model.mass_matrix().iter().flatten().copied().collect();
        roots.extend(&model.inverse_dynamics());
        let ev = dyngen::sym::Evaluator::new(&model.graph, &roots);
        let mut rng = Rng::new(7);
        for _ in 0..20 {
            let q = rng.positions(&r);
            let qd = rng.vec(n, -2.0, 2.0);
            let qdd = rng.vec(n, -3.0, 3.0);
            let env = dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() };
            let v = ev.eval(&model.graph, &env);
            let d_ref = dyngen_tests::mass_matrix(&r, &q);
            let flat_ref: Vec<f64> = d_ref.transpose().iter().copied().collect();
            assert!(rel_err(&v[..n * n], &flat_ref, FLOOR) < TOL, "{name}: D");
            let t_ref = dyngen_tests::inverse_dynamics(&r, &q, &qd, &qdd);
            assert!(rel_err(&v[n * n..], t_ref.as_slice(), FLOOR) < TOL, "{name}: tau");
        }
    }
}

#[test]
fn nalgebra_variants_agree_with_arrays() {
    use nalgebra::SVector;
    let q = [0.1, 0.7, -0.4, 0.3, 1.1, -0.2];
    let qd = [0.5, -0.3, 0.2, 0.9, -1.0, 0.4];
    let d = puma560::mass_matrix(&q);
    let dn = puma560::na::mass_matrix(&SVector::from(q));
    let c = puma560::coriolis_matrix(&q, &qd);
    let cn = puma560::na::coriolis_matrix(&SVector::from(q), &SVector::from(qd));
    for i in 0..6 {
        for j in 0..6 {
            assert_eq!(dn[(i, j)], d[i][j]);
            assert_eq!(cn[(i, j)], c[i][j]);
        }
    }
    let g = puma560::na::gravity(&SVector::from(q));
    assert_eq!(g.as_slice(), puma560::gravity(&q));
    // Results that are not joint-space: a 4x4 transform and a 6 x DOF Jacobian.
    let (t, tn) = (puma560::end_effector_pose(&q), puma560::na::end_effector_pose(&SVector::from(q)));
    let (j, jn) = (puma560::jacobian(&q), puma560::na::jacobian(&SVector::from(q)));
    for r in 0..4 {
        for c in 0..4 {
            assert_eq!(tn[(r, c)], t[r][c]);
        }
    }
    for r in 0..6 {
        for c in 0..6 {
            assert_eq!(jn[(r, c)], j[r][c]);
        }
    }
    // Identification: the regressor (DOF x NPARAMS), the base parameters, a runtime-parameter
    // function and the payload helper, whose inertia argument is a Matrix3.
    let qdd = [0.2, -0.1, 0.3, -0.5, 0.4, 0.6];
    let y = puma560::regressor(&q, &qd, &qdd);
    let yn = puma560::na::regressor(&SVector::from(q), &SVector::from(qd), &SVector::from(qdd));
    for r in 0..6 {
        for c in 0..puma560::NPARAMS {
            assert_eq!(yn[(r, c)], y[r][c]);
        }
    }
    let p = SVector::from(puma560::PARAMS);
    assert_eq!(puma560::na::base_parameters(&p).as_slice(), puma560::base_parameters(&puma560::PARAMS));
    let t = puma560::na::inverse_dynamics_with(&p, &SVector::from(q), &SVector::from(qd), &SVector::from(qdd));
    assert_eq!(t.as_slice(), puma560::inverse_dynamics_with(&puma560::PARAMS, &q, &qd, &qdd));
    let inertia = [[0.01, 0.001, 0.0], [0.001, 0.02, 0.0], [0.0, 0.0, 0.03]];
    let com = [0.0, 0.01, 0.1];
    let loaded = puma560::na::add_payload(
        &p,
        1.5,
        &nalgebra::Vector3::from(com),
        &nalgebra::Matrix3::from_fn(|i, j| inertia[i][j]),
    );
    assert_eq!(loaded.as_slice(), puma560::add_payload(&puma560::PARAMS, 1.5, &com, &inertia));
    // The derivatives: tuples of matrices, and the step's 12 x 12 and 12 x 6 Jacobians.
    let (dq, dqd) = puma560::inverse_dynamics_derivatives(&q, &qd, &qdd);
    let (dqn, dqdn) =
        puma560::na::inverse_dynamics_derivatives(&SVector::from(q), &SVector::from(qd), &SVector::from(qdd));
    let minv = puma560::mass_matrix_inverse(&q);
    let minvn = puma560::na::mass_matrix_inverse(&SVector::from(q));
    let (a, b) = puma560::semi_implicit_euler_jacobians(&q, &qd, &qdd, 1e-3);
    let (an, bn) =
        puma560::na::semi_implicit_euler_jacobians(&SVector::from(q), &SVector::from(qd), &SVector::from(qdd), 1e-3);
    for r in 0..6 {
        for c in 0..6 {
            assert_eq!((dqn[(r, c)], dqdn[(r, c)], minvn[(r, c)]), (dq[r][c], dqd[r][c], minv[r][c]));
        }
    }
    for r in 0..12 {
        for c in 0..12 {
            assert_eq!(an[(r, c)], a[r][c]);
        }
        for c in 0..6 {
            assert_eq!(bn[(r, c)], b[r][c]);
        }
    }
    // An integrator through the wrappers.
    let (q1, qd1) = puma560::na::rk4_step(&SVector::from(q), &SVector::from(qd), &SVector::zeros(), 1e-3);
    let (q2, qd2) = puma560::rk4_step(&q, &qd, &[0.0; 6], 1e-3);
    assert_eq!((q1.as_slice(), qd1.as_slice()), (&q2[..], &qd2[..]));
}

macro_rules! identify {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            dyngen_tests::check_identification!($m, robot($file), 20);
        }
    };
}

identify!(pendulum_identification, pendulum, "pendulum.toml");
identify!(planar2_identification, planar2, "planar2.toml");
identify!(puma560_identification, puma560, "puma560.toml");
identify!(stanford_identification, stanford, "stanford.toml");
identify!(ur5_identification, ur5, "ur5.urdf");
identify!(panda_identification, panda, "panda.urdf");
identify!(testarm_identification, testarm, "testarm.urdf");

/// NBASE is the regressor's rank, computed here independently by SVD over 200 states, with a
/// clear gap below it.
macro_rules! rank {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            let (rank, gap) = dyngen_tests::regressor_rank!($m, robot($file));
            assert_eq!($m::NBASE, rank, "NBASE against the SVD rank");
            assert!(gap > 1e4, "singular values either side of the rank differ by {gap:e} only");
        }
    };
}

rank!(puma560_base_parameter_count, puma560, "puma560.toml");
rank!(stanford_base_parameter_count, stanford, "stanford.toml");
rank!(ur5_base_parameter_count, ur5, "ur5.urdf");
rank!(panda_base_parameter_count, panda, "panda.urdf");
rank!(testarm_base_parameter_count, testarm, "testarm.urdf");

#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod puma560_plain {
    dyngen_macros::dynamics!("../robots/puma560.toml", identification = false);
}

#[test]
fn puma560_without_identification_matches_newton_euler() {
    dyngen_tests::check_against_reference!(puma560_plain, robot("puma560.toml"), 10);
}

#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod puma560_core {
    dyngen_macros::dynamics!("../robots/puma560.toml", std = false);
}
mod panda_core {
    dyngen_macros::dynamics!("../robots/panda.urdf", tip = "panda_hand", std = false);
}

// The core-only modules (`std = false`: unfused multiply-adds, the core large-angle reduction)
// against the reference too.
check!(puma560_core_matches_newton_euler, puma560_core, "puma560.toml");
check!(panda_core_matches_newton_euler, panda_core, "panda.urdf");

/// The core-only modules agree with the std ones at angles beyond 1e6 rad, where the two take
/// different sine and cosine paths (a continuous joint that has turned for hours).
#[test]
fn core_modules_agree_at_large_angles() {
    let q = [2.5e6, -3.1e7, 1.0e9, 4.0e6, -7.7e8, 9.9e9];
    let qd = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6];
    let qdd = [0.2, 0.1, -0.3, 0.5, 0.2, -0.4];
    let (a, b) = (puma560::inverse_dynamics(&q, &qd, &qdd), puma560_core::inverse_dynamics(&q, &qd, &qdd));
    assert!(rel_err(&a, &b, FLOOR) < 1e-12, "{a:?} vs {b:?}");
}

/// `POSITION_LIMITS`, `VELOCITY_LIMITS` and `EFFORT_LIMITS` against the URDF files' `<limit>`
/// elements, read here with roxmltree on their own (a continuous joint's position limits are
/// infinite), and a TOML file's `limits` (in degrees there), with no velocity or effort limit.
#[test]
fn limit_constants_are_the_files() {
    fn urdf_limits(file: &str, names: &[&str]) -> Vec<([f64; 2], f64, f64)> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
        let text = std::fs::read_to_string(path).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        names
            .iter()
            .map(|name| {
                let joint = doc
                    .descendants()
                    .find(|n| n.has_tag_name("joint") && n.attribute("name") == Some(name))
                    .unwrap_or_else(|| panic!("{file}: joint {name}"));
                let limit = joint.children().find(|n| n.has_tag_name("limit"));
                let get = |a: &str| limit.and_then(|l| l.attribute(a)).map(|v| v.parse::<f64>().unwrap());
                let position = if joint.attribute("type") == Some("continuous") {
                    [f64::NEG_INFINITY, f64::INFINITY]
                } else {
                    [get("lower").unwrap(), get("upper").unwrap()]
                };
                let positive = |v: Option<f64>| v.filter(|v| *v > 0.0).unwrap_or(f64::INFINITY);
                (position, positive(get("velocity")), positive(get("effort")))
            })
            .collect()
    }
    macro_rules! check {
        ($m:ident, $file:expr) => {{
            let expected = urdf_limits($file, &$m::JOINT_NAMES);
            for (k, (position, velocity, effort)) in expected.into_iter().enumerate() {
                assert_eq!($m::POSITION_LIMITS[k], position, "{} {}", $file, $m::JOINT_NAMES[k]);
                assert_eq!($m::VELOCITY_LIMITS[k], velocity, "{} {}", $file, $m::JOINT_NAMES[k]);
                assert_eq!($m::EFFORT_LIMITS[k], effort, "{} {}", $file, $m::JOINT_NAMES[k]);
            }
        }};
    }
    check!(ur5, "ur5.urdf");
    check!(panda, "panda.urdf");
    check!(testarm, "testarm.urdf");
    assert!(testarm::POSITION_LIMITS.iter().any(|l| l[1] == f64::INFINITY), "the test arm has a continuous joint");
    assert!(panda::VELOCITY_LIMITS.iter().all(|v| v.is_finite()) && panda::EFFORT_LIMITS[0] == 87.0);
    // The PUMA's file: limits in degrees, no velocity or effort limits.
    let [lo, hi] = puma560::POSITION_LIMITS[0];
    assert!((lo + 160f64.to_radians()).abs() < 1e-15 && (hi - 160f64.to_radians()).abs() < 1e-15, "{lo} {hi}");
    assert!(puma560::VELOCITY_LIMITS.iter().chain(&puma560::EFFORT_LIMITS).all(|v| *v == f64::INFINITY));
}
