//! The floating base (#20) against Pinocchio 4.1's free flyer
//! (`tests/fixtures/pinocchio_floating.json`, made by `make_pinocchio_floating.py`), at random
//! states with random unit quaternions, on a 14-joint tree, the quadrupeds solo12 and ANYmal C
//! and a single rigid body: the model in the base frame (`Model::floating`), then every
//! function of the emitted modules (dynamics, Coriolis matrix, integrate and its Jacobians,
//! derivatives, centroidal quantities, frames, external wrenches, contacts); and properties of
//! the simulation (conservation in free fall, RK4's order, the Euler step's Jacobians).

use dyngen::sym::{Env, Evaluator, Id};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use dyngen_tests::{array, assert_close as close, numbers};

fn fixture() -> serde_json::Value {
    dyngen_tests::fixture("pinocchio_floating.json")
}

fn floating(file: &str) -> dyngen::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots").join(file);
    if file.ends_with(".toml") {
        // The file says that it floats, and what its base body is.
        let robot = dyngen::load(&path, file).unwrap_or_else(|e| panic!("{e}"));
        assert!(robot.floating_base, "{file} floats by its own `floating_base = true`");
        return robot;
    }
    // Pinocchio's rnea and aba leave the URDF's <dynamics damping friction> out.
    let options = dyngen::UrdfOptions { floating_base: true, joint_friction: false, ..Default::default() };
    dyngen::load_with(&path, file, &options).unwrap_or_else(|e| panic!("{e}"))
}

fn check(file: &str) {
    check_as(file, file);
}

/// [`check`] of `file` against the fixture's values of `key`: the same robot in another file.
fn check_as(file: &str, key: &str) {
    let data = fixture();
    let fixture = &data["robots"][key];
    let robot = floating(file);
    let names: Vec<&str> = fixture["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    let ours: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(ours, names, "Pinocchio's joint order below the free flyer");
    let mut model = dyngen::Model::floating(&robot);
    assert!(model.is_floating());
    let nv = model.dof;
    assert_eq!(nv, 6 + robot.dof());
    let g = &mut model.graph;
    let qd: Vec<Id> = (0..nv).map(|j| g.var(dyngen::sym::Var::Qd(j as u8))).collect();
    let qdd: Vec<Id> = (0..nv).map(|j| g.var(dyngen::sym::Var::Qdd(j as u8))).collect();
    let zeros = vec![g.zero(); nv];
    let mut roots = model.rnea(&qd, &qdd, true);
    roots.extend(model.rnea(&qd, &zeros, true));
    roots.extend(model.rnea(&zeros, &zeros, true));
    roots.extend(model.mass_matrix_rnea().into_iter().flatten());
    let crba = model.mass_matrix_crba();
    let symmetric = (0..nv).all(|i| (0..nv).all(|j| crba[i][j] == crba[j][i]));
    assert!(symmetric, "the CRBA's M is exactly symmetric");
    roots.extend(crba.into_iter().flatten());
    roots.extend(model.forward_dynamics_crba());
    roots.push(model.kinetic_energy());
    roots.push(model.potential_energy());
    let ev = Evaluator::new(&model.graph, &roots);
    let gravity = Vector3::from_vec(numbers(&fixture["gravity"]));
    let states = fixture["states"].as_array().unwrap();
    assert!(states.len() >= 10);
    for s in states {
        let q = numbers(&s["q"]);
        let (v, a) = (numbers(&s["v"]), numbers(&s["a"]));
        let rotation = UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]));
        let g_base = rotation.inverse() * gravity;
        // Joint angles at their coordinates, six places on; the base has none.
        let mut angles = vec![0.0; nv];
        angles[6..].copy_from_slice(&q[7..]);
        let tau_in = numbers(&s["tau_in"]);
        let env = Env { q: &angles, qd: &v, qdd: &a, tau: &tau_in, gravity: g_base.as_slice(), ..Env::default() };
        let values = ev.eval(&model.graph, &env);
        let (tau, rest) = values.split_at(nv);
        let (nle, rest) = rest.split_at(nv);
        let (gr, rest) = rest.split_at(nv);
        let (m, rest) = rest.split_at(nv * nv);
        let (m_crba, rest) = rest.split_at(nv * nv);
        let (qdd, energies) = rest.split_at(nv);
        // The potential with the base at the world's origin, plus -m_total g . x for its position.
        let mass = s["mass"].as_f64().unwrap();
        let at_x = -mass * gravity.dot(&Vector3::new(q[0], q[1], q[2]));
        let (k, p) = ([energies[0]], [energies[1] + at_x]);
        for (ours, key) in [
            (tau, "tau"),
            (nle, "nle"),
            (gr, "G"),
            (m, "M"),
            (m_crba, "M"),
            (qdd, "aba"),
            (&k[..], "kinetic"),
            (&p[..], "potential"),
        ] {
            let theirs = numbers(&s[key]);
            let e = dyngen_tests::rel_err(ours, &theirs, 1e-3);
            // The solve amplifies M's rounding by its condition number (the tree's qdd reach
            // 2000 at these states): 1e-9 for qdd, as for the derivatives of fixed bases.
            let bound = if key == "aba" { 1e-9 } else { 1e-10 };
            assert!(e < bound, "{file}: {key} relative error {e:e}\nours {ours:?}\ntheirs {theirs:?}");
        }
    }
}

#[test]
fn floating_tree_matches_pinocchio() {
    check("tree14.urdf");
}

#[test]
fn floating_solo12_matches_pinocchio() {
    check("solo12.urdf");
}

#[test]
fn floating_single_body_matches_pinocchio() {
    check("single_body.urdf");
}

/// The two-armed satellite of a DH table with a `[base]` body and `parent = "base"`, against
/// Pinocchio's model of its URDF twin (written from the rows by make_space_arm_urdf.py); and
/// the twin itself.
#[test]
fn a_floating_dh_table_matches_pinocchio() {
    check_as("space_arm.toml", "space_arm.urdf");
    check("space_arm.urdf");
}

/// A TOML file over a URDF floats by its own `floating_base = true`, as by the option; and
/// `floating_base = false` over a URDF hung from `world` by a floating joint is a located error.
#[test]
fn a_toml_file_over_a_urdf_floats_by_its_key() {
    let robots = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let read = |src: &str, dir: &std::path::Path| dyngen::parse_in(src, "solo.toml", dir, &Default::default());
    let src = "name = \"solo\"\nurdf = \"solo12.urdf\"\nfloating_base = true\n";
    let by_key = read(src, &robots).unwrap_or_else(|e| panic!("{e}"));
    let by_option = floating("solo12.urdf");
    assert!(by_key.floating_base);
    assert_eq!(by_key.base_inertial, by_option.base_inertial);
    assert_eq!(by_key.dof(), by_option.dof());
    assert!(!read(&src.replace("true", "false"), &robots).unwrap().floating_base);
    // The base body is the URDF's: a [base] table is one fault, at its header.
    let e = read(&format!("{src}\n[base]\nmass = 3\ncom = [0, 0, 0]\n"), &robots).unwrap_err();
    assert_eq!(e.diagnostics.len(), 1, "{e}");
    assert!(
        e.to_string().starts_with("solo.toml:5:1: error: a TOML file over a URDF takes its base body from the URDF"),
        "{e}"
    );
    // single_body.urdf hung from `world` by a floating joint.
    let dir = std::env::temp_dir().join(format!("dyngen-hung-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let body = std::fs::read_to_string(robots.join("single_body.urdf")).unwrap();
    let (root, _) = body.split_once("<link name=\"").unwrap().1.split_once('"').unwrap();
    let hung = body.replacen(
        "</robot>",
        &format!("  <link name=\"world\"/>\n  <joint name=\"free\" type=\"floating\">\n    <parent link=\"world\"/>\n    <child link=\"{root}\"/>\n  </joint>\n</robot>"),
        1,
    );
    std::fs::write(dir.join("hung.urdf"), hung).unwrap();
    let src = "name = \"body\"\nurdf = \"hung.urdf\"\n";
    assert!(read(src, &dir).unwrap_or_else(|e| panic!("{e}")).floating_base, "hung from world, it floats");
    let src = format!("{src}floating_base = false\n");
    let e = read(&src, &dir).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(e.starts_with("solo.toml:3:17: error: `floating_base = false`, but the URDF"), "{e}");
    assert!(e.contains("hangs its root link from `world` by a `floating` joint"), "{e}");
}

/// The emitted modules: q = [x, y, z, qx, qy, qz, qw, joints], v = [v, w, joints].
mod solo {
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        contact_derivatives = true,
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
    );
}

/// solo12 with a foot held as a surface (CONTACT_6D) and three as points: 15 contact rows on
/// its 18 coordinates.
mod solo_surfaces {
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        contact_derivatives = true,
        identification = false,
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"],
        surface_contacts = ["FL_FOOT"]
    );
}

/// Pinocchio's rnea and aba leave the URDF's damping out.
mod tree {
    dyngen_macros::dynamics!(
        "robots/tree14.urdf",
        snap_tolerance = 1e-9,
        floating_base = true,
        friction = false,
        frames = ["l_finger_b", "r_wrist"]
    );
}

mod body {
    dyngen_macros::dynamics!("robots/single_body.urdf", floating_base = true);
}

/// Floating by its file's `floating_base = true`, without the option.
mod space {
    dyngen_macros::dynamics!("robots/space_arm.toml");
}

/// example-robot-data's ANYmal C: its camera links' inertias break the triangle inequality,
/// so its consistency checks are warnings (which the attribute silences).
#[allow(deprecated)]
mod anymal {
    dyngen_macros::dynamics!(
        "robots/anymal.urdf",
        floating_base = true,
        identification = false,
        physical_consistency = "warn",
        frames = ["LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"]
    );
}

/// The emitted functions of a floating module against the fixture's values of `file`, through
/// the one harness (`dyngen_tests::against_pinocchio!`): the dynamics, the derivatives, and what
/// a free flyer alone has (C(q, v), the factor along `PARENTS`, `integrate` and its Jacobians).
macro_rules! check_emitted {
    ($m:ident, $file:expr) => {
        dyngen_tests::against_pinocchio!($m, "pinocchio_floating.json", $file, [dynamics, derivatives, floating])
    };
}

/// The centroidal quantities, the frames, the external wrenches and the contacts, likewise.
macro_rules! check_world {
    ($m:ident, $file:expr) => {
        dyngen_tests::against_pinocchio!($m, "pinocchio_floating.json", $file, [frames, wrenches, centroidal, contacts])
    };
}

