//! The stages on one- and two-joint robots: every form of an output against the others and
//! against closed forms, evaluated in the graph.

use super::Model;
use crate::sym::{Env, Evaluator, Id};

const PENDULUM: &str = r#"
name = "pendulum"
dh = "standard"
gravity = [0, -9.81, 0]
[[joints]]
type = "revolute"
a = 0.8
alpha = 0
d = 0
mass = 1.5
com = [0, 0, 0]
inertia = { xx = 0, yy = 0, zz = 0 }
"#;

/// The lecture's planar arm (m1 = 2, m2 = 1.5, l1 = 1, l2 = 0.8), with a motor on joint 2.
const PLANAR: &str = r#"
name = "planar"
dh = "standard"
gravity = [0, -9.81, 0]
[[joints]]
type = "revolute"
a = 1.0
alpha = 0
d = 0
mass = 2.0
com = [-0.5, 0, 0]
shape = { type = "rod", axis = "x", length = 1.0 }
[[joints]]
type = "revolute"
a = 0.8
alpha = 0
d = 0
mass = 1.5
com = [-0.4, 0, 0]
shape = { type = "rod", axis = "x", length = 0.8 }
actuator = { rotor_inertia = 1e-4, gear_ratio = 20, viscous = 1e-3, coulomb = [0.2, -0.1] }
"#;

fn model(src: &str) -> Model {
    Model::new(&crate::parse(src, "robot.toml").unwrap())
}

fn flat(m: Vec<Vec<Id>>) -> Vec<Id> {
    m.into_iter().flatten().collect()
}

/// The values of `roots` at (q, qd).
fn values(m: &Model, roots: &[Id], q: &[f64], qd: &[f64]) -> Vec<f64> {
    Evaluator::new(&m.graph, roots).eval(&m.graph, &Env { q, qd, ..Env::default() })
}

fn close(a: &[f64], b: &[f64], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{what}: {a:?} vs {b:?}");
    }
}

const STATES: [([f64; 2], [f64; 2]); 3] =
    [([0.3, -1.1], [0.7, 2.0]), ([2.5, 0.4], [-1.3, 0.2]), ([-0.9, 3.0], [0.0, -0.8])];

#[test]
fn the_pendulums_stages() {
    let mut m = model(PENDULUM);
    // D is the constant m L^2 in both forms, and K = D qd^2 / 2 in both.
    for d in [m.mass_matrix(), m.mass_matrix_crba()] {
        let v = m.graph.as_const(d[0][0]).expect("a constant");
        assert!((v - 1.5 * 0.64).abs() < 1e-15);
    }
    for (q, qd) in STATES {
        let (q, qd) = ([q[0]], [qd[0]]);
        let roots = [m.gravity()[0], m.gravity_rne()[0], m.kinetic_energy(), m.kinetic_energy_rne(), m.momentum()[0]];
        let v = values(&m, &roots, &q, &qd);
        let g = 1.5 * 9.81 * 0.8 * q[0].cos();
        close(&v, &[g, g, 0.5 * 0.96 * qd[0] * qd[0], 0.5 * 0.96 * qd[0] * qd[0], 0.96 * qd[0]], "G, K, p");
        // One joint: no Coriolis terms in any form.
        let c = [
            flat(m.coriolis_matrix()),
            flat(m.coriolis_matrix_spatial()),
            flat(m.coriolis_matrix_momentum()),
            flat(m.coriolis_matrix_twists()),
            flat(m.coriolis_matrix_composite().expect("no mimic joints")),
        ];
        for form in c {
            close(&values(&m, &form, &q, &qd), &[0.0], "C");
        }
    }
}

