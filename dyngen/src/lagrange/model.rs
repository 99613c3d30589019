//! The model's constructors and the helpers its stages share: the coordinates' rates, the
//! projection of per-joint values onto the coordinates, the Newton-Euler pass.

use super::input::{numeric_input, runtime_input, standard_parameters};
use super::kinematics::SSym;
use super::root::{FREE_FLYER_NV, Root};
use super::types::{Description, Matrix, Tensor};
use super::{Built, Model, mass, newton_euler, pseudo_inertia, regressor, spatial, symbolic};
use crate::robot::{Robot, Topology};
use crate::sym::{Graph, Id, Mode, Var};

impl Model {
    /// The model of a robot, with nothing built yet. Every value is a number: this is the
    /// model that is emitted.
    pub fn new(robot: &Robot) -> Model {
        let mut graph = Graph::new(robot.independent().map(|j| j.angle_offset).collect());
        let input = numeric_input(&mut graph, robot);
        let description = Description::of(robot);
        let mut runtime_graph = Graph::new(robot.independent().map(|j| j.angle_offset).collect());
        let runtime_input = runtime_input(&mut runtime_graph, robot, regressor::Layout::new(robot, false));
        let runtime = Model {
            graph: runtime_graph,
            dof: robot.dof(),
            description: description.clone(),
            input: runtime_input,
            built: Built::default(),
            runtime: None,
        };
        Model { graph, dof: robot.dof(), description, input, built: Built::default(), runtime: Some(Box::new(runtime)) }
    }

    /// The robot on a floating base, its root a free flyer (`lagrange/root.rs`): `dof` is then
    /// `6 + DOF`, the base body is the URDF's root link with the links welded to it
    /// ([`Robot::base_inertial`]), and gravity is an input in the base frame.
    pub fn floating(robot: &Robot) -> Model {
        let mut model = Model::floating_with(robot, false);
        model.runtime = Some(Box::new(Model::floating_with(robot, true)));
        model
    }

    /// [`Model::floating`] without its runtime model, with every inertial and actuator value a
    /// number, or (`runtime`) its standard parameter's symbol, the base body's included.
    fn floating_with(robot: &Robot, runtime: bool) -> Model {
        let layout = regressor::Layout::new(robot, true);
        let mut offsets = vec![0.0; FREE_FLYER_NV];
        offsets.extend(robot.independent().map(|j| j.angle_offset));
        let mut graph = Graph::new(offsets);
        let mut input =
            if runtime { runtime_input(&mut graph, robot, layout) } else { numeric_input(&mut graph, robot) };
        // The joints' motions read their coordinates after the root's.
        input.coupling = input.coupling.iter().map(|&(c, m)| (c + FREE_FLYER_NV, m)).collect();
        input.gravity = std::array::from_fn(|k| graph.var(Var::Gravity(k as u8)));
        let b = robot.base_inertial;
        let body = if runtime {
            regressor::symbolic_base(&mut graph)
        } else {
            SSym::constant(&mut graph, &pseudo_inertia(b.mass, &b.com, &b.inertia))
        };
        input.root = Root::FreeFlyer { body };
        let description = Description {
            world_gravity: Some(robot.gravity),
            standard: standard_parameters(robot, layout),
            ..Description::of(robot)
        };
        Model { graph, dof: robot.dof() + FREE_FLYER_NV, description, input, built: Built::default(), runtime: None }
    }

    /// The model a robot is emitted from: [`Model::floating`] when its base floats
    /// ([`Robot::floating_base`]), else [`Model::new`], its dynamics on the grouped inertias
    /// (`lagrange/grouping.rs`).
    pub fn of(robot: &Robot) -> Model {
        let mut model = if robot.floating_base { Model::floating(robot) } else { Model::new(robot) };
        model.group_inertias(robot);
        model
    }

    /// Whether the base floats: the root is a free flyer ([`Model::floating`]).
    pub fn is_floating(&self) -> bool {
        self.input.root.moves()
    }

    /// A floating base's body ([`Model::floating`]).
    pub(super) fn base_body(&self) -> SSym {
        self.input.root.body().cloned().expect("a floating model (Model::floating)")
    }

    /// The number of position coordinates: the joints', and the root's (a free flyer's seven,
    /// its orientation a unit quaternion).
    pub fn nq(&self) -> usize {
        self.dof - self.root_nv() + self.input.root.nq()
    }