#[test]
fn emitted_solo12_matches_pinocchio() {
    check_emitted!(solo, "solo12.urdf");
    check_world!(solo, "solo12.urdf");
}

#[test]
fn emitted_anymal_matches_pinocchio() {
    check_emitted!(anymal, "anymal.urdf");
    check_world!(anymal, "anymal.urdf");
}

#[test]
fn emitted_tree_matches_pinocchio() {
    check_emitted!(tree, "tree14.urdf");
    check_world!(tree, "tree14.urdf");
}

#[test]
fn emitted_single_body_matches_pinocchio() {
    check_emitted!(body, "single_body.urdf");
}

#[test]
fn emitted_dh_table_matches_pinocchio() {
    check_emitted!(space, "space_arm.urdf");
    check_world!(space, "space_arm.urdf");
}

fn matrix_times(a: &[impl AsRef<[f64]>], x: &[f64]) -> Vec<f64> {
    a.iter().map(|row| row.as_ref().iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

/// Identification on a floating base: the standard parameters against Pinocchio's dynamic
/// parameters (the base body's ten first), the regressor's body columns against
/// `computeJointTorqueRegressor`, and on each state `tau = Y pi`, `tau = Y_B base(pi)`, and the
/// `_with` functions at the module's own parameters and at parameters with a payload on the
/// last body, there against Pinocchio's regressor times the same parameters.
macro_rules! check_identification {
    ($m:ident, $file:expr) => {{
        let data = fixture();
        let fixture = &data["robots"][$file];
        let bodies = 10 * ($m::NJ + 1);
        assert_eq!($m::NPARAMS, bodies + 4 * $m::NJ);
        assert_eq!(
            &$m::PARAM_NAMES[..10],
            &["m0", "mx0", "my0", "mz0", "Ixx0", "Ixy0", "Iyy0", "Ixz0", "Iyz0", "Izz0"]
        );
        close("PARAMS", &$m::PARAMS[..bodies], &numbers(&fixture["parameters"]), 1e-12);
        let base = $m::base_parameters(&$m::PARAMS);
        // A free body's wrench determines all its ten parameters; joints add groupings.
        let grouped = $m::PARAMS.len() - base.len();
        if $m::NJ == 0 {
            assert_eq!(grouped, 0)
        } else {
            assert!(grouped > 0)
        }
        // A payload on the last body (the base itself without joints), in its link frame.
        let com = [0.01, -0.02, 0.03];
        let inertia = [[2e-3, 1e-4, -2e-4], [1e-4, 3e-3, 5e-5], [-2e-4, 5e-5, 1e-3]];
        let heavier = $m::add_payload(&$m::PARAMS, 0.4, &com, &inertia);
        let changed: Vec<usize> = (0..$m::NPARAMS).filter(|&k| heavier[k] != $m::PARAMS[k]).collect();
        let last = 10 * $m::NJ;
        assert!(changed.iter().all(|k| (last..last + 10).contains(k)) && changed.contains(&last), "{changed:?}");
        for s in fixture["states"].as_array().unwrap() {
            let q: [f64; $m::NQ] = array(&s["q"]);
            let (v, a, tau_in): ([f64; $m::NV], [f64; $m::NV], [f64; $m::NV]) =
                (array(&s["v"]), array(&s["a"]), array(&s["tau_in"]));
            let y = $m::regressor(&q, &v, &a);
            let ours: Vec<f64> = y.iter().flat_map(|row| row[..bodies].to_vec()).collect();
            close("regressor", &ours, &numbers(&s["regressor"]), 1e-10);
            let tau = $m::inverse_dynamics(&q, &v, &a);
            close("Y pi", &matrix_times(&y, &$m::PARAMS), &tau, 1e-10);
            close("Y_B base(pi)", &matrix_times(&$m::base_regressor(&q, &v, &a), &base), &tau, 1e-10);
            // The baked functions run on the grouped inertias: rounding apart (3e-12 on the tree).
            close("inverse_dynamics_with", &$m::inverse_dynamics_with(&$m::PARAMS, &q, &v, &a), &tau, 1e-11);
            let m = $m::mass_matrix(&q);
            close("mass_matrix_with", $m::mass_matrix_with(&$m::PARAMS, &q).as_flattened(), m.as_flattened(), 1e-11);
            close("gravity_with", &$m::gravity_with(&$m::PARAMS, &q), &$m::gravity(&q), 1e-11);
            // Against Pinocchio's ABA, as `forward_dynamics` is checked: the two may be emitted
            // by different algorithms (the cheaper of each), the articulated-body one and the
            // LTDL of M, whose roundings differ by about 1e-10 on the tree.
            let fd = $m::forward_dynamics_with(&$m::PARAMS, &q, &v, &tau_in);
            close("forward_dynamics_with", &fd, &numbers(&s["aba"]), 1e-9);
            // The payload, through Pinocchio's regressor (its friction columns are ours).
            let pinocchio: Vec<Vec<f64>> = s["regressor"].as_array().unwrap().iter().map(numbers).collect();
            let mut theirs = matrix_times(&pinocchio, &heavier[..bodies]);
            for (t, row) in theirs.iter_mut().zip(&y) {
                *t += row[bodies..].iter().zip(&heavier[bodies..]).map(|(a, b)| a * b).sum::<f64>();
            }
            close("inverse_dynamics_with a payload", &$m::inverse_dynamics_with(&heavier, &q, &v, &a), &theirs, 1e-10);
            let base = $m::base_parameters(&heavier);
            close("Y_B base(pi) with a payload", &matrix_times(&$m::base_regressor(&q, &v, &a), &base), &theirs, 1e-10);
        }
    }};
}

#[test]
fn identification_on_solo12_matches_pinocchio() {
    check_identification!(solo, "solo12.urdf");
}

#[test]
fn identification_on_the_tree_matches_pinocchio() {
    check_identification!(tree, "tree14.urdf");
}

#[test]
fn identification_on_a_single_body_matches_pinocchio() {
    check_identification!(body, "single_body.urdf");
}

#[test]
fn identification_on_a_dh_table_matches_pinocchio() {
    check_identification!(space, "space_arm.urdf");
}

/// The world's rotation of a unit quaternion `q[3..7]` (x, y, z, w), applied to `x`.
fn rotate(q: &[f64], x: Vector3<f64>) -> Vector3<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5])) * x
}

/// A tumbling free body, RK4 at 1 ms for 2 s: the energy and the angular momentum about the
/// centre of mass are conserved, the linear momentum grows by m g t, and the quaternion stays
/// unit.
#[test]
fn a_tumbling_free_body_conserves_energy_and_momentum() {
    let robot = floating("single_body.urdf");
    let b = robot.base_inertial;
    let (c, inertia) = (Vector3::from(b.com), nalgebra::Matrix3::from_fn(|i, j| b.inertia[i][j]));
    let momenta = |q: &[f64; 7], v: &[f64; 6]| {
        let (lin, w) = (Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]));
        (rotate(q, b.mass * (lin + w.cross(&c))), rotate(q, inertia * w))
    };
    let q0: [f64; 7] = [0.1, -0.2, 0.3, 0.5, -0.5, 0.5, 0.5];
    let mut state = (q0, [0.3, -0.1, 0.5, 2.0, -3.0, 1.5]);
    let energy = |q: &[f64; 7], v: &[f64; 6]| body::kinetic_energy(q, v) + body::potential_energy(q);
    let (e0, (p0, h0)) = (energy(&state.0, &state.1), momenta(&state.0, &state.1));
    let (dt, steps) = (1e-3, 2000);
    for _ in 0..steps {
        state = body::rk4_step(&state.0, &state.1, &[0.0; 6], dt);
    }
    let (e, (p, h)) = (energy(&state.0, &state.1), momenta(&state.0, &state.1));
    let t = dt * steps as f64;
    assert!((e - e0).abs() < 1e-9 * e0.abs(), "energy {e0} -> {e}");
    assert!((h - h0).norm() < 1e-9 * h0.norm(), "angular momentum about the CoM {h0} -> {h}");
    let gravity = Vector3::new(0.0, 0.0, -9.81);
    let expected = p0 + b.mass * gravity * t;
    assert!((p - expected).norm() < 1e-9 * expected.norm(), "linear momentum {p} against {expected}");
    let norm: f64 = state.0[3..7].iter().map(|x| x * x).sum();
    assert!((norm - 1.0).abs() < 1e-13, "|quaternion|^2 = {norm}");
}

/// RK4 on the group is fourth order: halving the step divides the error after 0.5 s of
/// tumbling by about 16 (a second-order scheme, such as stages without `dexp_inv`, gives 4).
#[test]
fn rk4_on_the_floating_base_is_fourth_order() {
    let start = ([0.1, -0.2, 0.3, 0.5, -0.5, 0.5, 0.5], [0.3, -0.1, 0.5, 4.0, -6.0, 3.0]);
    let run = |dt: f64| {
        let mut state = start;
        for _ in 0..(0.5 / dt).round() as usize {
            state = body::rk4_step(&state.0, &state.1, &[0.0; 6], dt);
        }
        state
    };
    let reference = run(0.5 / 4096.0);
    let error = |(q, v): ([f64; 7], [f64; 6])| {
        let sign = if (3..7).map(|i| q[i] * reference.0[i]).sum::<f64>() < 0.0 { -1.0 } else { 1.0 };
        let dq = (0..7).map(|i| if (3..7).contains(&i) { sign * q[i] } else { q[i] } - reference.0[i]);
        let dv = (0..6).map(|i| v[i] - reference.1[i]);
        dq.chain(dv).map(|d| d * d).sum::<f64>().sqrt()
    };
    let errors: Vec<f64> = [0.5 / 32.0, 0.5 / 64.0, 0.5 / 128.0].iter().map(|&dt| error(run(dt))).collect();
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((13.0..19.0).contains(&ratio), "error ratio {ratio} for halved steps (errors {errors:?})");
    }
}

