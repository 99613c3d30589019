//! The `dyngen` command end to end: exit codes, `emit` against the macro's expansion,
//! `equations` parsed back and evaluated, LaTeX well-formedness, and dependency sets
//! against the rule and a numerical probe.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn dyngen() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_dyngen"));
    c.current_dir(root());
    c
}

fn stdout(args: &[&str]) -> String {
    let out = dyngen().args(args).output().unwrap();
    assert!(out.status.success(), "dyngen {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// Every robot file, with the CLI arguments and the macro arguments that cut its chain.
const ROBOTS: [(&str, &[&str], &str); 8] = [
    ("robots/pendulum.toml", &[], ""),
    ("robots/planar2.toml", &[], ""),
    ("robots/puma560.toml", &[], ""),
    ("robots/stanford.toml", &[], ""),
    ("robots/ur5.urdf", &[], ""),
    ("robots/panda.urdf", &["--tip", "panda_hand"], ", tip = \"panda_hand\""),
    ("robots/testarm.urdf", &["--tip", "link5"], ", tip = \"link5\""),
    ("tests/robots/offsets.toml", &[], ""),
];

fn run(cmd: &str, file: &str, chain: &[&str], extra: &[&str]) -> String {
    let mut args = vec![cmd, file];
    args.extend(chain);
    args.extend(extra);
    stdout(&args)
}

fn load(file: &str, macro_args: &str) -> dyngen::Robot {
    let args: dyngen::macro_support::Args = syn::parse_str(&format!("{file:?}{macro_args}")).unwrap();
    dyngen::load_with(&root().join(file), file, &args.urdf).unwrap()
}

#[test]
fn check_exit_codes() {
    let out = stdout(&["check", "robots/puma560.toml"]);
    assert!(out.contains("robots/puma560.toml: valid"));
    assert!(out.contains("6 joints"));
    assert!(out.contains("shoulder") && out.contains("17.4"));
    assert!(out.contains("warnings: 2"), "the relaxed consistency checks are reported");

    let dir = std::env::temp_dir().join(format!("dyngen-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    let good = std::fs::read_to_string(root().join("robots/pendulum.toml")).unwrap();
    let text = good.replace("alpha = 0", "alhpa = 0");
    let line = text.lines().position(|l| l.starts_with("alhpa")).unwrap() + 1;
    std::fs::write(&bad, text).unwrap();
    let out = dyngen().arg("check").arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(1), "an invalid robot file exits 1");
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains(&format!("bad.toml:{line}:1: error: unknown field `alhpa`")), "{err}");
    assert!(err.contains("did you mean `alpha`?"), "{err}");

    let out = dyngen().args(["check", "robots/missing.toml"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "an unreadable file exits 2");
    assert!(String::from_utf8(out.stderr).unwrap().contains("robots/missing.toml"));
    assert_eq!(dyngen().args(["check"]).output().unwrap().status.code(), Some(2), "usage errors exit 2");
    assert_eq!(dyngen().args(["check", "robots/puma560.toml", "--tip", "x"]).output().unwrap().status.code(), Some(2));
    let out = dyngen().args(["equations", "robots/planar2.toml", "--term", "d13"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "a term out of range is a usage error");
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("unknown term `d13`") && err.contains("indices from 1 to 2"), "{err}");
    std::fs::remove_dir_all(dir).ok();
}

/// `check` shows a URDF joint's <dynamics> friction; `--no-friction` leaves it out of the model.
/// Someone else's URDF is taken as it is: ANYmal C's cameras break the triangle inequality
/// and the Allegro hand's fingers too, and both load with no flag, each fault a located
/// warning; `--strict-physical-consistency` makes them errors, at the same places. (Of
/// example-robot-data 6.0.0's 69 URDFs, 65 load this way, and the two joint-less bodies with
/// `--floating-base`; `docs/guide/errors.md` lists the two refused.)
#[test]
fn real_urdf_files_load_as_they_are() {
    for (file, extra, link) in [
        ("tests/robots/anymal.urdf", &["--floating-base"][..], "depth_camera_front_camera"),
        ("tests/robots/allegro_right_hand.urdf", &[][..], "link_3.0"),
    ] {
        let text = stdout(&[&["check", file][..], extra].concat());
        let warning = format!("warning: link `{link}`: the inertia tensor is not physically consistent");
        assert!(text.contains(&warning), "{file}: {text}");
        let out =
            dyngen().args([&["check", file, "--strict-physical-consistency"][..], extra].concat()).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{file}: strict, its faults are errors");
        let err = String::from_utf8_lossy(&out.stderr);
        let error = format!("error: link `{link}`: the inertia tensor is not physically consistent");
        assert!(err.contains(&error), "{file}: {err}");
        // The same line and column either way.
        let place = |t: &str, what: &str| {
            t.lines().find(|l| l.contains(what)).and_then(|l| l.trim().split(": ").next().map(String::from))
        };
        assert_eq!(place(&text, &warning), place(&err, &error), "{file}");
    }
    let both = dyngen()
        .args(["check", "tests/robots/solo12.urdf", "--relax-physical-consistency", "--strict-physical-consistency"])
        .output()
        .unwrap();
    assert_eq!(both.status.code(), Some(2), "the two flags exclude each other");
}

/// Every file under `dir` (its subfolders too) whose extension is `ext`, sorted.
fn files_under(dir: &Path, ext: &str) -> Vec<PathBuf> {
    fn walk(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap().map(Result::unwrap) {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, ext, out);
            } else if path.extension().is_some_and(|e| e == ext) {
                out.push(path);
            }
        }
    }
    let mut files = Vec::new();
    walk(dir, ext, &mut files);
    files.sort();
    files
}

/// example-robot-data 6.0.0's 69 URDF files, as a user takes them (no flag): 65 load, the two
/// joint-less bodies load as floating bodies, and the two that are refused are refused with a
/// location, as Pinocchio refuses them (`docs/guide/errors.md`, "Limits").
#[test]
#[ignore = "needs DYNGEN_ERD_URDFS, the URDF files of example-robot-data 6.0.0; .ci/run sets it"]
fn example_robot_data_loads_as_it_is() {
    let dir = PathBuf::from(
        std::env::var("DYNGEN_ERD_URDFS").expect("DYNGEN_ERD_URDFS: a folder of example-robot-data's URDFs"),
    );
    let files = files_under(&dir, "urdf");
    assert_eq!(files.len(), 69, "example-robot-data 6.0.0 has 69 URDF files");
    let check = |file: &Path, extra: &[&str]| dyngen().arg("check").arg(file).args(extra).output().unwrap();
    let mut refused = Vec::new();
    for file in &files {
        let out = check(file, &[]);
        if !out.status.success() {
            let name = file.file_name().unwrap().to_string_lossy().into_owned();
            let err = String::from_utf8_lossy(&out.stderr).into_owned();
            refused.push((name, err));
        }
    }
    let names: Vec<&str> = refused.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        ["alex_psyonic_hands.urdf", "quadrotor_base.urdf", "iris_simple.urdf", "ur3.urdf"],
        "{refused:#?}"
    );
    assert_eq!(files.len() - refused.len(), 65);
    for (name, err) in &refused {
        match name.as_str() {
            "alex_psyonic_hands.urdf" => assert!(err.contains("mimics `index_q1`, which does not exist"), "{err}"),
            "ur3.urdf" => assert!(err.contains(":6:1: error: <robot> needs a `name` attribute"), "{err}"),
            _ => {
                assert!(err.contains("the chain has no movable joint"), "{err}");
                let body = files.iter().find(|f| f.file_name().unwrap().to_string_lossy() == name.as_str()).unwrap();
                assert!(check(body, &["--floating-base"]).status.success(), "{name} floats as a single body");
            }
        }
    }
}

/// dm_control 1.0.54's 65 MJCF files, as a user takes them (no flag): none panics, every
/// refusal says where (FILE:LINE:COL), files that hold no robot (a scene, assets, defaults) among
/// them, and the suite's models without ball joints, mesh inertia,
/// passive tendons or loop-closing equalities load. Prints the corpus table of the README.
#[test]
#[ignore = "needs DYNGEN_DM_CONTROL, the MJCF files of dm_control 1.0.54; .ci/run sets it"]
fn dm_control_models_load_or_say_where() {
    let dir = PathBuf::from(std::env::var("DYNGEN_DM_CONTROL").expect("DYNGEN_DM_CONTROL: dm_control's MJCF files"));
    let files = files_under(&dir, "xml");
    assert_eq!(files.len(), 65, "dm_control 1.0.54 has 65 .xml files");
    let (mut accepted, mut located, mut no_robot) = (Vec::new(), Vec::new(), Vec::new());
    for file in &files {
        let out = dyngen().arg("check").arg(file).output().unwrap();
        let name = file.strip_prefix(&dir).unwrap().to_string_lossy().into_owned();
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(!err.contains("panicked") && out.status.code() != Some(101), "{name} panics: {err}");
        if out.status.success() {
            accepted.push(name);
            continue;
        }
        let first = err.lines().find(|l| l.contains("error")).unwrap_or_default().to_string();
        let at = first.split(": error").next().unwrap_or_default();
        let has_place = at.rsplit(':').take(2).all(|n| n.parse::<usize>().is_ok());
        assert!(has_place, "{name}: a refusal without a place: {first}");
        if first.contains("nothing moves") {
            no_robot.push(name);
        } else {
            located.push((name, first));
        }
    }
    for model in [
        "acrobot",
        "ball_in_cup",
        "cartpole",
        "cheetah",
        "finger",
        "hopper",
        "humanoid",
        "humanoid_CMU",
        "pendulum",
        "point_mass",
        "reacher",
        "swimmer",
        "walker",
    ] {
        let file = format!("dm_control/suite/{model}.xml");
        assert!(accepted.contains(&file), "{file} loads: {located:#?}");
    }
    println!(
        "dm_control 1.0.54: {} files, {} accepted, {} refused at a place, {} without a robot",
        files.len(),
        accepted.len(),
        located.len(),
        no_robot.len()
    );
    for (name, why) in &located {
        println!("  {name}: {}", why.split("error: ").nth(1).unwrap_or_default());
    }
}

