//! Bad input gets a clear error and nothing panics: degenerate models, implausible data,
//! non-finite runtime inputs.

use crate::robots::puma560;
use dyngen_tests::robot;

const ARM: &str = r#"
name = "arm"
dh = "standard"

[[joints]]
name = "shoulder"
type = "revolute"
a = 1.0
alpha = 0
d = 0
mass = 2.0
com = [-0.5, 0, 0]
shape = { type = "rod", axis = "x", length = 1.0 }

[[joints]]
name = "wrist"
type = "revolute"
a = 0
alpha = 0
d = 0
mass = 0
com = [0, 0, 0]
"#;

#[test]
fn a_joint_that_moves_nothing_is_named() {
    let r = dyngen::parse(ARM, "arm.toml").unwrap();
    let e = dyngen::generate(&r, &dyngen::Options::default()).err().expect("D is singular");
    let text = e.to_string();
    let line = ARM.lines().position(|l| l.contains("type = ")).unwrap();
    // The second `type = ` line is the wrist's.
    let wrist = ARM.lines().enumerate().filter(|(_, l)| l.starts_with("type = ")).nth(1).unwrap().0 + 1;
    assert!(line < wrist);
    assert!(text.starts_with(&format!("arm.toml:{wrist}:8: error: joint `wrist` moves no mass")), "{text}");
    // A rotor inertia is enough to make it regular again.
    let fixed = ARM.replace(
        "mass = 0\ncom = [0, 0, 0]",
        "mass = 0\ncom = [0, 0, 0]\nactuator = { rotor_inertia = 1e-4, gear_ratio = 10 }",
    );
    let r = dyngen::parse(&fixed, "arm.toml").unwrap();
    assert!(dyngen::generate(&r, &dyngen::Options::default()).is_ok());
    // The error says how to model it anyway; relaxed, it is a warning at the same place (as
    // for example-robot-data's iCub and Romeo, whose hand joints move massless links), and every
    // joint that moves nothing is named, not only the first.
    assert!(text.contains("physical_consistency = \"warn\""), "{text}");
    let relaxed = ARM.replace("dh = \"standard\"", "dh = \"standard\"\nphysical_consistency = \"warn\"");
    let two = format!(
        "{relaxed}\n[[joints]]\nname = \"tool\"\ntype = \"revolute\"\na = 0\nalpha = 0\nd = 0\nmass = 0\ncom = [0, 0, 0]\n"
    );
    let r = dyngen::parse(&two, "arm.toml").unwrap();
    let mut model = dyngen::Model::new(&r);
    let warnings = model.check_regular().expect("relaxed: warnings, not an error");
    let named: Vec<String> = warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(warnings.len(), 2, "{named:?}");
    let wrist = two.lines().enumerate().filter(|(_, l)| l.starts_with("type = ")).nth(1).unwrap().0 + 1;
    assert!(named[0].starts_with(&format!("arm.toml:{wrist}:8: warning: joint `wrist` moves no mass")), "{named:?}");
    assert!(named[1].contains("joint `tool` moves no mass") && named[1].contains("forward_dynamics"), "{named:?}");
    assert!(dyngen::generate(&r, &dyngen::Options::default()).is_ok());
}

#[test]
fn an_implausible_centre_of_mass_is_an_error_unless_relaxed() {
    let far = ARM.replace("com = [-0.5, 0, 0]", "com = [-50, 0, 0]");
    let e = dyngen::parse(&far, "arm.toml").unwrap_err().to_string();
    assert!(e.contains("outside any plausible link") && e.contains("check the units"), "{e}");
    let relaxed = far.replace("dh = \"standard\"", "dh = \"standard\"\nphysical_consistency = \"warn\"");
    let r = dyngen::parse(&relaxed, "arm.toml").unwrap();
    assert!(r.warnings.iter().any(|w| w.message.contains("outside any plausible link")));
    // The Stanford arm's textbook link 3 has its COM 6.4 m out: its file relaxes the check.
    assert!(robot("stanford.toml").warnings.iter().any(|w| w.message.contains("6.447 m")));
}

#[test]
fn non_finite_inputs_propagate_and_never_panic() {
    let nan = [f64::NAN; 6];
    let inf = [f64::INFINITY; 6];
    let ok = [0.1; 6];
    assert!(puma560::mass_matrix(&nan).iter().flatten().any(|v| v.is_nan()));
    assert!(puma560::inverse_dynamics(&ok, &nan, &ok).iter().all(|v| v.is_nan()));
    assert!(puma560::forward_dynamics(&ok, &ok, &nan).iter().all(|v| v.is_nan()));
    let _ = puma560::forward_dynamics(&inf, &inf, &inf);
    let _ = puma560::forward_dynamics(&[1e300; 6], &[-1e300; 6], &[1e300; 6]);
    let _ = puma560::friction(&nan);
    let _ = puma560::rk4_step(&nan, &inf, &ok, f64::NAN);
    // Outside the joint limits nothing changes: the functions are pure and defined everywhere.
    let far = [10.0, -20.0, 30.0, 4.0, -5.0, 60.0];
    assert!(puma560::forward_dynamics(&far, &ok, &ok).iter().all(|v| v.is_finite()));
}
