//! MJCF import: MuJoCo's robot files, read into the same located elements as a URDF's
//! ([`super::urdf::read`]) and built by the same tree code, so that frames, mimic couplings,
//! floating bases and every check behave alike.
//!
//! What MuJoCo's compiler does first is done here: `<include>` files spliced in, `<default>`
//! classes resolved (nested, `class`, `childclass`), angles in degrees unless `<compiler
//! angle="radian">`, `euler` by `eulerseq`, inertia from the primitive geoms when a body has no
//! `<inertial>` (or always, under `inertiafromgeom="true"`), `boundmass` and `settotalmass`.
//!
//! A body becomes a link whose frame is the body's. Its joints become a chain of massless
//! links, each joint turning about its `pos` and `axis` in the body's frame as MuJoCo composes
//! them, the last followed by the fixed transform that puts the body back at its written pose
//! when every joint is at its `ref`. A named site is a link welded to its body.
//!
//! Every fault is reported at its `FILE:LINE:COL`, in the included file where it is there.
//! The elements that do not enter these equations (contacts, actuators, sensors, limits,
//! assets, visuals) are passed over and listed; the ones that would change them and that dyngen
//! does not model are refused, each with its place: loop-closing equalities, tendons with
//! passive properties, joint springs, ball joints, inertia from meshes.

mod attributes;
mod shapes;
#[cfg(test)]
mod tests;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use roxmltree::{Attribute, Document, Node};

use super::urdf::read::{Inertial as LinkInertial, Joint as UrdfJoint, Kind, Link, MimicSpec, Urdf};
use super::{DEFAULT_GRAVITY, Frame, IDENTITY, Inertial, Robot, UrdfOptions, combine, frame_mul};
use crate::error::{Collector, Diagnostic, Error};
use shapes::Primitive;

/// One file of the model: the main one, or one an `<include>` brings in.
struct Source {
    /// The name messages give it.
    display: String,
    /// Where it was read from (none for the main file's text given as it is).
    path: Option<PathBuf>,
    text: String,
    /// The offset in the main file of the `<include>` that brings it in, for the faults that
    /// the shared tree code finds (which speak of the main file): 0 for the main file.
    include_at: usize,
    /// The file and offset of that `<include>`.
    from: Option<(usize, usize)>,
}

/// Reads a robot from MJCF text. `file` names the source in diagnostics, and `dir` is the
/// directory `<include file>` paths are relative to (the main file's, as MuJoCo takes them).
/// `files` receives every included file read, for rebuild tracking.
pub fn parse_mjcf(src: &str, file: &str, dir: &Path, options: &UrdfOptions) -> Result<Robot, Error> {
    let mut errors = Vec::new();
    let sources = load_sources(src, file, dir, &mut errors);
    let docs: Vec<Option<Document<'_>>> = sources.iter().map(|s| Document::parse(&s.text).ok()).collect();
    let mut cx = Collector::new(file, src);
    cx.errors.extend(errors);
    if cx.failed() || docs.iter().any(Option::is_none) {
        return Err(cx.into_error());
    }
    let docs: Vec<Document<'_>> = docs.into_iter().flatten().collect();
    let mut r = Reader::new(&sources, &docs);
    let read = r.read();
    cx.errors.extend(r.errors);
    cx.warnings.extend(r.warnings);
    let Some(mut read) = read else { return Err(cx.into_error()) };
    if cx.failed() {
        return Err(cx.into_error());
    }
    if !read.floating && !options.floating_base && !read.joints.iter().any(|j| j.kind.movable()) {
        let what = if read.world_at.is_some() {
            "no body of <worldbody> has a hinge, slide or free joint"
        } else {
            "the file has no <worldbody>"
        };
        cx.error(read.world_at.unwrap_or(0), format!("{what}: nothing moves (a file of defaults, assets or a scene holds no robot; a single free body needs a <freejoint>)"));
        return Err(cx.into_error());
    }
    let mut options = options.clone();
    options.floating_base |= read.floating;
    if options.gravity == DEFAULT_GRAVITY {
        options.gravity = read.gravity;
    }
    options.frames = match options.frames.take() {
        None => Some(read.default_frames.clone()),
        Some(names) => Some(resolve_frames(&mut cx, &names, &read)),
    };
    let urdf = Urdf {
        name: read.name.clone(),
        document_order: true,
        links: std::mem::take(&mut read.links),
        joints: std::mem::take(&mut read.joints),
    };
    let mut robot = super::urdf::build(cx, &urdf, file, &options)?;
    robot.files.extend(sources.iter().skip(1).filter_map(|s| s.path.clone()));
    robot.notes.extend(read.notes);
    Ok(robot)
}

/// The frames a user names, as links: a plain name is a body's or a site's, `body:NAME` and
/// `site:NAME` say which when a name is both (an error then, that asks).
fn resolve_frames(cx: &mut Collector<'_>, names: &[String], read: &Read) -> Vec<String> {
    let mut out = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let (body, site) = (read.body_links.get(name.as_str()), read.site_links.get(name.as_str()));
        let link = if let Some(n) = name.strip_prefix("body:") {
            read.body_links.get(n).cloned()
        } else if let Some(n) = name.strip_prefix("site:") {
            read.site_links.get(n).cloned()
        } else {
            match (body, site) {
                (Some(_), Some(_)) => {
                    cx.option_item_error(
                        "frames",
                        k,
                        format!("`{name}` is both a body and a site: write `body:{name}` or `site:{name}`"),
                    );
                    continue;
                }
                (Some(b), None) => Some(b.clone()),
                (None, Some(s)) => Some(s.clone()),
                (None, None) => None,
            }
        };
        // An unknown name goes on as it is: the tree code says it does not exist, with a hint.
        out.push(link.unwrap_or_else(|| name.clone()));
    }
    out
}

/// Reads the main file's includes, and theirs, each once, relative to `dir`.
fn load_sources(src: &str, file: &str, dir: &Path, errors: &mut Vec<Diagnostic>) -> Vec<Source> {
    let mut sources =
        vec![Source { display: file.to_string(), path: None, text: src.to_string(), include_at: 0, from: None }];
    let mut seen: BTreeSet<PathBuf> = BTreeSet::new();
    let mut k = 0;
    while k < sources.len() {
        let (display, text) = (sources[k].display.clone(), sources[k].text.clone());
        let doc = match Document::parse(&text) {
            Ok(d) => d,
            Err(e) => {
                let mut cx = Collector::new(&display, &text);
                super::urdf::read::syntax_error(&mut cx, &text, &e);
                errors.extend(cx.errors);
                k += 1;
                continue;
            }
        };
        if doc.root_element().tag_name().name() != "mujoco" {
            let what = if k == 0 { "an MJCF file" } else { "an included MJCF file" };
            let name = doc.root_element().tag_name().name();
            errors.push(Diagnostic::at(
                &display,
                &text,
                doc.root_element().range().start,
                format!("the root element is <{name}>: {what} is a <mujoco>"),
            ));
        }
        for node in doc.descendants().filter(|n| n.has_tag_name("include")) {
            let Some(a) = node.attribute_node("file") else {
                errors.push(Diagnostic::at(&display, &text, node.range().start, "<include> needs a `file` attribute"));
                continue;
            };
            let path = dir.join(a.value());
            let shown = Path::new(&sources[0].display).parent().unwrap_or(Path::new("")).join(a.value());
            let shown = shown.to_string_lossy().into_owned();
            let key = path.canonicalize().unwrap_or_else(|_| path.clone());
            if !seen.insert(key) {
                errors.push(Diagnostic::at(
                    &display,
                    &text,
                    a.range_value().start,
                    format!("`{}` is included twice: MuJoCo takes each file once", a.value()),
                ));
                continue;
            }
            match std::fs::read_to_string(&path) {
                Ok(t) => {
                    let include_at = if k == 0 { node.range().start } else { sources[k].include_at };
                    sources.push(Source {
                        display: shown,
                        path: Some(path),
                        text: t,
                        include_at,
                        from: Some((k, node.range().start)),
                    });
                }
                Err(e) => errors.push(Diagnostic::at(
                    &display,
                    &text,
                    a.range_value().start,
                    format!("cannot read included file `{}`: {e}", path.display()),
                )),
            }
        }
        k += 1;
    }
    sources
}