#[test]
fn the_planar_arms_forms_agree() {
    let mut m = model(PLANAR);
    let forms: Vec<(&str, Vec<Id>, Vec<Id>)> = vec![
        ("D", flat(m.mass_matrix()), flat(m.mass_matrix_crba())),
        (
            "c",
            m.christoffel().into_iter().flatten().flatten().collect(),
            m.christoffel_spatial().into_iter().flatten().flatten().collect(),
        ),
        ("C", flat(m.coriolis_matrix()), flat(m.coriolis_matrix_spatial())),
        ("C momentum", flat(m.coriolis_matrix()), flat(m.coriolis_matrix_momentum())),
        ("C twists", flat(m.coriolis_matrix()), flat(m.coriolis_matrix_twists())),
        ("C composite", flat(m.coriolis_matrix()), flat(m.coriolis_matrix_composite().expect("no mimic joints"))),
        ("C qd", m.coriolis(), m.coriolis_rne()),
        ("G", m.gravity(), m.gravity_rne()),
        ("K", vec![m.kinetic_energy()], vec![m.kinetic_energy_rne()]),
        ("qdd", m.forward_dynamics(), m.forward_dynamics_crba()),
        (
            "pose",
            m.end_effector_pose().into_iter().flatten().collect(),
            m.end_effector_pose_recursive().into_iter().flatten().collect(),
        ),
        ("J", flat(m.jacobian()), flat(m.jacobian_recursive())),
    ];
    for (q, qd) in STATES {
        for (what, a, b) in &forms {
            let env = Env { q: &q, qd: &qd, qdd: &[0.4, -0.2], tau: &[1.0, -2.0], ..Env::default() };
            let (va, vb) =
                (Evaluator::new(&m.graph, a).eval(&m.graph, &env), Evaluator::new(&m.graph, b).eval(&m.graph, &env));
            close(&va, &vb, what);
        }
        // p = D qd.
        let (d, p) = (flat(m.mass_matrix()), m.momentum());
        let (dv, pv) = (values(&m, &d, &q, &qd), values(&m, &p, &q, &qd));
        close(&pv, &[dv[0] * qd[0] + dv[1] * qd[1], dv[2] * qd[0] + dv[3] * qd[1]], "p = D qd");
    }
}

/// A spatial tree: skewed axes, a prismatic joint, an offset branch (`gamma`, `b`) and a branch
/// off a branch, with inertial frames off every axis.
pub(super) const BRANCHED: &str = r#"
name = "branched"
dh = "modified"
[[joints]]
name = "turn"
type = "revolute"
a = 0
alpha = 0
d = 0.2
mass = 2.0
com = [0.05, 0.02, 0.1]
inertia = { xx = 0.02, yy = 0.03, zz = 0.025, xy = 0.002, yz = -0.001 }
[[joints]]
name = "shoulder"
type = "revolute"
a = 0.1
alpha = "pi/2"
d = 0.05
theta = "15deg"
mass = 1.2
com = [0.2, 0.01, -0.03]
inertia = { xx = 0.01, yy = 0.02, zz = 0.015, xz = 0.001 }
[[joints]]
name = "slide"
type = "prismatic"
a = 0.3
alpha = "-pi/3"
d = 0
theta = "20deg"
mass = 0.7
com = [0.0, 0.05, 0.1]
inertia = { xx = 0.004, yy = 0.005, zz = 0.003, xy = -0.0004 }
[[joints]]
name = "elbow"
parent = "shoulder"
type = "revolute"
gamma = "30deg"
b = 0.02
a = 0.25
alpha = "pi/4"
d = 0.1
mass = 0.5
com = [0.1, -0.02, 0.01]
inertia = { xx = 0.002, yy = 0.003, zz = 0.0025 }
[[joints]]
name = "wrist"
parent = "turn"
type = "revolute"
a = 0.05
alpha = "pi/3"
d = -0.1
mass = 0.4
com = [0.01, 0.03, -0.02]
inertia = { xx = 0.001, yy = 0.0012, zz = 0.0009, yz = 0.0001 }
"#;

