//! Property tests of both parsers on generated and mutated robot files: whatever the input,
//! parsing returns a robot or located errors and never panics, and a parsed small robot goes
//! through the whole generator without a panic. 30,000 TOML and 20,000 URDF inputs per run
//! (halved from 60,000 and 40,000 to keep CI under 30 minutes: the run took 260 s), each property
//! as two tests of half the cases.
//! Crashing inputs found are kept in `regressions()` below.

use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;

const TOKENS: &[&str] = &[
    "[[joints]]",
    "\n",
    "=",
    "\"",
    "[",
    "]",
    "{",
    "}",
    ",",
    "-",
    ".",
    "0",
    "1",
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "-inf",
    "\"90deg\"",
    "\"pi/0\"",
    "\"-pi/2\"",
    "\"1e999deg\"",
    "type = \"revolute\"",
    "type = \"prismatic\"",
    "type = \"spherical\"",
    "mass = -1",
    "mass = 1e308",
    "com = [1e308, 1e308, 1e308]",
    "com = []",
    "a = 1e308",
    "inertia = { xx = 1, yy = 1, zz = 1, xy = 5 }",
    "inertia = { xx = -1, yy = 0, zz = 0 }",
    "shape = { type = \"rod\", axis = \"q\", length = 1 }",
    "shape = { type = \"box\", axis = \"x\", length = 0 }",
    "actuator = { gear_ratio = 0 }",
    "actuator = { coulomb = [1, 1] }",
    "actuator = { resistance = 1 }",
    "limits = [1, -1]",
    "gravity = [0, 0]",
    "dh = \"modified\"",
    "urdf = \"nowhere.urdf\"",
    "name = \"\"",
    "physical_consistency = \"warn\"",
    "<joint name=\"x\" type=\"revolute\">",
    "<joint name=\"y\" type=\"floating\">",
    "</joint>",
    "<link name=\"l\"/>",
    "<link name=\"base\">",
    "</link>",
    "<parent link=\"base\"/>",
    "<child link=\"base\"/>",
    "<child link=\"l\"/>",
    "<axis xyz=\"0 0 0\"/>",
    "<axis xyz=\"nan 1 0\"/>",
    "<origin xyz=\"1e308 0 0\" rpy=\"nan 0 0\"/>",
    "<mass value=\"-3\"/>",
    "<inertia ixx=\"1\" ixy=\"9\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>",
    "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>",
    "<dynamics damping=\"-1\"/>",
    "<!--",
    "-->",
    "<",
    ">",
    "/>",
];

/// One edit of a text, at a position given as a fraction of its length.
#[derive(Clone, Debug)]
enum Edit {
    Delete(f64, usize),
    Insert(f64, usize),
    Duplicate(f64, usize),
    Byte(f64, char),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (0.0..1.0f64, 1..40usize).prop_map(|(p, n)| Edit::Delete(p, n)),
        (0.0..1.0f64, 0..TOKENS.len()).prop_map(|(p, t)| Edit::Insert(p, t)),
        (0.0..1.0f64, 1..200usize).prop_map(|(p, n)| Edit::Duplicate(p, n)),
        (0.0..1.0f64, any::<char>()).prop_map(|(p, c)| Edit::Byte(p, c)),
    ]
}

fn apply(base: &str, edits: &[Edit]) -> String {
    let mut s: Vec<char> = base.chars().collect();
    for e in edits {
        let at = |p: f64, len: usize| ((p * len as f64) as usize).min(len);
        match *e {
            Edit::Delete(p, n) => {
                let i = at(p, s.len());
                let j = (i + n).min(s.len());
                s.drain(i..j);
            }
            Edit::Insert(p, t) => {
                let i = at(p, s.len());
                s.splice(i..i, TOKENS[t].chars());
            }
            Edit::Duplicate(p, n) => {
                let i = at(p, s.len());
                let j = (i + n).min(s.len());
                let copy: Vec<char> = s[i..j].to_vec();
                s.splice(j..j, copy);
            }
            Edit::Byte(p, c) => {
                let i = at(p, s.len());
                if i < s.len() {
                    s[i] = c;
                } else {
                    s.push(c);
                }
            }
        }
    }
    s.into_iter().collect()
}

