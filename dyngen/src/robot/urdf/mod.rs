//! URDF import: the kinematic tree (or the chain from a base to a tip, side branches welded),
//! fixed joints merged, and every joint put in the form `P M(q) S`.
//!
//! In named steps: [`read`] the XML into located elements, resolve the tree, find the path
//! from base to tip, gather the links into one body per movable joint, and check.

pub(crate) mod read;

use std::collections::BTreeMap;

use super::validate::{self, Places};
use super::{
    Actuator, Frame, IDENTITY, Inertial, Joint, JointFriction, JointKind, NamedFrame, Robot, UrdfOptions, combine,
    frame_mul,
};
use crate::error::{Collector, Error};
use read::{Kind, Urdf};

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

/// One constant of a fixed transform that snapping changed.
struct Snap {
    /// What it belongs to and what changed: "joint `j` origin: roll 1.57079632679 -> pi/2",
    /// "joint `j` axis: entry (1, 3) 1e-17 -> 0".
    text: String,
    /// How much the transform moved: the largest change of an entry (radians for a small turn,
    /// metres for a translation).
    change: f64,
    /// Where the joint is, for the warning.
    at: usize,
}

/// Snapped changes at most this large are rounding (a URDF's `${pi/2}` leaves 6e-17 where 0 is
/// meant): they move no result by more than 1e-12 relative, and the build says nothing of them.
pub(crate) const SNAP_SILENT: f64 = 1e-12;

/// How far a rotation block is from orthonormal: the largest entry of `RᵀR − I`.
fn orthonormality_defect(t: &Frame) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| t[k][i] * t[k][j]).sum();
            worst = worst.max((dot - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    worst
}

/// The exact (cos, sin) of the multiple of pi/6 or pi/4 within `tol` of `a`, with its name
/// (`pi/2`, `-3*pi/4`), when there is one.
fn exact_angle(a: f64, tol: f64) -> Option<((f64, f64), String)> {
    let twelfths = (a / (std::f64::consts::PI / 12.0)).round();
    if twelfths.abs() > 48.0 {
        return None;
    }
    let k = twelfths as i64;
    if k % 2 != 0 && k % 3 != 0 {
        return None;
    }
    let exact = twelfths * (std::f64::consts::PI / 12.0);
    if (a - exact).abs() > tol {
        return None;
    }
    // Each of cos and sin is one of EXACT; the float ones are within an ulp or two of it.
    let nearest = |v: f64| EXACT.iter().copied().min_by(|x, y| (v - x).abs().total_cmp(&(v - y).abs())).unwrap_or(v);
    let (g, n) = (gcd(k.unsigned_abs(), 12), 12 / gcd(k.unsigned_abs(), 12));
    let m = k / g as i64;
    let name = match (m, n) {
        (0, _) => "0".to_string(),
        (1, 1) => "pi".into(),
        (-1, 1) => "-pi".into(),
        (m, 1) => format!("{m}*pi"),
        (1, n) => format!("pi/{n}"),
        (-1, n) => format!("-pi/{n}"),
        (m, n) => format!("{m}*pi/{n}"),
    };
    Some(((nearest(exact.cos()), nearest(exact.sin())), name))
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a.max(1) } else { gcd(b, a % b) }
}

/// Snaps near-exact constants of a transform within `tol`, recording what changed.
///
/// - An origin written as `rpy` snaps by its angles: each angle within `tol` of a multiple of
///   pi/6 or pi/4 takes it, with its exact cosine and sine, and the rotation is built again, so
///   that it stays a rotation with exact zeros.
/// - A translation entry snaps to 0.
/// - Any other rotation (a quaternion origin, an axis) snaps as a whole: every entry within
///   `tol` of an exact trigonometric value takes it when the block stays as orthonormal as it
///   was; otherwise only the entries near 0 do, when that keeps it so; otherwise none. Snapping
///   an entry near ±1 alone would leave a rotation that is none: −0.99999999997 is a 7e-6 rad
///   turn whose sines (±7e-6) are not near 0, and making it −1 moves the results by 1e-10.
fn snap(t: Frame, rpy: Option<[f64; 3]>, tol: f64, what: &str, at: usize, log: &mut Vec<Snap>) -> Frame {
    if tol <= 0.0 {
        return t;
    }
    let mut t = t;
    if let Some(angles) = rpy {
        let mut cs = angles.map(|a| (a.cos(), a.sin()));
        for (k, (&a, name)) in angles.iter().zip(["roll", "pitch", "yaw"]).enumerate() {
            if let Some((exact, exact_name)) = exact_angle(a, tol).filter(|(e, _)| *e != cs[k]) {
                let change = (exact.0 - cs[k].0).abs().max((exact.1 - cs[k].1).abs());
                log.push(Snap { text: format!("{what}: {name} {a} -> {exact_name}"), change, at });
                cs[k] = exact;
            }
        }
        let rotation = read::rpy_rotation(cs);
        for (row, r) in t.iter_mut().zip(rotation) {
            row[..3].copy_from_slice(&r);
        }
    }
    let near = |v: f64, candidates: &[f64]| candidates.iter().copied().find(|&c| (v - c).abs() <= tol && v != c);
    let mut zeros = t;
    for row in zeros.iter_mut().take(3) {
        for v in row.iter_mut() {
            if let Some(c) = near(*v, &EXACT[..1]) {
                *v = c;
            }
        }
    }
    let mut full = zeros;
    for row in full.iter_mut().take(3) {
        for v in row.iter_mut().take(3) {
            if let Some(c) = near(*v, &EXACT) {
                *v = c;
            }
        }
    }
    let allowed = orthonormality_defect(&t).max(4.0 * f64::EPSILON);
    let mut translations = t;
    for i in 0..3 {
        translations[i][3] = zeros[i][3];
    }
    let snapped = [full, zeros, translations].into_iter().find(|s| orthonormality_defect(s) <= allowed).unwrap_or(t);
    for i in 0..3 {
        for j in 0..4 {
            let (from, to) = (t[i][j], snapped[i][j]);
            if from != to {
                let text = format!("{what}: entry ({}, {}) {from:e} -> {to}", i + 1, j + 1);
                log.push(Snap { text, change: (from - to).abs(), at });
            }
        }
    }
    snapped
}

