//! Reading URDF XML into typed elements that keep where they came from.
//!
//! roxmltree parses the XML and keeps the byte range of every element and attribute, so each
//! fault is reported at its `FILE:LINE:COL`: XML syntax, unknown joint types, values that are
//! not numbers, missing required elements and attributes, and misspelt element or attribute
//! names (with a hint). Faults are collected, not stopped at the first. Elements that play no
//! part in the dynamics (`visual`, `collision`, `material`, `gazebo`, `transmission`, ...) are
//! not read.
//!
//! URDF versions 1.0 to 1.2 are read as urdfdom reads them: `quat_xyzw` on `<origin>` from 1.1
//! (not together with `rpy`), and from 1.2 omitted limits mean no limit.

use roxmltree::{Document, Node};

use super::super::Frame;
use super::super::toml::did_you_mean;
use crate::error::Collector;

/// A URDF document: its links and joints in file order.
pub(crate) struct Urdf {
    pub name: String,
    /// Whether the joints are numbered in document order (MJCF's, MuJoCo's dof order) rather
    /// than depth first with siblings by name (a URDF's, Pinocchio's order).
    pub document_order: bool,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
}

/// A `<link>`.
pub(crate) struct Link {
    pub name: String,
    /// The element's offset.
    pub at: usize,
    pub inertial: Option<Inertial>,
}

/// A link's `<inertial>`: the inertial frame in the link frame, the mass, and the tensor about
/// the centre of mass in the inertial frame's axes (tensor elements, as URDF writes them).
pub(crate) struct Inertial {
    pub origin: Frame,
    pub mass: f64,
    pub tensor: [[f64; 3]; 3],
    /// Offsets of the `<origin>` (or the `<inertial>` without one), `<mass>` and `<inertia>`.
    pub origin_at: usize,
    pub mass_at: usize,
    pub inertia_at: usize,
}

/// A joint type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

impl Kind {
    pub fn movable(self) -> bool {
        matches!(self, Kind::Revolute | Kind::Continuous | Kind::Prismatic)
    }
    pub fn name(self) -> &'static str {
        match self {
            Kind::Revolute => "revolute",
            Kind::Continuous => "continuous",
            Kind::Prismatic => "prismatic",
            Kind::Fixed => "fixed",
            Kind::Floating => "floating",
            Kind::Planar => "planar",
        }
    }
}

/// A `<joint>`.
pub(crate) struct Joint {
    pub name: String,
    pub at: usize,
    pub kind: Kind,
    /// The offset of the `type` attribute's value.
    pub kind_at: usize,
    pub parent: String,
    pub parent_at: usize,
    pub child: String,
    pub child_at: usize,
    /// The child link's frame in the parent link's frame at q = 0.
    pub origin: Frame,
    /// The origin's roll, pitch and yaw when it is written as `rpy` (not `quat_xyzw`): snapping
    /// works on the angles, so that the rotation stays one.
    pub rpy: Option<[f64; 3]>,
    /// The axis in the joint frame, as written (not normalised), and where it is written.
    pub axis: [f64; 3],
    pub axis_at: usize,
    /// `[lower, upper]` when the file gives a proper interval.
    pub limits: Option<[f64; 2]>,
    /// `<limit velocity effort>` when given and positive.
    pub velocity_limit: Option<f64>,
    pub effort_limit: Option<f64>,
    /// `<dynamics damping friction>`, and where it is.
    pub damping: f64,
    pub friction: f64,
    pub dynamics_at: usize,
    /// `<mimic joint multiplier offset>`: `q = multiplier q_joint + offset`, and where the
    /// `joint` attribute's value is.
    pub mimic: Option<MimicSpec>,
    /// Rotor inertia on the joint's diagonal of M (MJCF's `armature`; 0 in a URDF).
    pub armature: f64,
    /// A spring's stiffness and reference (MJCF's `stiffness` and `springref`; none in a URDF).
    pub spring: Option<(f64, f64)>,
}

