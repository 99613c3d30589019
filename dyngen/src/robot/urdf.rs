//! URDF import through urdf-rs: the kinematic tree, the chain from a base to a tip, fixed
//! joints merged, side branches welded, and every joint put in the form `P M(q) S`.

use std::collections::BTreeMap;

use super::{
    Actuator, Frame, IDENTITY, Inertial, Joint, JointFriction, JointKind, Robot, UrdfOptions, combine, frame_mul,
};
use crate::error::{Diagnostic, Error};

/// Where an element named `name` of kind `tag` sits in the source, for messages.
fn locate(src: &str, tag: &str, name: &str) -> usize {
    for needle in [format!("<{tag} name=\"{name}\""), format!("name=\"{name}\"")] {
        if let Some(i) = src.find(&needle) {
            return i;
        }
    }
    0
}

struct Ctx<'a> {
    file: &'a str,
    src: &'a str,
    errors: Vec<Diagnostic>,
}

impl Ctx<'_> {
    fn at(&mut self, tag: &str, name: &str, message: String) {
        let offset = locate(self.src, tag, name);
        self.errors.push(Diagnostic::at(self.file, self.src, offset, format!("{tag} `{name}`: {message}")));
    }
}

const EXACT: [f64; 9] = [
    0.0,
    1.0,
    -1.0,
    0.5,
    -0.5,
    std::f64::consts::FRAC_1_SQRT_2,
    -std::f64::consts::FRAC_1_SQRT_2,
    0.866_025_403_784_438_6,
    -0.866_025_403_784_438_6,
];

/// Snaps near-exact entries of a transform, recording what changed.
fn snap(mut t: Frame, tol: f64, what: &str, log: &mut Vec<String>) -> Frame {
    for (i, row) in t.iter_mut().enumerate().take(3) {
        for (j, v) in row.iter_mut().enumerate() {
            // Rotation entries snap to exact trig values, translations only to 0.
            let candidates: &[f64] = if j < 3 { &EXACT } else { &EXACT[..1] };
            if let Some(&c) = candidates.iter().find(|&&c| (*v - c).abs() <= tol && *v != c) {
                log.push(format!("{what}: entry ({}, {}) {:e} -> {c}", i + 1, j + 1, *v));
                *v = c;
            }
        }
    }
    t
}

/// The homogeneous transform of a URDF pose: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
fn pose(p: &urdf_rs::Pose) -> Frame {
    let [r, pi, y] = p.rpy.0;
    let (cr, sr, cp, sp, cy, sy) = (r.cos(), r.sin(), pi.cos(), pi.sin(), y.cos(), y.sin());
    let [x, yy, z] = p.xyz.0;
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, x],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, yy],
        [-sp, cp * sr, cp * cr, z],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// A rotation that maps the z axis to the unit vector `u`.
