//! The model: the robot's equations of motion as expressions of one graph, derived in stages.
//!
//! With `A_i = P_i M_i(q_i) S_i`, let `F_i` be the frame right after joint i's motion
//! (`frames`). The files, from the bottom up:
//! - `types`: the model's types ([`Matrix`], [`Tensor`], the stages' `Input`, [`Description`]);
//!   `root`: the tree's root joint, a fixed base or a free flyer, one joint model with its own
//!   `nq` and `nv` that every stage asks for its part; `input`: the stages' input from a
//!   robot's description; `kinematics`, `spatial`, `inertia`, `friction`: the vocabulary;
//! - the stages, each a function of named inputs: `mass` (D through composite
//!   pseudo-inertias, the lecture's trace form, and K on it), `christoffel` (the symbols
//!   `c_kij` from dD/dq, then C and C qd), `gravity` (`G_i = -sum_p m_p g^T U_pi r_p` and P),
//!   `newton_euler` (a symbolic recursive Newton-Euler pass, for tau, C qd, h and G), `solve`
//!   (the forward dynamics by an unrolled LDL^T), and `coriolis`, `momentum`, `articulated`,
//!   `regressor`, `base`, `derivatives`, `tip`;
//! - this file: the [`Model`] and its table of stages, each declared once for every root;
//!   `model`: its constructors (a fixed base, [`Model::floating`]) and the helpers the stages
//!   share (the Newton-Euler pass, [`Model::rnea`]); `world` (the frames in world axes),
//!   `centroidal`, `grouping`, `regular`, `recursion`, `symbolic`: what is built on the model.
//!
//! [`Model`] builds a stage the first time an output needs it, so a build pays only for what
//! it emits, and the tests' cross-checks ask for the forms they compare.

mod analytic;
mod articulated;
pub mod base;
mod centroidal;
mod christoffel;
mod coriolis;
mod derivatives;
mod frames;
mod friction;
mod gravity;
mod grouping;
mod inertia;
mod input;
mod kinematics;
mod mass;
mod model;
mod momentum;
mod newton_euler;
pub mod recursion;
pub mod regressor;
mod regular;
mod root;
mod solve;
mod spatial;
mod symbolic;
#[cfg(test)]
mod tests;
mod tip;
mod types;
mod world;

pub use inertia::pseudo_inertia;
pub use types::{Description, MassEntry, Matrix, MotorConstants, Tensor};

use std::rc::Rc;

use crate::sym::{Graph, Id, Mode, Var};
use frames::Frames;
use friction::coulomb_friction;
use kinematics::SMat;
use types::Input;

/// The symbolic model of a robot: one graph, many outputs, each built when first asked for.
/// Indices are 0-based.
#[derive(Clone, Debug)]
pub struct Model {
    /// The expression graph holding every output built so far.
    pub graph: Graph,
    /// Number of joints.
    pub dof: usize,
    /// Names, limits and motors, for emission and messages.
    pub description: Description,
    input: Input,
    built: Built,
    /// The same robot with its standard parameters as the symbols `Var::Param(k)`, for the
    /// functions that take them at run time (`*_with`); its kinematics are this model's.
    runtime: Option<Box<Model>>,
}

