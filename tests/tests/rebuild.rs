//! Every file a robot is read from is tracked: a crate whose TOML robot takes its data from a
//! URDF is rebuilt when the URDF changes, through the macro and through the build script.
//!
//! The test writes two such crates into the target folder, one for each path (in one crate a
//! rerun build script would recompile the crate and hide an untracked macro input), runs them
//! with cargo, edits the URDF's link mass, runs them again, and reads the new mass matrix.

use std::path::{Path, PathBuf};
use std::process::Command;

const URDF: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
"#;

const TOML: &str = r#"name = "arm-motor"
urdf = "arm.urdf"

[[joints]]
name = "shoulder"
actuator = { rotor_inertia = 1e-4, gear_ratio = 10 }
"#;

const BY_MACRO: &str = r#"mod arm {
    dyngen_macros::dynamics!("../robots/arm.toml");
}
fn main() {
    println!("{:?}", arm::mass_matrix(&[0.0])[0][0]);
}
"#;

const BY_BUILDER: &str = r#"mod arm {
    include!(concat!(env!("OUT_DIR"), "/arm.rs"));
}
fn main() {
    println!("{:?}", arm::mass_matrix(&[0.0])[0][0]);
}
"#;

const BUILD: &str = r#"fn main() {
    if let Err(e) = dyngen::Builder::new().robot("../robots/arm.toml").compile() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
"#;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// The rebuild test's target folder, which the user-crate test shares: the same dependencies,
/// built once.
fn shared_target() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("rebuild").join("target")
}

/// Runs cargo with `args` in the workspace `dir`, building into the shared target folder.
fn cargo(dir: &Path, args: &[&str]) -> std::process::Output {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    Command::new(cargo)
        .args(args)
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", shared_target())
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs")
}

/// A writer of files below `dir`, making their folders.
fn writer(dir: &Path) -> impl Fn(&str, &str) + '_ {
    move |path, text| {
        let path = dir.join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
}

