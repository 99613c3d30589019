//! Properties every correct model has: D symmetric positive definite, Ddot - 2C
//! skew-symmetric, christoffel consistent with coriolis, forward inverting inverse dynamics,
//! energy conserved without friction, and the same robot in standard and modified DH giving
//! the same dynamics.

use crate::robots::{panda, planar2, puma560, sprung, stanford, testarm, ur5};
use dyngen_tests::{Rng, rel_err, robot};

macro_rules! properties {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            dyngen_tests::check_properties!($m, robot($file), 50);
        }
    };
}

properties!(puma560_properties, puma560, "puma560.toml");
properties!(stanford_properties, stanford, "stanford.toml");
properties!(planar2_properties, planar2, "planar2.toml");
properties!(ur5_properties, ur5, "ur5.urdf");
properties!(panda_properties, panda, "panda.urdf");
properties!(testarm_properties, testarm, "testarm.urdf");
properties!(sprung_properties, sprung, "../tests/robots/sprung.toml");

/// The same robot in Craig's modified DH: row i takes alpha_{i-1}, a_{i-1} from the
/// standard row before it, and each link's inertial data moves by Tx(a_i) Rx(alpha_i).
fn to_modified_dh(file: &str) -> String {
    let r = robot(file);
    let mut out = format!(
        "name = \"{}-mdh\"\ndh = \"modified\"\ngravity = {:?}\nphysical_consistency = \"warn\"\n",
        r.name, r.gravity
    );
    for (i, j) in r.joints.iter().enumerate() {
        let dh = j.dh.unwrap();
        let (a_prev, alpha_prev) = if i == 0 {
            (0.0, 0.0)
        } else {
            (r.joints[i - 1].dh.unwrap().a, r.joints[i - 1].dh.unwrap().alpha.radians)
        };
        let (ca, sa) = (dh.alpha.radians.cos(), dh.alpha.radians.sin());
        let rx = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, -sa, 0.0, sa, ca);
        let c = rx * nalgebra::Vector3::from(j.inertial.com) + nalgebra::Vector3::new(dh.a, 0.0, 0.0);
        let inertia = rx * nalgebra::Matrix3::from_fn(|a, b| j.inertial.inertia[a][b]) * rx.transpose();
        let kind = match j.kind {
            dyngen::robot::JointKind::Revolute => "revolute",
            dyngen::robot::JointKind::Prismatic => "prismatic",
        };
        let act = &j.actuator;
        out += &format!(
            "[[joints]]\nname = \"{}\"\ntype = \"{kind}\"\na = {a_prev:?}\nalpha = {alpha_prev:?}\nd = {:?}\ntheta = {:?}\nmass = {:?}\ncom = [{:?}, {:?}, {:?}]\n\
             inertia = {{ xx = {:?}, yy = {:?}, zz = {:?}, xy = {:?}, xz = {:?}, yz = {:?} }}\n\
             actuator = {{ rotor_inertia = {:?}, gear_ratio = {:?}, viscous = {:?}, coulomb = [{:?}, {:?}] }}\n",
            j.name,
            dh.d,
            dh.theta.radians,
            j.inertial.mass,
            c[0],
            c[1],
            c[2],
            inertia[(0, 0)],
            inertia[(1, 1)],
            inertia[(2, 2)],
            inertia[(0, 1)],
            inertia[(0, 2)],
            inertia[(1, 2)],
            act.rotor_inertia,
            act.gear_ratio,
            act.viscous,
            act.coulomb[0],
            act.coulomb[1],
        );
    }
    out
}

#[test]
fn modified_and_standard_dh_give_the_same_dynamics() {
    for file in ["puma560.toml", "stanford.toml", "planar2.toml"] {
        let std_robot = robot(file);
        let text = to_modified_dh(file);
        let mdh = dyngen::parse(&text, "mdh.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
        let (mut a, mut b) = (dyngen::Model::new(&std_robot), dyngen::Model::new(&mdh));
        let outputs = |m: &mut dyngen::Model| {
            let mut v: Vec<dyngen::sym::Id> = m.mass_matrix().iter().flatten().copied().collect();
            v.extend(&m.gravity());
            v.extend(&m.coriolis());
            v.extend(&m.inverse_dynamics());
            v.push(m.kinetic_energy());
            v.push(m.potential_energy());
            v
        };
        let (roots_a, roots_b) = (outputs(&mut a), outputs(&mut b));
        let (ea, eb) =
            (dyngen::sym::Evaluator::new(&a.graph, &roots_a), dyngen::sym::Evaluator::new(&b.graph, &roots_b));
        let mut rng = Rng::new(5);
        let n = std_robot.dof();
        for _ in 0..50 {
            let q = rng.positions(&std_robot);
            let qd = rng.vec(n, -2.0, 2.0);
            let qdd = rng.vec(n, -2.0, 2.0);
            let env = dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() };
            let (va, vb) = (ea.eval(&a.graph, &env), eb.eval(&b.graph, &env));
            assert!(rel_err(&vb, &va, 1e-3) < 1e-10, "{file}: standard and modified DH differ");
        }
    }
}

/// The emitted inverse dynamics, C qd and (for some robots) G go through a symbolic
/// Newton-Euler pass; the Lagrange-Euler forms (D qdd + C qd + G + b from the Christoffel
/// symbols) must agree.
#[test]
fn newton_euler_and_lagrange_euler_paths_agree() {
    for file in
        ["pendulum.toml", "planar2.toml", "puma560.toml", "stanford.toml", "ur5.urdf", "panda.urdf", "testarm.urdf"]
    {
        let r = robot(file);
        let mut m = dyngen::Model::new(&r);
        let mut roots = m.inverse_dynamics().clone();
        roots.extend(&m.inverse_dynamics_lagrange());
        roots.extend(&m.coriolis_rne());
        roots.extend(&m.coriolis());
        roots.extend(&m.gravity_rne());
        roots.extend(&m.gravity());
        let ev = dyngen::sym::Evaluator::new(&m.graph, &roots);
        let n = r.dof();
        let mut rng = Rng::new(21);
        for _ in 0..30 {
            let q = rng.positions(&r);
            let qd = rng.vec(n, -2.0, 2.0);
            let qdd = rng.vec(n, -3.0, 3.0);
            let v = ev.eval(&m.graph, &dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() });
            assert!(rel_err(&v[..n], &v[n..2 * n], 1e-3) < 1e-11, "{file}: tau");
            assert!(rel_err(&v[2 * n..3 * n], &v[3 * n..4 * n], 1e-3) < 1e-11, "{file}: C qd");
            assert!(rel_err(&v[4 * n..5 * n], &v[5 * n..], 1e-3) < 1e-11, "{file}: G");
        }
    }
}
