//! The MJCF reader on small files: what it builds, and every fault at its place. The numbers
//! themselves are held against MuJoCo in the test crate (`tests/tests/mjcf.rs`).

use std::path::Path;

use super::parse_mjcf;
use crate::robot::{Robot, UrdfOptions};

fn mjcf(body: &str) -> String {
    format!("<mujoco model=\"t\">\n{body}\n</mujoco>\n")
}

fn read(body: &str) -> Result<Robot, String> {
    parse_mjcf(&mjcf(body), "t.xml", Path::new("."), &UrdfOptions::default()).map_err(|e| e.to_string())
}

fn fails(body: &str) -> String {
    match read(body) {
        Ok(_) => panic!("expected an error from:\n{body}"),
        Err(e) => e,
    }
}

const ARM: &str = r#"<worldbody>
  <body name="upper" pos="0 0 1">
    <joint name="shoulder" axis="0 1 0"/>
    <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.05"/>
    <body name="fore" pos="0 0 -0.5">
      <joint name="elbow" axis="0 1 0" damping="0.2" armature="0.01" stiffness="3" springref="30"/>
      <geom type="sphere" size="0.1" pos="0 0 -0.4"/>
      <site name="hand" pos="0 0 -0.5"/>
    </body>
  </body>
</worldbody>"#;

/// Joints in document order, the leaf's site as the default frame, armature as rotor inertia,
/// damping as viscous friction, a spring with its reference in degrees.
#[test]
fn an_arm_reads_as_mujoco_compiles_it() {
    let r = read(ARM).unwrap();
    let names: Vec<&str> = r.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["shoulder", "elbow"]);
    assert_eq!(r.frames.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(), ["hand"]);
    let elbow = &r.joints[1];
    assert_eq!(elbow.actuator.rotor_inertia, 0.01);
    assert_eq!(elbow.friction.viscous, 0.2);
    let spring = elbow.spring.unwrap();
    assert_eq!(spring.stiffness, 3.0);
    assert!((spring.reference - 30f64.to_radians()).abs() < 1e-15);
    // A capsule of density 1000: a cylinder of length 0.5 and a sphere, radius 0.05.
    let volume = std::f64::consts::PI * 0.05f64.powi(2) * (0.5 + 4.0 / 3.0 * 0.05);
    assert!((r.joints[0].inertial.mass - 1000.0 * volume).abs() < 1e-12);
    assert!(!r.floating_base);
}

