//! Assembling a module: every output of the table the model has, its constants, the numeric
//! helpers, and the nalgebra wrappers when asked for.

use proc_macro2::TokenStream;
use quote::quote;

use super::constants::Constants;
use super::function::{Function, function, orientation_items, uses_tanh, uses_trig};
use super::mirror::Mirror;
use super::options::{Options, Scalar};
use super::outputs::{Body, Form, Needs, OUTPUTS, Output, Sizes, TypeNames, Which};
use super::program::Ops;
use super::words::Positions;
use super::{batch, header, integrators, nalgebra, program, rust};
use crate::lagrange::Model;

/// The outputs a module has: all of the table, the motor functions only with motors, the
/// identification functions unless they are switched off, the tip's pose and Jacobian only on
/// a chain.
pub fn present(model: &Model, options: &Options) -> Vec<&'static Output> {
    let motors = model.description.motors.is_some();
    let chain = model.topology().is_chain();
    let frames = !model.description.frame_names.is_empty();
    let floating = model.is_floating();
    OUTPUTS
        .iter()
        .filter(|o| o.bases.has(floating))
        .filter(|o| match o.needs {
            Needs::Always => true,
            Needs::Motors => motors,
            Needs::Springs => model.description.springs,
            Needs::Identification => options.identification,
            Needs::Derivatives => options.derivatives,
            Needs::Chain => chain,
            Needs::Frames => frames,
            Needs::Tip => chain && !frames,
            Needs::Floating => floating,
            Needs::Inverse => options.derivatives || frames,
            Needs::Contacts => frames,
            Needs::FrameDerivatives => frames && options.contact_derivatives,
        })
        .collect()
}

/// Builds every stage the model's outputs need (the "model" step of generation, timed apart
/// from writing the module).
pub fn derive(model: &mut Model, options: &Options) {
    for o in present(model, options) {
        if let Body::Graph(forms) = o.body {
            forms(model);
        }
    }
}

/// Emits every function of the API for a model, building what it needs of the model.
pub fn module(model: &mut Model, options: &Options) -> Module {
    let desc = model.description.clone();
    let scalar = options.scalar;
    let floating = model.is_floating();
    let mut tokens = header::constants(&desc.name, &desc.joint_names, floating);
    tokens.extend(header::limit_constants(&desc.limits, &desc.velocity_limits, &desc.effort_limits, scalar));
    let nq = model.nq();
    let mut sizes = Sizes {
        dof: model.dof,
        nq,
        params: desc.standard.len(),
        base: 0,
        frames: desc.frame_names.len(),
        contact_rows: header::contact_rows(&desc.surfaces),
    };
    let positions = if floating { Positions::Floating } else { Positions::Joints };
    if !desc.frame_names.is_empty() {
        tokens.extend(header::frame_constants(&desc.frame_names, &desc.surfaces));
    }
    if !desc.mimics.is_empty() {
        tokens.extend(header::mimic_constants(&desc.mimics));
    }
    if floating {
        tokens.extend(header::parent_constants(model.coordinate_topology().parents()));
    }
    if options.identification {
        let base = model.base_parameters();
        let base_names: Vec<String> = base.params.iter().map(|b| b.name.clone()).collect();
        tokens.extend(header::parameter_constants(&desc.standard, &base_names, scalar));
        sizes.base = base.kept.len();
    }
    if let Some(motors) = &desc.motors {
        tokens.extend(header::motor_constants(motors, scalar));
    }
    let types = TypeNames::module(scalar.ty(), &sizes);
    let mut stats = Vec::new();
    let outputs = present(model, options);
    let mut functions = Vec::new();
    let mut constants = Constants::new(scalar);
    for &o in &outputs {
        let body = match o.body {
            Body::Graph(forms) => {
                let forms = forms(model);
                let graph = match o.model {
                    Which::Baked => &model.graph,
                    Which::Runtime => &model.runtime().graph,
                };
                let (body, form) = cheapest(graph, forms, positions, &mut constants);
                debug_assert_eq!(body.results.len(), o.shape.len(&sizes), "{}", o.name);
                stats.push(FnStats { name: o.name, form, ops: body.ops, paired: 0 });
                Some(body)
            }
            Body::Rust(_) => None,
        };
        functions.push(Function { output: o, body });
    }
    // Mirrored limbs two at a time, in the scalar f64 functions (a batch's are over vectors).
    let mirror =
        if options.mirror_lanes && scalar == Scalar::F64 { Mirror::new(&model.mirrored_coordinates()) } else { None };
    let mut paired_any = false;
    for f in &functions {
        let (function, paired) = function(f, &types, &sizes, |r| r, mirror.as_ref());
        tokens.extend(function);
        if let Some(s) = stats.iter_mut().find(|s| s.name == f.output.name) {
            s.paired = paired;
        }
        paired_any |= paired > 0;
    }
    tokens.extend(constants.items());
    tokens.extend(kernel_items(options));
    if paired_any {
        tokens.extend(lanes_items(options));
    }
    if uses_tanh(&functions) {
        tokens.extend(tanh_items(options));
    }
    if uses_trig(&functions) {
        tokens.extend(trig_items(options));
    }
    if let Some(g) = desc.world_gravity {
        tokens.extend(floating_items(g, options));
    }
    tokens.extend(integrators::support_items(&types));
    if options.nalgebra {
        tokens.extend(nalgebra::items(&outputs, &TypeNames::module(scalar.ty(), &sizes)));
    }
    if let Some(lanes) = options.lanes {
        tokens.extend(batch::items(&functions, &sizes, options, lanes, desc.world_gravity));
    }
    Module { tokens, stats, warnings: Vec::new() }
}

