//! The TOML robot format, read through serde with spans so that every error has a location.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::expr::{self, Expr};
use super::validate::{self, Places};
use super::{
    Actuator, Angle, Axis, Dh, DhConvention, Inertial, Joint, JointKind, Motor, Parameter, Robot, Shape, Symbolic,
};
use crate::error::{Collector, Diagnostic, Error};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobot {
    name: Spanned<String>,
    dh: Spanned<String>,
    parameters: Option<BTreeMap<String, Spanned<RawValue>>>,
    gravity: Option<Spanned<Vec<Val>>>,
    physical_consistency: Option<Spanned<String>>,
    /// The velocity scale of Coulomb friction's smooth form ([`Robot::smooth_coulomb`]).
    smooth_coulomb: Option<Val>,
    /// Whether the base floats ([`Robot::floating_base`]), as the option says it.
    floating_base: Option<Spanned<bool>>,
    /// The floating base's own body ([`Robot::base_inertial`]).
    base: Option<Spanned<RawBase>>,
    /// None, or empty, only for a floating body alone.
    joints: Option<Spanned<Vec<Spanned<RawJoint>>>>,
}

/// `[base]`: the body of the base frame, which moves when the base floats.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table of the base body's `mass`, `com`, and `inertia` or `shape`")]
struct RawBase {
    mass: Val,
    com: Spanned<Vec<Val>>,
    inertia: Option<Spanned<RawInertia>>,
    shape: Option<Spanned<RawShape>>,
}

/// The `parent` of a joint that hangs from the base frame, as the first row does.
const BASE: &str = "base";

/// A number, or an expression over the file's parameters (`"m2*l2^2/12"`).
enum RawValue {
    Number(f64),
    Text(String),
}

