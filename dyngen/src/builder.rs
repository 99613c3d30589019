//! The build.rs API, in prost-build style.

use std::path::{Path, PathBuf};

use crate::emit::{Lanes, Options, Scalar};
use crate::error::{Diagnostic, Error};
use crate::robot::UrdfOptions;

/// Generates dynamics modules into `OUT_DIR` from a build script.
///
/// ```no_run
/// // in build.rs's main:
/// if let Err(e) = dyngen::Builder::new().robot("robots/stanford.toml").compile() {
///     eprintln!("{e}");
///     std::process::exit(1);
/// }
/// ```
/// and in the crate: `mod stanford { include!(concat!(env!("OUT_DIR"), "/stanford.rs")); }`.
#[derive(Clone, Debug, Default)]
pub struct Builder {
    robots: Vec<(PathBuf, UrdfOptions)>,
    out_dir: Option<PathBuf>,
    options: Options,
    floating_base: bool,
    surface_contacts: Vec<String>,
    emit_rerun: bool,
    emit_warnings: bool,
}

impl Builder {
    /// A builder with no robots, writing to `OUT_DIR`.
    pub fn new() -> Builder {
        Builder { emit_rerun: true, emit_warnings: true, ..Builder::default() }
    }

    /// Adds a robot file, relative to the crate's manifest folder (the build script's working
    /// directory). The output is named after the file stem: `stanford.toml` gives `stanford.rs`.
    pub fn robot(&mut self, path: impl AsRef<Path>) -> &mut Self {
        self.robot_with(path, UrdfOptions::default())
    }

    /// Adds a URDF robot with the options that cut its chain: base, tip, gravity.
    pub fn robot_with(&mut self, path: impl AsRef<Path>, urdf: UrdfOptions) -> &mut Self {
        self.robots.push((path.as_ref().to_path_buf(), urdf));
        self
    }

    /// Whether every robot's base floats (Pinocchio's free flyer; off by default): see
    /// [`UrdfOptions::floating_base`]. A URDF hung from a `world` link by a `floating` joint,
    /// and a TOML file with `floating_base = true`, float without it.
    pub fn floating_base(&mut self, yes: bool) -> &mut Self {
        self.floating_base = yes;
        self
    }

    /// Frames whose contacts are surfaces' (Pinocchio's CONTACT_6D), for every robot, besides
    /// those its [`UrdfOptions::surface_contacts`] names: see there. Each must be one of the
    /// robot's frames.
    pub fn surface_contacts<S: Into<String>>(&mut self, names: impl IntoIterator<Item = S>) -> &mut Self {
        self.surface_contacts.extend(names.into_iter().map(Into::into));
        self
    }