/// How close two forms' estimates must be for both to be written and counted exactly.
const CLOSE: f64 = 1.1;

/// The body of the cheapest form. Forms are ranked by [`program::estimate`]; those within
/// [`CLOSE`] of the best estimate are written and the fewest written operations win (the
/// first form on a tie), so that a far costlier form is never written out. Only the winner's
/// numbers join `constants`.
fn cheapest(
    g: &crate::sym::Graph,
    forms: Vec<Form>,
    positions: Positions,
    constants: &mut Constants,
) -> (rust::Body, &'static str) {
    let estimates: Vec<u64> = forms.iter().map(|f| program::estimate(g, &f.roots)).collect();
    let best = *estimates.iter().min().expect("every function has a form");
    let (body, form, table) = forms
        .iter()
        .zip(&estimates)
        .filter(|(_, e)| (**e as f64) <= best as f64 * CLOSE)
        .map(|(f, _)| {
            let mut table = constants.clone();
            (rust::body(g, &f.roots, positions, &mut table), f.name, table)
        })
        .min_by_key(|(body, _, _)| body.ops.total())
        .expect("the best form passes");
    *constants = table;
    (body, form)
}

/// The helpers the function bodies call: `fma`, `coulomb` and the batched `sin_cos` of
/// `kernel.rs` (f64) or `kernel_f32.rs`, with its std half or its core-only half.
fn kernel_items(options: &Options) -> TokenStream {
    let (shared, half) = match (options.scalar, options.std) {
        (Scalar::F64, true) => (include_str!("kernel.rs"), include_str!("kernel_std.rs")),
        (Scalar::F64, false) => (include_str!("kernel.rs"), include_str!("kernel_core.rs")),
        (Scalar::F32, true) => (include_str!("kernel_f32.rs"), include_str!("kernel_f32_std.rs")),
        (Scalar::F32, false) => (include_str!("kernel_f32.rs"), include_str!("kernel_f32_core.rs")),
    };
    let mut tokens: TokenStream = shared.parse().expect("the kernels are valid Rust");
    tokens.extend(half.parse::<TokenStream>().expect("the kernels' halves are valid Rust"));
    tokens
}

/// The two-lane type the paired statements of mirrored limbs compute in (`kernel_lanes.rs`),
/// its `fma` fused exactly where the scalar one is.
fn lanes_items(options: &Options) -> TokenStream {
    let fused =
        if options.std { quote!(cfg!(any(target_feature = "fma", target_arch = "aarch64"))) } else { quote!(false) };
    let mut tokens = quote! {
        /// Whether the two-lane `fma` is fused: where the module's scalar `fma` is.
        const LANES_FUSED: bool = #fused;
    };
    tokens.extend(include_str!("kernel_lanes.rs").parse::<TokenStream>().expect("the two-lane kernel is valid Rust"));
    tokens
}