#[test]
fn the_coriolis_forms_agree_on_a_spatial_tree() {
    let mut m = model(BRANCHED);
    let reference = flat(m.coriolis_matrix());
    let forms = [
        ("spatial", flat(m.coriolis_matrix_spatial())),
        ("momentum", flat(m.coriolis_matrix_momentum())),
        ("twists", flat(m.coriolis_matrix_twists())),
        ("composite", flat(m.coriolis_matrix_composite().expect("no mimic joints"))),
    ];
    let states = [
        ([0.3, -1.1, 0.2, 2.0, -0.4], [0.7, 2.0, -0.5, 1.1, -1.6]),
        ([2.5, 0.4, -0.1, -1.2, 0.9], [-1.3, 0.2, 0.8, -0.6, 0.3]),
    ];
    for (q, qd) in states {
        let want = values(&m, &reference, &q, &qd);
        // Not a trivial check: the tree's C has nonzero entries off its diagonal.
        assert!(want.iter().filter(|v| v.abs() > 1e-3).count() > 5, "{want:?}");
        for (what, form) in &forms {
            close(&values(&m, form, &q, &qd), &want, what);
        }
    }
}

/// On a floating base the composite C (the base a six-axis body at the root) is the twists
/// form's, on the same spatial tree with its base moving and turning.
#[test]
fn the_floating_coriolis_forms_agree_on_a_spatial_tree() {
    let mut m = Model::floating(&crate::parse(BRANCHED, "robot.toml").unwrap());
    assert_eq!(m.dof, 11);
    let reference = flat(m.coriolis_matrix_twists());
    let composite = flat(m.coriolis_matrix_composite().expect("no mimic joints"));
    for (k, q) in [[0.3, -1.1, 0.2, 2.0, -0.4], [2.5, 0.4, -0.1, -1.2, 0.9]].iter().enumerate() {
        // The joint angles six places on; the base's velocities first.
        let mut at = vec![0.0; 11];
        at[6..].copy_from_slice(q);
        let v: Vec<f64> = (0..11).map(|i| ((3 * i + k) as f64 * 0.7).sin() * 1.5).collect();
        let want = values(&m, &reference, &at, &v);
        assert!(want.iter().filter(|x| x.abs() > 1e-3).count() > 40, "{want:?}");
        close(&values(&m, &composite, &at, &v), &want, "floating composite C");
    }
}