fn file(name: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(name)).unwrap()
}

/// A two-joint URDF, small enough to parse thousands of times.
const SMALL_URDF: &str = r#"<?xml version="1.0"?>
<robot name="small">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.1 0 0" rpy="0 0.2 0"/><mass value="1"/><inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="b"><inertial><origin xyz="0 0.1 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="1 1 0"/><limit lower="0" upper="1" effort="1" velocity="1"/><dynamics damping="0.1" friction="0.2"/></joint>
</robot>
"#;

/// Whether this run has not yet generated a robot equal to `robot` (most valid mutants differ
/// from their base only in text the model does not keep: a comment, a name, a blank line).
fn first_time(robot: &dyngen::Robot) -> bool {
    GENERATED.lock().unwrap().insert(format!("{robot:?}"))
}

/// The robots generated so far, as their debug text.
static GENERATED: std::sync::Mutex<std::collections::BTreeSet<String>> =
    std::sync::Mutex::new(std::collections::BTreeSet::new());

/// Parses, and for a small valid robot also generates: none of it may panic.
fn exercise(src: &str, name: &str) {
    static SEEN: AtomicUsize = AtomicUsize::new(0);
    static VALID: AtomicUsize = AtomicUsize::new(0);
    let seen = SEEN.fetch_add(1, Ordering::Relaxed) + 1;
    if seen.is_multiple_of(20_000) {
        let generated = GENERATED.lock().unwrap().len();
        eprintln!(
            "fuzz: {seen} inputs, {} parsed as valid robots, {generated} generated",
            VALID.load(Ordering::Relaxed)
        );
    }
    match dyngen::parse(src, name) {
        Ok(robot) => {
            VALID.fetch_add(1, Ordering::Relaxed);
            assert!(robot.dof() >= 1);
            if robot.dof() <= 2 && first_time(&robot) {
                let _ = dyngen::generate(&robot, &dyngen::Options::default());
            }
        }
        Err(e) => {
            assert!(!e.diagnostics.is_empty());
            for d in &e.diagnostics {
                assert!(!d.message.is_empty());
                assert!(d.to_string().starts_with(name), "{d}");
            }
        }
    }
}

// Each property runs as two tests of half the cases, with seeds of their own, so that the test
// threads share the work out: the same number of inputs, drawn the same way.

/// A mutant of one of three TOML robots.
fn toml_case(base: usize, edits: &[Edit]) {
    static BASES: std::sync::OnceLock<[String; 3]> = std::sync::OnceLock::new();
    let bases = BASES.get_or_init(|| [file("pendulum.toml"), file("planar2.toml"), file("puma560.toml")]);
    exercise(&apply(&bases[base], edits), "fuzz.toml");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 15_000, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn mutated_toml_never_panics(base in 0..3usize, edits in prop::collection::vec(edit(), 1..6)) {
        toml_case(base, &edits);
    }

    #[test]
    fn mutated_toml_never_panics_second_half(base in 0..3usize, edits in prop::collection::vec(edit(), 1..6)) {
        toml_case(base, &edits);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn mutated_urdf_never_panics(edits in prop::collection::vec(edit(), 1..6)) {
        exercise(&apply(SMALL_URDF, &edits), "fuzz.urdf");
    }

    #[test]
    fn mutated_urdf_never_panics_second_half(edits in prop::collection::vec(edit(), 1..6)) {
        exercise(&apply(SMALL_URDF, &edits), "fuzz.urdf");
    }
}

/// Inputs that crashed dyngen once, kept as regression tests.
#[test]
fn regressions() {
    // A massless joint at the tip made the symbolic LDL^T fold 1/0 into an infinite constant,
    // which panicked (found by tests/tests/reliability.rs while writing this suite).
    let tip_moves_nothing = file("planar2.toml")
        .replace("mass = 1.5", "mass = 0")
        .replace("shape = { type = \"rod\", axis = \"x\", length = 0.8 }", "");
    exercise(&tip_moves_nothing, "fuzz.toml");
}
