//! The emitted dynamics on grouped inertias: Khalil and Kleinfinger's grouping, in closed form.
//!
//! Part of a body's mass distribution does not see its joint move. For a revolute joint (about
//! the z axis of `F_k`) that is the part of the pseudo-inertia `J = [[Sigma, h], [h^T, m]]`
//! made of `Sigma_zz`, `h_z` and `m`: the joint's rotation `R` leaves it unchanged
//! (`R J_0 R^T = J_0`) and its rate's generator `E` annihilates it (`E J_0 = 0`), so the part
//! adds the same kinetic and potential energy whether it rides on the body or is welded to the
//! parent: it moves to the parent as `C J_0 C^T`, with `C` the constant transform from the
//! parent's frame to `F_k`. For a prismatic joint (along z) it is `Sigma`, the second moments,
//! which a translation neither changes nor gives a rate. Taken from the leaves in, parts moved
//! into a body move on with that body's own; a root joint's part moves into a floating base's
//! body, or on a fixed base into the ground, where it does nothing.
//!
//! The moved inertias are another set with the same Lagrangian, up to a constant on a fixed base
//! (what the ground took): every product with the zeros drops out of the emitted code. It takes
//! out as many parameters per body as Khalil and Bennis's grouping rules do (three of a revolute
//! body's, which they write as `Iyy`, `mz` and `m` in DH frames; six of a prismatic body's, its
//! rotational inertia), which is what Khalil and Kleinfinger's customised Newton-Euler
//! algorithm runs on. Exact: each move is a congruence by a constant, rounded once, with no
//! numeric identification.
//!
//! So M, C v and the Christoffel C, g, h, q̈, the kinetic energy and the derivatives are the
//! same on either set. On a floating base nothing went to the ground, so the whole robot's
//! mass and first moment, hence the centre of mass, the potential energy and the centroidal
//! momentum, are the same too, and its first moments are grouped with the rest. On a fixed base
//! the potential energy keeps the standard first moments (it would lose a constant). The
//! lecture printing (`link_pseudo`, `bodies`) keeps the standard inertias, and the
//! identification functions their symbols.

use super::kinematics::SSym;
use super::{Model, inertia};
use crate::robot::{JointKind, Robot};

/// Pseudo-inertias `[[Sigma, h], [h^T, m]]`, 4 x 4.
type Pseudo = [[f64; 4]; 4];

/// The part of `j` that a joint of `kind` along or about z does not move: `Sigma_zz`, `h_z`
/// and `m` for a revolute joint, `Sigma` for a prismatic one.
fn unmoved(kind: JointKind, j: &Pseudo) -> Pseudo {
    let mut part = [[0.0; 4]; 4];
    match kind {
        JointKind::Revolute => {
            part[2][2] = j[2][2];
            part[2][3] = j[2][3];
            part[3][2] = j[3][2];
            part[3][3] = j[3][3];
        }
        JointKind::Prismatic => {
            for a in 0..3 {
                part[a][..3].copy_from_slice(&j[a][..3]);
            }
        }
    }
    part
}

/// Each body's pseudo-inertia in its frame `F_k`, and a floating base's body's in the base
/// frame, with every joint's unmoved part carried in to its parent (see the [module](self)).
pub fn grouped(robot: &Robot) -> (Vec<Pseudo>, Pseudo) {
    let joints = &robot.joints;
    let mut pseudo: Vec<Pseudo> = (0..joints.len()).map(|k| super::input::body_pseudo(robot, k)).collect();
    let b = &robot.base_inertial;
    let mut base = inertia::pseudo_inertia(b.mass, &b.com, &b.inertia);
    // Children come after their parents.
    for k in (0..joints.len()).rev() {
        let part = unmoved(joints[k].kind, &pseudo[k]);
        for (row, moved) in pseudo[k].iter_mut().zip(part) {
            for (x, m) in row.iter_mut().zip(moved) {
                *x -= m;
            }
        }
        let carried = inertia::transform_pseudo_inertia(&super::input::step(robot, k), &part);
        let to = match joints[k].parent {
            Some(p) => &mut pseudo[p],
            None => &mut base,
        };
        for (row, moved) in to.iter_mut().zip(carried) {
            for (x, m) in row.iter_mut().zip(moved) {
                *x += m;
            }
        }
    }
    (pseudo, base)
}

