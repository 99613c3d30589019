//! The `dyngen` command: check a robot file, emit its module, print its equations, count
//! its operations.
//!
//! Exit status: 0 on success, 1 for an invalid robot file, 2 for usage or I/O errors.

// Index loops mirror the subscripts of d_ij.
#![allow(clippy::needless_range_loop)]

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[path = "dyngen/report.rs"]
mod report;

use clap::{Parser, Subcommand, ValueEnum};
use dyngen::emit::text::{self, Format};
use dyngen::robot::JointKind;
use dyngen::{Lanes, Model, Options, Robot, Scalar};

#[derive(Parser)]
#[command(
    name = "dyngen",
    version,
    about = "Closed-form Lagrange-Euler robot dynamics: check, emit, equations, params, stats, report"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Where a URDF chain starts and ends (URDF files only).
#[derive(clap::Args)]
struct Chain {
    /// URDF and MJCF only: the link the chain ends at.
    #[arg(long)]
    tip: Option<String>,
    /// URDF and MJCF only: the link the chain starts from (the root by default).
    #[arg(long)]
    base: Option<String>,
    /// URDF and MJCF only: fixed-transform entries this close to an exact value snap to it (default
    /// 1e-9, with a warning when a constant moves by more than 1e-12; a tolerance given here
    /// is quiet).
    #[arg(long)]
    snap_tolerance: Option<f64>,
    /// URDF and MJCF only: gravity in the base frame, `x,y,z` in m/s^2 (default 0,0,-9.81).
    #[arg(long, value_parser = parse_gravity, allow_hyphen_values = true)]
    gravity: Option<[f64; 3]>,
    /// URDF and MJCF only: report physically inconsistent inertias, and a singular D(q) (a joint that
    /// moves no mass), as warnings: the default for a URDF, which is taken as it is.
    #[arg(long, conflicts_with = "strict_physical_consistency")]
    relax_physical_consistency: bool,
    /// URDF and MJCF only: report physically inconsistent inertias, and a singular D(q), as errors
    /// (the macro's `physical_consistency = "error"`).
    #[arg(long)]
    strict_physical_consistency: bool,
    /// URDF and MJCF only: the links `frame_poses` and `frame_jacobians` give, `a,b,c` (a tree's leaves
    /// by default).
    #[arg(long, value_delimiter = ',')]
    frames: Option<Vec<String>>,
    /// URDF and MJCF only: the frames whose contacts are surfaces' (Pinocchio's CONTACT_6D: the frame's
    /// whole motion held), `a,b`, each one of the frames; the others are points.
    #[arg(long, value_delimiter = ',')]
    surface_contacts: Vec<String>,
    /// URDF and MJCF only: model `<mimic>` joints as independent joints instead of coupling them.
    #[arg(long)]
    mimic_independent: bool,
    /// URDF and MJCF only: leave the joints' `<dynamics damping friction>` out of the model.
    #[arg(long)]
    no_friction: bool,
    /// Coulomb friction's smooth form, c tanh(qd / S), with the velocity scale S in rad/s (m/s
    /// for a prismatic joint), in place of the sign form: for explicit integrators.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    smooth_coulomb: Option<f64>,
    /// The base floats (Pinocchio's free flyer): q = [x, y, z, qx, qy, qz, qw, joints], the
    /// velocities [v, w, joints] in the base frame. A URDF hung from a `world` link by a
    /// `floating` joint, and a TOML file with `floating_base = true`, float without it.
    #[arg(long)]
    floating_base: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a robot file and print a summary.
    Check {
        /// The robot file (.toml, .urdf, or .xml for MJCF).
        file: PathBuf,
        #[command(flatten)]
        chain: Chain,
    },
    /// Print the generated module, byte for byte what the macro and dyngen::Builder produce.
    Emit {
        /// The robot file (.toml, .urdf, or .xml for MJCF).
        file: PathBuf,
        /// Write to this file instead of standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Also emit the nalgebra-typed `na` submodule.
        #[arg(long)]
        nalgebra: bool,
        /// Leave out the identification items (parameter constants, regressors, base
        /// parameters, the `_with` functions, `add_payload`).
        #[arg(long)]
        no_identification: bool,
        /// Leave out the derivatives (inverse_dynamics_derivatives, forward_dynamics_derivatives,
        /// mass_matrix_inverse, semi_implicit_euler_jacobians).
        #[arg(long)]
        no_derivatives: bool,
        /// Also emit the contact dynamics' derivatives (contact_dynamics_derivatives, its
        /// stabilised form and impulse_dynamics_derivatives, with the frame and inverse dynamics
        /// derivatives they are built on).
        #[arg(long)]
        contact_derivatives: bool,
        /// Use core only: for `#![no_std]` crates.
        #[arg(long)]
        no_std: bool,
        /// The floating-point type of every function.
        #[arg(long, value_enum, default_value = "f64")]
        scalar: ScalarArg,
        /// Also emit a `batch` submodule over this many states at once (4 or 8).
        #[arg(long, value_parser = parse_lanes)]
        lanes: Option<Lanes>,
        /// Compute every statement in scalars: no two-lane pairs over mirrored limbs, and no
        /// `unsafe` (for crates under `#![forbid(unsafe_code)]`).
        #[arg(long)]
        no_mirror_lanes: bool,
        #[command(flatten)]
        chain: Chain,
    },
    /// Print the closed forms, indexed from 1: d_ij, c_kij, C_kj, h_i, G_i, b_i, tau_i, K, P, V_i.
    Equations {
        /// The robot file (.toml, .urdf, or .xml for MJCF).
        file: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FormatArg::Text)]
        format: FormatArg,
        /// Only these entries, e.g. `--term d12 G3 c112 tau1`.
        #[arg(long, num_args = 1..)]
        term: Vec<String>,
        /// Significant digits of constants.
        #[arg(long, default_value_t = 6, value_parser = clap::value_parser!(u8).range(1..=17))]
        precision: u8,
        /// Keep the file's named parameters as symbols (DH files with a [parameters] table).
        #[arg(long)]
        symbolic: bool,
        /// Print each link's pseudo-inertia J_i = ∫ r r^T dm (in its link frame) instead of
        /// the equations of motion; `--term J2` prints one link's.
        #[arg(long, conflicts_with = "term")]
        pseudo_inertia: bool,
        /// Print the recursive Newton-Euler algorithm instead, as the lectures write it: the
        /// outward pass (w, wd, vd, vdc, F, N of each body), the inward pass (f, n), then tau.
        #[arg(long, conflicts_with_all = ["term", "pseudo_inertia"])]
        newton_euler: bool,
        #[command(flatten)]
        chain: Chain,
    },
    /// The standard inertial and actuator parameters with their values, then the base
    /// parameters: the combinations the joint torques determine, as identification estimates them.
    Params {
        /// The robot file (.toml, .urdf, or .xml for MJCF).
        file: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FormatArg::Text)]
        format: FormatArg,
        /// Print JSON instead of text.
        #[arg(long, conflicts_with = "format")]
        json: bool,
        #[command(flatten)]
        chain: Chain,
    },
    /// Operation counts per function, generation time per stage, and the joints each d_ij depends on.
    Stats {
        /// The robot file (.toml, .urdf, or .xml for MJCF).
        file: PathBuf,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        chain: Chain,
    },
    /// One self-contained HTML page about the robot: the kinematic tree, D's pattern, the
    /// checks, the operation counts and every closed form, typeset (MathML, no script).
    Report {
        /// The robot file (.toml, .urdf, or .xml for MJCF).
        file: PathBuf,
        /// Write to this file instead of standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
        #[command(flatten)]
        chain: Chain,
    },
}