    /// Writes into this folder instead of `OUT_DIR`.
    pub fn out_dir(&mut self, dir: impl AsRef<Path>) -> &mut Self {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Also emits the nalgebra-typed `na` submodule.
    pub fn nalgebra(&mut self, yes: bool) -> &mut Self {
        self.options.nalgebra = yes;
        self
    }

    /// Whether to emit the identification items (on by default): see
    /// [`Options::identification`].
    pub fn identification(&mut self, yes: bool) -> &mut Self {
        self.options.identification = yes;
        self
    }

    /// Whether to emit the derivatives (on by default): see [`Options::derivatives`].
    pub fn derivatives(&mut self, yes: bool) -> &mut Self {
        self.options.derivatives = yes;
        self
    }

    /// Whether to emit the contact dynamics' derivatives (off by default): see
    /// [`Options::contact_derivatives`].
    pub fn contact_derivatives(&mut self, yes: bool) -> &mut Self {
        self.options.contact_derivatives = yes;
        self
    }

    /// Whether the module may use std (on by default): see [`Options::std`].
    pub fn std(&mut self, yes: bool) -> &mut Self {
        self.options.std = yes;
        self
    }

    /// The floating-point type of every function (f64 by default): see [`Scalar`].
    pub fn scalar(&mut self, scalar: Scalar) -> &mut Self {
        self.options.scalar = scalar;
        self
    }

    /// Also emits the `batch` submodule over `lanes` states at once: see [`Lanes`].
    pub fn lanes(&mut self, lanes: Lanes) -> &mut Self {
        self.options.lanes = Some(lanes);
        self
    }

    /// Whether mirrored limbs' statements are computed two at a time (on by default): see
    /// [`Options::mirror_lanes`]. Off, the module has no `unsafe`.
    pub fn mirror_lanes(&mut self, yes: bool) -> &mut Self {
        self.options.mirror_lanes = yes;
        self
    }

    /// Gives Coulomb friction its smooth form with this velocity scale, for every robot: see
    /// [`Options::smooth_coulomb`].
    pub fn smooth_coulomb(&mut self, scale: f64) -> &mut Self {
        self.options.smooth_coulomb = Some(scale);
        self
    }

    /// Whether to print `cargo:rerun-if-changed` lines (on by default).
    pub fn emit_rerun_if_changed(&mut self, yes: bool) -> &mut Self {
        self.emit_rerun = yes;
        self
    }

    /// Whether to print each warning about a robot (a relaxed consistency check, an unused
    /// parameter, an angle that looks like degrees) as `cargo:warning=FILE:LINE:COL: ...`,
    /// which cargo shows at the build (on by default).
    pub fn emit_warnings(&mut self, yes: bool) -> &mut Self {
        self.emit_warnings = yes;
        self
    }

    /// Generates every robot; all errors of all files are collected.
    pub fn compile(&self) -> Result<(), Error> {
        let out_dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => PathBuf::from(std::env::var_os("OUT_DIR").ok_or_else(|| {
                Diagnostic::file(
                    "dyngen::Builder",
                    "OUT_DIR is not set: call compile() from a build script or set out_dir()",
                )
            })?),
        };
        let mut errors = Vec::new();
        for (path, urdf) in &self.robots {
            let display = path.to_string_lossy().replace('\\', "/");
            if self.emit_rerun {
                println!("cargo:rerun-if-changed={}", path.display());
            }
            let mut surfaces = urdf.surface_contacts.clone();
            surfaces.extend(self.surface_contacts.iter().filter(|n| !urdf.surface_contacts.contains(n)).cloned());
            let urdf = UrdfOptions {
                floating_base: urdf.floating_base || self.floating_base,
                surface_contacts: surfaces,
                ..urdf.clone()
            };
            let result = crate::load_with(path, &display, &urdf).and_then(|robot| {
                if self.emit_rerun {
                    // The robot file is printed above; here the files it refers to.
                    for file in robot.files.iter().skip(1) {
                        println!("cargo:rerun-if-changed={}", file.display());
                    }
                }
                let module = crate::generate(&robot, &self.options)?;
                if self.emit_warnings {
                    for w in &module.warnings {
                        println!("cargo:warning={w}");
                    }
                }
                let text = crate::emit::format_file(&robot.source, &module.tokens);
                let stem = path.file_stem().map_or_else(|| "robot".into(), |s| s.to_string_lossy().into_owned());
                let out = out_dir.join(format!("{stem}.rs"));
                write_if_changed(&out, &text).map_err(|e| {
                    Error::from(Diagnostic::file(&display, format!("cannot write `{}`: {e}", out.display())))
                })
            });
            if let Err(e) = result {
                errors.extend(e.diagnostics);
            }
        }
        if errors.is_empty() { Ok(()) } else { Err(Error::new(errors)) }
    }
}

/// `Builder::new().robot(path).compile()`.
pub fn compile(path: impl AsRef<Path>) -> Result<(), Error> {
    Builder::new().robot(path).compile()
}

fn write_if_changed(path: &Path, text: &str) -> std::io::Result<()> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == text) {
        return Ok(());
    }
    std::fs::write(path, text)
}