/// A node and the index of the file it is in.
#[derive(Clone, Copy)]
struct N<'a> {
    doc: usize,
    node: Node<'a, 'a>,
}

impl<'a> N<'a> {
    fn tag(&self) -> &'a str {
        self.node.tag_name().name()
    }
    fn at(&self) -> usize {
        self.node.range().start
    }
}

/// A `<default>` class: its parent class, and its element defaults by tag.
struct Class<'a> {
    parent: Option<String>,
    elements: Vec<N<'a>>,
}

/// `<compiler>`'s settings that change the model.
struct Compiler {
    /// Radians per unit of the file's angles.
    angle: f64,
    eulerseq: [u8; 3],
    /// `false`, `auto` or `true`.
    inertia_from_geom: &'static str,
    group_range: [i64; 2],
    total_mass: Option<f64>,
    bound_mass: f64,
    bound_inertia: f64,
    balance_inertia: bool,
}

/// What the reader gives the tree code, and what it keeps for the frames and for `check`.
struct Read {
    name: String,
    links: Vec<Link>,
    joints: Vec<UrdfJoint>,
    floating: bool,
    gravity: [f64; 3],
    default_frames: Vec<String>,
    /// Body and site names to their links' names.
    body_links: BTreeMap<String, String>,
    site_links: BTreeMap<String, String>,
    notes: Vec<String>,
    /// The first <worldbody>'s offset in the main file.
    world_at: Option<usize>,
}

struct Reader<'a> {
    sources: &'a [Source],
    docs: &'a [Document<'a>],
    /// Each `<include>` node, by (file, offset), to the file it brings in.
    includes: BTreeMap<(usize, usize), usize>,
    errors: Vec<Diagnostic>,
    warnings: Vec<Diagnostic>,
    classes: BTreeMap<String, Class<'a>>,
    compiler: Compiler,
    links: Vec<Link>,
    joints: Vec<UrdfJoint>,
    link_names: BTreeSet<String>,
    /// MJCF joint names to their index in `joints`, with the joint's `ref`.
    joint_index: BTreeMap<String, (usize, f64)>,
    body_links: BTreeMap<String, String>,
    site_links: BTreeMap<String, String>,
    /// Each body link's written pose in its parent's frame.
    body_poses: BTreeMap<String, Frame>,
    /// Per body link: its named sites' links, and whether a joint moves it.
    leaves: Vec<(String, Vec<String>, bool)>,
    floating: Option<usize>,
    /// `<flag passive="disable">`: no damping, no springs (frictionloss, a constraint in MuJoCo,
    /// stays).
    passive_off: bool,
    /// Every free joint: its index in `joints`, and its file and offset.
    free_bodies: Vec<(usize, usize, usize)>,
    bodies: usize,
    notes: BTreeSet<String>,
}

/// The elements that play no part in the equations of motion, at the top level.
const PASSED_OVER: [&str; 11] = [
    "asset",
    "visual",
    "statistic",
    "size",
    "contact",
    "actuator",
    "sensor",
    "keyframe",
    "custom",
    "extension",
    "deformable",
];

