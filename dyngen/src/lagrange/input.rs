//! The input of a model from a robot's description: its numbers as graph constants, or the
//! standard parameters as symbols for the runtime-parameter model; and the description carried
//! beside the dynamics.

use super::inertia::pseudo_inertia;
use super::types::{BodyInertia, Description, Input, MotorConstants};
use super::{inertia, kinematics, regressor};
use crate::robot::{JointKind, Robot, frame_mul};
use crate::sym::Graph;
use kinematics::SSym;

impl Description {
    pub(super) fn of(robot: &Robot) -> Description {
        let lengths = lengths(robot);
        let motors = robot
            .independent()
            .map(|j| {
                let (n, m) = (j.actuator.gear_ratio, j.actuator.motor?);
                Some(MotorConstants {
                    gain: n * m.torque_constant / m.resistance,
                    emf: n * m.back_emf,
                    damping: n * n * m.torque_constant * m.back_emf / m.resistance,
                })
            })
            .collect();
        Description {
            name: robot.name.clone(),
            source: robot.source.clone(),
            joint_names: robot.independent().map(|j| j.name.clone()).collect(),
            frame_names: robot.frames.iter().map(|f| f.name.clone()).collect(),
            surfaces: robot.frames.iter().map(|f| f.surface).collect(),
            mimics: robot
                .joints
                .iter()
                .filter_map(|j| {
                    j.mimic.map(|m| (j.name.clone(), robot.joints[m.primary].name.clone(), m.multiplier, m.offset))
                })
                .collect(),
            joint_locations: robot.independent().map(|j| j.location).collect(),
            strict_consistency: robot.strict_consistency,
            limits: robot.independent().map(|j| j.limits).collect(),
            velocity_limits: robot.independent().map(|j| j.velocity_limit).collect(),
            effort_limits: robot.independent().map(|j| j.effort_limit).collect(),
            motors,
            springs: robot.joints.iter().any(|j| j.spring.is_some()),
            parameters: robot.parameters.iter().map(|p| (p.name.clone(), p.value)).collect(),
            symbolic: false,
            standard: standard_parameters(robot, regressor::Layout::new(robot, false)),
            lengths: lengths.iter().map(|l| (l.name.clone(), l.value)).collect(),
            length_legend: lengths
                .into_iter()
                .filter(|l| l.stands_for.len() > 1 || l.stands_for[0] != l.name)
                .map(|l| (l.name, l.value, l.stands_for))
                .collect(),
            world_gravity: None,
        }
    }
}

/// The standard parameters' names and a robot's values in a layout.
pub(super) fn standard_parameters(robot: &Robot, layout: regressor::Layout) -> Vec<(String, f64)> {
    layout.names().into_iter().zip(layout.values(robot)).collect()
}

/// One length the base parameters' coefficients are written in.
struct Length {
    /// Its name: the file's parameter where a DH entry is one (`hb`), else `a2`, `d3`, `z4`.
    name: String,
    value: f64,
    /// The chain's entries of this value (`a3`, `d1`), in order.
    stands_for: Vec<String>,
}

/// The chain's lengths: see [`Description::lengths`]. Entries of equal value are one length,
/// named by the file's own parameter when a DH entry is written as one, else by the first entry.
fn lengths(robot: &Robot) -> Vec<Length> {
    let mut out: Vec<Length> = Vec::new();
    for (k, j) in robot.joints.iter().enumerate() {
        // (DH name, the file's parameter it is written as, value)
        let named: Vec<(String, Option<String>, f64)> = match j.dh {
            Some(dh) => {
                let param = |e: Option<&crate::robot::expr::Expr>| match e {
                    Some(crate::robot::expr::Expr::Param(p)) => robot.parameters.get(*p).map(|p| p.name.clone()),
                    _ => None,
                };
                let s = j.symbolic.as_deref();
                let d = if j.kind == JointKind::Revolute { dh.d } else { 0.0 };
                vec![
                    (format!("a{}", k + 1), param(s.map(|s| &s.a)), dh.a),
                    (format!("d{}", k + 1), param(s.map(|s| &s.d)), d),
                ]
            }
            None => ["x", "y", "z"]
                .iter()
                .enumerate()
                .map(|(a, n)| (format!("{n}{}", k + 1), None, j.before[a][3]))
                .collect(),
        };
        for (entry, param, value) in named.into_iter().filter(|(_, _, v)| v.abs() > 1e-12) {
            match out.iter_mut().find(|l| l.value == value) {
                Some(l) => {
                    // The file's own name wins over a DH entry's.
                    if let Some(p) = param.filter(|_| l.name == l.stands_for[0]) {
                        l.name = p;
                    }
                    l.stands_for.push(entry);
                }
                None => {
                    out.push(Length { name: param.unwrap_or_else(|| entry.clone()), value, stands_for: vec![entry] })
                }
            }
        }
    }
    out
}