/// `--scalar`.
#[derive(Clone, Copy, ValueEnum)]
enum ScalarArg {
    F64,
    F32,
}

/// `--lanes`: 4 or 8.
fn parse_lanes(text: &str) -> Result<Lanes, String> {
    text.parse::<u64>().ok().and_then(Lanes::new).ok_or_else(|| format!("`{text}` lanes: a batch has 4 or 8"))
}

#[derive(Clone, Copy, ValueEnum)]
enum FormatArg {
    Text,
    Latex,
}

/// `x,y,z`: three finite numbers.
fn parse_gravity(text: &str) -> Result<[f64; 3], String> {
    let values: Vec<f64> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| format!("`{text}` is not three numbers x,y,z"))?;
    values.try_into().map_err(|_| format!("`{text}` is not three numbers x,y,z"))
}

/// A failure and the exit status it maps to.
enum Failure {
    Usage(String),
    Invalid(dyngen::Error),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(text) => {
            // A reader that stops early (`dyngen equations .. | head`) closes the pipe: that is
            // not an error worth a message, and never a panic.
            match std::io::stdout().lock().write_all(text.as_bytes()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("dyngen: cannot write the output: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Err(Failure::Usage(msg)) => {
            eprintln!("dyngen: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Invalid(e)) => {
            eprintln!("{e}");
            ExitCode::from(1)
        }
    }
}

fn load(file: &Path, chain: &Chain) -> Result<(Robot, f64), Failure> {
    let display = file.to_string_lossy().into_owned();
    let src = std::fs::read_to_string(file).map_err(|e| Failure::Usage(format!("cannot read `{display}`: {e}")))?;
    let is_urdf = file.extension().is_some_and(|e| e == "urdf");
    if !is_urdf
        && (chain.tip.is_some()
            || chain.base.is_some()
            || chain.gravity.is_some()
            || chain.snap_tolerance.is_some()
            || chain.relax_physical_consistency
            || chain.strict_physical_consistency
            || chain.frames.is_some()
            || !chain.surface_contacts.is_empty()
            || chain.mimic_independent
            || chain.no_friction)
    {
        return Err(Failure::Usage(
            "--tip, --base, --gravity, --snap-tolerance, --relax-physical-consistency, --strict-physical-consistency, --frames, --surface-contacts, --mimic-independent and --no-friction apply to URDF files only (a TOML file sets them itself)".into(),
        ));
    }
    if chain.snap_tolerance.is_some_and(|t| !(0.0..dyngen::robot::MAX_SNAP_TOLERANCE).contains(&t)) {
        let max = dyngen::robot::MAX_SNAP_TOLERANCE;
        return Err(Failure::Usage(format!("--snap-tolerance must be in [0, {max:e})")));
    }
    let defaults = dyngen::UrdfOptions::default();
    let options = dyngen::UrdfOptions {
        tip: chain.tip.clone(),
        base: chain.base.clone(),
        gravity: chain.gravity.unwrap_or(defaults.gravity),
        snap_tolerance: chain.snap_tolerance,
        strict_consistency: chain.strict_physical_consistency,
        frames: chain.frames.clone(),
        surface_contacts: chain.surface_contacts.clone(),
        mimic_independent: chain.mimic_independent,
        joint_friction: !chain.no_friction,
        floating_base: chain.floating_base,
    };
    let t0 = Instant::now();
    let dir = file.parent().unwrap_or(Path::new("."));
    let mut robot = dyngen::parse_in(&src, &display, dir, &options).map_err(Failure::Invalid)?;
    if let Some(scale) = chain.smooth_coulomb {
        dyngen::robot::check_smooth_coulomb(scale).map_err(|m| Failure::Usage(format!("--smooth-coulomb: {m}")))?;
        robot.smooth_coulomb = Some(scale);
    }
    Ok((robot, t0.elapsed().as_secs_f64() * 1e3))
}

/// A command that does not take a floating base yet says so.
fn fixed_base(robot: &Robot, command: &str) -> Result<(), Failure> {
    if robot.floating_base {
        return Err(Failure::Usage(format!(
            "`dyngen {command}` works on fixed bases so far, and `{}` floats (a floating joint from `world`, a TOML file's `floating_base = true`, or --floating-base); `check`, `emit`, `params` and `stats` take it",
            robot.source
        )));
    }
    Ok(())
}

/// The text for standard output: `text` itself, or nothing once it is written to `output`.
fn write_out(output: Option<&Path>, text: String) -> Result<String, Failure> {
    match output {
        Some(path) => std::fs::write(path, text)
            .map(|()| String::new())
            .map_err(|e| Failure::Usage(format!("cannot write `{}`: {e}", path.display()))),
        None => Ok(text),
    }
}

/// Runs a command; the text it returns goes to standard output.
fn run(command: Command) -> Result<String, Failure> {
    match command {
        Command::Report { file, output, chain } => {
            let (mut robot, _) = load(&file, &chain)?;
            let mut model = Model::of(&robot);
            let singular = model.check_regular().map_err(Failure::Invalid)?;
            robot.warnings.extend(singular);
            let page = report::page(&robot, &mut model, &summary(&robot)).map_err(Failure::Usage)?;
            write_out(output.as_deref(), page)
        }
        Command::Check { file, chain } => {
            let (mut robot, _) = load(&file, &chain)?;
            let singular = Model::of(&robot).check_regular().map_err(Failure::Invalid)?;
            robot.warnings.extend(singular);
            Ok(summary(&robot))
        }
        Command::Emit {
            file,
            output,
            nalgebra,
            no_identification,
            no_derivatives,
            contact_derivatives,
            no_std,
            scalar,
            lanes,
            no_mirror_lanes,
            chain,
        } => {
            let (robot, _) = load(&file, &chain)?;
            let scalar = match scalar {
                ScalarArg::F64 => Scalar::F64,
                ScalarArg::F32 => Scalar::F32,
            };
            let options = Options {
                nalgebra,
                identification: !no_identification,
                derivatives: !no_derivatives,
                contact_derivatives,
                std: !no_std,
                scalar,
                lanes,
                mirror_lanes: !no_mirror_lanes,
                // Set on the robot by `load`.
                smooth_coulomb: None,
            };
            let text = dyngen::generate_file(&robot, &options).map_err(Failure::Invalid)?;
            write_out(output.as_deref(), text)
        }
        Command::Equations { file, format, term, precision, symbolic, pseudo_inertia, newton_euler, chain } => {
            let (robot, _) = load(&file, &chain)?;
            fixed_base(&robot, "equations")?;
            let mut model = if symbolic {
                if robot.convention.is_none() {
                    // A URDF, or a TOML file over one: numbers without names.
                    return Err(Failure::Usage(format!(
                        "--symbolic keeps the named parameters of a DH table as symbols, and `{}` is a URDF (or built on one), whose numbers have no names: write the arm as a DH table in TOML with a [parameters] table (see the README's \"In symbols\"), or leave out --symbolic for the equations in numbers",
                        file.display()
                    )));
                }
                if robot.parameters.is_empty() {
                    return Err(Failure::Usage(format!(
                        "--symbolic keeps a file's named parameters as symbols, and `{}` names none: add a [parameters] table",
                        file.display()
                    )));
                }
                Model::symbolic(&robot).ok_or_else(|| Failure::Usage("--symbolic applies to DH files".into()))?
            } else {
                Model::new(&robot)
            };
            let format = match format {
                FormatArg::Text => Format::Text,
                FormatArg::Latex => Format::Latex,
            };
            if newton_euler {
                return text::render_newton_euler(&mut model, format, precision as usize).map_err(Failure::Usage);
            }
            let listing = if pseudo_inertia { text::Listing::PseudoInertia } else { text::Listing::Dynamics };
            text::render_listing(&mut model, &term, format, precision as usize, listing).map_err(Failure::Usage)
        }
        Command::Params { file, format, json, chain } => {
            let (robot, _) = load(&file, &chain)?;
            let mut model = Model::of(&robot);
            model.check_regular().map_err(Failure::Invalid)?;
            let format = match format {
                FormatArg::Text => Format::Text,
                FormatArg::Latex => Format::Latex,
            };
            Ok(params(&mut model, format, json))
        }
        Command::Stats { file, json, chain } => {
            let (robot, parse_ms) = load(&file, &chain)?;
            let t0 = Instant::now();
            let mut model = Model::of(&robot);
            dyngen::emit::derive(&mut model, &Options::default());
            let t1 = Instant::now();
            let module = dyngen::emit::module(&mut model, &Options::default());
            let t2 = Instant::now();
            let text = dyngen::emit::format_file(&robot.source, &module.tokens);
            let t3 = Instant::now();
            let ms = |a: Instant, b: Instant| (b - a).as_secs_f64() * 1e3;
            let times = [("parse", parse_ms), ("model", ms(t0, t1)), ("emit", ms(t1, t2)), ("format", ms(t2, t3))];
            let floating = model.is_floating();
            // The Newton-Euler pass split by stage is the fixed base's.
            let stages = (!floating).then(|| dyngen::emit::inverse_dynamics_stages(&mut model));
            let deps = model.mass_matrix_dependencies(text::EXPANSION_CAP);
            // D's coordinates: on a floating base the base's six velocities, then the joints.
            let n = model.dof;
            let base = n - robot.dof();
            // Branch-induced zeros: d_ij of joints on different branches (none on a chain, and
            // none in a floating base's rows, whose axes support every joint).
            let topology = robot.topology();
            let related = |i: usize, j: usize| i < base || j < base || topology.related(i - base, j - base);
            let zeros = (0..n).flat_map(|i| (i..n).map(move |j| (i, j))).filter(|&(i, j)| !related(i, j)).count();
            let describe = |i: usize, j: usize, js: &[usize]| -> String {
                if !related(i, j) {
                    "zero (different branches)".into()
                } else if js.is_empty() {
                    "constant".into()
                } else {
                    js.iter().map(|k| format!("q{k}")).collect::<Vec<_>>().join(" ")
                }
            };
            let mut out = String::new();
            let joints =
                |mask: u128| (0..robot.dof()).filter(|k| mask & (1 << k) != 0).map(|k| k + 1).collect::<Vec<_>>();
            if json {
                let ops: serde_json::Map<String, serde_json::Value> = module
                    .stats
                    .iter()
                    .map(|s| {
                        let o = s.ops;
                        let v = serde_json::json!({"add": o.add, "sub": o.sub, "mul": o.mul, "div": o.div, "neg": o.neg, "sin": o.sin, "cos": o.cos, "sqrt": o.sqrt, "fma": o.fma, "paired": s.paired, "form": s.form});
                        (s.name.to_string(), v)
                    })
                    .collect();
                let mut dep_map = serde_json::Map::new();
                for i in 0..n {
                    for j in i..n {
                        dep_map.insert(format!("{},{}", i + 1, j + 1), serde_json::json!(joints(deps[i][j])));
                    }
                }
                let times: serde_json::Map<String, serde_json::Value> =
                    times.iter().map(|(k, v)| (k.to_string(), serde_json::json!(v))).collect();
                let stages = stages.as_ref().map(|stages| {
                    stages
                        .iter()
                        .map(|(name, n)| serde_json::json!({"stage": name, "operations": n}))
                        .collect::<Vec<_>>()
                });
                let doc = serde_json::json!({
                    "dof": n,
                    "floating_base": floating,
                    "parents": robot.joints.iter().map(|j| j.parent.map(|p| p + 1)).collect::<Vec<_>>(),
                    "mass_matrix_zeros": zeros,
                    "inverse_dynamics_stages": stages,
                    "ops": ops,
                    "generation_ms": times,
                    "lines": text.lines().count(),
                    "mass_matrix_dependencies": dep_map,
                });
                let _ = writeln!(out, "{}", serde_json::to_string_pretty(&doc).expect("JSON values serialise"));
            } else {
                let _ = writeln!(
                    out,
                    "{}: {} joints{}, {} graph nodes, {} lines of code",
                    robot.source,
                    robot.dof(),
                    if floating { format!(" on a floating base (NV = {n})") } else { String::new() },
                    model.graph.len(),
                    text.lines().count()
                );
                let t: Vec<String> = times.iter().map(|(k, v)| format!("{k} {v:.2} ms")).collect();
                let _ = writeln!(out, "generation: {}", t.join(", "));
                out.push('\n');
                // The name column is as wide as the longest name, so the counts stay aligned.
                let w = module.stats.iter().map(|s| s.name.len()).max().unwrap_or(0).max("function".len());
                let _ = writeln!(
                    out,
                    "{:<w$} {:>6} {:>6} {:>6} {:>5} {:>5} {:>4} {:>4} {:>5} {:>6} {:>6}  form",
                    "function", "add", "sub", "mul", "div", "neg", "sin", "cos", "sqrt", "fma", "paired"
                );
                for s in &module.stats {
                    let o = s.ops;
                    let _ = writeln!(
                        out,
                        "{:<w$} {:>6} {:>6} {:>6} {:>5} {:>5} {:>4} {:>4} {:>5} {:>6} {:>6}  {}",
                        s.name, o.add, o.sub, o.mul, o.div, o.neg, o.sin, o.cos, o.sqrt, o.fma, s.paired, s.form
                    );
                }
                out.push('\n');
                if let Some(stages) = &stages {
                    let total: u64 = stages.iter().map(|(_, n)| n).sum();
                    let shares: Vec<String> = stages.iter().map(|(name, n)| format!("{name} {n}")).collect();
                    let _ = writeln!(
                        out,
                        "inverse_dynamics by Newton-Euler stage (graph operations, before fma fusion): {}; total {total}",
                        shares.join(", ")
                    );
                    out.push('\n');
                }
                if floating {
                    let _ = writeln!(
                        out,
                        "mass matrix dependencies on a floating base: d_ij over the velocities (1 to 6 the base's [v, w], then the joints), in the base frame, so that no entry depends on the base's pose; qk is joint k of JOINT_NAMES; {zeros} of {} entries of the upper triangle are branch-induced zeros:",
                        n * (n + 1) / 2
                    );
                } else if topology.is_chain() {
                    let _ = writeln!(out, "mass matrix dependencies (d_ij = f(q_min(i,j)+1 .. q_N)):");
                } else {
                    let _ = writeln!(
                        out,
                        "mass matrix dependencies (a tree: d_ij = 0 off a common path, else f(joints below the upper one, on or below the lower one's path)); {zeros} of {} entries of the upper triangle are branch-induced zeros:",
                        n * (n + 1) / 2
                    );
                }
                // The pattern as a picture, then the dependency set of each entry that is not an
                // exact zero of the topology.
                out += &pattern_text(&robot, &model.mass_matrix_pattern(text::EXPANSION_CAP));
                for i in 0..n {
                    for j in (i..n).filter(|&j| related(i, j)) {
                        let _ = writeln!(
                            out,
                            "  d{}{}{}: {}",
                            i + 1,
                            if n >= 10 { "_" } else { "" },
                            j + 1,
                            describe(i, j, &joints(deps[i][j]))
                        );
                    }
                }
            }
            Ok(out)
        }
    }
}

/// D's pattern as a text picture: a row per velocity (on a floating base the base's six,
/// `vx` .. `wz`, then the joints by name), a column per velocity numbered from 1, `x` for an
/// entry that varies with q, `c` a nonzero constant, `0` a constant zero and `.` a zero of the
/// topology (different branches).
fn pattern_text(robot: &Robot, pattern: &[Vec<dyngen::MassEntry>]) -> String {
    let n = pattern.len();
    let base = n - robot.dof();
    let names: Vec<String> = ["vx", "vy", "vz", "wx", "wy", "wz"][..base]
        .iter()
        .map(|s| format!("base {s}"))
        .chain(robot.joints.iter().map(|j| j.name.clone()))
        .collect();
    let w = names.iter().map(String::len).max().unwrap_or(0);
    let cw = n.to_string().len();
    let mut s = format!(
        "D pattern (x varies with q, c a nonzero constant, 0 a constant zero, . a zero of the topology):\n  {:>cw$} {:<w$} ",
        "", ""
    );
    let header: Vec<String> = (1..=n).map(|k| format!("{k:>cw$}")).collect();
    s += &header.join(" ");
    s += "\n";
    for (i, row) in pattern.iter().enumerate() {
        let cells: Vec<String> = row.iter().map(|e| format!("{:>cw$}", e.symbol())).collect();
        s += &format!("  {:>cw$} {:<w$} {}\n", i + 1, names[i], cells.join(" "));
    }
    s
}

/// The `params` report.
fn params(model: &mut Model, format: Format, json: bool) -> String {
    let base = model.base_parameters();
    let standard = model.description.standard.clone();
    let value =
        |b: &dyngen::lagrange::base::BaseParameter| b.terms.iter().map(|&(k, c)| c * standard[k].1).sum::<f64>();
    let mut out = String::new();
    if json {
        let doc = serde_json::json!({
            "robot": model.description.source,
            "standard": standard.iter().map(|(n, v)| serde_json::json!({"name": n, "value": v})).collect::<Vec<_>>(),
            "base": base.params.iter().map(|b| serde_json::json!({
                "name": b.name,
                "value": value(b),
                "terms": b.terms.iter().map(|&(k, c)| serde_json::json!({"parameter": standard[k].0, "coefficient": c})).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "unidentifiable": base.unidentifiable.iter().map(|&k| &standard[k].0).collect::<Vec<_>>(),
        });
        let _ = writeln!(out, "{}", serde_json::to_string_pretty(&doc).expect("JSON values serialise"));
        return out;
    }
    let n = (standard.len(), base.params.len());
    match format {
        Format::Text => {
            let _ = writeln!(out, "{}: {} standard parameters, {} base parameters", model.description.source, n.0, n.1);
            let _ = writeln!(out, "\nstandard parameters (link frames; I about the frame origin):");
            for (k, (name, v)) in standard.iter().enumerate() {
                let _ = writeln!(out, "  {:>3}  {:<6} {}", k + 1, name, text::number(*v, 6));
            }
            let _ = writeln!(out, "\nbase parameters:");
            for (k, b) in base.params.iter().enumerate() {
                let _ = writeln!(out, "  {:>3}  {:>12}  {}", k + 1, text::number(value(b), 6), b.name);
            }
            let none: Vec<&str> = base.unidentifiable.iter().map(|&k| standard[k].0.as_str()).collect();
            let _ = writeln!(
                out,
                "\nno effect on the torques: {}",
                if none.is_empty() { "none".into() } else { none.join(", ") }
            );
            let legend = &model.description.length_legend;
            if !legend.is_empty() {
                let _ = writeln!(out, "\nlengths in the coefficients:");
                for (name, v, entries) in legend {
                    let _ = writeln!(out, "  {name} = {} m stands for {}", text::number(*v, 6), entries.join(" and "));
                }
            }
        }
        Format::Latex => {
            let _ =
                writeln!(out, "% {}: {} standard parameters, {} base parameters", model.description.source, n.0, n.1);
            let _ = writeln!(out, "% standard parameters (link frames; I about the frame origin)");
            let _ = writeln!(out, "\\begin{{align*}}");
            let lines: Vec<String> = standard
                .iter()
                .map(|(name, v)| {
                    format!("{} &= {}", text::latex_combination(&[(String::new(), name.clone())]), text::number(*v, 6))
                })
                .collect();
            let _ = writeln!(out, "{}", lines.join(" \\\\\n"));
            let _ = writeln!(out, "\\end{{align*}}");
            let _ = writeln!(out, "% base parameters");
            let _ = writeln!(out, "\\begin{{align*}}");
            let lines: Vec<String> = base
                .params
                .iter()
                .enumerate()
                .map(|(k, b)| {
                    let terms: Vec<(String, String)> = b
                        .terms
                        .iter()
                        .zip(&b.coefficients)
                        .map(|(&(s, _), c)| (c.clone(), standard[s].0.clone()))
                        .collect();
                    format!(
                        "\\beta_{{{}}} &= {} = {}",
                        k + 1,
                        text::latex_combination(&terms),
                        text::number(value(b), 6)
                    )
                })
                .collect();
            let _ = writeln!(out, "{}", lines.join(" \\\\\n"));
            let _ = writeln!(out, "\\end{{align*}}");
        }
    }
    out
}

fn summary(robot: &Robot) -> String {
    let mut s = format!("{}: valid\n", robot.source);
    let tree = !robot.topology().is_chain();
    let conv = match robot.convention {
        Some(dyngen::robot::DhConvention::Standard) => "standard DH",
        Some(dyngen::robot::DhConvention::Modified) => "modified DH",
        None if robot.source.ends_with(".xml") && tree => "MJCF tree",
        None if robot.source.ends_with(".xml") => "MJCF chain",
        None if tree => "URDF tree",
        None => "URDF chain",
    };
    let gravity: Vec<String> = robot.gravity.iter().map(|g| text::number(*g, 6)).collect();
    let mimics = robot.joints.len() - robot.dof();
    let coupled = if mimics > 0 { format!(" (and {mimics} mimic joints that follow them)") } else { String::new() };
    s +=
        &format!("robot `{}`: {} joints{coupled}, {conv}, gravity [{}]\n", robot.name, robot.dof(), gravity.join(", "));
    if robot.floating_base {
        let b = &robot.base_inertial;
        s += &format!(
            "floating base (free flyer): NQ = {}, NV = {}; base body {} kg\n",
            robot.dof() + 7,
            robot.dof() + 6,
            text::number(b.mass, 6)
        );
    }
    // A tree's rows name the joint each hangs from; the columns fit the longest name.
    let width = robot.joints.iter().map(|j| j.name.len()).max().unwrap_or(0).max(12);
    let parent_of = |j: &dyngen::robot::Joint| -> String {
        if !tree {
            return String::new();
        }
        let p = j.parent.map_or("base", |p| robot.joints[p].name.as_str());
        format!("{p:<width$} ")
    };
    let parent_head = if tree { format!("{:<width$} ", "parent") } else { String::new() };
    s += &format!(
        "  {:<3} {:<width$} {parent_head}{:<10} {:>9}  {:<22} {}\n",
        "#", "name", "type", "mass (kg)", "limits", "actuator"
    );
    let mut total = 0.0;
    for (i, j) in robot.joints.iter().enumerate() {
        total += j.inertial.mass;
        let kind = match j.kind {
            JointKind::Revolute if j.continuous => "continuous",
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        let limits = j.limits.map_or("-".to_string(), |[lo, hi]| match j.kind {
            JointKind::Revolute => format!("[{:.1}°, {:.1}°]", lo.to_degrees(), hi.to_degrees()),
            JointKind::Prismatic => format!("[{lo} m, {hi} m]"),
        });
        let a = &j.actuator;
        // A URDF joint's <dynamics>: viscous damping and a symmetric Coulomb level.
        let f = &j.friction;
        let joint_friction = (f.viscous != 0.0 || f.coulomb != 0.0)
            .then(|| format!("damping {}, Coulomb {}", text::number(f.viscous, 6), text::number(f.coulomb, 6)));
        let act = if let Some(m) = j.mimic {
            format!("mimics {} (x {})", robot.joints[m.primary].name, text::number(m.multiplier, 6))
        } else if a.reflected_inertia() == 0.0 && !a.has_friction() {
            joint_friction.unwrap_or_else(|| "-".to_string())
        } else {
            let motor = format!(
                "N = {}, N^2 Jm = {:.4}, friction {}",
                a.gear_ratio,
                a.reflected_inertia(),
                if a.has_friction() { "yes" } else { "no" }
            );
            joint_friction.map_or(motor.clone(), |f| format!("{motor}; joint {f}"))
        };
        let mass = text::number(j.inertial.mass, 6);
        let parent = parent_of(j);
        s += &format!("  {:<3} {:<width$} {parent}{:<10} {:>9}  {:<22} {}\n", i + 1, j.name, kind, mass, limits, act);
    }
    if robot.floating_base {
        // What floats is the base body with the links.
        let whole = total + robot.base_inertial.mass;
        s += &format!("total mass: {} kg, the base body's included\n", text::number(whole, 6));
    } else {
        s += &format!("total mass: {} kg\n", text::number(total, 6));
    }
    if let Some(scale) = robot.smooth_coulomb {
        s += &format!("Coulomb friction: smooth, c tanh(qd / {})\n", text::number(scale, 6));
    }
    let continuous: Vec<String> = robot.joints.iter().filter(|j| j.continuous).map(|j| j.name.clone()).collect();
    if !continuous.is_empty() {
        // The one place where q does not line up with Pinocchio's.
        s += &format!(
            "continuous joints: {} (q holds each one's angle; Pinocchio's q holds (cos q, sin q) in its place, one entry more each; v is the same)\n",
            continuous.join(", ")
        );
    }
    if !robot.frames.is_empty() {
        // What FRAMES holds, and what moves each: the default is each branch's deepest link.
        s += &format!(
            "frames: {} (FRAMES, for frame_poses and frame_jacobians; by default {}, and `frames` names others)\n",
            robot.frames.len(),
            if robot.source.ends_with(".xml") {
                "each leaf body's named sites, or the leaf body itself"
            } else {
                "each branch's deepest link, welded links included"
            }
        );
        for f in &robot.frames {
            let on = f.joint.map_or_else(|| "the base body".to_string(), |k| format!("joint {}", robot.joints[k].name));
            let contact = if f.surface { ", a surface contact" } else { "" };
            s += &format!("  {} (moved by {on}{contact})\n", f.name);
        }
    }
    s += &list("welded", &robot.welded);
    s += &list("snapped constants", &robot.snapped);
    s += &list("notes", &robot.notes);
    if robot.warnings.is_empty() {
        s += "warnings: none\n";
    } else {
        s += &format!("warnings: {}\n", robot.warnings.len());
        for w in &robot.warnings {
            s += &format!("  {w}\n");
        }
    }
    s
}

fn list(what: &str, items: &[String]) -> String {
    if items.is_empty() {
        return format!("{what}: none\n");
    }
    let mut s = format!("{what}: {}\n", items.len());
    for i in items {
        s += &format!("  {i}\n");
    }
    s
}