/// A continuous joint is marked, and the one place where q does not line up with Pinocchio's
/// is said.
#[test]
fn check_marks_continuous_joints() {
    let text = stdout(&["check", "robots/testarm.urdf"]);
    let row = text.lines().find(|l| l.contains(" j2 ")).expect("j2's row");
    assert!(row.contains("continuous"), "{row}");
    assert!(
        text.contains("continuous joints: j2 (q holds each one's angle; Pinocchio's q holds (cos q, sin q)"),
        "{text}"
    );
    assert!(!stdout(&["check", "robots/ur5.urdf"]).contains("continuous joints"));
}

/// `check` lists a tree's frames and what moves each: by default each branch's deepest link
/// (solo12's feet, welded below the lower legs), and a named link on the base body moves with it.
#[test]
fn check_lists_the_frames() {
    let text = stdout(&["check", "tests/robots/solo12.urdf", "--floating-base"]);
    assert!(text.contains("frames: 4 (FRAMES, for frame_poses and frame_jacobians; by default each branch's deepest link, welded links included"), "{text}");
    for leg in ["FL", "FR", "HL", "HR"] {
        assert!(text.contains(&format!("\n  {leg}_FOOT (moved by joint {leg}_KFE)\n")), "{text}");
    }
    let text = stdout(&["check", "tests/robots/anymal.urdf", "--floating-base", "--frames", "imu_link,LF_FOOT"]);
    assert!(
        text.contains("frames: 2 ")
            && text.contains("\n  imu_link (moved by the base body)\n  LF_FOOT (moved by joint LF_KFE)\n"),
        "{text}"
    );
    assert!(!stdout(&["check", "robots/ur5.urdf"]).contains("frames:"), "a chain has no frames by default");
}