/// `C_k`, the constant transform from the motion frame of joint k's parent to joint k's: its
/// `P_k` on the base, else the parent's `S` then `P_k`.
pub(super) fn step(robot: &Robot, k: usize) -> crate::robot::Frame {
    let joints = &robot.joints;
    match joints[k].parent {
        None => joints[k].before,
        Some(p) => frame_mul(&joints[p].after, &joints[k].before),
    }
}

/// The pseudo-inertia of joint k's body in its frame `F_k`.
pub(super) fn body_pseudo(robot: &Robot, k: usize) -> [[f64; 4]; 4] {
    let j = &robot.joints[k];
    let p = pseudo_inertia(j.inertial.mass, &j.inertial.com, &j.inertial.inertia);
    inertia::transform_pseudo_inertia(&j.after, &p)
}

/// The input of a numeric model: the robot's numbers as constants.
pub(super) fn numeric_input(g: &mut Graph, robot: &Robot) -> Input {
    // Per joint of the tree, mimic joints included.
    let n = robot.joints.len();
    let joints = &robot.joints;
    let links = (0..n).map(|k| kinematics::constant(g, &step(robot, k))).collect();
    let pseudo = (0..n).map(|k| SSym::constant(g, &body_pseudo(robot, k))).collect();
    let link_pseudo = joints
        .iter()
        .map(|j| SSym::constant(g, &pseudo_inertia(j.inertial.mass, &j.inertial.com, &j.inertial.inertia)))
        .collect();
    let bodies = joints.iter().map(|j| BodyInertia::numeric(g, &j.inertial, &j.after)).collect();
    let moment = joints
        .iter()
        .map(|j| {
            let (c, s) = (j.inertial.com, &j.after);
            let mut p = [0.0, 0.0, 0.0, 1.0];
            for (a, pa) in p.iter_mut().enumerate().take(3) {
                *pa = s[a][3] + (0..3).map(|b| s[a][b] * c[b]).sum::<f64>();
            }
            let mass = g.constant(j.inertial.mass);
            p.map(|v| {
                let v = g.constant(v);
                g.mul(mass, v)
            })
        })
        .collect();
    // A floating rigid body without joints has its tip on the base.
    let tip = kinematics::constant(g, &joints.last().map_or(robot.tip, |j| frame_mul(&j.after, &robot.tip)));
    let frames = robot
        .frames
        .iter()
        .map(|f| {
            // A frame on the base body is written in the base link's frame already.
            let offset = f.joint.map_or(f.offset, |j| frame_mul(&joints[j].after, &f.offset));
            (f.joint, kinematics::constant(g, &offset))
        })
        .collect();
    Input {
        kinds: joints.iter().map(|j| j.kind).collect(),
        topology: robot.topology(),
        coupling: robot.coupling(),
        links,
        pseudo,
        link_pseudo,
        bodies,
        moment,
        rotor: joints.iter().map(|j| g.constant(j.actuator.reflected_inertia())).collect(),
        viscous: joints.iter().map(|j| g.constant(j.viscous())).collect(),
        coulomb: joints.iter().map(|j| j.coulomb().map(|c| g.constant(c))).collect(),
        springs: joints.iter().map(|j| j.spring.map(|s| (g.constant(s.stiffness), g.constant(s.reference)))).collect(),
        voltage: None,
        root: super::root::Root::Fixed,
        smooth_coulomb: robot.smooth_coulomb,
        gravity: robot.gravity.map(|v| g.constant(v)),
        tip,
        frames,
        afters: joints.iter().map(|j| j.after).collect(),
    }
}

/// The input of the runtime-parameter model: the numeric input with every inertial and
/// actuator value replaced by its standard parameter's symbol.
pub(super) fn runtime_input(g: &mut Graph, robot: &Robot, layout: regressor::Layout) -> Input {
    let mut input = numeric_input(g, robot);
    let n = robot.joints.len();
    input.pseudo = regressor::symbolic_pseudo(g, robot, layout);
    input.moment = input.pseudo.iter().map(|p| std::array::from_fn(|r| p.0[r][3])).collect();
    for i in 0..n {
        let [ia, fv, plus, minus] = regressor::symbolic_joint(g, layout, i);
        input.rotor[i] = ia;
        input.viscous[i] = fv;
        input.coulomb[i] = [plus, minus];
    }
    input
}