/// A floating robot falling with its limbs swinging under RK4 (1 ms, 0.5 s): energy conserved,
/// the centroidal momentum's angular part too and its linear part growing by m g t, M symmetric
/// positive definite along the way.
macro_rules! free_fall {
    ($m:ident, $mass:expr) => {{
        let mut q = [0.0; $m::NQ];
        q[2] = 0.3;
        q[6] = 1.0;
        for (k, x) in q[7..].iter_mut().enumerate() {
            *x = 0.3 * (k as f64 + 1.0).sin();
        }
        let mut v = [0.0; $m::NV];
        for (k, x) in v.iter_mut().enumerate() {
            *x = 1.5 * (2.0 * k as f64 + 0.5).cos();
        }
        let energy = |q: &[f64; $m::NQ], v: &[f64; $m::NV]| $m::kinetic_energy(q, v) + $m::potential_energy(q);
        let momentum = |q: &[f64; $m::NQ], v: &[f64; $m::NV]| -> [f64; 6] {
            let a = $m::centroidal_momentum_matrix(q);
            std::array::from_fn(|r| (0..$m::NV).map(|c| a[r][c] * v[c]).sum())
        };
        let (e0, h0) = (energy(&q, &v), momentum(&q, &v));
        for step in 0..500 {
            (q, v) = $m::rk4_step(&q, &v, &[0.0; $m::NV], 1e-3);
            if step % 100 == 0 {
                let m = nalgebra::DMatrix::from_fn($m::NV, $m::NV, |i, j| $m::mass_matrix(&q)[i][j]);
                assert_eq!(m, m.transpose(), "M is symmetric");
                assert!(m.cholesky().is_some(), "M is positive definite");
            }
        }
        let e = energy(&q, &v);
        assert!((e - e0).abs() < 1e-8 * e0.abs().max(1.0), "energy {e0} -> {e}");
        let h = momentum(&q, &v);
        let scale = h0.iter().map(|x| x.abs()).fold(1.0, f64::max);
        for k in 0..3 {
            let expected = h0[k] + if k == 2 { -9.81 * $mass * 0.5 } else { 0.0 };
            assert!((h[k] - expected).abs() < 1e-8 * scale, "linear momentum {k}: {} against {expected}", h[k]);
            assert!(
                (h[3 + k] - h0[3 + k]).abs() < 1e-8 * scale,
                "angular momentum about the CoM {k}: {} -> {}",
                h0[3 + k],
                h[3 + k]
            );
        }
    }};
}

#[test]
fn solo12_in_free_fall_conserves_energy() {
    free_fall!(solo, solo_mass());
}

/// The satellite of the DH table: a heavy base body, a prismatic joint, a branch off an arm.
#[test]
fn the_space_arm_in_free_fall_conserves_energy() {
    free_fall!(space, 120.0 + 4.0 + 3.0 + 1.5 + 0.8 + 2.5 + 1.0);
}

mod body_f32 {
    dyngen_macros::dynamics!("robots/single_body.urdf", floating_base = true, scalar = "f32");
}

mod body_core {
    dyngen_macros::dynamics!("robots/single_body.urdf", floating_base = true, std = false);
}

/// The floating base on the other targets, on the single body (the joints' sines and cosines
/// are the fixed bases' kernel, checked on those): without std (core's sin/cos and square
/// root) to 1e-12 of the std module, and in f32 to 1e-4, on the fixture's states, through
/// gravity in the base frame, the forward dynamics and integrate (both of its branches).
#[test]
fn floating_targets_agree_with_f64() {
    let data = fixture();
    let fixture = &data["robots"]["single_body.urdf"];
    let f32s = |x: &[f64]| -> Vec<f32> { x.iter().map(|&v| v as f32).collect() };
    let f64s = |x: &[f32]| -> Vec<f64> { x.iter().map(|&v| f64::from(v)).collect() };
    for s in fixture["states"].as_array().unwrap() {
        let q: [f64; body::NQ] = array(&s["q"]);
        let (v, a): ([f64; body::NV], [f64; body::NV]) = (array(&s["v"]), array(&s["a"]));
        let tau = body::inverse_dynamics(&q, &v, &a);
        let qdd = body::forward_dynamics(&q, &v, &tau);
        let (q32, v32, a32): ([f32; body::NQ], [f32; body::NV], [f32; body::NV]) =
            (f32s(&q).try_into().unwrap(), f32s(&v).try_into().unwrap(), f32s(&a).try_into().unwrap());
        close("core tau", &body_core::inverse_dynamics(&q, &v, &a), &tau, 1e-12);
        close("core qdd", &body_core::forward_dynamics(&q, &v, &tau), &qdd, 1e-12);
        close("f32 tau", &f64s(&body_f32::inverse_dynamics(&q32, &v32, &a32)), &tau, 1e-4);
        for dt in [0.01, 0.7] {
            let stepped = body::integrate(&q, &v, dt);
            close("core integrate", &body_core::integrate(&q, &v, dt), &stepped, 1e-14);
            close("f32 integrate", &f64s(&body_f32::integrate(&q32, &v32, dt as f32)), &stepped, 1e-5);
            let (d0, d1) = body::integrate_jacobians(&q, &v, dt);
            let (c0, c1) = body_core::integrate_jacobians(&q, &v, dt);
            close(
                "core integrate_jacobians",
                &[c0.as_flattened(), c1.as_flattened()].concat(),
                &[d0.as_flattened(), d1.as_flattened()].concat(),
                1e-14,
            );
        }
    }
}

/// The floating inverse dynamics adds the joints' friction to the pass (Pinocchio's rnea has
/// none): with the tree's URDF damping and friction read, tau's joint rows gain
/// `fv qd + fc sign(qd)`, and the base's rows nothing.
#[test]
fn floating_friction_acts_at_the_joints_only() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/tree14.urdf");
    let options = dyngen::UrdfOptions { floating_base: true, ..Default::default() };
    let robot = dyngen::load_with(&path, "tree14.urdf", &options).unwrap();
    assert!(robot.joints.iter().any(|j| j.friction.viscous != 0.0), "the tree has damping");
    let mut model = dyngen::Model::floating(&robot);
    let nv = model.dof;
    let g = &mut model.graph;
    let qd: Vec<Id> = (0..nv).map(|j| g.var(dyngen::sym::Var::Qd(j as u8))).collect();
    let qdd: Vec<Id> = (0..nv).map(|j| g.var(dyngen::sym::Var::Qdd(j as u8))).collect();
    let mut roots = model.inverse_dynamics();
    roots.extend(model.rnea(&qd, &qdd, true));
    let ev = Evaluator::new(&model.graph, &roots);
    let angles: Vec<f64> = (0..nv).map(|k| 0.3 * (k as f64).sin()).collect();
    let v: Vec<f64> = (0..nv).map(|k| 1.1 * (k as f64 + 0.4).cos()).collect();
    let a: Vec<f64> = (0..nv).map(|k| 0.7 * (2.0 * k as f64).sin()).collect();
    let env = Env { q: &angles, qd: &v, qdd: &a, gravity: &[0.1, -0.2, -9.7], ..Env::default() };
    let values = ev.eval(&model.graph, &env);
    let (full, pass) = values.split_at(nv);
    for i in 0..nv {
        let expected = match i.checked_sub(6) {
            None => 0.0,
            Some(k) => {
                let f = robot.joints[k].friction;
                f.viscous * v[i] + f.coulomb * v[i].signum()
            }
        };
        assert!((full[i] - pass[i] - expected).abs() < 1e-12, "row {i}: {} against {expected}", full[i] - pass[i]);
    }
}

mod solo_redundant {
    // Eight point contacts, the feet and the knees: 24 rows on 18 coordinates.
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        frames = [
            "FL_FOOT",
            "FR_FOOT",
            "HL_FOOT",
            "HR_FOOT",
            "FL_LOWER_LEG",
            "FR_LOWER_LEG",
            "HL_LOWER_LEG",
            "HR_LOWER_LEG"
        ]
    );
}

/// solo12 standing: the base 0.3 m up, level, the legs bent.
fn solo_standing() -> [f64; solo::NQ] {
    let mut q = [0.0; solo::NQ];
    (q[2], q[6]) = (0.3, 1.0);
    q[7..].copy_from_slice(&[0.1, 0.8, -1.6, -0.1, 0.8, -1.6, 0.1, -0.8, 1.6, -0.1, -0.8, 1.6]);
    q
}

/// What contact_dynamics guarantees, on solo12 standing: M qdd + h = tau + sum J_i^T f_i, each
/// active contact's acceleration J_i qdd + drift_i = 0, and zero force off contact; without
/// contacts, the forward dynamics; with the feet and knees all in contact (24 rows on 18 coordinates, a singular contact system) the
/// robot is held still, qdd = 0, by forces that balance gravity.
#[test]
fn contact_dynamics_meets_its_constraints() {
    let q = solo_standing();
    let v: [f64; solo::NV] = std::array::from_fn(|k| 0.4 * (k as f64 + 1.0).sin());
    let tau: [f64; solo::NV] = std::array::from_fn(|k| if k < 6 { 0.0 } else { 0.5 * (k as f64).cos() });
    let h: Vec<f64> = solo::coriolis(&q, &v).iter().zip(solo::gravity(&q)).map(|(c, g)| c + g).collect();
    let (m, jacobians, drifts) = (solo::mass_matrix(&q), solo::frame_jacobians(&q), solo::frame_drifts(&q, &v));
    for flags in [[true; 4], [true, false, true, false], [false; 4]] {
        let (a, f) = solo::contact_dynamics(&q, &v, &tau, &flags);
        for i in 0..solo::NV {
            let lhs: f64 = (0..solo::NV).map(|j| m[i][j] * a[j]).sum::<f64>() + h[i];
            let rhs = tau[i] + (0..4).map(|c| (0..3).map(|r| jacobians[c][r][i] * f[c][r]).sum::<f64>()).sum::<f64>();
            assert!((lhs - rhs).abs() < 1e-9 * (1.0 + rhs.abs()), "{flags:?} row {i}: {lhs} against {rhs}");
        }
        for c in 0..4 {
            for r in 0..3 {
                let acc = (0..solo::NV).map(|j| jacobians[c][r][j] * a[j]).sum::<f64>() + drifts[c][r];
                if flags[c] {
                    assert!(acc.abs() < 1e-9, "{flags:?}: foot {c} accelerates at {acc}");
                } else {
                    assert_eq!(f[c][r], 0.0, "{flags:?}: no force off contact");
                }
            }
        }
        if flags == [false; 4] {
            // The forward dynamics, here through M's factor (M^-1 (tau - h)), to rounding.
            dyngen_tests::assert_close("no contact", &a, &solo::forward_dynamics(&q, &v, &tau), 1e-12);
        }
    }
    // Redundant: at rest, held by all eight points.
    let (a, f) = solo_redundant::contact_dynamics(&q, &[0.0; solo::NV], &[0.0; solo::NV], &[true; 8]);
    assert!(a.iter().all(|x| x.abs() < 1e-8), "held still: {a:?}");
    assert!(f.as_flattened().iter().all(|x| x.is_finite()));
    let weight: f64 = f.iter().map(|c| c[2]).sum();
    let mass = solo_mass();
    assert!(
        (weight - mass * 9.81).abs() < 1e-8 * weight,
        "the vertical forces carry m g: {weight} against {}",
        mass * 9.81
    );
}

