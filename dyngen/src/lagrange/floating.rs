//! The floating base (Pinocchio's free flyer): the model and its Newton-Euler pass, in the
//! base frame, and the stages on it (`centroidal.rs` has its centroidal quantities).
//!
//! Coordinates: the base's six velocities first, `v = [v_x, v_y, v_z, ω_x, ω_y, ω_z]` of the
//! base link frame in its own axes (Pinocchio's convention, linear first), then the joints.
//! `Var::Qd(0..6)` and `Var::Qdd(0..6)` are the base's, `Var::Qd(6 + k)` joint k's. The
//! orientation enters only through gravity in the base frame, `Var::Gravity(0..3)` (`R^T g`
//! for the base-to-world rotation R), so the graph depends on the joint angles alone: what the
//! emitted code's prologue computes from the quaternion.
//!
//! The base body moves with `w = ω`, `dw = ω̇` and its origin's classical acceleration
//! `a = v̇ + ω × v - g_base`, gravity folded in as for a fixed base; the joints' bodies follow
//! by the usual outward pass. The first six entries of τ are the wrench the base needs,
//! `[f, n]` about its origin in its own axes; the rest are the joint torques.
//!
//! The mass matrix comes from the composite-rigid-body recursion, the base block the whole
//! robot's composite inertia in the base frame (and, as a cross-check, off the pass column by
//! column); the forward dynamics solves with it through the tree's factorisation: the six base
//! coordinates are a chain at the root, so that L keeps the tree's pattern.

use super::articulated;
use super::input::{numeric_input, runtime_input, standard_parameters};
use super::kinematics::{SSym, V3, add, cross};
use super::mass::whole_robot;
use super::newton_euler;
use super::regressor::{self, Layout};
use super::spatial::{self, add_from_child, along, cross_force, force_to_parent};
use super::types::{Description, Matrix};
use super::{Built, Model, derivatives, pseudo_inertia, solve};
use crate::Robot;
use crate::robot::Topology;
use crate::sym::{Graph, Id, Mode, Var};

/// The base's coordinates: six velocities (linear, then angular).
pub const BASE_COORDINATES: usize = 6;

impl Model {
    /// The robot on a floating base (see the [module](self)): `dof` is then `6 + DOF`, the
    /// base body is the URDF's root link with the links welded to it
    /// ([`Robot::base_inertial`]), and gravity is an input in the base frame.
    pub fn floating(robot: &Robot) -> Model {
        let mut model = Model::floating_with(robot, false);
        model.runtime = Some(Box::new(Model::floating_with(robot, true)));
        model
    }

    /// [`Model::floating`] without its runtime model, with every inertial and actuator value a
    /// number, or (`runtime`) its standard parameter's symbol, the base body's included.
    fn floating_with(robot: &Robot, runtime: bool) -> Model {
        let layout = Layout::new(robot, true);
        let mut offsets = vec![0.0; BASE_COORDINATES];
        offsets.extend(robot.independent().map(|j| j.angle_offset));
        let mut graph = Graph::new(offsets);
        let mut input =
            if runtime { runtime_input(&mut graph, robot, layout) } else { numeric_input(&mut graph, robot) };
        // The joints' motions read their coordinates six places on.
        input.coupling = input.coupling.iter().map(|&(c, m)| (c + BASE_COORDINATES, m)).collect();
        input.gravity = std::array::from_fn(|k| graph.var(Var::Gravity(k as u8)));
        let b = robot.base_inertial;
        input.floating = Some(if runtime {
            regressor::symbolic_base(&mut graph)
        } else {
            SSym::constant(&mut graph, &pseudo_inertia(b.mass, &b.com, &b.inertia))
        });
        let description = Description {
            world_gravity: Some(robot.gravity),
            standard: standard_parameters(robot, layout),
            ..Description::of(robot)
        };
        Model { graph, dof: robot.dof() + BASE_COORDINATES, description, input, built: Built::default(), runtime: None }
    }

    /// The model a robot is emitted from: [`Model::floating`] when its base floats
    /// ([`Robot::floating_base`]), else [`Model::new`], its dynamics on the grouped inertias
    /// (`lagrange/grouping.rs`).
    pub fn of(robot: &Robot) -> Model {
        let mut model = if robot.floating_base { Model::floating(robot) } else { Model::new(robot) };
        model.group_inertias(robot);
        model
    }

    /// Whether the base floats ([`Model::floating`]).
    pub fn is_floating(&self) -> bool {
        self.input.floating.is_some()
    }