fn z_to(u: [f64; 3]) -> Frame {
    let [x, y, z] = u;
    let s = (x * x + y * y).sqrt();
    if s == 0.0 {
        return if z > 0.0 {
            IDENTITY
        } else {
            [[1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
        };
    }
    // Rodrigues about k = (z x u) / |z x u| = (-y, x, 0) / s, by the angle with cos z, sin s.
    let (kx, ky) = (-y / s, x / s);
    let (c, v) = (z, 1.0 - z);
    [
        [c + kx * kx * v, kx * ky * v, ky * s, 0.0],
        [kx * ky * v, c + ky * ky * v, -kx * s, 0.0],
        [-ky * s, kx * s, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn transpose_rotation(t: &Frame) -> Frame {
    let mut out = IDENTITY;
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = t[j][i];
        }
    }
    out
}

fn link_inertial(link: &urdf_rs::Link) -> Inertial {
    let i = &link.inertial;
    let t = pose(&i.origin);
    let tensor = [
        [i.inertia.ixx, i.inertia.ixy, i.inertia.ixz],
        [i.inertia.ixy, i.inertia.iyy, i.inertia.iyz],
        [i.inertia.ixz, i.inertia.iyz, i.inertia.izz],
    ];
    // In the inertial frame, then placed in the link frame.
    combine(&[(t, Inertial { mass: i.mass.value, com: [0.0; 3], inertia: tensor })])
}

fn movable(j: &urdf_rs::Joint) -> bool {
    matches!(
        j.joint_type,
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous | urdf_rs::JointType::Prismatic
    )
}

/// Reads a robot from URDF text. `file` names the source in diagnostics.
pub fn parse_urdf(src: &str, file: &str, options: &UrdfOptions) -> Result<Robot, Error> {
    let urdf =
        urdf_rs::read_from_string(src).map_err(|e| Diagnostic::file(file, format!("cannot read the URDF: {e}")))?;
    let mut cx = Ctx { file, src, errors: Vec::new() };

    let mut link_index: BTreeMap<&str, usize> = BTreeMap::new();
    for (i, l) in urdf.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            cx.at("link", &l.name, "is defined twice".into());
        }
    }
    // parent joint of each link, children joints of each link
    let mut parent_joint: Vec<Option<usize>> = vec![None; urdf.links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); urdf.links.len()];
    for (ji, j) in urdf.joints.iter().enumerate() {
        let (Some(&p), Some(&c)) = (link_index.get(j.parent.link.as_str()), link_index.get(j.child.link.as_str()))
        else {
            let missing = if link_index.contains_key(j.parent.link.as_str()) { &j.child.link } else { &j.parent.link };
            cx.at("joint", &j.name, format!("refers to link `{missing}`, which does not exist"));
            continue;
        };
        if let Some(other) = parent_joint[c] {
            cx.at(
                "joint",
                &j.name,
                format!(
                    "link `{}` already has parent joint `{}`: a link has one parent",
                    j.child.link, urdf.joints[other].name
                ),
            );
            continue;
        }
        parent_joint[c] = Some(ji);
        children[p].push(ji);
        match j.joint_type {
            urdf_rs::JointType::Floating | urdf_rs::JointType::Planar | urdf_rs::JointType::Spherical => cx.at(
                "joint",
                &j.name,
                format!("type {:?} is not supported: use revolute, continuous, prismatic or fixed", j.joint_type)
                    .to_lowercase(),
            ),
            _ => {}
        }
        if movable(j) {
            let u = j.axis.xyz.0;
            let norm = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
            if norm.is_nan() || norm <= 1e-12 || u.iter().any(|v| !v.is_finite()) {
                cx.at("joint", &j.name, format!("axis {u:?} has no direction"));
            }
        }
    }
    let roots: Vec<usize> = (0..urdf.links.len()).filter(|&l| parent_joint[l].is_none()).collect();
    match roots.as_slice() {
        [] if !urdf.links.is_empty() => {
            cx.errors.push(Diagnostic::file(file, "the links form a cycle: no link is the root"))
        }
        [] => cx.errors.push(Diagnostic::file(file, "the URDF has no links")),
        [_] => {}
        many => {
            let names: Vec<&str> = many.iter().map(|&l| urdf.links[l].name.as_str()).collect();
            let l = &urdf.links[many[1]].name;
            cx.at(
                "link",
                l,
                format!(
                    "the URDF has several roots ({}): every link but one must be the child of a joint",
                    names.join(", ")
                ),
            );
        }
    }
    if !cx.errors.is_empty() {
        return Err(Error::new(cx.errors));
    }
    let root = roots[0];
    // Every link must hang from the root: anything else sits on a cycle.
    let mut reach = vec![false; urdf.links.len()];
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        reach[l] = true;
        stack.extend(children[l].iter().map(|&j| link_index[urdf.joints[j].child.link.as_str()]));
    }
    for (l, r) in reach.iter().enumerate() {
        if !r {
            cx.at("link", &urdf.links[l].name, "is not connected to the root (its joints form a cycle)".into());
        }
    }
    if !cx.errors.is_empty() {
        return Err(Error::new(cx.errors));
    }

    let find_link = |cx: &mut Ctx<'_>, name: &str, what: &str| -> Option<usize> {
        let found = link_index.get(name).copied();
        if found.is_none() {
            let names: Vec<&str> = link_index.keys().copied().collect();
            let hint = super::toml::did_you_mean(name, &names);
            cx.errors.push(Diagnostic::file(file, format!("{what} link `{name}` does not exist{hint}")));
        }
        found
    };
    let base = match &options.base {
        Some(b) => find_link(&mut cx, b, "base"),
        None => Some(root),
    };
    let tip = options.tip.as_ref().and_then(|t| find_link(&mut cx, t, "tip"));
    if !cx.errors.is_empty() {
        return Err(Error::new(cx.errors));
    }
    let base = base.expect("checked");
    let child_of = |j: usize| link_index[urdf.joints[j].child.link.as_str()];
    let has_movable = |l: usize| -> bool {
        let mut stack = vec![l];
        while let Some(x) = stack.pop() {
            for &j in &children[x] {
                if movable(&urdf.joints[j]) {
                    return true;
                }
                stack.push(child_of(j));
            }
        }
        false
    };

    // The joints on the path from base to tip.
    let mut path: Vec<usize> = Vec::new();
    match tip {
        Some(t) => {
            let mut l = t;
            while l != base {
                match parent_joint[l] {
                    Some(j) => {
                        path.push(j);
                        l = link_index[urdf.joints[j].parent.link.as_str()];
                    }
                    None => {
                        let (b, t) = (&urdf.links[base].name, &urdf.links[t].name);
                        return Err(Diagnostic::file(
                            file,
                            format!("tip link `{t}` does not hang below base link `{b}`"),
                        )
                        .into());
                    }
                }
            }
            path.reverse();
        }
        None => {
            let mut l = base;
            loop {
                let branches: Vec<usize> = children[l]
                    .iter()
                    .copied()
                    .filter(|&j| movable(&urdf.joints[j]) || has_movable(child_of(j)))
                    .collect();
                match branches.as_slice() {
                    [] => break,
                    [j] => {
                        path.push(*j);
                        l = child_of(*j);
                    }
                    many => {
                        let list: Vec<String> = many
                            .iter()
                            .map(|&j| {
                                // The deepest link down each branch, as a tip suggestion.
                                let mut end = child_of(j);
                                while let Some(&next) = children[end]
                                    .iter()
                                    .find(|&&k| movable(&urdf.joints[k]) || has_movable(child_of(k)))
                                {
                                    end = child_of(next);
                                }
                                format!("joint `{}` towards link `{}`", urdf.joints[j].name, urdf.links[end].name)
                            })
                            .collect();
                        let name = urdf.links[l].name.clone();
                        cx.at(
                            "link",
                            &name,
                            format!(
                                "the tree branches here through movable joints: {}. Name the chain's end with tip = \"<link>\" (tip = \"{name}\" welds the branches at their zero position)",
                                list.join("; ")
                            ),
                        );
                        return Err(Error::new(cx.errors));
                    }
                }
            }
        }
    }

    // Bodies: 0 is the base, k the link moved by the k-th movable joint of the path. Every
    // other link is welded to the body of its parent at its joint's zero position.
    let on_path: Vec<bool> = (0..urdf.joints.len()).map(|j| path.contains(&j)).collect();
    let mut body_of = vec![usize::MAX; urdf.links.len()];
    let mut in_body = vec![IDENTITY; urdf.links.len()]; // link frame in its body's frame
    let mut chain: Vec<usize> = Vec::new(); // movable path joints in order
    let mut welded = Vec::new();
    let mut snapped = Vec::new();
    let mut warnings = Vec::new();
    body_of[base] = 0;
    let mut stack = vec![base];
    let mut order = Vec::new();
    while let Some(l) = stack.pop() {
        order.push(l);
        for &j in children[l].iter().rev() {
            let joint = &urdf.joints[j];
            let c = child_of(j);
            if on_path[j] && movable(joint) {
                continue; // starts a new body; handled in chain order below
            }
            if movable(joint) {
                welded.push(
                    format!(
                        "joint `{}` ({:?}) welded at 0 with link `{}`",
                        joint.name, joint.joint_type, joint.child.link
                    )
                    .to_lowercase(),
                );
            }
            let origin = snap(
                pose(&joint.origin),
                options.snap_tolerance,
                &format!("joint `{}` origin", joint.name),
                &mut snapped,
            );
            body_of[c] = body_of[l];
            in_body[c] = frame_mul(&in_body[l], &origin);
            stack.push(c);
        }
        // Movable path joints below this link, in path order.
        for &j in &children[l] {
            if on_path[j] && movable(&urdf.joints[j]) {
                chain.push(j);
                let c = child_of(j);
                body_of[c] = chain.len();
                in_body[c] = IDENTITY;
                stack.push(c);
            }
        }
    }
    chain.sort_by_key(|j| path.iter().position(|p| p == j));

    let mut joints = Vec::new();
    for (k, &j) in chain.iter().enumerate() {
        let joint = &urdf.joints[j];
        let parent = link_index[joint.parent.link.as_str()];
        let u = joint.axis.xyz.0;
        let norm = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        let u = u.map(|v| v / norm);
        let align = snap(z_to(u), options.snap_tolerance, &format!("joint `{}` axis", joint.name), &mut snapped);
        let origin =
            snap(pose(&joint.origin), options.snap_tolerance, &format!("joint `{}` origin", joint.name), &mut snapped);
        let before = frame_mul(&frame_mul(&in_body[parent], &origin), &align);
        let after = transpose_rotation(&align);
        let kind = match joint.joint_type {
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            _ => JointKind::Revolute,
        };
        let parts: Vec<(Frame, Inertial)> = (0..urdf.links.len())
            .filter(|&l| body_of[l] == k + 1)
            .map(|l| (in_body[l], link_inertial(&urdf.links[l])))
            .collect();
        let inertial = combine(&parts);
        let limits = match joint.joint_type {
            urdf_rs::JointType::Continuous => None,
            _ if joint.limit.lower < joint.limit.upper => Some([joint.limit.lower, joint.limit.upper]),
            _ => None,
        };
        let friction = joint
            .dynamics
            .as_ref()
            .map_or(JointFriction::default(), |d| JointFriction { viscous: d.damping, coulomb: d.friction });
        if friction.viscous < 0.0
            || friction.coulomb < 0.0
            || !friction.viscous.is_finite()
            || !friction.coulomb.is_finite()
        {
            cx.at("joint", &joint.name, "<dynamics> damping and friction must be finite and not negative".into());
        }
        joints.push(Joint {
            name: joint.name.clone(),
            kind,
            before,
            angle_offset: 0.0,
            after,
            dh: None,
            limits,
            inertial,
            actuator: Actuator::default(),
            friction,
            location: Some(crate::error::line_col(src, locate(src, "joint", &joint.name))),
        });
    }
    if joints.is_empty() {
        cx.errors.push(Diagnostic::file(file, "the chain has no movable joint"));
    }
    for l in order {
        let link = &urdf.links[l];
        let i = &link.inertial;
        let values =
            [i.mass.value, i.inertia.ixx, i.inertia.iyy, i.inertia.izz, i.inertia.ixy, i.inertia.ixz, i.inertia.iyz];
        if values.iter().any(|v| !v.is_finite()) {
            cx.at("link", &link.name, "inertial values must be finite".into());
        } else if i.mass.value < 0.0 {
            cx.at("link", &link.name, format!("mass must not be negative, found {}", i.mass.value));
        } else {
            let tensor = [
                [i.inertia.ixx, i.inertia.ixy, i.inertia.ixz],
                [i.inertia.ixy, i.inertia.iyy, i.inertia.iyz],
                [i.inertia.ixz, i.inertia.iyz, i.inertia.izz],
            ];
            let moments = super::inertia::principal_moments(&tensor);
            let com = i.origin.xyz.0;
            let reach = (com[0] * com[0] + com[1] * com[1] + com[2] * com[2]).sqrt();
            let implausible = if !super::inertia::is_positive_semidefinite(&moments) {
                cx.at("link", &link.name, "the inertia tensor is not positive semi-definite".into());
                None
            } else if let Some(why) = super::inertia::triangle_violation(&moments) {
                Some(format!("the inertia tensor is not physically consistent: {why}"))
            } else if reach > super::toml::MAX_COM_DISTANCE {
                Some(format!(
                    "the centre of mass is {reach} m from the link frame, outside any plausible link; check the units"
                ))
            } else {
                None
            };
            if let Some(msg) = implausible {
                if options.strict_consistency {
                    cx.at("link", &link.name, format!("{msg} (relax with physical_consistency = \"warn\")"));
                } else {
                    let offset = locate(src, "link", &link.name);
                    warnings.push(Diagnostic::at(file, src, offset, format!("link `{}`: {msg}", link.name)).warning());
                }
            }
        }
    }
    if options.gravity.iter().any(|g| !g.is_finite()) {
        cx.errors.push(Diagnostic::file(file, "gravity must be finite"));
    }
    if !cx.errors.is_empty() {
        return Err(Error::new(cx.errors));
    }
    Ok(Robot {
        name: urdf.name.clone(),
        source: file.to_string(),
        convention: None,
        gravity: options.gravity,
        joints,
        warnings,
        welded,
        snapped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_alignment_maps_z_to_the_axis() {
        for u in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.48, -0.6, 0.64]] {
            let r = z_to(u);
            for i in 0..3 {
                assert!((r[i][2] - u[i]).abs() < 1e-15, "{u:?}");
            }
            // Orthonormal.
            for a in 0..3 {
                for b in 0..3 {
                    let dot: f64 = (0..3).map(|k| r[k][a] * r[k][b]).sum();
                    assert!((dot - f64::from(u8::from(a == b))).abs() < 1e-15);
                }
            }
        }
    }

    /// pi/2 to 11 digits, as the UR5 file writes it.
    #[allow(clippy::approx_constant)]
    const UR5_HALF_PI: f64 = 1.57079632679;

    #[test]
    fn rpy_is_fixed_axis_roll_pitch_yaw() {
        // rpy = (0, pi/2, 0): x goes to -z.
        let t = pose(&urdf_rs::Pose {
            xyz: urdf_rs::Vec3([0.0; 3]),
            rpy: urdf_rs::Vec3([0.0, std::f64::consts::FRAC_PI_2, 0.0]),
        });
        assert!((t[2][0] + 1.0).abs() < 1e-15);
        let mut log = Vec::new();
        let s = snap(
            pose(&urdf_rs::Pose { xyz: urdf_rs::Vec3([0.0; 3]), rpy: urdf_rs::Vec3([0.0, UR5_HALF_PI, 0.0]) }),
            1e-9,
            "j",
            &mut log,
        );
        assert_eq!(s[0][0], 0.0);
        assert_eq!(s[0][2], 1.0);
        assert!(!log.is_empty());
    }

    fn urdf(body: &str) -> String {
        format!("<?xml version=\"1.0\"?>\n<robot name=\"t\">\n{body}\n</robot>\n")
    }

    fn link(name: &str, mass: f64, xyz: &str, rpy: &str, inertia: &str) -> String {
        format!(
            "<link name=\"{name}\"><inertial><origin xyz=\"{xyz}\" rpy=\"{rpy}\"/><mass value=\"{mass}\"/><inertia {inertia}/></inertial></link>"
        )
    }

    fn joint(name: &str, kind: &str, parent: &str, child: &str, xyz: &str, rpy: &str, axis: &str) -> String {
        format!(
            "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"{xyz}\" rpy=\"{rpy}\"/><axis xyz=\"{axis}\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
        )
    }

    const ZERO_I: &str = "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"";

    fn parse(body: &str, tip: Option<&str>) -> Result<Robot, Error> {
        let options = UrdfOptions { tip: tip.map(String::from), ..UrdfOptions::default() };
        parse_urdf(&urdf(body), "t.urdf", &options)
    }

    #[test]
    fn fixed_joints_merge_bodies() {
        // Two point masses joined by a fixed joint 0.4 m apart along x.
        let body = [
            link("base", 0.0, "0 0 0", "0 0 0", ZERO_I),
            link("a", 1.0, "0 0 0", "0 0 0", ZERO_I),
            link("b", 3.0, "0 0 0", "0 0 0", ZERO_I),
            joint("j", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1"),
            joint("weld", "fixed", "a", "b", "0.4 0 0", "0 0 0", "1 0 0"),
        ]
        .join("\n");
        let r = parse(&body, None).unwrap();
        let i = r.joints[0].inertial;
        assert_eq!(i.mass, 4.0);
        assert!((i.com[0] - 0.3).abs() < 1e-15);
        // About the COM: 1 kg at 0.3 m and 3 kg at 0.1 m give Iyy = Izz = 0.09 + 0.03 = 0.12.
        assert!((i.inertia[1][1] - 0.12).abs() < 1e-15 && (i.inertia[2][2] - 0.12).abs() < 1e-15);
        assert_eq!(i.inertia[0][0], 0.0);
    }

    #[test]
    fn inertial_frames_rotate_the_tensor() {
        // A tensor diag(1, 2, 3) in an inertial frame turned 90 degrees about z: x and y swap.
        let inertia = "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"";
        let body = [
            link("base", 0.0, "0 0 0", "0 0 0", ZERO_I),
            link("a", 1.0, "0 0 0", "0 0 1.5707963267948966", inertia),
            joint("j", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1"),
        ]
        .join("\n");
        let i = parse(&body, None).unwrap().joints[0].inertial;
        assert!((i.inertia[0][0] - 2.0).abs() < 1e-12 && (i.inertia[1][1] - 1.0).abs() < 1e-12);
        assert!(i.inertia[0][1].abs() < 1e-12);
    }

    #[test]
    fn products_of_inertia_keep_the_tensor_sign() {
        // URDF's ixy is the tensor element -integral(xy dm); the pseudo-inertia needs +integral(xy dm).
        let inertia = "ixx=\"1\" ixy=\"0.1\" ixz=\"-0.2\" iyy=\"1\" iyz=\"0.05\" izz=\"1\"";
        let body = [
            link("base", 0.0, "0 0 0", "0 0 0", ZERO_I),
            link("a", 2.0, "0 0 0", "0 0 0", inertia),
            joint("j", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1"),
        ]
        .join("\n");
        let i = parse(&body, None).unwrap().joints[0].inertial;
        assert_eq!([i.inertia[0][1], i.inertia[0][2], i.inertia[1][2]], [0.1, -0.2, 0.05]);
        let j = crate::lagrange::pseudo_inertia(i.mass, &i.com, &i.inertia);
        assert_eq!([j[0][1], j[0][2], j[1][2]], [-0.1, 0.2, -0.05]);
    }

    #[test]
    fn inconsistent_inertia_is_an_error_unless_relaxed() {
        let inertia = "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"";
        let body = [
            link("base", 0.0, "0 0 0", "0 0 0", ZERO_I),
            link("a", 1.0, "0 0 0", "0 0 0", inertia),
            joint("j", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1"),
        ]
        .join("\n");
        let e = parse(&body, None).unwrap_err().to_string();
        assert!(e.contains("link `a`: the inertia tensor is not physically consistent"), "{e}");
        let relaxed = UrdfOptions { strict_consistency: false, ..UrdfOptions::default() };
        let r = parse_urdf(&urdf(&body), "t.urdf", &relaxed).unwrap();
        assert_eq!(r.warnings.len(), 1);
    }

    #[test]
    fn tree_errors_are_clear() {
        let base = link("base", 0.0, "0 0 0", "0 0 0", ZERO_I);
        let (a, b) = (link("a", 1.0, "0 0 0", "0 0 0", ZERO_I), link("b", 1.0, "0 0 0", "0 0 0", ZERO_I));
        let ja = joint("ja", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1");
        let jb = joint("jb", "revolute", "base", "b", "0 0 0", "0 0 0", "0 1 0");
        let branch = [base.clone(), a.clone(), b.clone(), ja.clone(), jb.clone()].join("\n");
        let e = parse(&branch, None).unwrap_err().to_string();
        assert!(e.contains("branches here") && e.contains("joint `ja` towards link `a`") && e.contains("tip ="), "{e}");
        let r = parse(&branch, Some("b")).unwrap();
        assert_eq!(r.dof(), 1);
        assert!(r.welded.iter().any(|w| w.contains("`ja`")), "{:?}", r.welded);
        let e = parse(&branch, Some("c")).unwrap_err().to_string();
        assert!(e.contains("tip link `c` does not exist"), "{e}");
        let missing =
            [base.clone(), a.clone(), joint("jx", "revolute", "base", "nowhere", "0 0 0", "0 0 0", "0 0 1")].join("\n");
        assert!(parse(&missing, None).unwrap_err().to_string().contains("link `nowhere`, which does not exist"));
        let roots = [base.clone(), a.clone(), b.clone(), ja.clone()].join("\n");
        assert!(parse(&roots, None).unwrap_err().to_string().contains("several roots"));
        let zero_axis =
            [base.clone(), a.clone(), joint("j0", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 0")].join("\n");
        assert!(parse(&zero_axis, None).unwrap_err().to_string().contains("has no direction"));
        let e =
            parse(&format!("{base}\n{a}\n{}", joint("jf", "floating", "base", "a", "0 0 0", "0 0 0", "0 0 1")), None);
        assert!(e.unwrap_err().to_string().contains("not supported"));
        let loc = parse(&missing, None).unwrap_err();
        assert!(loc.diagnostics[0].location.is_some(), "URDF errors point at the element");
    }
}