/// solo12 on its four feet: `contact_dynamics` and `impulse_dynamics` against Pinocchio's
/// `constraintDynamics` and `impulseDynamics`.
#[test]
fn solo12_contacts_match_pinocchio() {
    dyngen_tests::contacts_against_pinocchio!(solo, "solo12.urdf");
    dyngen_tests::contact_derivatives_against_pinocchio!(solo, "solo12.urdf");
}

/// solo12 with a surface foot (CONTACT_6D in LOCAL_WORLD_ALIGNED: the frame's spatial
/// acceleration held at 0, force and torque) and three point feet, against Pinocchio: every
/// contact function and its derivatives (where Pinocchio's analytic ones are off its own
/// differences, the fixture holds the differences).
#[test]
fn solo12_surface_contacts_match_pinocchio() {
    assert_eq!(solo_surfaces::CONTACT_ROWS, 6);
    assert_eq!(solo_surfaces::SURFACE_CONTACTS, [true, false, false, false]);
    dyngen_tests::contacts_against_pinocchio!(solo_surfaces, "solo12.urdf (surfaces)");
    dyngen_tests::contact_derivatives_against_pinocchio!(solo_surfaces, "solo12.urdf (surfaces)");
}

/// What a surface contact guarantees, on solo12 standing with its FL_FOOT a surface: the
/// surface's spatial acceleration is zero (`p'' - w x p' = 0` and `w' = 0`, all six rows) and
/// a point's classical one; M qdd + h = tau + sum J_i^T [f_i; t_i], the torque a surface's own
/// and a point's zero; at rest with every foot held and the torques that cancel gravity at the
/// joints, the vertical forces carry m g; an impact with e = 0 leaves the surface's whole
/// twist at rest, and an elastic one (e = 1) on the surface alone keeps the kinetic energy.
#[test]
fn surface_contacts_hold_the_whole_motion() {
    use solo_surfaces as s;
    let q = solo_standing();
    let v: [f64; s::NV] = std::array::from_fn(|k| 0.4 * (k as f64 + 1.0).sin());
    let tau: [f64; s::NV] = std::array::from_fn(|k| if k < 6 { 0.0 } else { 0.5 * (k as f64).cos() });
    let (jacobians, drifts) = (s::frame_jacobians(&q), s::frame_drifts(&q, &v));
    let twist = |c: usize, x: &[f64; s::NV]| -> [f64; 6] {
        std::array::from_fn(|r| (0..s::NV).map(|j| jacobians[c][r][j] * x[j]).sum::<f64>())
    };
    for flags in [[true; 4], [true, false, true, false], [true, false, false, false]] {
        let (a, f) = s::contact_dynamics(&q, &v, &tau, &flags);
        let w: [[f64; 6]; 4] = std::array::from_fn(|c| f[c]);
        let balance = s::inverse_dynamics_external(&q, &v, &a, &w);
        dyngen_tests::assert_close(&format!("{flags:?}: M qdd + h - J^T f = tau"), &balance, &tau, 1e-9);
        let (t, vel) = (twist(0, &a), twist(0, &v));
        let (w0, p0) = ([vel[3], vel[4], vel[5]], [vel[0], vel[1], vel[2]]);
        let spin = [w0[1] * p0[2] - w0[2] * p0[1], w0[2] * p0[0] - w0[0] * p0[2], w0[0] * p0[1] - w0[1] * p0[0]];
        for r in 0..6 {
            let spatial = t[r] + drifts[0][r] - if r < 3 { spin[r] } else { 0.0 };
            assert!(spatial.abs() < 1e-9, "{flags:?}: the surface's row {r} accelerates at {spatial}");
        }
        for c in 1..4 {
            assert_eq!(&f[c][3..], &[0.0; 3], "a point has no torque");
            let t = twist(c, &a);
            for r in 0..3 {
                let acc = t[r] + drifts[c][r];
                assert!(!flags[c] || acc.abs() < 1e-9, "{flags:?}: foot {c} accelerates at {acc}");
                assert!(flags[c] || f[c][r] == 0.0, "{flags:?}: no force off contact");
            }
        }
        for e in [0.0, 1.0] {
            let (after, _) = s::impulse_dynamics(&q, &v, &flags, e);
            let (before, now) = (twist(0, &v), twist(0, &after));
            for r in 0..6 {
                assert!((now[r] + e * before[r]).abs() < 1e-10, "{flags:?}, e {e}: surface row {r} at {}", now[r]);
            }
            if e == 1.0 && flags == [true, false, false, false] {
                let (k0, k1) = (s::kinetic_energy(&q, &v), s::kinetic_energy(&q, &after));
                assert!((k1 - k0).abs() < 1e-10 * k0, "an elastic impact keeps K: {k0} then {k1}");
            }
        }
    }
    // At rest on all four feet: the forces carry the weight and accelerate the centre of mass,
    // sum f = m (a_com - g), a_com = J_com qdd at rest.
    let g = s::gravity(&q);
    let tau: [f64; s::NV] = std::array::from_fn(|k| if k < 6 { 0.0 } else { g[k] });
    let (a, f) = s::contact_dynamics(&q, &[0.0; s::NV], &tau, &[true; 4]);
    let (mass, com) = (solo_mass(), s::com_jacobian(&q));
    for r in 0..3 {
        let total: f64 = f.iter().map(|c| c[r]).sum();
        let a_com: f64 = (0..s::NV).map(|j| com[r][j] * a[j]).sum();
        let expected = mass * (a_com + if r == 2 { 9.81 } else { 0.0 });
        assert!((total - expected).abs() < 1e-8 * mass * 9.81, "axis {r}: the forces sum to {total}, not {expected}");
    }
}

/// Every contact derivative of the surface module against central differences of its own
/// functions ([`dyngen_tests::contact_derivatives_against_differences`]), one foot off contact.
#[test]
fn surface_contact_derivatives_are_those_of_the_functions() {
    use solo_surfaces as s;
    let q = solo_standing();
    let v: [f64; s::NV] = std::array::from_fn(|k| 0.6 * (k as f64 + 0.5).cos());
    let tau: [f64; s::NV] = std::array::from_fn(|k| if k < 6 { 0.0 } else { 0.3 * (k as f64).sin() });
    dyngen_tests::contact_derivatives_against_differences!(solo_surfaces, q, v, tau, [true, false, true, true]);
}

/// The frame derivatives under the contact derivatives, on solo12 with points and with a
/// surface, q moved by `integrate` ([`dyngen_tests::check_frame_derivatives`]).
#[test]
fn frame_derivatives_are_those_of_the_frames() {
    let v: [f64; solo::NV] = std::array::from_fn(|k| 0.6 * (k as f64 + 0.5).cos());
    let u: [f64; solo::NV] = std::array::from_fn(|k| 0.4 * (1.7 * k as f64).sin());
    let w: [[f64; 6]; 4] = std::array::from_fn(|i| std::array::from_fn(|r| ((3 * i + r) as f64).cos()));
    let moved = |q: &[f64; solo::NQ], c: usize, h: f64| {
        let mut dq = [0.0; solo::NV];
        dq[c] = h;
        solo::integrate(q, &dq, 1.0)
    };
    let mut q = solo_standing();
    q[7..].iter_mut().enumerate().for_each(|(k, x)| *x += 0.2 * (k as f64).sin());
    dyngen_tests::check_frame_derivatives!(solo, q, v, u, w, moved);
    dyngen_tests::check_frame_derivatives!(solo_surfaces, q, v, u, w, moved);
}

/// The contact functions as a microcontroller gets them: solo12 with a surface foot, core only
/// (`std = false`), in f32, with the contact derivatives.
mod solo_surfaces_core_f32 {
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        contact_derivatives = true,
        identification = false,
        std = false,
        scalar = "f32",
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"],
        surface_contacts = ["FL_FOOT"]
    );
}

/// The core-only f32 contact functions against the f64 module's, at the contact fixture's
/// states, every foot held: qdd and the forces, the impact, and the contact derivatives, to
/// 2e-3 of each result's largest entry (single precision through a contact system whose
/// condition number reaches 1e4 here).
#[test]
fn core_f32_contacts_agree_with_f64() {
    use solo_surfaces_core_f32 as s32;
    let fixture = dyngen_tests::fixture("pinocchio_contacts.json");
    let to32 = |x: &[f64]| -> Vec<f32> { x.iter().map(|v| *v as f32).collect() };
    let to64 = |x: &[f32]| -> Vec<f64> { x.iter().map(|v| f64::from(*v)).collect() };
    let all = [true; 4];
    for state in fixture["robots"]["solo12.urdf (surfaces)"]["states"].as_array().unwrap() {
        let (q, v, tau) = dyngen_tests::contact_state::<{ solo_surfaces::NQ }, { solo_surfaces::NV }>(state);
        let (q32, v32, t32): ([f32; s32::NQ], [f32; s32::NV], [f32; s32::NV]) =
            (to32(&q).try_into().unwrap(), to32(&v).try_into().unwrap(), to32(&tau).try_into().unwrap());
        let (a, f) = solo_surfaces::contact_dynamics(&q, &v, &tau, &all);
        let (a32, f32_) = s32::contact_dynamics(&q32, &v32, &t32, &all);
        dyngen_tests::assert_close("f32 qdd", &to64(&a32), &a, 2e-3);
        dyngen_tests::assert_close("f32 forces", &to64(f32_.as_flattened()), f.as_flattened(), 2e-3);
        let (after, l) = solo_surfaces::impulse_dynamics(&q, &v, &all, 0.5);
        let (after32, l32) = s32::impulse_dynamics(&q32, &v32, &all, 0.5);
        dyngen_tests::assert_close("f32 qd after", &to64(&after32), &after, 2e-3);
        dyngen_tests::assert_close("f32 impulses", &to64(l32.as_flattened()), l.as_flattened(), 2e-3);
        let d64 = solo_surfaces::contact_dynamics_derivatives(&q, &v, &tau, &all);
        let d32 = s32::contact_dynamics_derivatives(&q32, &v32, &t32, &all);
        dyngen_tests::assert_close("f32 dqdd/dq", &to64(d32.0.as_flattened()), d64.0.as_flattened(), 2e-3);
        dyngen_tests::assert_close("f32 dqdd/dtau", &to64(d32.2.as_flattened()), d64.2.as_flattened(), 2e-3);
        let (df64, df32) = (d64.3.as_flattened().as_flattened().to_vec(), to64(d32.3.as_flattened().as_flattened()));
        dyngen_tests::assert_close("f32 df/dq", &df32, &df64, 2e-3);
    }
}