    /// The Newton-Euler pass of a floating model for the given velocity and acceleration
    /// expressions (base first), with gravity or without: the base's wrench `[f, n]`, then the
    /// joint torques (no rotor inertia, no friction). `D qdd + C qd + G` in the base frame,
    /// as Pinocchio's `rnea` with a free flyer gives it.
    pub fn floating_rnea(&mut self, qd: &[Id], qdd: &[Id], gravity: bool) -> Vec<Id> {
        let base_pseudo = self.input.floating.clone().expect("a floating model (Model::floating)");
        let f = self.frames();
        let (rates, accelerations) = (self.at_joints(qd), self.at_joints(qdd));
        let i = &self.input;
        let n = i.kinds.len();
        let (root, joints) = self.graph.in_mode(Mode::RECURSIVE, |g| {
            let base = newton_euler::base_motion(g, qd, qdd, gravity.then_some(i.gravity));
            let motions = newton_euler::motions_from(g, &i.kinds, &i.topology, &f.steps, &base, &rates, &accelerations);
            let totals = newton_euler::subtree_wrenches(g, &i.topology, &f.steps, &i.pseudo, &motions);
            let mut root = newton_euler::wrench(g, &base, &base_pseudo);
            for k in (0..n).filter(|&k| i.topology.parent(k).is_none()) {
                root = add_from_child(g, &root, &f.steps[k], &totals[k]);
            }
            let joints: Vec<Id> = (0..n).map(|k| along(i.kinds[k], &totals[k])).collect();
            (root, joints)
        });
        let mut out = self.project(joints);
        out[..3].copy_from_slice(&root.f);
        out[3..BASE_COORDINATES].copy_from_slice(&root.n);
        out
    }

    /// The coordinates' tree: the six base coordinates as a chain, each joint below its
    /// parent's coordinate or the last base one (a dense pattern when mimic joints couple
    /// coordinates).
    pub fn floating_topology(&self) -> Topology {
        let joints = &self.input.topology;
        if self.input.coupling.len() + BASE_COORDINATES != self.dof {
            return Topology::chain(self.dof);
        }
        let mut parents: Vec<Option<usize>> = (0..BASE_COORDINATES).map(|k| k.checked_sub(1)).collect();
        parents.extend(
            (0..joints.len()).map(|k| Some(joints.parent(k).map_or(BASE_COORDINATES - 1, |p| p + BASE_COORDINATES))),
        );
        Topology::new(parents)
    }

    /// M(q) of a floating model, from [`Model::floating_rnea`] with unit accelerations and no
    /// velocity or gravity, its lower triangle the upper's mirror.
    pub fn floating_mass_matrix(&mut self) -> Matrix {
        let nv = self.dof;
        let zeros = vec![self.graph.zero(); nv];
        let columns: Vec<Vec<Id>> = (0..nv)
            .map(|j| {
                let unit: Vec<Id> =
                    (0..nv).map(|k| if k == j { self.graph.one() } else { self.graph.zero() }).collect();
                self.floating_rnea(&zeros, &unit, false)
            })
            .collect();
        (0..nv).map(|i| (0..nv).map(|j| if i <= j { columns[j][i] } else { columns[i][j] }).collect()).collect()
    }

    /// The inverse dynamics of a floating model at `Var::Qd` and `Var::Qdd`: the pass with
    /// gravity, plus the rotors' reflected inertia and the friction at the joints (whose
    /// velocities are the joints' own: the base has neither). The base's rows are the wrench
    /// it needs, `[f, n]` in its own frame.
    pub fn floating_inverse_dynamics(&mut self) -> Vec<Id> {
        let qdd = self.qdd();
        self.floating_torques(&qdd)
    }

    /// `h = C v + g + b`, the inverse dynamics at zero acceleration.
    pub fn floating_nonlinear(&mut self) -> Vec<Id> {
        let zeros = vec![self.graph.zero(); self.dof];
        self.floating_torques(&zeros)
    }

    /// The pass with gravity at the given accelerations, rotor inertia and friction added.
    fn floating_torques(&mut self, qdd: &[Id]) -> Vec<Id> {
        let qd = self.qd();
        let pass = self.floating_rnea(&qd, qdd, true);
        let extra = self.joint_extras(qdd);
        let g = &mut self.graph;
        pass.iter().zip(extra).map(|(&t, e)| g.add(t, e)).collect()
    }