#[test]
fn the_planar_arms_closed_forms() {
    let mut m = model(PLANAR);
    let (pose, jac) = (m.end_effector_pose(), flat(m.jacobian()));
    let pose: Vec<Id> = pose.into_iter().flatten().collect();
    let (friction, d) = (m.friction(), flat(m.mass_matrix()));
    for (q, qd) in STATES {
        let (c1, s1, c12, s12) = (q[0].cos(), q[0].sin(), (q[0] + q[1]).cos(), (q[0] + q[1]).sin());
        let (x, y) = (c1 + 0.8 * c12, s1 + 0.8 * s12);
        close(
            &values(&m, &pose, &q, &qd),
            &[c12, -s12, 0.0, x, s12, c12, 0.0, y, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            "the tip frame",
        );
        // Rows vx, vy, vz, wx, wy, wz; columns the joints.
        close(
            &values(&m, &jac, &q, &qd),
            &[-y, -0.8 * s12, x, 0.8 * c12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0],
            "the Jacobian",
        );
        // The rotor adds N^2 J_m = 0.04 to d22; friction is N^2 B_m qd + |N| c(sign qd).
        let dv = values(&m, &d, &q, &qd);
        assert!((dv[3] - (1.5 * 0.64 / 3.0 + 0.04)).abs() < 1e-12, "{dv:?}");
        let b = values(&m, &friction, &q, &qd);
        let coulomb = if qd[1] > 0.0 {
            20.0 * 0.2
        } else if qd[1] < 0.0 {
            -20.0 * 0.1
        } else {
            0.0
        };
        close(&b, &[0.0, 400.0 * 1e-3 * qd[1] + coulomb], "b");
    }
}

#[test]
fn the_symbolic_model_is_the_numeric_one_at_the_parameters_values() {
    let src = PLANAR
        .replace("gravity = [0, -9.81, 0]", "gravity = [0, -9.81, 0]\n[parameters]\nm2 = 1.5\nl2 = 0.8\nN = 20")
        .replace("a = 0.8", "a = \"l2\"")
        .replace("mass = 1.5", "mass = \"m2\"")
        .replace("com = [-0.4, 0, 0]", "com = [\"-l2/2\", 0, 0]")
        .replace("length = 0.8", "length = \"l2\"")
        .replace("gear_ratio = 20", "gear_ratio = \"N\"");
    let robot = crate::parse(&src, "robot.toml").unwrap();
    let (mut numeric, mut symbolic) = (Model::new(&robot), Model::symbolic(&robot).unwrap());
    let params = [1.5, 0.8, 20.0];
    let outputs = |m: &mut Model| -> Vec<Id> {
        let mut v = flat(m.mass_matrix());
        v.extend(m.inverse_dynamics());
        v.extend(m.gravity());
        v.extend(m.friction());
        v.push(m.potential_energy());
        v
    };
    let (a, b) = (outputs(&mut numeric), outputs(&mut symbolic));
    for (q, qd) in STATES {
        let env = Env { q: &q, qd: &qd, qdd: &[0.4, -0.2], params: &params, ..Env::default() };
        let va = Evaluator::new(&numeric.graph, &a).eval(&numeric.graph, &env);
        let vb = Evaluator::new(&symbolic.graph, &b).eval(&symbolic.graph, &env);
        close(&vb, &va, "symbolic and numeric");
    }
    // The symbols are in the expressions: D22 = m2 l2^2 / 3 + N^2 J_m is not a constant.
    let d22 = symbolic.mass_matrix()[1][1];
    assert!(symbolic.graph.as_const(d22).is_none());
}

/// `Y pi = tau` and `Y_B beta(pi) = tau` on a robot, at a few states; returns the base
/// parameters' names.
fn check_identification(m: &mut Model) -> Vec<String> {
    let n = m.dof;
    let (y, tau, base) = (m.regressor(), m.inverse_dynamics(), m.base_parameters());
    let pi: Vec<f64> = m.description.standard.iter().map(|(_, v)| *v).collect();
    let yb = m.base_regressor();
    let beta: Vec<f64> = base.params.iter().map(|b| b.terms.iter().map(|(k, c)| c * pi[*k]).sum()).collect();
    let (fy, fb) = (flat(y), flat(yb));
    for s in 0..5 {
        let q: Vec<f64> = (0..n).map(|i| (0.7 * i as f64 + 0.3 * s as f64).sin() * 2.0).collect();
        let qd: Vec<f64> = (0..n).map(|i| (1.3 * i as f64 - 0.5 * s as f64).cos()).collect();
        let qdd: Vec<f64> = (0..n).map(|i| (0.4 * i as f64 + s as f64).sin() * 3.0).collect();
        let env = Env { q: &q, qd: &qd, qdd: &qdd, ..Env::default() };
        let t = Evaluator::new(&m.graph, &tau).eval(&m.graph, &env);
        let yv = Evaluator::new(&m.graph, &fy).eval(&m.graph, &env);
        let bv = Evaluator::new(&m.graph, &fb).eval(&m.graph, &env);
        let scale = t.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        for i in 0..n {
            let full: f64 = (0..pi.len()).map(|k| yv[i * pi.len() + k] * pi[k]).sum();
            let reduced: f64 = (0..beta.len()).map(|k| bv[i * beta.len() + k] * beta[k]).sum();
            assert!((full - t[i]).abs() <= 1e-12 * scale, "Y pi: joint {i}: {full} vs {}", t[i]);
            assert!((reduced - t[i]).abs() <= 1e-12 * scale, "Y_B beta: joint {i}: {reduced} vs {}", t[i]);
        }
    }
    base.params.iter().map(|b| b.name.clone()).collect()
}

#[test]
fn the_planar_arms_regressor_and_base_parameters() {
    let mut m = model(PLANAR);
    let names = check_identification(&mut m);
    // The planar arm's six inertial base parameters (Khalil and Dombre): each link's Izz about
    // its joint, and its first moments mx, my, with the masses grouped by the parallel-axis
    // rule. The link frames sit at the links' far ends, so about joint 2 body 2 has
    // Izz2 + 2 a2 mx2 + a2^2 m2 = (Izz2 - a2^2 m2) + 2 a2 (mx2 + a2 m2), and body 1 carries m2
    // at the elbow: Izz1 + 2 a1 mx1 + a1^2 (m1 + m2). With a1 = 1 its coefficients are 1.
    // Joint 1's rotor turns about the same axis as body 1, so Ia1 joins Izz1; Ia2 stays
    // (it is not rotated by joint 1, while body 2 is); friction is four per joint less Ia.
    let expected = [
        "Izz1 - m1 - m2 + Ia1",
        "mx1 + m1 + m2",
        "my1",
        "Izz2 - a2^2*m2",
        "mx2 + a2*m2",
        "my2",
        "fv1",
        "fcp1",
        "fcn1",
        "Ia2",
        "fv2",
        "fcp2",
        "fcn2",
    ];
    assert_eq!(names, expected);
}

/// The spatial tree with motors on the prismatic joint and on a revolute one.
fn branched_with_rotors() -> String {
    let rotor = "actuator = { rotor_inertia = 2e-4, gear_ratio = 15, viscous = 1e-3, coulomb = [0.2, -0.1] }\n";
    let src = BRANCHED
        .replace("name = \"slide\"\n", &format!("name = \"slide\"\n{rotor}"))
        .replace("name = \"elbow\"\n", &format!("name = \"elbow\"\n{rotor}"));
    assert_eq!(src.matches("rotor_inertia").count(), 2);
    src
}

/// On a floating base the articulated-body algorithm gives the forward dynamics that the LTDL
/// of M gives, and the inverse dynamics takes it back to the torques: on the spatial tree
/// (unaligned axes, a prismatic joint, branches off branches) with rotors on a revolute and on
/// the prismatic joint (the articulated inertia's axis entries are then not zero), the base
/// moving and turning, and gravity in the base frame off its axes.
#[test]
fn the_floating_forward_dynamics_forms_agree_on_a_spatial_tree() {
    // A base body of its own: without it, turning the base about its z axis is turning the
    // first joint, and M is singular.
    let body = "[base]\nmass = 3.0\ncom = [0.02, -0.01, 0.05]\ninertia = { xx = 0.04, yy = 0.05, zz = 0.06, xy = 0.002, xz = -0.001, yz = 0.003 }\n\n[[joints]]";
    let src = branched_with_rotors().replacen("[[joints]]", body, 1);
    let robot = crate::parse(&src, "robot.toml").unwrap();
    assert_eq!(robot.base_inertial.inertia[1][2], 0.003);
    let mut m = Model::floating(&robot);
    let ltdl = m.forward_dynamics_crba();
    let aba = m.forward_dynamics_aba().expect("no mimic joints");
    let tau_of = m.inverse_dynamics();
    let gravity = [0.8, -1.5, -9.6];
    for k in 0..3 {
        let wave = |i: usize, scale: f64| ((5 * i + 3 * k) as f64 * 0.37 + k as f64).sin() * scale;
        let q: Vec<f64> = (0..11).map(|i| if i < 6 { 0.0 } else { wave(i, 2.0) }).collect();
        let qd: Vec<f64> = (0..11).map(|i| wave(i + 20, 1.5)).collect();
        let tau: Vec<f64> = (0..11).map(|i| wave(i + 40, 3.0)).collect();
        let env = Env { q: &q, qd: &qd, tau: &tau, gravity: &gravity, ..Env::default() };
        let want = Evaluator::new(&m.graph, &ltdl).eval(&m.graph, &env);
        let got = Evaluator::new(&m.graph, &aba).eval(&m.graph, &env);
        assert!(want.iter().filter(|x| x.abs() > 1e-2).count() > 8, "{want:?}");
        close(&got, &want, "articulated-body qdd");
        let env = Env { q: &q, qd: &qd, qdd: &got, gravity: &gravity, ..Env::default() };
        close(&Evaluator::new(&m.graph, &tau_of).eval(&m.graph, &env), &tau, "tau(qdd)");
    }
}

/// On a fixed base too: the articulated-body algorithm against the LDL^T of the recursive D,
/// on the spatial tree with the rotors, and the inverse dynamics takes it back to the torques.
#[test]
fn the_fixed_forward_dynamics_forms_agree_on_a_spatial_tree() {
    let src = branched_with_rotors();
    let mut m = model(&src);
    let crba = m.forward_dynamics_crba();
    let aba = m.forward_dynamics_aba().expect("no mimic joints, a fixed base");
    let tau_of = m.inverse_dynamics();
    for k in 0..3 {
        let wave = |i: usize, scale: f64| ((5 * i + 3 * k) as f64 * 0.37 + k as f64).sin() * scale;
        let q: Vec<f64> = (0..5).map(|i| wave(i, 2.0)).collect();
        let qd: Vec<f64> = (0..5).map(|i| wave(i + 20, 1.5)).collect();
        let tau: Vec<f64> = (0..5).map(|i| wave(i + 40, 3.0)).collect();
        let env = Env { q: &q, qd: &qd, tau: &tau, ..Env::default() };
        let want = Evaluator::new(&m.graph, &crba).eval(&m.graph, &env);
        let got = Evaluator::new(&m.graph, &aba).eval(&m.graph, &env);
        assert!(want.iter().filter(|x| x.abs() > 1e-2).count() >= 4, "{want:?}");
        close(&got, &want, "articulated-body qdd");
        let env = Env { q: &q, qd: &qd, qdd: &got, ..Env::default() };
        close(&Evaluator::new(&m.graph, &tau_of).eval(&m.graph, &env), &tau, "tau(qdd)");
    }
}

/// The derivatives by Carpentier and Mansard's identities (`lagrange/analytic.rs`) are the
/// differentiated pass's, to rounding: on the spatial tree with rotors and friction (unaligned
/// axes, a prismatic joint, branches off branches), fixed and on a free flyer with gravity off
/// its axes; on a hand whose mimic joints follow with multipliers other than 1; and on a TOML
/// arm with springs. So are the forms with the frames' wrenches (the wrenches' torques
/// differentiated in the graph) and at rest without gravity (an impact's).
#[test]
fn the_derivatives_by_identities_are_the_differentiated_pass() {
    let body = "[base]\nmass = 3.0\ncom = [0.02, -0.01, 0.05]\ninertia = { xx = 0.04, yy = 0.05, zz = 0.06, xy = 0.002, xz = -0.001, yz = 0.003 }\n\n[[joints]]";
    let tree = crate::parse(&branched_with_rotors().replacen("[[joints]]", body, 1), "robot.toml").unwrap();
    let file = |name: &str| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots").join(name);
        crate::load(&path, name).unwrap()
    };
    // A surface contact's frame has six rows: the angular acceleration's derivatives too.
    let options = crate::UrdfOptions { surface_contacts: vec!["FL_FOOT".into()], ..Default::default() };
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots/solo12.urdf");
    let surface = crate::load_with(&path, "solo12.urdf", &options).unwrap();
    let models = [
        ("tree", Model::new(&tree)),
        ("floating tree", Model::floating(&tree)),
        ("coupled hand", Model::new(&file("coupled_hand.urdf"))),
        ("sprung arm", Model::new(&file("sprung.toml"))),
        ("floating solo12", Model::floating(&file("solo12.urdf"))),
        ("solo12 on a surface foot", Model::floating(&surface)),
    ];
    let gravity = [0.8, -1.5, -9.6];
    for (what, mut m) in models {
        // tau's, then with the frames' wrenches, then at rest without gravity (the impact's).
        let (dq, dqd) = m.inverse_dynamics_derivatives();
        let (eq, eqd) = m.inverse_dynamics_external_derivatives();
        let (fq, fqd) = m.frame_acceleration_derivatives();
        let frames = [flat(fq), flat(fqd), flat(m.frame_velocity_derivatives())].concat();
        let want = [flat(dq), flat(dqd), flat(eq), flat(eqd), flat(m.impulse_torque_derivatives())].concat();
        let (dq, dqd) = m.inverse_dynamics_derivatives_analytic();
        let (eq, eqd) = m.inverse_dynamics_external_derivatives_analytic();
        let got = [flat(dq), flat(dqd), flat(eq), flat(eqd), flat(m.impulse_torque_derivatives_analytic())].concat();
        let (fq, fqd) = m.frame_acceleration_derivatives_analytic();
        let frames_got = [flat(fq), flat(fqd), flat(m.frame_velocity_derivatives_analytic())].concat();
        assert!(!frames.is_empty() || what == "sprung arm", "{what} names frames");
        let n = m.dof;
        let floating = m.is_floating();
        for k in 0..3 {
            let wave = |i: usize, scale: f64| ((5 * i + 3 * k) as f64 * 0.37 + k as f64).sin() * scale;
            let q: Vec<f64> = (0..n).map(|i| if floating && i < 6 { 0.0 } else { wave(i, 2.0) }).collect();
            let qd: Vec<f64> = (0..n).map(|i| wave(i + 20, 1.5)).collect();
            let qdd: Vec<f64> = (0..n).map(|i| wave(i + 40, 3.0)).collect();
            let wrenches: Vec<f64> = (0..6 * m.description.frame_names.len()).map(|i| wave(i + 60, 4.0)).collect();
            // A turn about (2, -1, 2)/3 by 0.7 rad: the base's orientation on a floating base.
            let (c, s, u) = (0.7f64.cos(), 0.7f64.sin(), [2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0]);
            let rotation: Vec<f64> = (0..9)
                .map(|e| {
                    let (r, k) = (e / 3, e % 3);
                    let skew = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]][r][k];
                    c * f64::from(u8::from(r == k)) + s * skew + (1.0 - c) * u[r] * u[k]
                })
                .collect();
            let env = Env {
                q: &q,
                qd: &qd,
                qdd: &qdd,
                gravity: &gravity,
                wrenches: &wrenches,
                rotation: &rotation,
                ..Env::default()
            };
            let want = Evaluator::new(&m.graph, &want).eval(&m.graph, &env);
            let got = Evaluator::new(&m.graph, &got).eval(&m.graph, &env);
            // The frames' accelerations and twists moved by the axes' turns.
            let (frames_want, frames_got) = (
                Evaluator::new(&m.graph, &frames).eval(&m.graph, &env),
                Evaluator::new(&m.graph, &frames_got).eval(&m.graph, &env),
            );
            let frame_scale = frames_want.iter().fold(0.0f64, |s, x| s.max(x.abs()));
            for (e, (x, y)) in frames_got.iter().zip(&frames_want).enumerate() {
                assert!((x - y).abs() <= 1e-11 * frame_scale, "{what} frame entry {e}: {x} vs {y}");
            }
            let scale = want.iter().fold(0.0f64, |s, x| s.max(x.abs()));
            assert!(want.iter().filter(|x| x.abs() > 1e-3 * scale).count() >= n, "{what}: {want:?}");
            for (e, (x, y)) in got.iter().zip(&want).enumerate() {
                let (i, j) = ((e % (n * n)) / n, e % n);
                let part = ["dq", "dqd", "external dq", "external dqd", "impulse dq"][e / (n * n)];
                assert!((x - y).abs() <= 1e-11 * scale, "{what} {part}[{i}][{j}]: {x} vs {y}");
            }
        }
    }
}