    /// The root's velocity coordinates, at the head of the coordinates.
    pub(super) fn root_nv(&self) -> usize {
        self.input.root.nv()
    }

    /// The model with the standard parameters as symbols, whose outputs the `*_with` functions
    /// are emitted from.
    pub fn runtime(&mut self) -> &mut Model {
        self.runtime.as_deref_mut().expect("a numeric model has a runtime model")
    }

    /// The model with the robot file's named parameters kept as symbols (`Var::Param(k)` for
    /// the k-th), for reading the equations in symbols. A number written as a number stays a
    /// number. `None` for a robot that is not a DH table (a URDF has no parameters).
    pub fn symbolic(robot: &Robot) -> Option<Model> {
        let mut graph = Graph::new(robot.independent().map(|j| j.angle_offset).collect());
        let params: Vec<Id> = (0..robot.parameters.len()).map(|k| graph.var(Var::Param(k as u16))).collect();
        let input = symbolic::input(&mut graph, robot, &params)?;
        let mut description = Description::of(robot);
        description.symbolic = true;
        Some(Model { graph, dof: robot.dof(), description, input, built: Built::default(), runtime: None })
    }

    /// A symbolic model's motor coefficients `[R / (N K_T), N K_E]` per joint, as expressions
    /// of the file's parameters, when every joint has a DC motor; None in a numeric model.
    pub fn voltage_coefficients(&self) -> Option<&[[Id; 2]]> {
        self.input.voltage.as_deref()
    }

    /// Each link's pseudo-inertia `J_i = ∫ r r^T dm` in its own link frame (the DH frame i, a
    /// URDF child link's frame), `[row][col]`: numbers, or in a symbolic model expressions of
    /// the file's parameters. Indexed by body (a mimic joint's link included).
    pub fn pseudo_inertias(&self) -> Vec<[[Id; 4]; 4]> {
        self.input.link_pseudo.iter().map(|j| j.0).collect()
    }

    /// Which joint each joint hangs from.
    pub fn topology(&self) -> &Topology {
        &self.input.topology
    }

    /// The coordinates of mirrored limbs, paired ([`Topology::mirrored`] over joints of one
    /// kind), as the graph numbers them (a floating base's joints after its six): the lanes the
    /// emitter may compute two at a time. A mimic joint pairs through its coordinate; pairs
    /// that would share a coordinate are dropped.
    pub fn mirrored_coordinates(&self) -> Vec<(u8, u8)> {
        let (kinds, coupling) = (&self.input.kinds, &self.input.coupling);
        let mut pairs: Vec<(u8, u8)> = self
            .input
            .topology
            .mirrored(|a, b| kinds[a] == kinds[b])
            .into_iter()
            .map(|(a, b)| (coupling[a].0 as u8, coupling[b].0 as u8))
            .filter(|(a, b)| a != b)
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        let mut seen = std::collections::BTreeMap::new();
        for &(a, b) in &pairs {
            *seen.entry(a).or_insert(0) += 1;
            *seen.entry(b).or_insert(0) += 1;
        }
        pairs.retain(|(a, b)| seen[a] == 1 && seen[b] == 1);
        pairs
    }

    pub(super) fn qd(&mut self) -> Vec<Id> {
        (0..self.dof).map(|j| self.graph.var(Var::Qd(j as u8))).collect()
    }

    pub(super) fn qdd(&mut self) -> Vec<Id> {
        (0..self.dof).map(|j| self.graph.var(Var::Qdd(j as u8))).collect()
    }

    /// Whether D is factored from the leaves (LTDL, on a tree without mimic joints) rather than
    /// by LDL^T, for the forms' names.
    pub fn factored_from_leaves(&self) -> bool {
        !self.coordinate_topology().is_chain()
    }

    /// The pattern D's factorisation may rely on: the tree's, or on coupled coordinates none
    /// (a dense LDL^T).
    pub fn coordinate_topology(&self) -> Topology {
        if self.coupled() {
            return Topology::chain(self.dof);
        }
        // The root's coordinates a chain at the root, each joint below its parent's
        // coordinate or the root's last.
        let (joints, nv) = (&self.input.topology, self.root_nv());
        let mut parents: Vec<Option<usize>> = (0..nv).map(|k| k.checked_sub(1)).collect();
        parents.extend((0..joints.len()).map(|k| joints.parent(k).map(|p| p + nv).or(nv.checked_sub(1))));
        Topology::new(parents)
    }