/// The sine and cosine of one angle, through the kernel's `sin_cos` (for a coupled joint's
/// `sin(m q)`: the coordinates' own come from one `sin_cos` call at a function's start).
fn trig_items(options: &Options) -> TokenStream {
    let r = options.scalar.ty();
    quote! {
        /// `sin x`, for a coupled joint's angle.
        #[inline(always)]
        fn sin_of(x: #r) -> #r {
            sin_cos([x])[0].0
        }
        /// `cos x`, for a coupled joint's angle.
        #[inline(always)]
        fn cos_of(x: #r) -> #r {
            sin_cos([x])[0].1
        }
    }
}

/// The kernel's `tanh`: std's, or without std the core-only one of `kernel_tanh.rs` (computed
/// in f64 for an f32 module).
fn tanh_items(options: &Options) -> TokenStream {
    let body = match (options.scalar, options.std) {
        (_, true) => quote!(x.tanh()),
        (Scalar::F64, false) => quote!(tanh_f64(x)),
        (Scalar::F32, false) => quote!(tanh_f64(f64::from(x)) as f32),
    };
    let r = options.scalar.ty();
    let mut tokens = quote! {
        /// `tanh x`, for Coulomb friction's smooth form.
        #[inline(always)]
        fn tanh(x: #r) -> #r {
            #body
        }
    };
    if !options.std {
        tokens.extend(include_str!("kernel_tanh.rs").parse::<TokenStream>().expect("the core tanh is valid Rust"));
    }
    tokens
}

/// A floating base's helpers: [`orientation_items`], and the `sqrt` that `integrate` calls
/// (std's, or without std Newton's iteration from the exponent's half).
fn floating_items(world_gravity: [f64; 3], options: &Options) -> TokenStream {
    let real = options.scalar.ty();
    let sqrt = match (options.scalar, options.std) {
        (_, true) => quote!(x.sqrt()),
        (Scalar::F64, false) => quote!(sqrt_f64(x)),
        (Scalar::F32, false) => quote!(sqrt_f64(f64::from(x)) as f32),
    };
    let mut tokens = orientation_items(world_gravity, options.scalar, &real, |x| x.clone());
    tokens.extend(quote! {
        /// The square root, for `integrate`.
        #[inline(always)]
        fn sqrt(x: #real) -> #real {
            #sqrt
        }
    });
    if !options.std {
        tokens.extend(quote! {
            /// The square root without std, for the positive finite arguments `integrate` gives
            /// it: a first guess from the exponent's half, then Newton's iteration, which
            /// doubles the correct bits each step (6 steps from the guess's 3 bits).
            fn sqrt_f64(x: f64) -> f64 {
                if !(x > 0.0 && x < f64::INFINITY) {
                    return if x == 0.0 || x == f64::INFINITY { x } else { f64::NAN };
                }
                let mut y = f64::from_bits((x.to_bits() >> 1) + 0x1FF8_0000_0000_0000);
                for _ in 0..6 {
                    y = 0.5 * (y + x / y);
                }
                y
            }
        });
    }
    tokens
}

/// One emitted function: its name and operation counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FnStats {
    /// The function's name.
    pub name: &'static str,
    /// The form it was written from (see [`super::outputs::Form`]).
    pub form: &'static str,
    /// Its operation counts.
    pub ops: Ops,
    /// How many of its bound values are computed in two-lane pairs ([`Options::mirror_lanes`]).
    pub paired: usize,
}

/// The emitted module: items and statistics.
pub struct Module {
    /// The items, to be placed inside a `mod`.
    pub tokens: TokenStream,
    /// Per-function operation counts of the functions computed from the model.
    pub stats: Vec<FnStats>,
    /// The robot's warnings, from loading it and from checking its model (a singular D under
    /// relaxed consistency), which the macro and the Builder pass on to the build.
    pub warnings: Vec<crate::Diagnostic>,
}
