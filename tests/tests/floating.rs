//! The floating base (#20), first part: the model in the base frame against Pinocchio 4.1's
//! free flyer (`tests/fixtures/pinocchio_floating.json`, made by `make_pinocchio_floating.py`)
//! on a 14-joint tree, on the quadruped solo12 and on a single rigid body, at random states with
//! random unit quaternions: tau (rnea), the nonlinear effects, gravity, M (off the pass and by
//! the composite-rigid-body recursion), K and P to 1e-10 relative, and the forward dynamics
//! (aba) to 1e-9, the solve amplifying rounding by cond(M). The orientation enters through
//! gravity in the base frame alone, which the test computes from the quaternion.

use dyngen::sym::{Env, Evaluator, Id};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

fn fixture() -> serde_json::Value {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/pinocchio_floating.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    match v {
        serde_json::Value::Array(items) => items.iter().flat_map(numbers).collect(),
        x => vec![x.as_f64().unwrap()],
    }
}

fn floating(file: &str) -> dyngen::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots").join(file);
    let options = dyngen::UrdfOptions { floating_base: true, ..Default::default() };
    dyngen::load_with(&path, file, &options).unwrap_or_else(|e| panic!("{e}"))
}

fn check(file: &str) {
    let data = fixture();
    let fixture = &data["robots"][file];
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
    let mut roots = model.floating_rnea(&qd, &qdd, true);
    roots.extend(model.floating_rnea(&qd, &zeros, true));
    roots.extend(model.floating_rnea(&zeros, &zeros, true));
    roots.extend(model.floating_mass_matrix().into_iter().flatten());
    let crba = model.floating_mass_matrix_crba();
    let symmetric = (0..nv).all(|i| (0..nv).all(|j| crba[i][j] == crba[j][i]));
    assert!(symmetric, "the CRBA's M is exactly symmetric");
    roots.extend(crba.into_iter().flatten());
    roots.extend(model.floating_forward_dynamics());
    roots.push(model.floating_kinetic_energy());
    roots.push(model.floating_potential_energy());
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