impl<'de> Deserialize<'de> for RawValue {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = RawValue;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a number, or an expression over the [parameters] as a string (\"l1/2\")")
            }
            fn visit_f64<E>(self, v: f64) -> Result<RawValue, E> {
                Ok(RawValue::Number(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<RawValue, E> {
                Ok(RawValue::Number(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<RawValue, E> {
                Ok(RawValue::Number(v as f64))
            }
            fn visit_str<E>(self, v: &str) -> Result<RawValue, E> {
                Ok(RawValue::Text(v.to_string()))
            }
        }
        d.deserialize_any(Visitor)
    }
}

type Val = Spanned<RawValue>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawJoint {
    // The required keys are options here, so that a joint without one is reported with the
    // faults after it ([`Required`]), not by serde, which would stop the reading there.
    #[serde(rename = "type")]
    kind: Option<Spanned<String>>,
    name: Option<Spanned<String>>,
    a: Option<Val>,
    alpha: Option<Spanned<RawAngle>>,
    d: Option<Val>,
    theta: Option<Spanned<RawAngle>>,
    limits: Option<Spanned<Vec<RawAngle>>>,
    mass: Option<Val>,
    com: Option<Spanned<Vec<Val>>>,
    inertia: Option<Spanned<RawInertia>>,
    shape: Option<Spanned<RawShape>>,
    actuator: Option<Spanned<RawActuator>>,
    /// A spring at the joint: `{ stiffness = k, reference = q_ref }`.
    spring: Option<Spanned<RawSpring>>,
    /// The joint this one hangs from, by name, or `"base"` (modified DH only); the previous
    /// one by default.
    parent: Option<Spanned<String>>,
    /// Khalil and Kleinfinger's rotation about and offset along the parent's z before the row's
    /// `alpha` and `a`, for a joint that does not continue its parent's common normal.
    gamma: Option<Spanned<RawAngle>>,
    b: Option<Val>,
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
    xx: Val,
    yy: Val,
    zz: Val,
    xy: Option<Val>,
    xz: Option<Val>,
    yz: Option<Val>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShape {
    #[serde(rename = "type")]
    kind: String,
    axis: String,
    length: Option<Val>,
    width: Option<Val>,
    height: Option<Val>,
    radius: Option<Val>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpring {
    /// N·m/rad (or N/m), not negative.
    stiffness: Val,
    /// The relaxed coordinate: an angle (rad, or "30deg") for a revolute joint, metres for a
    /// prismatic one; 0 by default.
    reference: Option<Spanned<RawAngle>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawActuator {
    rotor_inertia: Option<Val>,
    gear_ratio: Option<Val>,
    viscous: Option<Val>,
    coulomb: Option<Spanned<Vec<Val>>>,
    resistance: Option<Val>,
    torque_constant: Option<Val>,
    back_emf: Option<Val>,
}

/// Reading spanned TOML values into a [`Collector`], each fault at its span.
trait Spans {
    fn at(&mut self, span: &Range<usize>, message: impl Into<String>);
    fn strictness(&mut self, key: &Option<Spanned<String>>) -> bool;
    fn finite(&mut self, v: &Spanned<f64>, what: &str) -> f64;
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

    fn angle(&mut self, raw: &RawAngle, span: &Range<usize>, what: &str) -> Angle {
        match raw {
            RawAngle::Number(x) if x.is_finite() => {
                // A bare number is radians; beyond a full turn it is almost always degrees.
                if x.abs() > std::f64::consts::TAU {
                    self.warn(
                        span.start,
                        format!(
                            "{what} is {x} rad, more than a full turn: a bare number is radians; did you mean \"{x}deg\"?"
                        ),
                    );
                }
                Angle::from_radians(*x)
            }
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

/// A value as read: its number, and the expression it was written as (a number is an
/// expression too).
#[derive(Clone, Debug)]
struct Quantity {
    value: f64,
    expr: Expr,
}

impl Quantity {
    fn zero() -> Quantity {
        Quantity { value: 0.0, expr: Expr::Num(0.0) }
    }
}

/// The `[parameters]` table: names, values, where each is written and whether it is used.
#[derive(Default)]
struct Params {
    names: Vec<String>,
    values: Vec<f64>,
    at: Vec<usize>,
    used: Vec<bool>,
}

/// Reads a file's values into a [`Collector`]: numbers, and expressions over the parameters.
struct Reader<'c, 'a> {
    cx: &'c mut Collector<'a>,
    params: Params,
}

impl<'c, 'a> Reader<'c, 'a> {
    /// Reads `[parameters]`: each a finite number, named like an identifier that no name of
    /// the equations takes. In file order.
    fn new(cx: &'c mut Collector<'a>, raw: &Option<BTreeMap<String, Spanned<RawValue>>>) -> Self {
        let mut params = Params::default();
        let mut entries: Vec<(&String, &Spanned<RawValue>)> = raw.iter().flatten().collect();
        entries.sort_by_key(|(_, v)| v.span().start);
        for (name, v) in entries {
            // The key's own position: the last occurrence of its name before the value.
            let at = cx.src[..v.span().start].rfind(name.as_str()).unwrap_or(v.span().start);
            let identifier = name.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_')
                && name.chars().all(|c| c.is_alphanumeric() || c == '_');
            if !identifier {
                cx.error(
                    at,
                    format!("parameter `{name}`: a parameter's name is a letter or `_`, then letters, digits or `_`"),
                );
            } else if expr::clashes(name) {
                cx.error(
                    at,
                    format!(
                        "parameter `{name}` would read as one of the equations' own names (c2 = cos q2, s23, q1, qd1, d12, c_112, G1, K, ...): choose another"
                    ),
                );
            }
            let value = match v.get_ref() {
                RawValue::Number(x) if x.is_finite() => *x,
                RawValue::Number(x) => {
                    cx.at(&v.span(), format!("parameter `{name}` must be a finite number, found {x}"));
                    0.0
                }
                RawValue::Text(_) => {
                    cx.at(
                        &v.span(),
                        format!("parameter `{name}` is a number (expressions go where the parameters are used)"),
                    );
                    0.0
                }
            };
            params.names.push(name.clone());
            params.values.push(value);
            params.at.push(at);
            params.used.push(false);
        }
        Reader { cx, params }
    }

    /// A number or an expression; faults inside an expression are located inside its string.
    fn value(&mut self, v: &Val, what: &str) -> Quantity {
        match v.get_ref() {
            RawValue::Number(x) if x.is_finite() => Quantity { value: *x, expr: Expr::Num(*x) },
            RawValue::Number(x) => {
                self.cx.at(&v.span(), format!("{what} must be a finite number, found {x}"));
                Quantity::zero()
            }
            RawValue::Text(text) => {
                let start = v.span().start;
                let rest = &self.cx.src[start..];
                let quote = if rest.starts_with("\"\"\"") || rest.starts_with("'''") { 3 } else { 1 };
                let names = &self.params.names;
                let resolve = |name: &str| -> Result<usize, String> {
                    names.iter().position(|n| n == name).ok_or_else(|| {
                        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
                        let hint = did_you_mean(name, &refs);
                        if names.is_empty() {
                            format!("unknown parameter `{name}`: name it in a [parameters] table")
                        } else {
                            format!("unknown parameter `{name}` (the parameters: {}){hint}", names.join(", "))
                        }
                    })
                };
                match expr::parse(text, &resolve) {
                    Ok(e) => {
                        let mut used = Vec::new();
                        e.params(&mut used);
                        for k in used {
                            self.params.used[k] = true;
                        }
                        let value = e.eval(&self.params.values);
                        if value.is_finite() {
                            Quantity { value, expr: e }
                        } else {
                            self.cx.at(&v.span(), format!("{what} = {text:?} is {value}, not a finite number"));
                            Quantity::zero()
                        }
                    }
                    Err(f) => {
                        self.cx.error(start + quote + f.at, format!("{what}: {}", f.message));
                        Quantity::zero()
                    }
                }
            }
        }
    }

    /// `N` values written as an array laid out as `layout` (`[x, y, z]`).
    fn values<const N: usize>(&mut self, v: &Spanned<Vec<Val>>, what: &str, layout: &str) -> [Quantity; N] {
        let items = v.get_ref();
        if items.len() != N {
            self.cx.at(&v.span(), format!("{what} must have {N} entries {layout}, found {}", items.len()));
            return std::array::from_fn(|_| Quantity::zero());
        }
        std::array::from_fn(|k| self.value(&items[k], what))
    }

    /// Warns about the parameters nothing uses, and hands back the table.
    /// `smooth_coulomb = s`: a positive velocity scale, or none.
    fn smoothing(&mut self, v: &Option<Val>) -> Option<f64> {
        let v = v.as_ref()?;
        let x = self.value(v, "`smooth_coulomb`").value;
        match super::check_smooth_coulomb(x) {
            Ok(()) => Some(x),
            Err(message) => {
                self.cx.at(&v.span(), message);
                None
            }
        }
    }

    fn finish(self) -> Vec<Parameter> {
        let p = self.params;
        for (k, name) in p.names.iter().enumerate() {
            if !p.used[k] {
                let d = Diagnostic::at(self.cx.file, self.cx.src, p.at[k], format!("parameter `{name}` is never used"));
                self.cx.warnings.push(d.warning());
            }
        }
        p.names.into_iter().zip(p.values).map(|(name, value)| Parameter { name, value }).collect()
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
    parameters: Option<BTreeMap<String, Spanned<RawValue>>>,
    gravity: Option<Spanned<Vec<Val>>>,
    snap_tolerance: Option<Spanned<f64>>,
    physical_consistency: Option<Spanned<String>>,
    smooth_coulomb: Option<Val>,
    floating_base: Option<Spanned<bool>>,
    #[serde(default)]
    joints: Vec<RawUrdfJoint>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUrdfJoint {
    name: Spanned<String>,
    actuator: Spanned<RawActuator>,
}

/// What tells the two TOML forms apart: a `urdf` reference, and what `base` is.
#[derive(Deserialize)]
struct Probe {
    urdf: Option<toml::Value>,
    base: Option<Spanned<toml::Value>>,
}

/// Reads a robot from TOML text. `file` names the source in diagnostics; a `urdf = "..."`
/// reference is resolved against `dir`.
pub fn parse_toml_in(src: &str, file: &str, dir: &std::path::Path) -> Result<Robot, Error> {
    let probe: Probe = toml::from_str(src).map_err(|e| serde_error(&e, src, file))?;
    if probe.urdf.is_none() {
        return parse_toml(src, file);
    }
    if let Some(base) = probe.base.filter(|b| b.get_ref().is_table()) {
        // Read on, the table's keys would each be a fault of the top level.
        let message = "a TOML file over a URDF takes its base body from the URDF (the root link, with the links welded to it): here `base = \"<link>\"` names the link the chain starts from, and a [base] table belongs to DH tables";
        return Err(Diagnostic::at(file, src, base.span().start, message).into());
    }
    parse_urdf_based(src, file, dir)
}

fn parse_urdf_based(src: &str, file: &str, dir: &std::path::Path) -> Result<Robot, Error> {
    let (raw, early): (RawUrdfRobot, _) = match deserialize_collecting(src, file) {
        Ok(v) => (v, Vec::new()),
        Err((d, Some(v))) => (v, d),
        Err((d, None)) => return Err(Error::new(d)),
    };
    let mut cx = Collector::new(file, src);
    cx.errors = early;
    let mut r = Reader::new(&mut cx, &raw.parameters);
    let mut options = super::UrdfOptions { tip: raw.tip.clone(), base: raw.base.clone(), ..Default::default() };
    if let Some(g) = &raw.gravity {
        options.gravity = r.values::<3>(g, "`gravity`", "[x, y, z]").map(|q| q.value);
    }
    options.strict_consistency = r.cx.strictness(&raw.physical_consistency);
    options.floating_base = raw.floating_base.as_ref().is_some_and(|f| *f.get_ref());
    let smooth_coulomb = r.smoothing(&raw.smooth_coulomb);
    if let Some(t) = &raw.snap_tolerance {
        let tolerance = r.cx.finite(t, "`snap_tolerance`");
        options.snap_tolerance = Some(tolerance);
        if !(0.0..super::MAX_SNAP_TOLERANCE).contains(&tolerance) {
            r.cx.at(&t.span(), format!("`snap_tolerance` must be in [0, {:e})", super::MAX_SNAP_TOLERANCE));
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
        r.cx.error(raw.urdf.span().start, format!("cannot read URDF `{}`: {e}", path.display()));
        None
    });
    let read = read.and_then(|text| urdf_robot(&text, &shown, &options, file, src, &raw.urdf).map_err(Some));
    let mut robot = match read {
        Ok(robot) => robot,
        // This file's faults in its order, then the URDF's.
        Err(urdf) => {
            r.finish();
            let (dof, theirs) = urdf.map_or((None, Vec::new()), |e| (e.dof, e.diagnostics));
            let mut e = if cx.failed() { cx.into_error() } else { Error::new(Vec::new()) };
            e.diagnostics.extend(theirs);
            e.dof = dof;
            return Err(e);
        }
    };
    robot.files.push(path);
    if let Some(f) = raw.floating_base.as_ref().filter(|f| !*f.get_ref() && robot.floating_base) {
        r.cx.at(
            &f.span(),
            format!(
                "`floating_base = false`, but the URDF `{shown}` hangs its root link from `world` by a `floating` joint, so the robot floats: remove the key, or bolt the root down in the URDF"
            ),
        );
    }
    let names: Vec<String> = robot.joints.iter().map(|j| j.name.clone()).collect();
    let mut seen = Vec::new();
    for entry in &raw.joints {
        let name = entry.name.get_ref();
        let Some(k) = names.iter().position(|n| n == name) else {
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            let hint = did_you_mean(name, &refs);
            r.cx.at(
                &entry.name.span(),
                format!("joint `{name}` is not a movable joint of the chain (its joints: {}){hint}", names.join(", ")),
            );
            continue;
        };
        if seen.contains(&k) {
            r.cx.at(&entry.name.span(), format!("joint `{name}` is given twice"));
        }
        seen.push(k);
        let label = format!("joint `{name}`");
        robot.joints[k].actuator = actuator(&mut r, &label, entry.actuator.get_ref()).0;
    }
    robot.parameters = r.finish();
    robot.warnings.append(&mut cx.warnings);
    if cx.failed() {
        return Err(cx.into_error().with_dof(robot.dof()));
    }
    robot.name = raw.name.get_ref().clone();
    robot.source = file.to_string();
    robot.smooth_coulomb = smooth_coulomb;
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
    let mut r = Reader::new(&mut cx, &raw.parameters);

    let name = raw.name.get_ref().trim().to_string();
    if name.is_empty() {
        r.cx.at(&raw.name.span(), "`name` must not be empty");
    }
    let convention = match raw.dh.get_ref().as_str() {
        "standard" => DhConvention::Standard,
        "modified" => DhConvention::Modified,
        other => {
            let hint = did_you_mean(other, &["standard", "modified"]);
            r.cx.at(
                &raw.dh.span(),
                format!("unknown DH convention `{other}`: expected \"standard\" or \"modified\"{hint}"),
            );
            DhConvention::Standard
        }
    };
    let gravity: [Quantity; 3] = match &raw.gravity {
        Some(g) => r.values(g, "`gravity`", "[x, y, z]"),
        None => super::DEFAULT_GRAVITY.map(|v| Quantity { value: v, expr: Expr::Num(v) }),
    };
    let strict = r.cx.strictness(&raw.physical_consistency);
    let smooth_coulomb = r.smoothing(&raw.smooth_coulomb);
    let floating = raw.floating_base.as_ref().is_some_and(|f| *f.get_ref());
    let raw_joints: &[Spanned<RawJoint>] = raw.joints.as_ref().map_or(&[], |j| j.get_ref());
    if raw_joints.is_empty() && !floating {
        // Where the empty list is written, else the top of the file.
        let at = raw.joints.as_ref().map_or(0..0, Spanned::span);
        r.cx.at(
            &at,
            "the robot needs at least one `[[joints]]` entry (a floating rigid body alone is `floating_base = true` with a `[base]` body)",
        );
    }
    validate::chain_length(r.cx, raw_joints.len(), || raw_joints.get(validate::MAX_JOINTS).map(|j| j.span().start));
    let base_inertial = raw.base.as_ref().map_or(Inertial::ZERO, |b| {
        let b = b.get_ref();
        let fields = LinkFields { mass: &b.mass, com: &b.com, inertia: &b.inertia, shape: &b.shape };
        link(&mut r, "`[base]`", strict, fields).inertial
    });

    let mut joints = Vec::new();
    for (index, rj) in raw_joints.iter().enumerate() {
        joints.push(joint(&mut r, convention, strict, index, rj));
    }
    // `parent = "<joint>"`: a tree, written in modified DH with parents before their children.
    let names: Vec<String> = joints.iter().map(|j| j.name.clone()).collect();
    for (i, rj) in raw_joints.iter().enumerate() {
        let Some(p) = &rj.get_ref().parent else { continue };
        let label = format!("joint {}", i + 1);
        if convention == DhConvention::Standard {
            r.cx.at(
                &p.span(),
                format!("{label}: `parent` needs dh = \"modified\" (Khalil-Kleinfinger): each row is written from its parent's frame"),
            );
        }
        if p.get_ref() == BASE {
            // The base frame, as for the first row: another limb of the base.
            match names.iter().position(|n| n == BASE) {
                Some(k) => r.cx.at(
                    &p.span(),
                    format!(
                        "{label}: `parent = \"{BASE}\"` names the base frame, and joint {} is named `{BASE}` too: rename that joint",
                        k + 1
                    ),
                ),
                None => joints[i].parent = None,
            }
            continue;
        }
        match names.iter().position(|n| n == p.get_ref()) {
            Some(k) if k < i => joints[i].parent = Some(k),
            Some(k) if k == i => r.cx.at(&p.span(), format!("{label}: a joint cannot hang from itself")),
            Some(k) => r.cx.at(
                &p.span(),
                format!(
                    "{label}: parent `{}` is joint {}, written after this one: write parents before their children",
                    p.get_ref(),
                    k + 1
                ),
            ),
            None => {
                let known: Vec<&str> = names[..i].iter().map(String::as_str).chain([BASE]).collect();
                let hint = did_you_mean(p.get_ref(), &known);
                r.cx.at(
                    &p.span(),
                    format!(
                        "{label}: parent `{}` is not a joint of this file, nor `{BASE}` (the base frame){hint}",
                        p.get_ref()
                    ),
                );
            }
        }
    }
    // A tree's frames: each leaf joint's link frame, named by the joint.
    let chain = joints.iter().enumerate().all(|(k, j)| j.parent == k.checked_sub(1));
    let frames: Vec<super::NamedFrame> = if chain {
        Vec::new()
    } else {
        (0..joints.len())
            .filter(|&k| !joints.iter().any(|j| j.parent == Some(k)))
            .map(|k| super::NamedFrame {
                name: joints[k].name.clone(),
                joint: Some(k),
                offset: super::IDENTITY,
                surface: false,
            })
            .collect()
    };
    for (i, j) in joints.iter().enumerate() {
        if let Some(first) = joints[..i].iter().position(|k| k.name == j.name) {
            let span = |k: usize| raw_joints[k].get_ref().name.as_ref().map_or(raw_joints[k].span(), |n| n.span());
            let (l, c) = crate::error::line_col(r.cx.src, span(first).start);
            let message = format!(
                "joint name `{}` is used twice (joints {} and {}; the first at {l}:{c})",
                j.name,
                first + 1,
                i + 1
            );
            r.cx.at(&span(i), message);
        }
    }
    let parameters = r.finish();

    if cx.failed() {
        return Err(cx.into_error().with_dof(joints.len()));
    }
    Ok(Robot {
        name,
        source: file.to_string(),
        convention: Some(convention),
        gravity: gravity.clone().map(|q| q.value),
        symbolic_gravity: Some(gravity.map(|q| q.expr)),
        parameters,
        joints,
        tip: super::IDENTITY,
        frames,
        warnings: cx.warnings,
        strict_consistency: strict,
        smooth_coulomb,
        base_inertial,
        floating_base: floating,
        welded: Vec::new(),
        snapped: Vec::new(),
        files: Vec::new(),
        notes: Vec::new(),
    })
}

/// A joint's required keys, each as written or, when it is missing (reported at the joint's
/// `[[joints]]` table), a neutral value that raises no fault of its own: a revolute joint with
/// zero lengths and no mass at the origin.
struct Required<'a> {
    kind: &'a Spanned<String>,
    a: &'a Val,
    alpha: &'a Spanned<RawAngle>,
    d: &'a Val,
    mass: &'a Val,
    com: &'a Spanned<Vec<Val>>,
}

/// The neutral values of [`Required`], placed at the joint's table.
struct Neutral {
    kind: Spanned<String>,
    zero: Val,
    angle: Spanned<RawAngle>,
    com: Spanned<Vec<Val>>,
}

impl Neutral {
    fn at(span: Range<usize>) -> Neutral {
        let zero = || Spanned::new(span.clone(), RawValue::Number(0.0));
        Neutral {
            kind: Spanned::new(span.clone(), "revolute".to_string()),
            zero: zero(),
            angle: Spanned::new(span.clone(), RawAngle::Number(0.0)),
            com: Spanned::new(span.clone(), vec![zero(), zero(), zero()]),
        }
    }
}

impl<'a> Required<'a> {
    /// Reports each missing key at the joint's table, unless a misspelling of it in the table
    /// was reported already (`alhpa`: "did you mean `alpha`?").
    fn of(r: &mut Reader<'_, '_>, label: &str, table: &'a Spanned<RawJoint>, neutral: &'a Neutral) -> Required<'a> {
        let span = table.span();
        // The table runs from its header to the next header.
        let src = r.cx.src;
        let end = src.get(span.end..).and_then(|rest| rest.find("\n[")).map_or(src.len(), |k| span.end + k);
        let lines = crate::error::line_col(src, span.start).0..=crate::error::line_col(src, end).0;
        let mut missing = |key: &str, present: bool| {
            let misspelt = r.cx.errors.iter().any(|d| {
                d.message.contains(&format!("did you mean `{key}`?"))
                    && d.location.is_some_and(|(l, _)| lines.contains(&l))
            });
            if !present && !misspelt {
                let what = match key {
                    "type" => "\"revolute\" or \"prismatic\"",
                    "com" => "the centre of mass [x, y, z]",
                    "mass" => "the link's mass",
                    _ => "a DH parameter",
                };
                r.cx.at(&span, format!("{label}: missing key `{key}` ({what})"));
            }
        };
        let rj = table.get_ref();
        missing("type", rj.kind.is_some());
        missing("a", rj.a.is_some());
        missing("alpha", rj.alpha.is_some());
        missing("d", rj.d.is_some());
        missing("mass", rj.mass.is_some());
        missing("com", rj.com.is_some());
        Required {
            kind: rj.kind.as_ref().unwrap_or(&neutral.kind),
            a: rj.a.as_ref().unwrap_or(&neutral.zero),
            alpha: rj.alpha.as_ref().unwrap_or(&neutral.angle),
            d: rj.d.as_ref().unwrap_or(&neutral.zero),
            mass: rj.mass.as_ref().unwrap_or(&neutral.zero),
            com: rj.com.as_ref().unwrap_or(&neutral.com),
        }
    }
}

fn joint(
    r: &mut Reader<'_, '_>,
    convention: DhConvention,
    strict: bool,
    index: usize,
    table: &Spanned<RawJoint>,
) -> Joint {
    let label = format!("joint {}", index + 1);
    let neutral = Neutral::at(table.span());
    let req = Required::of(r, &label, table, &neutral);
    let rj = table.get_ref();
    let kind = match req.kind.get_ref().as_str() {
        "revolute" => JointKind::Revolute,
        "prismatic" => JointKind::Prismatic,
        other => {
            let hint = did_you_mean(other, &["revolute", "prismatic"]);
            r.cx.at(
                &req.kind.span(),
                format!("{label}: unknown joint type `{other}`: expected \"revolute\" or \"prismatic\"{hint}"),
            );
            JointKind::Revolute
        }
    };
    let name = match &rj.name {
        Some(n) if n.get_ref().trim().is_empty() => {
            r.cx.at(&n.span(), format!("{label}: the joint name must not be empty"));
            String::new()
        }
        Some(n) => n.get_ref().clone(),
        None => format!("q{}", index + 1),
    };
    let a = r.value(req.a, &format!("{label}: `a`"));
    let d = r.value(req.d, &format!("{label}: `d`"));
    let alpha = r.cx.angle(req.alpha.get_ref(), &req.alpha.span(), &format!("{label}: `alpha`"));
    let theta =
        rj.theta.as_ref().map_or(Angle::ZERO, |t| r.cx.angle(t.get_ref(), &t.span(), &format!("{label}: `theta`")));
    let gamma =
        rj.gamma.as_ref().map_or(Angle::ZERO, |t| r.cx.angle(t.get_ref(), &t.span(), &format!("{label}: `gamma`")));
    let b = rj.b.as_ref().map_or_else(Quantity::zero, |b| r.value(b, &format!("{label}: `b`")));
    if convention == DhConvention::Standard {
        if let Some(g) = &rj.gamma {
            r.cx.at(
                &g.span(),
                format!("{label}: `gamma` belongs to modified DH (Khalil-Kleinfinger): set dh = \"modified\""),
            );
        }
        if let Some(b) = &rj.b {
            r.cx.at(
                &b.span(),
                format!("{label}: `b` belongs to modified DH (Khalil-Kleinfinger): set dh = \"modified\""),
            );
        }
    }
    let dh = Dh { a: a.value, alpha, d: d.value, theta, gamma, b: b.value };

    let limits = rj.limits.as_ref().and_then(|l| {
        let span = l.span();
        let values: Vec<f64> = l
            .get_ref()
            .iter()
            .map(|v| match (kind, v) {
                (JointKind::Prismatic, RawAngle::Text(_)) => {
                    r.cx.at(&span, format!("{label}: prismatic limits are lengths in metres, not angles"));
                    0.0
                }
                _ => r.cx.angle(v, &span, &format!("{label}: `limits`")).radians,
            })
            .collect();
        match values.as_slice() {
            [lo, hi] if lo < hi => Some([*lo, *hi]),
            [_, _] => {
                r.cx.at(&span, format!("{label}: `limits` must be [lower, upper] with lower < upper"));
                None
            }
            _ => {
                r.cx.at(&span, format!("{label}: `limits` must have two entries [lower, upper]"));
                None
            }
        }
    });

    let link =
        link(r, &label, strict, LinkFields { mass: req.mass, com: req.com, inertia: &rj.inertia, shape: &rj.shape });
    let spring = rj.spring.as_ref().map(|s| {
        let s = s.get_ref();
        let k = r.value(&s.stiffness, &format!("{label}: spring `stiffness`")).value;
        if k < 0.0 {
            r.cx.at(&s.stiffness.span(), format!("{label}: spring `stiffness` must not be negative, found {k}"));
        }
        let reference = s.reference.as_ref().map_or(0.0, |v| match (kind, v.get_ref()) {
            (JointKind::Prismatic, RawAngle::Text(_)) => {
                r.cx.at(
                    &v.span(),
                    format!("{label}: a prismatic joint's spring `reference` is a length in metres, not an angle"),
                );
                0.0
            }
            (_, raw) => r.cx.angle(raw, &v.span(), &format!("{label}: spring `reference`")).radians,
        });
        super::Spring { stiffness: k, reference }
    });

    let (actuator, motor_exprs) = rj
        .actuator
        .as_ref()
        .map_or_else(|| (Actuator::default(), ActuatorExprs::default()), |a| actuator(r, &label, a.get_ref()));
    let (before, angle_offset, after) = Joint::dh_frames(convention, kind, &dh);
    let symbolic = Symbolic {
        a: a.expr,
        d: d.expr,
        b: b.expr,
        mass: link.mass.expr,
        com: link.com.map(|c| c.expr),
        inertia: link.inertia.map(|row| row.map(|c| c.expr)),
        rotor_inertia: motor_exprs.rotor_inertia,
        gear_ratio: motor_exprs.gear_ratio,
        viscous: motor_exprs.viscous,
        coulomb: motor_exprs.coulomb,
        motor: motor_exprs.motor,
    };
    Joint {
        name,
        kind,
        parent: index.checked_sub(1),
        mimic: None,
        before,
        angle_offset,
        after,
        dh: Some(dh),
        limits,
        continuous: false,
        velocity_limit: None,
        effort_limit: None,
        inertial: link.inertial,
        actuator,
        friction: Default::default(),
        spring,
        location: Some(crate::error::line_col(r.cx.src, req.kind.span().start)),
        symbolic: Some(Box::new(symbolic)),
    }
}

/// The inertial fields of a link as written: a joint's, or the floating base's `[base]`.
struct LinkFields<'a> {
    mass: &'a Val,
    com: &'a Spanned<Vec<Val>>,
    inertia: &'a Option<Spanned<RawInertia>>,
    shape: &'a Option<Spanned<RawShape>>,
}

/// A link's inertial data as numbers, with the expressions they were written as.
struct Link {
    inertial: Inertial,
    mass: Quantity,
    com: [Quantity; 3],
    inertia: [[Quantity; 3]; 3],
}

/// Reads a link's `mass`, `com`, and `inertia` or `shape`, and checks them as a body
/// ([`validate::inertial`]); `label` begins each message.
fn link(r: &mut Reader<'_, '_>, label: &str, strict: bool, f: LinkFields<'_>) -> Link {
    let mass = r.value(f.mass, &format!("{label}: `mass`"));
    let com: [Quantity; 3] = r.values(f.com, &format!("{label}: `com`"), "[x, y, z]");
    let zero = || std::array::from_fn(|_| std::array::from_fn(|_| Quantity::zero()));
    let inertia: [[Quantity; 3]; 3] = match (f.inertia, f.shape) {
        (Some(i), None) => inertia_tensor(r, label, i),
        (None, Some(s)) => shape(r, label, s, &mass).unwrap_or_else(zero),
        (Some(_), Some(s)) => {
            r.cx.at(&s.span(), format!("{label}: give either `inertia` or `shape`, not both"));
            zero()
        }
        (None, None) if mass.value == 0.0 => zero(),
        (None, None) => {
            r.cx.at(
                &f.mass.span(),
                format!("{label}: a link with mass needs `inertia` or `shape` (for a point mass write inertia = {{ xx = 0, yy = 0, zz = 0 }})"),
            );
            zero()
        }
    };
    let inertial = Inertial {
        mass: mass.value,
        com: com.clone().map(|c| c.value),
        inertia: inertia.clone().map(|row| row.map(|c| c.value)),
    };
    let places = Places {
        mass: f.mass.span().start,
        com: f.com.span().start,
        inertia: f.inertia.as_ref().map_or(f.mass.span(), |i| i.span()).start,
    };
    validate::inertial(r.cx, label, &inertial, places, strict, validate::Authored::Own);
    if mass.value < 0.0 {
        // A negative mass written through parameters: the fault is where they are defined.
        let mut used = Vec::new();
        mass.expr.params(&mut used);
        used.dedup();
        let sources: Vec<String> = used
            .iter()
            .map(|&k| {
                let (line, col) = crate::error::line_col(r.cx.src, r.params.at[k]);
                format!(
                    "parameter `{}` = {} is defined at {}:{line}:{col}",
                    r.params.names[k], r.params.values[k], r.cx.file
                )
            })
            .collect();
        if let (false, Some(e)) = (sources.is_empty(), r.cx.errors.last_mut()) {
            e.message = format!("{} ({})", e.message, sources.join("; "));
        }
    }
    Link { inertial, mass, com, inertia }
}

fn inertia_tensor(r: &mut Reader<'_, '_>, label: &str, i: &Spanned<RawInertia>) -> [[Quantity; 3]; 3] {
    let raw = i.get_ref();
    let what = format!("{label}: `inertia`");
    let mut v = |x: &Option<Val>| x.as_ref().map_or_else(Quantity::zero, |x| r.value(x, &what));
    let (xy, xz, yz) = (v(&raw.xy), v(&raw.xz), v(&raw.yz));
    let mut v = |x: &Val| r.value(x, &what);
    let (xx, yy, zz) = (v(&raw.xx), v(&raw.yy), v(&raw.zz));
    [[xx, xy.clone(), xz.clone()], [xy, yy, yz.clone()], [xz, yz, zz]]
}

/// A shape's inertia about its centre of mass, as numbers and as expressions (the textbook
/// formulas over the written dimensions and mass).
fn shape(r: &mut Reader<'_, '_>, label: &str, s: &Spanned<RawShape>, mass: &Quantity) -> Option<[[Quantity; 3]; 3]> {
    let raw = s.get_ref();
    let span = s.span();
    let axis = match raw.axis.as_str() {
        "x" => Axis::X,
        "y" => Axis::Y,
        "z" => Axis::Z,
        other => {
            r.cx.at(&span, format!("{label}: shape axis must be \"x\", \"y\" or \"z\", found \"{other}\""));
            return None;
        }
    };
    let fields = [("length", &raw.length), ("width", &raw.width), ("height", &raw.height), ("radius", &raw.radius)];
    let needed: &[&str] = match raw.kind.as_str() {
        "rod" => &["length"],
        "box" => &["length", "width", "height"],
        "cylinder" => &["radius", "length"],
        other => {
            let hint = did_you_mean(other, &["rod", "box", "cylinder"]);
            r.cx.at(
                &span,
                format!("{label}: unknown shape `{other}`: expected \"rod\", \"box\" or \"cylinder\"{hint}"),
            );
            return None;
        }
    };
    let mut ok = true;
    let mut dims: [Quantity; 4] = std::array::from_fn(|_| Quantity::zero());
    for (k, (field, value)) in fields.iter().enumerate() {
        match (needed.contains(field), value) {
            (true, None) => {
                r.cx.at(&span, format!("{label}: a {} shape needs `{field}`", raw.kind));
                ok = false;
            }
            (true, Some(v)) => {
                let q = r.value(v, &format!("{label}: shape `{field}`"));
                if q.value <= 0.0 {
                    r.cx.at(
                        &v.span(),
                        format!("{label}: shape `{field}` must be a positive finite number, found {}", q.value),
                    );
                    ok = false;
                }
                dims[k] = q;
            }
            (false, Some(_)) => {
                r.cx.at(
                    &span,
                    format!("{label}: a {} shape has no `{field}` (it takes {})", raw.kind, needed.join(", ")),
                );
                ok = false;
            }
            (false, None) => {}
        }
    }
    if !ok {
        return None;
    }
    let [length, width, height, radius] = dims;
    let numbers = match raw.kind.as_str() {
        "rod" => Shape::Rod { axis, length: length.value },
        "box" => Shape::Box { axis, length: length.value, width: width.value, height: height.value },
        _ => Shape::Cylinder { axis, length: length.value, radius: radius.value },
    };
    let tensor = numbers.inertia(mass.value);
    // The same formulas over the expressions: principal moments about (axis, next, after).
    let m = || mass.expr.clone();
    let sq = |q: &Quantity| Expr::Pow(Box::new(q.expr.clone()), 2);
    let over = |e: Expr, k: f64| Expr::Div(Box::new(e), Box::new(Expr::Num(k)));
    let times = |a: Expr, b: Expr| Expr::Mul(Box::new(a), Box::new(b));
    let plus = |a: Expr, b: Expr| Expr::Add(Box::new(a), Box::new(b));
    let moments: [Expr; 3] = match raw.kind.as_str() {
        "rod" => [Expr::Num(0.0), over(times(m(), sq(&length)), 12.0), over(times(m(), sq(&length)), 12.0)],
        "box" => [
            over(times(m(), plus(sq(&width), sq(&height))), 12.0),
            over(times(m(), plus(sq(&height), sq(&length))), 12.0),
            over(times(m(), plus(sq(&width), sq(&length))), 12.0),
        ],
        _ => {
            let perp = over(times(m(), plus(times(Expr::Num(3.0), sq(&radius)), sq(&length))), 12.0);
            [over(times(m(), sq(&radius)), 2.0), perp.clone(), perp]
        }
    };
    let mut out: [[Quantity; 3]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| Quantity::zero()));
    for (k, e) in moments.into_iter().enumerate() {
        let i = (axis.index() + k) % 3;
        out[i][i] = Quantity { value: tensor[i][i], expr: e };
    }
    Some(out)
}

/// The actuator's values as expressions, for the symbolic model.
struct ActuatorExprs {
    rotor_inertia: Expr,
    gear_ratio: Expr,
    viscous: Expr,
    coulomb: [Expr; 2],
    motor: Option<[Expr; 3]>,
}

impl Default for ActuatorExprs {
    fn default() -> Self {
        ActuatorExprs {
            rotor_inertia: Expr::Num(0.0),
            gear_ratio: Expr::Num(1.0),
            viscous: Expr::Num(0.0),
            coulomb: [Expr::Num(0.0), Expr::Num(0.0)],
            motor: None,
        }
    }
}

fn actuator(r: &mut Reader<'_, '_>, label: &str, a: &RawActuator) -> (Actuator, ActuatorExprs) {
    let mut out = Actuator::default();
    let mut exprs = ActuatorExprs::default();
    let nonneg = |r: &mut Reader<'_, '_>, v: &Option<Val>, what: &str| -> Option<Quantity> {
        v.as_ref().map(|v| {
            let x = r.value(v, &format!("{label}: actuator `{what}`"));
            if x.value < 0.0 {
                r.cx.at(&v.span(), format!("{label}: actuator `{what}` must not be negative, found {}", x.value));
            }
            x
        })
    };
    if let Some(q) = nonneg(r, &a.rotor_inertia, "rotor_inertia") {
        out.rotor_inertia = q.value;
        exprs.rotor_inertia = q.expr;
    }
    if let Some(q) = nonneg(r, &a.viscous, "viscous") {
        out.viscous = q.value;
        exprs.viscous = q.expr;
    }
    if let Some(n) = &a.gear_ratio {
        let q = r.value(n, &format!("{label}: actuator `gear_ratio`"));
        if q.value == 0.0 {
            r.cx.at(&n.span(), format!("{label}: actuator `gear_ratio` must not be zero"));
        }
        out.gear_ratio = q.value;
        exprs.gear_ratio = q.expr;
    }
    if let Some(c) = &a.coulomb {
        let [p, m]: [Quantity; 2] = r.values(c, &format!("{label}: actuator `coulomb`"), "[c_plus, c_minus]");
        if p.value >= 0.0 && m.value <= 0.0 {
            out.coulomb = [p.value, m.value];
            exprs.coulomb = [p.expr, m.expr];
        } else if c.get_ref().len() == 2 {
            r.cx.at(
                &c.span(),
                format!("{label}: actuator `coulomb` = [c_plus, c_minus] must have c_plus >= 0 and c_minus <= 0 (friction opposes motion)"),
            );
        }
    }
    // The DC motor's electrical constants come together or not at all.
    let electrical =
        [("resistance", &a.resistance), ("torque_constant", &a.torque_constant), ("back_emf", &a.back_emf)];
    let given = electrical.iter().filter(|(_, v)| v.is_some()).count();
    if given == 3 {
        let mut values = [0.0; 3];
        let mut written = [Expr::Num(0.0), Expr::Num(0.0), Expr::Num(0.0)];
        for ((slot, expr), (key, v)) in values.iter_mut().zip(&mut written).zip(electrical) {
            let v = v.as_ref().expect("given");
            let x = r.value(v, &format!("{label}: actuator `{key}`"));
            if x.value <= 0.0 {
                r.cx.at(&v.span(), format!("{label}: actuator `{key}` must be positive, found {}", x.value));
            }
            (*slot, *expr) = (x.value, x.expr);
        }
        out.motor = Some(Motor { resistance: values[0], torque_constant: values[1], back_emf: values[2] });
        exprs.motor = Some(written);
    } else if let Some((_, Some(v))) = electrical.iter().find(|(_, v)| v.is_some()) {
        let missing: Vec<&str> = electrical.iter().filter(|(_, v)| v.is_none()).map(|(k, _)| *k).collect();
        r.cx.at(
            &v.span(),
            format!(
                "{label}: the DC-motor model needs `resistance`, `torque_constant` and `back_emf` together; missing {}",
                missing.join(", ")
            ),
        );
    }
    (out, exprs)
}

/// Deserialises, collecting schema errors instead of stopping at the first: each located
/// unknown-field or invalid-value error is recorded, its item blanked out with spaces (so that
/// every offset stays put), and the text read again. A required key that is then missing in a
/// `[table]` (`alhpa = 0` was blanked, so `alpha` is missing) gets a neutral value written into
/// the blanked space of the same table ([`placeholder`]), so that the reading goes on to the
/// file's later faults; it is reported unless the misspelt key's hint already named it. Other
/// errors that blanking causes (a dangling `=`) end the search unrecorded. Returns the value
/// read from the blanked text, when there is one, alongside the errors.
fn deserialize_collecting<T: serde::de::DeserializeOwned>(
    src: &str,
    file: &str,
) -> Result<T, (Vec<Diagnostic>, Option<T>)> {
    let mut text: Vec<u8> = src.as_bytes().to_vec();
    let mut found: Vec<Diagnostic> = Vec::new();
    // The blanked ranges not yet reused.
    let mut blanks: Vec<(usize, usize)> = Vec::new();
    loop {
        let current = String::from_utf8_lossy(&text).into_owned();
        let e = match toml::from_str::<T>(&current) {
            Ok(v) if found.is_empty() => return Ok(v),
            Ok(v) => return Err((found, Some(v))),
            Err(e) => e,
        };
        let message = e.message();
        if let (Some(field), Some(span)) =
            (message.strip_prefix("missing field `").and_then(|r| r.split('`').next()), e.span())
        {
            // A `[table]` or `[[table]]` header: the table runs to the next header.
            // (The top-level table's span is empty, at 0.)
            let header = text.get(span.start) == Some(&b'[') || span == (0..0);
            let table_end = (span.end..text.len())
                .find(|&k| text[k] == b'[' && (k == 0 || text[k - 1] == b'\n'))
                .unwrap_or(text.len());
            let entry = placeholder(field).map(|v| format!("{field}={v}"));
            let room = entry.as_ref().and_then(|entry| {
                blanks.iter().position(|&(s, e)| header && s >= span.end && e <= table_end && e - s >= entry.len())
            });
            if let (Some(entry), Some(k)) = (entry, room) {
                let (start, _) = blanks.remove(k);
                text[start..start + entry.len()].copy_from_slice(entry.as_bytes());
                if !found.iter().any(|d| d.message.contains(&format!("did you mean `{field}`?"))) {
                    found.extend(serde_error(&e, src, file).diagnostics);
                }
                continue;
            }
        }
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
        if !text[start..end].contains(&b'\n') {
            blanks.push((start, end));
        }
    }
}

/// A neutral value for a required key that a misspelling left missing, so that reading can go
/// on: one that raises no fault of its own later (a zero length, no mass at the origin).
fn placeholder(field: &str) -> Option<&'static str> {
    Some(match field {
        "type" => "\"revolute\"",
        "a" | "d" | "alpha" | "mass" => "0",
        "com" => "[0,0,0]",
        "dh" => "\"standard\"",
        "name" => "\"robot\"",
        _ => return None,
    })
}

/// Turns a serde/TOML error into a located diagnostic, with a hint for misspelt keys.
fn serde_error(e: &toml::de::Error, src: &str, file: &str) -> Error {
    let offset = e.span().map_or(0, |s| s.start);
    let mut message = e.message().trim().to_string();
    if let Some(rest) = message.strip_prefix("unknown field `") {
        if let Some((field, expected)) = rest.split_once("`, expected") {
            let candidates: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
            if TOP_LEVEL.contains(&field) && !candidates.iter().any(|c| *c == "dh" || *c == "urdf") {
                // TOML puts a key after a [table] header into that table.
                message.push_str(&format!(
                    "; `{field}` is a key of the file's top level: write it above the first [table] or [[table]]"
                ));
            } else {
                message.push_str(&did_you_mean(field, &candidates));
            }
        }
    }
    let mut d = Diagnostic::at(file, src, offset, message);
    if e.span().is_none() {
        d.location = None;
    }
    Error::from(d)
}

/// The keys of a TOML robot file's top level, in either form.
const TOP_LEVEL: &[&str] = &[
    "name",
    "dh",
    "urdf",
    "tip",
    "base",
    "gravity",
    "physical_consistency",
    "smooth_coulomb",
    "snap_tolerance",
    "floating_base",
];

/// ", did you mean `x`?" for the closest candidate within a small edit distance.
pub(crate) fn did_you_mean(word: &str, candidates: &[&str]) -> String {
    closest(word, candidates).map_or(String::new(), |c| format!(", did you mean `{c}`?"))
}

/// The candidate a misspelt word most likely means: the nearest by optimal string alignment
/// (a transposition, `lenght`, counts as one edit), if near enough.
pub(crate) fn closest<'c>(word: &str, candidates: &[&'c str]) -> Option<&'c str> {
    candidates
        .iter()
        .map(|c| (strsim::osa_distance(word, c), *c))
        .filter(|(d, c)| *d <= 2.max(c.len() / 3))
        .min()
        .map(|(_, c)| c)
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
    fn a_joint_name_used_twice_names_both_places() {
        let one = PENDULUM.replace("[[joints]]", "[[joints]]\nname = \"elbow\"");
        let two = format!("{one}\n{}", &one[one.find("[[joints]]").unwrap()..]);
        let e = err(&two);
        let (first, second) = (two.find("\"elbow\"").unwrap(), two.rfind("\"elbow\"").unwrap());
        let (l1, c1) = crate::error::line_col(&two, first);
        let (l2, c2) = crate::error::line_col(&two, second);
        let says = format!(
            "r.toml:{l2}:{c2}: error: joint name `elbow` is used twice (joints 1 and 2; the first at {l1}:{c1})"
        );
        assert!(e.contains(&says), "{e}");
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
        // A negative moment is no body's: in the user's own file it stays an error relaxed
        // (the PUMA's massless first link written with xx = -0.5).
        let negative = PENDULUM.replace("xx = 0, yy = 0, zz = 0", "xx = -0.5, yy = 0.1, zz = 0.1");
        let relaxed = negative.replace("dh = \"standard\"", "dh = \"standard\"\nphysical_consistency = \"warn\"");
        let e = err(&relaxed);
        assert!(e.contains("is not positive semi-definite") && e.contains("which no body has"), "{e}");
        assert!(!e.contains("set physical_consistency"), "relaxing does not accept it: {e}");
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

    /// `smooth_coulomb = s` chooses Coulomb friction's smooth form; a scale that is not a
    /// positive number (or a parameter that is not) is an error at its value.
    #[test]
    fn smooth_coulomb_is_read_and_checked() {
        let with = |v: &str| {
            PENDULUM.replace("gravity = [0, -9.81, 0]", &format!("gravity = [0, -9.81, 0]\nsmooth_coulomb = {v}"))
        };
        assert_eq!(parse_toml(&with("0.05"), "r.toml").unwrap().smooth_coulomb, Some(0.05));
        assert_eq!(parse_toml(&with("1"), "r.toml").unwrap().smooth_coulomb, Some(1.0), "an integer is a number");
        assert_eq!(parse_toml(PENDULUM, "r.toml").unwrap().smooth_coulomb, None, "the sign form by default");
        let e = err(&with("-0.1"));
        assert!(
            e.contains("r.toml:5:18: error: `smooth_coulomb` is the velocity scale") && e.contains("found -0.1"),
            "{e}"
        );
        assert!(err(&with("0")).contains("a positive finite number, found 0"));
        let by_parameter = format!("{}\n[parameters]\ns = -2\n", with("\"s\""));
        let e = err(&by_parameter);
        assert!(e.contains("found -2"), "{e}");
    }

    /// A misspelt required key (`alhpa`) no longer hides the file's later faults: one run
    /// reports the typo (with its hint, and no second error for the missing `alpha`), a
    /// negative mass in the next joint and a misspelt shape type after it.
    #[test]
    fn a_misspelt_required_key_hides_no_later_fault() {
        let two = format!(
            "{}\n[[joints]]\ntype = \"revolute\"\na = 0.5\nalpha = 0\nd = 0\nmass = -1.0\ncom = [0, 0, 0]\nshape = {{ type = \"cilinder\", axis = \"z\", radius = 0.1, length = 0.2 }}\n",
            PENDULUM.replace("alpha = 0", "alhpa = 0")
        );
        let e = parse_toml(&two, "p.toml").unwrap_err();
        let text = e.to_string();
        assert!(text.contains("unknown field `alhpa`") && text.contains("did you mean `alpha`?"), "{text}");
        assert!(!text.contains("missing"), "the typo's follow-on is not reported: {text}");
        assert!(text.contains("joint 2: `mass` must not be negative"), "{text}");
        assert!(text.contains("cilinder"), "{text}");
        assert_eq!(e.diagnostics[0].location, Some(at(&two, "alhpa")));
        // A key that is simply missing is reported at its joint's table.
        let missing = PENDULUM.replace("alpha = 0\n", "");
        let e = parse_toml(&missing, "p.toml").unwrap_err();
        assert!(e.to_string().contains("joint 1: missing key `alpha` (a DH parameter)"), "{e}");
        assert_eq!(e.diagnostics[0].location, Some(at(&missing, "[[joints]]")));
    }

    /// A joint with a required key missing outright (no `type`, no `com`) is reported at its
    /// `[[joints]]` table, and the reading goes on: a negative mass two joints later is reported
    /// in the same run, and the neutral values put in (a revolute joint, zero lengths, no mass
    /// at the origin) raise no fault of their own.
    #[test]
    fn a_missing_key_hides_no_later_fault() {
        let joint = |kind: &str, mass: &str| {
            format!(
                "\n[[joints]]\n{kind}a = 0.5\nalpha = 0\nd = 0\nmass = {mass}\ncom = [0, 0, 0]\ninertia = {{ xx = 0, yy = 0, zz = 0 }}\n"
            )
        };
        let src = format!(
            "name = \"three\"\ndh = \"standard\"\n{}{}{}",
            joint("", "1.0").replace("com = [0, 0, 0]\n", ""),
            joint("type = \"revolute\"\n", "1.0"),
            joint("type = \"prismatic\"\n", "-2.0")
        );
        let e = parse_toml(&src, "three.toml").unwrap_err();
        let messages: Vec<&str> = e.diagnostics.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(
            messages,
            [
                "joint 1: missing key `type` (\"revolute\" or \"prismatic\")",
                "joint 1: missing key `com` (the centre of mass [x, y, z])",
                "joint 3: `mass` must not be negative, found -2",
            ]
        );
        assert_eq!(e.diagnostics[0].location, Some(at(&src, "[[joints]]")));
    }

    #[test]
    fn a_negative_mass_from_a_parameter_points_at_its_definition() {
        let src = LECTURE_ARM.replace("m1 = 2.0", "m1 = -2.0");
        let e = parse_toml(&src, "arm.toml").unwrap_err().to_string();
        let (line, col) = at(&src, "m1 = -2.0");
        assert!(e.contains("`mass` must not be negative, found -2"), "{e}");
        assert!(e.contains(&format!("parameter `m1` = -2 is defined at arm.toml:{line}:{col}")), "{e}");
    }

    #[test]
    fn an_angle_beyond_a_full_turn_is_taken_for_degrees() {
        let src = PENDULUM.replace("alpha = 0", "alpha = 90");
        let r = parse_toml(&src, "p.toml").unwrap();
        assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
        assert_eq!(r.warnings[0].location, Some(at(&src, "90")));
        let text = r.warnings[0].to_string();
        assert!(
            text.contains("joint 1: `alpha` is 90 rad, more than a full turn")
                && text.contains("did you mean \"90deg\"?"),
            "{text}"
        );
        // Radians within a turn, and degrees written as such, are quiet.
        for quiet in ["alpha = 6.0", "alpha = -3.14", "alpha = \"90deg\"", "alpha = \"-pi/2\""] {
            assert!(
                parse_toml(&PENDULUM.replace("alpha = 0", quiet), "p.toml").unwrap().warnings.is_empty(),
                "{quiet}"
            );
        }
    }

    #[test]
    fn did_you_mean_counts_a_transposition_as_one_edit() {
        // Levenshtein makes both 2 edits away, and offered `height` first.
        assert_eq!(did_you_mean("lenght", &["height", "length"]), ", did you mean `length`?");
        assert_eq!(did_you_mean("prismatik", &["revolute", "prismatic"]), ", did you mean `prismatic`?");
        assert_eq!(did_you_mean("spherical", &["revolute", "prismatic"]), "");
    }

    const LECTURE_ARM: &str = r#"
name = "arm"
dh = "standard"
gravity = [0, "-g", 0]

[parameters]
m1 = 2.0
l1 = 1.0
g = 9.81

[[joints]]
type = "revolute"
a = "l1"
alpha = 0
d = 0
mass = "m1"
com = ["-l1/2", 0, 0]
shape = { type = "rod", axis = "x", length = "l1" }
"#;

    #[test]
    fn parameters_are_values_and_expressions() {
        let r = parse_toml(LECTURE_ARM, "arm.toml").unwrap();
        assert_eq!(r.parameters.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(), ["m1", "l1", "g"]);
        assert_eq!(r.gravity, [0.0, -9.81, 0.0]);
        let j = &r.joints[0];
        assert_eq!((j.inertial.mass, j.inertial.com), (2.0, [-0.5, 0.0, 0.0]));
        assert!((j.inertial.inertia[1][1] - 2.0 / 12.0).abs() < 1e-15, "the rod's m l^2 / 12");
        let s = j.symbolic.as_ref().unwrap();
        assert_eq!(s.mass, Expr::Param(0));
        assert_eq!(s.a, Expr::Param(1));
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    }

    /// Where `needle` is in `src`, as (line, column).
    fn at(src: &str, needle: &str) -> (usize, usize) {
        crate::error::line_col(src, src.find(needle).unwrap_or_else(|| panic!("{needle}")))
    }

    #[test]
    fn parameter_faults_are_located() {
        // An unknown name, pointed at inside its string, with a hint.
        let src = LECTURE_ARM.replace("mass = \"m1\"", "mass = \"2 * m11\"");
        let e = parse_toml(&src, "arm.toml").unwrap_err();
        assert_eq!(e.diagnostics.len(), 1, "{e}");
        let (line, col) = at(&src, "m11\"");
        assert_eq!(e.diagnostics[0].location, Some((line, col)), "{e}");
        assert!(
            e.diagnostics[0].message.contains("unknown parameter `m11`")
                && e.to_string().contains("did you mean `m1`?"),
            "{e}"
        );
        // A name that reads as an abbreviation of the equations.
        let src = LECTURE_ARM.replace("g = 9.81", "g = 9.81\nc2 = 1.0");
        let e = parse_toml(&src, "arm.toml").unwrap_err();
        assert_eq!(e.diagnostics[0].location, Some(at(&src, "c2 = 1.0")), "{e}");
        assert!(e.to_string().contains("would read as one of the equations' own names"), "{e}");
        // A malformed expression, at the fault.
        let src = LECTURE_ARM.replace("a = \"l1\"", "a = \"l1 *\"");
        let e = parse_toml(&src, "arm.toml").unwrap_err();
        let (line, col) = at(&src, "\"l1 *\"");
        assert_eq!(e.diagnostics[0].location, Some((line, col + 5)), "{e}");
        // Parameters are numbers.
        let src = LECTURE_ARM.replace("l1 = 1.0", "l1 = \"2*g\"");
        assert!(parse_toml(&src, "arm.toml").unwrap_err().to_string().contains("parameter `l1` is a number"));
        // One never used is a warning where it is defined.
        let src = LECTURE_ARM.replace("g = 9.81", "g = 9.81\nunused = 3");
        let r = parse_toml(&src, "arm.toml").unwrap();
        assert_eq!(r.warnings.len(), 1);
        assert_eq!(r.warnings[0].location, Some(at(&src, "unused = 3")));
        assert!(r.warnings[0].message.contains("parameter `unused` is never used"));
        // An expression whose value is not a number.
        let src = LECTURE_ARM.replace("a = \"l1\"", "a = \"l1 / (l1 - 1)\"");
        assert!(parse_toml(&src, "arm.toml").unwrap_err().to_string().contains("not a finite number"));
    }

    /// PENDULUM floating, with `base` as its `[base]` table's body.
    fn floating(base: &str) -> String {
        PENDULUM
            .replace("gravity = [0, -9.81, 0]", "gravity = [0, -9.81, 0]\nfloating_base = true")
            .replace("[[joints]]", &format!("[base]\n{base}\n\n[[joints]]"))
    }

    #[test]
    fn a_floating_base_and_its_body_are_read() {
        let r = parse_toml(PENDULUM, "p.toml").unwrap();
        assert!(!r.floating_base);
        assert_eq!(r.base_inertial, Inertial::ZERO);
        let src = floating("mass = 12.5\ncom = [0.1, 0, -0.2]\ninertia = { xx = 1, yy = 2, zz = 2.5, xy = -0.1 }");
        let r = parse_toml(&src, "p.toml").unwrap();
        assert!(r.floating_base);
        assert_eq!(r.base_inertial.mass, 12.5);
        assert_eq!(r.base_inertial.com, [0.1, 0.0, -0.2]);
        assert_eq!(r.base_inertial.inertia, [[1.0, -0.1, 0.0], [-0.1, 2.0, 0.0], [0.0, 0.0, 2.5]]);
        // A shape, and parameters, as for a link; `floating_base = false` is the default.
        let src = floating("mass = \"mb\"\ncom = [0, 0, 0]\nshape = { type = \"box\", axis = \"x\", length = 0.6, width = 0.3, height = 0.2 }")
            .replace("floating_base = true", "floating_base = false\n[parameters]\nmb = 6.0");
        let r = parse_toml(&src, "p.toml").unwrap();
        assert!(!r.floating_base);
        assert_eq!(r.base_inertial.mass, 6.0);
        assert!((r.base_inertial.inertia[0][0] - 6.0 * (0.09 + 0.04) / 12.0).abs() < 1e-15);
        assert!((r.base_inertial.inertia[1][1] - 6.0 * (0.04 + 0.36) / 12.0).abs() < 1e-15);
    }

    #[test]
    fn base_faults_are_located() {
        let body = "mass = 12.5\ncom = [0.1, 0, -0.2]\ninertia = { xx = 1, yy = 2, zz = 2.5 }";
        // A negative mass, at its value.
        let src = floating(&body.replace("12.5", "-12.5"));
        let e = parse_toml(&src, "p.toml").unwrap_err();
        assert_eq!(e.diagnostics[0].location, Some(at(&src, "-12.5")), "{e}");
        assert!(e.diagnostics[0].message.starts_with("`[base]`: `mass`"), "{e}");
        // An inertia that breaks the triangle inequality.
        let src = floating(&body.replace("xx = 1,", "xx = 5,"));
        let e = parse_toml(&src, "p.toml").unwrap_err().to_string();
        assert!(e.contains("`[base]`: the inertia tensor is not physically consistent"), "{e}");
        // Both an inertia and a shape.
        let src = floating(&format!("{body}\nshape = {{ type = \"rod\", axis = \"x\", length = 1 }}"));
        let e = parse_toml(&src, "p.toml").unwrap_err();
        assert_eq!(e.diagnostics[0].location, Some(at(&src, "{ type = \"rod\"")), "{e}");
        assert!(e.to_string().contains("`[base]`: give either `inertia` or `shape`, not both"), "{e}");
        // A misspelt key, with a hint.
        let src = floating(&body.replace("com =", "cmo ="));
        let e = parse_toml(&src, "p.toml").unwrap_err().to_string();
        assert!(e.contains(&format!("p.toml:{}:1: error: unknown field `cmo`", at(&src, "cmo").0)), "{e}");
        assert!(e.contains("did you mean `com`?"), "{e}");
        // Not a table.
        let src = PENDULUM.replace("gravity = [0, -9.81, 0]", "gravity = [0, -9.81, 0]\nbase = \"torso\"");
        let e = parse_toml(&src, "p.toml").unwrap_err();
        assert_eq!(e.diagnostics[0].location, Some(at(&src, "\"torso\"")), "{e}");
        assert!(e.to_string().contains("expected a table of the base body's `mass`, `com`"), "{e}");
        // `floating_base` is a boolean.
        let src = PENDULUM.replace("gravity = [0, -9.81, 0]", "gravity = [0, -9.81, 0]\nfloating_base = \"yes\"");
        let e = parse_toml(&src, "p.toml").unwrap_err();
        assert_eq!(e.diagnostics[0].location, Some(at(&src, "\"yes\"")), "{e}");
    }

    #[test]
    fn a_top_level_key_under_a_table_says_so() {
        let src = floating("mass = 2\ncom = [0, 0, 0]\ninertia = { xx = 1, yy = 1, zz = 1 }\nfloating_base = true")
            .replacen("floating_base = true\n", "", 1);
        let e = err(&src);
        let line = src.lines().position(|l| l == "floating_base = true").unwrap() + 1;
        assert!(e.starts_with(&format!("r.toml:{line}:1: error: unknown field `floating_base`")), "{e}");
        assert!(
            e.contains("`floating_base` is a key of the file's top level: write it above the first [table]"),
            "{e}"
        );
        // A joint's own misspelt key keeps its hint.
        assert!(err(&PENDULUM.replace("alpha = 0", "alhpa = 0")).contains("did you mean `alpha`?"));
    }

    #[test]
    fn a_floating_body_needs_no_joints() {
        let body = "mass = 2\ncom = [0, 0, 0]\ninertia = { xx = 1, yy = 1, zz = 1 }";
        let alone = floating(body);
        let alone = &alone[..alone.find("[[joints]]").unwrap()];
        let r = parse_toml(alone, "p.toml").unwrap();
        assert_eq!((r.dof(), r.floating_base, r.base_inertial.mass), (0, true, 2.0));
        // Bolted down, it is no robot.
        let e = err(&alone.replace("floating_base = true", ""));
        assert!(e.starts_with("r.toml:1:1: error: the robot needs at least one `[[joints]]` entry"), "{e}");
        assert!(e.contains("floating_base = true"), "{e}");
    }
}
