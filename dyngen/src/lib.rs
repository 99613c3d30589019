//! dyngen: closed-form Lagrange-Euler dynamics of serial robots, generated at build time.
#![warn(missing_docs)]

pub mod error;
pub mod robot;
pub mod sym;

pub use error::{Diagnostic, Error, Severity};
pub use robot::Robot;
