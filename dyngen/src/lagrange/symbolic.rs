//! The input of a symbolic model: what a DH file writes, with its named parameters kept as
//! symbols. The DH frames, the pseudo-inertias and the actuator terms are built as expressions
//! of the parameters, in the same forms the numeric model computes with numbers.

use super::kinematics::{self, SMat, SSym};
use super::types::Input;
use crate::robot::expr::Expr;
use crate::robot::{Angle, DhConvention, JointKind, Robot, Symbolic, rot_x, rot_z};
use crate::sym::{Graph, Id};

/// An expression of the file as a graph expression over the parameter symbols `params`.
pub fn lower(g: &mut Graph, e: &Expr, params: &[Id]) -> Id {
    match e {
        Expr::Num(v) => g.constant(*v),
        Expr::Param(k) => params[*k],
        Expr::Neg(a) => {
            let a = lower(g, a, params);
            g.neg(a)
        }
        Expr::Add(a, b) => {
            let (a, b) = (lower(g, a, params), lower(g, b, params));
            g.add(a, b)
        }
        Expr::Sub(a, b) => {
            let (a, b) = (lower(g, a, params), lower(g, b, params));
            g.sub(a, b)
        }
        Expr::Mul(a, b) => {
            let (a, b) = (lower(g, a, params), lower(g, b, params));
            g.mul(a, b)
        }
        Expr::Div(a, b) => {
            let (a, b) = (lower(g, a, params), lower(g, b, params));
            match g.as_const(b) {
                Some(c) if c != 0.0 => g.scale(a, 1.0 / c),
                _ => {
                    let inv = g.inv(b);
                    g.mul(a, inv)
                }
            }
        }
        Expr::Pow(a, k) => {
            let x = lower(g, a, params);
            let p = g.product(std::iter::repeat_n(x, k.unsigned_abs() as usize));
            if *k < 0 { g.inv(p) } else { p }
        }
    }
}

/// `Tx(x) Ty(y) Tz(z)` with symbolic offsets.
fn translate(g: &mut Graph, [x, y, z]: [Id; 3]) -> SMat {
    let mut t = kinematics::identity(g);
    t[0][3] = x;
    t[1][3] = y;
    t[2][3] = z;
    t
}

/// `P_i`, the angle offset and `S_i` of a DH row with symbolic lengths: the forms of
/// [`crate::robot::Joint::dh_frames`].
fn dh_frames(
    g: &mut Graph,
    convention: DhConvention,
    kind: JointKind,
    (a, alpha, d, theta): (Id, Angle, Id, Angle),
    (gamma, b): (Angle, Id),
) -> (SMat, f64, SMat) {
    let zero = g.zero();
    let tx = translate(g, [a, zero, zero]);
    let rx = kinematics::constant(g, &rot_x(alpha.cos_sin()));
    let mut link = kinematics::mul(g, &tx, &rx);
    if gamma.radians != 0.0 || b != zero {
        let rz = kinematics::constant(g, &rot_z(gamma.cos_sin()));
        let tz = translate(g, [zero, zero, b]);
        let kk = kinematics::mul(g, &rz, &tz);
        link = kinematics::mul(g, &kk, &link);
    }
    let tz = translate(g, [zero, zero, d]);
    let (before, offset, after) = match kind {
        JointKind::Revolute => {
            let (quarters, rest) = theta.split_quarters();
            let rz = kinematics::constant(g, &rot_z(Angle::quarters(quarters).cos_sin()));
            (rz, rest, tz)
        }
        JointKind::Prismatic => {
            let rz = kinematics::constant(g, &rot_z(theta.cos_sin()));
            (kinematics::mul(g, &rz, &tz), 0.0, kinematics::identity(g))
        }
    };
    match convention {
        DhConvention::Standard => (before, offset, kinematics::mul(g, &after, &link)),
        DhConvention::Modified => (kinematics::mul(g, &link, &before), offset, after),
    }
}

/// The pseudo-inertia `[[Sigma, m c], [m c^T, m]]` about the link frame's origin, with
/// `Sigma = tr(I)/2 1 - I + m c c^T` for the tensor I about the centre of mass.
fn pseudo_inertia(g: &mut Graph, mass: Id, com: &[Id; 3], inertia: &[[Id; 3]; 3]) -> SSym {
    let trace = g.sum([inertia[0][0], inertia[1][1], inertia[2][2]]);
    let half = g.scale(trace, 0.5);
    let mut j = [[g.zero(); 4]; 4];
    for a in 0..3 {
        for b in 0..3 {
            let mcc = g.product([mass, com[a], com[b]]);
            let diag = if a == b { half } else { g.zero() };
            j[a][b] = g.linear([(diag, 1.0), (inertia[a][b], -1.0), (mcc, 1.0)], 0.0);
        }
        j[a][3] = g.mul(mass, com[a]);
        j[3][a] = j[a][3];
    }
    j[3][3] = mass;
    SSym(j)
}