impl Model {
    /// Replaces the dynamics' inertias of a numeric model of `robot` (each body's
    /// pseudo-inertia, and on a floating base its body's and the first moments) by the grouped
    /// ones ([`grouped`]). Call it before anything is built.
    pub(crate) fn group_inertias(&mut self, robot: &Robot) {
        let (pseudo, base) = grouped(robot);
        let g = &mut self.graph;
        self.input.pseudo = pseudo.iter().map(|p| SSym::constant(g, p)).collect();
        if let super::root::Root::FreeFlyer { body } = &mut self.input.root {
            *body = SSym::constant(g, &base);
            self.input.moment = self.input.pseudo.iter().map(|p| std::array::from_fn(|r| p.0[r][3])).collect();
        }
        self.built = Default::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::outputs::{Body, Which};
    use crate::sym::{Env, Evaluator};

    fn load(file: &str, floating: bool) -> Robot {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(file);
        let options = crate::UrdfOptions { floating_base: floating, ..Default::default() };
        crate::load_with(&path, file, &options).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The model on the standard inertias.
    fn standard(robot: &Robot) -> Model {
        if robot.floating_base { Model::floating(robot) } else { Model::new(robot) }
    }

    /// Every form of every output emitted from the robot's own numbers, on the grouped inertias
    /// (`Model::of`) and on the standard ones, on random states: equal to rounding (a misplaced
    /// part is an error of order one: carried by the wrong transform, the UR5's M(0,0) is 2.48
    /// instead of 1.06). On a fixed
    /// base the potential energy may differ by a constant (what the ground took), so its
    /// differences between states are compared.
    fn same_on_either(file: &str, floating: bool) {
        let robot = load(file, floating);
        let (mut grouped, mut standard) = (Model::of(&robot), standard(&robot));
        let options = crate::Options::default();
        let mut rng = super::super::base::States(0x6772_6F75_7065_6400);
        let nv = grouped.dof;
        let draw = |n: usize, scale: f64, rng: &mut super::super::base::States| -> Vec<f64> {
            (0..n).map(|_| scale * rng.next()).collect()
        };
        let states: Vec<[Vec<f64>; 7]> = (0..3)
            .map(|_| {
                // A unit quaternion's rotation, row-major.
                let mut u = draw(4, 1.0, &mut rng);
                let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
                u.iter_mut().for_each(|x| *x /= norm);
                let (x, y, z, w) = (u[0], u[1], u[2], u[3]);
                let rotation = vec![
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y - w * z),
                    2.0 * (x * z + w * y),
                    2.0 * (x * y + w * z),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z - w * x),
                    2.0 * (x * z - w * y),
                    2.0 * (y * z + w * x),
                    1.0 - 2.0 * (x * x + y * y),
                ];
                let frames = 6 * robot.frames.len().max(1);
                [
                    draw(nv + 1, std::f64::consts::PI, &mut rng),
                    draw(nv, 2.0, &mut rng),
                    draw(nv, 4.0, &mut rng),
                    draw(nv, 20.0, &mut rng),
                    draw(frames, 5.0, &mut rng),
                    draw(3, 9.81, &mut rng),
                    rotation,
                ]
            })
            .collect();
        let mut checked = 0;
        for output in crate::emit::present(&grouped, &options) {
            let (Body::Graph(forms), Which::Baked) = (output.body, output.model) else { continue };
            let (ours, theirs) = (forms(&mut grouped), forms(&mut standard));
            for (a, b) in ours.iter().zip(&theirs) {
                let values = |m: &Model, roots: &[crate::sym::Id]| -> Vec<Vec<f64>> {
                    let eval = Evaluator::new(&m.graph, roots);
                    states
                        .iter()
                        .map(|[q, qd, qdd, tau, wrenches, gravity, rotation]| {
                            let env = Env { q, qd, qdd, tau, wrenches, gravity, rotation, params: &[] };
                            eval.eval(&m.graph, &env)
                        })
                        .collect()
                };
                let (mut x, mut y) = (values(&grouped, &a.roots), values(&standard, &b.roots));
                if output.name == "potential_energy" && !floating {
                    for v in [&mut x, &mut y] {
                        let first = v[0][0];
                        v.iter_mut().for_each(|s| s[0] -= first);
                    }
                }
                for (s, (x, y)) in x.iter().zip(&y).enumerate() {
                    let scale = y.iter().fold(1e-3f64, |m, v| m.max(v.abs()));
                    for (k, (p, r)) in x.iter().zip(y).enumerate() {
                        // Rounding: the 12-joint chain's derivatives differ by up to 7e-12, as
                        // much as two forms of one output on either set (its g by Newton-Euler
                        // and by Lagrange, 9e-12 on the 36-joint chain).
                        assert!(
                            (p - r).abs() <= 1e-10 * scale,
                            "{file}: {} ({}) entry {k} on state {s}: grouped {p}, standard {r}",
                            output.name,
                            a.name
                        );
                    }
                }
                checked += 1;
            }
        }
        assert!(checked >= 20, "{file}: {checked} forms");
    }

