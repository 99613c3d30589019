//! The API with stub bodies, emitted after a compile error so that the error is the only one.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::header;
use super::options::Options;
use super::outputs::{Arg, Dim, OUTPUTS, TypeNames, parameters, rust_type};

/// Every function of the table and the constants, with `DOF` the chain's when it is known (0
/// otherwise; `NBASE` is 0), over the options' scalar type, and the `batch` submodule when
/// the options ask for one. The functions are generic over the joint count, so calls with any
/// DOF type-check. On a floating base (`floating`, as the options ask) `q` has a length of its
/// own, the const generic `Q`; on a fixed base it is `N` as the velocities', so that a call
/// with q alone infers its result. `FRAMES` and `NFRAMES` are the frames the options name
/// (none given, none), `SURFACE_CONTACTS` those of `surfaces` among them.
pub fn stub(
    dof: Option<usize>,
    options: &Options,
    floating: bool,
    frames: &[String],
    surfaces: &[String],
) -> TokenStream {
    let names: Vec<String> = (1..=dof.unwrap_or(0)).map(|i| format!("q{i}")).collect();
    let mut tokens = header::constants("(invalid robot file)", &names, floating);
    let n = names.len();
    tokens.extend(header::limit_constants(&vec![None; n], &vec![None; n], &vec![None; n], options.scalar));
    let standard: Vec<(String, f64)> = crate::lagrange::regressor::Layout { floating, joints: names.len() }
        .names()
        .into_iter()
        .map(|n| (n, 0.0))
        .collect();
    tokens.extend(header::parameter_constants(&standard, &[], options.scalar));
    let surface: Vec<bool> = frames.iter().map(|f| surfaces.contains(f)).collect();
    tokens.extend(header::frame_constants(frames, &surface));
    tokens.extend(header::mimic_constants(&[]));
    let real = options.scalar.ty();
    tokens.extend(functions(real.clone(), floating));
    if let Some(lanes) = options.lanes {
        let count = Literal::usize_unsuffixed(lanes.count());
        let batch = functions(quote!([#real; LANES]), floating);
        tokens.extend(quote! {
            #[allow(missing_docs)]
            pub mod batch {
                #[allow(unused_imports)]
                use super::*;
                pub const LANES: usize = #count;
                #batch
            }
        });
    }
    tokens
}

/// The table's functions with panicking bodies, over entries of type `real`.
fn functions(real: TokenStream, floating: bool) -> TokenStream {
    // The parameter counts are the stub's constants (14 DOF, and 0 base parameters): a const
    // generic that no argument fixes could not be inferred at the call.
    // The state's size is a second const generic `M`, for the functions whose results have it.
    // A floating base's positions have a length of their own, one more const generic `Q`.
    let n = TypeNames {
        dof: quote!(N),
        nq: if floating { quote!(Q) } else { quote!(N) },
        params: quote!(NPARAMS),
        base: quote!(NBASE),
        state: quote!(M),
        frames: quote!(NFRAMES),
        contact_rows: quote!(CONTACT_ROWS),
        real,
        floating,
        surfaces: false,
    };
    let mut tokens = TokenStream::new();
    let mut seen = std::collections::BTreeSet::new();
    for o in OUTPUTS {
        // A function the table has twice (the external-wrench ones, a chain's and a tree's)
        // once, its wrench of any type: a call written for either kind of robot type-checks.
        if !seen.insert(o.name) {
            continue;
        }
        let name = format_ident!("{}", o.name);
        // The per-frame arguments (wrenches, contact flags) take any type: a call written for
        // a chain's tip or for any number of frames type-checks.
        // Each keeps its place among the arguments, with a type parameter of its own.
        let wrench = |a: &Arg| matches!(a, Arg::TipWrench | Arg::Wrenches | Arg::Contacts | Arg::References);
        let plain: Vec<Arg> = o.args.iter().copied().filter(|a| !wrench(a)).collect();
        let mut any_types = Vec::new();
        let params: Vec<TokenStream> = o
            .args
            .iter()
            .map(|a| {
                if wrench(a) {
                    let (w, name) = (format_ident!("W{}", any_types.len()), format_ident!("_{}", a.name()));
                    any_types.push(w.clone());
                    quote!(#name: #w)
                } else {
                    parameters(&[*a], &n, |_| true)
                }
            })
            .collect();
        let params = quote!(#(#params),*);
        let ret = rust_type(o.shape, &n);
        // `N` only where an argument or the result has it: a const generic that nothing fixes
        // could not be inferred at the call (a floating base's `frame_poses(q)`).
        let velocities =
            |a: &Arg| matches!(a, Arg::Qd | Arg::Qdd | Arg::Tau | Arg::Volts) || (*a == Arg::Q && !floating);
        let has_n = o.shape.has(Dim::Dof)
            || o.shape.has(Dim::State)
            || (!floating && o.shape.has(Dim::Nq))
            || plain.iter().any(velocities);
        let mut generics = if has_n { vec![quote!(const N: usize)] } else { Vec::new() };
        if floating && (o.args.contains(&Arg::Q) || o.shape.has(Dim::Nq)) {
            generics.push(quote!(const Q: usize));
        }
        if o.shape.has(Dim::State) {
            generics.push(quote!(const M: usize));
        }
        generics.extend(any_types.iter().map(|w| quote!(#w)));
        let generics = quote!(<#(#generics),*>);
        tokens.extend(quote! {
            #[allow(clippy::all, missing_docs)]
            pub fn #name #generics(#params) -> #ret {
                ::core::panic!("dyngen: the robot file has errors")
            }
        });
    }
    tokens
}
