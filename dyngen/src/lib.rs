//! dyngen: closed-form Lagrange-Euler dynamics of serial robots, generated at build time.
//!
//! The pipeline runs one way: [`robot`] reads and validates a description, [`lagrange`]
//! derives D, c_kij, C, G, b and the energies in one hash-consed expression graph ([`sym`]),
//! and [`emit`] writes straight-line Rust. Use it through `dyngen_macros::dynamics!` or
//! through [`Builder`] in a build script.
#![warn(missing_docs)]
// Index loops mirror the subscripts of the equations (d_ik, c_kij, U_jk), which reads better
// than iterator chains over several arrays at once.
#![allow(clippy::needless_range_loop)]

mod builder;
pub mod emit;
pub mod error;
pub mod lagrange;
pub mod macro_support;
pub mod robot;
pub mod sym;

pub use builder::{Builder, compile};
pub use emit::{Lanes, Options, Scalar};
pub use error::{Diagnostic, Error, Severity};
pub use lagrange::{MassEntry, Model};
pub use robot::{Robot, UrdfOptions};

use std::path::Path;

/// Reads and validates a robot file. `display` is the name used in messages and in the
/// generated header (the path as the user wrote it).
pub fn load(path: &Path, display: &str) -> Result<Robot, Error> {
    load_with(path, display, &UrdfOptions::default())
}

/// [`load`] with the options that cut a chain out of a URDF tree.
pub fn load_with(path: &Path, display: &str, urdf: &UrdfOptions) -> Result<Robot, Error> {
    let src = std::fs::read_to_string(path)
        .map_err(|e| Diagnostic::file(display, format!("cannot read robot file `{}`: {e}", path.display())))?;
    let mut robot = parse_in(&src, display, path.parent().unwrap_or(Path::new(".")), urdf)?;
    robot.files.insert(0, path.to_path_buf());
    Ok(robot)
}

/// Reads a robot from its text; the format follows the file extension of `display`.
pub fn parse(src: &str, display: &str) -> Result<Robot, Error> {
    parse_with(src, display, &UrdfOptions::default())
}

/// [`parse`] with URDF options. They are an error for TOML files, which say it all themselves.
/// A TOML file's `urdf = "..."` reference resolves against the working directory.
pub fn parse_with(src: &str, display: &str, urdf: &UrdfOptions) -> Result<Robot, Error> {
    parse_in(src, display, Path::new("."), urdf)
}

/// [`parse_with`], resolving a TOML file's `urdf = "..."` reference against `dir`.
pub fn parse_in(src: &str, display: &str, dir: &Path, urdf: &UrdfOptions) -> Result<Robot, Error> {
    let robot = parse_format(src, display, dir, urdf)?;
    robot::floating_size(&robot)?;
    Ok(robot)
}

/// [`parse_in`] before the checks that need the whole robot.
fn parse_format(src: &str, display: &str, dir: &Path, urdf: &UrdfOptions) -> Result<Robot, Error> {
    match Path::new(display).extension().and_then(|e| e.to_str()) {
        Some("toml") => {
            // The one option both formats take.
            if (UrdfOptions { floating_base: false, ..urdf.clone() }) != UrdfOptions::default() {
                return Err(Diagnostic::file(
                    display,
                    "tip, base and gravity options apply to URDF files; a TOML file sets `gravity` itself",
                )
                .into());
            }
            let robot = robot::parse_toml_in(src, display, dir)?;
            Ok(Robot { floating_base: robot.floating_base || urdf.floating_base, ..robot })
        }
        #[cfg(feature = "urdf")]
        Some("urdf") => robot::parse_urdf(src, display, urdf),
        #[cfg(not(feature = "urdf"))]
        Some("urdf") => Err(Diagnostic::file(
            display,
            "URDF support is off: enable the `urdf` feature of dyngen (or dyngen-macros)",
        )
        .into()),
        #[cfg(feature = "urdf")]
        Some("xml") => robot::parse_mjcf(src, display, dir, urdf),
        #[cfg(not(feature = "urdf"))]
        Some("xml") => Err(Diagnostic::file(
            display,
            "MJCF support is off: enable the `urdf` feature of dyngen (or dyngen-macros), which reads URDF and MJCF",
        )
        .into()),
        _ => {
            Err(Diagnostic::file(display, "unknown robot file type: expected `.toml`, `.urdf` or `.xml` (MJCF)").into())
        }
    }
}

/// The module items (no header) for a robot: what the macro expands to, less its
/// `include_bytes!` line.
///
/// Fails when the model is degenerate: a joint that moves no inertia makes D(q) singular.
pub fn generate(robot: &Robot, options: &Options) -> Result<emit::Module, Error> {
    let smoothed;
    let robot = match options.smooth_coulomb {
        Some(scale) => {
            robot::check_smooth_coulomb(scale)
                .map_err(|m| Diagnostic::file(&robot.source, m).in_option("smooth_coulomb"))?;
            smoothed = Robot { smooth_coulomb: Some(scale), ..robot.clone() };
            &smoothed
        }
        None => robot,
    };
    if options.contact_derivatives && robot.frames.is_empty() {
        let message = "contact_derivatives needs contact frames: this robot has none (a chain has none, unless a URDF's `frames = [..]` names some)";
        return Err(Diagnostic::file(&robot.source, message).in_option("contact_derivatives").into());
    }
    let mut model = Model::of(robot);
    let singular = model.check_regular()?;
    let mut module = emit::module(&mut model, options);
    module.warnings = robot.warnings.iter().cloned().chain(singular).collect();
    Ok(module)
}

/// The formatted module text with its `@generated` header, byte for byte what
/// [`Builder`] writes.
pub fn generate_file(robot: &Robot, options: &Options) -> Result<String, Error> {
    Ok(emit::format_file(&robot.source, &generate(robot, options)?.tokens))
}