/// A second quadruped, example-robot-data's ANYmal C on its four feet: `contact_dynamics`,
/// `contact_dynamics_stabilised` and `impulse_dynamics` against Pinocchio's.
#[test]
fn anymal_contacts_match_pinocchio() {
    dyngen_tests::contacts_against_pinocchio!(anymal, "anymal.urdf");
}

/// What impulse_dynamics guarantees, on solo12 at random velocities: M (qd_after - qd) =
/// sum J_i^T L_i, each active contact's velocity after the impact is -e times the one before
/// (at rest for e = 0), zero impulse off contact; an elastic impact (e = 1) at a single
/// contact keeps the kinetic energy; without contacts nothing changes.
#[test]
fn impulse_dynamics_meets_its_constraints() {
    let q = solo_standing();
    let v: [f64; solo::NV] = std::array::from_fn(|k| 0.7 * (k as f64 + 1.0).sin() - 0.2);
    let (m, jacobians) = (solo::mass_matrix(&q), solo::frame_jacobians(&q));
    let foot_velocity =
        |c: usize, r: usize, x: &[f64; solo::NV]| (0..solo::NV).map(|j| jacobians[c][r][j] * x[j]).sum::<f64>();
    for flags in [[true; 4], [true, false, true, false], [false, true, false, false]] {
        for e in [0.0, 0.5, 1.0] {
            let (after, l) = solo::impulse_dynamics(&q, &v, &flags, e);
            for i in 0..solo::NV {
                let lhs: f64 = (0..solo::NV).map(|j| m[i][j] * (after[j] - v[j])).sum();
                let rhs: f64 = (0..4).map(|c| (0..3).map(|r| jacobians[c][r][i] * l[c][r]).sum::<f64>()).sum();
                assert!(
                    (lhs - rhs).abs() < 1e-10 * (1.0 + rhs.abs()),
                    "{flags:?}, e {e}, row {i}: {lhs} against {rhs}"
                );
            }
            for (c, impulse) in l.iter().enumerate() {
                for (r, component) in impulse.iter().enumerate() {
                    if flags[c] {
                        let (before, now) = (foot_velocity(c, r, &v), foot_velocity(c, r, &after));
                        assert!(
                            (now + e * before).abs() < 1e-10,
                            "{flags:?}, e {e}: foot {c} at {now}, before {before}"
                        );
                    } else {
                        assert_eq!(*component, 0.0, "{flags:?}: no impulse off contact");
                    }
                }
            }
            if e == 1.0 && flags.iter().filter(|f| **f).count() == 1 {
                let (k0, k1) = (solo::kinetic_energy(&q, &v), solo::kinetic_energy(&q, &after));
                assert!((k1 - k0).abs() < 1e-10 * k0, "an elastic impact keeps K: {k0} then {k1}");
            }
        }
    }
    assert_eq!(solo::impulse_dynamics(&q, &v, &[false; 4], 0.5).0, v, "no contact, no jump");
}

/// solo12's total mass, from its centroidal momentum matrix: A_G's linear rows at the base's
/// linear velocity are m times the orientation.
fn solo_mass() -> f64 {
    let mut q = [0.0; solo::NQ];
    q[6] = 1.0;
    solo::centroidal_momentum_matrix(&q)[0][0]
}

/// `Ṁ - 2 C` is skew-symmetric on the floating base: Ṁ by a central difference along the motion,
/// q moved by `integrate`.
#[test]
fn mdot_minus_two_c_is_skew_on_the_floating_base() {
    let data = fixture();
    for s in data["robots"]["solo12.urdf"]["states"].as_array().unwrap() {
        let q: [f64; solo::NQ] = array(&s["q"]);
        let v: [f64; solo::NV] = array(&s["v"]);
        let h = 1e-6;
        let (ahead, behind) =
            (solo::mass_matrix(&solo::integrate(&q, &v, h)), solo::mass_matrix(&solo::integrate(&q, &v, -h)));
        let c = solo::coriolis_matrix(&q, &v);
        let mut largest: f64 = 0.0;
        for i in 0..solo::NV {
            for j in 0..solo::NV {
                let s_ij = (ahead[i][j] - behind[i][j]) / (2.0 * h) - 2.0 * c[i][j];
                let s_ji = (ahead[j][i] - behind[j][i]) / (2.0 * h) - 2.0 * c[j][i];
                largest = largest.max((s_ij + s_ji).abs());
            }
        }
        assert!(largest < 1e-6, "Ṁ - 2C is skew: largest |S + S^T| {largest:e}");
    }
}

/// The local coordinates of `b` seen from `a` on the free flyer's group (SE(3) for the base,
/// differences for the joints): `log(a^-1 b)`, the inverse of `integrate(a, ., 1)`.
fn local(a: &[f64; solo::NQ], b: &[f64; solo::NQ]) -> [f64; solo::NV] {
    let quat = |q: &[f64; solo::NQ]| UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]));
    let (ra, rb) = (quat(a), quat(b));
    let phi = (ra.inverse() * rb).scaled_axis();
    let dp = ra.inverse() * Vector3::new(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    // V(phi)^-1 to second order in phi, which is O(h) here.
    let rho = dp - 0.5 * phi.cross(&dp) + phi.cross(&phi.cross(&dp)) / 12.0;
    let mut out = [0.0; solo::NV];
    out[..3].copy_from_slice(rho.as_slice());
    out[3..6].copy_from_slice(phi.as_slice());
    for k in 6..solo::NV {
        out[k] = b[k + 1] - a[k + 1];
    }
    out
}

/// `semi_implicit_euler_jacobians` on the floating base is the step's derivative in the
/// tangent spaces: central differences of the step, q perturbed by `integrate` and the new q
/// read in local coordinates.
#[test]
fn floating_euler_jacobians_are_the_steps_derivative() {
    let data = fixture();
    let s = &data["robots"]["solo12.urdf"]["states"][3];
    let (q, v, tau): ([f64; solo::NQ], [f64; solo::NV], [f64; solo::NV]) =
        (array(&s["q"]), array(&s["v"]), array(&s["tau_in"]));
    let dt = 0.01;
    let (a, b) = solo::semi_implicit_euler_jacobians(&q, &v, &tau, dt);
    let (q0, v0) = solo::semi_implicit_euler_step(&q, &v, &tau, dt);
    let h = 1e-6;
    let n = solo::NV;
    // Column c of the state (q's tangent, then v), then of tau.
    for c in 0..3 * n {
        let step = |sign: f64| {
            let (mut q1, mut v1, mut t1) = (q, v, tau);
            let mut e = [0.0; solo::NV];
            e[c % n] = sign * h;
            match c / n {
                0 => q1 = solo::integrate(&q, &e, 1.0),
                1 => v1[c - n] += sign * h,
                _ => t1[c - 2 * n] += sign * h,
            }
            let (qn, vn) = solo::semi_implicit_euler_step(&q1, &v1, &t1, dt);
            let mut x = [0.0; 2 * solo::NV];
            x[..n].copy_from_slice(&local(&q0, &qn));
            for k in 0..n {
                x[n + k] = vn[k] - v0[k];
            }
            x
        };
        let (ahead, behind) = (step(1.0), step(-1.0));
        for r in 0..2 * n {
            let fd = (ahead[r] - behind[r]) / (2.0 * h);
            let ours = if c < 2 * n { a[r][c] } else { b[r][c - 2 * n] };
            assert!((ours - fd).abs() < 1e-6 * (1.0 + fd.abs()), "row {r} column {c}: {ours} against {fd}");
        }
    }
}