/// The one warning snapping raises, when a change was more than rounding: how many constants,
/// the largest change and where, and how to keep the file's values.
fn warn_of_snapping(cx: &mut Collector<'_>, log: &[Snap], tol: f64) {
    let Some(largest) = log.iter().max_by(|a, b| a.change.total_cmp(&b.change)) else { return };
    if largest.change <= SNAP_SILENT {
        return;
    }
    cx.warn(
        largest.at,
        format!(
            "snapped {} constant{} of fixed transforms to exact values within the default snap_tolerance ({tol:e}); the largest change is {:.1e} ({}), and results move by about that much relative (radians for a turn, metres for a translation). `dyngen check` lists them all. snap_tolerance = 0 keeps the file's values; giving snap_tolerance yourself ({tol:e} is this one) accepts snapping quietly",
            log.len(),
            if log.len() == 1 { "" } else { "s" },
            largest.change,
            largest.text,
        ),
    );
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

/// A link's inertial data in its link frame (a link without `<inertial>` has none).
fn link_inertial(link: &read::Link) -> Inertial {
    match &link.inertial {
        None => Inertial { mass: 0.0, com: [0.0; 3], inertia: [[0.0; 3]; 3] },
        Some(i) => combine(&[(i.origin, Inertial { mass: i.mass, com: [0.0; 3], inertia: i.tensor })]),
    }
}

/// Reads a robot from URDF text. `file` names the source in diagnostics.
pub fn parse_urdf(src: &str, file: &str, options: &UrdfOptions) -> Result<Robot, Error> {
    let mut cx = Collector::new(file, src);
    let urdf = read::read(&mut cx, src);
    let urdf = match urdf {
        Some(u) if !cx.failed() => u,
        _ => return Err(cx.into_error()),
    };
    build(cx, &urdf, file, options)
}

/// The robot of a document read into URDF's elements (a URDF's, or an MJCF's turned into
/// them, `crate::robot::mjcf`), its faults collected in `cx`.
pub(crate) fn build(mut cx: Collector<'_>, urdf: &Urdf, file: &str, options: &UrdfOptions) -> Result<Robot, Error> {
    let tree = Tree::resolve(&mut cx, urdf);
    if cx.failed() {
        return Err(cx.into_error());
    }
    let Some(path) = tree.path(&mut cx, options) else {
        return Err(cx.into_error());
    };
    let chain = tree.chain(&mut cx, &path, options);
    for link in &tree.urdf.links {
        check_link(&mut cx, link, options.strict_consistency);
    }
    if options.gravity.iter().any(|g| !g.is_finite()) {
        cx.file_error("gravity must be finite");
    }
    if let Some(t) = options.snap_tolerance.filter(|t| !(0.0..super::MAX_SNAP_TOLERANCE).contains(t)) {
        let max = super::MAX_SNAP_TOLERANCE;
        cx.option_error(
            "snap_tolerance",
            format!("snap_tolerance {t:e} is not in [0, {max:e}): larger would change geometry"),
        );
    }
    if cx.failed() {
        return Err(cx.into_error().with_dof(chain.coordinates));
    }
    Ok(Robot {
        name: urdf.name.clone(),
        source: file.to_string(),
        convention: None,
        gravity: options.gravity,
        symbolic_gravity: None,
        parameters: Vec::new(),
        joints: chain.joints,
        tip: chain.tip,
        frames: chain.frames,
        warnings: cx.warnings,
        strict_consistency: options.strict_consistency,
        smooth_coulomb: None,
        base_inertial: chain.base_inertial,
        floating_base: options.floating_base || tree.world.is_some(),
        welded: chain.welded,
        snapped: chain.snapped,
        files: Vec::new(),
        notes: Vec::new(),
    })
}

/// Marks the frames `surface_contacts` names as surfaces; a name that is not a frame, or is
/// named twice, is an error at its place in the option.
fn mark_surfaces(cx: &mut Collector<'_>, frames: &mut [NamedFrame], names: &[String]) {
    for (k, name) in names.iter().enumerate() {
        if names[..k].contains(name) {
            cx.option_item_error("surface_contacts", k, format!("frame `{name}` is named twice in `surface_contacts`"));
            continue;
        }
        match frames.iter_mut().find(|f| &f.name == name) {
            Some(f) => f.surface = true,
            None => {
                let known: Vec<&str> = frames.iter().map(|f| f.name.as_str()).collect();
                let list = if known.is_empty() { "none".to_string() } else { known.join(", ") };
                cx.option_item_error(
                    "surface_contacts",
                    k,
                    format!("surface contact `{name}` is not one of the frames (FRAMES: {list}): a surface contact is a frame's, so name the link in `frames` too"),
                );
            }
        }
    }
}

fn check_link(cx: &mut Collector<'_>, link: &read::Link, strict: bool) {
    if let Some(i) = &link.inertial {
        let places = Places { mass: i.mass_at, com: i.origin_at, inertia: i.inertia_at };
        // The tensor's moments do not depend on the axes it is written in.
        let com = [i.origin[0][3], i.origin[1][3], i.origin[2][3]];
        let data = Inertial { mass: i.mass, com, inertia: i.tensor };
        validate::inertial(cx, &format!("link `{}`", link.name), &data, places, strict, validate::Authored::Foreign);
    }
}

/// The kinematic tree: which joint is each link's parent, and which joints hang below it.
struct Tree<'u> {
    urdf: &'u Urdf,
    link_index: BTreeMap<&'u str, usize>,
    parent_joint: Vec<Option<usize>>,
    children: Vec<Vec<usize>>,
    root: usize,
    /// The `floating` joint from a `world` root link to the base, when the robot floats.
    world: Option<usize>,
}

/// The chain cut out of the tree.
struct Chain {
    joints: Vec<Joint>,
    /// The tip link's frame in the last body's frame.
    tip: Frame,
    /// On a tree, the leaves' links.
    frames: Vec<NamedFrame>,
    /// The joints without `<mimic>`: the DOF, also for the stub after an error.
    coordinates: usize,
    /// The base body: the base link with every link welded to it, in the base link's frame.
    base_inertial: Inertial,
    welded: Vec<String>,
    snapped: Vec<String>,
}

