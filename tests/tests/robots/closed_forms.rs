//! The literature's closed forms: the 1-DOF pendulum and the 2-link planar arm with slender
//! links, compared with the generated functions at many states, and the structure the
//! dependency rule predicts.

use crate::robots::{pendulum, planar2};
use dyngen_tests::{Rng, robot};

const G: f64 = 9.81;

fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{what}: {a} vs closed form {b}");
}

#[test]
fn pendulum_is_m_l2_thetadd_plus_m_g_l_cos_theta() {
    let (m, l) = (1.5, 0.8);
    let mut rng = Rng::new(1);
    for _ in 0..200 {
        let q = [rng.uniform(-4.0, 4.0)];
        let qd = [rng.uniform(-3.0, 3.0)];
        let qdd = [rng.uniform(-3.0, 3.0)];
        let tau = m * l * l * qdd[0] + m * G * l * q[0].cos();
        close(pendulum::inverse_dynamics(&q, &qd, &qdd)[0], tau, "tau");
        close(pendulum::mass_matrix(&q)[0][0], m * l * l, "D11");
        close(pendulum::gravity(&q)[0], m * G * l * q[0].cos(), "G");
        close(pendulum::coriolis(&q, &qd)[0], 0.0, "C qd");
        close(pendulum::potential_energy(&q), m * G * l * q[0].sin(), "P");
        close(pendulum::kinetic_energy(&q, &qd), 0.5 * m * l * l * qd[0] * qd[0], "K");
        close(pendulum::forward_dynamics(&q, &qd, &[tau])[0], qdd[0], "qdd");
    }
}

#[test]
fn pendulum_mass_is_a_constant_node() {
    let mut model = dyngen::Model::new(&robot("pendulum.toml"));
    let d11 = model.mass_matrix()[0][0];
    let d = model.graph.as_const(d11).expect("D11 folds to a constant");
    close(d, 1.5 * 0.8 * 0.8, "D11");
}

#[test]
fn planar2_closed_forms() {
    let (m1, m2, l1, l2) = (2.0, 1.5, 1.0, 0.8);
    let (lc1, lc2) = (l1 / 2.0, l2 / 2.0);
    let mut rng = Rng::new(2);
    for _ in 0..200 {
        let q = [rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0)];
        let qd = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let qdd = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let (c1, s1, c2, s2) = (q[0].cos(), q[0].sin(), q[1].cos(), q[1].sin());
        let (c12, s12) = ((q[0] + q[1]).cos(), (q[0] + q[1]).sin());

        let d11 = m1 * l1 * l1 / 3.0 + m2 * l1 * l1 + m2 * l2 * l2 / 3.0 + m2 * l1 * l2 * c2;
        let d12 = m2 * l2 * l2 / 3.0 + m2 * l1 * l2 * c2 / 2.0;
        let d22 = m2 * l2 * l2 / 3.0;
        let d = planar2::mass_matrix(&q);
        close(d[0][0], d11, "D11");
        close(d[0][1], d12, "D12");
        close(d[1][0], d12, "D21");
        close(d[1][1], d22, "D22");

        // h = m2 l1 lc2 s2: c_112 = c_121 = c_122 = -h, c_211 = h, the rest 0.
        let h = m2 * l1 * lc2 * s2;
        let c = planar2::christoffel(&q);
        let expect = [[[0.0, -h], [-h, -h]], [[h, 0.0], [0.0, 0.0]]];
        for k in 0..2 {
            for i in 0..2 {
                for j in 0..2 {
                    close(c[k][i][j], expect[k][i][j], &format!("c_{}{}{}", k + 1, i + 1, j + 1));
                }
            }
        }
        let cq = planar2::coriolis(&q, &qd);
        close(cq[0], -2.0 * h * qd[0] * qd[1] - h * qd[1] * qd[1], "(C qd)_1");
        close(cq[1], h * qd[0] * qd[0], "(C qd)_2");
        let cm = planar2::coriolis_matrix(&q, &qd);
        close(cm[0][0], -h * qd[1], "C11");
        close(cm[0][1], -h * (qd[0] + qd[1]), "C12");
        close(cm[1][0], h * qd[0], "C21");
        close(cm[1][1], 0.0, "C22");

        let g1 = (m1 * lc1 + m2 * l1) * G * c1 + m2 * lc2 * G * c12;
        let g2 = m2 * lc2 * G * c12;
        let g = planar2::gravity(&q);
        close(g[0], g1, "G1");
        close(g[1], g2, "G2");

        let tau = planar2::inverse_dynamics(&q, &qd, &qdd);
        close(tau[0], d11 * qdd[0] + d12 * qdd[1] + cq[0] + g1, "tau1");
        close(tau[1], d12 * qdd[0] + d22 * qdd[1] + cq[1] + g2, "tau2");

        let p = m1 * G * lc1 * s1 + m2 * G * (l1 * s1 + lc2 * s12);
        close(planar2::potential_energy(&q), p, "P");
        let k = 0.5 * (d11 * qd[0] * qd[0] + 2.0 * d12 * qd[0] * qd[1] + d22 * qd[1] * qd[1]);
        close(planar2::kinetic_energy(&q, &qd), k, "K");
    }
}