/// example-robot-data's Talos humanoid (talos_reduced, 32 joints) on a free flyer against
/// Pinocchio 4.1 (`tests/fixtures/pinocchio_talos_floating.json`, from
/// `make_pinocchio_floating.py --talos`), with its two soles as the frames. Its URDF is under
/// CC BY-NC-ND, so the project does not ship it: `.ci/run` takes it from example-robot-data's
/// wheel on PyPI and runs this test with `DYNGEN_TALOS_URDF` set. Its module would take minutes
/// to build in every test run, so this evaluates the model's expressions for every output of
/// the table a floating module has, in each of its forms, at Pinocchio's states (the emitted code
/// is compared with Pinocchio on solo12, ANYmal and the tree). The rigid contacts on both soles,
/// and on the left alone, are solved from our M, h, sole Jacobians and drifts by the KKT system
/// and compared with the fixture's (Pinocchio's M, h, J and drifts); and the soles held as
/// surfaces (CONTACT_6D), forces and impacts, against Pinocchio's constraintDynamics and
/// impulseDynamics.
#[test]
#[ignore = "needs DYNGEN_TALOS_URDF, example-robot-data's talos_reduced.urdf; .ci/run sets it"]
fn talos_on_a_free_flyer_matches_pinocchio() {
    use dyngen::emit::outputs::{Body, OUTPUTS, Which};
    use nalgebra::{DMatrix, DVector};
    let path = std::env::var("DYNGEN_TALOS_URDF")
        .expect("DYNGEN_TALOS_URDF: the path of example-robot-data's talos_data/robots/talos_reduced.urdf");
    let frames = vec!["left_sole_link".to_string(), "right_sole_link".to_string()];
    let options =
        dyngen::UrdfOptions { floating_base: true, joint_friction: false, frames: Some(frames), ..Default::default() };
    let robot = dyngen::load_with(std::path::Path::new(&path), "talos_reduced.urdf", &options).unwrap();
    let fixture = dyngen_tests::fixture("pinocchio_talos_floating.json");
    let data = &fixture["robots"]["talos_reduced.urdf"];
    let names: Vec<&str> = data["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert_eq!(robot.joints.iter().map(|j| j.name.as_str()).collect::<Vec<_>>(), names, "Pinocchio's joint order");
    let mut model = dyngen::Model::of(&robot);
    assert!(model.is_floating());
    let nv = model.dof;
    assert_eq!(nv, 38);
    let standard: Vec<f64> = model.description.standard.iter().map(|(_, v)| *v).collect();
    close("PARAMS", &standard[..10 * 33], &numbers(&data["parameters"]), 1e-12);
    let gravity = Vector3::from_vec(numbers(&data["gravity"]));
    let mut checked = Vec::new();
    for s in data["states"].as_array().unwrap() {
        let q = numbers(&s["q"]);
        let (v, a, tau_in) = (numbers(&s["v"]), numbers(&s["a"]), numbers(&s["tau_in"]));
        let rotation = UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]));
        let g_base = rotation.inverse() * gravity;
        let r = rotation.to_rotation_matrix();
        let r: Vec<f64> = (0..9).map(|k| r[(k / 3, k % 3)]).collect();
        // The base's position at its coordinates, the joint angles six places on.
        let mut at = vec![0.0; nv];
        at[..3].copy_from_slice(&q[..3]);
        at[6..].copy_from_slice(&q[7..]);
        let wrenches = numbers(&s["wrenches"]);
        let env = Env {
            q: &at,
            qd: &v,
            qdd: &a,
            tau: &tau_in,
            gravity: g_base.as_slice(),
            rotation: &r,
            wrenches: &wrenches,
            ..Env::default()
        };
        let key = |k: &str| numbers(&s[k]);
        let cv: Vec<f64> = key("nle").iter().zip(key("G")).map(|(h, g)| h - g).collect();
        let expected = |name: &str| -> Option<(Vec<f64>, f64)> {
            Some(match name {
                "mass_matrix" => (key("M"), 1e-10),
                "gravity" => (key("G"), 1e-10),
                "coriolis" => (cv.clone(), 1e-10),
                "coriolis_matrix" => (key("coriolis_matrix"), 1e-10),
                "inverse_dynamics" => (key("tau"), 1e-10),
                "forward_dynamics" => (key("aba"), 1e-9),
                "inverse_dynamics_external" => (key("rnea_external"), 1e-10),
                "forward_dynamics_external" => (key("aba_external"), 1e-9),
                "kinetic_energy" => (key("kinetic"), 1e-10),
                "potential_energy" => (key("potential"), 1e-10),
                "center_of_mass" => (key("com"), 1e-10),
                "com_jacobian" => (key("com_jacobian"), 1e-10),
                "centroidal_momentum_matrix" => (key("centroidal_map"), 1e-10),
                "centroidal_momentum_drift" => (key("centroidal_drift"), 1e-10),
                "frame_poses" => (key("frame_poses"), 1e-10),
                "frame_jacobians" => (key("frame_jacobians"), 1e-10),
                "frame_drifts" => (key("frame_drifts"), 1e-10),
                "inverse_dynamics_derivatives" => ([key("dtau_dq"), key("dtau_dv")].concat(), 1e-9),
                _ => return None,
            })
        };
        let mut values: std::collections::HashMap<&str, Vec<f64>> = Default::default();
        for output in OUTPUTS.iter().filter(|o| o.bases.has(true)) {
            let (Body::Graph(forms), Which::Baked) = (output.body, output.model) else { continue };
            if output.name == "regressor" {
                // Ten columns per body of Pinocchio's (the base's first), then four actuator
                // columns per joint of ours.
                let theirs = key("regressor");
                for form in forms(&mut model) {
                    let y = Evaluator::new(&model.graph, &form.roots).eval(&model.graph, &env);
                    let cols = y.len() / nv;
                    let ours: Vec<f64> = y.chunks(cols).flat_map(|row| row[..10 * 33].to_vec()).collect();
                    close(&format!("regressor ({})", form.name), &ours, &theirs, 1e-10);
                    checked.push(format!("regressor ({})", form.name));
                }
                continue;
            }
            let Some((theirs, tol)) = expected(output.name) else { continue };
            for form in forms(&mut model) {
                let ours = Evaluator::new(&model.graph, &form.roots).eval(&model.graph, &env);
                close(&format!("{} ({})", output.name, form.name), &ours, &theirs, tol);
                checked.push(format!("{} ({})", output.name, form.name));
                values.insert(output.name, ours);
            }
        }
        // M^-1 and dqdd/dx, which the module solves at run time through M's factorisation
        // (checked there on the emitted solo12, anymal, tree and single body): here the same
        // identities, M^-1 by nalgebra from our M, and -M^-1 dtau/dx with our dtau/dx at our
        // qdd, against Pinocchio's.
        let m_ours = DMatrix::from_row_slice(nv, nv, &values["mass_matrix"]);
        let minv = m_ours.cholesky().expect("M is positive definite").inverse();
        let minv_rows: Vec<f64> = (0..nv * nv).map(|k| minv[(k / nv, k % nv)]).collect();
        close("M^-1 (nalgebra, of our M)", &minv_rows, &key("Minv"), 1e-9);
        let qdd_ours = values["forward_dynamics"].clone();
        let at_qdd = Env { qdd: &qdd_ours, ..env };
        let derivatives = OUTPUTS.iter().find(|o| o.name == "inverse_dynamics_derivatives").unwrap();
        let Body::Graph(forms) = derivatives.body else { unreachable!("dtau/dx is written from the model") };
        for form in forms(&mut model) {
            let dtau = Evaluator::new(&model.graph, &form.roots).eval(&model.graph, &at_qdd);
            let (dq, dv) = dtau.split_at(nv * nv);
            let minus = |d: &[f64]| -(&minv * DMatrix::from_row_slice(nv, nv, d));
            let rows = |m: DMatrix<f64>| -> Vec<f64> { (0..nv * nv).map(|k| m[(k / nv, k % nv)]).collect() };
            let ours = [rows(minus(dq)), rows(minus(dv))].concat();
            let theirs = [key("daba_dq"), key("daba_dv")].concat();
            close(&format!("-M^-1 dtau/dx at qdd ({})", form.name), &ours, &theirs, 5e-9);
            checked.push(format!("forward_dynamics_derivatives as -M^-1 dtau/dx ({})", form.name));
        }
        // Rigid point contacts on the soles: M a + h = tau + J^T f, J a + drift = 0, from our
        // values, against the fixture's solution from Pinocchio's.
        let (m, jac, drift) = (&values["mass_matrix"], &values["frame_jacobians"], &values["frame_drifts"]);
        let h: Vec<f64> = cv.iter().zip(&values["gravity"]).map(|(c, g)| c + g).collect();
        close("C v + g", &h, &key("nle"), 1e-10);
        for case in s["contacts"].as_array().unwrap() {
            let flags: Vec<bool> = case["contacts"].as_array().unwrap().iter().map(|b| b.as_bool().unwrap()).collect();
            let active: Vec<usize> = (0..flags.len()).filter(|&f| flags[f]).collect();
            let k = 3 * active.len();
            let mut kkt = DMatrix::<f64>::zeros(nv + k, nv + k);
            let mut rhs = DVector::<f64>::zeros(nv + k);
            for i in 0..nv {
                for j in 0..nv {
                    kkt[(i, j)] = m[i * nv + j];
                }
                rhs[i] = tau_in[i] - h[i];
            }
            for (c, &f) in active.iter().enumerate() {
                for row in 0..3 {
                    let r = nv + 3 * c + row;
                    for j in 0..nv {
                        let x = jac[(f * 6 + row) * nv + j];
                        kkt[(r, j)] = x;
                        kkt[(j, r)] = -x;
                    }
                    rhs[r] = -drift[f * 6 + row];
                }
            }
            let x = kkt.lu().solve(&rhs).expect("the soles' contacts are independent");
            close(&format!("contact qdd {flags:?}"), &x.as_slice()[..nv], &numbers(&case["a"]), 1e-9);
            let mut forces = vec![0.0; 3 * flags.len()];
            for (c, &f) in active.iter().enumerate() {
                forces[3 * f..3 * f + 3].copy_from_slice(&x.as_slice()[nv + 3 * c..nv + 3 * c + 3]);
            }
            close(&format!("contact forces {flags:?}"), &forces, &numbers(&case["forces"]), 1e-9);
            checked.push(format!("contacts {flags:?}"));
        }
        // The soles held as surfaces (CONTACT_6D in LOCAL_WORLD_ALIGNED, Pinocchio's
        // constraintDynamics and impulseDynamics): all six rows of each sole, its spatial
        // acceleration zero (the classical linear rows less w x v, (v, w) = J qd), from our values
        // by the KKT system, as the emitted functions hold a surface (checked on solo12).
        for case in s["surface_contacts"].as_array().unwrap() {
            let flags: Vec<bool> = case["contacts"].as_array().unwrap().iter().map(|b| b.as_bool().unwrap()).collect();
            let active: Vec<usize> = (0..flags.len()).filter(|&f| flags[f]).collect();
            let k = 6 * active.len();
            let row = |f: usize, r: usize| -> Vec<f64> { (0..nv).map(|j| jac[(f * 6 + r) * nv + j]).collect() };
            let dot = |a: &[f64], b: &[f64]| -> f64 { a.iter().zip(b).map(|(x, y)| x * y).sum() };
            let mut kkt = DMatrix::<f64>::zeros(nv + k, nv + k);
            for i in 0..nv {
                for j in 0..nv {
                    kkt[(i, j)] = m[i * nv + j];
                }
            }
            let (mut held, mut impact) = (DVector::<f64>::zeros(nv + k), DVector::<f64>::zeros(nv + k));
            let e = case["restitution"].as_f64().unwrap();
            for i in 0..nv {
                held[i] = tau_in[i] - h[i];
                impact[i] = (0..nv).map(|j| m[i * nv + j] * v[j]).sum();
            }
            for (c, &f) in active.iter().enumerate() {
                let twist: Vec<f64> = (0..6).map(|r| dot(&row(f, r), &v)).collect();
                let spin = [
                    twist[4] * twist[2] - twist[5] * twist[1],
                    twist[5] * twist[0] - twist[3] * twist[2],
                    twist[3] * twist[1] - twist[4] * twist[0],
                ];
                for r in 0..6 {
                    let at = nv + 6 * c + r;
                    for (j, x) in row(f, r).into_iter().enumerate() {
                        kkt[(at, j)] = x;
                        kkt[(j, at)] = -x;
                    }
                    held[at] = -(drift[f * 6 + r] - if r < 3 { spin[r] } else { 0.0 });
                    impact[at] = -e * twist[r];
                }
            }
            let lu = kkt.lu();
            for (what, rhs, key, per) in
                [("surface contacts", &held, "a", "forces"), ("surface impact", &impact, "v_after", "impulses")]
            {
                let x = lu.solve(rhs).expect("the soles' surfaces are independent");
                close(&format!("{what} {flags:?}: qdd or qd after"), &x.as_slice()[..nv], &numbers(&case[key]), 1e-9);
                let mut per_frame = vec![0.0; 6 * flags.len()];
                for (c, &f) in active.iter().enumerate() {
                    per_frame[6 * f..6 * f + 6].copy_from_slice(&x.as_slice()[nv + 6 * c..nv + 6 * c + 6]);
                }
                close(&format!("{what} {flags:?}: {per}"), &per_frame, &numbers(&case[per]), 1e-9);
                checked.push(format!("{what} {flags:?}"));
            }
        }
    }
    checked.sort();
    checked.dedup();
    assert!(checked.len() >= 23, "{checked:?}");
    eprintln!("checked against Pinocchio: {}", checked.join(", "));
}