    #[test]
    fn chains_trees_and_floating_bases_keep_their_dynamics() {
        for file in [
            "tests/robots/chain12.urdf",
            "robots/ur5.urdf",
            "robots/puma560.toml",
            "robots/stanford.toml",
            "robots/panda.urdf",
        ] {
            same_on_either(file, false);
        }
        for file in ["tests/robots/tree14.urdf", "tests/robots/fingers.toml", "tests/robots/offsets.toml"] {
            same_on_either(file, false);
        }
        for file in ["tests/robots/solo12.urdf", "tests/robots/single_body.urdf", "robots/testarm.urdf"] {
            same_on_either(file, true);
        }
    }

    /// A revolute body keeps no mass, first moment along its axis or second moment along it;
    /// a prismatic body no second moments; what left them is on the parent, so the whole
    /// robot's mass stays.
    #[test]
    fn the_unmoved_parts_leave_for_the_parent() {
        for (file, floating) in [("robots/stanford.toml", false), ("tests/robots/solo12.urdf", true)] {
            let robot = load(file, floating);
            let (pseudo, base) = grouped(&robot);
            for (j, p) in robot.joints.iter().zip(&pseudo) {
                match j.kind {
                    JointKind::Revolute => assert_eq!([p[2][2], p[2][3], p[3][3]], [0.0; 3], "{file}: {}", j.name),
                    JointKind::Prismatic => assert!(p[..3].iter().all(|r| r[..3] == [0.0; 3]), "{file}: {}", j.name),
                }
            }
            if floating {
                let total: f64 = robot.base_inertial.mass + robot.joints.iter().map(|j| j.inertial.mass).sum::<f64>();
                let kept: f64 = base[3][3] + pseudo.iter().map(|p| p[3][3]).sum::<f64>();
                assert!((kept - total).abs() <= 1e-12 * total, "{file}: {kept} of {total} kg");
                assert!((base[3][3] - total).abs() <= 1e-12 * total, "every joint of solo12 is revolute");
            }
        }
    }

    /// Fewer operations, the point of it: the floating solo12's tau and g.
    #[test]
    fn grouping_takes_operations_out() {
        let robot = load("tests/robots/solo12.urdf", true);
        let (mut grouped, mut standard) = (Model::of(&robot), standard(&robot));
        for name in ["inverse_dynamics", "gravity"] {
            let output = crate::emit::OUTPUTS.iter().find(|o| o.name == name && o.bases.has(true)).unwrap();
            let Body::Graph(forms) = output.body else { unreachable!() };
            let cost = |m: &mut Model| {
                let roots = forms(m).remove(0).roots;
                crate::emit::estimate(&m.graph, &roots)
            };
            let (ours, theirs) = (cost(&mut grouped), cost(&mut standard));
            assert!(ours * 10 < theirs * 9, "{name}: {ours} operations grouped, {theirs} standard");
        }
    }
}