#[test]
fn planar2_structure_follows_the_dependency_rule() {
    let mut model = dyngen::Model::new(&robot("planar2.toml"));
    let (d, c) = (model.mass_matrix(), model.christoffel());
    let g = &model.graph;
    // d_ij depends only on q_{min(i,j)+1}..q_N: d11 and d12 on q2 alone, d22 on nothing.
    assert_eq!(g.deps(d[0][0]), 0b10);
    assert_eq!(g.deps(d[0][1]), 0b10);
    assert_eq!(g.deps(d[1][1]), 0);
    // sin^2 + cos^2 = 1 has been applied: D22 is the exact constant m2 l2^2 / 3.
    let d22 = g.as_const(d[1][1]).expect("D22 is a constant");
    close(d22, 1.5 * 0.8 * 0.8 / 3.0, "D22");
    // The Christoffel symbols that the rule makes zero are exact zeros.
    assert_eq!(c[0][0][0], g.zero());
    assert_eq!(c[1][1][1], g.zero());
}

/// The dependency rule, read off D's symbolic entries: on a chain `d_ij` depends only on
/// `q_{min(i,j)+1} .. q_N`; on a tree only on the joints [`dyngen::robot::Topology::moves`]
/// allows, and entries of joints on different branches are constant zeros.
#[test]
fn the_dependency_rule_holds_symbolically_for_every_robot() {
    let trees = [dyngen_tests::test_robot("tree14.urdf"), dyngen_tests::test_robot("allegro_right_hand.urdf")];
    let robots = ["puma560.toml", "stanford.toml", "planar2.toml"].map(robot).into_iter().chain(trees);
    for r in robots {
        let t = r.topology();
        let mut model = dyngen::Model::new(&r);
        let d = model.mass_matrix();
        for (i, row) in d.iter().enumerate() {
            for (j, &entry) in row.iter().enumerate() {
                let allowed: u128 = (0..model.dof).filter(|&c| t.moves(i, j, c)).map(|k| 1u128 << k).sum();
                if t.is_chain() {
                    assert_eq!(allowed, (i.min(j) + 1..model.dof).map(|k| 1u128 << k).sum::<u128>());
                }
                let deps = model.graph.deps(entry);
                assert_eq!(deps & !allowed, 0, "{}: d_{}{} depends on {deps:b}", r.name, i + 1, j + 1);
                if !t.related(i, j) {
                    assert_eq!(
                        model.graph.as_const(entry),
                        Some(0.0),
                        "{}: d_{}{} is an exact zero",
                        r.name,
                        i + 1,
                        j + 1
                    );
                }
            }
        }
    }
}