impl<'a> Reader<'a> {
    fn new(sources: &'a [Source], docs: &'a [Document<'a>]) -> Self {
        let includes = sources.iter().enumerate().filter_map(|(k, s)| Some((s.from?, k))).collect();
        Reader {
            sources,
            docs,
            includes,
            errors: Vec::new(),
            warnings: Vec::new(),
            classes: BTreeMap::new(),
            compiler: Compiler {
                angle: std::f64::consts::PI / 180.0,
                eulerseq: *b"xyz",
                inertia_from_geom: "auto",
                group_range: [0, 5],
                total_mass: None,
                bound_mass: 0.0,
                bound_inertia: 0.0,
                balance_inertia: false,
            },
            links: Vec::new(),
            joints: Vec::new(),
            link_names: BTreeSet::new(),
            joint_index: BTreeMap::new(),
            body_links: BTreeMap::new(),
            site_links: BTreeMap::new(),
            body_poses: BTreeMap::new(),
            leaves: Vec::new(),
            floating: None,
            passive_off: false,
            free_bodies: Vec::new(),
            bodies: 0,
            notes: BTreeSet::new(),
        }
    }

    fn error(&mut self, doc: usize, offset: usize, message: impl Into<String>) {
        let s = &self.sources[doc];
        self.errors.push(Diagnostic::at(&s.display, &s.text, offset, message));
    }

    /// An offset in the main file for the tree code's messages: the node's own in the main
    /// file, the bringing `<include>`'s otherwise.
    fn main_at(&self, n: N<'_>, offset: usize) -> usize {
        if n.doc == 0 { offset } else { self.sources[n.doc].include_at }
    }

    /// The element children, with `<include>`s replaced by the included file's elements.
    fn kids(&self, n: N<'a>) -> Vec<N<'a>> {
        let mut out = Vec::new();
        for c in n.node.children().filter(Node::is_element) {
            if c.has_tag_name("include") {
                if let Some(&k) = self.includes.get(&(n.doc, c.range().start)) {
                    out.extend(self.kids(N { doc: k, node: self.docs[k].root_element() }));
                }
            } else {
                out.push(N { doc: n.doc, node: c });
            }
        }
        out
    }

    fn read(&mut self) -> Option<Read> {
        let root = N { doc: 0, node: self.docs[0].root_element() };
        if root.tag() != "mujoco" {
            return None;
        }
        let name = root.node.attribute("model").unwrap_or("MuJoCo Model").to_string();
        let top = self.kids(root);
        // The settings first, wherever they are written: they apply to the whole file.
        for n in top.iter().filter(|n| n.tag() == "compiler") {
            self.compiler_settings(*n);
        }
        for n in top.iter().filter(|n| n.tag() == "default") {
            self.default_class(*n, None);
        }
        let mut gravity = DEFAULT_GRAVITY;
        for n in top.iter().filter(|n| n.tag() == "option") {
            self.option(*n, &mut gravity);
        }
        self.links.push(Link { name: "world".into(), at: 0, inertial: None });
        self.link_names.insert("world".into());
        self.body_links.insert("world".into(), "world".into());
        let mut equalities = Vec::new();
        for n in &top {
            match n.tag() {
                "compiler" | "default" | "option" => {}
                "worldbody" => self.world_body(*n),
                "equality" => equalities.push(*n),
                "tendon" => self.tendons(*n),
                t if PASSED_OVER.contains(&t) => {
                    self.notes.insert(format!("<{t}>: it does not enter the equations of motion"));
                }
                t => {
                    let hint =
                        super::did_you_mean(t, &["worldbody", "compiler", "option", "default", "equality", "tendon"]);
                    self.error(n.doc, n.at(), format!("unknown element <{t}> in <mujoco>{hint}"));
                }
            }
        }
        for n in equalities {
            self.equality(n);
        }
        self.masses();
        self.choose_the_robot();
        if self.floating.is_some() {
            self.float_the_free_body();
        }
        let floating = self.floating.is_some();
        let default_frames = self
            .leaves
            .iter()
            .filter(|(_, _, moves)| *moves || floating)
            .flat_map(|(body, sites, _)| if sites.is_empty() { vec![body.clone()] } else { sites.clone() })
            .collect();
        Some(Read {
            name,
            links: std::mem::take(&mut self.links),
            joints: std::mem::take(&mut self.joints),
            floating,
            gravity,
            default_frames,
            body_links: std::mem::take(&mut self.body_links),
            site_links: std::mem::take(&mut self.site_links),
            notes: std::mem::take(&mut self.notes).into_iter().collect(),
            world_at: top.iter().find(|n| n.tag() == "worldbody").map(|n| self.main_at(*n, n.at())),
        })
    }

    // ---- values ----

    /// An attribute of the element, or else of its class's defaults (then its parents').
    fn attr(&self, n: N<'a>, class: &str, name: &str) -> Option<(N<'a>, Attribute<'a, 'a>)> {
        if let Some(a) = n.node.attributes().find(|a| a.name() == name) {
            return Some((n, a));
        }
        let mut c = Some(class.to_string());
        while let Some(name_of) = c {
            let class = self.classes.get(&name_of)?;
            for e in class.elements.iter().filter(|e| e.tag() == n.tag()) {
                if let Some(a) = e.node.attributes().find(|a| a.name() == name) {
                    return Some((*e, a));
                }
            }
            c = class.parent.clone();
        }
        None
    }

    /// `count` numbers (or up to `count`, with `at_most`) of an attribute, where it is given.
    fn numbers(
        &mut self,
        n: N<'a>,
        class: &str,
        name: &str,
        count: usize,
        at_most: bool,
    ) -> Option<(Vec<f64>, usize, N<'a>)> {
        let (owner, a) = self.attr(n, class, name)?;
        let at = a.range_value().start;
        let words: Vec<&str> = a.value().split_whitespace().collect();
        let values: Vec<Option<f64>> = words.iter().map(|w| w.parse::<f64>().ok().filter(|v| v.is_finite())).collect();
        let what = format!("<{}> `{name}`", n.tag());
        if let Some(k) = values.iter().position(Option::is_none) {
            self.error(owner.doc, at, format!("{what}: `{}` is not a finite number", words[k]));
            return None;
        }
        let fits = if at_most { (1..=count).contains(&values.len()) } else { values.len() == count };
        if !fits {
            let want = match (count, at_most) {
                (1, _) => "one number".to_string(),
                (c, true) => format!("1 to {c} numbers"),
                (c, false) => format!("{c} numbers"),
            };
            self.error(owner.doc, at, format!("{what} must be {want}, found `{}`", a.value().trim()));
            return None;
        }
        Some((values.into_iter().flatten().collect(), at, owner))
    }

    fn number(&mut self, n: N<'a>, class: &str, name: &str, default: f64) -> f64 {
        self.numbers(n, class, name, 1, false).map_or(default, |(v, _, _)| v[0])
    }

    fn vec3(&mut self, n: N<'a>, class: &str, name: &str, default: [f64; 3]) -> [f64; 3] {
        self.numbers(n, class, name, 3, false).map_or(default, |(v, _, _)| [v[0], v[1], v[2]])
    }

    /// One of the words `allowed` (the first is the default).
    fn word(&mut self, n: N<'a>, class: &str, name: &str, allowed: &[&'static str]) -> &'static str {
        let Some((owner, a)) = self.attr(n, class, name) else { return allowed[0] };
        match allowed.iter().find(|w| **w == a.value()) {
            Some(w) => w,
            None => {
                let hint = super::did_you_mean(a.value(), allowed);
                self.error(
                    owner.doc,
                    a.range_value().start,
                    format!("<{}> `{name}` is `{}`: expected one of {}{hint}", n.tag(), a.value(), allowed.join(", ")),
                );
                allowed[0]
            }
        }
    }