#[test]
fn check_shows_urdf_joint_friction() {
    let text = stdout(&["check", "robots/testarm.urdf", "--tip", "link5"]);
    assert!(text.contains("damping 0.5, Coulomb 0.1"), "{text}");
    let emitted = stdout(&["emit", "robots/testarm.urdf", "--tip", "link5", "--no-friction"]);
    let friction = &emitted[emitted.find("pub fn friction(").unwrap()..];
    let body = &friction[..friction.find("\n}\n").unwrap()];
    assert!(body.contains("[0.0, 0.0, 0.0, 0.0, 0.0]") || !body.contains("qd["), "{body}");
    let out = dyngen().args(["check", "robots/puma560.toml", "--no-friction"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "a URDF-only option on a TOML file");
}

/// `--smooth-coulomb S` works on either format: `check` says so, `emit` and `equations` write
/// tanh; a scale that is not positive is a usage error.
#[test]
fn smooth_coulomb_option() {
    let text = stdout(&["check", "robots/puma560.toml", "--smooth-coulomb", "0.05"]);
    assert!(text.contains("Coulomb friction: smooth, c tanh(qd / 0.05)"), "{text}");
    assert!(!stdout(&["check", "robots/puma560.toml"]).contains("Coulomb friction: smooth"));
    let emitted = stdout(&["emit", "robots/testarm.urdf", "--tip", "link5", "--smooth-coulomb", "0.05"]);
    assert!(emitted.contains("tanh("), "the URDF's <dynamics friction> in the smooth form");
    let equations = stdout(&["equations", "robots/puma560.toml", "--term", "b1", "--smooth-coulomb", "0.05"]);
    assert!(equations.contains("tanh(20*qd1)"), "{equations}");
    let out = dyngen().args(["check", "robots/puma560.toml", "--smooth-coulomb", "-1"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--smooth-coulomb: `smooth_coulomb` is the velocity scale"));
}

/// `--floating-base`: `check` reports the free flyer's sizes, a single rigid body included (no
/// joint); `emit` writes the floating module; DH tables float as URDFs do; `params` gives the
/// base parameters with the base body's; `stats` counts the floating module (see
/// `stats_on_a_floating_base`); `equations` says it does not take a floating base yet.
#[test]
fn floating_base_option() {
    let text = stdout(&["check", "tests/robots/single_body.urdf", "--floating-base"]);
    assert!(text.contains("floating base (free flyer): NQ = 7, NV = 6; base body 2.5 kg"), "{text}");
    let out = dyngen().args(["check", "tests/robots/single_body.urdf"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1), "a fixed body with no joint is refused");
    let emitted = stdout(&["emit", "robots/puma560.toml", "--floating-base"]);
    assert!(emitted.contains("pub const NQ: usize = 13;") && emitted.contains("pub fn integrate("));
    // The base parameters of a free body: all ten of its own.
    let params = stdout(&["params", "tests/robots/single_body.urdf", "--floating-base"]);
    assert!(params.contains("10 standard parameters, 10 base parameters"), "{params}");
    assert!(params.contains("m0") && params.contains("no effect on the torques: none"), "{params}");
    let params = stdout(&["params", "tests/robots/solo12.urdf", "--floating-base"]);
    assert!(params.contains("178 standard parameters, 142 base parameters"), "{params}");
    let out = dyngen().args(["equations", "tests/robots/solo12.urdf", "--floating-base"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("`dyngen equations` works on fixed bases so far"), "{err}");
    assert!(err.contains("`check`, `emit`, `params` and `stats` take it"), "{err}");
}

/// `stats --floating-base`: the floating module's functions counted, D's branch zeros (none in
/// the base's rows) and its dependency sets over the joints, probed numerically on the floating
/// model's D: moving joint k changes d_ij exactly when k is in the set, and the base's own
/// coordinates change nothing (D is in the base frame, and reads no orientation).
#[test]
fn stats_on_a_floating_base() {
    let json: serde_json::Value =
        serde_json::from_str(&stdout(&["stats", "tests/robots/solo12.urdf", "--floating-base", "--json"])).unwrap();
    assert_eq!(json["dof"], 18);
    assert_eq!(json["floating_base"], true);
    assert!(json["inverse_dynamics_stages"].is_null(), "the stage split is the fixed base's");
    for f in ["mass_matrix", "inverse_dynamics", "forward_dynamics", "centroidal_momentum_matrix", "coriolis_matrix"] {
        assert!(json["ops"][f]["mul"].as_u64().unwrap() > 0, "ops of {f}");
    }
    assert!(json["ops"].get("christoffel").is_none(), "no Christoffel array on a floating base");
    let robot = dyngen::load_with(
        &root().join("tests/robots/solo12.urdf"),
        "solo12.urdf",
        &dyngen::UrdfOptions { floating_base: true, ..Default::default() },
    )
    .unwrap();
    let t = robot.topology();
    let nj = robot.dof();
    // Four legs of three joints: pairs on different legs.
    let expected = (0..nj).flat_map(|i| (i..nj).map(move |j| (i, j))).filter(|&(i, j)| !t.related(i, j)).count();
    assert_eq!(expected, 54);
    assert_eq!(json["mass_matrix_zeros"], expected);
    let mut model = dyngen::Model::of(&robot);
    let n = model.dof;
    assert_eq!(n, 6 + nj);
    let flat: Vec<dyngen::sym::Id> = model.mass_matrix_crba().iter().flatten().copied().collect();
    let ev = dyngen::sym::Evaluator::new(&model.graph, &flat);
    // The graph's positions: the base's six, then the joints'.
    let d_at = |q: &[f64]| ev.eval(&model.graph, &dyngen::sym::Env::positions(q));
    for i in 0..n {
        for j in i..n {
            let set = dependency_set(&json, i, j);
            for k in 0..n {
                let expect = k >= 6 && set.contains(&(k - 5));
                assert_eq!(
                    moves(&d_at, n, (i, j), k),
                    expect,
                    "d{},{} and coordinate {}: {set:?}",
                    i + 1,
                    j + 1,
                    k + 1
                );
            }
        }
    }
    let text = stdout(&["stats", "tests/robots/solo12.urdf", "--floating-base"]);
    assert!(text.contains("12 joints on a floating base (NV = 18)"), "{text}");
    assert!(text.contains("54 of 171 entries of the upper triangle are branch-induced zeros"), "{text}");
    assert!(!text.contains("Newton-Euler stage"), "{text}");
}

/// `stats --json` of every kind of robot beyond the serial chains (the robots and options of
/// the tests' `every_kind_of_robot_snapshot`), without its timings: each function's operation
/// counts, form and paired statements, D's zeros and dependency sets, pinned across refactors.
#[test]
fn stats_of_every_kind_of_robot_snapshot() {
    let feet = ["--frames", "FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT"];
    let anymal_feet = ["--frames", "LF_FOOT,RF_FOOT,LH_FOOT,RH_FOOT"];
    let kinds: [(&str, &str, Vec<&str>); 8] = [
        ("solo12_floating", "tests/robots/solo12.urdf", [&["--floating-base"][..], &feet].concat()),
        (
            "anymal_floating",
            "tests/robots/anymal.urdf",
            [&["--floating-base", "--relax-physical-consistency"][..], &anymal_feet].concat(),
        ),
        ("tree14", "tests/robots/tree14.urdf", vec![]),
        (
            "tree14_floating",
            "tests/robots/tree14.urdf",
            vec!["--floating-base", "--no-friction", "--frames", "l_finger_b,r_wrist"],
        ),
        ("space_arm", "tests/robots/space_arm.toml", vec![]),
        ("single_body_floating", "tests/robots/single_body.urdf", vec!["--floating-base"]),
        ("fingers", "tests/robots/fingers.toml", vec![]),
        ("panda_tree", "robots/panda.urdf", vec![]),
    ];
    for (name, file, extra) in kinds {
        let mut json: serde_json::Value = serde_json::from_str(&run("stats", file, &extra, &["--json"])).unwrap();
        let timings = json.as_object_mut().unwrap().remove("generation_ms");
        assert!(timings.is_some(), "{name}: stats reports its timings");
        insta::assert_snapshot!(format!("stats_{name}"), serde_json::to_string_pretty(&json).unwrap());
    }
}

/// `params` writes coefficients in the file's own parameter names, and says which DH entries a
/// length stands for when several share its value: here `hb` is both d1 and a3.
#[test]
fn params_names_lengths_by_the_files_parameters() {
    let arm = r#"name = "arm3"
dh = "standard"

[parameters]
hb = 0.3
l2 = 0.5

[[joints]]
type = "revolute"
a = 0
alpha = "pi/2"
d = "hb"
mass = 2.0
com = [0, 0, -0.1]
inertia = { xx = 0.02, yy = 0.02, zz = 0.01 }

[[joints]]
type = "revolute"
a = "l2"
alpha = 0
d = 0
mass = 1.5
com = [-0.25, 0, 0]
inertia = { xx = 0.001, yy = 0.03, zz = 0.03 }

[[joints]]
type = "revolute"
a = "hb"
alpha = 0
d = 0
mass = 1.0
com = [-0.15, 0, 0]
inertia = { xx = 0.001, yy = 0.01, zz = 0.01 }
"#;
    let dir = std::env::temp_dir().join(format!("dyngen-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("arm3.toml");
    std::fs::write(&file, arm).unwrap();
    let out = dyngen().arg("params").arg(&file).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("hb = 0.3 m stands for d1 and a3"), "{text}");
    assert!(text.contains("l2 = 0.5 m stands for a2"), "{text}");
    let base = &text[text.find("base parameters:").unwrap()..text.find("no effect").unwrap()];
    assert!(base.contains("hb") || base.contains("l2"), "the coefficients use the file's names: {base}");
    let words: Vec<&str> = base.split(|c: char| !c.is_ascii_alphanumeric() && c != '_').collect();
    for dh in ["d1", "a2", "a3"] {
        assert!(!words.contains(&dh), "`{dh}` printed instead of the file's name: {base}");
    }
    std::fs::remove_dir_all(dir).ok();
}

/// The top-level help's first line names every subcommand that its list has.
#[test]
fn help_names_every_subcommand() {
    let help = stdout(&["--help"]);
    let about = help.lines().next().unwrap();
    let commands: Vec<&str> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .collect();
    assert!(commands.len() >= 5, "{help}");
    for c in commands {
        assert!(about.contains(c), "the help's first line leaves out `{c}`: {about}");
    }
}

/// `--symbolic` on a URDF says what a URDF user can do instead of asking for a [parameters]
/// table that a URDF cannot have.
#[test]
fn symbolic_on_a_urdf_says_what_to_do() {
    let out = dyngen().args(["equations", "robots/ur5.urdf", "--symbolic"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("is a URDF") && err.contains("DH table in TOML") && err.contains("leave out --symbolic"),
        "{err}"
    );
    assert!(!err.contains("add a [parameters] table"), "{err}");
}

#[test]
fn emit_is_the_macro_expansion_and_deterministic() {
    for (file, chain, macro_args) in ROBOTS {
        // The CLI's process and this one hash with different random keys: equal output is
        // also the determinism check.
        let printed = run("emit", file, chain, &[]);
        let args: dyngen::macro_support::Args = syn::parse_str(&format!("{file:?}{macro_args}")).unwrap();
        let tokens = dyngen::macro_support::expand_with(&args, &root());
        let mut parsed: syn::File = syn::parse2(tokens).unwrap();
        parsed.items.retain(|item| !matches!(item, syn::Item::Const(c) if c.ident == "_"));
        assert_eq!(printed, dyngen::emit::format_file(file, &quote::quote!(#parsed)), "{file}");
    }
    let dir = std::env::temp_dir().join(format!("dyngen-emit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("p.rs");
    dyngen().args(["emit", "robots/planar2.toml", "-o"]).arg(&out).assert().success();
    assert_eq!(std::fs::read_to_string(&out).unwrap(), stdout(&["emit", "robots/planar2.toml"]));
    std::fs::remove_dir_all(dir).ok();
}

/// The target options print what the macro expands to with the same options, and a bad lane
/// count or scalar type is a usage error that says what is allowed.
#[test]
fn emit_takes_the_target_options() {
    let printed = run("emit", "robots/ur5.urdf", &[], &["--scalar", "f32", "--lanes", "8", "--no-std"]);
    let args: dyngen::macro_support::Args =
        syn::parse_str("\"robots/ur5.urdf\", scalar = \"f32\", lanes = 8, std = false").unwrap();
    let mut parsed: syn::File = syn::parse2(dyngen::macro_support::expand_with(&args, &root())).unwrap();
    parsed.items.retain(|item| !matches!(item, syn::Item::Const(c) if c.ident == "_"));
    assert_eq!(printed, dyngen::emit::format_file("robots/ur5.urdf", &quote::quote!(#parsed)));
    assert!(printed.contains("pub mod batch") && printed.contains("pub const LANES: usize = 8;"));
    // f64 appears in the core f32 kernel's reduction beyond 6000 rad, and nowhere else.
    let beyond = printed.find("fn sin_cos_beyond").unwrap();
    let end = beyond + printed[beyond..].find("\n}\n").unwrap();
    let outside = printed[..beyond].to_string() + &printed[end..];
    let code = |text: &str| text.lines().filter(|l| !l.trim_start().starts_with("//")).any(|l| l.contains("f64"));
    assert!(!code(&outside), "f64 outside the core f32 kernel's large-angle path");
    assert!(code(&printed[beyond..end]));
    let std_f32 = run("emit", "robots/ur5.urdf", &[], &["--scalar", "f32"]);
    assert!(!code(&std_f32), "a std f32 module has no f64 at all");

    for (flag, value, message) in [("--lanes", "3", "4 or 8"), ("--scalar", "f16", "f32")] {
        let out = dyngen().args(["emit", "robots/ur5.urdf", flag, value]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{flag} {value}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(message), "{flag} {value}: {err}");
    }
}

/// A small evaluator for the text format: numbers, names, `pi`, + - * / ^, parentheses,
/// `cos`/`sin`/`abs`/`tanh` of an atom or a parenthesised sum, and Iverson brackets `[x > 0]`.
struct Eval<'a> {
    s: &'a [u8],
    i: usize,
    vars: &'a HashMap<String, f64>,
}

impl Eval<'_> {
    fn peek(&mut self) -> u8 {
        while self.i < self.s.len() && self.s[self.i] == b' ' {
            self.i += 1;
        }
        *self.s.get(self.i).unwrap_or(&0)
    }
    fn sum(&mut self) -> f64 {
        let mut v = if self.peek() == b'-' {
            self.i += 1;
            -self.product()
        } else {
            self.product()
        };
        loop {
            match self.peek() {
                b'+' => {
                    self.i += 1;
                    v += self.product()
                }
                b'-' => {
                    self.i += 1;
                    v -= self.product()
                }
                _ => return v,
            }
        }
    }
    fn product(&mut self) -> f64 {
        let mut v = self.power();
        loop {
            match self.peek() {
                b'*' => {
                    self.i += 1;
                    v *= self.power()
                }
                b'/' => {
                    self.i += 1;
                    v /= self.power()
                }
                _ => return v,
            }
        }
    }
    fn power(&mut self) -> f64 {
        let base = self.atom();
        if self.peek() == b'^' {
            self.i += 1;
            let e = self.atom();
            return base.powi(e as i32);
        }
        base
    }
    fn atom(&mut self) -> f64 {
        match self.peek() {
            b'(' => {
                self.i += 1;
                let v = self.sum();
                assert_eq!(self.peek(), b')');
                self.i += 1;
                v
            }
            b'[' => {
                self.i += 1;
                let x = self.sum();
                let op = self.peek();
                self.i += 1;
                let y = self.sum();
                assert_eq!(self.peek(), b']');
                self.i += 1;
                f64::from(u8::from(if op == b'>' { x > y } else { x < y }))
            }
            b'-' => {
                self.i += 1;
                -self.atom()
            }
            c if c.is_ascii_digit() || c == b'.' => {
                let start = self.i;
                while self.i < self.s.len() {
                    let ch = self.s[self.i];
                    // A '-' belongs to the number only right after its exponent mark.
                    let sign_of_exponent = ch == b'-' && self.s[self.i - 1] == b'e';
                    if !(ch.is_ascii_digit() || ch == b'.' || ch == b'e' || sign_of_exponent) {
                        break;
                    }
                    self.i += 1;
                }
                std::str::from_utf8(&self.s[start..self.i]).unwrap().parse().unwrap()
            }
            _ => {
                let start = self.i;
                while self.i < self.s.len() && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_') {
                    self.i += 1;
                }
                let name = std::str::from_utf8(&self.s[start..self.i]).unwrap();
                match name {
                    "cos" => self.atom().cos(),
                    "sin" => self.atom().sin(),
                    "abs" => self.atom().abs(),
                    "tanh" => self.atom().tanh(),
                    "pi" => std::f64::consts::PI,
                    _ => *self.vars.get(name).unwrap_or_else(|| panic!("unknown name `{name}`")),
                }
            }
        }
    }
}

/// Evaluates every line of `dyngen equations` output at a state.
fn evaluate(text: &str, q: &[f64], qd: &[f64], qdd: &[f64]) -> HashMap<String, f64> {
    evaluate_with(text, q, qd, qdd, &[])
}

/// [`evaluate`] with the robot file's parameters bound to their values.
fn evaluate_with(text: &str, q: &[f64], qd: &[f64], qdd: &[f64], params: &[(String, f64)]) -> HashMap<String, f64> {
    let mut vars: HashMap<String, f64> = params.iter().cloned().collect();
    for (k, ((a, b), c)) in q.iter().zip(qd).zip(qdd).enumerate() {
        vars.insert(format!("q{}", k + 1), *a);
        vars.insert(format!("qd{}", k + 1), *b);
        vars.insert(format!("qdd{}", k + 1), *c);
    }
    for line in text.lines() {
        let (name, expr) = line.split_once(" = ").unwrap_or_else(|| panic!("not an equation: {line}"));
        let mut e = Eval { s: expr.as_bytes(), i: 0, vars: &vars };
        let v = e.sum();
        assert_eq!(e.peek(), 0, "unparsed rest in `{line}`");
        vars.insert(name.to_string(), v);
    }
    vars
}

#[test]
fn printed_equations_evaluate_to_the_model() {
    for (file, chain, macro_args) in ROBOTS {
        let text = run("equations", file, chain, &["--precision", "17"]);
        let robot = load(file, macro_args);
        let mut model = dyngen::Model::new(&robot);
        let n = model.dof;
        let mut roots: Vec<dyngen::sym::Id> = model.mass_matrix().iter().flatten().copied().collect();
        roots.extend(model.christoffel().iter().flatten().flatten());
        roots.extend(model.coriolis_matrix().iter().flatten());
        roots.extend(&model.gravity());
        roots.extend(&model.friction());
        roots.extend(&model.inverse_dynamics());
        let mut seed = 17u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
        };
        let mut names = Vec::new();
        for i in 0..n {
            for j in 0..n {
                names.push(format!("d{}{}", i.min(j) + 1, i.max(j) + 1));
            }
        }
        for k in 0..n {
            for i in 0..n {
                for j in 0..n {
                    names.push(format!("c_{}{}{}", k + 1, i.min(j) + 1, i.max(j) + 1));
                }
            }
        }
        names.extend((0..n * n).map(|x| format!("C{}{}", x / n + 1, x % n + 1)));
        names.extend((0..n).map(|i| format!("G{}", i + 1)));
        names.extend((0..n).map(|i| format!("b{}", i + 1)));
        names.extend((0..n).map(|i| format!("tau{}", i + 1)));
        // h = C qd, and the energies.
        roots.extend(model.coriolis());
        roots.push(model.kinetic_energy());
        roots.push(model.potential_energy());
        let ev = dyngen::sym::Evaluator::new(&model.graph, &roots);
        names.extend((0..n).map(|i| format!("h{}", i + 1)));
        names.push("K".into());
        names.push("P".into());
        for _ in 0..10 {
            let q: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let qd: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let qdd: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let printed = evaluate(&text, &q, &qd, &qdd);
            let env = dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() };
            let v = ev.eval(&model.graph, &env);
            let scale = v.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for (name, want) in names.iter().zip(&v) {
                // Christoffel symbols that are exactly zero are not printed.
                let got = printed.get(name).copied().unwrap_or(0.0);
                assert!((got - want).abs() <= 1e-10 * scale, "{file}: {name} printed {got}, model {want}");
            }
        }
    }
}

/// A long entry prints as a short sum over named sub-terms, each defined before its use: the
/// Allegro thumb's d13_13 (29 terms, 781 characters on one line before) as five lines of at
/// most 8 terms, no line of D's longer than 220 characters, and every entry of D still
/// evaluates to the model's.
#[test]
fn long_entries_print_as_named_sub_terms() {
    let file = "tests/robots/allegro_right_hand.urdf";
    let shown = stdout(&["equations", file]);
    let lines: Vec<&str> = shown.lines().filter(|l| l.starts_with("d13_13")).collect();
    let names: Vec<&str> = lines.iter().map(|l| l.split(" = ").next().unwrap()).collect();
    assert_eq!(names, ["d13_13aaa", "d13_13aa", "d13_13a", "d13_13b", "d13_13"], "{shown}");
    assert!(lines[4].ends_with(" + s14*d13_13a + s15*d13_13b"), "{}", lines[4]);
    for line in shown.lines().filter(|l| l.starts_with('d')) {
        assert!(line.len() <= 220, "{} characters: {line}", line.len());
    }
    let text = stdout(&["equations", file, "--precision", "17"]);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(file);
    let robot = dyngen::load(&path, file).unwrap();
    let mut model = dyngen::Model::new(&robot);
    let n = model.dof;
    let roots: Vec<dyngen::sym::Id> = model.mass_matrix().iter().flatten().copied().collect();
    let ev = dyngen::sym::Evaluator::new(&model.graph, &roots);
    let q: Vec<f64> = (0..n).map(|k| 0.3 + 0.17 * k as f64).collect();
    let zero = vec![0.0; n];
    let printed = evaluate(&text, &q, &zero, &zero);
    let v = ev.eval(&model.graph, &dyngen::sym::Env { q: &q, qd: &zero, qdd: &zero, ..Default::default() });
    for i in 0..n {
        for j in i..n {
            let (got, want) = (printed.get(&format!("d{}_{}", i + 1, j + 1)).copied().unwrap_or(0.0), v[i * n + j]);
            assert!((got - want).abs() <= 1e-12, "d{}_{}: printed {got}, model {want}", i + 1, j + 1);
        }
    }
}

#[test]
fn latex_is_well_formed() {
    const KNOWN: [&str; 11] = ["cos", "sin", "dot", "ddot", "tau", ",", "times", "frac", "pi", "left", "right"];
    for (file, chain, _) in ROBOTS {
        let text = run("equations", file, chain, &["--format", "latex"]);
        for line in text.lines() {
            assert!(line.contains(" = "), "{line}");
            let mut depth = 0i32;
            for ch in line.chars() {
                depth += match ch {
                    '{' => 1,
                    '}' => -1,
                    _ => 0,
                };
                assert!(depth >= 0, "unbalanced braces: {line}");
            }
            assert_eq!(depth, 0, "unbalanced braces: {line}");
            let mut rest = line;
            while let Some(i) = rest.find('\\') {
                let word: String = rest[i + 1..].chars().take_while(|c| c.is_ascii_alphabetic()).collect();
                let cmd = if word.is_empty() { rest[i + 1..].chars().next().unwrap().to_string() } else { word };
                assert!(KNOWN.contains(&cmd.as_str()), "unknown command \\{cmd} in {line}");
                rest = &rest[i + 1 + cmd.len()..];
            }
            assert!(!line.contains('*'), "text operators in LaTeX: {line}");
        }
    }
    let t = stdout(&["equations", "robots/planar2.toml", "--format", "latex", "--term", "d11"]);
    assert!(t.ends_with("d_{11} = 2.48667 + 1.2\\,c_{2}\n"), "{t}");
}

/// `stats --json`'s dependency set of d_ij (0-based `i`, `j`), as the 1-based joints it lists.
fn dependency_set(json: &serde_json::Value, i: usize, j: usize) -> Vec<usize> {
    json["mass_matrix_dependencies"][format!("{},{}", i + 1, j + 1)]
        .as_array()
        .unwrap_or_else(|| panic!("no set for d{},{}", i + 1, j + 1))
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect()
}

/// Whether moving coordinate `k` changes entry `(i, j)` of the `n x n` matrix `d_at(q)`, at any
/// of four states.
fn moves(d_at: &impl Fn(&[f64]) -> Vec<f64>, n: usize, (i, j): (usize, usize), k: usize) -> bool {
    (0..4).any(|trial| {
        let q: Vec<f64> = (0..n).map(|x| 0.3 + 0.7 * (x as f64) - 0.4 * trial as f64).collect();
        let mut p = q.clone();
        p[k] += 0.9;
        let (a, b) = (d_at(&q)[i * n + j], d_at(&p)[i * n + j]);
        (a - b).abs() > 1e-12 * a.abs().max(1.0)
    })
}

#[test]
fn dependency_sets_follow_the_rule_and_a_numerical_probe() {
    for (file, chain, macro_args) in ROBOTS {
        let json: serde_json::Value = serde_json::from_str(&run("stats", file, chain, &["--json"])).unwrap();
        let n = json["dof"].as_u64().unwrap() as usize;
        // These robots are chains: every computed function but a tree's frame functions and a
        // floating base's own.
        use dyngen::emit::outputs::Needs;
        let chain_functions: Vec<&str> = dyngen::emit::OUTPUTS
            .iter()
            .filter(|o| matches!(o.body, dyngen::emit::outputs::Body::Graph(_)) && o.bases.has(false))
            .filter(|o| {
                !matches!(
                    o.needs,
                    Needs::Frames | Needs::Floating | Needs::Contacts | Needs::FrameDerivatives | Needs::Springs
                )
            })
            .map(|o| o.name)
            .collect();
        assert_eq!(json["ops"].as_object().unwrap().len(), chain_functions.len(), "{file}");
        assert_eq!(json["mass_matrix_zeros"], 0, "{file}: a chain has no branch-induced zeros");
        for f in chain_functions {
            assert!(json["ops"][f]["mul"].is_u64(), "{file}: ops of {f}");
        }
        let robot = load(file, macro_args);
        let mut model = dyngen::Model::new(&robot);
        let flat: Vec<dyngen::sym::Id> = model.mass_matrix().iter().flatten().copied().collect();
        let ev = dyngen::sym::Evaluator::new(&model.graph, &flat);
        let d_at = |q: &[f64]| ev.eval(&model.graph, &dyngen::sym::Env::positions(q));
        for i in 0..n {
            for j in i..n {
                let set = dependency_set(&json, i, j);
                // The rule: only q_{min(i,j)+1} .. q_N, 1-based.
                assert!(set.iter().all(|&k| k > i + 1), "{file}: d{}{} depends on {set:?}", i + 1, j + 1);
                // The probe: moving q_k changes d_ij exactly when k is in the set.
                for k in 0..n {
                    let moved = moves(&d_at, n, (i, j), k);
                    assert_eq!(moved, set.contains(&(k + 1)), "{file}: d{}{} and q{}", i + 1, j + 1, k + 1);
                }
            }
        }
    }
}

#[test]
fn terms_are_named_in_either_order() {
    // The example of `--help`.
    let out = stdout(&["equations", "robots/puma560.toml", "--term", "d12", "G3", "c112", "tau1"]);
    for name in ["d12 = ", "G3 = ", "c_112 = ", "tau1 = "] {
        assert!(out.lines().any(|l| l.starts_with(name)), "{name} missing:\n{out}");
    }
    // c_kij = c_kji and d_ij = d_ji: both spellings and both orders print the same entry, and a
    // symbol that is exactly zero prints as 0.
    let out = stdout(&["equations", "robots/planar2.toml", "--term", "c121", "c_112", "d21", "d12", "c111"]);
    let rhs = |name: &str| {
        let line =
            out.lines().find(|l| l.starts_with(&format!("{name} = "))).unwrap_or_else(|| panic!("{name}:\n{out}"));
        line.split_once(" = ").unwrap().1.to_string()
    };
    assert_eq!(rhs("c_121"), rhs("c_112"));
    assert_eq!(rhs("c_121"), "-0.6*s2");
    assert_eq!(rhs("d21"), rhs("d12"));
    assert_eq!(rhs("c_111"), "0", "c_111 vanishes by the dependency rule");
    // Only an entry that is zero is said to be zero; a name out of range is a usage error.
    let out = dyngen().args(["equations", "robots/planar2.toml", "--term", "c_123"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("unknown term `c_123`") && !err.contains("zero"), "{err}");
}

#[test]
fn urdf_gravity_from_the_command_line() {
    // On the Moon gravity is 1.62 m/s^2: every G entry scales by 1.62 / 9.81.
    let g = |extra: &[&str]| -> Vec<f64> {
        let mut args = vec!["equations", "robots/ur5.urdf", "--term", "G2", "--precision", "12"];
        args.extend(extra);
        let out = stdout(&args);
        let line = out.lines().find(|l| l.starts_with("G2 = ")).unwrap().to_string();
        // The coefficients of G2, in order.
        line[5..].split([' ', '*']).filter_map(|w| w.parse::<f64>().ok()).collect()
    };
    let (earth, moon) = (g(&[]), g(&["--gravity", "0,0,-1.62"]));
    assert_eq!(earth.len(), moon.len());
    assert!(!earth.is_empty());
    for (e, m) in earth.iter().zip(&moon) {
        assert!((m / e - 1.62 / 9.81).abs() < 1e-9, "{e} {m}");
    }
    let out = dyngen().args(["check", "robots/puma560.toml", "--gravity", "0,0,-1"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "a TOML file sets its own gravity");
    let out = dyngen().args(["check", "robots/ur5.urdf", "--gravity", "0,0"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "gravity takes three numbers");
}

#[test]
fn check_prints_round_numbers() {
    for (file, chain, _) in ROBOTS {
        let out = run("check", file, chain, &[]);
        for bad in ["0000000", "9999999"] {
            assert!(!out.contains(bad), "{file}: floating-point noise in the summary:\n{out}");
        }
    }
    // The PUMA: 17.4 kg for the shoulder link, and 17.4 + 4.8 + 0.82 + 0.34 + 0.09 in all.
    let out = stdout(&["check", "robots/puma560.toml"]);
    assert!(out.contains(" 17.4 "), "{out}");
    assert!(out.contains("total mass: 23.45 kg"), "{out}");
}

#[test]
fn a_closed_pipe_is_not_a_panic() {
    use std::io::Read;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_dyngen"))
        .args(["emit", "robots/panda.urdf", "--tip", "panda_hand"])
        .current_dir(root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 64];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The pipe's read end is dropped here, as `| head -c 64` would.
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(0), "{err}");
}

/// `equations --symbolic` prints the entries with the file's parameters as symbols; with the
/// parameters bound to their values, every printed entry equals the numeric model's.
#[test]
fn symbolic_equations_evaluate_to_the_model() {
    for file in
        ["robots/pendulum.toml", "robots/planar2.toml", "tests/robots/puma560_masses.toml", "tests/robots/offsets.toml"]
    {
        let text = run("equations", file, &[], &["--symbolic", "--precision", "17"]);
        let robot = load(file, "");
        let params: Vec<(String, f64)> = robot.parameters.iter().map(|p| (p.name.clone(), p.value)).collect();
        assert!(!params.is_empty(), "{file}");
        for (name, _) in &params {
            assert!(text.contains(name.as_str()), "{file}: `{name}` is printed as a symbol");
        }
        let mut model = dyngen::Model::new(&robot);
        let n = model.dof;
        let d = model.mass_matrix();
        let (g, tau) = (model.gravity(), model.inverse_dynamics());
        let mut roots: Vec<dyngen::sym::Id> = d.iter().flatten().copied().collect();
        roots.extend(&g);
        roots.extend(&tau);
        roots.extend(model.coriolis());
        roots.push(model.kinetic_energy());
        roots.push(model.potential_energy());
        let ev = dyngen::sym::Evaluator::new(&model.graph, &roots);
        let mut names: Vec<String> =
            (0..n * n).map(|x| format!("d{}{}", (x / n).min(x % n) + 1, (x / n).max(x % n) + 1)).collect();
        names.extend((0..n).map(|i| format!("G{}", i + 1)));
        names.extend((0..n).map(|i| format!("tau{}", i + 1)));
        names.extend((0..n).map(|i| format!("h{}", i + 1)));
        names.extend(["K".to_string(), "P".to_string()]);
        let mut seed = 29u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
        };
        for _ in 0..10 {
            let q: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let qd: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let qdd: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let printed = evaluate_with(&text, &q, &qd, &qdd, &params);
            let v = ev.eval(&model.graph, &dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() });
            let scale = v.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for (name, want) in names.iter().zip(&v) {
                let got = printed[name];
                assert!((got - want).abs() <= 1e-10 * scale, "{file}: {name} printed {got}, model {want}");
            }
        }
    }
}

/// The printed equations' exact forms (issue #22): a joint-angle offset that is a multiple of
/// pi prints as one; the motor constants stay symbols in V_i; a gear ratio's size is `abs(N)`,
/// so the printed b_i is right for either sign of N; Christoffel symbols that expand to zero
/// are neither listed nor carried into C and h.
#[test]
fn printed_forms_are_exact() {
    let file = "tests/robots/offsets.toml";
    for extra in [&[][..], &["--symbolic"][..]] {
        let text = run("equations", file, &[], extra);
        let has = |l: &str| text.lines().any(|x| x == l);
        assert!(has("c2 = cos(q2 - pi/6)") && has("c3 = cos(q3 + 0.4)"), "{text}");
    }
    let latex = run("equations", file, &[], &["--format", "latex", "--symbolic"]);
    assert!(latex.contains("c_{2} = \\cos(q_{2} - \\frac{\\pi}{6})"), "{latex}");
    assert!(latex.contains("\\left|N\\right|"), "{latex}");
    let symbolic = run("equations", file, &[], &["--symbolic", "--precision", "17"]);
    let line = |name: &str| symbolic.lines().find(|l| l.starts_with(&format!("{name} = "))).unwrap().to_string();
    assert_eq!(line("b1"), "b1 = N^2*Bm*qd1 + Cp*abs(N)*[qd1 > 0] + Cm*abs(N)*[qd1 < 0]");
    // In symbols, over the shared temporary t1 = 1/(N*KT) where two joints share it.
    assert_eq!(line("t1"), "t1 = 1/(N*KT)");
    for v in ["V1", "V2", "V3"] {
        let l = line(v);
        assert!(["R", "KE", "N"].iter().all(|p| l.contains(p)) && (l.contains("KT") || l.contains("t1")), "{l}");
        assert!(!l.contains('.'), "no number in {l}");
    }
    // Evaluated with the file's N = -50 and with N = +50: each against the model of that file.
    let robot = load(file, "");
    let params: Vec<(String, f64)> = robot.parameters.iter().map(|p| (p.name.clone(), p.value)).collect();
    for sign in [1.0, -1.0] {
        let bound: Vec<(String, f64)> =
            params.iter().map(|(n, v)| (n.clone(), if n == "N" { sign * v } else { *v })).collect();
        let src = std::fs::read_to_string(root().join(file)).unwrap();
        let src = if sign < 0.0 { src.replace("N = -50", "N = 50") } else { src };
        let flipped = dyngen::parse(&src, "offsets.toml").unwrap();
        let mut model = dyngen::Model::new(&flipped);
        let (b, tau) = (model.friction(), model.inverse_dynamics());
        let roots: Vec<dyngen::sym::Id> = b.iter().chain(&tau).copied().collect();
        let ev = dyngen::sym::Evaluator::new(&model.graph, &roots);
        let (q, qd, qdd) = ([0.3, -0.8, 1.1], [0.7, -0.4, 0.2], [1.5, -2.0, 0.5]);
        let printed = evaluate_with(&symbolic, &q, &qd, &qdd, &bound);
        let v = ev.eval(&model.graph, &dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() });
        let motors = model.description.motors.clone().unwrap();
        for i in 0..3 {
            let (b_want, tau_want) = (v[i], v[3 + i]);
            let (b_got, tau_got) = (printed[&format!("b{}", i + 1)], printed[&format!("tau{}", i + 1)]);
            assert!((b_got - b_want).abs() < 1e-12 && (tau_got - tau_want).abs() < 1e-10, "N sign {sign}: b{i}");
            let volts = tau_want / motors[i].gain + motors[i].emf * qd[i];
            let got = printed[&format!("V{}", i + 1)];
            assert!((got - volts).abs() < 1e-10 * volts.abs().max(1.0), "N sign {sign}: V{} {got} vs {volts}", i + 1);
        }
    }
    // The PUMA's c_166, c_213, .. expand to zero: not listed, not in C16 or h1.
    let puma = run("equations", "robots/puma560.toml", &[], &[]);
    assert!(!puma.lines().any(|l| l.starts_with("c_") && l.ends_with(" = 0")), "a zero symbol is listed");
    let c16 = puma.lines().find(|l| l.starts_with("C16 = ")).unwrap();
    assert!(c16.contains("c_156") && !c16.contains("c_166"), "{c16}");
    let h1 = puma.lines().find(|l| l.starts_with("h1 = ")).unwrap();
    assert!(h1.contains("c_156") && !h1.contains("c_166"), "{h1}");
    // Asked for by name, a zero symbol still prints as 0.
    assert_eq!(stdout(&["equations", "robots/puma560.toml", "--term", "c166"]).trim_end(), "c_166 = 0");
}

/// `--pseudo-inertia` prints each link's J_i = ∫ r r^T dm in its link frame: on every robot
/// the README's map from the standard parameters (`[m, mx, my, mz, Ixx, Ixy, Iyy, Ixz, Iyz,
/// Izz]` about the link frame's origin, tensor elements), J = [[(-Ixx+Iyy+Izz)/2, -Ixy, -Ixz,
/// mx], .., [mx, my, mz, m]]; in symbols, the planar arm's slender rods are the lecture's
/// J = [[m l^2/3, 0, 0, -m l/2], 0, 0, [-m l/2, 0, 0, m]]; in LaTeX one matrix per link.
#[test]
fn pseudo_inertias_are_the_standard_parameters() {
    for (file, chain, macro_args) in ROBOTS {
        let text = run("equations", file, chain, &["--pseudo-inertia", "--precision", "17"]);
        let printed = evaluate(&text, &[], &[], &[]);
        let robot = load(file, macro_args);
        let model = dyngen::Model::new(&robot);
        let p: Vec<f64> = model.description.standard.iter().map(|(_, v)| *v).collect();
        for i in 0..robot.joints.len() {
            let [m, mx, my, mz, ixx, ixy, iyy, ixz, iyz, izz] = p[10 * i..10 * i + 10].try_into().unwrap();
            let j = [
                [(-ixx + iyy + izz) / 2.0, -ixy, -ixz, mx],
                [-ixy, (ixx - iyy + izz) / 2.0, -iyz, my],
                [-ixz, -iyz, (ixx + iyy - izz) / 2.0, mz],
                [mx, my, mz, m],
            ];
            for r in 0..4 {
                for c in r..4 {
                    let got = printed[&format!("J{}_{}{}", i + 1, r + 1, c + 1)];
                    assert!(
                        (got - j[r][c]).abs() <= 1e-12 * m.max(1.0),
                        "{file}: J{}_{}{}: {got} vs {}",
                        i + 1,
                        r + 1,
                        c + 1,
                        j[r][c]
                    );
                }
            }
        }
    }
    let planar = run("equations", "robots/planar2.toml", &[], &["--symbolic", "--term", "J2"]);
    let lines: Vec<&str> = planar.lines().filter(|l| !l.ends_with(" = 0")).collect();
    assert_eq!(lines, ["J2_11 = m2*l2^2/3", "J2_14 = -m2*l2/2", "J2_44 = m2"], "{planar}");
    let latex = run("equations", "robots/planar2.toml", &[], &["--symbolic", "--term", "J2", "--format", "latex"]);
    assert_eq!(
        latex,
        "J_{2} = \\begin{bmatrix} \\frac{1}{3}\\,m_{2}\\,l_{2}^{2} & 0 & 0 & -\\frac{1}{2}\\,m_{2}\\,l_{2} \\\\ 0 & 0 & 0 & 0 \\\\ 0 & 0 & 0 & 0 \\\\ -\\frac{1}{2}\\,m_{2}\\,l_{2} & 0 & 0 & m_{2} \\end{bmatrix}\n"
    );
    assert_eq!(
        stdout(&["equations", "robots/puma560.toml", "--term", "J3_41"]),
        stdout(&["equations", "robots/puma560.toml", "--term", "J3_14"])
    );
    let out = dyngen().args(["equations", "robots/puma560.toml", "--term", "J7"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("links 1 to 6"));
}

/// `--newton-euler` prints the lectures' recursion line by line (ω, ω̇, v̇, v̇_c, F, N outward,
/// f, n inward, then τ): parsed back and evaluated at random states, its torques are the
/// model's `inverse_dynamics` on every robot, in numbers and (for the DH files with
/// parameters) in symbols; its LaTeX is well formed; a robot with mimic joints is refused.
#[test]
fn newton_euler_recursion_prints_and_evaluates_to_the_torques() {
    let symbolic = ["robots/pendulum.toml", "robots/planar2.toml", "tests/robots/offsets.toml"];
    let cases =
        ROBOTS.iter().map(|(f, c, m)| (*f, *c, *m, false)).chain(symbolic.iter().map(|f| (*f, &[][..], "", true)));
    for (file, chain, macro_args, in_symbols) in cases {
        let mut extra = vec!["--newton-euler", "--precision", "17"];
        if in_symbols {
            extra.push("--symbolic");
        }
        let text = run("equations", file, chain, &extra);
        let robot = load(file, macro_args);
        let params: Vec<(String, f64)> = robot.parameters.iter().map(|p| (p.name.clone(), p.value)).collect();
        let mut model = dyngen::Model::new(&robot);
        let n = model.dof;
        let tau = model.inverse_dynamics();
        let ev = dyngen::sym::Evaluator::new(&model.graph, &tau);
        for name in ["w1x", "wd1z", "vd1y", "vdc1x", "F1x", "N1z", "f1x", "n1z", "tau1", "vd0z"] {
            assert!(text.lines().any(|l| l.starts_with(&format!("{name} = "))), "{file}: no {name}");
        }
        let mut seed = 41u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
        };
        for _ in 0..5 {
            let q: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let qd: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let qdd: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let printed = evaluate_with(&text, &q, &qd, &qdd, &params);
            let want = ev.eval(&model.graph, &dyngen::sym::Env { q: &q, qd: &qd, qdd: &qdd, ..Default::default() });
            let scale = want.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for (i, w) in want.iter().enumerate() {
                let got = printed[&format!("tau{}", i + 1)];
                assert!((got - w).abs() <= 1e-10 * scale, "{file}: tau{} printed {got}, model {w}", i + 1);
            }
        }
    }
    let latex = run("equations", "robots/puma560.toml", &[], &["--newton-euler", "--format", "latex"]);
    for line in latex.lines() {
        assert_eq!(line.matches('{').count(), line.matches('}').count(), "{line}");
        assert!(!line.contains('*'), "{line}");
    }
    assert!(latex.contains("\\dot{v}_{c3,x} = ") && latex.contains("\\omega_{2,z} = "), "{latex}");
    let out = dyngen().args(["equations", "robots/panda.urdf", "--newton-euler"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "the Panda's whole tree has a mimic finger");
    assert!(String::from_utf8_lossy(&out.stderr).contains("<mimic>"));
}

/// The chain's lengths as `dyngen params` names them in coefficients: `a2`, `d3` of a DH
/// table, `x4`, `y4`, `z4` for the origin of a URDF joint, or the file's own parameter where a
/// DH entry is written as one.
fn lengths(robot: &dyngen::Robot) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = robot.parameters.iter().map(|p| (p.name.clone(), p.value)).collect();
    for (k, j) in robot.joints.iter().enumerate() {
        match j.dh {
            Some(dh) => {
                out.push((format!("a{}", k + 1), dh.a));
                out.push((format!("d{}", k + 1), dh.d));
            }
            None => {
                for (a, n) in ["x", "y", "z"].iter().enumerate() {
                    out.push((format!("{n}{}", k + 1), j.before[a][3]));
                }
            }
        }
    }
    out
}

/// Each base parameter's printed name, evaluated with the standard parameters' values and the
/// chain's lengths, is its value; the JSON's terms add up to it too; LaTeX has every one.
#[test]
fn base_parameter_names_are_their_combinations() {
    for (file, chain, macro_args) in ROBOTS {
        let robot = load(file, macro_args);
        let json: serde_json::Value = serde_json::from_str(&run("params", file, chain, &["--json"])).unwrap();
        let standard: Vec<(String, f64)> = json["standard"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| (p["name"].as_str().unwrap().to_string(), p["value"].as_f64().unwrap()))
            .collect();
        assert_eq!(standard.len(), 14 * robot.dof(), "{file}");
        let mut vars = standard.clone();
        vars.extend(lengths(&robot));
        let base = json["base"].as_array().unwrap();
        assert!(!base.is_empty());
        let lines: String =
            base.iter().enumerate().map(|(k, b)| format!("b{k} = {}\n", b["name"].as_str().unwrap())).collect();
        let values = evaluate_with(&lines, &[], &[], &[], &vars);
        let value_of: HashMap<&str, f64> = standard.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        for (k, b) in base.iter().enumerate() {
            let v = b["value"].as_f64().unwrap();
            let terms = b["terms"].as_array().unwrap();
            let parts: Vec<f64> = terms
                .iter()
                .map(|t| t["coefficient"].as_f64().unwrap() * value_of[t["parameter"].as_str().unwrap()])
                .collect();
            let size: f64 = parts.iter().map(|p| p.abs()).sum::<f64>() + 1e-12;
            assert!((parts.iter().sum::<f64>() - v).abs() <= 1e-12 * size, "{file}: terms of {}", b["name"]);
            // Unsnapped coefficients print in six digits.
            assert!(
                (values[&format!("b{k}")] - v).abs() <= 1e-5 * size,
                "{file}: `{}` is {} not {v}",
                b["name"],
                values[&format!("b{k}")]
            );
        }
        let text = run("params", file, chain, &[]);
        assert!(text.lines().next().unwrap().ends_with(&format!(
            "{} standard parameters, {} base parameters",
            standard.len(),
            base.len()
        )));
        let latex = run("params", file, chain, &["--format", "latex"]);
        assert_eq!(latex.matches("\\begin{align*}").count(), 2, "{file}: standard, then base parameters");
        assert_eq!(latex.matches("\\end{align*}").count(), 2, "{file}");
        assert_eq!(latex.matches("\\beta_{").count(), base.len(), "{file}");
    }
}

/// `stats` on a tree: each joint's parent, the branch-induced zeros counted and named, and the
/// frame functions' costs.
#[test]
fn stats_of_a_tree_count_its_zeros() {
    let json: serde_json::Value =
        serde_json::from_str(&stdout(&["stats", "tests/robots/tree14.urdf", "--json"])).unwrap();
    assert_eq!(json["parents"][1], 1, "aux2 hangs from aux1");
    assert!(json["parents"][2].is_null(), "trunk1 hangs from the base");
    // Of the 105 entries in the upper triangle of a 14-joint D, those of joints on different
    // branches, counted from the topology.
    let zeros = json["mass_matrix_zeros"].as_u64().unwrap();
    let robot = dyngen::load(&root().join("tests/robots/tree14.urdf"), "tree14.urdf").unwrap();
    let t = robot.topology();
    let expected = (0..14).flat_map(|i| (i..14).map(move |j| (i, j))).filter(|&(i, j)| !t.related(i, j)).count();
    assert_eq!(zeros as usize, expected);
    assert!(zeros > 40, "{zeros}");
    assert_eq!(json["mass_matrix_dependencies"]["1,3"], serde_json::json!([]));
    assert!(json["ops"]["frame_jacobians"]["mul"].is_u64());
    assert!(json["ops"].get("jacobian").is_none(), "no single tip on a tree");
    let text = stdout(&["stats", "tests/robots/tree14.urdf"]);
    assert!(text.contains(&format!("{zeros} of 105 entries of the upper triangle are branch-induced zeros")), "{text}");
    // The pattern as a picture: aux1's row (aux1 and aux2 on their own branch), one cell per
    // column, and no line per branch-induced zero.
    assert!(
        text.contains(
            "D pattern (x varies with q, c a nonzero constant, 0 a constant zero, . a zero of the topology):"
        ),
        "{text}"
    );
    let row = text.lines().find(|l| l.trim_start().starts_with("1 aux1")).expect("aux1's row");
    let cells: Vec<&str> = row.split_whitespace().skip(2).collect();
    assert_eq!(cells, ["c", "x", ".", ".", ".", ".", ".", ".", ".", ".", ".", ".", ".", "."], "{row}");
    let pattern_zeros = text
        .lines()
        .filter(|l| l.contains(" aux") || l.contains(" trunk") || l.contains(" l_") || l.contains(" r_"))
        .flat_map(|l| l.split_whitespace().skip(2))
        .filter(|c| *c == ".")
        .count();
    assert_eq!(pattern_zeros, 2 * zeros as usize, "both triangles");
    assert!(!text.contains("different branches)\n  d"), "{text}");
    assert!(!text.contains("d1_3:"), "{text}");
    // The operation table stays aligned with long function names: every row's `add` column
    // ends where the header's does.
    let table: Vec<&str> =
        text.lines().skip_while(|l| !l.starts_with("function")).take_while(|l| !l.is_empty()).collect();
    let end = table[0].find("add").unwrap() + 3;
    assert!(
        table
            .iter()
            .any(|l| l.starts_with("semi_implicit_euler_jacobians") || l.starts_with("forward_dynamics_derivatives"))
    );
    for row in &table[1..] {
        let name_end = row.find(' ').unwrap();
        let add_end = name_end
            + row[name_end..].find(|c: char| c != ' ').unwrap()
            + row[name_end..].trim_start().find(' ').unwrap();
        assert_eq!(add_end, end, "misaligned: {row}");
    }
}

/// `--frames a,b` names the links `frame_poses` gives, on a chain too; on a TOML file it is a
/// usage error.
#[test]
fn frames_option_names_links() {
    let text = stdout(&["emit", "robots/testarm.urdf", "--tip", "link5", "--frames", "link5,link3"]);
    assert!(text.contains("pub const FRAMES: [&str; NFRAMES] = [\"link5\", \"link3\"];"), "{}", &text[..2000]);
    assert!(text.contains("pub fn frame_jacobians(") && text.contains("pub fn jacobian("));
    let out = dyngen().args(["emit", "robots/puma560.toml", "--frames", "link3"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("--frames") && e.contains("apply to URDF files only"), "{e}");
}

/// `equations` and `params` on trees: entries of joints on different branches are exact zeros,
/// a mimic finger's mass adds to its primary's, and the parameters count every body.
#[test]
fn equations_and_params_on_trees() {
    let t = stdout(&["equations", "tests/robots/fingers.toml", "--term", "d2_4"]);
    assert!(t.trim_end().ends_with("d24 = 0"), "{t}");
    let t = stdout(&["equations", "tests/robots/fingers.toml", "--term", "d2_3"]);
    assert!(!t.trim_end().ends_with("= 0"), "{t}");
    // The Panda's two fingers, 0.015 kg each, move together along the first's coordinate.
    let t = stdout(&["equations", "robots/panda.urdf", "--term", "d8_8"]);
    assert!(t.trim_end().ends_with("d88 = 0.03"), "{t}");
    let t = stdout(&["params", "robots/panda.urdf"]);
    assert!(t.starts_with("robots/panda.urdf: 126 standard parameters"), "{t}");
}

/// `stats` shares out the inverse dynamics' operations between the Newton-Euler stages: each
/// stage of the pass does some of the work, and the shares add up to about what the emitted function
/// counts (the graph's estimate, before fma fusion; the written count differs by the odd
/// negation).
#[test]
fn stats_share_out_the_inverse_dynamics_by_stage() {
    // With rotors or friction to add to the projections (the PUMA), or none (the UR5's file and
    // the two-finger tree). The text prints the same shares: it is checked on the first file.
    let files = [("robots/puma560.toml", true), ("robots/ur5.urdf", false), ("tests/robots/fingers.toml", false)];
    for (k, (file, motors)) in files.into_iter().enumerate() {
        let json: serde_json::Value = serde_json::from_str(&stdout(&["stats", file, "--json"])).unwrap();
        let stages = json["inverse_dynamics_stages"].as_array().unwrap();
        let names: Vec<&str> = stages.iter().map(|s| s["stage"].as_str().unwrap()).collect();
        assert_eq!(
            names,
            ["kinematics", "velocities", "accelerations", "forces", "projections, rotors and friction"],
            "{file}"
        );
        let shares: Vec<u64> = stages.iter().map(|s| s["operations"].as_u64().unwrap()).collect();
        // Without rotors or friction, a projection only picks a wrench's component.
        assert!(shares[..4].iter().all(|&n| n > 0), "{file}: {shares:?}");
        assert_eq!(shares[4] > 0, motors, "{file}: {shares:?}");
        let o = &json["ops"]["inverse_dynamics"];
        assert_eq!(o["form"], "newton-euler", "{file}");
        let written: u64 =
            ["add", "sub", "mul", "div", "neg", "sin", "cos", "sqrt"].iter().map(|k| o[k].as_u64().unwrap()).sum();
        let total: u64 = shares.iter().sum();
        assert!(total.abs_diff(written) * 20 <= written, "{file}: stages {total} against {written} written");
        if k > 0 {
            continue;
        }
        let text = stdout(&["stats", file]);
        assert!(
            text.contains(&format!(
                "inverse_dynamics by Newton-Euler stage (graph operations, before fma fusion): kinematics {}, ",
                shares[0]
            )),
            "{text}"
        );
        assert!(text.contains(&format!("; total {total}\n")), "{text}");
    }
}

/// A fenced code block of the README or the guide: its file, its first line, its info string
/// and its lines.
struct Block {
    file: String,
    line: usize,
    info: String,
    body: Vec<String>,
    /// The three lines before the fence, for what the prose says of the block.
    before: String,
}

/// Every fenced block of `README.md` and `docs/guide/*.md`.
fn doc_blocks() -> Vec<Block> {
    let mut files = vec![root().join("README.md")];
    let mut guide: Vec<PathBuf> = std::fs::read_dir(root().join("docs/guide"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    guide.sort();
    files.extend(guide);
    let mut blocks = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        let name = path.strip_prefix(root()).unwrap().display().to_string();
        let mut k = 0;
        while k < lines.len() {
            if let Some(info) = lines[k].strip_prefix("```") {
                let end = k + 1 + lines[k + 1..].iter().position(|l| l.starts_with("```")).expect("a closed fence");
                let before = lines[k.saturating_sub(3)..k].join(" ");
                let body = lines[k + 1..end].iter().map(|l| l.to_string()).collect();
                blocks.push(Block { file: name.clone(), line: k + 1, info: info.to_string(), body, before });
                k = end;
            }
            k += 1;
        }
    }
    blocks
}

/// A TOML line without its comment, trimmed (no string in these files holds a `#`).
fn toml_code(line: &str) -> &str {
    line.split('#').next().unwrap().trim()
}

/// Every `sh` block's commands: `cargo run -p dyngen -- ARGS` runs as `dyngen ARGS` and must
/// succeed (an `-o` file goes to a temporary folder); any other `cargo` line names packages and
/// binaries of the workspace.
#[test]
fn guide_blocks_commands_run() {
    let out = std::env::temp_dir().join(format!("dyngen-guide-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let mut ran = 0;
    for b in doc_blocks().iter().filter(|b| b.info == "sh") {
        for line in b.body.iter().map(|l| l.split(" # ").next().unwrap().trim()).filter(|l| !l.is_empty()) {
            let at = format!("{}:{}: `{line}`", b.file, b.line);
            let words: Vec<&str> = line.split_whitespace().collect();
            assert_eq!(words[0], "cargo", "{at}: a command of the guide is a cargo command");
            if let Some(args) = line.strip_prefix("cargo run -p dyngen -- ") {
                let mut args: Vec<String> = args.split_whitespace().map(String::from).collect();
                if let Some(o) = args.iter().position(|a| a == "-o") {
                    args[o + 1] = out.join(&args[o + 1]).display().to_string();
                }
                let result = dyngen().args(&args).output().unwrap();
                assert!(result.status.success(), "{at}: {}", String::from_utf8_lossy(&result.stderr));
                ran += 1;
                continue;
            }
            let value = |flag: &str| words.iter().position(|w| *w == flag).map(|i| words[i + 1]);
            if let Some(package) = value("-p") {
                assert!(root().join(package).join("Cargo.toml").exists(), "{at}: no package `{package}`");
                if let Some(bin) = value("--bin") {
                    let file = root().join(package).join(format!("src/bin/{bin}.rs"));
                    assert!(file.exists(), "{at}: no binary `{bin}` in {package}");
                }
            } else {
                assert!(line == "cargo test --workspace", "{at}: not a command this test knows");
            }
        }
    }
    assert!(ran >= 6, "the guide's dyngen commands ran");
    std::fs::remove_dir_all(&out).ok();
}

/// Every `toml` block: Cargo lines name this workspace's crates by their folders; a robot file
/// loads (written beside a copy of `robots/`, for a TOML file over a URDF); an abridged one
/// (its prose says "`PATH`, abridged") shows lines of PATH, which loads.
#[test]
fn guide_blocks_robot_files_load() {
    let dir = std::env::temp_dir().join(format!("dyngen-guide-toml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for entry in std::fs::read_dir(root().join("robots")).unwrap() {
        let path = entry.unwrap().path();
        std::fs::copy(&path, dir.join(path.file_name().unwrap())).unwrap();
    }
    let (mut robots, mut abridged, mut cargo) = (0, 0, 0);
    for (k, b) in doc_blocks().iter().filter(|b| b.info == "toml").enumerate() {
        let at = format!("{}:{}", b.file, b.line);
        let text = b.body.join("\n") + "\n";
        let value: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{at}: not TOML: {e}"));
        if value.contains_key("dependencies") || value.contains_key("build-dependencies") {
            for (crate_name, spec) in value.values().filter_map(|t| t.as_table()).flatten() {
                assert!(["dyngen", "dyngen-macros"].contains(&crate_name.as_str()), "{at}: {crate_name}");
                if let Some(path) = spec.get("path").and_then(|p| p.as_str()) {
                    assert!(path.ends_with(&format!("/{crate_name}")), "{at}: {crate_name} at {path}");
                    assert!(root().join(crate_name).join("Cargo.toml").exists());
                }
            }
            cargo += 1;
        } else if b.before.contains(", abridged)") {
            let start = b.before.rfind("(`").expect("the abridged file's path") + 2;
            let path = &b.before[start..start + b.before[start..].find('`').unwrap()];
            let full = std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{at}: {path}: {e}"));
            let lines: std::collections::HashSet<&str> = full.lines().map(toml_code).collect();
            for line in b.body.iter().map(|l| toml_code(l)).filter(|l| !l.is_empty()) {
                assert!(lines.contains(line), "{at}: `{line}` is not a line of {path}");
            }
            dyngen::load(&root().join(path), path).unwrap_or_else(|e| panic!("{at}: {path}: {e}"));
            abridged += 1;
        } else {
            let name = format!("block{k}.toml");
            std::fs::write(dir.join(&name), &text).unwrap();
            dyngen::load(&dir.join(&name), &name)
                .unwrap_or_else(|e| panic!("{at}: the robot file does not load:\n{e}"));
            robots += 1;
        }
    }
    assert!(
        robots >= 3 && abridged >= 2 && cargo >= 3,
        "{robots} robot files, {abridged} abridged, {cargo} Cargo blocks"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Every `rust` block is a doctest of the test crate (`tests/src/lib.rs` includes each file
/// that has one), and the two that cannot run there are what they say: the API list
/// (`the_guide_lists_the_table_of_outputs`) and the `include!` of a build script's output,
/// which the demo crate has.
#[test]
fn guide_blocks_rust_are_doctests() {
    let lib = std::fs::read_to_string(root().join("tests/src/lib.rs")).unwrap();
    let demo = std::fs::read_to_string(root().join("generated-demo/src/main.rs")).unwrap();
    for b in doc_blocks().iter().filter(|b| b.info.starts_with("rust")) {
        let at = format!("{}:{}", b.file, b.line);
        assert!(lib.contains(&format!("include_str!(\"../../{}\")", b.file)), "{at}: not a doctest");
        if b.info == "rust,ignore" {
            let api = b.body[0].starts_with("pub const DOF");
            let include = b.body.iter().any(|l| l.trim() == "include!(concat!(env!(\"OUT_DIR\"), \"/stanford.rs\"));");
            assert!(
                api || (include && demo.contains("include!(concat!(env!(\"OUT_DIR\"), \"/stanford.rs\"))")),
                "{at}"
            );
        } else {
            assert!(["rust", "rust,no_run"].contains(&b.info.as_str()), "{at}: {}", b.info);
        }
    }
}

/// The robots the report is tried on: a DH chain, a fixed-base hand and a floating quadruped.
const REPORTED: [&[&str]; 3] = [
    &["robots/puma560.toml"],
    &["tests/robots/allegro_right_hand.urdf"],
    &["tests/robots/solo12.urdf", "--floating-base"],
];

/// `dyngen report`'s page for `args`.
fn report(args: &[&str]) -> String {
    let mut all = vec!["report"];
    all.extend_from_slice(args);
    stdout(&all)
}

/// The text a reader sees outside the equations: the page without its `<math>` elements and
/// without tags.
fn visible_outside_math(page: &str) -> String {
    let mut out = String::new();
    let mut rest = page;
    while let Some(i) = rest.find("<math") {
        out += &rest[..i];
        rest = &rest[i + rest[i..].find("</math>").expect("a closed <math>") + "</math>".len()..];
    }
    out += rest;
    let mut text = String::new();
    let mut in_tag = false;
    for c in out.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            c if !in_tag => text.push(c),
            _ => {}
        }
    }
    text
}

/// The report is one page that fetches nothing and runs no script: the tree and D's pattern as
/// SVG (every joint and frame named), the checks, the operation counts and the closed forms as
/// MathML, no LaTeX left in the text, long entries in sub-terms; the same bytes every time.
#[test]
fn report_is_one_self_contained_page() {
    for args in REPORTED {
        let page = report(args);
        let file = args[0];
        assert!(page.starts_with("<!DOCTYPE html>") && page.ends_with("</html>\n"), "{file}");
        assert_eq!(page.matches("<svg ").count(), 2, "{file}: the tree and the pattern");
        assert!(!page.contains("<script") && !page.contains("src=") && !page.contains("href=\"http"), "{file}");
        let robot = dyngen::load_with(
            &root().join(file),
            file,
            &dyngen::UrdfOptions { floating_base: args.len() > 1, ..Default::default() },
        )
        .unwrap();
        for j in &robot.joints {
            assert!(page.contains(&format!(". {}</text>", j.name)), "{file}: joint {} in the tree", j.name);
        }
        for f in &robot.frames {
            assert!(page.contains(&format!(">{}</text>", f.name)), "{file}: frame {}", f.name);
        }
        assert!(page.contains("<pre class=\"checks\">") && page.contains(": valid\n"), "{file}");
        assert!(page.contains("<td><code>mass_matrix</code></td>"), "{file}");
        let n = robot.dof() + if args.len() > 1 { 6 } else { 0 };
        assert!(page.matches("<rect ").count() >= n * n, "{file}: the pattern's cells");
        assert!(page.matches("<math").count() > 20, "{file}: typeset equations");
        let text = visible_outside_math(&page);
        for latex in ["\\frac", "\\cos", "\\sin", "_{", "^{", "\\,"] {
            assert!(!text.contains(latex), "{file}: `{latex}` outside the equations");
        }
        assert_eq!(report(args), page, "{file}: the same bytes");
    }
    // The Allegro's long entries are in sub-terms (d_{1,1}^{[a]}), and a floating base's page
    // says what it prints.
    assert!(report(REPORTED[1]).contains("<mo>[</mo><mi>a</mi><mo>]</mo>"));
    assert!(report(REPORTED[2]).contains("the joints' block of M(q), which is the fixed-base D of the same tree"));
}

/// The report in headless Chromium (Debian's `chromium`, which .ci/run installs), as a reader
/// opens it: a probe script added to a copy of the page records any script error and what the
/// browser laid out, and the test asserts that there is no error, that every `<math>` element
/// is laid out with a size (typeset, not raw), and that no LaTeX is in the visible text. It also
/// takes a screenshot of each page; with DYNGEN_BLESS=1 the Allegro's becomes the README's
/// `docs/report.png`.
#[test]
#[ignore = "needs chromium; .ci/run installs it and runs this"]
fn report_renders_in_chromium() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("report");
    std::fs::create_dir_all(&dir).unwrap();
    const PROBE: &str = "<script>\nconst errors = [];\nwindow.addEventListener('error', e => errors.push(String(e.message)));\nwindow.addEventListener('load', () => {\n  const maths = [...document.querySelectorAll('math')];\n  const laid = maths.filter(m => { const r = m.getBoundingClientRect(); return r.width > 0 && r.height > 0; }).length;\n  const text = document.body.innerText;\n  const raw = ['\\\\frac', '\\\\cos', '\\\\sin', '_{', '^{'].filter(t => text.includes(t));\n  const out = document.createElement('pre');\n  out.id = 'verdict';\n  out.textContent = JSON.stringify({errors, maths: maths.length, laid, raw});\n  document.body.appendChild(out);\n});\n</script>\n";
    for (k, args) in REPORTED.iter().enumerate() {
        let page = report(args);
        let html = dir.join(format!("report{k}.html"));
        // Every <details> open, so that every equation is laid out.
        let probed = page.replace("<details>", "<details open>").replace("</body>", &format!("{PROBE}</body>"));
        std::fs::write(&html, probed).unwrap();
        let url = format!("file://{}", html.display());
        let chromium = |extra: &[&str]| {
            let mut cmd = Command::new("chromium");
            cmd.args(["--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars"]).args(extra).arg(&url);
            cmd.output().expect("chromium runs (apt-get install chromium)")
        };
        let out = chromium(&["--virtual-time-budget=10000", "--dump-dom"]);
        let dom = String::from_utf8_lossy(&out.stdout);
        let verdict = dom.split("<pre id=\"verdict\">").nth(1).and_then(|v| v.split("</pre>").next());
        let verdict: serde_json::Value =
            serde_json::from_str(&verdict.expect("the probe ran").replace("&quot;", "\"")).unwrap();
        assert_eq!(verdict["errors"], serde_json::json!([]), "{args:?}: script errors");
        assert_eq!(verdict["raw"], serde_json::json!([]), "{args:?}: LaTeX in the visible text");
        let maths = verdict["maths"].as_u64().unwrap();
        assert!(maths > 20 && verdict["laid"].as_u64() == Some(maths), "{args:?}: {verdict}");
        // The screenshot, of the page as it is.
        std::fs::write(&html, &page).unwrap();
        let png = dir.join(format!("report{k}.png"));
        let shot = format!("--screenshot={}", png.display());
        let out = chromium(&["--window-size=1280,1800", &shot]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let bytes = std::fs::read(&png).unwrap();
        assert!(
            bytes.starts_with(b"\x89PNG") && bytes.len() > 20_000,
            "{args:?}: a screenshot of {} bytes",
            bytes.len()
        );
        if k == 1 && std::env::var_os("DYNGEN_BLESS").is_some() {
            std::fs::copy(&png, root().join("docs/report.png")).unwrap();
        }
    }
}
