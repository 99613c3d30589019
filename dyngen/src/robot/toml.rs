//! The TOML robot format, read through serde with spans so that every error has a location.

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::validate::{self, Places};
use super::{Actuator, Angle, Axis, Dh, DhConvention, Inertial, Joint, JointKind, Motor, Robot, Shape};
use crate::error::{Collector, Diagnostic, Error};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobot {
    name: Spanned<String>,
    dh: Spanned<String>,
    gravity: Option<Spanned<Vec<f64>>>,
    physical_consistency: Option<Spanned<String>>,
    joints: Spanned<Vec<RawJoint>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawJoint {
    #[serde(rename = "type")]
    kind: Spanned<String>,
    name: Option<Spanned<String>>,
    a: Spanned<f64>,
    alpha: Spanned<RawAngle>,
    d: Spanned<f64>,
    theta: Option<Spanned<RawAngle>>,
    limits: Option<Spanned<Vec<RawAngle>>>,
    mass: Spanned<f64>,
    com: Spanned<Vec<f64>>,
    inertia: Option<Spanned<RawInertia>>,
    shape: Option<Spanned<RawShape>>,
    actuator: Option<Spanned<RawActuator>>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RawAngle {
    Number(f64),
    Text(String),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInertia {
    xx: f64,
    yy: f64,
    zz: f64,
    #[serde(default)]
    xy: f64,
    #[serde(default)]
    xz: f64,
    #[serde(default)]
    yz: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShape {
    #[serde(rename = "type")]
    kind: String,
    axis: String,
    length: Option<f64>,
    width: Option<f64>,
    height: Option<f64>,
    radius: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawActuator {
    rotor_inertia: Option<Spanned<f64>>,
    gear_ratio: Option<Spanned<f64>>,
    viscous: Option<Spanned<f64>>,
    coulomb: Option<Spanned<Vec<f64>>>,
    resistance: Option<Spanned<f64>>,
    torque_constant: Option<Spanned<f64>>,
    back_emf: Option<Spanned<f64>>,
}

/// Reading spanned TOML values into a [`Collector`], each fault at its span.
trait Spans {
    fn at(&mut self, span: &Range<usize>, message: impl Into<String>);
    fn strictness(&mut self, key: &Option<Spanned<String>>) -> bool;
    fn finite(&mut self, v: &Spanned<f64>, what: &str) -> f64;
    fn vec3(&mut self, v: &Spanned<Vec<f64>>, what: &str) -> [f64; 3];
    fn angle(&mut self, raw: &RawAngle, span: &Range<usize>, what: &str) -> Angle;
}

impl Spans for Collector<'_> {
    fn at(&mut self, span: &Range<usize>, message: impl Into<String>) {
        self.error(span.start, message);
    }

    /// `physical_consistency = "error" | "warn"`: whether the consistency checks are errors.
    fn strictness(&mut self, key: &Option<Spanned<String>>) -> bool {
        match key.as_ref().map(|s| (s.get_ref().as_str(), s.span())) {
            None | Some(("error", _)) => true,
            Some(("warn", _)) => false,
            Some((other, span)) => {
                self.at(&span, format!("`physical_consistency` must be \"error\" or \"warn\", found \"{other}\""));
                true
            }
        }
    }

    fn finite(&mut self, v: &Spanned<f64>, what: &str) -> f64 {
        let x = *v.get_ref();
        if !x.is_finite() {
            self.at(&v.span(), format!("{what} must be a finite number, found {x}"));
            return 0.0;
        }
        x
    }

    fn vec3(&mut self, v: &Spanned<Vec<f64>>, what: &str) -> [f64; 3] {
        match v.get_ref().as_slice() {
            [x, y, z] if x.is_finite() && y.is_finite() && z.is_finite() => [*x, *y, *z],
            [_, _, _] => {
                self.at(&v.span(), format!("{what} must hold finite numbers"));
                [0.0; 3]
            }
            other => {
                self.at(&v.span(), format!("{what} must have 3 entries [x, y, z], found {}", other.len()));
                [0.0; 3]
            }
        }
    }

    fn angle(&mut self, raw: &RawAngle, span: &Range<usize>, what: &str) -> Angle {
        match raw {
            RawAngle::Number(x) if x.is_finite() => Angle::from_radians(*x),
            RawAngle::Number(x) => {
                self.at(span, format!("{what} must be a finite angle, found {x}"));
                Angle::ZERO
            }
            RawAngle::Text(t) => Angle::parse(t).unwrap_or_else(|e| {
                self.at(span, format!("{what}: {e}"));
                Angle::ZERO
            }),
        }
    }
}

/// A TOML file that takes its kinematics and inertias from a URDF and adds actuator data by
/// joint name.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUrdfRobot {
    name: Spanned<String>,
    urdf: Spanned<String>,
    tip: Option<String>,
    base: Option<String>,
    gravity: Option<Spanned<Vec<f64>>>,
    snap_tolerance: Option<Spanned<f64>>,
    physical_consistency: Option<Spanned<String>>,
    #[serde(default)]
    joints: Vec<RawUrdfJoint>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUrdfJoint {
    name: Spanned<String>,
    actuator: Spanned<RawActuator>,
}

/// Reads a robot from TOML text. `file` names the source in diagnostics; a `urdf = "..."`
/// reference is resolved against `dir`.
pub fn parse_toml_in(src: &str, file: &str, dir: &std::path::Path) -> Result<Robot, Error> {
    let table: toml::Table = toml::from_str(src).map_err(|e| serde_error(&e, src, file))?;
    if table.contains_key("urdf") {
        return parse_urdf_based(src, file, dir);
    }
    parse_toml(src, file)
}

fn parse_urdf_based(src: &str, file: &str, dir: &std::path::Path) -> Result<Robot, Error> {
    let (raw, early): (RawUrdfRobot, _) = match deserialize_collecting(src, file) {
        Ok(v) => (v, Vec::new()),
        Err((d, Some(v))) => (v, d),
        Err((d, None)) => return Err(Error::new(d)),
    };
    let mut cx = Collector::new(file, src);
    cx.errors = early;
    let mut options = super::UrdfOptions { tip: raw.tip.clone(), base: raw.base.clone(), ..Default::default() };
    if let Some(g) = &raw.gravity {
        options.gravity = cx.vec3(g, "`gravity`");
    }
    options.strict_consistency = cx.strictness(&raw.physical_consistency);
    if let Some(t) = &raw.snap_tolerance {
        options.snap_tolerance = cx.finite(t, "`snap_tolerance`");
        if !(0.0..super::MAX_SNAP_TOLERANCE).contains(&options.snap_tolerance) {
            cx.at(&t.span(), format!("`snap_tolerance` must be in [0, {:e})", super::MAX_SNAP_TOLERANCE));
        }
    }
    // The URDF is read even when this file has faults of its own: the chain's length is then
    // known, and its faults are reported with these.
    let rel = raw.urdf.get_ref();
    let path = dir.join(rel);
    // Name the URDF in messages as the TOML file's folder plus the reference.
    let shown =
        std::path::Path::new(file).parent().map_or(rel.clone(), |p| p.join(rel).to_string_lossy().replace('\\', "/"));
    let read = std::fs::read_to_string(&path).map_err(|e| {
        cx.error(raw.urdf.span().start, format!("cannot read URDF `{}`: {e}", path.display()));
        None
    });
    let read = read.and_then(|text| urdf_robot(&text, &shown, &options, file, src, &raw.urdf).map_err(Some));
    let mut robot = match read {
        Ok(robot) => robot,
        // This file's faults in its order, then the URDF's.
        Err(urdf) => {
            let (dof, theirs) = urdf.map_or((None, Vec::new()), |e| (e.dof, e.diagnostics));
            let mut e = if cx.failed() { cx.into_error() } else { Error::new(Vec::new()) };
            e.diagnostics.extend(theirs);
            e.dof = dof;
            return Err(e);
        }
    };
    robot.files.push(path);
    let names: Vec<String> = robot.joints.iter().map(|j| j.name.clone()).collect();
    let mut seen = Vec::new();
    for entry in &raw.joints {
        let name = entry.name.get_ref();
        let Some(k) = names.iter().position(|n| n == name) else {
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            let hint = did_you_mean(name, &refs);
            cx.at(
                &entry.name.span(),
                format!("joint `{name}` is not a movable joint of the chain (its joints: {}){hint}", names.join(", ")),
            );
            continue;
        };
        if seen.contains(&k) {
            cx.at(&entry.name.span(), format!("joint `{name}` is given twice"));
        }
        seen.push(k);
        let label = format!("joint `{name}`");
        robot.joints[k].actuator = actuator(&mut cx, &label, entry.actuator.get_ref());
    }
    if cx.failed() {
        return Err(cx.into_error().with_dof(robot.dof()));
    }
    robot.name = raw.name.get_ref().clone();
    robot.source = file.to_string();
    Ok(robot)
}

#[cfg(feature = "urdf")]
fn urdf_robot(
    urdf_src: &str,
    shown: &str,
    options: &super::UrdfOptions,
    _file: &str,
    _src: &str,
    _at: &Spanned<String>,
) -> Result<Robot, Error> {
    super::parse_urdf(urdf_src, shown, options)
}

#[cfg(not(feature = "urdf"))]
fn urdf_robot(
    _urdf_src: &str,
    _shown: &str,
    _options: &super::UrdfOptions,
    file: &str,
    src: &str,
    at: &Spanned<String>,
) -> Result<Robot, Error> {
    Err(Diagnostic::at(file, src, at.span().start, "URDF support is off: enable the `urdf` feature of dyngen").into())
}

/// Reads a robot from TOML text in the DH format. `file` names the source in diagnostics.
pub fn parse_toml(src: &str, file: &str) -> Result<Robot, Error> {
    let (raw, early): (RawRobot, _) = match deserialize_collecting(src, file) {
        Ok(v) => (v, Vec::new()),
        Err((d, Some(v))) => (v, d),
        Err((d, None)) => return Err(Error::new(d)),
    };
    let mut cx = Collector::new(file, src);
    cx.errors = early;

    let name = raw.name.get_ref().trim().to_string();
    if name.is_empty() {
        cx.at(&raw.name.span(), "`name` must not be empty");
    }
    let convention = match raw.dh.get_ref().as_str() {
        "standard" => DhConvention::Standard,
        "modified" => DhConvention::Modified,
        other => {
            let hint = did_you_mean(other, &["standard", "modified"]);
            cx.at(
                &raw.dh.span(),
                format!("unknown DH convention `{other}`: expected \"standard\" or \"modified\"{hint}"),
            );
            DhConvention::Standard
        }
    };
    let gravity = raw.gravity.as_ref().map_or(super::DEFAULT_GRAVITY, |g| cx.vec3(g, "`gravity`"));
    let strict = cx.strictness(&raw.physical_consistency);
    if raw.joints.get_ref().is_empty() {
        cx.at(&raw.joints.span(), "the robot needs at least one `[[joints]]` entry");
    }
    validate::chain_length(&mut cx, raw.joints.get_ref().len(), || {
        raw.joints.get_ref().get(validate::MAX_JOINTS).map(|j| j.kind.span().start)
    });

    let mut joints = Vec::new();
    for (index, rj) in raw.joints.get_ref().iter().enumerate() {
        joints.push(joint(&mut cx, convention, strict, index, rj));
    }
    for (i, j) in joints.iter().enumerate() {
        if let Some(first) = joints[..i].iter().position(|k| k.name == j.name) {
            let span = raw.joints.get_ref()[i].name.as_ref().map_or(raw.joints.get_ref()[i].kind.span(), |n| n.span());
            cx.at(&span, format!("joint name `{}` is used twice (joints {} and {})", j.name, first + 1, i + 1));
        }
    }

    if cx.failed() {
        return Err(cx.into_error().with_dof(joints.len()));
    }
    Ok(Robot {
        name,
        source: file.to_string(),
        convention: Some(convention),
        gravity,
        joints,
        tip: super::IDENTITY,
        warnings: cx.warnings,
        welded: Vec::new(),
        snapped: Vec::new(),
        files: Vec::new(),
    })
}

fn joint(cx: &mut Collector<'_>, convention: DhConvention, strict: bool, index: usize, rj: &RawJoint) -> Joint {
    let label = format!("joint {}", index + 1);
    let kind = match rj.kind.get_ref().as_str() {
        "revolute" => JointKind::Revolute,
        "prismatic" => JointKind::Prismatic,
        other => {
            let hint = did_you_mean(other, &["revolute", "prismatic"]);
            cx.at(
                &rj.kind.span(),
                format!("{label}: unknown joint type `{other}`: expected \"revolute\" or \"prismatic\"{hint}"),
            );
            JointKind::Revolute
        }
    };
    let name = match &rj.name {
        Some(n) if n.get_ref().trim().is_empty() => {
            cx.at(&n.span(), format!("{label}: the joint name must not be empty"));
            String::new()
        }
        Some(n) => n.get_ref().clone(),
        None => format!("q{}", index + 1),
    };
    let a = cx.finite(&rj.a, &format!("{label}: `a`"));
    let d = cx.finite(&rj.d, &format!("{label}: `d`"));
    let alpha = cx.angle(rj.alpha.get_ref(), &rj.alpha.span(), &format!("{label}: `alpha`"));
    let theta =
        rj.theta.as_ref().map_or(Angle::ZERO, |t| cx.angle(t.get_ref(), &t.span(), &format!("{label}: `theta`")));
    let dh = Dh { a, alpha, d, theta };

    let limits = rj.limits.as_ref().and_then(|l| {
        let span = l.span();
        let values: Vec<f64> = l
            .get_ref()
            .iter()
            .map(|v| match (kind, v) {
                (JointKind::Prismatic, RawAngle::Text(_)) => {
                    cx.at(&span, format!("{label}: prismatic limits are lengths in metres, not angles"));
                    0.0
                }
                _ => cx.angle(v, &span, &format!("{label}: `limits`")).radians,
            })
            .collect();
        match values.as_slice() {
            [lo, hi] if lo < hi => Some([*lo, *hi]),
            [_, _] => {
                cx.at(&span, format!("{label}: `limits` must be [lower, upper] with lower < upper"));
                None
            }
            _ => {
                cx.at(&span, format!("{label}: `limits` must have two entries [lower, upper]"));
                None
            }
        }
    });

    let mass = cx.finite(&rj.mass, &format!("{label}: `mass`"));
    let com = cx.vec3(&rj.com, &format!("{label}: `com`"));
    let inertia = match (&rj.inertia, &rj.shape) {
        (Some(i), None) => inertia_tensor(cx, &label, i),
        (None, Some(s)) => shape(cx, &label, s).map_or([[0.0; 3]; 3], |s| s.inertia(mass)),
        (Some(_), Some(s)) => {
            cx.at(&s.span(), format!("{label}: give either `inertia` or `shape`, not both"));
            [[0.0; 3]; 3]
        }
        (None, None) if mass == 0.0 => [[0.0; 3]; 3],
        (None, None) => {
            cx.at(
                &rj.mass.span(),
                format!("{label}: a link with mass needs `inertia` or `shape` (for a point mass write inertia = {{ xx = 0, yy = 0, zz = 0 }})"),
            );
            [[0.0; 3]; 3]
        }
    };
    let inertial = Inertial { mass, com, inertia };
    let places = Places {
        mass: rj.mass.span().start,
        com: rj.com.span().start,
        inertia: rj.inertia.as_ref().map_or(rj.mass.span(), |i| i.span()).start,
    };
    validate::inertial(cx, &label, &inertial, places, strict);

    let actuator = rj.actuator.as_ref().map_or_else(Actuator::default, |a| actuator(cx, &label, a.get_ref()));
    let (before, angle_offset, after) = Joint::dh_frames(convention, kind, &dh);
    Joint {
        name,
        kind,
        before,
        angle_offset,
        after,
        dh: Some(dh),
        limits,
        inertial,
        actuator,
        friction: Default::default(),
        location: Some(crate::error::line_col(cx.src, rj.kind.span().start)),
    }
}

fn inertia_tensor(cx: &mut Collector<'_>, label: &str, i: &Spanned<RawInertia>) -> [[f64; 3]; 3] {
    let r = i.get_ref();
    let values = [r.xx, r.yy, r.zz, r.xy, r.xz, r.yz];
    if values.iter().any(|v| !v.is_finite()) {
        cx.at(&i.span(), format!("{label}: `inertia` must hold finite numbers"));
        return [[0.0; 3]; 3];
    }
    [[r.xx, r.xy, r.xz], [r.xy, r.yy, r.yz], [r.xz, r.yz, r.zz]]
}

fn shape(cx: &mut Collector<'_>, label: &str, s: &Spanned<RawShape>) -> Option<Shape> {
    let r = s.get_ref();
    let span = s.span();
    let axis = match r.axis.as_str() {
        "x" => Axis::X,
        "y" => Axis::Y,
        "z" => Axis::Z,
        other => {
            cx.at(&span, format!("{label}: shape axis must be \"x\", \"y\" or \"z\", found \"{other}\""));
            return None;
        }
    };
    let fields = [("length", r.length), ("width", r.width), ("height", r.height), ("radius", r.radius)];
    type Make = fn(Axis, [f64; 4]) -> Shape;
    let (needed, shape): (&[&str], Make) = match r.kind.as_str() {
        "rod" => (&["length"], |axis, v| Shape::Rod { axis, length: v[0] }),
        "box" => {
            (&["length", "width", "height"], |axis, v| Shape::Box { axis, length: v[0], width: v[1], height: v[2] })
        }
        "cylinder" => (&["radius", "length"], |axis, v| Shape::Cylinder { axis, length: v[0], radius: v[3] }),
        other => {
            let hint = did_you_mean(other, &["rod", "box", "cylinder"]);
            cx.at(&span, format!("{label}: unknown shape `{other}`: expected \"rod\", \"box\" or \"cylinder\"{hint}"));
            return None;
        }
    };
    let mut ok = true;
    for (field, value) in fields {
        match (needed.contains(&field), value) {
            (true, None) => {
                cx.at(&span, format!("{label}: a {} shape needs `{field}`", r.kind));
                ok = false;
            }
            (true, Some(v)) if !(v.is_finite() && v > 0.0) => {
                cx.at(&span, format!("{label}: shape `{field}` must be a positive finite number, found {v}"));
                ok = false;
            }
            (false, Some(_)) => {
                cx.at(&span, format!("{label}: a {} shape has no `{field}` (it takes {})", r.kind, needed.join(", ")));
                ok = false;
            }
            _ => {}
        }
    }
    let v = fields.map(|(_, v)| v.unwrap_or(0.0));
    ok.then(|| shape(axis, v))
}

fn actuator(cx: &mut Collector<'_>, label: &str, a: &RawActuator) -> Actuator {
    let mut out = Actuator::default();
    let nonneg = |cx: &mut Collector<'_>, v: &Option<Spanned<f64>>, what: &str, default: f64| -> f64 {
        v.as_ref().map_or(default, |v| {
            let x = cx.finite(v, &format!("{label}: actuator `{what}`"));
            if x < 0.0 {
                cx.at(&v.span(), format!("{label}: actuator `{what}` must not be negative, found {x}"));
            }
            x
        })
    };
    out.rotor_inertia = nonneg(cx, &a.rotor_inertia, "rotor_inertia", 0.0);
    out.viscous = nonneg(cx, &a.viscous, "viscous", 0.0);
    if let Some(n) = &a.gear_ratio {
        out.gear_ratio = cx.finite(n, &format!("{label}: actuator `gear_ratio`"));
        if out.gear_ratio == 0.0 {
            cx.at(&n.span(), format!("{label}: actuator `gear_ratio` must not be zero"));
        }
    }
    if let Some(c) = &a.coulomb {
        match c.get_ref().as_slice() {
            [p, m] if p.is_finite() && m.is_finite() && *p >= 0.0 && *m <= 0.0 => out.coulomb = [*p, *m],
            [_, _] => cx.at(
                &c.span(),
                format!("{label}: actuator `coulomb` = [c_plus, c_minus] must be finite with c_plus >= 0 and c_minus <= 0 (friction opposes motion)"),
            ),
            _ => cx.at(&c.span(), format!("{label}: actuator `coulomb` must have two entries [c_plus, c_minus]")),
        }
    }
    // The DC motor's electrical constants come together or not at all.
    let electrical =
        [("resistance", &a.resistance), ("torque_constant", &a.torque_constant), ("back_emf", &a.back_emf)];
    let given: Vec<&str> = electrical.iter().filter(|(_, v)| v.is_some()).map(|(k, _)| *k).collect();
    if given.len() == 3 {
        let mut values = [0.0; 3];
        for (slot, (key, v)) in values.iter_mut().zip(electrical) {
            let v = v.as_ref().expect("given");
            let x = cx.finite(v, &format!("{label}: actuator `{key}`"));
            if x <= 0.0 {
                cx.at(&v.span(), format!("{label}: actuator `{key}` must be positive, found {x}"));
            }
            *slot = x;
        }
        out.motor = Some(Motor { resistance: values[0], torque_constant: values[1], back_emf: values[2] });
    } else if let Some((_, Some(v))) = electrical.iter().find(|(_, v)| v.is_some()) {
        let missing: Vec<&str> = electrical.iter().filter(|(_, v)| v.is_none()).map(|(k, _)| *k).collect();
        cx.at(
            &v.span(),
            format!(
                "{label}: the DC-motor model needs `resistance`, `torque_constant` and `back_emf` together; missing {}",
                missing.join(", ")
            ),
        );
    }
    out
}

/// Turns a serde/TOML error into a located diagnostic, with a hint for misspelt keys.
/// Deserialises, collecting schema errors instead of stopping at the first: each located
/// unknown-field or invalid-value error is recorded, its item blanked out with spaces (so that
/// every offset stays put), and the text read again. Errors that blanking itself causes
/// (a now-missing field, a dangling `=`) end the search unrecorded. Returns the value read from
/// the blanked text, when there is one, alongside the errors.
fn deserialize_collecting<T: serde::de::DeserializeOwned>(
    src: &str,
    file: &str,
) -> Result<T, (Vec<Diagnostic>, Option<T>)> {
    let mut text: Vec<u8> = src.as_bytes().to_vec();
    let mut found: Vec<Diagnostic> = Vec::new();
    loop {
        let current = String::from_utf8_lossy(&text).into_owned();
        let e = match toml::from_str::<T>(&current) {
            Ok(v) if found.is_empty() => return Ok(v),
            Ok(v) => return Err((found, Some(v))),
            Err(e) => e,
        };
        let message = e.message();
        let recoverable = ["unknown field", "unknown variant", "invalid type", "invalid value"]
            .iter()
            .any(|k| message.starts_with(k));
        if !found.is_empty() && !recoverable {
            return Err((found, None));
        }
        found.extend(serde_error(&e, src, file).diagnostics);
        let Some(span) = e.span().filter(|s| recoverable && found.len() < 20 && s.start < text.len()) else {
            return Err((found, None));
        };
        // Blank the item: from the fault to the next separator at bracket depth 0.
        let mut depth = 0i32;
        let mut end = span.start;
        while end < text.len() {
            match text[end] {
                b'[' | b'{' => depth += 1,
                b']' | b'}' if depth == 0 => break,
                b']' | b'}' => depth -= 1,
                b',' if depth == 0 => {
                    end += 1;
                    break;
                }
                b'\n' if depth == 0 => break,
                _ => {}
            }
            end += 1;
        }
        // The last item of an inline table or array takes the comma before it along.
        let mut start = span.start;
        if end < text.len() && matches!(text[end], b'}' | b']') {
            let mut k = start;
            while k > 0 && text[k - 1] == b' ' {
                k -= 1;
            }
            if k > 0 && text[k - 1] == b',' {
                start = k - 1;
            }
        }
        let before = text.clone();
        for b in &mut text[start..end] {
            if *b != b'\n' {
                *b = b' ';
            }
        }
        if text == before {
            return Err((found, None));
        }
    }
}

fn serde_error(e: &toml::de::Error, src: &str, file: &str) -> Error {
    let offset = e.span().map_or(0, |s| s.start);
    let mut message = e.message().trim().to_string();
    if let Some(rest) = message.strip_prefix("unknown field `") {
        if let Some((field, expected)) = rest.split_once("`, expected") {
            let candidates: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
            message.push_str(&did_you_mean(field, &candidates));
        }
    }
    let mut d = Diagnostic::at(file, src, offset, message);
    if e.span().is_none() {
        d.location = None;
    }
    Error::from(d)
}

/// ", did you mean `x`?" for the closest candidate within a small edit distance.
pub(crate) fn did_you_mean(word: &str, candidates: &[&str]) -> String {
    candidates
        .iter()
        .map(|c| (edit_distance(word, c), *c))
        .filter(|(d, c)| *d <= 2.max(c.len() / 3))
        .min()
        .map_or(String::new(), |(_, c)| format!(", did you mean `{c}`?"))
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    const PENDULUM: &str = r#"
name = "pendulum"
dh = "standard"
gravity = [0, -9.81, 0]

[[joints]]
type = "revolute"
a = 1.0
alpha = 0
d = 0
mass = 2.0
com = [0, 0, 0]
inertia = { xx = 0, yy = 0, zz = 0 }
"#;

    fn err(src: &str) -> String {
        parse_toml(src, "r.toml").unwrap_err().to_string()
    }

    #[test]
    fn reads_a_pendulum() {
        let r = parse_toml(PENDULUM, "p.toml").unwrap();
        assert_eq!(r.dof(), 1);
        assert_eq!(r.gravity, [0.0, -9.81, 0.0]);
        assert_eq!(r.joints[0].name, "q1");
        assert_eq!(r.joints[0].after[0][3], 1.0);
    }

    #[test]
    fn typos_are_located_and_hinted() {
        let e = err(&PENDULUM.replace("alpha = 0", "alhpa = 0"));
        assert!(e.starts_with("r.toml:9:1: error: unknown field `alhpa`"), "{e}");
        assert!(e.contains("did you mean `alpha`?"), "{e}");
        let e = err(&PENDULUM.replace("\"revolute\"", "\"revolut\""));
        assert!(e.starts_with("r.toml:7:8: error: joint 1: unknown joint type `revolut`"), "{e}");
        assert!(e.contains("did you mean `revolute`?"), "{e}");
    }

    #[test]
    fn schema_errors_are_collected_too() {
        let src = PENDULUM
            .replace("alpha = 0", "alpha = 0\nalhpa = 0")
            .replace("mass = 2.0", "mass = -2.0")
            .replace("inertia = { xx = 0, yy = 0, zz = 0 }", "inertia = { xx = 0, yy = 0, zz = 0, xz = 0, zx = 1 }");
        let e = parse_toml(&src, "r.toml").unwrap_err();
        let messages: Vec<String> = e.diagnostics.iter().map(|d| d.to_string()).collect();
        assert!(messages.iter().any(|m| m.contains("unknown field `alhpa`")), "{messages:#?}");
        assert!(messages.iter().any(|m| m.contains("unknown field `zx`")), "{messages:#?}");
        assert!(messages.iter().any(|m| m.contains("must not be negative")), "{messages:#?}");
        assert_eq!(e.diagnostics.len(), 3, "no follow-on errors: {messages:#?}");
        // Blanking a typo away must not invent a missing-field error.
        let e = parse_toml(&PENDULUM.replace("alpha = 0", "alhpa = 0"), "r.toml").unwrap_err();
        assert_eq!(e.diagnostics.len(), 1, "{e}");
    }

    #[test]
    fn errors_are_collected() {
        let src = PENDULUM.replace("mass = 2.0", "mass = -2.0").replace("com = [0, 0, 0]", "com = [0, 0]");
        let e = parse_toml(&src, "r.toml").unwrap_err();
        assert_eq!(e.diagnostics.len(), 2, "{e}");
        assert!(e.diagnostics[0].message.contains("must not be negative"));
        assert_eq!(e.diagnostics[0].location, Some((11, 8)));
        assert!(e.diagnostics[1].message.contains("3 entries"));
    }

    #[test]
    fn physical_consistency_is_an_error_unless_relaxed() {
        let bad = PENDULUM.replace("zz = 0 }", "zz = 1 }");
        assert!(err(&bad).contains("triangle inequality"));
        let relaxed = bad.replace("dh = \"standard\"", "dh = \"standard\"\nphysical_consistency = \"warn\"");
        let r = parse_toml(&relaxed, "r.toml").unwrap();
        assert_eq!(r.warnings.len(), 1);
        let not_psd = PENDULUM.replace("xx = 0, yy = 0, zz = 0", "xx = 1, yy = 1, zz = 1, xy = 2");
        assert!(err(&not_psd).contains("not positive semi-definite"));
    }

    #[test]
    fn bad_values() {
        assert!(err(&PENDULUM.replace("alpha = 0", "alpha = \"ninety\"")).contains("cannot read angle"));
        assert!(err(&PENDULUM.replace("a = 1.0", "a = nan")).contains("finite"));
        assert!(err(&PENDULUM.replace("dh = \"standard\"", "dh = \"standart\"")).contains("did you mean `standard`?"));
        assert!(
            err(&PENDULUM.replace("inertia = { xx = 0, yy = 0, zz = 0 }", "")).contains("needs `inertia` or `shape`")
        );
        let coul = format!("{PENDULUM}actuator = {{ coulomb = [-0.1, 0.1] }}\n");
        assert!(err(&coul).contains("friction opposes motion"));
        let shape =
            PENDULUM.replace("inertia = { xx = 0, yy = 0, zz = 0 }", "shape = { type = \"rod\", axis = \"x\" }");
        assert!(err(&shape).contains("a rod shape needs `length`"));
    }

    #[test]
    fn edit_distance_works() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(did_you_mean("prismatik", &["revolute", "prismatic"]), ", did you mean `prismatic`?");
        assert_eq!(did_you_mean("spherical", &["revolute", "prismatic"]), "");
    }
}