/// What a `<mimic>` element says.
pub(crate) struct MimicSpec {
    pub joint: String,
    pub joint_at: usize,
    pub multiplier: f64,
    pub multiplier_at: usize,
    pub offset: f64,
}

/// The elements of each kind that are read, and the ones that are known and skipped. A child
/// element with another name is a typo when it is close to one of these (an error with a hint),
/// and an extension otherwise (skipped).
const ROBOT_CHILDREN: (&[&str], &[&str]) = (&["link", "joint"], &["material", "gazebo", "transmission"]);
const LINK_CHILDREN: (&[&str], &[&str]) = (&["inertial"], &["visual", "collision"]);
const INERTIAL_CHILDREN: (&[&str], &[&str]) = (&["origin", "mass", "inertia"], &[]);
const JOINT_CHILDREN: (&[&str], &[&str]) =
    (&["origin", "parent", "child", "axis", "limit", "dynamics", "mimic"], &["calibration", "safety_controller"]);

const JOINT_TYPES: [&str; 6] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar"];

struct Reader<'c, 'a> {
    cx: &'c mut Collector<'a>,
    /// (major, minor) of the `version` attribute; 1.0 when absent.
    version: (u32, u32),
}

/// Reads a URDF, recording every fault in `cx`. Returns `None` when the XML itself cannot be
/// read; otherwise the elements read, faults or not.
pub(crate) fn read(cx: &mut Collector<'_>, src: &str) -> Option<Urdf> {
    let options = roxmltree::ParsingOptions { allow_dtd: true, ..Default::default() };
    let doc = match Document::parse_with_options(src, options) {
        Ok(d) => d,
        Err(e) => {
            syntax_error(cx, src, &e);
            return None;
        }
    };
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        cx.error(root.range().start, format!("the root element is <{}>: a URDF is a <robot>", root.tag_name().name()));
        return None;
    }
    let mut r = Reader { cx, version: (1, 0) };
    r.version = r.version_of(root);
    let name = r.required(root, "name", "<robot>").map_or_else(String::new, |(v, _)| v.to_string());
    r.attributes(root, &["name", "version"]);
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for node in r.children(root, ROBOT_CHILDREN) {
        match node.tag_name().name() {
            "link" => links.push(r.link(node)),
            _ => joints.extend(r.joint(node)),
        }
    }
    Some(Urdf { name, document_order: false, links, joints })
}

/// An XML syntax error at its position, which for a file that ends too early is its end.
pub(crate) fn syntax_error(cx: &mut Collector<'_>, src: &str, e: &roxmltree::Error) {
    let message = e.to_string();
    // roxmltree writes " at LINE:COL" into its messages; the diagnostic says where itself.
    let message = match message.rfind(" at ") {
        Some(i) if message[i + 4..].chars().all(|c| c.is_ascii_digit() || c == ':') => {
            let (head, _) = message.split_at(i);
            head.to_string()
        }
        _ => message,
    };
    let located = !matches!(
        e,
        roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode | roxmltree::Error::NoRootNode
    );
    let offset = if located {
        let pos = e.pos();
        offset_of(src, pos.row as usize, pos.col as usize)
    } else {
        src.trim_end().len()
    };
    let hint = if located { "" } else { " (is the file cut short?)" };
    cx.error(offset, format!("XML syntax: {message}{hint}"));
}

/// The byte offset of a 1-based line and column (in characters).
fn offset_of(src: &str, line: usize, col: usize) -> usize {
    let start: usize = src.split_inclusive('\n').take(line.saturating_sub(1)).map(str::len).sum();
    let rest = &src[start.min(src.len())..];
    start + rest.char_indices().nth(col.saturating_sub(1)).map_or(rest.len(), |(i, _)| i)
}