    /// The element's frame in its parent's: `pos`, and at most one of `quat`, `axisangle`,
    /// `euler`, `xyaxes`, `zaxis` (angles in the compiler's unit).
    fn pose(&mut self, n: N<'a>, class: &str) -> Frame {
        let pos = self.vec3(n, class, "pos", [0.0; 3]);
        let forms = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];
        let given: Vec<&str> = forms.iter().copied().filter(|f| n.node.attribute(*f).is_some()).collect();
        if given.len() > 1 {
            self.error(
                n.doc,
                n.at(),
                format!("<{}> gives its orientation twice (`{}`): give one", n.tag(), given.join("`, `")),
            );
        }
        let form = given.first().copied().or_else(|| forms.iter().copied().find(|f| self.attr(n, class, f).is_some()));
        let rotation = match form {
            None => Some(shapes::identity()),
            Some("quat") => self
                .numbers(n, class, "quat", 4, false)
                .map(|(v, at, o)| (shapes::quat_wxyz([v[0], v[1], v[2], v[3]]), at, o))
                .and_then(|r| self.some(r, "a zero quaternion")),
            Some("axisangle") => {
                let scale = self.compiler.angle;
                self.numbers(n, class, "axisangle", 4, false)
                    .map(|(v, at, o)| (shapes::axis_angle([v[0], v[1], v[2]], v[3] * scale), at, o))
                    .and_then(|r| self.some(r, "a zero axis"))
            }
            Some("euler") => {
                let (scale, seq) = (self.compiler.angle, self.compiler.eulerseq);
                self.numbers(n, class, "euler", 3, false)
                    .map(|(v, _, _)| shapes::euler([v[0] * scale, v[1] * scale, v[2] * scale], seq))
            }
            Some("xyaxes") => self
                .numbers(n, class, "xyaxes", 6, false)
                .map(|(v, at, o)| (shapes::xy_axes([v[0], v[1], v[2]], [v[3], v[4], v[5]]), at, o))
                .and_then(|r| self.some(r, "axes that span no plane")),
            Some(_) => self
                .numbers(n, class, "zaxis", 3, false)
                .map(|(v, at, o)| (shapes::z_axis([v[0], v[1], v[2]]), at, o))
                .and_then(|r| self.some(r, "a zero axis")),
        };
        shapes::frame(pos, &rotation.unwrap_or_else(shapes::identity))
    }

    fn some(&mut self, (r, at, owner): (Option<shapes::Rot>, usize, N<'a>), fault: &str) -> Option<shapes::Rot> {
        if r.is_none() {
            self.error(owner.doc, at, format!("<{}>'s orientation is {fault}", owner.tag()));
        }
        r
    }

    /// Attributes one or two edits from one the reader reads, and not in MuJoCo's schema of the
    /// element: typos that would read as their default.
    fn check_attributes(&mut self, n: N<'a>) {
        for a in n.node.attributes() {
            if let Some(hint) = attributes::misspelt(n.tag(), a.name()) {
                let message = format!("unknown attribute `{}` of <{}>{hint}", a.name(), n.tag());
                self.error(n.doc, a.range().start, message);
            }
        }
    }

    /// The class an element takes: its own `class`, else the one its body passes down.
    fn class_of(&mut self, n: N<'a>, inherited: &str) -> String {
        match n.node.attribute_node("class") {
            Some(a) if self.classes.contains_key(a.value()) => a.value().to_string(),
            Some(a) => {
                let names: Vec<&str> = self.classes.keys().map(String::as_str).collect();
                let hint = super::did_you_mean(a.value(), &names);
                let message = format!("<{}> names class `{}`, which no <default> defines{hint}", n.tag(), a.value());
                self.error(n.doc, a.range_value().start, message);
                inherited.to_string()
            }
            None => inherited.to_string(),
        }
    }

    // ---- sections ----

    fn compiler_settings(&mut self, n: N<'a>) {
        self.check_attributes(n);
        let c = "main";
        if n.node.attribute("angle").is_some() {
            self.compiler.angle = if self.word(n, c, "angle", &["degree", "radian"]) == "radian" {
                1.0
            } else {
                std::f64::consts::PI / 180.0
            };
        }
        if let Some(a) = n.node.attribute_node("eulerseq") {
            let v = a.value().as_bytes();
            if v.len() == 3 && v.iter().all(|b| b"xyzXYZ".contains(b)) {
                self.compiler.eulerseq = [v[0], v[1], v[2]];
            } else {
                self.error(n.doc, a.range_value().start, format!("<compiler> `eulerseq` is `{}`: three of the letters x, y, z (turned axes) or X, Y, Z (fixed axes)", a.value()));
            }
        }
        if n.node.attribute("inertiafromgeom").is_some() {
            self.compiler.inertia_from_geom = self.word(n, c, "inertiafromgeom", &["auto", "false", "true"]);
        }
        if let Some((v, _, _)) = self.numbers(n, c, "inertiagrouprange", 2, false) {
            self.compiler.group_range = [v[0] as i64, v[1] as i64];
        }
        if let Some((v, _, _)) = self.numbers(n, c, "settotalmass", 1, false) {
            self.compiler.total_mass = (v[0] > 0.0).then_some(v[0]);
        }
        self.compiler.bound_mass = self.number(n, c, "boundmass", self.compiler.bound_mass);
        self.compiler.bound_inertia = self.number(n, c, "boundinertia", self.compiler.bound_inertia);
        if n.node.attribute("balanceinertia").is_some() {
            self.compiler.balance_inertia = self.word(n, c, "balanceinertia", &["false", "true"]) == "true";
        }
        let refused = [
            ("coordinate", "local", "global coordinates (removed from MuJoCo)"),
            ("alignfree", "false", "free bodies' frames moved to their inertial frames"),
        ];
        for (name, fine, what) in refused {
            if let Some(a) = n.node.attribute_node(name) {
                if a.value() != fine && a.value().parse::<f64>().ok() != Some(0.0) {
                    self.error(n.doc, a.range_value().start, format!("<compiler {name}=\"{}\">: {what} is not modelled; remove the attribute or write the inertias as MuJoCo would use them", a.value()));
                }
            }
        }
    }

    fn default_class(&mut self, n: N<'a>, parent: Option<String>) {
        let name = match (n.node.attribute_node("class"), &parent) {
            (Some(a), _) => a.value().to_string(),
            (None, None) => "main".to_string(),
            (None, Some(_)) => {
                self.error(n.doc, n.at(), "a nested <default> needs a `class` attribute");
                return;
            }
        };
        // Several top-level <default>s (one per included file, often) all add to `main`.
        let more_of_main = parent.is_none() && name == "main";
        if self.classes.contains_key(&name) && !more_of_main {
            self.error(n.doc, n.at(), format!("default class `{name}` is defined twice"));
            return;
        }
        let mut elements = Vec::new();
        let mut nested = Vec::new();
        for k in self.kids(n) {
            if k.tag() == "default" {
                nested.push(k)
            } else {
                self.check_attributes(k);
                elements.push(k)
            }
        }
        match self.classes.get_mut(&name) {
            // The later definition wins, as it would written later in one <default>.
            Some(main) => {
                elements.extend(std::mem::take(&mut main.elements));
                main.elements = elements;
            }
            None => {
                self.classes.insert(name.clone(), Class { parent, elements });
            }
        }
        for k in nested {
            self.default_class(k, Some(name.clone()));
        }
    }

    fn option(&mut self, n: N<'a>, gravity: &mut [f64; 3]) {
        self.check_attributes(n);
        *gravity = self.vec3(n, "main", "gravity", *gravity);
        for k in self.kids(n) {
            if k.tag() != "flag" {
                continue;
            }
            if k.node.attribute("gravity") == Some("disable") {
                *gravity = [0.0; 3];
            }
            if k.node.attribute("passive") == Some("disable") {
                self.passive_off = true;
                self.notes.insert(
                    "<flag passive=\"disable\">: the joints' damping and springs left out, as MuJoCo leaves them"
                        .into(),
                );
            }
        }
        for (name, what) in [("density", "the medium's density"), ("viscosity", "the medium's viscosity")] {
            if self.number(n, "main", name, 0.0) != 0.0 {
                self.notes
                    .insert(format!("<option {name}>: {what} (fluid forces) does not enter the equations of motion"));
            }
        }
    }

    fn tendons(&mut self, n: N<'a>) {
        for t in self.kids(n) {
            let class = self.class_of(t, "main");
            for name in ["stiffness", "damping", "frictionloss", "armature"] {
                if let Some((owner, a)) = self.attr(t, &class, name) {
                    if a.value().parse::<f64>().ok() != Some(0.0) {
                        let message =
                            format!("<{}> tendon with `{name}`: a tendon's passive forces are not modelled", t.tag());
                        self.error(owner.doc, a.range_value().start, message);
                    }
                }
            }
        }
        self.notes.insert("<tendon>: tendons without passive properties (used by actuators or limits only) do not enter the equations of motion".into());
    }

    fn equality(&mut self, n: N<'a>) {
        for e in self.kids(n) {
            let class = self.class_of(e, "main");
            if self.word(e, &class, "active", &["true", "false"]) == "false" {
                self.notes.insert(format!("<{}> equality, inactive", e.tag()));
                continue;
            }
            if e.tag() != "joint" {
                let what = if matches!(e.tag(), "connect" | "weld") {
                    "closes a loop between bodies"
                } else {
                    "is a constraint"
                };
                let message = format!(
                    "<equality><{}> {what}, which dyngen does not model (only a linear <joint> coupling is, as a mimic joint)",
                    e.tag()
                );
                self.error(e.doc, e.at(), message);
                continue;
            }
            let Some((j1, j1_at)) =
                e.node.attribute_node("joint1").map(|a| (a.value().to_string(), a.range_value().start))
            else {
                self.error(e.doc, e.at(), "<equality><joint> needs a `joint1` attribute");
                continue;
            };
            let Some(a2) = e.node.attribute_node("joint2") else {
                self.error(e.doc, e.at(), format!("<equality><joint> without `joint2` holds joint `{j1}` at a value: a locked joint is not modelled; weld it in the file instead"));
                continue;
            };
            let (j2, j2_at) = (a2.value().to_string(), a2.range_value().start);
            let mut poly =
                self.numbers(e, &class, "polycoef", 5, true).map_or(vec![0.0, 1.0, 0.0, 0.0, 0.0], |(v, _, _)| v);
            poly.resize(5, 0.0);
            if poly[2..].iter().any(|c| *c != 0.0) {
                self.error(e.doc, e.at(), format!("<equality><joint> couples `{j1}` to `{j2}` by a polynomial of degree above 1: only linear couplings (mimic joints) are modelled"));
                continue;
            }
            let Some(&(k1, ref1)) = self.joint_index.get(&j1) else {
                let message =
                    format!("<equality><joint> `joint1` is `{j1}`, which is no hinge or slide joint of the file");
                self.error(e.doc, j1_at, message);
                continue;
            };
            let Some(&(_, ref2)) = self.joint_index.get(&j2) else {
                let message =
                    format!("<equality><joint> `joint2` is `{j2}`, which is no hinge or slide joint of the file");
                self.error(e.doc, j2_at, message);
                continue;
            };
            if self.joints[k1].mimic.is_some() {
                self.error(e.doc, e.at(), format!("joint `{j1}` is coupled twice by <equality><joint>"));
                continue;
            }
            // q1 - ref1 = c0 + c1 (q2 - ref2), with q the file's coordinates.
            let (joint_at, multiplier_at) = (self.main_at(e, j2_at), self.main_at(e, e.at()));
            self.joints[k1].mimic = Some(MimicSpec {
                joint: self.joints[self.joint_index[&j2].0].name.clone(),
                joint_at,
                multiplier: poly[1],
                multiplier_at,
                offset: poly[0] + ref1 - poly[1] * ref2,
            });
        }
    }

    // ---- bodies ----

    fn world_body(&mut self, n: N<'a>) {
        let class = self.class_of(n, "main");
        let class = n.node.attribute("childclass").map_or(class, |c| self.class_of_name(n, c));
        self.contents(n, &class, "world", IDENTITY, true);
    }

    /// A `childclass` by name, checked.
    fn class_of_name(&mut self, n: N<'a>, name: &str) -> String {
        if self.classes.contains_key(name) {
            return name.to_string();
        }
        let names: Vec<&str> = self.classes.keys().map(String::as_str).collect();
        let hint = super::did_you_mean(name, &names);
        let at = n.node.attribute_node("childclass").map_or(n.at(), |a| a.range_value().start);
        self.error(n.doc, at, format!("`childclass` names class `{name}`, which no <default> defines{hint}"));
        "main".to_string()
    }

    /// A unique link name from `wanted`.
    fn fresh(&mut self, wanted: String) -> String {
        let mut name = wanted.clone();
        let mut k = 1;
        while self.link_names.contains(&name) {
            name = format!("{wanted}_{k}");
            k += 1;
        }
        self.link_names.insert(name.clone());
        name
    }

    /// A body's (or the world's, or a `<frame>`'s) sites and child bodies, hanging from
    /// `link` at `frame` (a `<frame>`'s transform), with `class` passed down. Returns the
    /// named sites' links and whether it has a child body.
    fn contents(&mut self, n: N<'a>, class: &str, link: &str, frame: Frame, world: bool) -> (Vec<String>, bool) {
        let mut sites = Vec::new();
        let mut has_child = false;
        for k in self.kids(n) {
            match k.tag() {
                "body" => {
                    has_child = true;
                    self.body(k, class, link, frame, world);
                }
                "site" => {
                    self.check_attributes(k);
                    let c = self.class_of(k, class);
                    let pose = frame_mul(&frame, &self.pose(k, &c));
                    if let Some(name) = k.node.attribute("name") {
                        let wanted =
                            if self.body_links.contains_key(name) { format!("site:{name}") } else { name.to_string() };
                        let l = self.fresh(wanted);
                        self.site_links.insert(name.to_string(), l.clone());
                        self.weld(link, &l, pose, self.main_at(k, k.at()));
                        sites.push(l);
                    }
                }
                "frame" => {
                    self.check_attributes(k);
                    let c = self.class_of(k, class);
                    let c = k.node.attribute("childclass").map_or(c, |name| self.class_of_name(k, name));
                    let pose = frame_mul(&frame, &self.pose(k, &c));
                    let (s, child) = self.contents(k, &c, link, pose, world);
                    sites.extend(s);
                    has_child |= child;
                }
                // Read by the body itself.
                "joint" | "freejoint" | "inertial" | "geom" => {}
                "camera" | "light" | "composite" | "flexcomp" | "plugin" | "attach" | "replicate" => {
                    if matches!(k.tag(), "composite" | "flexcomp" | "attach" | "replicate") {
                        let message = format!(
                            "<{}> builds bodies MuJoCo's compiler makes; dyngen does not expand it: write the bodies out",
                            k.tag()
                        );
                        self.error(k.doc, k.at(), message);
                    }
                }
                t => {
                    let known = ["body", "site", "frame", "joint", "freejoint", "inertial", "geom", "camera", "light"];
                    let hint = super::did_you_mean(t, &known);
                    let owner = n.tag();
                    self.error(k.doc, k.at(), format!("unknown element <{t}> in <{owner}>{hint}"));
                }
            }
        }
        (sites, has_child)
    }

    fn weld(&mut self, parent: &str, child: &str, origin: Frame, at: usize) {
        self.links.push(Link { name: child.to_string(), at, inertial: None });
        self.joints.push(joint(format!("{child} (welded)"), Kind::Fixed, parent, child, origin, at));
    }

    fn body(&mut self, n: N<'a>, inherited: &str, parent: &str, frame: Frame, on_world: bool) {
        self.bodies += 1;
        self.check_attributes(n);
        let class = self.class_of(n, inherited);
        let at = self.main_at(n, n.at());
        let body_name = n.node.attribute("name").map_or_else(|| format!("body{}", self.bodies), str::to_string);
        let link = self.fresh(body_name.clone());
        self.body_links.insert(body_name.clone(), link.clone());
        if n.node.attribute("mocap") == Some("true") {
            // Moved by the user, not by joints or forces: welded to the world for these
            // equations, and with it out of a floating robot's model.
            self.notes.insert(format!("mocap body `{body_name}`: fixed to the world in these equations"));
        }
        for (name, what) in [("gravcomp", "gravity compensation")] {
            if let Some(a) = n.node.attribute_node(name).filter(|a| !matches!(a.value(), "0" | "false")) {
                self.error(n.doc, a.range_value().start, format!("body `{body_name}`: {what} is not modelled"));
            }
        }
        let pose = frame_mul(&frame, &self.pose(n, &class));
        self.body_poses.insert(link.clone(), pose);
        let children_class = n.node.attribute("childclass").map_or(class.clone(), |c| self.class_of_name(n, c));
        // The joints, in order.
        let kids = self.kids(n);
        for k in kids.iter().filter(|k| matches!(k.tag(), "joint" | "freejoint" | "geom" | "inertial")) {
            self.check_attributes(*k);
        }
        let mut above = parent.to_string();
        let mut origin = pose;
        let mut moves = false;
        let mut k = 0;
        for j in kids.iter().filter(|j| matches!(j.tag(), "joint" | "freejoint")) {
            let c = self.class_of(*j, &children_class);
            let kind = if j.tag() == "freejoint" {
                "free"
            } else {
                self.word(*j, &c, "type", &["hinge", "slide", "ball", "free"])
            };
            let name = match j.node.attribute("name") {
                Some(n) => n.to_string(),
                None if kind == "free" => format!("{body_name}_free"),
                None => {
                    let given = format!("{body_name}_joint{k}");
                    self.notes.insert(format!("joint {} of body `{body_name}` has no name: called `{given}`", k + 1));
                    given
                }
            };
            k += 1;
            let jat = self.main_at(*j, j.at());
            match kind {
                "free" => {
                    if !on_world
                        || k > 1
                        || kids.iter().filter(|j| matches!(j.tag(), "joint" | "freejoint")).count() > 1
                    {
                        self.error(
                            j.doc,
                            j.at(),
                            format!("body `{body_name}`: a free joint must be the only joint of a body of <worldbody>"),
                        );
                    } else {
                        self.free_bodies.push((self.joints.len(), j.doc, j.at()));
                        // The body's written pose is q's initial value, not part of the model.
                        origin = IDENTITY;
                        self.joints.push(joint(name, Kind::Floating, parent, &link, IDENTITY, jat));
                        self.links.push(Link { name: link.clone(), at, inertial: None });
                        above = String::new();
                        moves = true;
                    }
                }
                "ball" => {
                    self.error(
                        j.doc,
                        j.at(),
                        format!("joint `{name}`: ball joints (spherical, 4 entries of q) are not modelled yet"),
                    );
                }
                _ => {
                    moves = true;
                    let stiffness = self.number(*j, &c, "stiffness", 0.0);
                    if stiffness < 0.0 {
                        self.error(j.doc, j.at(), format!("joint `{name}`: `stiffness` {stiffness} is negative"));
                    }
                    // A range is documentation (`JOINT_LIMITS`): the functions are pure.
                    let limited = self.word(*j, &c, "limited", &["auto", "true", "false"]) != "false";
                    let range = self.numbers(*j, &c, "range", 2, false).filter(|_| limited);
                    if range.is_some() {
                        self.notes.insert("joint ranges: limits do not enter the equations of motion".into());
                    }
                    let pos = self.vec3(*j, &c, "pos", [0.0; 3]);
                    let axis = self.vec3(*j, &c, "axis", [0.0, 0.0, 1.0]);
                    let slide = kind == "slide";
                    let scale = if slide { 1.0 } else { self.compiler.angle };
                    let reference = self.number(*j, &c, "ref", 0.0) * scale;
                    let child = self.fresh(format!("{body_name}/{name}"));
                    let mut u = joint(
                        name.clone(),
                        if slide { Kind::Prismatic } else { Kind::Revolute },
                        &above,
                        &child,
                        frame_mul(&origin, &shapes::frame(if slide { [0.0; 3] } else { pos }, &shapes::identity())),
                        jat,
                    );
                    u.axis = axis;
                    u.axis_at = self.attr(*j, &c, "axis").map_or(jat, |(o, a)| self.main_at(o, a.range_value().start));
                    u.damping = self.number(*j, &c, "damping", 0.0);
                    u.friction = self.number(*j, &c, "frictionloss", 0.0);
                    u.armature = self.number(*j, &c, "armature", 0.0);
                    for (v, what) in [(u.damping, "damping"), (u.friction, "frictionloss"), (u.armature, "armature")] {
                        if v < 0.0 {
                            self.error(j.doc, j.at(), format!("joint `{name}`: `{what}` {v} is negative"));
                        }
                    }
                    u.dynamics_at = jat;
                    u.limits = range.map(|(r, _, _)| [r[0] * scale, r[1] * scale]).filter(|[lo, hi]| lo < hi);
                    if stiffness != 0.0 {
                        u.spring = Some((stiffness, self.number(*j, &c, "springref", 0.0) * scale));
                    }
                    if self.passive_off {
                        (u.damping, u.spring) = (0.0, None);
                    }
                    if self.joint_index.insert(name.clone(), (self.joints.len(), reference)).is_some() {
                        self.error(j.doc, j.at(), format!("joint `{name}` is defined twice"));
                    }
                    self.joints.push(u);
                    self.links.push(Link { name: child.clone(), at: jat, inertial: None });
                    // Back to the body's frame, with the joint at its `ref`.
                    let n = shapes::norm(axis);
                    let unit = if n > 0.0 { axis.map(|a| a / n) } else { [0.0, 0.0, 1.0] };
                    origin = if slide {
                        shapes::frame(unit.map(|a| -a * reference), &shapes::identity())
                    } else {
                        let turn = shapes::axis_angle(unit, -reference).unwrap_or_else(shapes::identity);
                        frame_mul(&shapes::frame([0.0; 3], &turn), &shapes::frame(pos.map(|p| -p), &shapes::identity()))
                    };
                    above = child;
                }
            }
        }
        if !above.is_empty() {
            self.links.push(Link { name: link.clone(), at, inertial: None });
            let weld_name = format!("{link} (welded)");
            self.joints.push(joint(weld_name, Kind::Fixed, &above, &link, origin, at));
        }
        let index = self.links.iter().rposition(|l| l.name == link).unwrap_or(0);
        self.links[index].inertial = self.inertial(n, &kids, &children_class, &body_name);
        let moves = moves || self.moving_parent(parent);
        let (sites, has_child) = self.contents(n, &children_class, &link, IDENTITY, false);
        if !has_child {
            self.leaves.push((link.clone(), sites, moves));
        }
    }

    /// Whether the link `parent` is moved by a joint (it is not welded to the world).
    fn moving_parent(&self, parent: &str) -> bool {
        let mut l = parent.to_string();
        while l != "world" {
            let Some(j) = self.joints.iter().find(|j| j.child == l) else { return false };
            if j.kind != Kind::Fixed {
                return true;
            }
            l = j.parent.clone();
        }
        false
    }

    /// The body's inertial data, from its `<inertial>` or from its geoms.
    fn inertial(&mut self, n: N<'a>, kids: &[N<'a>], class: &str, body: &str) -> Option<LinkInertial> {
        let own = kids.iter().find(|k| k.tag() == "inertial").copied();
        if kids.iter().filter(|k| k.tag() == "inertial").count() > 1 {
            self.error(n.doc, n.at(), format!("body `{body}` has more than one <inertial>"));
        }
        let from_geoms = matches!((self.compiler.inertia_from_geom, own), ("true", _) | ("auto", None));
        if !from_geoms {
            return own.map(|i| self.inertial_element(i, class, body));
        }
        let mut parts = Vec::new();
        let mut first = None;
        for g in kids.iter().filter(|k| k.tag() == "geom") {
            let c = self.class_of(*g, class);
            let group = self.number(*g, &c, "group", 0.0) as i64;
            if group < self.compiler.group_range[0] || group > self.compiler.group_range[1] {
                continue;
            }
            if let Some(part) = self.geom(*g, &c, body) {
                first.get_or_insert(self.main_at(*g, g.at()));
                parts.push(part);
            }
        }
        let at = first?;
        let total = combine(&parts);
        let mut origin = IDENTITY;
        for i in 0..3 {
            origin[i][3] = total.com[i];
        }
        Some(LinkInertial {
            origin,
            mass: total.mass,
            tensor: total.inertia,
            origin_at: at,
            mass_at: at,
            inertia_at: at,
        })
    }

    fn inertial_element(&mut self, i: N<'a>, class: &str, body: &str) -> LinkInertial {
        let at = self.main_at(i, i.at());
        if i.node.attribute("pos").is_none() {
            self.error(i.doc, i.at(), format!("body `{body}` <inertial> needs a `pos` attribute"));
        }
        let origin = self.pose(i, class);
        let mass = match self.numbers(i, class, "mass", 1, false) {
            Some((v, _, _)) => v[0],
            None => {
                if i.node.attribute("mass").is_none() {
                    self.error(i.doc, i.at(), format!("body `{body}` <inertial> needs a `mass` attribute"));
                }
                0.0
            }
        };
        let turned = ["quat", "axisangle", "euler", "xyaxes", "zaxis"].iter().find(|f| i.node.attribute(**f).is_some());
        if let (Some(turn), Some(_)) = (turned, i.node.attribute("fullinertia")) {
            let message = format!(
                "body `{body}` <inertial> gives `fullinertia` and `{turn}`: a full tensor is written in the body's axes, so MuJoCo takes no orientation with it"
            );
            self.error(i.doc, i.at(), message);
        }
        let diag = self.numbers(i, class, "diaginertia", 3, false);
        let full = self.numbers(i, class, "fullinertia", 6, false);
        let tensor = match (diag, full) {
            (Some(_), Some(_)) => {
                self.error(
                    i.doc,
                    i.at(),
                    format!("body `{body}` <inertial> gives both `diaginertia` and `fullinertia`: give one"),
                );
                [[0.0; 3]; 3]
            }
            (Some((d, _, _)), None) => [[d[0], 0.0, 0.0], [0.0, d[1], 0.0], [0.0, 0.0, d[2]]],
            (None, Some((f, _, _))) => [[f[0], f[3], f[4]], [f[3], f[1], f[5]], [f[4], f[5], f[2]]],
            (None, None) => {
                if i.node.attribute("diaginertia").is_none() && i.node.attribute("fullinertia").is_none() {
                    self.error(i.doc, i.at(), format!("body `{body}` <inertial> needs `diaginertia` or `fullinertia`"));
                }
                [[0.0; 3]; 3]
            }
        };
        LinkInertial { origin, mass, tensor, origin_at: at, mass_at: at, inertia_at: at }
    }

    /// A geom's inertial data in its body's frame, as MuJoCo computes it from density or mass.
    fn geom(&mut self, g: N<'a>, class: &str, body: &str) -> Option<(Frame, Inertial)> {
        let kind = self.word(
            g,
            class,
            "type",
            &["sphere", "capsule", "cylinder", "ellipsoid", "box", "plane", "hfield", "mesh", "sdf"],
        );
        if matches!(kind, "plane" | "hfield" | "mesh" | "sdf") {
            self.error(g.doc, g.at(), format!("body `{body}`: its inertia would come from a {kind} geom, which dyngen does not compute: give the body an <inertial>"));
            return None;
        }
        if self.word(g, class, "shellinertia", &["false", "true"]) == "true" {
            self.error(g.doc, g.at(), format!("body `{body}`: a geom with `shellinertia` (a hollow shell) is not modelled: give the body an <inertial>"));
            return None;
        }
        let size = self.numbers(g, class, "size", 3, true).map_or(vec![], |(v, _, _)| v);
        let fromto = self.numbers(g, class, "fromto", 6, false).map(|(v, _, _)| v);
        let need = match kind {
            "sphere" => 1,
            "capsule" | "cylinder" => {
                if fromto.is_some() {
                    1
                } else {
                    2
                }
            }
            _ => {
                if fromto.is_some() {
                    2
                } else {
                    3
                }
            }
        };
        if size.len() < need {
            self.error(
                g.doc,
                g.at(),
                format!("body `{body}`: a {kind} geom needs {need} numbers in `size` to have an inertia"),
            );
            return None;
        }
        let mut pose = self.pose(g, class);
        let mut half = None;
        if let Some(f) = &fromto {
            if kind == "sphere" {
                self.error(g.doc, g.at(), "a sphere geom cannot take `fromto`");
                return None;
            }
            let (a, b) = ([f[0], f[1], f[2]], [f[3], f[4], f[5]]);
            let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let length = shapes::norm(d);
            if length == 0.0 {
                self.error(g.doc, g.at(), format!("body `{body}`: a geom's `fromto` ends are the same point"));
                return None;
            }
            let r = shapes::z_axis(d).unwrap_or_else(shapes::identity);
            pose = shapes::frame([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0, (a[2] + b[2]) / 2.0], &r);
            half = Some(length / 2.0);
        }
        let primitive = match kind {
            "sphere" => Primitive::Sphere(size[0]),
            "capsule" => Primitive::Capsule(size[0], half.unwrap_or_else(|| size[1])),
            "cylinder" => Primitive::Cylinder(size[0], half.unwrap_or_else(|| size[1])),
            "ellipsoid" => Primitive::Ellipsoid([size[0], size[1], half.unwrap_or_else(|| size[2])]),
            _ => Primitive::Box([size[0], size[1], half.unwrap_or_else(|| size[2])]),
        };
        let density = match self.numbers(g, class, "mass", 1, false) {
            Some((m, _, _)) => {
                let v = primitive.volume();
                if v > 0.0 { m[0] / v } else { 0.0 }
            }
            None => self.number(g, class, "density", 1000.0),
        };
        Some((pose, primitive.inertial(density)))
    }

    /// `boundmass` and `boundinertia`, `balanceinertia`, then `settotalmass`, over every body but
    /// the world, in the order MuJoCo's compiler takes them: a body's mass raised to the bound,
    /// its principal moments each raised to theirs (a body without inertia gets both), moments
    /// that break the triangle inequality all set to their mean, the masses scaled to the total.
    fn masses(&mut self) {
        let (bound, moment) = (self.compiler.bound_mass, self.compiler.bound_inertia);
        let bodies: BTreeSet<&String> = self.body_links.values().filter(|l| *l != "world").collect();
        for link in self.links.iter_mut().filter(|l| bodies.contains(&l.name)) {
            if bound <= 0.0 && moment <= 0.0 {
                break;
            }
            let at = link.at;
            // A body with no inertia gets its bounds in a frame whose numbers are the body's own
            // pose in its parent, as MuJoCo's compiler places it (`body_ipos` = `body_pos`).
            let origin = self.body_poses.get(&link.name).copied().unwrap_or(IDENTITY);
            let i = link.inertial.get_or_insert(LinkInertial {
                origin,
                mass: 0.0,
                tensor: [[0.0; 3]; 3],
                origin_at: at,
                mass_at: at,
                inertia_at: at,
            });
            i.mass = i.mass.max(bound);
            if moment > 0.0 {
                let (values, axes) = super::inertia::principal_axes(&i.tensor);
                let raised = values.map(|v| v.max(moment));
                i.tensor = std::array::from_fn(|r| {
                    std::array::from_fn(|c| (0..3).map(|k| axes[r][k] * raised[k] * axes[c][k]).sum())
                });
            }
        }
        if self.compiler.balance_inertia {
            for i in self.links.iter_mut().filter_map(|l| l.inertial.as_mut()) {
                let (values, _) = super::inertia::principal_axes(&i.tensor);
                let [a, b, c] = values;
                if a + b < c || a + c < b || b + c < a {
                    let mean = (a + b + c) / 3.0;
                    i.tensor = [[mean, 0.0, 0.0], [0.0, mean, 0.0], [0.0, 0.0, mean]];
                }
            }
        }
        if let Some(total) = self.compiler.total_mass {
            let sum: f64 = self.links.iter().filter_map(|l| l.inertial.as_ref()).map(|i| i.mass).sum();
            if sum > 0.0 {
                let s = total / sum;
                for l in self.links.iter_mut().filter_map(|l| l.inertial.as_mut()) {
                    l.mass *= s;
                    l.tensor = l.tensor.map(|row| row.map(|e| e * s));
                }
            }
        }
    }

    /// The free body that floats: the one with joints below it. Free bodies without (a ball,
    /// a box to push) move on their own in these equations, which no contact couples: they are
    /// passed over; two free bodies with joints are two robots, an error.
    fn choose_the_robot(&mut self) {
        let below = |joints: &[UrdfJoint], root: &str| {
            let mut inside = BTreeSet::from([root.to_string()]);
            let mut count = 0;
            for j in joints {
                // Joints come parents first: a subtree is gathered in one pass.
                if inside.contains(&j.parent) {
                    inside.insert(j.child.clone());
                    count += usize::from(j.kind.movable());
                }
            }
            count
        };
        let free = std::mem::take(&mut self.free_bodies);
        let counts: Vec<usize> = free.iter().map(|&(k, _, _)| below(&self.joints, &self.joints[k].child)).collect();
        let robots: Vec<usize> = (0..free.len()).filter(|&i| counts[i] > 0).collect();
        if let [_, second, ..] = robots.as_slice() {
            let (k, doc, at) = free[*second];
            let message = format!(
                "body `{}`: a second free body with joints below it; dyngen models one robot",
                self.joints[k].child
            );
            self.error(doc, at, message);
            return;
        }
        let chosen = robots.first().copied().or((!free.is_empty()).then_some(0));
        self.floating = chosen.map(|i| free[i].0);
        for (i, &(k, _, _)) in free.iter().enumerate() {
            if Some(i) != chosen {
                let body = self.joints[k].child.clone();
                self.notes.insert(format!("free body `{body}`: an object apart from the robot, passed over"));
                self.joints[k].kind = Kind::Fixed;
            }
        }
    }

    /// With a free body, the world's other bodies stay put and out of the model: those welded
    /// to the world are passed over, and any other joint on the world is an error (two robots).
    fn float_the_free_body(&mut self) {
        let free = self.floating.unwrap_or(0);
        let base = self.joints[free].child.clone();
        let mut dropped = Vec::new();
        for (k, j) in self.joints.iter().enumerate() {
            if j.parent == "world" && k != free {
                dropped.push(k);
            }
        }
        for &k in &dropped {
            let j = &self.joints[k];
            if j.kind != Kind::Fixed {
                let (name, at) = (j.name.clone(), j.at);
                self.errors.push(Diagnostic::at(&self.sources[0].display, &self.sources[0].text, at, format!("joint `{name}` moves a body of <worldbody> beside the free body `{base}`: dyngen models one robot")));
            }
        }
        // Everything hanging from the world but the free body goes.
        let mut gone: BTreeSet<String> = BTreeSet::new();
        let mut changed = true;
        for &k in &dropped {
            gone.insert(self.joints[k].child.clone());
        }
        while changed {
            changed = false;
            for j in &self.joints {
                if gone.contains(&j.parent) && !gone.contains(&j.child) {
                    gone.insert(j.child.clone());
                    changed = true;
                }
            }
        }
        if !gone.is_empty() {
            self.notes.insert(format!(
                "{} link(s) fixed to the world beside the free body: they do not move",
                gone.iter().filter(|l| self.body_links.values().any(|b| b == *l)).count()
            ));
        }
        self.joints.retain(|j| !gone.contains(&j.child));
        self.links.retain(|l| !gone.contains(&l.name));
        self.leaves.retain(|(l, _, _)| !gone.contains(l));
        for s in self.site_links.values_mut() {
            if gone.contains(s) {
                s.clear();
            }
        }
        self.site_links.retain(|_, s| !s.is_empty());
        self.body_links.retain(|_, b| !gone.contains(b));
    }
}

/// A URDF-form joint between two links.
fn joint(name: String, kind: Kind, parent: &str, child: &str, origin: Frame, at: usize) -> UrdfJoint {
    UrdfJoint {
        name,
        at,
        kind,
        kind_at: at,
        parent: parent.to_string(),
        parent_at: at,
        child: child.to_string(),
        child_at: at,
        origin,
        rpy: None,
        axis: [0.0, 0.0, 1.0],
        axis_at: at,
        limits: None,
        velocity_limit: None,
        effort_limit: None,
        damping: 0.0,
        friction: 0.0,
        dynamics_at: at,
        mimic: None,
        armature: 0.0,
        spring: None,
    }
}
