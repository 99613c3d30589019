//! `dynamics!`: closed-form robot dynamics generated at compile time from a robot file.
//!
//! ```
//! mod pendulum {
//!     dyngen_macros::dynamics!("../robots/pendulum.toml");
//! }
//! // tau = m L^2 qdd + m g L cos q, with m = 1.5 kg and L = 0.8 m.
//! let tau = pendulum::inverse_dynamics(&[0.0], &[0.0], &[1.0]);
//! assert!((tau[0] - (1.5 * 0.64 + 1.5 * 9.81 * 0.8)).abs() < 1e-12);
//! ```
//! The path is relative to the calling crate's manifest folder, and the crate is rebuilt when
//! the file changes. Add `nalgebra = true` for the nalgebra-typed `na` submodule. A bad file
//! is a compile error at the path literal that names FILE:LINE:COL. The expansion is cached in
//! the target folder, keyed by the arguments, every file the robot was read from and this
//! build of dyngen: an edit elsewhere in the crate does not run the generator again
//! (`dyngen::macro_support::cache`).

use proc_macro::TokenStream;

/// Expands to the dynamics module items of the robot file named by the string literal.
#[proc_macro]
pub fn dynamics(input: TokenStream) -> TokenStream {
    // A cached expansion is read back by the compiler's lexer directly.
    let lex = |text: &str| text.parse::<TokenStream>().ok().map(Into::into);
    dyngen::macro_support::expand(input.into(), lex).into()
}