/// Runs one crate of the workspace and returns the D11 it prints.
fn run(dir: &Path, package: &str) -> f64 {
    let out = cargo(dir, &["run", "-q", "--offline", "-p", package]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    stdout.trim().parse().unwrap()
}

#[test]
fn editing_the_urdf_behind_a_toml_file_rebuilds_both_paths() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("rebuild");
    let ws = workspace();
    let write = writer(&dir);
    write("Cargo.toml", "[workspace]\nmembers = [\"by_macro\", \"by_builder\"]\nresolver = \"3\"\n");
    let package = |name: &str| format!("[package]\nname = \"{name}\"\nversion = \"0.1.0\"\nedition = \"2024\"\n");
    let macros = format!("dyngen-macros = {{ path = {:?} }}\n", ws.join("dyngen-macros"));
    let dyngen =
        format!("dyngen = {{ path = {:?}, default-features = false, features = [\"urdf\"] }}\n", ws.join("dyngen"));
    write("by_macro/Cargo.toml", &format!("{}\n[dependencies]\n{macros}", package("by_macro")));
    write("by_macro/src/main.rs", BY_MACRO);
    write("by_builder/Cargo.toml", &format!("{}\n[build-dependencies]\n{dyngen}", package("by_builder")));
    write("by_builder/build.rs", BUILD);
    write("by_builder/src/main.rs", BY_BUILDER);
    write("robots/arm.toml", TOML);
    write("robots/arm.urdf", URDF);
    // The workspace's lock file pins the same dependency versions, and --offline needs no index.
    std::fs::copy(ws.join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();

    // D11 = Iyy + m 0.2^2 + N^2 J_m.
    let expect = 0.02 + 2.0 * 0.04 + 100.0 * 1e-4;
    for package in ["by_macro", "by_builder"] {
        let d11 = run(&dir, package);
        assert!((d11 - expect).abs() < 1e-12, "{package}: {d11}");
    }

    // An edit elsewhere in the crate: the macro's expansion comes from its cache, unwritten
    // (the same entry, the same time), with the same module.
    let entries = || -> Vec<(PathBuf, std::time::SystemTime)> {
        let build = shared_target().join("debug").join("build");
        let mut all: Vec<_> = std::fs::read_dir(build)
            .unwrap()
            .flatten()
            .filter(|d| d.file_name().to_string_lossy().starts_with("dyngen-"))
            .filter_map(|d| std::fs::read_dir(d.path().join("out").join("macro-cache")).ok())
            .flatten()
            .flatten()
            // by_macro's, whose key names its folder (the user-crate test shares the folder).
            .filter(|e| std::fs::read_to_string(e.path()).is_ok_and(|t| t.contains("by_macro")))
            .map(|e| (e.path(), e.metadata().unwrap().modified().unwrap()))
            .collect();
        all.sort();
        all
    };
    let cached = entries();
    assert_eq!(cached.len(), 1, "by_macro's expansion cached: {cached:?}");
    std::thread::sleep(std::time::Duration::from_millis(50));
    write("by_macro/src/main.rs", &format!("{BY_MACRO}// An edit elsewhere.\n"));
    let d11 = run(&dir, "by_macro");
    assert!((d11 - expect).abs() < 1e-12, "by_macro from the cache: {d11}");
    assert_eq!(entries(), cached, "the cached expansion was served, not written again");

    // Only the URDF changes: 3 kg instead of 2 adds 0.04 to D11 on both paths.
    std::thread::sleep(std::time::Duration::from_millis(50));
    write("robots/arm.urdf", &URDF.replace("value=\"2.0\"", "value=\"3.0\""));
    let expect = expect + 0.04;
    let d11 = run(&dir, "by_macro");
    assert!((d11 - expect).abs() < 1e-12, "the macro's module was not rebuilt: {d11}");
    let d11 = run(&dir, "by_builder");
    assert!((d11 - expect).abs() < 1e-12, "the build script did not rerun: {d11}");
}

/// The README's "In your crate", tried as a new user would: a crate outside the
/// workspace with the README's own dependency lines (its `../dyngen/` clone standing for this
/// workspace), by both routes, on a URDF robot. Both must pass
/// `cargo clippy -- -D warnings -W clippy::pedantic`: the macro's module because lints do not
/// look into macro expansions, the Builder's file because each of its items allows them.
#[test]
fn readme_dependency_lines_build_lint_clean_outside_the_workspace() {
    let ws = workspace();
    let readme = std::fs::read_to_string(ws.join("README.md")).unwrap();
    let section = &readme[readme.find("## In your crate").expect("the README's section")..];
    let section = &section[..3 + section[3..].find("\n## ").unwrap()];
    let blocks: Vec<&str> = section.split("```toml\n").skip(1).map(|b| &b[..b.find("```").unwrap()]).collect();
    let (macro_lines, builder_lines) = (blocks[0], blocks[1]);
    assert!(macro_lines.contains("[dependencies]") && macro_lines.contains("dyngen-macros"), "{macro_lines}");
    assert!(builder_lines.contains("[build-dependencies]") && builder_lines.contains("default-features = false"));
    let here = |lines: &str| lines.replace("\"../dyngen/", &format!("\"{}/", ws.display()));
    // The build script as the README writes it, with this crate's robot.
    let readme_build = &readme[readme.find("// build.rs\n").unwrap() + "// build.rs\n".len()..];
    let build = readme_build[..readme_build.find("```").unwrap()].replace("robots/stanford.toml", "../robots/arm.urdf");

    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("user-crate");
    let write = writer(&dir);
    write("Cargo.toml", "[workspace]\nmembers = [\"user_macro\", \"user_builder\"]\nresolver = \"3\"\n");
    let package = |name: &str| format!("[package]\nname = \"{name}\"\nversion = \"0.1.0\"\nedition = \"2024\"\n\n");
    write("user_macro/Cargo.toml", &(package("user_macro") + &here(macro_lines)));
    write(
        "user_macro/src/main.rs",
        "mod arm {\n    dyngen_macros::dynamics!(\"../robots/arm.urdf\");\n}\n\nfn main() {\n    println!(\"{}\", arm::mass_matrix(&[0.0])[0][0]);\n}\n",
    );
    write("user_builder/Cargo.toml", &(package("user_builder") + &here(builder_lines)));
    write("user_builder/build.rs", &build);
    write(
        "user_builder/src/main.rs",
        "mod arm {\n    include!(concat!(env!(\"OUT_DIR\"), \"/arm.rs\"));\n}\n\nfn main() {\n    println!(\"{}\", arm::mass_matrix(&[0.0])[0][0]);\n}\n",
    );
    write("robots/arm.urdf", URDF);
    std::fs::copy(ws.join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
    let out =
        cargo(&dir, &["clippy", "-q", "--offline", "--workspace", "--", "-D", "warnings", "-W", "clippy::pedantic"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(!stderr.contains("warning"), "{stderr}");

    // A robot with something to warn about (a parameter it never uses): both routes pass the
    // warning on to the build, located, the build script as `cargo:warning`, the macro as a
    // deprecation at the path literal.
    let pendulum = std::fs::read_to_string(ws.join("robots/pendulum.toml")).unwrap();
    let warned = pendulum.replace("g = 9.81    # m/s^2", "g = 9.81    # m/s^2\nspare = 3");
    let line = warned.lines().position(|l| l.starts_with("spare")).unwrap() + 1;
    write("robots/warned.toml", &warned);
    let main = |module: &str| {
        format!("mod pendulum {{\n    {module}\n}}\n\nfn main() {{\n    println!(\"{{}}\", pendulum::DOF);\n}}\n")
    };
    write("user_macro/src/main.rs", &main("dyngen_macros::dynamics!(\"../robots/warned.toml\");"));
    write("user_builder/build.rs", &build.replace("../robots/arm.urdf", "../robots/warned.toml"));
    write("user_builder/src/main.rs", &main("include!(concat!(env!(\"OUT_DIR\"), \"/warned.rs\"));"));
    let out = cargo(&dir, &["build", "--offline", "--workspace"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let located = format!("../robots/warned.toml:{line}:1: warning: parameter `spare` is never used");
    assert!(stderr.contains(&format!("warning: user_builder@0.1.0: {located}")), "{stderr}");
    assert!(stderr.contains("use of deprecated constant") && stderr.matches(&located).count() == 2, "{stderr}");
    assert!(stderr.contains("user_macro/src/main.rs:2:30"), "the macro's warning is at the path literal: {stderr}");
    // Rebuilt for an edit elsewhere, the macro's module comes from its cache, the warning with it.
    write("user_macro/src/main.rs", &(main("dyngen_macros::dynamics!(\"../robots/warned.toml\");") + "// An edit.\n"));
    let out = cargo(&dir, &["build", "--offline", "-p", "user_macro"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains(&located) && stderr.contains("user_macro/src/main.rs:2:30"), "from the cache: {stderr}");
}