impl Reader<'_, '_> {
    fn version_of(&mut self, root: Node<'_, '_>) -> (u32, u32) {
        let Some(attr) = root.attribute_node("version") else {
            return (1, 0);
        };
        let parsed = attr.value().trim().split_once('.').and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)));
        match parsed {
            Some(v @ (1, 0..=2)) => v,
            _ => {
                self.cx.error(
                    attr.range_value().start,
                    format!("URDF version `{}` is not supported: dyngen reads versions 1.0 to 1.2", attr.value()),
                );
                (1, 0)
            }
        }
    }

    /// The element children of `node`, skipping known extensions, and reporting misspelt names
    /// and xacro elements.
    fn children<'a, 'i>(&mut self, node: Node<'a, 'i>, (read, skipped): (&[&str], &[&str])) -> Vec<Node<'a, 'i>> {
        let mut out = Vec::new();
        for child in node.children().filter(Node::is_element) {
            let name = child.tag_name().name();
            if child.tag_name().namespace().is_some_and(|ns| ns.contains("xacro")) {
                self.cx.error(
                    child.range().start,
                    format!(
                        "<xacro:{name}> is a xacro macro: expand the file first (`xacro robot.urdf.xacro > robot.urdf`)"
                    ),
                );
            } else if read.contains(&name) {
                out.push(child);
            } else if !skipped.contains(&name) {
                let known: Vec<&str> = read.iter().chain(skipped).copied().collect();
                let hint = did_you_mean(name, &known);
                if !hint.is_empty() {
                    let parent = node.tag_name().name();
                    self.cx.error(child.range().start, format!("unknown element <{name}> in <{parent}>{hint}"));
                }
            }
        }
        out
    }

    /// The single child of a kind, if any; a second one is an error.
    fn single<'a, 'i>(&mut self, children: &[Node<'a, 'i>], name: &str, owner: &str) -> Option<Node<'a, 'i>> {
        let mut found = children.iter().filter(|c| c.tag_name().name() == name);
        let first = found.next().copied();
        if let Some(second) = found.next() {
            self.cx.error(second.range().start, format!("{owner} has more than one <{name}>"));
        }
        first
    }

    /// Reports attributes that are near misses of the `allowed` names: a misspelt `xyz` would
    /// otherwise silently read as its default. Others are extensions (simulators add `<dynamics
    /// K="..">`, for one) and are not read.
    fn attributes(&mut self, node: Node<'_, '_>, allowed: &[&str]) {
        for a in node.attributes() {
            if a.namespace().is_some() || allowed.contains(&a.name()) {
                continue;
            }
            let hint = did_you_mean(a.name(), allowed);
            if hint.is_empty() {
                continue;
            }
            let expected = allowed.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
            self.cx.error(
                a.range().start,
                format!("unknown attribute `{}` of <{}>: expected {expected}{hint}", a.name(), node.tag_name().name()),
            );
        }
    }

    fn required<'n>(&mut self, node: Node<'n, '_>, name: &str, what: &str) -> Option<(&'n str, usize)> {
        match node.attribute_node(name) {
            Some(a) => Some((a.value(), a.range_value().start)),
            None => {
                self.cx.error(node.range().start, format!("{what} needs a `{name}` attribute"));
                None
            }
        }
    }

    /// A finite number attribute, or `default` when absent (`None`: required).
    fn number(&mut self, node: Node<'_, '_>, name: &str, default: Option<f64>, what: &str) -> f64 {
        let Some(a) = node.attribute_node(name) else {
            if default.is_none() {
                self.cx.error(node.range().start, format!("{what} needs a `{name}` attribute"));
            }
            return default.unwrap_or(0.0);
        };
        let values = self.numbers(a.value(), a.range_value().start, 1, &format!("{what} `{name}`"));
        values.map_or(0.0, |v| v[0])
    }

    /// `count` finite numbers separated by white space.
    fn numbers(&mut self, text: &str, at: usize, count: usize, what: &str) -> Option<Vec<f64>> {
        let words: Vec<&str> = text.split_whitespace().collect();
        let values: Vec<Option<f64>> = words.iter().map(|w| w.parse::<f64>().ok().filter(|v| v.is_finite())).collect();
        let xacro = if text.contains("${") { " (an unexpanded xacro expression: expand the file first)" } else { "" };
        if let Some(k) = values.iter().position(Option::is_none) {
            self.cx.error(at, format!("{what}: `{}` is not a finite number{xacro}", words[k]));
            return None;
        }
        if values.len() != count {
            let want = if count == 1 { "one number".to_string() } else { format!("{count} numbers") };
            self.cx.error(at, format!("{what} must be {want}, found `{}`", text.trim()));
            return None;
        }
        Some(values.into_iter().flatten().collect())
    }

    fn vec3(&mut self, node: Node<'_, '_>, name: &str, default: [f64; 3], what: &str) -> [f64; 3] {
        match node.attribute_node(name) {
            None => default,
            Some(a) => self
                .numbers(a.value(), a.range_value().start, 3, &format!("{what} `{name}`"))
                .map_or(default, |v| [v[0], v[1], v[2]]),
        }
    }

    /// An `<origin>` as a transform; the identity when there is none.
    fn origin(&mut self, node: Option<Node<'_, '_>>, what: &str) -> Frame {
        self.origin_and_angles(node, what).0
    }

    /// An `<origin>` as a transform, with its `rpy` angles when it is written with them (the
    /// zero angles when there is no `<origin>` or no `rpy`).
    fn origin_and_angles(&mut self, node: Option<Node<'_, '_>>, what: &str) -> (Frame, Option<[f64; 3]>) {
        let Some(node) = node else {
            return (super::super::IDENTITY, Some([0.0; 3]));
        };
        let what = format!("{what} <origin>");
        let quat = self.version >= (1, 1);
        self.attributes(node, if quat { &["xyz", "rpy", "quat_xyzw"] } else { &["xyz", "rpy"] });
        let xyz = self.vec3(node, "xyz", [0.0; 3], &what);
        let (rotation, angles) = match (node.attribute_node("quat_xyzw").filter(|_| quat), node.attribute_node("rpy")) {
            (Some(q), Some(_)) => {
                self.cx.error(q.range().start, format!("{what} gives both `rpy` and `quat_xyzw`: give one"));
                (rpy_matrix([0.0; 3]), None)
            }
            (Some(q), None) => {
                let v = self.numbers(q.value(), q.range_value().start, 4, &format!("{what} `quat_xyzw`"));
                (v.map_or(rpy_matrix([0.0; 3]), |v| quat_matrix([v[0], v[1], v[2], v[3]])), None)
            }
            (None, _) => {
                let angles = self.vec3(node, "rpy", [0.0; 3], &what);
                (rpy_matrix(angles), Some(angles))
            }
        };
        let mut t = super::super::IDENTITY;
        for i in 0..3 {
            t[i][..3].copy_from_slice(&rotation[i]);
            t[i][3] = xyz[i];
        }
        (t, angles)
    }

    fn link(&mut self, node: Node<'_, '_>) -> Link {
        let at = node.range().start;
        let name = self.required(node, "name", "<link>").map_or_else(String::new, |(v, _)| v.to_string());
        self.attributes(node, &["name"]);
        let children = self.children(node, LINK_CHILDREN);
        let owner = format!("link `{name}`");
        let inertial = self.single(&children, "inertial", &owner).map(|n| self.inertial(n, &owner));
        Link { name, at, inertial }
    }

    fn inertial(&mut self, node: Node<'_, '_>, owner: &str) -> Inertial {
        let what = format!("{owner} <inertial>");
        self.attributes(node, &[]);
        let children = self.children(node, INERTIAL_CHILDREN);
        let origin_node = self.single(&children, "origin", &what);
        let origin = self.origin(origin_node, &what);
        let mut mass = 0.0;
        let mut mass_at = node.range().start;
        match self.single(&children, "mass", &what) {
            Some(m) => {
                self.attributes(m, &["value"]);
                mass_at = m.attribute_node("value").map_or(m.range().start, |a| a.range_value().start);
                mass = self.number(m, "value", None, &format!("{what} <mass>"));
            }
            None => self.cx.error(node.range().start, format!("{what} needs a <mass value=\"..\"/>")),
        }
        let mut tensor = [[0.0; 3]; 3];
        let mut inertia_at = node.range().start;
        match self.single(&children, "inertia", &what) {
            Some(i) => {
                const NAMES: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
                self.attributes(i, &NAMES);
                inertia_at = i.range().start;
                let v = NAMES.map(|n| self.number(i, n, None, &format!("{what} <inertia>")));
                tensor = [[v[0], v[1], v[2]], [v[1], v[3], v[4]], [v[2], v[4], v[5]]];
            }
            None => self.cx.error(
                node.range().start,
                format!("{what} needs an <inertia ixx=\"..\" ixy=\"..\" ixz=\"..\" iyy=\"..\" iyz=\"..\" izz=\"..\"/>"),
            ),
        }
        let origin_at = origin_node.map_or(node.range().start, |n| n.range().start);
        Inertial { origin, mass, tensor, origin_at, mass_at, inertia_at }
    }

    fn joint(&mut self, node: Node<'_, '_>) -> Option<Joint> {
        let at = node.range().start;
        let name = self.required(node, "name", "<joint>").map_or_else(String::new, |(v, _)| v.to_string());
        self.attributes(node, &["name", "type"]);
        let owner = format!("joint `{name}`");
        const KINDS: [Kind; 6] =
            [Kind::Revolute, Kind::Continuous, Kind::Prismatic, Kind::Fixed, Kind::Floating, Kind::Planar];
        let (kind, kind_at) = match self.required(node, "type", &owner) {
            Some((t, offset)) => match JOINT_TYPES.iter().position(|k| *k == t) {
                Some(k) => (KINDS[k], offset),
                None => {
                    let hint = did_you_mean(t, &JOINT_TYPES);
                    self.cx.error(
                        offset,
                        format!("{owner}: unknown joint type `{t}`: expected one of {}{hint}", JOINT_TYPES.join(", ")),
                    );
                    (Kind::Fixed, offset)
                }
            },
            None => (Kind::Fixed, at),
        };
        let children = self.children(node, JOINT_CHILDREN);
        let link_of = |r: &mut Self, tag: &str| -> (String, usize) {
            match r.single(&children, tag, &owner) {
                Some(n) => {
                    r.attributes(n, &["link"]);
                    r.required(n, "link", &format!("{owner} <{tag}>"))
                        .map_or((String::new(), n.range().start), |(v, o)| (v.to_string(), o))
                }
                None => {
                    r.cx.error(at, format!("{owner} needs a <{tag} link=\"..\"/>"));
                    (String::new(), at)
                }
            }
        };
        let (parent, parent_at) = link_of(self, "parent");
        let (child, child_at) = link_of(self, "child");
        let origin_node = self.single(&children, "origin", &owner);
        let (origin, rpy) = self.origin_and_angles(origin_node, &owner);
        let (axis, axis_at) = match self.single(&children, "axis", &owner) {
            Some(a) => {
                self.attributes(a, &["xyz"]);
                let offset = a.attribute_node("xyz").map_or(a.range().start, |x| x.range_value().start);
                (self.vec3(a, "xyz", [1.0, 0.0, 0.0], &format!("{owner} <axis>")), offset)
            }
            // URDF's default axis.
            None => ([1.0, 0.0, 0.0], at),
        };
        let (limits, velocity_limit, effort_limit) = match self.single(&children, "limit", &owner) {
            Some(l) => self.limit(l, &owner),
            None => (None, None, None),
        };
        let (mut damping, mut friction, mut dynamics_at) = (0.0, 0.0, at);
        if let Some(d) = self.single(&children, "dynamics", &owner) {
            self.attributes(d, &["damping", "friction"]);
            dynamics_at = d.range().start;
            let what = format!("{owner} <dynamics>");
            damping = self.number(d, "damping", Some(0.0), &what);
            friction = self.number(d, "friction", Some(0.0), &what);
        }
        let mimic_node = self.single(&children, "mimic", &owner);
        let mimic = mimic_node.map(|m| {
            self.attributes(m, &["joint", "multiplier", "offset"]);
            let what = format!("{owner} <mimic>");
            let (joint, joint_at) =
                self.required(m, "joint", &what).map_or((String::new(), m.range().start), |(v, o)| (v.to_string(), o));
            let multiplier_at = m.attribute_node("multiplier").map_or(m.range().start, |x| x.range_value().start);
            let multiplier = self.number(m, "multiplier", Some(1.0), &what);
            let offset = self.number(m, "offset", Some(0.0), &what);
            MimicSpec { joint, joint_at, multiplier, multiplier_at, offset }
        });
        Some(Joint {
            name,
            at,
            kind,
            kind_at,
            parent,
            parent_at,
            child,
            child_at,
            origin,
            rpy,
            axis,
            axis_at,
            limits,
            velocity_limit,
            effort_limit,
            damping,
            friction,
            dynamics_at,
            mimic,
            armature: 0.0,
            spring: None,
        })
    }

    /// The position interval, and the velocity and effort limits (a missing or zero value is
    /// no limit, as files write 0 for "unknown").
    fn limit(&mut self, node: Node<'_, '_>, owner: &str) -> (Option<[f64; 2]>, Option<f64>, Option<f64>) {
        let newer = self.version >= (1, 2);
        let allowed: &[&str] = if newer {
            &["lower", "upper", "effort", "velocity", "acceleration", "deceleration", "jerk"]
        } else {
            &["lower", "upper", "effort", "velocity"]
        };
        self.attributes(node, allowed);
        let what = format!("{owner} <limit>");
        // Before 1.2 omitted bounds are 0; from 1.2 they mean no bound.
        let (lo_default, hi_default) = if newer { (f64::NEG_INFINITY, f64::INFINITY) } else { (0.0, 0.0) };
        let lower = self.number(node, "lower", Some(lo_default), &what);
        let upper = self.number(node, "upper", Some(hi_default), &what);
        for name in allowed.iter().skip(2) {
            if self.number(node, name, Some(0.0), &what) < 0.0 && newer {
                let offset = node.attribute_node(*name).map_or(node.range().start, |a| a.range_value().start);
                self.cx.error(offset, format!("{what} `{name}` must not be negative"));
            }
        }
        if upper < lower {
            self.cx.error(node.range().start, format!("{what}: `upper` ({upper}) is below `lower` ({lower})"));
        }
        let positive = |v: f64| (v > 0.0 && v.is_finite()).then_some(v);
        let velocity = positive(self.number(node, "velocity", Some(0.0), &what));
        let effort = positive(self.number(node, "effort", Some(0.0), &what));
        ((lower < upper && lower.is_finite() && upper.is_finite()).then_some([lower, upper]), velocity, effort)
    }
}

/// R = Rz(yaw) Ry(pitch) Rx(roll): URDF's fixed-axis roll, pitch, yaw.
pub(crate) fn rpy_matrix(angles: [f64; 3]) -> [[f64; 3]; 3] {
    rpy_rotation(angles.map(|a| (a.cos(), a.sin())))
}

/// The fixed-axis roll-pitch-yaw rotation `Rz(y) Ry(p) Rx(r)` from each angle's (cos, sin).
pub(crate) fn rpy_rotation([(cr, sr), (cp, sp), (cy, sy)]: [(f64, f64); 3]) -> [[f64; 3]; 3] {
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// The rotation of a quaternion (x, y, z, w), normalised first; the identity for a zero one.
fn quat_matrix([x, y, z, w]: [f64; 4]) -> [[f64; 3]; 3] {
    let n = (x * x + y * y + z * z + w * w).sqrt();
    if n == 0.0 {
        return rpy_matrix([0.0; 3]);
    }
    let (x, y, z, w) = (x / n, y / n, z / n, w / n);
    [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
    ]
}
