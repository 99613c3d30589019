//! Emission: the model as a Rust module of closed-form functions, and as text.
//!
//! [`outputs`] is the table every emitted function comes from; [`module`] assembles a module
//! from it, with [`header`]'s constants, the `integrators` and the nalgebra wrappers; the
//! error [`stub`] comes from the same table. `rust` writes one function body from the graph,
//! scheduled by `program` and nested by `blocks`; [`text`] prints the equations.

mod batch;
mod blocks;
mod constants;
mod expr;
mod function;
pub mod header;
mod integrators;
#[cfg(test)]
mod kernel_tests;
mod mirror;
mod module;
mod nalgebra;
mod options;
pub mod outputs;
mod program;
mod rust;
mod stub;
pub mod text;
mod types;
mod words;

pub use header::format_file;
pub use module::{FnStats, Module, derive, module, present};
pub use options::{Lanes, Options, Scalar};
pub use outputs::{OUTPUTS, function_names};
pub use program::Ops;
#[cfg(test)]
pub(crate) use program::estimate;
pub use stub::stub;

/// The operations of `inverse_dynamics`' Newton-Euler form by stage, as the graph counts them
/// (before products inside sums are fused into `fma`): each operation of τ counted once, in the
/// first stage that needs it ([`crate::Model::inverse_dynamics_stages`] names them), and the
/// projections on the joint axes with the rotors and friction last. The shares add up to the
/// graph's estimate of the whole τ; `dyngen stats` prints them.
pub fn inverse_dynamics_stages(model: &mut crate::Model) -> Vec<(&'static str, u64)> {
    let tau = model.inverse_dynamics();
    let stages = model.inverse_dynamics_stages();
    program::estimate_by_stage(&model.graph, &tau, &stages, "projections, rotors and friction")
}