impl<'u> Tree<'u> {
    /// Links the joints to their links and finds the root. Faults: duplicate links, joints
    /// to missing links, links with two parents, unsupported joint types, axes with no
    /// direction, several roots, cycles.
    fn resolve(cx: &mut Collector<'_>, urdf: &'u Urdf) -> Tree<'u> {
        let n = urdf.links.len();
        let mut link_index: BTreeMap<&str, usize> = BTreeMap::new();
        // The second definition is the error; the message names the first's place.
        let line = |cx: &Collector<'_>, at: usize| {
            let (l, c) = crate::error::line_col(cx.src, at);
            format!("{l}:{c}")
        };
        for (i, l) in urdf.links.iter().enumerate() {
            if let Some(first) = link_index.insert(l.name.as_str(), i) {
                let at = line(cx, urdf.links[first].at);
                cx.error(l.at, format!("link `{}` is defined twice (first at {at})", l.name));
                link_index.insert(l.name.as_str(), first);
            }
        }
        let mut joint_names: BTreeMap<&str, usize> = BTreeMap::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; n];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (ji, j) in urdf.joints.iter().enumerate() {
            if let Some(first) = joint_names.insert(j.name.as_str(), ji) {
                let at = line(cx, urdf.joints[first].at);
                cx.error(j.at, format!("joint `{}` is defined twice (first at {at})", j.name));
                joint_names.insert(j.name.as_str(), first);
            }
            let names: Vec<&str> = link_index.keys().copied().collect();
            let find = |cx: &mut Collector<'_>, name: &str, at: usize| -> Option<usize> {
                let found = link_index.get(name).copied();
                if found.is_none() {
                    let hint = super::toml::did_you_mean(name, &names);
                    cx.error(at, format!("joint `{}` refers to link `{name}`, which does not exist{hint}", j.name));
                }
                found
            };
            let (p, c) = (find(cx, &j.parent, j.parent_at), find(cx, &j.child, j.child_at));
            let (Some(p), Some(c)) = (p, c) else { continue };
            if let Some(other) = parent_joint[c] {
                let at = line(cx, urdf.joints[other].child_at);
                cx.error(
                    j.child_at,
                    format!(
                        "joint `{}`: link `{}` already has parent joint `{}` (at {at}): a link has one parent",
                        j.name, j.child, urdf.joints[other].name
                    ),
                );
                continue;
            }
            parent_joint[c] = Some(ji);
            children[p].push(ji);
            // A floating joint is the root's, from a `world` link, or nothing (checked below).
            if j.kind == Kind::Planar {
                cx.error(
                    j.kind_at,
                    format!(
                        "joint `{}`: type {} is not supported: use revolute, continuous, prismatic or fixed",
                        j.name,
                        j.kind.name()
                    ),
                );
            }
            if j.kind.movable() {
                let u = j.axis;
                let norm = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                if norm <= 1e-12 {
                    cx.error(j.axis_at, format!("joint `{}`: axis {u:?} has no direction", j.name));
                }
            }
        }
        let roots: Vec<usize> = (0..n).filter(|&l| parent_joint[l].is_none()).collect();
        // A joint that names a missing link leaves its child without a parent: no root count
        // on top of that error.
        let failed = cx.failed();
        match roots.as_slice() {
            _ if failed => {}
            [] if n > 0 => cx.file_error("the links form a cycle: no link is the root"),
            [] => cx.file_error("the URDF has no links"),
            [_] => {}
            many => {
                let names: Vec<&str> = many.iter().map(|&l| urdf.links[l].name.as_str()).collect();
                cx.error(
                    urdf.links[many[1]].at,
                    format!(
                        "link `{}`: the URDF has several roots ({}): every link but one must be the child of a joint",
                        urdf.links[many[1]].name,
                        names.join(", ")
                    ),
                );
            }
        }
        let root = roots.first().copied().unwrap_or(0);
        let world = if failed || roots.len() != 1 { None } else { Self::world_joint(cx, urdf, &children, root) };
        let tree = Tree { urdf, link_index, parent_joint, children, root, world };
        if cx.failed() {
            return tree;
        }
        // Every link must hang from the root: anything else sits on a cycle.
        let mut reach = vec![false; n];
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            reach[l] = true;
            stack.extend(tree.children[l].iter().map(|&j| tree.child_of(j)));
        }
        for (l, r) in reach.iter().enumerate() {
            if !r {
                let link = &urdf.links[l];
                cx.error(
                    link.at,
                    format!("link `{}` is not connected to the root (its joints form a cycle)", link.name),
                );
            }
        }
        tree
    }

    /// The joint by which the robot floats: the one `floating` joint, hanging the base from a
    /// root link without inertia (`world`) that has no other joint, with an identity origin
    /// (the base's pose is then q's). Any other floating joint is an error.
    fn world_joint(cx: &mut Collector<'_>, urdf: &Urdf, children: &[Vec<usize>], root: usize) -> Option<usize> {
        let floating: Vec<usize> = (0..urdf.joints.len()).filter(|&j| urdf.joints[j].kind == Kind::Floating).collect();
        let root_link = &urdf.links[root];
        let mut found = None;
        for &j in &floating {
            let joint = &urdf.joints[j];
            let fault = if joint.parent != root_link.name {
                Some(format!(
                    "joint `{}`: a floating joint must hang the robot from its root link (a `world` link), not from link `{}`",
                    joint.name, joint.parent
                ))
            } else if children[root].len() != 1 {
                Some(format!(
                    "joint `{}`: a floating joint's parent link `{}` must have no other joint: it stands for the world",
                    joint.name, joint.parent
                ))
            } else if root_link.inertial.as_ref().is_some_and(|i| i.mass != 0.0) {
                Some(format!(
                    "joint `{}`: its parent link `{}` has mass, but a floating joint's parent stands for the world",
                    joint.name, joint.parent
                ))
            } else if joint.origin != IDENTITY {
                Some(format!(
                    "joint `{}`: a floating joint's origin must be the identity (the base's pose is q's position and quaternion); move the offset into the links",
                    joint.name
                ))
            } else {
                None
            };
            match fault {
                Some(f) => cx.error(joint.kind_at, f),
                None => found = Some(j),
            }
        }
        found
    }

    fn child_of(&self, j: usize) -> usize {
        self.link_index[self.urdf.joints[j].child.as_str()]
    }

    fn parent_of(&self, j: usize) -> usize {
        self.link_index[self.urdf.joints[j].parent.as_str()]
    }

    fn movable(&self, j: usize) -> bool {
        self.urdf.joints[j].kind.movable()
    }

    /// The coupling of a modelled `<mimic>` joint, or an error where it cannot be modelled:
    /// its joint must exist, be modelled, be of the same type and not mimic another itself; a
    /// multiplier must not be 0 (any other is modelled: a revolute joint with one other than
    /// 1 or -1 turns by `sin(m q)` and `cos(m q)` of its own).
    fn mimic(
        &self,
        cx: &mut Collector<'_>,
        joint: &read::Joint,
        spec: &read::MimicSpec,
        modelled: &[Option<usize>],
    ) -> Option<super::Mimic> {
        let who = format!("joint `{}` mimics `{}`", joint.name, spec.joint);
        let Some(p) = self.urdf.joints.iter().position(|x| x.name == spec.joint) else {
            let names: Vec<&str> =
                self.urdf.joints.iter().filter(|x| x.kind.movable()).map(|x| x.name.as_str()).collect();
            let hint = super::toml::did_you_mean(&spec.joint, &names);
            cx.error(
                spec.joint_at,
                format!(
                    "{who}, which does not exist{hint}; or, to model every mimic joint as a free joint (Pinocchio's mimic=False), set mimic = \"independent\" (--mimic-independent)"
                ),
            );
            return None;
        };
        let primary = &self.urdf.joints[p];
        let fault = if !primary.kind.movable() {
            Some(format!("{who}, which is {}: a mimic joint follows a movable joint", primary.kind.name()))
        } else if modelled[p].is_none() {
            Some(format!("{who}, which is welded off the chain: name a tip below both, or weld this joint off too"))
        } else if primary.mimic.is_some() {
            Some(format!(
                "{who}, which mimics `{}` in turn: name the first joint directly",
                primary.mimic.as_ref().map_or("", |m| m.joint.as_str())
            ))
        } else if (joint.kind == Kind::Prismatic) != (primary.kind == Kind::Prismatic) {
            Some(format!("{who}: a {} joint cannot follow a {} one", joint.kind.name(), primary.kind.name()))
        } else {
            None
        };
        if let Some(f) = fault {
            cx.error(spec.joint_at, f);
            return None;
        }
        if spec.multiplier == 0.0 {
            cx.error(
                spec.multiplier_at,
                format!("{who} with multiplier 0: the joint never moves; make it a fixed joint"),
            );
            return None;
        }
        // A revolute multiplier within rounding of 1 or -1 is that: the joint then turns with
        // its primary's sine and cosine, where another multiplier takes sin(m q) of its own.
        let unit = joint.kind != Kind::Prismatic && (spec.multiplier.abs() - 1.0).abs() <= 1e-12;
        let multiplier = if unit { spec.multiplier.signum() } else { spec.multiplier };
        Some(super::Mimic { primary: modelled[p]?, multiplier, offset: spec.offset })
    }

    /// The frames named by the `frames` option: each link's frame in its body's link frame.
    fn named_frames(
        &self,
        cx: &mut Collector<'_>,
        names: &[String],
        body_of: &[usize],
        in_body: &[Frame],
        floating: bool,
    ) -> Vec<NamedFrame> {
        let mut out = Vec::new();
        for (k, name) in names.iter().enumerate() {
            if names[..k].contains(name) {
                cx.option_item_error("frames", k, format!("frame `{name}` is named twice in `frames`"));
                continue;
            }
            let Some(l) = self.find_link(cx, name, "frame", Some(k)) else { continue };
            match body_of[l] {
                // On a floating base the base body's links move with it: an IMU's frame.
                0 if floating => out.push(NamedFrame { name: name.clone(), joint: None, offset: in_body[l], surface: false }),
                0 => cx.option_item_error("frames", k, format!(
                    "frame link `{name}` is fixed to the base: on a fixed base its pose is constant and its Jacobian zero; name a link that moves (or float the base)"
                )),
                usize::MAX => {
                    cx.option_item_error("frames", k, format!("frame link `{name}` does not hang below the base link"))
                }
                b => out.push(NamedFrame { name: name.clone(), joint: Some(b - 1), offset: in_body[l], surface: false }),
            }
        }
        out
    }

    /// The deepest link welded into the body of `link` (the link itself when nothing is welded
    /// below it): the most joints down from it, the first in depth-first order (siblings by
    /// joint name) among equals.
    fn deepest_welded(&self, link: usize, body_of: &[usize]) -> usize {
        let mut best = (0, link);
        let mut stack = vec![(link, 0)];
        while let Some((l, depth)) = stack.pop() {
            if depth > best.0 {
                best = (depth, l);
            }
            for &j in self.children[l].iter().rev() {
                let c = self.child_of(j);
                if body_of[c] == body_of[link] {
                    stack.push((c, depth + 1));
                }
            }
        }
        best.1
    }

    /// The link an option (`tip`, `base`, `frames`) names, or an error about the option.
    fn find_link(&self, cx: &mut Collector<'_>, name: &str, what: &'static str, item: Option<usize>) -> Option<usize> {
        let found = self.link_index.get(name).copied();
        if found.is_none() {
            let names: Vec<&str> = self.link_index.keys().copied().collect();
            let hint = super::toml::did_you_mean(name, &names);
            let option = if what == "frame" { "frames" } else { what };
            let message = format!("{what} link `{name}` does not exist{hint}");
            match item {
                Some(k) => cx.option_item_error(option, k, message),
                None => cx.option_error(option, message),
            }
        }
        found
    }

    /// Floating a robot bolted to the world: a massless root link (`world`) with the robot
    /// welded below it by a fixed joint floats as one base body, whose frame (q's base pose) is
    /// the root link's, not the robot's first link's. Not wrong, but rarely meant: a warning at
    /// that joint, naming the link whose frame `base` would float instead.
    fn warn_of_a_floated_world(&self, cx: &mut Collector<'_>, options: &UrdfOptions) {
        let root = &self.urdf.links[self.root];
        let massless = root.inertial.as_ref().is_none_or(|i| i.mass == 0.0);
        let [only] = self.children[self.root].as_slice() else { return };
        let joint = &self.urdf.joints[*only];
        if !options.floating_base || !massless || joint.kind != Kind::Fixed {
            return;
        }
        cx.warn(
            joint.at,
            format!(
                "the base floats as link `{}`, the massless root, with `{}` welded to it by the fixed joint `{}`: q's base pose is `{}`'s frame, not `{}`'s; `base = \"{}\"` floats `{}`'s own frame",
                root.name, joint.child, joint.name, root.name, joint.child, joint.child, joint.child
            ),
        );
    }

    /// The link a misspelt name most likely means, as the did-you-mean hint offers it.
    fn closest_link(&self, name: &str) -> Option<usize> {
        let names: Vec<&str> = self.link_index.keys().copied().collect();
        super::toml::closest(name, &names).and_then(|n| self.link_index.get(n).copied())
    }

    /// The base link and the movable joints modelled: with a tip, those on the path from the
    /// base to it; without, every movable joint below the base, depth first with siblings
    /// sorted by joint name (Pinocchio's order, since urdfdom keeps child joints by name).
    fn path(&self, cx: &mut Collector<'_>, options: &UrdfOptions) -> Option<(usize, Vec<usize>)> {
        let base = match (&options.base, self.world) {
            (Some(b), None) => self.find_link(cx, b, "base", None),
            (Some(_), Some(j)) => {
                let joint = &self.urdf.joints[j];
                cx.option_error(
                    "base",
                    format!(
                        "the robot floats (joint `{}` hangs link `{}` from `{}`): its base is that link, so `base` cannot be set",
                        joint.name, joint.child, joint.parent
                    ),
                );
                None
            }
            (None, Some(j)) => Some(self.child_of(j)),
            (None, None) => {
                self.warn_of_a_floated_world(cx, options);
                Some(self.root)
            }
        };
        // An unknown tip is an error; the chain is still read, to the link the hint offers or
        // else as the whole tree, so that the macro's stub has the DOF the code most likely
        // expects and the error is the only one.
        let tip =
            options.tip.as_ref().and_then(|t| self.find_link(cx, t, "tip", None).or_else(|| self.closest_link(t)));
        let base = base?;
        let mut path = Vec::new();
        match tip {
            Some(t) => {
                let mut l = t;
                while l != base {
                    let Some(j) = self.parent_joint[l] else {
                        let (b, t) = (&self.urdf.links[base].name, &self.urdf.links[t].name);
                        cx.option_error("tip", format!("tip link `{t}` does not hang below base link `{b}`"));
                        return None;
                    };
                    path.push(j);
                    l = self.parent_of(j);
                }
                path.reverse();
            }
            None => {
                // Joints in preorder: each one, then everything below it, then its next sibling.
                let sorted = |l: usize| {
                    let mut below = self.children[l].clone();
                    if !self.urdf.document_order {
                        below.sort_by(|&a, &b| self.urdf.joints[a].name.cmp(&self.urdf.joints[b].name));
                    }
                    below
                };
                let mut stack: Vec<usize> = sorted(base).into_iter().rev().collect();
                while let Some(j) = stack.pop() {
                    path.push(j);
                    stack.extend(sorted(self.child_of(j)).into_iter().rev());
                }
            }
        }
        path.retain(|&j| self.movable(j));
        Some((base, path))
    }

    /// Gathers the links into bodies and writes each modelled joint as `P M(q) S`. Body 0 is
    /// the base; body k the link moved by the k-th modelled joint, with every link welded to it
    /// by a fixed joint or by a movable joint that is not modelled (at its zero position).
    fn chain(&self, cx: &mut Collector<'_>, (base, path): &(usize, Vec<usize>), options: &UrdfOptions) -> Chain {
        let urdf = self.urdf;
        let n = urdf.links.len();
        let mut modelled: Vec<Option<usize>> = vec![None; urdf.joints.len()];
        for (k, &j) in path.iter().enumerate() {
            modelled[j] = Some(k);
        }
        let mut body_of = vec![usize::MAX; n];
        let mut in_body = vec![IDENTITY; n]; // link frame in its body's frame
        let mut welded = Vec::new();
        let mut snapped = Vec::new();
        let tolerance = options.snap_tolerance.unwrap_or(super::DEFAULT_SNAP_TOLERANCE);
        body_of[*base] = 0;
        let mut stack = vec![*base];
        while let Some(l) = stack.pop() {
            for &j in self.children[l].iter().rev() {
                let joint = &urdf.joints[j];
                let c = self.child_of(j);
                if let Some(k) = modelled[j] {
                    body_of[c] = k + 1;
                    in_body[c] = IDENTITY;
                } else {
                    if joint.kind.movable() {
                        welded.push(format!(
                            "joint `{}` ({}) welded at 0 with link `{}`",
                            joint.name,
                            joint.kind.name(),
                            joint.child
                        ));
                    }
                    let what = format!("joint `{}` origin", joint.name);
                    let origin = snap(joint.origin, joint.rpy, tolerance, &what, joint.at, &mut snapped);
                    body_of[c] = body_of[l];
                    in_body[c] = frame_mul(&in_body[l], &origin);
                }
                stack.push(c);
            }
        }
        welded.sort();
        let movable_path = path.clone();
        validate::chain_length(cx, movable_path.len(), || {
            movable_path.get(validate::MAX_JOINTS).map(|&j| urdf.joints[j].at)
        });

        let mut joints = Vec::new();
        for (k, &j) in movable_path.iter().enumerate() {
            let joint = &urdf.joints[j];
            let spec = joint.mimic.as_ref().filter(|_| !options.mimic_independent);
            let mimic = spec.and_then(|spec| self.mimic(cx, joint, spec, &modelled));
            if joint.damping < 0.0 || joint.friction < 0.0 {
                cx.error(
                    joint.dynamics_at,
                    format!("joint `{}`: <dynamics> damping and friction must not be negative", joint.name),
                );
            }
            if mimic.is_some() && joint.spring.is_some() {
                cx.error(joint.at, format!("joint `{}`: a spring on a coupled joint is not modelled", joint.name));
            }
            let u = joint.axis;
            let norm = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
            let u = u.map(|v| v / norm);
            let axis = format!("joint `{}` axis", joint.name);
            let align = snap(z_to(u), None, tolerance, &axis, joint.at, &mut snapped);
            let what = format!("joint `{}` origin", joint.name);
            let origin = snap(joint.origin, joint.rpy, tolerance, &what, joint.at, &mut snapped);
            let mut before = frame_mul(&frame_mul(&in_body[self.parent_of(j)], &origin), &align);
            // A mimic joint's offset is a constant motion about or along its axis: it goes
            // into P, so that M follows the primary's coordinate alone.
            if let Some(offset) = spec.map(|m| m.offset).filter(|o| *o != 0.0) {
                let shift = match joint.kind {
                    Kind::Prismatic => super::translate(0.0, 0.0, offset),
                    _ => super::rot_z((offset.cos(), offset.sin())),
                };
                before = frame_mul(&before, &shift);
            }
            let parts: Vec<(Frame, Inertial)> =
                (0..n).filter(|&l| body_of[l] == k + 1).map(|l| (in_body[l], link_inertial(&urdf.links[l]))).collect();
            joints.push(Joint {
                name: joint.name.clone(),
                kind: if joint.kind == Kind::Prismatic { JointKind::Prismatic } else { JointKind::Revolute },
                parent: body_of[self.parent_of(j)].checked_sub(1),
                mimic,
                before,
                angle_offset: 0.0,
                after: transpose_rotation(&align),
                dh: None,
                limits: if joint.kind == Kind::Continuous { None } else { joint.limits },
                continuous: joint.kind == Kind::Continuous,
                velocity_limit: joint.velocity_limit,
                effort_limit: joint.effort_limit,
                inertial: combine(&parts),
                actuator: Actuator { rotor_inertia: joint.armature, ..Actuator::default() },
                friction: if options.joint_friction {
                    JointFriction { viscous: joint.damping, coulomb: joint.friction }
                } else {
                    JointFriction::default()
                },
                location: Some(crate::error::line_col(cx.src, joint.at)),
                spring: joint.spring.map(|(stiffness, reference)| super::Spring { stiffness, reference }),
                symbolic: None,
            });
        }
        // A floating base may be a single rigid body; a fixed one needs a joint to move.
        if joints.is_empty() && !options.floating_base && self.world.is_none() {
            cx.file_error("the chain has no movable joint");
        }
        let base_parts: Vec<(Frame, Inertial)> =
            (0..n).filter(|&l| body_of[l] == 0).map(|l| (in_body[l], link_inertial(&urdf.links[l]))).collect();
        let base_inertial = combine(&base_parts);
        // The tip: the link named as the chain's end, or the child of the last movable joint.
        let tip = options
            .tip
            .as_ref()
            .and_then(|t| self.link_index.get(t.as_str()))
            .filter(|&&l| body_of[l] == joints.len())
            .map_or(IDENTITY, |&l| in_body[l]);
        // A tree's frames: for each joint with no joint below it, in joint order, the deepest
        // link welded to its child link (a foot below the calf, a fingertip), or the child link.
        let has_child: Vec<bool> = (0..joints.len()).map(|k| joints.iter().any(|j| j.parent == Some(k))).collect();
        let is_chain = joints.iter().enumerate().all(|(k, j)| j.parent == k.checked_sub(1));
        let mut frames = if let Some(names) = &options.frames {
            self.named_frames(cx, names, &body_of, &in_body, options.floating_base || self.world.is_some())
        } else if is_chain {
            Vec::new()
        } else {
            path.iter()
                .enumerate()
                .filter(|&(k, _)| !has_child[k])
                .map(|(k, &j)| {
                    let l = self.deepest_welded(self.child_of(j), &body_of);
                    NamedFrame { name: urdf.links[l].name.clone(), joint: Some(k), offset: in_body[l], surface: false }
                })
                .collect()
        };
        mark_surfaces(cx, &mut frames, &options.surface_contacts);
        let coordinates = path.iter().filter(|&&j| options.mimic_independent || urdf.joints[j].mimic.is_none()).count();
        if options.snap_tolerance.is_none() {
            warn_of_snapping(cx, &snapped, tolerance);
        }
        let snapped = snapped.into_iter().map(|s| s.text).collect();
        Chain { joints, tip, frames, coordinates, base_inertial, welded, snapped }
    }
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
        let pose = |rpy: [f64; 3]| {
            let r = read::rpy_matrix(rpy);
            let mut t = IDENTITY;
            for i in 0..3 {
                t[i][..3].copy_from_slice(&r[i]);
            }
            t
        };
        let t = pose([0.0, std::f64::consts::FRAC_PI_2, 0.0]);
        assert!((t[2][0] + 1.0).abs() < 1e-15);
        let mut log = Vec::new();
        let s = snap(pose([0.0, UR5_HALF_PI, 0.0]), None, 1e-9, "j", 0, &mut log);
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
    fn inconsistent_inertia_is_a_warning_unless_strict() {
        // Someone else's file is taken as it is: the triangle inequality broken, or a tensor
        // indefinite (a milligram placeholder link), is a warning; strict, an error.
        let strict = UrdfOptions { strict_consistency: true, ..UrdfOptions::default() };
        for (inertia, says) in [
            ("ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"", "is not physically consistent"),
            (
                "ixx=\"2e-8\" ixy=\"6e-8\" ixz=\"0\" iyy=\"3e-8\" iyz=\"0\" izz=\"4e-8\"",
                "is not positive semi-definite",
            ),
        ] {
            let body = [
                link("base", 0.0, "0 0 0", "0 0 0", ZERO_I),
                link("a", 1.0, "0 0 0", "0 0 0", inertia),
                joint("j", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1"),
            ]
            .join("\n");
            let r = parse(&body, None).unwrap();
            assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
            assert!(r.warnings[0].message.contains(says), "{:?}", r.warnings);
            let e = parse_urdf(&urdf(&body), "t.urdf", &strict).unwrap_err().to_string();
            assert!(e.contains(&format!("link `a`: the inertia tensor {says}")), "{e}");
        }
        // A tensor within rounding of zero is no fault at all (iCub's head: +-2.4e-35).
        let noise = "ixx=\"2.4e-35\" ixy=\"0\" ixz=\"0\" iyy=\"-2.4e-35\" iyz=\"0\" izz=\"0\"";
        let body = [
            link("base", 0.0, "0 0 0", "0 0 0", ZERO_I),
            link("a", 1.0, "0 0 0.1", "0 0 0", ZERO_I),
            link("b", 0.0, "0 0 0", "0 0 0", noise),
            joint("j", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1"),
            joint("k", "fixed", "a", "b", "0 0 0", "0 0 0", "0 0 1"),
        ]
        .join("\n");
        let r = parse_urdf(&urdf(&body), "t.urdf", &strict).unwrap();
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    }

    #[test]
    fn tree_errors_are_clear() {
        let base = link("base", 0.0, "0 0 0", "0 0 0", ZERO_I);
        let (a, b) = (link("a", 1.0, "0 0 0", "0 0 0", ZERO_I), link("b", 1.0, "0 0 0", "0 0 0", ZERO_I));
        let ja = joint("ja", "revolute", "base", "a", "0 0 0", "0 0 0", "0 0 1");
        let jb = joint("jb", "revolute", "base", "b", "0 0 0", "0 0 0", "0 1 0");
        let branch = [base.clone(), a.clone(), b.clone(), ja.clone(), jb.clone()].join("\n");
        // Without a tip the whole tree is modelled: both joints hang from the base.
        let tree = parse(&branch, None).unwrap();
        assert_eq!(
            tree.joints.iter().map(|j| (j.name.as_str(), j.parent)).collect::<Vec<_>>(),
            [("ja", None), ("jb", None)]
        );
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
        // A floating joint from a massless root: the robot floats, here a single body.
        let free =
            parse(&format!("{base}\n{a}\n{}", joint("jf", "floating", "base", "a", "0 0 0", "0 0 0", "0 0 1")), None)
                .expect("a floating body");
        assert!(free.floating_base && free.joints.is_empty());
        let below = [
            base.clone(),
            a.clone(),
            b.clone(),
            ja.clone(),
            joint("jf", "floating", "a", "b", "0 0 0", "0 0 0", "0 0 1"),
        ];
        let e = parse(&below.join("\n"), None).unwrap_err().to_string();
        assert!(e.contains("must hang the robot from its root link"), "{e}");
        let loc = parse(&missing, None).unwrap_err();
        assert!(loc.diagnostics[0].location.is_some(), "URDF errors point at the element");
    }

    /// A small valid arm; each case below breaks one thing in it.
    const ARM: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
"#;

    /// The diagnostics of a broken ARM, as `LINE:COL: message`.
    fn faults(text: &str) -> Vec<String> {
        let e = parse_urdf(text, "arm.urdf", &UrdfOptions::default()).unwrap_err();
        e.diagnostics
            .iter()
            .map(|d| {
                let (l, c) = d.location.unwrap_or_else(|| panic!("unlocated: {d}"));
                format!("{l}:{c}: {}", d.message)
            })
            .collect()
    }

    /// Where `needle` starts in `text`, as `LINE:COL`.
    fn at(text: &str, needle: &str) -> String {
        let (l, c) = crate::error::line_col(text, text.find(needle).unwrap_or_else(|| panic!("{needle}")));
        format!("{l}:{c}")
    }

    fn one_fault(text: &str, needle: &str, says: &str) {
        let f = faults(text);
        assert_eq!(f.len(), 1, "{f:#?}");
        assert!(
            f[0].starts_with(&format!("{}: ", at(text, needle))),
            "{} expected at {}: {f:?}",
            says,
            at(text, needle)
        );
        assert!(f[0].contains(says), "{f:?}");
    }

    #[test]
    fn the_arm_reads() {
        let r = parse_urdf(ARM, "arm.urdf", &UrdfOptions::default()).unwrap();
        assert_eq!(r.dof(), 1);
        assert_eq!(r.joints[0].limits, Some([-2.0, 2.0]));
        assert_eq!(r.joints[0].inertial.com, [0.0, 0.0, 0.2]);
    }

    #[test]
    fn xml_syntax_errors_are_located() {
        // Cut short: the fault is at the end of what is there.
        let cut = &ARM[..ARM.find("<limit").unwrap()];
        let f = faults(cut);
        assert_eq!(f.len(), 1, "{f:?}");
        let end = crate::error::line_col(cut, cut.trim_end().len());
        assert!(f[0].starts_with(&format!("{}:{}: XML syntax", end.0, end.1)), "{f:?}");
        assert!(f[0].contains("cut short"), "{f:?}");
        // An unclosed tag: roxmltree names the mismatch where the wrong close tag stands.
        let unclosed = ARM.replace("</inertial>", "");
        let f = faults(&unclosed);
        assert!(f[0].starts_with(&format!("{}: XML syntax", at(&unclosed, "</link>"))), "{f:?}");
        // A bad attribute: no quotes.
        let bad = ARM.replace("<mass value=\"2.0\"/>", "<mass value=2.0/>");
        let f = faults(&bad);
        assert_eq!(f.len(), 1);
        assert!(f[0].starts_with(&format!("{}: XML syntax", at(&bad, "2.0/>"))), "{f:?}");
    }

    #[test]
    fn values_are_located() {
        one_fault(&ARM.replace("\"revolute\"", "\"revolve\""), "revolve", "unknown joint type `revolve`");
        one_fault(&ARM.replace("\"revolute\"", "\"revolve\""), "revolve", "did you mean `revolute`?");
        one_fault(&ARM.replace("xyz=\"0 1 0\"", "xyz=\"0 one 0\""), "0 one 0", "`one` is not a finite number");
        one_fault(&ARM.replace("xyz=\"0 1 0\"", "xyz=\"0 1\""), "0 1\"", "must be 3 numbers");
        one_fault(&ARM.replace("<mass value=\"2.0\"/>", ""), "<inertial>", "needs a <mass value=");
        one_fault(&ARM.replace("value=\"2.0\"", "value=\"nan\""), "nan", "not a finite number");
        one_fault(&ARM.replace(" izz=\"0.01\"", ""), "<inertia ", "needs a `izz` attribute");
        one_fault(&ARM.replace("<parent link=\"base\"/>", ""), "<joint", "needs a <parent link=");
        one_fault(&ARM.replace("<child link=\"upper\"/>", "<child/>"), "<child/>", "needs a `link` attribute");
        // Misspelt names: an attribute that would silently read as its default, an element.
        one_fault(&ARM.replace("<axis xyz=", "<axis xzy="), "xzy", "unknown attribute `xzy` of <axis>");
        one_fault(
            &ARM.replace("<origin xyz=\"0 0 0.1\"", "<orign xyz=\"0 0 0.1\""),
            "<orign",
            "did you mean `origin`?",
        );
        one_fault(&ARM.replace("upper=\"2\"", "upper=\"-3\""), "<limit", "`upper` (-3) is below `lower` (-2)");
        one_fault(
            &ARM.replace("\"revolute\"", "\"floating\""),
            "floating",
            "a floating joint's origin must be the identity",
        );
        one_fault(&ARM.replace("\"revolute\"", "\"planar\""), "planar", "type planar is not supported");
        one_fault(
            &ARM.replace("<robot name=\"arm\">", "<robot name=\"arm\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:property name=\"l\" value=\"1\"/>"),
            "<xacro:property",
            "expand the file first",
        );
        one_fault(&ARM.replace("xyz=\"0 0 0.2\"", "xyz=\"0 0 ${l}\""), "0 0 ${l}", "unexpanded xacro expression");
        // Extensions are not faults: simulator attributes and elements are skipped.
        let extended = ARM
            .replace(
                "<axis xyz=\"0 1 0\"/>",
                "<axis xyz=\"0 1 0\"/>\n    <dynamics damping=\"0.1\" K=\"7\" mu_coulomb=\"0\"/>",
            )
            .replace("</robot>", "  <gazebo reference=\"upper\"><material>Gazebo/Red</material></gazebo>\n</robot>");
        assert!(parse_urdf(&extended, "arm.urdf", &UrdfOptions::default()).is_ok());
    }

    /// `<dynamics damping friction>` is the joint's friction, unless `joint_friction` is off.
    #[test]
    fn joint_friction_can_be_left_out() {
        let with = ARM.replace(
            "<axis xyz=\"0 1 0\"/>",
            "<axis xyz=\"0 1 0\"/>\n    <dynamics damping=\"0.1\" friction=\"0.3\"/>",
        );
        let r = parse_urdf(&with, "arm.urdf", &UrdfOptions::default()).unwrap();
        assert_eq!((r.joints[0].viscous(), r.joints[0].coulomb()), (0.1, [0.3, -0.3]));
        let off = UrdfOptions { joint_friction: false, ..UrdfOptions::default() };
        let r = parse_urdf(&with, "arm.urdf", &off).unwrap();
        assert!(!r.joints[0].has_friction());
    }

    /// Two fingers on the arm's link, the second following the first: the tree has three
    /// joints and two coordinates; offsets fold into P; what cannot be modelled is located.
    #[test]
    fn mimic_joints_are_coupled() {
        let finger = |name: &str, kind: &str, mimic: &str| {
            let link = link(
                &format!("{name}_link"),
                0.1,
                "0 0 0.02",
                "0 0 0",
                "ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"",
            );
            let joint = joint(name, kind, "upper", &format!("{name}_link"), "0 0 0.3", "0 0 0", "1 0 0")
                .replace("</joint>", &format!("{mimic}</joint>"));
            format!("{link}\n{joint}")
        };
        let arm = |a: &str, b: &str| ARM.replace("</robot>", &format!("{a}\n{b}\n</robot>"));
        let text = arm(
            &finger("fa", "prismatic", ""),
            &finger("fb", "prismatic", "<mimic joint=\"fa\" multiplier=\"-1\" offset=\"0.01\"/>"),
        );
        let r = parse_urdf(&text, "arm.urdf", &UrdfOptions::default()).unwrap();
        assert_eq!((r.joints.len(), r.dof()), (3, 2));
        assert_eq!(r.joints[2].mimic, Some(crate::robot::Mimic { primary: 1, multiplier: -1.0, offset: 0.01 }));
        let independent = UrdfOptions { mimic_independent: true, ..UrdfOptions::default() };
        let free = parse_urdf(&text, "arm.urdf", &independent).unwrap();
        assert_eq!((free.joints.len(), free.dof(), free.joints[2].mimic), (3, 3, None));
        assert_eq!(r.coupling(), vec![(0, 1.0), (1, 1.0), (1, -1.0)]);
        // The offset moves P along the axis: fb's P ends 0.01 further along its z than fa's.
        let (pa, pb) = (r.joints[1].before, r.joints[2].before);
        assert!((0..3).all(|i| (pb[i][3] - pa[i][3] - 0.01 * pa[i][2]).abs() < 1e-15));
        let revolute =
            arm(&finger("fa", "revolute", ""), &finger("fb", "revolute", "<mimic joint=\"fa\" multiplier=\"0.5\"/>"));
        let coupled = parse_urdf(&revolute, "arm.urdf", &UrdfOptions::default()).unwrap();
        assert_eq!(coupled.joints[2].mimic.map(|m| m.multiplier), Some(0.5));
        let still =
            arm(&finger("fa", "revolute", ""), &finger("fb", "revolute", "<mimic joint=\"fa\" multiplier=\"0\"/>"));
        let f = faults(&still);
        assert!(
            f.len() == 1 && f[0].contains("with multiplier 0: the joint never moves; make it a fixed joint"),
            "{f:?}"
        );
        let mixed = arm(&finger("fa", "revolute", ""), &finger("fb", "prismatic", "<mimic joint=\"fa\"/>"));
        one_fault(&mixed, "fa\"/>", "a prismatic joint cannot follow a revolute one");
        let chained = arm(
            &finger("fa", "prismatic", "<mimic joint=\"fb\"/>"),
            &finger("fb", "prismatic", "<mimic joint=\"shoulder\"/>"),
        );
        assert!(
            faults(&chained).iter().any(|f| f.contains("which mimics `shoulder` in turn")),
            "{:?}",
            faults(&chained)
        );
        // With a tip that welds the primary off the chain, its follower on the chain is refused.
        let options = UrdfOptions { tip: Some("fb_link".into()), ..UrdfOptions::default() };
        let e = parse_urdf(&text, "arm.urdf", &options).unwrap_err().to_string();
        assert!(e.contains("joint `fb` mimics `fa`, which is welded off the chain"), "{e}");
    }

    #[test]
    fn tree_and_chain_errors_are_located() {
        one_fault(
            &ARM.replace("<child link=\"upper\"/>", "<child link=\"uper\"/>"),
            "uper\"/>",
            "link `uper`, which does not exist, did you mean `upper`?",
        );
        let twice = ARM.replace("<link name=\"base\"/>", "<link name=\"base\"/>\n  <link name=\"upper\"/>");
        let f = faults(&twice);
        assert!(f[0].contains("link `upper` is defined twice"), "{f:?}");
        // Both places: the second definition is the error, and it names the first's.
        let first = twice.find("<link name=\"upper\"/>").unwrap();
        let (l, c) = crate::error::line_col(&twice, first);
        assert!(f[0].starts_with(&format!("{}: ", at(&twice, "<link name=\"upper\">"))), "{f:?}");
        assert!(f[0].contains(&format!("(first at {l}:{c})")), "{f:?}");
        // A joint defined twice, and a link given a second parent: both places named.
        let joint = twice.replace("<link name=\"upper\"/>\n", "");
        let shoulder = joint.find("<joint name=\"shoulder\"").unwrap();
        let copy = &joint[shoulder..joint.find("</joint>").unwrap() + "</joint>".len()];
        let again = joint.replace(
            "</robot>",
            &format!(
                "{}\n</robot>",
                copy.replace("<child link=\"upper\"/>", "<child link=\"base\"/>")
                    .replace("<parent link=\"base\"/>", "<parent link=\"upper\"/>")
            ),
        );
        let f = faults(&again);
        let (l, c) = crate::error::line_col(&again, shoulder);
        assert!(
            f.iter()
                .any(|f| f.contains("joint `shoulder` is defined twice") && f.contains(&format!("(first at {l}:{c})"))),
            "{f:?}"
        );
        let two_parents =
            joint.replace("</robot>", &format!("{}\n</robot>", copy.replace("name=\"shoulder\"", "name=\"elbow\"")));
        let f = faults(&two_parents);
        let child = two_parents.find("<child link=\"upper\"/>").unwrap() + "<child link=\"".len();
        let (l, c) = crate::error::line_col(&two_parents, child);
        assert!(
            f.iter().any(|f| f.contains("already has parent joint `shoulder`") && f.contains(&format!("(at {l}:{c})"))),
            "{f:?}"
        );
        let mimic = ARM.replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1 0\"/>\n    <mimic joint=\"shoulderr\"/>");
        one_fault(
            &mimic,
            "shoulderr",
            "joint `shoulder` mimics `shoulderr`, which does not exist, did you mean `shoulder`?",
        );
        one_fault(&ARM.replace("xyz=\"0 1 0\"", "xyz=\"0 0 0\""), "0 0 0\"/>\n    <limit", "has no direction");
        let heavy = ARM.replace("izz=\"0.01\"", "izz=\"0.5\"");
        let strict = UrdfOptions { strict_consistency: true, ..UrdfOptions::default() };
        let e = parse_urdf(&heavy, "arm.urdf", &strict).unwrap_err();
        let d = &e.diagnostics[0];
        assert_eq!(e.diagnostics.len(), 1, "{e}");
        assert_eq!(d.location.map(|(l, c)| format!("{l}:{c}")), Some(at(&heavy, "<inertia ")), "{e}");
        assert!(d.message.contains("link `upper`: the inertia tensor is not physically consistent"), "{e}");
        let negative = ARM.replace("value=\"2.0\"", "value=\"-2.0\"");
        one_fault(&negative, "-2.0", "link `upper`: `mass` must not be negative, found -2");
    }

    #[test]
    fn versions_1_1_and_1_2() {
        // 1.1: quat_xyzw, a quarter turn about z here; not together with rpy.
        let q = ARM.replace("<robot name=\"arm\">", "<robot name=\"arm\" version=\"1.1\">").replace(
            "<origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/>",
            "<origin xyz=\"0 0 0.1\" quat_xyzw=\"0 0 0.7071067811865476 0.7071067811865476\"/>",
        );
        let r = parse_urdf(&q, "arm.urdf", &UrdfOptions::default()).unwrap();
        // The axis y turned a quarter about z is -x: P maps the joint's z to the parent's -x.
        let p = r.joints[0].before;
        assert!((p[0][2] + 1.0).abs() < 1e-12 && p[1][2].abs() < 1e-12, "{p:?}");
        let both = q.replace("quat_xyzw=", "rpy=\"0 0 0\" quat_xyzw=");
        one_fault(&both, "quat_xyzw", "both `rpy` and `quat_xyzw`");
        // Before 1.1 quat_xyzw is not an attribute URDF reads, so it is not read.
        let old = q.replace(" version=\"1.1\"", "");
        assert_eq!(parse_urdf(&old, "arm.urdf", &UrdfOptions::default()).unwrap().joints[0].before[0][2], 0.0);
        // 1.2: omitted bounds mean none; an unknown version is an error.
        let open =
            ARM.replace("<robot name=\"arm\">", "<robot name=\"arm\" version=\"1.2\">").replace(" lower=\"-2\"", "");
        assert_eq!(parse_urdf(&open, "arm.urdf", &UrdfOptions::default()).unwrap().joints[0].limits, None);
        one_fault(
            &ARM.replace("<robot name=\"arm\">", "<robot name=\"arm\" version=\"2.0\">"),
            "2.0\">",
            "version `2.0` is not supported",
        );
    }

    /// A URDF chain of `n` revolute joints `j1 .. jn`, each moving a 1 kg link.
    fn chain(n: usize) -> String {
        let mut s = String::from("<robot name=\"long\">\n<link name=\"l0\"/>\n");
        for k in 1..=n {
            s += &format!(
                "<link name=\"l{k}\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n<joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/><axis xyz=\"0 0 1\"/></joint>\n",
                k - 1
            );
        }
        s + "</robot>\n"
    }

    #[test]
    fn at_most_128_joints() {
        assert_eq!(parse_urdf(&chain(128), "long.urdf", &UrdfOptions::default()).unwrap().dof(), 128);
        let text = chain(129);
        one_fault(&text, "<joint name=\"j129\"", "the robot has 129 movable joints, and at most 128 are supported");
    }

    /// A floating base's six coordinates count towards the limit: an expression's dependency
    /// set is one bit per coordinate, so 123 joints on a free flyer once overflowed its mask
    /// (a panic in debug builds, wrong dependencies in release).
    /// Floating a robot bolted to `world` floats the world link's frame: a warning at the fixed
    /// joint, none when `base` names the robot's own first link, and none on a fixed base.
    #[test]
    fn floating_a_robot_bolted_to_the_world_is_a_warning() {
        let bolted = ARM.replace(
            "<link name=\"base\"/>",
            "<link name=\"world\"/>\n  <joint name=\"bolt\" type=\"fixed\">\n    <parent link=\"world\"/>\n    <child link=\"base\"/>\n    <origin xyz=\"0 0 0.5\"/>\n  </joint>\n  <link name=\"base\"/>",
        );
        let floating = UrdfOptions { floating_base: true, ..UrdfOptions::default() };
        let r = parse_urdf(&bolted, "arm.urdf", &floating).unwrap();
        assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
        let w = &r.warnings[0];
        assert_eq!(w.location.map(|(l, c)| format!("{l}:{c}")), Some(at(&bolted, "<joint name=\"bolt\"")));
        assert!(w.message.contains("floats as link `world`") && w.message.contains("`base = \"base\"`"), "{w}");
        let own = UrdfOptions { base: Some("base".into()), ..floating };
        assert!(parse_urdf(&bolted, "arm.urdf", &own).unwrap().warnings.is_empty());
        assert!(parse_urdf(&bolted, "arm.urdf", &UrdfOptions::default()).unwrap().warnings.is_empty());
    }

    #[test]
    fn at_most_122_joints_on_a_floating_base() {
        let floating = UrdfOptions { floating_base: true, ..UrdfOptions::default() };
        assert_eq!(crate::parse_with(&chain(122), "long.urdf", &floating).unwrap().dof(), 122);
        let text = chain(123);
        // The same chain on a fixed base is in range.
        assert_eq!(crate::parse_with(&text, "long.urdf", &UrdfOptions::default()).unwrap().dof(), 123);
        let e = crate::parse_with(&text, "long.urdf", &floating).unwrap_err();
        assert_eq!(e.diagnostics.len(), 1, "{e}");
        let d = &e.diagnostics[0];
        assert_eq!(d.location.map(|(l, c)| format!("{l}:{c}")), Some(at(&text, "<joint name=\"j123\"")), "{e}");
        assert!(d.message.contains("123 independent joints, and at most 122 are supported on a floating base"), "{e}");
        assert!(d.message.contains("joint `j123` is the first past the limit"), "{e}");
        // Hung from a `world` link by a floating joint, without the option, likewise.
        let world = text.replacen(
            "<link name=\"l0\"/>",
            "<link name=\"world\"/><link name=\"l0\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link><joint name=\"free\" type=\"floating\"><parent link=\"world\"/><child link=\"l0\"/></joint>",
            1,
        );
        let e = crate::parse_with(&world, "long.urdf", &UrdfOptions::default()).unwrap_err();
        assert!(e.diagnostics[0].message.contains("at most 122 are supported on a floating base"), "{e}");
    }
}