/// solo12's module with a batch of four states and the nalgebra wrappers (the derivatives and
/// the identification left out, to keep the build short: they are written as the other
/// functions of the model are, and the single body's batch has the identification).
mod solo_batch {
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        lanes = 4,
        nalgebra = true,
        derivatives = false,
        identification = false,
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
    );
}

/// A single body over eight lanes: without AVX-512 each body runs twice over four.
mod body_batch {
    dyngen_macros::dynamics!("robots/single_body.urdf", floating_base = true, lanes = 8);
}

/// `L` states of `N` entries each.
type PerLane<const N: usize, const L: usize> = [[f64; N]; L];

/// Random floating states over `L` lanes: q with a unit quaternion, then v, a and tau.
fn floating_lanes<const Q: usize, const V: usize, const L: usize>(
    rng: &mut dyngen_tests::Rng,
) -> (PerLane<Q, L>, PerLane<V, L>, PerLane<V, L>, PerLane<V, L>) {
    let q = std::array::from_fn(|_| {
        let mut q: [f64; Q] = std::array::from_fn(|_| rng.uniform(-1.5, 1.5));
        let n = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
        q[3..7].iter_mut().for_each(|x| *x /= n);
        q
    });
    let mut draw = |scale: f64| std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(-scale, scale)));
    (q, draw(2.0), draw(3.0), draw(20.0))
}

/// Every function of a floating module's batch, lane against scalar, bit for bit: those of the
/// model over the lanes, and those written in Rust (integrate, its Jacobians, the steps, the
/// contacts) lane by lane through the scalar function. A large step in one lane takes
/// `integrate` off its Taylor branch there only.
macro_rules! check_floating_lanes {
    ($m:ident, $checked:ident, $rng:ident) => {{
        const L: usize = $m::batch::LANES;
        let (q, v, a, tau) = floating_lanes::<{ $m::NQ }, { $m::NV }, L>(&mut $rng);
        let mut dt: [f64; L] = std::array::from_fn(|l| 1e-3 * (1.0 + l as f64));
        dt[L - 1] = 0.7;
        dyngen_tests::lanes_agree!($m, $checked, mass_matrix(q));
        dyngen_tests::lanes_agree!($m, $checked, gravity(q));
        dyngen_tests::lanes_agree!($m, $checked, coriolis(q, v));
        dyngen_tests::lanes_agree!($m, $checked, coriolis_matrix(q, v));
        dyngen_tests::lanes_agree!($m, $checked, friction(v));
        dyngen_tests::lanes_agree!($m, $checked, inverse_dynamics(q, v, a));
        dyngen_tests::lanes_agree!($m, $checked, forward_dynamics(q, v, tau));
        dyngen_tests::lanes_agree!($m, $checked, kinetic_energy(q, v));
        dyngen_tests::lanes_agree!($m, $checked, potential_energy(q));
        dyngen_tests::lanes_agree!($m, $checked, integrate(q, v; dt));
        dyngen_tests::lanes_agree!($m, $checked, integrate_jacobians(q, v; dt));
        dyngen_tests::lanes_agree!($m, $checked, rk4_step(q, v, tau; dt));
        dyngen_tests::lanes_agree!($m, $checked, rk4_step_frictionless(q, v, tau; dt));
        dyngen_tests::lanes_agree!($m, $checked, semi_implicit_euler_step(q, v, tau; dt));
        dyngen_tests::lanes_agree!($m, $checked, semi_implicit_euler_step_frictionless(q, v, tau; dt));
        dyngen_tests::lanes_agree!($m, $checked, center_of_mass(q));
        dyngen_tests::lanes_agree!($m, $checked, com_jacobian(q));
        dyngen_tests::lanes_agree!($m, $checked, centroidal_momentum_matrix(q));
        dyngen_tests::lanes_agree!($m, $checked, centroidal_momentum_drift(q, v));
        (q, v, a, tau)
    }};
}

/// The identification functions of a floating module's batch, lane against scalar.
macro_rules! check_identification_lanes {
    ($m:ident, $checked:ident, $rng:ident, ($q:ident, $v:ident, $a:ident, $tau:ident)) => {{
        const L: usize = $m::batch::LANES;
        let p: [[f64; $m::NPARAMS]; L] =
            std::array::from_fn(|_| $m::PARAMS.map(|x| x * (1.0 + 0.1 * $rng.uniform(-1.0, 1.0))));
        dyngen_tests::lanes_agree!($m, $checked, regressor($q, $v, $a));
        dyngen_tests::lanes_agree!($m, $checked, base_regressor($q, $v, $a));
        dyngen_tests::lanes_agree!($m, $checked, base_parameters(p));
        dyngen_tests::lanes_agree!($m, $checked, inverse_dynamics_with(p, $q, $v, $a));
        dyngen_tests::lanes_agree!($m, $checked, mass_matrix_with(p, $q));
        dyngen_tests::lanes_agree!($m, $checked, gravity_with(p, $q));
        dyngen_tests::lanes_agree!($m, $checked, forward_dynamics_with(p, $q, $v, $tau));
    }};
}

#[test]
fn floating_batches_equal_scalar() {
    // The unoptimised batch functions keep their lane arrays on the stack.
    std::thread::Builder::new().stack_size(256 << 20).spawn(floating_batches).unwrap().join().unwrap();
}

fn floating_batches() {
    use dyngen_tests::targets::{assert_lanes_equal, flat, lanes};
    let mut rng = dyngen_tests::Rng::new(0xf1a7);
    let mut checked = std::collections::BTreeSet::new();
    for _ in 0..3 {
        let (q, v, a, tau) = check_floating_lanes!(solo_batch, checked, rng);
        dyngen_tests::lanes_agree!(solo_batch, checked, mass_matrix_inverse(q));
        dyngen_tests::lanes_agree!(solo_batch, checked, frame_poses(q));
        dyngen_tests::lanes_agree!(solo_batch, checked, frame_jacobians(q));
        dyngen_tests::lanes_agree!(solo_batch, checked, frame_drifts(q, v));
        let w: [[[f64; 6]; solo_batch::NFRAMES]; 4] =
            std::array::from_fn(|_| std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(-5.0, 5.0))));
        // The wrenches in the batch's layout, `[frame][component][lane]`.
        let wl: [[[f64; 4]; 6]; solo_batch::NFRAMES] =
            std::array::from_fn(|f| std::array::from_fn(|k| std::array::from_fn(|l| w[l][f][k])));
        let (ql, vl, al, tl) = (lanes(&q), lanes(&v), lanes(&a), lanes(&tau));
        let batch = flat(&solo_batch::batch::inverse_dynamics_external(&ql, &vl, &al, &wl));
        assert_lanes_equal("inverse_dynamics_external", 4, &batch, |l| {
            flat(&solo_batch::inverse_dynamics_external(&q[l], &v[l], &a[l], &w[l]))
        });
        let batch = flat(&solo_batch::batch::forward_dynamics_external(&ql, &vl, &tl, &wl));
        assert_lanes_equal("forward_dynamics_external", 4, &batch, |l| {
            flat(&solo_batch::forward_dynamics_external(&q[l], &v[l], &tau[l], &w[l]))
        });
        checked.extend(["inverse_dynamics_external", "forward_dynamics_external"]);
        // The contacts' flags are the same in every lane.
        for flags in [[true; 4], [true, false, true, true]] {
            let batch = flat(&solo_batch::batch::contact_dynamics(&lanes(&q), &lanes(&v), &lanes(&tau), &flags));
            assert_lanes_equal("contact_dynamics", 4, &batch, |l| {
                flat(&solo_batch::contact_dynamics(&q[l], &v[l], &tau[l], &flags))
            });
        }
        checked.insert("contact_dynamics");
        for (flags, e) in [([true; 4], 0.0), ([true, false, true, true], 0.5)] {
            let batch = flat(&solo_batch::batch::impulse_dynamics(&lanes(&q), &lanes(&v), &flags, [e; 4]));
            assert_lanes_equal("impulse_dynamics", 4, &batch, |l| {
                flat(&solo_batch::impulse_dynamics(&q[l], &v[l], &flags, e))
            });
        }
        checked.insert("impulse_dynamics");
        let references: [[f64; 3]; solo_batch::NFRAMES] = std::array::from_fn(|i| [0.1 * i as f64, -0.05, 0.01]);
        let references_lanes: [[[f64; 4]; 3]; solo_batch::NFRAMES] =
            std::array::from_fn(|i| std::array::from_fn(|c| [references[i][c]; 4]));
        let flags = [true, true, false, true];
        let batch = flat(&solo_batch::batch::contact_dynamics_stabilised(
            &lanes(&q),
            &lanes(&v),
            &lanes(&tau),
            &flags,
            &references_lanes,
            [7.0; 4],
            [3.0; 4],
        ));
        assert_lanes_equal("contact_dynamics_stabilised", 4, &batch, |l| {
            flat(&solo_batch::contact_dynamics_stabilised(&q[l], &v[l], &tau[l], &flags, &references, 7.0, 3.0))
        });
        checked.insert("contact_dynamics_stabilised");
        let (q, v, a, tau) = check_floating_lanes!(body_batch, checked, rng);
        check_identification_lanes!(body_batch, checked, rng, (q, v, a, tau));
    }
    assert_eq!(checked.len(), 35, "{checked:?}");
}

/// The nalgebra wrappers of a floating module: q as an `NQ` vector, the rest over `NV`.
#[test]
fn floating_nalgebra_wrappers_are_the_functions() {
    let mut rng = dyngen_tests::Rng::new(0x4a1);
    let (q, v, a, tau) = floating_lanes::<{ solo_batch::NQ }, { solo_batch::NV }, 1>(&mut rng);
    let (q, v, a, tau) = (q[0], v[0], a[0], tau[0]);
    let (qn, vn) = (nalgebra::SVector::<f64, { solo_batch::NQ }>::from(q), solo_batch::na::Vector::from(v));
    let (an, taun) = (solo_batch::na::Vector::from(a), solo_batch::na::Vector::from(tau));
    let m = solo_batch::na::mass_matrix(&qn);
    assert_eq!(m, solo_batch::na::Matrix::from_fn(|i, j| solo_batch::mass_matrix(&q)[i][j]));
    assert_eq!(solo_batch::na::inverse_dynamics(&qn, &vn, &an).as_slice(), solo_batch::inverse_dynamics(&q, &v, &a));
    assert_eq!(
        solo_batch::na::forward_dynamics(&qn, &vn, &taun).as_slice(),
        solo_batch::forward_dynamics(&q, &v, &tau)
    );
    assert_eq!(solo_batch::na::integrate(&qn, &vn, 0.01).as_slice(), solo_batch::integrate(&q, &v, 0.01));
    let x = solo_batch::na::center_of_mass(&qn);
    assert_eq!(x.as_slice(), solo_batch::center_of_mass(&q));
}