/// The input of the symbolic model of a DH robot, or `None` for a robot not read from a DH
/// table (a URDF has no expressions to keep).
pub fn input(g: &mut Graph, robot: &Robot, params: &[Id]) -> Option<Input> {
    let convention = robot.convention?;
    let sym: Vec<&Symbolic> = robot.joints.iter().map(|j| j.symbolic.as_deref()).collect::<Option<_>>()?;
    let gravity = robot.symbolic_gravity.as_ref()?;
    let n = robot.joints.len();
    let mut befores = Vec::with_capacity(n);
    let mut afters = Vec::with_capacity(n);
    for (j, s) in robot.joints.iter().zip(&sym) {
        let dh = j.dh?;
        let (a, d) = (lower(g, &s.a, params), lower(g, &s.d, params));
        let b = lower(g, &s.b, params);
        let (before, _, after) = dh_frames(g, convention, j.kind, (a, dh.alpha, d, dh.theta), (dh.gamma, b));
        befores.push(before);
        afters.push(after);
    }
    let links = (0..n)
        .map(|k| match robot.joints[k].parent {
            None => befores[k],
            Some(p) => kinematics::mul(g, &afters[p], &befores[k]),
        })
        .collect();
    let mut pseudo = Vec::with_capacity(n);
    let mut link_pseudo = Vec::with_capacity(n);
    let mut bodies = Vec::with_capacity(n);
    let mut moment = Vec::with_capacity(n);
    let (mut rotor, mut viscous, mut coulomb) = (Vec::new(), Vec::new(), Vec::new());
    for (k, s) in sym.iter().enumerate() {
        let m = lower(g, &s.mass, params);
        let c = s.com.clone().map(|e| lower(g, &e, params));
        let inertia = s.inertia.clone().map(|row| row.map(|e| lower(g, &e, params)));
        let own = pseudo_inertia(g, m, &c, &inertia);
        pseudo.push(kinematics::congruence(g, &afters[k], &own));
        link_pseudo.push(own);
        let one = g.one();
        let com = kinematics::mul_vec(g, &afters[k], &[c[0], c[1], c[2], one]);
        moment.push(com.map(|v| g.mul(m, v)));
        bodies.push(super::recursion::BodyInertia::in_frame(g, m, &c, &inertia, &afters[k]));
        // Reflected through the gear: N^2 J_m, N^2 B_m, |N| c, true for either sign of N.
        let ratio = lower(g, &s.gear_ratio, params);
        let (jm, bm) = (lower(g, &s.rotor_inertia, params), lower(g, &s.viscous, params));
        rotor.push(g.product([ratio, ratio, jm]));
        viscous.push(g.product([ratio, ratio, bm]));
        let size = g.abs(ratio);
        coulomb.push(s.coulomb.clone().map(|e| {
            let level = lower(g, &e, params);
            g.mul(size, level)
        }));
    }
    // V = R / (N K_T) tau + N K_E qd, in symbols, when every joint has a motor.
    let voltage = sym
        .iter()
        .map(|s| {
            let [r, kt, ke] = s.motor.clone()?.map(|e| lower(g, &e, params));
            let ratio = lower(g, &s.gear_ratio, params);
            let torque = g.product([ratio, kt]);
            let inv = g.inv(torque);
            Some([g.product([r, inv]), g.product([ratio, ke])])
        })
        .collect::<Option<Vec<[Id; 2]>>>();
    let gravity = gravity.clone().map(|e| lower(g, &e, params));
    let tip = afters[n - 1];
    Some(Input {
        kinds: robot.joints.iter().map(|j| j.kind).collect(),
        topology: robot.topology(),
        coupling: robot.coupling(),
        links,
        pseudo,
        link_pseudo,
        bodies,
        moment,
        rotor,
        viscous,
        coulomb,
        springs: robot
            .joints
            .iter()
            .map(|j| j.spring.map(|s| (g.constant(s.stiffness), g.constant(s.reference))))
            .collect(),
        voltage,
        root: super::root::Root::Fixed,
        smooth_coulomb: robot.smooth_coulomb,
        gravity,
        tip,
        // A DH table is a chain: it names no frames.
        frames: Vec::new(),
        afters: robot.joints.iter().map(|j| j.after).collect(),
    })
}