/// The model's stages, each declared once: the declaration gives the stage's cache slot in
/// `Built` and its accessor, which returns the stage's value, building it (and what it needs)
/// the first time (as rustc's queries and salsa declare a query once).
macro_rules! stages {
    ($($(#[$doc:meta])* $name:ident -> $ty:ty, |$m:ident| $body:expr;)*) => {
        /// The stages built so far: one slot per stage.
        #[derive(Clone, Debug, Default)]
        struct Built {
            $($name: Option<$ty>,)*
        }

        impl Model {
            $(
                $(#[$doc])*
                pub fn $name(&mut self) -> $ty {
                    if let Some(v) = &self.built.$name {
                        return v.clone();
                    }
                    let $m = &mut *self;
                    let v: $ty = $body;
                    self.built.$name = Some(v.clone());
                    v
                }
            )*
        }
    };
}

stages! {
    /// The chain's frames.
    frames -> Rc<Frames>,
    |m| {
        let i = &m.input;
        Rc::new(frames::frames(&mut m.graph, &i.kinds, &i.topology, &i.coupling, &i.links))
    };

    /// The base-to-`F_k` transforms multiplied out keeping each product as an operand,
    /// so that each is computed once on the way to the tip.
    chain_recursive -> Rc<Vec<SMat>>,
    |m| {
        let f = m.frames();
        let topology = &m.input.topology;
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            let mut base: Vec<SMat> = Vec::with_capacity(f.steps.len());
            for (k, step) in f.steps.iter().enumerate() {
                let next = match topology.parent(k) {
                    None => *step,
                    Some(p) => kinematics::mul(g, &base[p], step),
                };
                base.push(next);
            }
            Rc::new(base)
        })
    };

    /// The tip frame's pose in the base frame, `[row][column]` of the homogeneous transform.
    end_effector_pose -> SMat,
    |m| {
        let f = m.frames();
        tip::pose(&mut m.graph, &f.base, &m.input.tip)
    };

    /// The same pose on [`Model::chain_recursive`].
    end_effector_pose_recursive -> SMat,
    |m| {
        let base = m.chain_recursive();
        m.graph.in_mode(Mode::RECURSIVE, |g| tip::pose(g, &base, &m.input.tip))
    };

    /// The geometric Jacobian of the tip frame's origin, `[row][joint]`, rows
    /// `[vx, vy, vz, wx, wy, wz]` in base-frame axes.
    jacobian -> Matrix,
    |m| {
        let (f, pose) = (m.frames(), m.end_effector_pose());
        let support = tip::tip_support(&m.input.topology);
        let j = tip::jacobian(&mut m.graph, &m.input.kinds, &support, &f.base, &pose);
        m.project_columns(j)
    };

    /// The same Jacobian on [`Model::chain_recursive`].
    jacobian_recursive -> Matrix,
    |m| {
        let (base, pose) = (m.chain_recursive(), m.end_effector_pose_recursive());
        let (kinds, support) = (&m.input.kinds, tip::tip_support(&m.input.topology));
        let j = m.graph.in_mode(Mode::RECURSIVE, |g| tip::jacobian(g, kinds, &support, &base, &pose));
        m.project_columns(j)
    };

    /// Each named frame's pose in the base frame, `[row][column]` of its homogeneous
    /// transform.
    frame_poses -> Vec<SMat>,
    |m| {
        let f = m.frames();
        let named = m.input.frames.clone();
        named.iter().map(|(k, offset)| k.map_or(*offset, |k| kinematics::mul(&mut m.graph, &f.base[k], offset))).collect()
    };

    /// The same poses on [`Model::chain_recursive`].
    frame_poses_recursive -> Vec<SMat>,
    |m| {
        let base = m.chain_recursive();
        let named = m.input.frames.clone();
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            named.iter().map(|(k, offset)| k.map_or(*offset, |k| kinematics::mul(g, &base[k], offset))).collect()
        })
    };

    /// Each named frame's geometric Jacobian, `[row][joint]` as [`Model::jacobian`]'s: the
    /// columns of the joints that do not support its body are zero.
    frame_jacobians -> Vec<Matrix>,
    |m| {
        let (f, poses) = (m.frames(), m.frame_poses());
        let named = m.input.frames.clone();
        let each: Vec<Matrix> = named
            .iter()
            .zip(&poses)
            .map(|((k, _), pose)| {
                // A frame on the base body moves with no joint.
                let support = k.map_or_else(Vec::new, |k| m.input.topology.support(k));
                tip::jacobian(&mut m.graph, &m.input.kinds, &support, &f.base, pose)
            })
            .collect();
        each.into_iter().map(|j| m.project_columns(j)).collect()
    };

    /// The same Jacobians on [`Model::chain_recursive`].
    frame_jacobians_recursive -> Vec<Matrix>,
    |m| {
        let (base, poses) = (m.chain_recursive(), m.frame_poses_recursive());
        let named = m.input.frames.clone();
        let (kinds, topology) = (&m.input.kinds, &m.input.topology);
        let each: Vec<Matrix> = m.graph.in_mode(Mode::RECURSIVE, |g| {
            named
                .iter()
                .zip(&poses)
                .map(|((k, _), pose)| {
                    let support = k.map_or_else(Vec::new, |k| topology.support(k));
                    tip::jacobian(g, kinds, &support, &base, pose)
                })
                .collect()
        });
        each.into_iter().map(|j| m.project_columns(j)).collect()
    };

    /// The joint torques of the external wrenches, `sum_i J_i^T w_i`: each named frame's
    /// geometric Jacobian (base axes, at its origin) against its wrench `Var::Wrench(i, ..)`,
    /// force then torque; on a chain without named frames, the tip's (`Var::Wrench(TIP, ..)`).
    /// The power of the wrench, `f . v + n . w`, is `tau . qd` of these torques.
    external_torques -> Vec<Id>,
    |m| {
        let jacobians: Vec<(u8, Matrix)> = if m.description.frame_names.is_empty() {
            vec![(crate::sym::TIP, m.jacobian_recursive())]
        } else {
            // A fixed base's frame is the world's; a moving root's Jacobians are turned into the
            // world's axes (Pinocchio's `fext` in LOCAL_WORLD_ALIGNED).
            let each = if m.input.root.moves() { m.world_frame_jacobians() } else { m.frame_jacobians_recursive() };
            each.into_iter().enumerate().map(|(f, j)| (u8::try_from(f).expect("at most 254 frames"), j)).collect()
        };
        let dof = m.dof;
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..dof)
                .map(|j| {
                    let mut terms = Vec::new();
                    for (f, jac) in &jacobians {
                        for (r, row) in jac.iter().enumerate() {
                            if row[j] != g.zero() {
                                let w = g.var(Var::Wrench(*f, r as u8));
                                terms.push(g.mul(row[j], w));
                            }
                        }
                    }
                    g.sum(terms)
                })
                .collect()
        })
    };

    /// `tau - sum_i J_i^T w_i`: the torques that produce `qdd` while the environment applies
    /// the wrenches ([`Model::external_torques`]).
    inverse_dynamics_external -> Vec<Id>,
    |m| {
        let (tau, ext) = (m.inverse_dynamics(), m.external_torques());
        m.graph.in_mode(Mode::RECURSIVE, |g| tau.iter().zip(&ext).map(|(&t, &e)| g.linear([(t, 1.0), (e, -1.0)], 0.0)).collect())
    };

    /// `(d/dq, d/dqd)` of [`Model::inverse_dynamics_external`], `[i][j]`, at the accelerations
    /// and wrenches as inputs. On a floating base q's derivatives are in the tangent space and
    /// the wrenches stay fixed in world axes: a turn `R exp([e_a]x)` of the base moves the
    /// torques through gravity (as [`Model::inverse_dynamics_derivatives`]'s) and through the
    /// Jacobians' axes, `J_w^T (r_a x w)` per force and torque, with `r_a` column a of R.
    inverse_dynamics_external_derivatives -> (Matrix, Matrix),
    |m| {
        let tau = m.inverse_dynamics_external();
        let (dq, dqd) = derivatives::jacobians(&mut m.graph, &tau);
        (m.external_orientation_columns(dq, true), dqd)
    };

    /// The same derivatives by Carpentier and Mansard's identities
    /// ([`Model::inverse_dynamics_derivatives_analytic`]), the frames' wrenches turned and moved
    /// with the axes above them; a chain's tip wrench (no named frames) differentiated in the
    /// graph, its orientation columns added.
    inverse_dynamics_external_derivatives_analytic -> (Matrix, Matrix),
    |m| {
        if !m.description.frame_names.is_empty() {
            let (qd, qdd) = (m.qd(), m.qdd());
            return m.derivatives_by_identities(&qd, &qdd, true, true, true);
        }
        let (dq, dqd) = m.inverse_dynamics_derivatives_analytic();
        (m.with_tip_wrench(dq), dqd)
    };

    /// d/dq, `[i][j]`, of `M(q) qdd - sum_i J_i(q)^T w_i`: [`Model::inverse_dynamics_external`]
    /// at rest and without gravity, the accelerations and wrenches as inputs (in the tangent
    /// space on a floating base, the wrenches fixed in world axes). With a velocity jump for
    /// qdd and impulses for w, it is the q-derivative of the momentum balance of an impact,
    /// what Pinocchio's impulse derivatives ask `computeRNEADerivatives` for at v = 0 with
    /// gravity off; built on its own, it has none of the velocity's and gravity's terms.
    impulse_torque_derivatives -> Matrix,
    |m| {
        let (zeros, qdd) = (vec![m.graph.zero(); m.dof], m.qdd());
        let (inertial, ext) = (m.rnea(&zeros, &qdd, false), m.external_torques());
        let tau: Vec<Id> = m.graph.in_mode(Mode::RECURSIVE, |g| {
            inertial.iter().zip(&ext).map(|(&t, &e)| g.linear([(t, 1.0), (e, -1.0)], 0.0)).collect()
        });
        let dq = derivatives::q_jacobian(&mut m.graph, &tau, m.dof);
        m.external_orientation_columns(dq, false)
    };

    /// The same d/dq by Carpentier and Mansard's identities at rest without gravity
    /// ([`Model::inverse_dynamics_derivatives_analytic`]'s, where the velocities' terms
    /// vanish), the wrenches as in [`Model::inverse_dynamics_external_derivatives_analytic`].
    impulse_torque_derivatives_analytic -> Matrix,
    |m| {
        let (zeros, qdd) = (vec![m.graph.zero(); m.dof], m.qdd());
        let named = !m.description.frame_names.is_empty();
        let (dq, _) = m.derivatives_by_identities(&zeros, &qdd, false, false, named);
        if named { dq } else { m.with_tip_wrench(dq) }
    };

    /// `(d/dq, d/dqd)` of each named frame's classical acceleration `J_i qdd + drift_i` (the
    /// rows of [`Model::frame_jacobians`] and [`Model::frame_drifts`]) at the accelerations as
    /// inputs: `[frame][row][coordinate]`, the first 3 rows per frame (the linear ones), or all
    /// 6 when a frame holds a surface contact ([`Description::surfaces`]), flattened frame by
    /// frame into `[rows i + row]` (on a fixed base).
    frame_acceleration_derivatives -> (Matrix, Matrix),
    |m| {
        let (drifts, qdd, n) = (m.frame_drifts(), m.qdd(), m.dof);
        let accelerations = m.frame_rows_times(&qdd, Some(&drifts));
        let dqd = m.graph.in_mode(Mode::RECURSIVE, |g| {
            accelerations.iter().map(|&a| (0..n).map(|c| g.diff_qd(a, c as u8)).collect()).collect()
        });
        (m.world_vectors_dq(&accelerations), dqd)
    };

    /// d/dq of each named frame's twist `J_i(q) qd` ([`Model::frame_jacobians`] in world axes
    /// at its origin) at the velocities as inputs, rows as [`Model::frame_acceleration_derivatives`]'
    /// (its d/dqd is J itself). What a contact's velocity gain and a surface's spin need, and
    /// an impact's target velocity: with qd = 0 in `frame_acceleration_derivatives` the drift
    /// is 0 but still computed, here it is not there at all.
    frame_velocity_derivatives -> Matrix,
    |m| {
        let qd = m.qd();
        let twists = m.frame_rows_times(&qd, None);
        m.world_vectors_dq(&twists)
    };

    /// The same as [`Model::frame_acceleration_derivatives`] by the turns of the axes above
    /// each frame (`lagrange/analytic.rs`), without differentiating the Jacobians and drifts.
    frame_acceleration_derivatives_analytic -> (Matrix, Matrix),
    |m| m.frame_derivatives_by_identities(true);

    /// The same as [`Model::frame_velocity_derivatives`] by the turns of the axes above each
    /// frame.
    frame_velocity_derivatives_analytic -> Matrix,
    |m| m.frame_derivatives_by_identities(false).0;

    /// The forward dynamics under the torques and the external wrenches: `forward_dynamics` at
    /// `tau + sum_i J_i^T w_i`, from the LDL^T form.
    forward_dynamics_external -> Vec<Id>,
    |m| {
        let (a, ext) = (m.forward_dynamics(), m.external_torques());
        m.shifted_torques(&a, &ext)
    };

    /// The same from the CRBA form.
    forward_dynamics_external_crba -> Vec<Id>,
    |m| {
        let (a, ext) = (m.forward_dynamics_crba(), m.external_torques());
        m.shifted_torques(&a, &ext)
    };

    /// D(q), full and symmetric, with `N^2 J_m` on the diagonal.
    mass_matrix -> Matrix,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let d = mass::mass_matrix(&mut m.graph, &i.kinds, &i.topology, &f, &i.pseudo, &i.rotor);
        m.project_matrix(d)
    };

    /// D(q) by the composite-rigid-body recursion: the same values, and fewer operations
    /// where the geometry is general.
    mass_matrix_crba -> Matrix,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let tree = (&i.kinds[..], &i.topology, &f.steps[..]);
        let (joints, root) = mass::mass_matrix_crba(&mut m.graph, tree, &i.root, &i.pseudo, &i.rotor);
        let joints = m.project_matrix(joints);
        m.with_root_rows(joints, root)
    };

    /// The Christoffel symbols `c_kij`, indexed `[k][i][j]`.
    christoffel -> Tensor,
    |m| {
        let d = m.mass_matrix();
        // The skip rule is the tree's; coupled coordinates have no tree of their own, and
        // the graph finds the zeros of their derivatives by itself.
        let topology = (!m.coupled()).then(|| m.input.topology.clone());
        christoffel::christoffel(&mut m.graph, topology.as_ref(), &d)
    };

    /// The Christoffel symbols from spatial quantities, without differentiating D: the
    /// same values, and far fewer operations where the geometry is general.
    christoffel_spatial -> Tensor,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let c = christoffel::spatial(&mut m.graph, &i.kinds, &i.topology, &f, &i.pseudo);
        m.project_tensor(c)
    };

    /// C(q, qd) on [`Model::christoffel_spatial`].
    coriolis_matrix_spatial -> Matrix,
    |m| {
        let (c, qd) = (m.christoffel_spatial(), m.qd());
        christoffel::coriolis_matrix(&mut m.graph, &c, &qd)
    };

    /// C(q, qd) from composite inertias, their rates and composite momenta (Echeandia and
    /// Wensing's factorisation, carried up the tree in O(N^2)); a moving root is a body of
    /// its own axes at the root. `None` on a moving root with mimic joints, whose coupling the
    /// root's rows do not carry.
    coriolis_matrix_composite -> Option<Matrix>,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let i = &m.input;
        let tree = (&i.kinds[..], &i.topology, &f.steps[..]);
        if let Some(body) = i.root.body() {
            return (!m.coupled()).then(|| coriolis::floating_coriolis_matrix(&mut m.graph, tree, &i.pseudo, body, &qd));
        }
        let rates = m.at_joints(&qd);
        let i = &m.input;
        let c = coriolis::coriolis_matrix(&mut m.graph, &i.kinds, &i.topology, &f.steps, &i.pseudo, &rates);
        Some(m.project_matrix(c))
    };

    /// C(q, qd) from the bodies' twists per coordinate (Echeandia and Wensing's form, as
    /// Pinocchio's `computeCoriolisMatrix`), on any root (`coriolis::twists`).
    coriolis_matrix_twists -> Matrix,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let i = &m.input;
        coriolis::twists(&mut m.graph, i, &f.steps, &qd, m.dof)
    };

    /// The generalized momentum `p = D(q) qd`, by recursion.
    momentum -> Vec<Id>,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let rates = m.at_joints(&qd);
        let i = &m.input;
        let p = momentum::momentum(&mut m.graph, &i.kinds, &i.topology, &f.steps, &i.pseudo, &i.rotor, &rates);
        m.project(p)
    };

    /// C(q, qd) as `(Ddot + dp/dq - (dp/dq)^T) / 2`: the Christoffel matrix, in O(N^2).
    coriolis_matrix_momentum -> Matrix,
    |m| {
        let (d, p) = (m.mass_matrix_crba(), m.momentum());
        momentum::coriolis_matrix(&mut m.graph, &d, &p)
    };

    /// C(q, qd) with `C_kj = sum_i c_kij qd_i`.
    coriolis_matrix -> Matrix,
    |m| {
        let (c, qd) = (m.christoffel(), m.qd());
        christoffel::coriolis_matrix(&mut m.graph, &c, &qd)
    };

    /// C(q, qd) qd from the Christoffel symbols.
    coriolis -> Vec<Id>,
    |m| {
        let (c, qd) = (m.christoffel(), m.qd());
        christoffel::coriolis(&mut m.graph, &c, &qd)
    };

    /// C(q, qd) qd from the Newton-Euler pass: the same values, fewer operations.
    coriolis_rne -> Vec<Id>,
    |m| {
        let qd = m.qd();
        let zeros = vec![m.graph.zero(); m.dof];
        m.rnea(&qd, &zeros, false)
    };

    /// G(q) in the Lagrange-Euler form (printed by the equations view).
    gravity -> Vec<Id>,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let g = gravity::gravity(&mut m.graph, &i.kinds, &i.topology, &f, &i.moment, i.gravity);
        m.project(g)
    };

    /// G(q) from the Newton-Euler pass with qd = qdd = 0: the same values.
    gravity_rne -> Vec<Id>,
    |m| {
        let zeros = vec![m.graph.zero(); m.dof];
        m.rnea(&zeros, &zeros, true)
    };

    /// b(qd): `(N^2 B_m + B_joint) qd_i + |N| c(sign qd_i) + c_joint sign qd_i`.
    friction -> Vec<Id>,
    |m| {
        let b = m.friction_at_joints();
        m.project(b)
    };

    /// b at each joint, for its own rate (a mimic joint's included).
    friction_at_joints -> Vec<Id>,
    |m| {
        let qd = m.qd();
        let qd = m.at_joints(&qd);
        let i = &m.input;
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..qd.len())
                .map(|k| {
                    let coulomb = coulomb_friction(g, qd[k], i.coulomb[k], i.smooth_coulomb);
                    let viscous = g.mul(qd[k], i.viscous[k]);
                    g.add(viscous, coulomb)
                })
                .collect()
        })
    };

    /// s(q): the joints' springs, `k (q - q_ref)`, zero at a joint without one.
    spring -> Vec<Id>,
    |m| {
        let s = m.springs_at_joints();
        m.project(s)
    };

    /// The spring at each joint, over its own coordinate (a spring never sits on a mimic
    /// joint: the readers refuse it).
    springs_at_joints -> Vec<Id>,
    |m| {
        let stretches = m.spring_stretches();
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            stretches.iter().map(|s| s.map_or(g.zero(), |(stiffness, stretch)| g.mul(stiffness, stretch))).collect()
        })
    };

    /// What acts at each joint besides the bodies' inertia and gravity: friction and springs.
    passive_at_joints -> Vec<Id>,
    |m| {
        let (b, s) = (m.friction_at_joints(), m.springs_at_joints());
        m.graph.in_mode(Mode::RECURSIVE, |g| b.iter().zip(&s).map(|(&b, &s)| g.add(b, s)).collect())
    };

    /// `D qdd + C qd + G + b` through the Newton-Euler pass, rotor inertia and friction added
    /// per joint. On a floating base the root's rows are the wrench it needs, `[f, n]` in its
    /// own frame.
    inverse_dynamics -> Vec<Id>,
    |m| {
        let (_, qd, qdd) = (m.frames(), m.qd(), m.qdd());
        m.torques(&qd, &qdd)
    };

    /// The same from the Lagrange-Euler terms, `sum_k d_ik qdd_k + (C qd)_i + G_i + b_i`.
    inverse_dynamics_lagrange -> Vec<Id>,
    |m| {
        let (d, c, gr, b, qdd) = (m.mass_matrix(), m.coriolis(), m.gravity(), m.friction(), m.qdd());
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..qdd.len())
                .map(|i| {
                    let h = g.sum([c[i], gr[i], b[i]]);
                    let mut terms: Vec<Id> = (0..qdd.len()).map(|k| g.mul(d[i][k], qdd[k])).collect();
                    terms.push(h);
                    g.sum(terms)
                })
                .collect()
        })
    };

    /// `h = C qd + G + b`, the torque at zero acceleration, through the Newton-Euler pass.
    nonlinear -> Vec<Id>,
    |m| {
        let (_, qd) = (m.frames(), m.qd());
        let zeros = vec![m.graph.zero(); m.dof];
        m.torques(&qd, &zeros)
    };

    /// `qdd = D^-1 (tau - h)`, through an unrolled LDL^T of D.
    forward_dynamics -> Vec<Id>,
    |m| {
        let (d, h) = (m.mass_matrix(), m.nonlinear());
        let t = m.coordinate_topology();
        solve::forward_dynamics(&mut m.graph, &t, &d, &h)
    };

    /// The forward dynamics solved on [`Model::mass_matrix_crba`].
    forward_dynamics_crba -> Vec<Id>,
    |m| {
        let (d, h) = (m.mass_matrix_crba(), m.nonlinear());
        let t = m.coordinate_topology();
        solve::forward_dynamics(&mut m.graph, &t, &d, &h)
    };

    /// `K` from the bodies' velocities, the rotors included: the same value, O(N).
    kinetic_energy_rne -> Id,
    |m| {
        let (f, qd) = (m.frames(), m.qd());
        let rates = m.at_joints(&qd);
        let i = &m.input;
        mass::kinetic_energy_rne(&mut m.graph, &i.kinds, &i.topology, &f.steps, &i.pseudo, &i.rotor, &rates)
    };

    /// `K = qd^T D qd / 2`, the rotors included: on the trace D, which is a fixed base's
    /// alone; on a moving root, on the recursion's.
    kinetic_energy -> Id,
    |m| {
        let d = if m.input.root.moves() { m.mass_matrix_crba() } else { m.mass_matrix() };
        let qd = m.qd();
        mass::kinetic_energy(&mut m.graph, &d, &qd)
    };

    /// `P = -sum m_j g^T T_j r_j` in the base frame, zero at its origin; a moving root's body
    /// included, `-m_b g . c_b` (over the base-frame gravity `Var::Gravity`).
    potential_energy -> Id,
    |m| {
        let f = m.frames();
        let i = &m.input;
        let gravitational = gravity::potential_energy(&mut m.graph, &f, &i.moment, i.gravity);
        let springs = m.spring_energy();
        let joints = m.graph.add(gravitational, springs);
        let i = &m.input;
        let Some(body) = i.root.body() else { return joints };
        let gravity = i.gravity;
        m.graph.in_mode(Mode::CANONICAL, |g| {
            let mut terms = vec![(joints, 1.0)];
            for a in 0..3 {
                let t = g.mul(body.0[a][3], gravity[a]);
                terms.push((t, -1.0));
            }
            g.linear(terms, 0.0)
        })
    };

    /// The springs' energy, `sum k (q - q_ref)^2 / 2`.
    spring_energy -> Id,
    |m| {
        let stretches = m.spring_stretches();
        m.graph.in_mode(Mode::RECURSIVE, |g| {
            let terms: Vec<Id> = stretches
                .iter()
                .flatten()
                .map(|&(stiffness, stretch)| {
                    let e = g.product([stiffness, stretch, stretch]);
                    g.scale(e, 0.5)
                })
                .collect();
            g.sum(terms)
        })
    };

    /// The potential energy in the world, `-sum_k m_k g . p_k` over the bodies' centres of
    /// mass `p_k`: [`Model::potential_energy`], plus on a moving root `-m_total g . x` for the
    /// base's position x (`Root::position`) and the world's gravity g
    /// ([`Description::world_gravity`]). A fixed base's frame is the world's.
    potential_energy_world -> Id,
    |m| {
        let relative = m.potential_energy();
        let (Some(x), Some(world_gravity)) = (m.input.root.position(&mut m.graph), m.description.world_gravity) else {
            return relative;
        };
        let i = &m.input;
        let masses: Vec<Id> = i.root.body().into_iter().chain(&i.pseudo).map(|p| p.0[3][3]).collect();
        m.graph.in_mode(Mode::CANONICAL, |g| {
            let total = g.sum(masses);
            let mut terms = vec![(relative, 1.0)];
            for (k, &gk) in world_gravity.iter().enumerate() {
                if gk != 0.0 {
                    let t = g.mul(total, x[k]);
                    terms.push((t, -gk));
                }
            }
            g.linear(terms, 0.0)
        })
    };

    /// The regressor Y, `[coordinate][standard parameter]`, with `tau = Y pi`: on a floating
    /// base its six rows are the base's wrench, and its first ten columns the base body's.
    regressor -> Matrix,
    |m| {
        let (f, qd, qdd) = (m.frames(), m.qd(), m.qdd());
        let (rates, accelerations) = (m.at_joints(&qd), m.at_joints(&qdd));
        let layout = m.layout();
        let i = &m.input;
        let y = m.graph.in_mode(Mode::RECURSIVE, |g| {
            let root = match i.root.body() {
                Some(_) => regressor::Root::Floating(newton_euler::base_motion(g, &qd, &qdd, Some(i.gravity))),
                None => regressor::Root::Fixed(i.gravity),
            };
            let chain = regressor::Chain { kinds: &i.kinds, topology: &i.topology, steps: &f.steps, afters: &i.afters };
            regressor::regressor(g, &chain, &root, layout, (&rates, &accelerations), i.smooth_coulomb)
        });
        // The joints' rows projected onto the coordinates column by column; a floating base's
        // rows are its own.
        let base_rows = y.len() - i.kinds.len();
        let columns: Vec<Vec<Id>> = (0..layout.count())
            .map(|k| {
                let mut c = m.project(y[base_rows..].iter().map(|row| row[k]).collect());
                for (r, row) in y[..base_rows].iter().enumerate() {
                    c[r] = row[k];
                }
                c
            })
            .collect();
        (0..m.dof).map(|r| columns.iter().map(|c| c[r]).collect()).collect()
    };

    /// The same dtau/dq, with `dtau/dqd = 2 C + fv` on the composite form of C: with a
    /// Christoffel-consistent C, `d(C v)/dv = 2 C` wherever v is the rate of a coordinate,
    /// which a moving root's velocities are not: their columns are tau's graph differentiated.
    /// `None` where the composite C is.
    inverse_dynamics_derivatives_composite -> Option<(Matrix, Matrix)>,
    |m| {
        let ((dq, tau_dqd), c) = (m.inverse_dynamics_derivatives(), m.coriolis_matrix_composite()?);
        let mut dqd = m.velocity_jacobian(&c);
        let nv = m.root_nv();
        for (row, exact) in dqd.iter_mut().zip(&tau_dqd) {
            row[..nv].copy_from_slice(&exact[..nv]);
        }
        Some((dq, dqd))
    };

    /// The base parameters, found on the regressor.
    base_parameters -> Rc<base::BaseParameters>,
    |m| {
        let y = m.regressor();
        let names: Vec<String> = m.description.standard.iter().map(|(n, _)| n.clone()).collect();
        Rc::new(base::base_parameters(&m.graph, &y, m.layout(), &names, &m.description.lengths))
    };

    /// The base regressor: the regressor's columns of the kept parameters.
    base_regressor -> Matrix,
    |m| {
        let (y, b) = (m.regressor(), m.base_parameters());
        y.iter().map(|row| b.kept.iter().map(|&k| row[k]).collect()).collect()
    };

    /// `(dtau/dq, dtau/dqd)` of the Newton-Euler tau, `[i][j]`: its own graph differentiated.
    /// On a floating base q is perturbed in its tangent space, as Pinocchio's
    /// `computeRNEADerivatives` does (`q ⊕ δ = integrate(q, δ)`): the base's position does not
    /// enter tau, so its three columns are zero, and its orientation's come from gravity
    /// (`Root::orientation_columns`).
    inverse_dynamics_derivatives -> (Matrix, Matrix),
    |m| {
        let tau = m.inverse_dynamics();
        let (mut dq, dqd) = derivatives::jacobians(&mut m.graph, &tau);
        if m.input.root.moves() {
            let (mass, gravity) = (m.mass_matrix_crba(), m.input.gravity);
            m.input.root.orientation_columns(&mut m.graph, &mut dq, &mass, &gravity);
        }
        (dq, dqd)
    };

    /// The same `(dtau/dq, dtau/dqd)` by Carpentier and Mansard's identities over the tree, in
    /// the base frame (`lagrange/analytic.rs`): two six-term dot products per entry of joints
    /// on one path, where differentiating the pass carries each coordinate's change through
    /// every body below it and back.
    inverse_dynamics_derivatives_analytic -> (Matrix, Matrix),
    |m| {
        let (qd, qdd) = (m.qd(), m.qdd());
        m.derivatives_by_identities(&qd, &qdd, true, true, false)
    };

    /// The same dtau/dq, with `dtau/dqd = 2 C + fv` on the spatial Coriolis matrix.
    inverse_dynamics_derivatives_spatial -> (Matrix, Matrix),
    |m| {
        let ((dq, _), c) = (m.inverse_dynamics_derivatives(), m.coriolis_matrix_spatial());
        (dq, m.velocity_jacobian(&c))
    };

    /// The same dtau/dq, with `dtau/dqd = 2 C + fv` on the momentum form of C.
    inverse_dynamics_derivatives_momentum -> (Matrix, Matrix),
    |m| {
        let ((dq, _), c) = (m.inverse_dynamics_derivatives(), m.coriolis_matrix_momentum());
        (dq, m.velocity_jacobian(&c))
    };

    /// The base parameters as combinations of the standard parameters `Var::Param(k)`, in the
    /// runtime model's graph (which [`Model::runtime`] gives).
    base_parameter_combinations -> Vec<Id>,
    |m| {
        let base = m.base_parameters();
        let g = &mut m.runtime().graph;
        base.params
            .iter()
            .map(|b| {
                let terms: Vec<(Id, f64)> = b.terms.iter().map(|&(k, c)| (g.var(Var::Param(k as u16)), c)).collect();
                g.linear(terms, 0.0)
            })
            .collect()
    };

    /// `D^-1` from the LDL^T of the trace D.
    mass_matrix_inverse -> Matrix,
    |m| {
        let d = m.mass_matrix();
        let t = m.coordinate_topology();
        solve::inverse(&mut m.graph, &t, &d)
    };

    /// `D^-1` from the LDL^T of the composite-rigid-body D.
    mass_matrix_inverse_crba -> Matrix,
    |m| {
        let d = m.mass_matrix_crba();
        let t = m.coordinate_topology();
        solve::inverse(&mut m.graph, &t, &d)
    };

    /// `(dqdd/dq, dqdd/dqd, D^-1)` on the trace D's factorisation.
    forward_dynamics_derivatives -> (Matrix, Matrix, Matrix),
    |m| {
        let (qdd, minv, (dq, dqd)) = (m.forward_dynamics(), m.mass_matrix_inverse(), m.inverse_dynamics_derivatives());
        derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd)
    };

    /// The same on the composite-rigid-body D's factorisation.
    forward_dynamics_derivatives_crba -> (Matrix, Matrix, Matrix),
    |m| {
        let (qdd, minv, (dq, dqd)) =
            (m.forward_dynamics_crba(), m.mass_matrix_inverse_crba(), m.inverse_dynamics_derivatives());
        derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd)
    };

    /// The same on the composite-rigid-body D's factorisation, with tau's derivatives by
    /// Carpentier and Mansard's identities ([`Model::inverse_dynamics_derivatives_analytic`]).
    forward_dynamics_derivatives_analytic -> (Matrix, Matrix, Matrix),
    |m| {
        let (qdd, minv, (dq, dqd)) =
            (m.forward_dynamics_crba(), m.mass_matrix_inverse_crba(), m.inverse_dynamics_derivatives_analytic());
        derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd)
    };

    /// The same on the composite-rigid-body D's factorisation, with `dtau/dqd = 2 C + fv`
    /// from the composite form of the Coriolis matrix.
    forward_dynamics_derivatives_crba_coriolis -> Option<(Matrix, Matrix, Matrix)>,
    |m| {
        let (qdd, minv, (dq, _)) =
            (m.forward_dynamics_crba(), m.mass_matrix_inverse_crba(), m.inverse_dynamics_derivatives());
        let c = m.coriolis_matrix_composite()?;
        let dqd = m.velocity_jacobian(&c);
        Some(derivatives::forward(&mut m.graph, &qdd, &minv, &dq, &dqd))
    };

    /// The LTDL factorisation of D (the composite-rigid-body one, rotors included),
    /// `D = L^T D L` along [`Model::coordinate_topology`] (a moving root's coordinates a chain
    /// at the tree's root), as `solve::ltdl_factor` lays it out: `1 / d_k` on the diagonal,
    /// `l_ki` below it at the ancestors, zeros elsewhere.
    mass_matrix_factor -> Matrix,
    |m| {
        let d = m.mass_matrix_crba();
        let t = m.coordinate_topology();
        solve::ltdl_factor(&mut m.graph, &t, &d)
    };
}
