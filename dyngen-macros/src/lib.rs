//! `dynamics!`: closed-form robot dynamics generated at compile time from a robot file.
//!
//! ```ignore
//! mod puma {
//!     dyngen_macros::dynamics!("robots/puma560.toml");
//! }
//! let d = puma::mass_matrix(&[0.0; puma::DOF]);
//! ```
//! The path is relative to the calling crate's manifest folder, and the crate is rebuilt when
//! the file changes. Add `nalgebra = true` for the nalgebra-typed `na` submodule. A bad file
//! is a compile error at the path literal that names FILE:LINE:COL.

use proc_macro::TokenStream;

/// Expands to the dynamics module items of the robot file named by the string literal.
#[proc_macro]
pub fn dynamics(input: TokenStream) -> TokenStream {
    dyngen::macro_support::expand(input.into()).into()
}