/// solo12 without gravity (`gravity = [0, 0, 0]`).
mod solo_weightless {
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        friction = false,
        gravity = [0.0, 0.0, 0.0],
        derivatives = false,
        identification = false
    );
}

/// Without gravity, solo12 swinging its legs in the air keeps its whole momentum: the centroidal
/// momentum A_G v, linear and angular, and its kinetic energy stay what they were (RK4 at 1 ms
/// for 0.5 s), while the base moves and turns.
#[test]
fn without_gravity_momentum_is_conserved() {
    use solo_weightless as w;
    let mut q = [0.0; w::NQ];
    q[3..7].copy_from_slice(&[0.1, -0.3, 0.2, 0.9]);
    let n = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
    q[3..7].iter_mut().for_each(|x| *x /= n);
    for (k, x) in q[7..].iter_mut().enumerate() {
        *x = 0.4 * (k as f64 + 0.5).cos();
    }
    let mut v: [f64; w::NV] = std::array::from_fn(|k| 1.2 * (3.0 * k as f64 + 0.1).sin());
    let momentum = |q: &[f64; w::NQ], v: &[f64; w::NV]| -> [f64; 6] {
        let a = w::centroidal_momentum_matrix(q);
        std::array::from_fn(|r| (0..w::NV).map(|c| a[r][c] * v[c]).sum())
    };
    let (e0, h0, q0) = (w::kinetic_energy(&q, &v), momentum(&q, &v), q);
    assert_eq!(w::gravity(&q), [0.0; w::NV]);
    for _ in 0..500 {
        (q, v) = w::rk4_step(&q, &v, &[0.0; w::NV], 1e-3);
    }
    let (e, h) = (w::kinetic_energy(&q, &v), momentum(&q, &v));
    assert!((e - e0).abs() < 1e-8 * e0, "kinetic energy {e0} -> {e}");
    let scale = h0.iter().map(|x| x.abs()).fold(1e-3, f64::max);
    for k in 0..6 {
        assert!((h[k] - h0[k]).abs() < 1e-8 * scale, "momentum {k}: {} -> {}", h0[k], h[k]);
    }
    let moved = (0..3).map(|k| (q[k] - q0[k]).powi(2)).sum::<f64>().sqrt();
    assert!(moved > 1e-3, "the base drifts with the momentum ({moved} m)");
}

/// The modules of `solo` and `tree` computed in scalars throughout, for the two-lane check.
mod solo_scalar {
    dyngen_macros::dynamics!(
        "robots/solo12.urdf",
        floating_base = true,
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"],
        mirror_lanes = false
    );
}

mod tree_scalar {
    dyngen_macros::dynamics!(
        "robots/tree14.urdf",
        snap_tolerance = 1e-9,
        floating_base = true,
        friction = false,
        frames = ["l_finger_b", "r_wrist"],
        mirror_lanes = false
    );
}

/// Every entry of a result by its bits, an exact zero as +0 (pairing may move a sign onto it).
fn bits(x: &impl dyngen_tests::targets::Flat) -> Vec<u64> {
    dyngen_tests::targets::flat(x).iter().map(|v| if *v == 0.0 { 0 } else { v.to_bits() }).collect()
}

/// One function of `$m` and of `$s` on the same arguments: the same bits.
macro_rules! each {
    ($m:ident, $s:ident, $file:expr, $f:ident($($x:expr),*)) => {
        assert_eq!(bits(&$m::$f($($x),*)), bits(&$s::$f($($x),*)), "{}: {}", $file, stringify!($f));
    };
}

/// The two-lane functions of module `$m` against the scalar ones of `$s` on the fixture's
/// states of `$file`: the same bits, function by function.
macro_rules! same_bits {
    ($m:ident, $s:ident, $file:expr) => {{
        let data = fixture();
        for state in data["robots"][$file]["states"].as_array().unwrap() {
            let q: [f64; $m::NQ] = array(&state["q"]);
            let (v, a): ([f64; $m::NV], [f64; $m::NV]) = (array(&state["v"]), array(&state["a"]));
            let tau = $m::inverse_dynamics(&q, &v, &a);
            each!($m, $s, $file, inverse_dynamics(&q, &v, &a));
            each!($m, $s, $file, coriolis(&q, &v));
            each!($m, $s, $file, gravity(&q));
            each!($m, $s, $file, mass_matrix(&q));
            each!($m, $s, $file, coriolis_matrix(&q, &v));
            each!($m, $s, $file, forward_dynamics(&q, &v, &tau));
            each!($m, $s, $file, kinetic_energy(&q, &v));
            each!($m, $s, $file, potential_energy(&q));
            each!($m, $s, $file, frame_poses(&q));
            each!($m, $s, $file, frame_jacobians(&q));
            each!($m, $s, $file, frame_drifts(&q, &v));
            each!($m, $s, $file, center_of_mass(&q));
            each!($m, $s, $file, com_jacobian(&q));
            each!($m, $s, $file, centroidal_momentum_matrix(&q));
            each!($m, $s, $file, centroidal_momentum_drift(&q, &v));
            each!($m, $s, $file, inverse_dynamics_derivatives(&q, &v, &a));
            each!($m, $s, $file, forward_dynamics_derivatives(&q, &v, &tau));
            each!($m, $s, $file, mass_matrix_inverse(&q));
            each!($m, $s, $file, regressor(&q, &v, &a));
        }
    }};
}

/// Mirrored limbs computed two at a time (the default) give the scalar module's results bit
/// for bit, on solo12 (left legs with right ones) and the 14-joint tree (its two arms); and the
/// pairs are there: most of the inverse dynamics is paired, and nothing with the option off.
#[test]
fn mirrored_lanes_compute_the_scalar_bits() {
    same_bits!(solo, solo_scalar, "solo12.urdf");
    same_bits!(tree, tree_scalar, "tree14.urdf");
    for file in ["solo12.urdf", "tree14.urdf"] {
        let robot = floating(file);
        let paired = |mirror_lanes: bool| {
            let options = dyngen::Options { mirror_lanes, ..Default::default() };
            let module = dyngen::generate(&robot, &options).unwrap();
            let tau = module.stats.iter().find(|s| s.name == "inverse_dynamics").unwrap();
            (tau.paired, module.tokens.to_string().contains("F64x2"))
        };
        let (on, off) = (paired(true), paired(false));
        assert!(on.0 > 0 && on.1, "{file}: pairs in tau ({on:?})");
        assert_eq!(off, (0, false), "{file}: none with mirror_lanes = false");
    }
}

/// A frame on the base body (ANYmal C's IMU, welded to the base, a quarter turn about z and
/// 0.25 m forward; the file's 1.57079632679 snaps to the quarter turn): on a floating base it
/// moves with the base, its world pose `[R R_f, x + R
/// p_f]`, its Jacobian `R [e_c; 0]` on the base's linear velocities and `R [e_c x p_f; e_c]` on
/// its angular ones, zero on every joint. On a fixed base such a frame is refused: its pose
/// would be constant and its Jacobian zero.
#[test]
fn a_frame_on_the_base_body_moves_with_the_base() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/anymal.urdf");
    let frames = Some(vec!["imu_link".to_string(), "LF_FOOT".to_string()]);
    let options = dyngen::UrdfOptions { floating_base: true, frames: frames.clone(), ..Default::default() };
    let robot = dyngen::load_with(&path, "anymal.urdf", &options).unwrap();
    assert_eq!((robot.frames[0].joint, robot.frames[1].joint.is_some()), (None, true));
    let mut model = dyngen::Model::of(&robot);
    let poses: Vec<Id> = model.world_frame_poses()[0].iter().flatten().copied().collect();
    let jacobian: Vec<Id> = model.world_frame_jacobians()[0].iter().flatten().copied().collect();
    let nv = model.dof;
    let rotation = UnitQuaternion::from_quaternion(Quaternion::new(0.8, 0.2, -0.4, 0.3));
    let r = rotation.to_rotation_matrix();
    let flat: Vec<f64> = (0..9).map(|k| r[(k / 3, k % 3)]).collect();
    let mut q = vec![0.0; nv];
    q[..3].copy_from_slice(&[0.7, -0.2, 0.5]);
    for (k, x) in q.iter_mut().enumerate().skip(6) {
        *x = (k as f64 * 0.7).sin();
    }
    let env = Env { q: &q, rotation: &flat, ..Env::default() };
    let pose = Evaluator::new(&model.graph, &poses).eval(&model.graph, &env);
    let jac = Evaluator::new(&model.graph, &jacobian).eval(&model.graph, &env);
    let p = Vector3::new(0.2488, 0.00835, 0.04628);
    let turned = r * nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
    let origin = Vector3::new(0.7, -0.2, 0.5) + r * p;
    for a in 0..3 {
        for b in 0..3 {
            assert!((pose[4 * a + b] - turned[(a, b)]).abs() < 1e-12, "R R_f[{a}][{b}]: {pose:?} vs {turned}");
        }
        assert!((pose[4 * a + 3] - origin[a]).abs() < 1e-12, "x + R p_f: {pose:?}");
    }
    for c in 0..nv {
        let column: Vec<f64> = (0..6).map(|row| jac[row * nv + c]).collect();
        let want: Vec<f64> = match c {
            0..3 => (r * Vector3::ith(c, 1.0)).iter().copied().chain([0.0; 3]).collect(),
            3..6 => {
                let e = Vector3::ith(c - 3, 1.0);
                (r * e.cross(&p)).iter().chain((r * e).iter()).copied().collect()
            }
            _ => vec![0.0; 6],
        };
        for (x, y) in column.iter().zip(&want) {
            assert!((x - y).abs() < 1e-12, "column {c}: {column:?} vs {want:?}");
        }
    }
    let fixed = dyngen::UrdfOptions { frames, ..Default::default() };
    let e = dyngen::load_with(&path, "anymal.urdf", &fixed).unwrap_err().to_string();
    assert!(e.contains("frame link `imu_link` is fixed to the base: on a fixed base"), "{e}");
}
