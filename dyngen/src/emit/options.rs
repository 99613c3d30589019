//! What a module is emitted with: the options, the scalar type, the batch's lane count. At
//! the bottom of `emit/`: every file may read them.

use proc_macro2::TokenStream;
use quote::quote;

/// What to emit besides the core API.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Also emit a `na` submodule with nalgebra-typed wrappers (the user crate then needs
    /// nalgebra as a dependency).
    pub nalgebra: bool,
    /// Emit the identification items: the parameter constants, the regressors, the base
    /// parameters, the `_with` functions and `add_payload` (on by default; off, a long chain's
    /// module is about a third smaller and no base parameters are computed).
    pub identification: bool,
    /// Emit the derivatives for optimal control (on by default): `inverse_dynamics_derivatives`,
    /// `forward_dynamics_derivatives`, `mass_matrix_inverse`, `semi_implicit_euler_jacobians`.
    pub derivatives: bool,
    /// Emit the derivatives of the contact dynamics (off by default; on either base, with
    /// frames): `contact_dynamics_derivatives`, its stabilised form and
    /// `impulse_dynamics_derivatives`, with the `inverse_dynamics_external_derivatives`,
    /// `frame_acceleration_derivatives`, `frame_velocity_derivatives` and
    /// `impulse_torque_derivatives` they are built on. They add about half to a tree's module
    /// (the 14-joint test tree's 69,200 lines become 103,600, floating solo12's 40,500 become
    /// 61,900), so a module has them only when asked.
    pub contact_derivatives: bool,
    /// Use std (on by default). Off, the module uses core only: `fma` is a plain multiply-add
    /// and large angles are reduced without `f64::sin_cos` (see `kernel_core.rs`).
    pub std: bool,
    /// The floating-point type of every argument, result and constant (f64 by default).
    pub scalar: Scalar,
    /// Also emit a `batch` submodule whose functions take this many states at once.
    pub lanes: Option<Lanes>,
    /// Compute the statements of mirrored limbs two at a time (on by default; f64 only): a
    /// humanoid's left and right legs and arms, a quadruped's left and right legs. The
    /// results are the scalar ones bit for bit (but for the sign of an exact zero). The module
    /// then has `unsafe` blocks around SSE2, FMA or NEON intrinsics, which a crate under
    /// `#![forbid(unsafe_code)]` refuses: turn this off there. It also decides a `batch`
    /// module's `unsafe`: on, its lane vector is a vector register where the target has one
    /// and its results are written uninitialised; off, arrays and zeroed results.
    pub mirror_lanes: bool,
    /// Coulomb friction's smooth form, with this velocity scale (rad/s, m/s for a prismatic
    /// joint), in place of the file's choice ([`crate::Robot::smooth_coulomb`]): what explicit
    /// integrators want. None keeps the file's (the sign form unless it says otherwise).
    pub smooth_coulomb: Option<f64>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            nalgebra: false,
            identification: true,
            derivatives: true,
            contact_derivatives: false,
            std: true,
            scalar: Scalar::F64,
            lanes: None,
            mirror_lanes: true,
            smooth_coulomb: None,
        }
    }
}

/// The floating-point type a module computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Scalar {
    /// `f64`, the default.
    #[default]
    F64,
    /// `f32`: constants rounded once from the model's f64 values, a single-precision sin/cos
    /// kernel (`kernel_f32.rs`), f32 arithmetic throughout.
    F32,
}

impl Scalar {
    /// `"f64"` or `"f32"` as an option value.
    pub fn parse(text: &str) -> Option<Scalar> {
        match text {
            "f64" => Some(Scalar::F64),
            "f32" => Some(Scalar::F32),
            _ => None,
        }
    }

    /// The type's name.
    pub fn name(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
        }
    }

    /// The type as tokens.
    pub fn ty(self) -> TokenStream {
        match self {
            Scalar::F64 => quote!(f64),
            Scalar::F32 => quote!(f32),
        }
    }
}

/// How many states a `batch` function takes at once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lanes {
    /// Four: one 256-bit vector of f64 (AVX2), two of f64 on 128-bit targets.
    Four,
    /// Eight: one 512-bit vector of f64 (AVX-512), or one 256-bit vector of f32.
    Eight,
}

impl Lanes {
    /// The lane count of `4` or `8`; other counts are not offered.
    pub fn new(count: u64) -> Option<Lanes> {
        match count {
            4 => Some(Lanes::Four),
            8 => Some(Lanes::Eight),
            _ => None,
        }
    }

    /// The number of lanes.
    pub fn count(self) -> usize {
        match self {
            Lanes::Four => 4,
            Lanes::Eight => 8,
        }
    }
}