    /// Whether some joint is a mimic joint: then the bodies outnumber the coordinates, and
    /// what the stages compute per body is projected onto the coordinates.
    /// Where the standard parameters sit.
    pub fn layout(&self) -> regressor::Layout {
        regressor::Layout { floating: self.is_floating(), joints: self.input.kinds.len() }
    }

    pub(super) fn coupled(&self) -> bool {
        let nv = self.root_nv();
        self.input.coupling.len() + nv != self.dof
            || self.input.coupling.iter().enumerate().any(|(k, &(c, m))| c != k + nv || m != 1.0)
    }

    /// The joints' rates from the coordinates' (`G v`, with G the coupling's matrix).
    pub(super) fn at_joints(&mut self, v: &[Id]) -> Vec<Id> {
        if !self.coupled() {
            return v[self.root_nv()..].to_vec();
        }
        let coupling = self.input.coupling.clone();
        coupling.iter().map(|&(c, k)| if k == 1.0 { v[c] } else { self.graph.scale(v[c], k) }).collect()
    }

    /// Each joint's spring as `(stiffness, q - q_ref)` over its own coordinate, where it has one
    /// (a spring never sits on a mimic joint: the readers refuse it).
    pub(super) fn spring_stretches(&mut self) -> Vec<Option<(Id, Id)>> {
        let (nv, coupled) = (self.root_nv(), self.coupled());
        let (springs, coupling) = (self.input.springs.clone(), self.input.coupling.clone());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            springs
                .iter()
                .enumerate()
                .map(|(k, s)| {
                    let (stiffness, reference) = (*s)?;
                    let c = if coupled { coupling[k].0 } else { nv + k };
                    let q = g.var(Var::Q(c as u8));
                    Some((stiffness, g.sub(q, reference)))
                })
                .collect()
        })
    }

    /// The coordinates' share of per-joint forces (`G^T f`): each mimic joint's adds to its
    /// primary's, times the multiplier (virtual work).
    pub(super) fn project(&mut self, f: Vec<Id>) -> Vec<Id> {
        if !self.coupled() {
            let mut out = vec![self.graph.zero(); self.root_nv()];
            out.extend(f);
            return out;
        }
        let (n, coupling) = (self.dof, self.input.coupling.clone());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..n)
                .map(|c| {
                    let terms: Vec<(Id, f64)> =
                        coupling.iter().zip(&f).filter(|((k, _), _)| *k == c).map(|((_, m), &x)| (x, *m)).collect();
                    g.linear(terms, 0.0)
                })
                .collect()
        })
    }

    /// `G^T a G` of a per-joint matrix onto the joints' coordinates (the root's left out),
    /// exactly symmetric when `a` is: the lower triangle then mirrors the upper.
    pub(super) fn project_matrix(&mut self, a: Matrix) -> Matrix {
        if !self.coupled() {
            return a;
        }
        let nv = self.root_nv();
        let rows: Vec<Vec<Id>> = (0..a.len()).map(|r| a.iter().map(|row| row[r]).collect()).collect();
        let cols: Vec<Vec<Id>> = rows.into_iter().map(|col| self.project(col)).collect();
        // cols[j][c] = (G^T a)[c][j]; project each row of that.
        let n = self.dof;
        let half: Vec<Vec<Id>> = (0..n).map(|c| cols.iter().map(|col| col[c]).collect()).collect();
        let mut out: Matrix = half.into_iter().map(|row| self.project(row)).collect();
        let symmetric = (0..a.len()).all(|i| (0..i).all(|j| a[i][j] == a[j][i]));
        if symmetric {
            for i in 0..n {
                for j in 0..i {
                    out[i][j] = out[j][i];
                }
            }
        }
        out.into_iter().skip(nv).map(|row| row.into_iter().skip(nv).collect()).collect()
    }

    /// The joints' block of a symmetric matrix over the coordinates, with a moving root's
    /// rows and columns ([`mass::RootRows`]): the root's block mirrored from its upper
    /// triangle, its rows against the joints projected onto their coordinates.
    pub(super) fn with_root_rows(&mut self, joints: Matrix, root: Option<mass::RootRows>) -> Matrix {
        let Some(root) = root else { return joints };
        let (nv, n) = (self.root_nv(), self.dof);
        let mut d = vec![vec![self.graph.zero(); n]; n];
        for r in 0..nv {
            for c in r..nv {
                d[r][c] = root.block[c][r];
                d[c][r] = root.block[c][r];
            }
        }
        for (a, row) in joints.into_iter().enumerate() {
            for (b, v) in row.into_iter().enumerate() {
                d[nv + a][nv + b] = v;
            }
        }
        for r in 0..nv {
            let column: Vec<Id> = root.joints.iter().map(|row| row[r]).collect();
            let projected = self.project(column);
            for c in nv..n {
                d[r][c] = projected[c];
                d[c][r] = projected[c];
            }
        }
        d
    }

    /// `J G`: a per-joint Jacobian's columns summed onto the coordinates.
    pub(super) fn project_columns(&mut self, j: Matrix) -> Matrix {
        j.into_iter().map(|row| self.project(row)).collect()
    }

    /// The Christoffel symbols of the coordinates, `c_kij = sum G_ak G_bi G_cj c_abc`.
    pub(super) fn project_tensor(&mut self, t: Tensor) -> Tensor {
        if !self.coupled() {
            return t;
        }
        let n = self.dof;
        // Project the last two indices of each plane, then the first across planes.
        let planes: Vec<Matrix> = t.into_iter().map(|plane| self.project_matrix(plane)).collect();
        let mut out = vec![vec![vec![self.graph.zero(); n]; n]; n];
        for i in 0..n {
            for j in 0..n {
                let column: Vec<Id> = planes.iter().map(|p| p[i][j]).collect();
                for (k, v) in self.project(column).into_iter().enumerate() {
                    out[k][i][j] = v;
                }
            }
        }
        out
    }

    /// `dtau/dqd` from a Coriolis matrix `c` built on the Christoffel symbols: the velocity
    /// terms `h_k = sum_ij c_kij qd_i qd_j` are quadratic in qd with `c_kij = c_kji`, so
    /// `dh_k/dqd_j = 2 sum_i c_kij qd_i = 2 C_kj`; friction adds its diagonal `db_k/dqd_k`
    /// (b_k depends on qd_k alone): the viscous coefficients (summed as m^2 fv over the joints
    /// that move with a coordinate), and the smooth Coulomb form's slope.
    pub fn velocity_jacobian(&mut self, c: &Matrix) -> Matrix {
        let friction = self.friction();
        let viscous: Vec<Id> = self
            .graph
            .in_mode(Mode::RECURSIVE, |g| friction.iter().enumerate().map(|(k, &b)| g.diff_qd(b, k as u8)).collect());
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..c.len())
                .map(|k| {
                    (0..c.len())
                        .map(|j| {
                            let twice = g.scale(c[k][j], 2.0);
                            if k == j { g.add(twice, viscous[k]) } else { twice }
                        })
                        .collect()
                })
                .collect()
        })
    }

    /// `roots` with each torque `tau_j` replaced by `tau_j + extra_j`.
    pub(super) fn shifted_torques(&mut self, roots: &[Id], extra: &[Id]) -> Vec<Id> {
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let shifted: Vec<Id> = extra
                .iter()
                .enumerate()
                .map(|(j, &e)| {
                    let tau = g.var(Var::Tau(j as u8));
                    g.add(tau, e)
                })
                .collect();
            g.substitute(roots, |v| match v {
                Var::Tau(j) => Some(shifted[usize::from(j)]),
                _ => None,
            })
        })
    }

    /// A Newton-Euler pass (no rotor inertia, no friction) for the given velocity and
    /// acceleration expressions, with gravity or without.
    /// What each stage of [`Model::inverse_dynamics`]'s Newton-Euler pass computes, in order:
    /// the joints' transforms (sines and cosines included), the bodies' angular velocities,
    /// their accelerations (angular, linear, and Khalil and Kleinfinger's U), and the wrenches
    /// each joint carries. The rest of τ is the projection on the joint axes, with the rotors
    /// and friction. The values are the nodes τ is built of, so that counting what each stage
    /// adds (`emit::inverse_dynamics_stages`) shares out τ's operations.
    pub fn inverse_dynamics_stages(&mut self) -> Vec<(&'static str, Vec<Id>)> {
        let f = self.frames();
        let (qd, qdd) = (self.qd(), self.qdd());
        let (qd, qdd) = (self.at_joints(&qd), self.at_joints(&qdd));
        let gravity = Some(self.input.gravity);
        let i = &self.input;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let motions = newton_euler::motions(g, &i.kinds, &i.topology, &f.steps, gravity, &qd, &qdd);
            let wrenches = newton_euler::subtree_wrenches(g, &i.topology, &f.steps, &i.pseudo, &motions);
            let steps: Vec<Id> = f.steps.iter().flatten().flatten().copied().collect();
            let velocities: Vec<Id> = motions.iter().flat_map(|m| m.w).collect();
            let accelerations: Vec<Id> =
                motions.iter().flat_map(|m| m.dw.into_iter().chain(m.a).chain(m.u.into_iter().flatten())).collect();
            let forces: Vec<Id> = wrenches.iter().flat_map(|w| w.f.into_iter().chain(w.n)).collect();
            vec![
                ("kinematics", steps),
                ("velocities", velocities),
                ("accelerations", accelerations),
                ("forces", forces),
            ]
        })
    }

    /// The Newton-Euler pass for the coordinates' velocity and acceleration expressions (the
    /// root's first), with gravity or without, without rotor inertia or friction:
    /// `D qdd + C qd + G`, its root rows the wrench the base needs (`[f, n]` in its own frame,
    /// as Pinocchio's `rnea` with a free flyer gives it).
    pub fn rnea(&mut self, qd: &[Id], qdd: &[Id], gravity: bool) -> Vec<Id> {
        let (root, joints) = self.pass(qd, qdd, gravity);
        self.coordinates(root, joints)
    }

    /// M(q) from [`Model::rnea`] with unit accelerations and no velocity or gravity, its lower
    /// triangle the upper's mirror (no rotors): a cross-check of the recursions' D.
    pub fn mass_matrix_rnea(&mut self) -> Matrix {
        let nv = self.dof;
        let zeros = vec![self.graph.zero(); nv];
        let columns: Vec<Vec<Id>> = (0..nv)
            .map(|j| {
                let unit: Vec<Id> =
                    (0..nv).map(|k| if k == j { self.graph.one() } else { self.graph.zero() }).collect();
                self.rnea(&zeros, &unit, false)
            })
            .collect();
        (0..nv).map(|i| (0..nv).map(|j| if i <= j { columns[j][i] } else { columns[i][j] }).collect()).collect()
    }

    /// [`Model::rnea`] before the projection: the root's rows, and each joint's torque.
    pub(super) fn pass(&mut self, qd: &[Id], qdd: &[Id], gravity: bool) -> (Vec<Id>, Vec<Id>) {
        let f = self.frames();
        let (rates, accelerations) = (self.at_joints(qd), self.at_joints(qdd));
        let i = &self.input;
        self.graph.in_mode(Mode::RECURSIVE, |g| {
            let base = i.root.motion(g, qd, qdd, gravity.then_some(i.gravity));
            let motions = newton_euler::motions_from(g, &i.kinds, &i.topology, &f.steps, &base, &rates, &accelerations);
            let totals = newton_euler::subtree_wrenches(g, &i.topology, &f.steps, &i.pseudo, &motions);
            let root = match i.root.body() {
                Some(body) => {
                    let mut root = newton_euler::wrench(g, &base, body);
                    for k in (0..i.kinds.len()).filter(|&k| i.topology.parent(k).is_none()) {
                        root = spatial::add_from_child(g, &root, &f.steps[k], &totals[k]);
                    }
                    i.root.rows(&root)
                }
                None => Vec::new(),
            };
            let joints = (0..i.kinds.len()).map(|k| spatial::along(i.kinds[k], &totals[k])).collect();
            (root, joints)
        })
    }

    /// The coordinates' values from the root's and the joints' (`G^T` of these).
    pub(super) fn coordinates(&mut self, root: Vec<Id>, joints: Vec<Id>) -> Vec<Id> {
        let mut out = self.project(joints);
        out[..root.len()].copy_from_slice(&root);
        out
    }

    /// The pass with gravity at the coordinates' accelerations `qdd`, the rotors' reflected
    /// inertia and the friction added at each joint: the inverse dynamics, and at `qdd = 0`
    /// the nonlinear effects. The root has neither rotor nor friction.
    pub(super) fn torques(&mut self, qd: &[Id], qdd: &[Id]) -> Vec<Id> {
        let b = self.passive_at_joints();
        let (root, rne) = self.pass(qd, qdd, true);
        let (rotor, qdd) = (self.input.rotor.clone(), self.at_joints(qdd));
        let tau = self.graph.in_mode(Mode::RECURSIVE, |g| {
            (0..rne.len())
                .map(|i| {
                    let spin = g.mul(qdd[i], rotor[i]);
                    g.sum([rne[i], spin, b[i]])
                })
                .collect()
        });
        self.coordinates(root, tau)
    }
}
