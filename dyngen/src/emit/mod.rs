//! Emission: the model as a Rust module of closed-form functions, and as text.
//!
//! [`outputs`] is the table every emitted function comes from; [`module`] assembles a module
//! from it, with [`header`]'s constants, the [`integrators`] and the nalgebra wrappers; the
//! error [`stub`] comes from the same table. [`rust`] writes one function body from the graph,
//! scheduled by [`program`] and nested by [`blocks`]; [`text`] prints the equations.

mod blocks;
pub mod header;
mod integrators;
#[cfg(test)]
mod kernel_tests;
mod module;
mod nalgebra;
pub mod outputs;
mod program;
mod rust;
mod stub;
pub mod text;

pub use header::format_file;
pub use module::{derive, module, present};
pub use outputs::{OUTPUTS, function_names};
pub use program::Ops;
pub use stub::stub;

use proc_macro2::TokenStream;

/// What to emit besides the core API.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// Also emit a `na` submodule with nalgebra-typed wrappers (the user crate then needs
    /// nalgebra as a dependency).
    pub nalgebra: bool,
    /// Emit the identification items: the parameter constants, the regressors, the base
    /// parameters, the `_with` functions and `add_payload` (on by default; off, a long chain's
    /// module is about a third smaller and no base parameters are computed).
    pub identification: bool,
    /// Use std (on by default). Off, the module uses core only: `fma` is a plain multiply-add
    /// and large angles are reduced without `f64::sin_cos` (see `kernel_core.rs`).
    pub std: bool,
}

impl Default for Options {
    fn default() -> Options {
        Options { nalgebra: false, identification: true, std: true }
    }
}

/// One emitted function: its name and operation counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FnStats {
    /// The function's name.
    pub name: &'static str,
    /// The form it was written from (see [`outputs::Form`]).
    pub form: &'static str,
    /// Its operation counts.
    pub ops: Ops,
}

/// The emitted module: items and statistics.
pub struct Module {
    /// The items, to be placed inside a `mod`.
    pub tokens: TokenStream,
    /// Per-function operation counts of the functions computed from the model.
    pub stats: Vec<FnStats>,
}