/// The planar arm's equations in symbols: the terms of each entry, as `dyngen equations
/// --symbolic` prints them, against the lecture's formulas written out by hand (parameters in
/// the file's order m1, m2, l1, l2, g; lc = l/2 for the slender links).
#[test]
fn planar2_in_symbols_is_the_lecture() {
    let r = robot("planar2.toml");
    let mut model = dyngen::Model::symbolic(&r).expect("a DH file");
    let text = dyngen::emit::text::render(&mut model, &[], dyngen::emit::text::Format::Text, 6).unwrap();
    let terms = |name: &str| -> Vec<String> {
        let line =
            text.lines().find(|l| l.starts_with(&format!("{name} = "))).unwrap_or_else(|| panic!("{name}:\n{text}"));
        // Split the sum into signed terms.
        let rhs = line.split_once(" = ").unwrap().1.replace(" - ", " + -");
        let mut t: Vec<String> = rhs.split(" + ").map(String::from).collect();
        t.sort();
        t
    };
    let expect = |t: &[&str]| -> Vec<String> {
        let mut t: Vec<String> = t.iter().map(|s| s.to_string()).collect();
        t.sort();
        t
    };
    // D11 = m1 l1^2/3 + m2 l1^2 + m2 l2^2/3 + m2 l1 l2 c2
    assert_eq!(terms("d11"), expect(&["m1*l1^2/3", "m2*l1^2", "m2*l2^2/3", "m2*l1*l2*c2"]), "\n{text}");
    // D12 = m2 l2^2/3 + m2 l1 l2 c2/2, D22 = m2 l2^2/3
    assert_eq!(terms("d12"), expect(&["m2*l2^2/3", "m2*l1*l2*c2/2"]));
    assert_eq!(terms("d22"), expect(&["m2*l2^2/3"]));
    // c_112 = c_122 = -m2 l1 lc2 s2, c_211 = m2 l1 lc2 s2.
    assert_eq!(terms("c_112"), expect(&["-m2*l1*l2*s2/2"]));
    assert_eq!(terms("c_122"), expect(&["-m2*l1*l2*s2/2"]));
    assert_eq!(terms("c_211"), expect(&["m2*l1*l2*s2/2"]));
    // G1 = (m1/2 + m2) g l1 c1 + m2 g l2 c12/2, G2 = m2 g l2 c12/2
    assert_eq!(terms("G1"), expect(&["m1*l1*g*c1/2", "m2*l1*g*c1", "m2*l2*g*c12/2"]));
    assert_eq!(terms("G2"), expect(&["m2*l2*g*c12/2"]));
    // h_i = sum_jk c_ijk qd_j qd_k, and tau through it.
    assert_eq!(terms("h1"), expect(&["2*c_112*qd1*qd2", "c_122*qd2^2"]));
    assert_eq!(terms("h2"), expect(&["c_211*qd1^2"]));
    assert_eq!(terms("tau1"), expect(&["d11*qdd1", "d12*qdd2", "h1", "G1"]));
    // P = m1 g lc1 s1 + m2 g (l1 s1 + lc2 s12), K on D.
    assert_eq!(terms("P"), expect(&["m1*l1*g*s1/2", "m2*l1*g*s1", "m2*l2*g*s12/2"]));
    assert_eq!(terms("K"), expect(&["d11*qd1^2/2", "d12*qd1*qd2", "d22*qd2^2/2"]));
}

/// The pendulum in symbols: D11 = m L^2, G1 = m g L cos(theta).
#[test]
fn pendulum_in_symbols() {
    let mut model = dyngen::Model::symbolic(&robot("pendulum.toml")).unwrap();
    let text = dyngen::emit::text::render(&mut model, &[], dyngen::emit::text::Format::Text, 6).unwrap();
    assert!(text.contains("\nd11 = m*L^2\n"), "{text}");
    assert!(text.contains("\nG1 = m*L*g*c1\n"), "{text}");
}