/// `<compiler angle="radian">` reads the same arm written in radians.
#[test]
fn radians_and_degrees_give_the_same_robot() {
    let degrees =
        read(r#"<worldbody><body euler="0 30 0"><joint axis="1 0 0" ref="45"/><geom size="0.1"/></body></worldbody>"#);
    let radians = read(&format!(
        r#"<compiler angle="radian"/><worldbody><body euler="0 {} 0"><joint axis="1 0 0" ref="{}"/><geom size="0.1"/></body></worldbody>"#,
        30f64.to_radians(),
        45f64.to_radians()
    ));
    let (d, r) = (degrees.unwrap(), radians.unwrap());
    for (a, b) in d.joints[0].before.iter().flatten().zip(r.joints[0].before.iter().flatten()) {
        assert!((a - b).abs() < 1e-15);
    }
    assert!(d.notes.iter().any(|n| n.contains("no name")), "{:?}", d.notes);
}

/// A free joint floats the base without the option; the bodies welded to the world beside it,
/// and a free body with no joint below it (a ball), stay out of the model.
#[test]
fn a_free_joint_floats_the_base() {
    let r = read(
        r#"<worldbody>
  <body name="table"><geom type="box" size="1 1 0.1"/></body>
  <body name="ball" pos="2 0 1"><freejoint/><geom size="0.1"/></body>
  <body name="torso" pos="0 0 1"><freejoint/><geom size="0.2"/>
    <body name="leg"><joint axis="0 1 0"/><geom size="0.1" pos="0 0 -0.3"/></body>
  </body>
</worldbody>"#,
    )
    .unwrap();
    assert!(r.floating_base);
    assert_eq!(r.joints.len(), 1);
    assert!(r.notes.iter().any(|n| n.contains("free body `ball`: an object apart")), "{:?}", r.notes);
    assert_eq!(r.frames.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(), ["leg"]);
    assert!((r.base_inertial.mass - 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.008).abs() < 1e-9);
}

/// `<flag passive="disable">` leaves out damping and springs, as MuJoCo does, and says so.
#[test]
fn disabled_passive_forces_leave_out_damping_and_springs() {
    let r = read(&format!("<option><flag passive=\"disable\"/></option>\n{ARM}")).unwrap();
    let elbow = &r.joints[1];
    assert_eq!((elbow.friction.viscous, elbow.spring), (0.0, None));
    assert_eq!(elbow.actuator.rotor_inertia, 0.01, "armature is inertia, not a passive force");
    assert!(r.notes.iter().any(|n| n.contains("passive")), "{:?}", r.notes);
}

/// Nested defaults, `childclass` and `class`: the nearest definition wins.
#[test]
fn default_classes_nest() {
    let r = read(
        r#"<default><joint damping="1"/>
  <default class="a"><joint damping="2"/><default class="b"><joint armature="0.5"/></default></default>
</default>
<worldbody><body childclass="a"><joint/><geom size="0.1"/>
  <body><joint class="b"/><geom size="0.1"/><body><joint class="main"/><geom size="0.1"/></body></body>
</body></worldbody>"#,
    )
    .unwrap();
    let damping: Vec<f64> = r.joints.iter().map(|j| j.friction.viscous).collect();
    assert_eq!(damping, [2.0, 2.0, 1.0]);
    assert_eq!(r.joints[1].actuator.rotor_inertia, 0.5);
}

/// A linear `<equality><joint>` couples two joints as a mimic joint does.
#[test]
fn a_joint_equality_is_a_mimic_coupling() {
    let r = read(
        r#"<worldbody><body><joint name="a" type="slide"/><geom size="0.1"/>
  <body><joint name="b" type="slide"/><geom size="0.1"/></body></body></worldbody>
<equality><joint joint1="b" joint2="a" polycoef="0.1 2.5 0 0 0"/></equality>"#,
    )
    .unwrap();
    let m = r.joints[1].mimic.unwrap();
    assert_eq!((m.primary, m.multiplier, m.offset), (0, 2.5, 0.1));
    assert_eq!(r.dof(), 1);
}

/// Each fault the reader finds, at its line and column, saying what is wrong.
#[test]
fn faults_are_located_and_say_what_is_wrong() {
    let cases: &[(&str, &str)] = &[
        (
            "<worldbody><bdy/></worldbody>",
            "t.xml:2:12: error: unknown element <bdy> in <worldbody>, did you mean `body`?",
        ),
        (
            "<worldbody><body><joint type=\"ball\"/><geom size=\"1\"/></body></worldbody>",
            "2:18: error: joint `body1_joint0`: ball joints",
        ),
        (
            "<worldbody><body><joint/><geom type=\"mesh\" mesh=\"m\"/></body></worldbody>",
            "2:26: error: body `body1`: its inertia would come from a mesh geom",
        ),
        (
            "<worldbody><body pos=\"0 0\"><joint/></body></worldbody>",
            "2:23: error: <body> `pos` must be 3 numbers, found `0 0`",
        ),
        (
            "<worldbody><body quat=\"1 0 0 0\" euler=\"0 0 1\"><joint/></body></worldbody>",
            "2:12: error: <body> gives its orientation twice",
        ),
        (
            "<worldbody><body><joint class=\"nope\"/></body></worldbody>",
            "2:32: error: <joint> names class `nope`, which no <default> defines",
        ),
        (
            "<worldbody><body><body><freejoint/></body></body></worldbody>",
            "2:24: error: body `body2`: a free joint must be the only joint of a body of <worldbody>",
        ),
        (
            "<equality><connect body1=\"a\" anchor=\"0 0 0\"/></equality>",
            "2:11: error: <equality><connect> closes a loop between bodies",
        ),
        (
            "<tendon><fixed stiffness=\"3\"><joint joint=\"j\" coef=\"1\"/></fixed></tendon>",
            "2:27: error: <fixed> tendon with `stiffness`",
        ),
        ("<compiler eulerseq=\"xyw\"/>", "2:21: error: <compiler> `eulerseq` is `xyw`"),
        ("<worldbody><body><joint type=\"hing\"/></body></worldbody>", ", did you mean `hinge`?"),
        (
            "<worldbody><body><inertial pos=\"0 0 0\" mass=\"1\" euler=\"0 0 1\" fullinertia=\"1 1 1 0 0 0\"/><joint/></body></worldbody>",
            "gives `fullinertia` and `euler`",
        ),
        ("<include file=\"missing.xml\"/>", "2:16: error: cannot read included file"),
        (
            "<worldbody><body><joint dampnig=\"2\"/></body></worldbody>",
            "2:25: error: unknown attribute `dampnig` of <joint>, did you mean `damping`?",
        ),
        (
            "<default><geom desnity=\"5\"/></default>",
            "2:16: error: unknown attribute `desnity` of <geom>, did you mean `density`?",
        ),
        ("<worldbody><body><joint/></body>", "XML syntax"),
    ];
    for (body, want) in cases {
        let e = fails(body);
        assert!(e.contains(want), "{body}\nwant: {want}\ngot:  {e}");
    }
}

/// A fault in an included file is located in that file.
#[test]
fn faults_in_included_files_are_located_there() {
    let dir = std::env::temp_dir().join(format!("dyngen-mjcf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("part.xml"),
        "<mujoco>\n  <worldbody>\n    <body><jiont/></body>\n  </worldbody>\n</mujoco>\n",
    )
    .unwrap();
    let src = mjcf("<include file=\"part.xml\"/>");
    let e = parse_mjcf(&src, "robots/t.xml", &dir, &UrdfOptions::default()).unwrap_err().to_string();
    assert!(e.contains("robots/part.xml:3:11: error: unknown element <jiont> in <body>, did you mean `joint`?"), "{e}");
    let ok = mjcf("<include file=\"arm.xml\"/>");
    std::fs::write(dir.join("arm.xml"), mjcf(ARM)).unwrap();
    let r = parse_mjcf(&ok, "robots/t.xml", &dir, &UrdfOptions::default()).unwrap();
    assert_eq!(r.joints.len(), 2);
    assert_eq!(r.files, [dir.join("arm.xml")], "the included file is tracked for rebuilds");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A name that is a body's and a site's asks which one `frames` means.
#[test]
fn a_name_of_a_body_and_a_site_is_ambiguous_in_frames() {
    let src = mjcf(
        r#"<worldbody><body name="hand"><joint/><geom size="0.1"/><site name="hand" pos="0 0 0.1"/></body></worldbody>"#,
    );
    let with = |frames: &[&str]| UrdfOptions {
        frames: Some(frames.iter().map(|f| f.to_string()).collect()),
        ..Default::default()
    };
    let e = parse_mjcf(&src, "t.xml", Path::new("."), &with(&["hand"])).unwrap_err().to_string();
    assert!(e.contains("`hand` is both a body and a site: write `body:hand` or `site:hand`"), "{e}");
    let r = parse_mjcf(&src, "t.xml", Path::new("."), &with(&["body:hand", "site:hand"])).unwrap();
    assert_eq!(r.frames.len(), 2);
    assert!((r.frames[1].offset[2][3] - 0.1).abs() < 1e-15, "the site sits 0.1 above the body");
}