    /// The rotors' `N^2 J_m qdd` and the friction `b(qd)` of each joint, projected onto the
    /// coordinates (zero on the base's).
    fn joint_extras(&mut self, qdd: &[Id]) -> Vec<Id> {
        let b = self.friction_at_joints();
        let (rotor, qdd) = (self.input.rotor.clone(), self.at_joints(qdd));
        let per_joint = self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..b.len())
                .map(|k| {
                    let spin = g.mul(qdd[k], rotor[k]);
                    g.add(spin, b[k])
                })
                .collect()
        });
        self.project(per_joint)
    }

    /// `g(q)`: the pass with gravity alone, the base's rows the wrench that holds it.
    pub fn floating_gravity(&mut self) -> Vec<Id> {
        let zeros = vec![self.graph.zero(); self.dof];
        self.floating_rnea(&zeros, &zeros, true)
    }

    /// `C(q, v) v`: the pass with the velocities alone.
    pub fn floating_coriolis(&mut self) -> Vec<Id> {
        let qd = self.qd();
        let zeros = vec![self.graph.zero(); self.dof];
        self.floating_rnea(&qd, &zeros, false)
    }

    /// The forward dynamics of a floating model, `qdd = M^-1 (tau - h)` for torque inputs
    /// `Var::Tau` (the base's wrench first), with `h` the inverse dynamics at zero acceleration
    /// (friction included) and M the composite-rigid-body one (rotors included).
    pub fn floating_forward_dynamics(&mut self) -> Vec<Id> {
        let h = self.floating_nonlinear();
        let m = self.floating_mass_matrix_crba();
        let topology = self.floating_topology();
        solve::forward_dynamics(&mut self.graph, &topology, &m, &h)
    }

    /// [`Model::floating_forward_dynamics`] by the articulated-body algorithm
    /// (`lagrange/articulated.rs`), without forming M: the root is the base body, whose articulated
    /// inertia is solved for its acceleration. Gravity is carried as every body's acceleration
    /// less `(0, g_base)`, which the base's linear acceleration gets back at the end. None with
    /// mimic joints (a joint's rate is then not its own coordinate).
    pub fn floating_forward_dynamics_aba(&mut self) -> Option<Vec<Id>> {
        let bodies = self.input.kinds.len();
        if bodies + BASE_COORDINATES != self.dof || self.input.coupling.iter().any(|&(_, m)| m != 1.0) {
            return None;
        }
        let base_pseudo = self.input.floating.clone().expect("a floating model (Model::floating)");
        let f = self.frames();
        let qd = self.qd();
        let rates = self.at_joints(&qd);
        let friction = self.friction_at_joints();
        let tau: Vec<Id> = (0..self.dof).map(|k| self.graph.var(Var::Tau(k as u8))).collect();
        let i = &self.input;
        let coordinates: Vec<usize> = i.coupling.iter().map(|&(c, _)| c).collect();
        let qdd = self.graph.in_mode(Mode::RECURSIVE, |g| {
            let root_velocity = spatial::Motion { w: [qd[3], qd[4], qd[5]], v: [qd[0], qd[1], qd[2]] };
            let out = articulated::outward(g, &i.kinds, &i.topology, &f.steps, &i.pseudo, &root_velocity, &rates);
            let torques: Vec<Id> = (0..bodies).map(|k| g.sub(tau[coordinates[k]], friction[k])).collect();
            let base = articulated::Inertia::rigid(g, &base_pseudo);
            let momentum = base.times(g, &root_velocity);
            let base_bias = cross_force(g, &root_velocity, &momentum);
            let root = Some((base, base_bias));
            let inward = articulated::inward(g, &i.kinds, &i.topology, &f.steps, &out, &i.rotor, &torques, root);
            // The base: I^A a = tau_base - p^A, in the coordinates' order ([f, n] rows, [v, w]
            // columns).
            let (ia, pa) = inward.root.as_ref().expect("a floating base's root");
            let m: Matrix = (0..BASE_COORDINATES)
                .map(|r| {
                    (0..BASE_COORDINATES)
                        .map(|c| match (r < 3, c < 3) {
                            (true, true) => ia.vv[r][c],
                            (true, false) => ia.wv[c - 3][r],
                            (false, true) => ia.wv[r - 3][c],
                            (false, false) => ia.ww[r - 3][c - 3],
                        })
                        .collect()
                })
                .collect();
            let rhs: Vec<Id> =
                (0..BASE_COORDINATES).map(|r| g.sub(tau[r], if r < 3 { pa.f[r] } else { pa.n[r - 3] })).collect();
            let x = solve::ldlt_solve(g, &Topology::chain(BASE_COORDINATES), &m, &rhs);
            let root = spatial::Motion { w: [x[3], x[4], x[5]], v: [x[0], x[1], x[2]] };
            let joints = articulated::accelerations(g, &i.kinds, &i.topology, &f.steps, &out, &inward, &root);
            // The base's own acceleration gets gravity back.
            let mut all: Vec<Id> = (0..3).map(|a| g.add(x[a], i.gravity[a])).collect();
            all.extend_from_slice(&x[3..]);
            all.resize(bodies + BASE_COORDINATES, g.zero());
            for (k, &c) in coordinates.iter().enumerate() {
                all[c] = joints[k];
            }
            all
        });
        Some(qdd)
    }

    /// The LTDL factorisation of a floating model's M (the composite-rigid-body one, rotors
    /// included), `M = L^T D L` along [`Model::floating_topology`] (the base's coordinates a
    /// chain at the tree's root), as `solve::ltdl_factor` lays it out: `1 / d_k` on the
    /// diagonal, `l_ki` below it at the ancestors, zeros elsewhere.
    pub fn floating_mass_matrix_factor(&mut self) -> Matrix {
        let m = self.floating_mass_matrix_crba();
        let topology = self.floating_topology();
        solve::ltdl_factor(&mut self.graph, &topology, &m)
    }

    /// `(dtau/dq, dtau/dv)` of a floating model, `[i][j]`, with q perturbed in its tangent
    /// space as Pinocchio's `computeRNEADerivatives` does, `q ⊕ δ = integrate(q, δ)`: the
    /// joints' columns and dtau/dv differentiate tau's graph. The base's position does not
    /// enter tau, so its three columns are zero; its orientation enters only through gravity
    /// in the base frame, `g_b = R^T g`, which a turn `δθ` of the base changes by `g_b x δθ`.
    /// Gravity enters the pass as the base's acceleration `-g_b`, so `dtau/dg_b` is minus M's
    /// linear base columns, and the turn's columns are `-M[.., 0..3] [g_b]x`.
    pub fn floating_inverse_dynamics_derivatives(&mut self) -> (Matrix, Matrix) {
        let tau = self.floating_inverse_dynamics();
        let (dq, dqd) = derivatives::jacobians(&mut self.graph, &tau);
        (self.floating_turn_columns(dq), dqd)
    }

    /// [`Model::floating_inverse_dynamics_derivatives`] with dtau/dv's joint columns
    /// `2 C + fv` from the composite C ([`Model::floating_coriolis_matrix_composite`]): with a
    /// Christoffel-consistent C, `d(C v)/dv = 2 C` wherever the base's velocities are not
    /// differentiated (they are not rates of coordinates), which is in every row of the joints'
    /// columns; the base's six columns are tau's graph differentiated. `None` with mimic joints.
    pub fn floating_inverse_dynamics_derivatives_composite(&mut self) -> Option<(Matrix, Matrix)> {
        let c = self.floating_coriolis_matrix_composite()?;
        let tau = self.floating_inverse_dynamics();
        let nv = self.dof;
        let dq = self
            .graph
            .in_mode(Mode::RECURSIVE, |g| tau.iter().map(|&t| (0..nv).map(|j| g.diff(t, j as u8)).collect()).collect());
        let mut dqd = self.velocity_jacobian(&c);
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            for (row, &t) in dqd.iter_mut().zip(&tau) {
                for (j, x) in row.iter_mut().enumerate().take(BASE_COORDINATES) {
                    *x = g.diff_qd(t, j as u8);
                }
            }
        });
        Some((self.floating_turn_columns(dq), dqd))
    }

    /// dtau/dq with the base's orientation columns (3..6) set to `-M[.., 0..3] [g_b]x`: see
    /// [`Model::floating_inverse_dynamics_derivatives`].
    fn floating_turn_columns(&mut self, mut dq: Matrix) -> Matrix {
        let m = self.floating_mass_matrix_crba();
        let gravity = self.input.gravity;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            for (i, row) in dq.iter_mut().enumerate() {
                for a in 0..3 {
                    // ([g_b]x)_{k a} = eps_{k b a} g_b: column a of the cross-product matrix.
                    let terms: Vec<(Id, f64)> = (0..3)
                        .filter_map(|k| {
                            let (b, sign) = match (k, a) {
                                (0, 1) => (2, -1.0),
                                (0, 2) => (1, 1.0),
                                (1, 0) => (2, 1.0),
                                (1, 2) => (0, -1.0),
                                (2, 0) => (1, -1.0),
                                (2, 1) => (0, 1.0),
                                _ => return None,
                            };
                            Some((g.mul(m[i][k], gravity[b]), -sign))
                        })
                        .collect();
                    row[3 + a] = g.linear(terms, 0.0);
                }
            }
        });
        dq
    }

    /// C(q, v) of a floating model from composites (`coriolis::floating_coriolis_matrix`,
    /// the base a six-axis body at the root), the same C as [`Model::coriolis_matrix_twists`]
    /// in O(N^2). `None` with mimic joints, whose coupling it does not carry.
    pub fn floating_coriolis_matrix_composite(&mut self) -> Option<Matrix> {
        let independent =
            self.input.coupling.iter().enumerate().all(|(k, &(c, m))| c == k + BASE_COORDINATES && m == 1.0);
        if !independent {
            return None;
        }
        let base = self.input.floating.clone().expect("a floating model (Model::floating)");
        let (f, qd) = (self.frames(), self.qd());
        let i = &self.input;
        Some(super::coriolis::floating_coriolis_matrix(
            &mut self.graph,
            &i.kinds,
            &i.topology,
            &f.steps,
            &i.pseudo,
            &base,
            &qd,
        ))
    }

    /// C(q, v), `[i][j]`, with `C v` the Coriolis and centrifugal terms and `Ṁ - 2 C`
    /// skew-symmetric: the Christoffel-consistent C, in Echeandia and Wensing's form (as
    /// Pinocchio's `computeCoriolisMatrix`), on a floating or a fixed base:
    /// `C = sum_k J_k^T (I_k J̇_k + B'_k J_k)` over the bodies (a floating base's included),
    /// with `J_k` the body's twist per coordinate in its own frame (which depends on the joint
    /// angles alone, so `J̇_k` is its rate) and, in the body frame,
    /// `B'(v) u = (I (v x u) + v x* (I u) + u x* (I v)) / 2`. The reflected rotor inertias are
    /// constant in D, so they add nothing.
    pub fn coriolis_matrix_twists(&mut self) -> Matrix {
        let base_pseudo = self.input.floating.clone();
        let floating = base_pseudo.is_some();
        let f = self.frames();
        let qd = self.qd();
        let i = &self.input;
        let (n, nv) = (i.kinds.len(), self.dof);
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let zero = g.zero();
            let none = spatial::Motion { w: [zero; 3], v: [zero; 3] };
            // A fixed base does not move: its twist is zero for every coordinate.
            let axes = spatial::base_axes(g);
            let base: Vec<spatial::Motion> =
                (0..nv).map(|c| if floating && c < BASE_COORDINATES { axes[c] } else { none }).collect();
            // Each body's twist per unit coordinate velocity, in its frame; the base's first.
            let mut columns: Vec<Vec<spatial::Motion>> = vec![base];
            for k in 0..n {
                let parent = i.topology.parent(k).map_or(0, |p| p + 1);
                let mut own: Vec<spatial::Motion> =
                    (0..nv).map(|c| spatial::motion_to_child(g, &f.steps[k], &columns[parent][c])).collect();
                let (c, multiplier) = i.coupling[k];
                let axis = spatial::axis(g, i.kinds[k]);
                let u = &mut own[c];
                for a in 0..3 {
                    u.w[a] = g.linear([(u.w[a], 1.0), (axis.w[a], multiplier)], 0.0);
                    u.v[a] = g.linear([(u.v[a], 1.0), (axis.v[a], multiplier)], 0.0);
                }
                columns.push(own);
            }
            let pseudos: Vec<Option<&SSym>> =
                std::iter::once(base_pseudo.as_ref()).chain(i.pseudo.iter().map(Some)).collect();
            let mut c_matrix = vec![vec![zero; nv]; nv];
            for (body, us) in columns.iter().enumerate() {
                // A fixed base is not a body of the sum.
                let Some(inertia) = pseudos[body] else { continue };
                let scale = |g: &mut Graph, m: &spatial::Motion, x: Id| spatial::Motion {
                    w: m.w.map(|e| g.mul(e, x)),
                    v: m.v.map(|e| g.mul(e, x)),
                };
                let mut v = none;
                for (c, u) in us.iter().enumerate() {
                    let part = scale(g, u, qd[c]);
                    v = spatial::Motion { w: add(g, &v.w, &part.w), v: add(g, &v.v, &part.v) };
                }
                let iv = spatial::momentum(g, inertia, &v);
                let forces: Vec<spatial::Force> = us
                    .iter()
                    .map(|u| {
                        let rate = spatial::Motion { w: u.w.map(|e| g.rate(e)), v: u.v.map(|e| g.rate(e)) };
                        let vu = spatial::cross_motion(g, &v, u);
                        let a = spatial::momentum(g, inertia, &rate);
                        let b = spatial::momentum(g, inertia, &vu);
                        let iu = spatial::momentum(g, inertia, u);
                        let c = spatial::cross_force(g, &v, &iu);
                        let d = spatial::cross_force(g, u, &iv);
                        let bc = spatial::add_forces(g, &b, &c);
                        let half = spatial::add_forces(g, &bc, &d);
                        spatial::Force {
                            f: std::array::from_fn(|e| g.linear([(a.f[e], 1.0), (half.f[e], 0.5)], 0.0)),
                            n: std::array::from_fn(|e| g.linear([(a.n[e], 1.0), (half.n[e], 0.5)], 0.0)),
                        }
                    })
                    .collect();
                for (r, ur) in us.iter().enumerate() {
                    if *ur == none {
                        continue;
                    }
                    for (col, force) in forces.iter().enumerate() {
                        let p = spatial::power(g, ur, force);
                        c_matrix[r][col] = g.add(c_matrix[r][col], p);
                    }
                }
            }
            c_matrix
        })
    }

    /// `sum_i J_i^T w_i` for the wrenches `w_i = [f, n]` (`Var::Wrench(i, ..)`) on the named
    /// frames, in world axes at each frame's origin (Pinocchio's `fext` in LOCAL_WORLD_ALIGNED).
    fn floating_external_torques(&mut self) -> Vec<Id> {
        let jacobians = self.floating_frame_jacobians();
        let nv = self.dof;
        let w: Vec<[Id; 6]> = (0..jacobians.len())
            .map(|f| std::array::from_fn(|k| self.graph.var(Var::Wrench(f as u8, k as u8))))
            .collect();
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..nv)
                .map(|c| {
                    let terms: Vec<Id> = jacobians
                        .iter()
                        .zip(&w)
                        .flat_map(|(j, w)| (0..6).map(move |r| (j[r][c], w[r])))
                        .map(|(a, b)| g.mul(a, b))
                        .collect();
                    g.sum(terms)
                })
                .collect()
        })
    }

    /// The floating inverse dynamics with wrenches from the environment on the frames:
    /// `tau - sum_i J_i^T w_i`.
    pub fn floating_inverse_dynamics_external(&mut self) -> Vec<Id> {
        let (tau, ext) = (self.floating_inverse_dynamics(), self.floating_external_torques());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            tau.iter().zip(&ext).map(|(&t, &e)| g.linear([(t, 1.0), (e, -1.0)], 0.0)).collect()
        })
    }

    /// The floating forward dynamics at `tau + sum_i J_i^T w_i`.
    pub fn floating_forward_dynamics_external(&mut self) -> Vec<Id> {
        let (a, ext) = (self.floating_forward_dynamics(), self.floating_external_torques());
        self.shifted_torques(&a, &ext)
    }

    /// [`Model::floating_forward_dynamics_aba`] at `tau + sum_i J_i^T w_i`.
    pub fn floating_forward_dynamics_external_aba(&mut self) -> Option<Vec<Id>> {
        let a = self.floating_forward_dynamics_aba()?;
        let ext = self.floating_external_torques();
        Some(self.shifted_torques(&a, &ext))
    }

    /// The kinetic energy of a floating model, `v^T M v / 2` (base velocity first).
    pub fn floating_kinetic_energy(&mut self) -> Id {
        let qd = self.qd();
        let m = self.floating_mass_matrix_crba();
        super::mass::kinetic_energy(&mut self.graph, &m, &qd)
    }

    /// The potential energy of a floating model with its base frame's origin at the world's:
    /// `-sum_k m_k g_base . c_k`, the base body's included, over the base-frame gravity
    /// `Var::Gravity` and the centres of mass in the base frame. The world's potential adds
    /// `-m_total g . x` for the base at `x`.
    pub fn floating_potential_energy(&mut self) -> Id {
        let joints = self.potential_energy();
        let base = self.input.floating.clone().expect("a floating model (Model::floating)").0;
        let gravity = self.input.gravity;
        self.graph.in_mode(Mode::CANONICAL, |g| {
            let mut terms = vec![(joints, 1.0)];
            for a in 0..3 {
                let t = g.mul(base[a][3], gravity[a]);
                terms.push((t, -1.0));
            }
            g.linear(terms, 0.0)
        })
    }

    /// The potential energy in the world, `-sum_k m_k g . p_k` over the bodies' centres of
    /// mass `p_k`: [`Model::floating_potential_energy`] plus `-m_total g . x` for the base's
    /// position `x = Var::Q(0..3)` and the world's gravity `g` ([`Description::world_gravity`]).
    pub fn floating_potential_energy_world(&mut self) -> Id {
        let world_gravity = self.description.world_gravity.expect("a floating model (Model::floating)");
        let relative = self.floating_potential_energy();
        let pseudo = self.input.floating.clone().expect("a floating model (Model::floating)").0;
        let masses: Vec<Id> =
            std::iter::once(pseudo[3][3]).chain(self.input.pseudo.iter().map(|p| p.0[3][3])).collect();
        let x: Vec<Id> = (0..3).map(|k| self.graph.var(Var::Q(k as u8))).collect();
        self.graph.in_mode(Mode::CANONICAL, |g| {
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
    }

    /// M(q) of a floating model by the composite-rigid-body recursion: the joints' block as for
    /// a fixed base; each joint's column of the base rows, its unit momentum carried down to
    /// the base frame (`[f, n]`, the base's velocity pairing with it by power); the base block,
    /// the momenta of the whole robot's composite inertia moving with each unit base velocity.
    /// Exactly symmetric. The rotors' reflected inertia on the joints' diagonal, as Pinocchio's
    /// `armature` (none in a URDF).
    pub fn floating_mass_matrix_crba(&mut self) -> Matrix {
        let base_pseudo = self.input.floating.clone().expect("a floating model (Model::floating)");
        let f = self.frames();
        let i = &self.input;
        let nv = self.dof;
        let d = self.graph.in_mode(Mode::RECURSIVE, |g| {
            let composite = super::mass::composites(g, &i.topology, &f.steps, &i.pseudo);
            let (joints, at_roots) =
                super::mass::carried_momenta(g, &i.kinds, &i.topology, &f.steps, &composite, &i.rotor);
            // Across each root joint's step into the base frame.
            let base_rows: Vec<[Id; BASE_COORDINATES]> = at_roots
                .iter()
                .map(|(root, momentum)| {
                    let at = force_to_parent(g, &f.steps[*root], momentum);
                    [at.f[0], at.f[1], at.f[2], at.n[0], at.n[1], at.n[2]]
                })
                .collect();
            let whole = whole_robot(g, &i.topology, &f.steps, &composite, &base_pseudo, &i.pseudo);
            let zero = g.zero();
            let block: Vec<[Id; BASE_COORDINATES]> = spatial::base_axes(g)
                .iter()
                .map(|unit| {
                    let m = spatial::momentum(g, &whole, unit);
                    [m.f[0], m.f[1], m.f[2], m.n[0], m.n[1], m.n[2]]
                })
                .collect();
            let mut d = vec![vec![zero; nv]; nv];
            for r in 0..BASE_COORDINATES {
                for c in r..BASE_COORDINATES {
                    // Column c's momentum, row r: the upper triangle, mirrored.
                    d[r][c] = block[c][r];
                    d[c][r] = block[c][r];
                }
            }
            (d, joints, base_rows)
        });
        let (mut d, joints, base_rows) = d;
        // The joints' coordinates: project the per-body block and the base rows.
        let joints = self.project_matrix_from(joints, BASE_COORDINATES);
        for (a, row) in joints.into_iter().enumerate() {
            for (b, v) in row.into_iter().enumerate() {
                d[BASE_COORDINATES + a][BASE_COORDINATES + b] = v;
            }
        }
        for r in 0..BASE_COORDINATES {
            let column: Vec<Id> = base_rows.iter().map(|row| row[r]).collect();
            let projected = self.project(column);
            for c in BASE_COORDINATES..nv {
                d[r][c] = projected[c];
                d[c][r] = projected[c];
            }
        }
        d
    }

    /// The base's orientation R (base to world) as the inputs `Var::Rotation`, `[row][col]`.
    pub(super) fn rotation(&mut self) -> [[Id; 3]; 3] {
        std::array::from_fn(|r| std::array::from_fn(|c| self.graph.var(Var::Rotation((3 * r + c) as u8))))
    }

    /// `R x`, in the graph's current mode.
    pub(super) fn to_world(g: &mut Graph, r: &[[Id; 3]; 3], x: &V3) -> V3 {
        std::array::from_fn(|a| {
            let terms: Vec<Id> = (0..3).map(|b| g.mul(r[a][b], x[b])).collect();
            g.sum(terms)
        })
    }

    /// Each named frame's pose in the world, `[frame]` of `[row][col]`: `[R R_f, x + R p_f]` for
    /// the frame's pose `(R_f, p_f)` in the base frame.
    pub fn floating_frame_poses(&mut self) -> Vec<super::kinematics::SMat> {
        let poses = self.frame_poses();
        let r = self.rotation();
        let x: V3 = std::array::from_fn(|a| self.graph.var(Var::Q(a as u8)));
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            poses
                .iter()
                .map(|t| {
                    let mut out = *t;
                    for col in 0..4 {
                        let v: V3 = [t[0][col], t[1][col], t[2][col]];
                        let w = Self::to_world(g, &r, &v);
                        for row in 0..3 {
                            out[row][col] = if col == 3 { g.add(w[row], x[row]) } else { w[row] };
                        }
                    }
                    out
                })
                .collect()
        })
    }

    /// Each named frame's Jacobian at its origin, `[frame]` of `[row][coordinate]`, rows
    /// `[v, w]` in world axes (Pinocchio's LOCAL_WORLD_ALIGNED): the frame's origin moves
    /// with `R (v + w x p + J_v qd)` and turns with `R (w + J_w qd)`, for its origin p and its
    /// Jacobian J in the base frame.
    pub fn floating_frame_jacobians(&mut self) -> Vec<Matrix> {
        let (poses, jacobians) = (self.frame_poses(), self.frame_jacobians());
        let r = self.rotation();
        let nv = self.dof;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            poses
                .iter()
                .zip(&jacobians)
                .map(|(t, j)| {
                    let p: V3 = [t[0][3], t[1][3], t[2][3]];
                    let axes = spatial::base_axes(g);
                    let columns: Vec<[Id; 6]> = (0..nv)
                        .map(|c| {
                            // A base axis moves the frame's origin by `v + w x p`.
                            let (lin, ang): (V3, V3) = match axes.get(c) {
                                Some(e) => {
                                    let wp = cross(g, &e.w, &p);
                                    (add(g, &e.v, &wp), e.w)
                                }
                                None => ([j[0][c], j[1][c], j[2][c]], [j[3][c], j[4][c], j[5][c]]),
                            };
                            let (l, a) = (Self::to_world(g, &r, &lin), Self::to_world(g, &r, &ang));
                            [l[0], l[1], l[2], a[0], a[1], a[2]]
                        })
                        .collect();
                    (0..6).map(|row| columns.iter().map(|col| col[row]).collect()).collect()
                })
                .collect()
        })
    }

    /// Each named frame's classical acceleration at zero acceleration, `[frame]` of
    /// `[a, dw]` (`J̇ qd`, Pinocchio's `getFrameClassicalAcceleration` in LOCAL_WORLD_ALIGNED
    /// at a = 0): in base axes on a fixed base, `[p̈, ẇ_rel]`; on a floating base in world axes,
    /// with `u = v + w x p + ṗ` the origin's velocity in base axes, `R (w x u + w x ṗ + p̈)` and
    /// `R (w x w_rel + ẇ_rel)`. Here p is the frame's origin in the base frame, and ṗ, p̈, w_rel
    /// and ẇ_rel its motion relative to the base at the joints' rates (the second rates at zero
    /// joint acceleration).
    pub fn frame_drifts(&mut self) -> Vec<Vec<Id>> {
        let (poses, jacobians) = (self.frame_poses(), self.frame_jacobians());
        let qd = self.qd();
        let floating = self.is_floating();
        let first = if floating { BASE_COORDINATES } else { 0 };
        let r = if floating {
            self.rotation()
        } else {
            let (zero, one) = (self.graph.zero(), self.graph.one());
            std::array::from_fn(|a| std::array::from_fn(|b| if a == b { one } else { zero }))
        };
        let nv = self.dof;
        let mut out = Vec::new();
        for (t, j) in poses.iter().zip(&jacobians) {
            let p: V3 = [t[0][3], t[1][3], t[2][3]];
            // The relative motion: J qd over the joints' columns, then its rate.
            let rel: [Id; 6] = self.graph.in_mode(Mode::RECURSIVE, |g| {
                std::array::from_fn(|row| {
                    let terms: Vec<Id> = (first..nv).map(|c| g.mul(j[row][c], qd[c])).collect();
                    g.sum(terms)
                })
            });
            let rates: [Id; 6] = std::array::from_fn(|row| self.graph.rate(rel[row]));
            let drift = self.graph.in_mode(Mode::RECURSIVE, |g| {
                let zero = g.zero();
                let (v, w): (V3, V3) =
                    if floating { ([qd[0], qd[1], qd[2]], [qd[3], qd[4], qd[5]]) } else { ([zero; 3], [zero; 3]) };
                let (pd, w_rel): (V3, V3) = ([rel[0], rel[1], rel[2]], [rel[3], rel[4], rel[5]]);
                let (pdd, dw_rel): (V3, V3) = ([rates[0], rates[1], rates[2]], [rates[3], rates[4], rates[5]]);
                let wp = cross(g, &w, &p);
                let vw = add(g, &v, &wp);
                let u = add(g, &vw, &pd);
                let wu = cross(g, &w, &u);
                let wpd = cross(g, &w, &pd);
                let both = add(g, &wu, &wpd);
                let lin = add(g, &both, &pdd);
                let ww = cross(g, &w, &w_rel);
                let ang = add(g, &ww, &dw_rel);
                let (l, a) = (Self::to_world(g, &r, &lin), Self::to_world(g, &r, &ang));
                vec![l[0], l[1], l[2], a[0], a[1], a[2]]
            });
            out.push(drift);
        }
        out
    }

    /// `G^T a G` of a per-body matrix onto the joints' coordinates (those from `first` on).
    fn project_matrix_from(&mut self, a: Matrix, first: usize) -> Matrix {
        let full = self.project_matrix(a);
        full.into_iter().skip(first).map(|row| row.into_iter().skip(first).collect()).collect()
    }
}
