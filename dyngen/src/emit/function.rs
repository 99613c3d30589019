//! One function of a module, written: its signature from the table's entry, its statements and
//! its result from the written body (which a batch module reuses over lane vectors), and the
//! helpers a module and a batch module share (the floating base's orientation, whether `tanh`
//! is called). Below both `module.rs` and `batch.rs`.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::constants::Constants;
use super::mirror::Mirror;
use super::options::Scalar;
use super::outputs::{Body, Dim, Output, Shape, Sizes, TypeNames, parameters, rust_type};
use super::rust;
use super::words::Positions;

/// Nests a flat list of results into array literals of the given shape.
fn nest(shape: Shape, sizes: &Sizes, flat: &mut std::vec::IntoIter<TokenStream>) -> TokenStream {
    let take = |flat: &mut std::vec::IntoIter<TokenStream>, n: usize| -> Vec<TokenStream> { flat.take(n).collect() };
    match shape {
        Shape::Scalar => flat.next().expect("one result"),
        Shape::Vector(n) => {
            let v = take(flat, sizes.of(n));
            quote!([#(#v),*])
        }
        Shape::Matrix(r, c) => {
            let rows: Vec<TokenStream> = (0..sizes.of(r))
                .map(|_| {
                    let v = take(flat, sizes.of(c));
                    quote!([#(#v),*])
                })
                .collect();
            quote!([#(#rows),*])
        }
        Shape::Array3(p, r, c) => {
            let planes: Vec<TokenStream> = (0..sizes.of(p)).map(|_| nest(Shape::Matrix(r, c), sizes, flat)).collect();
            quote!([#(#planes),*])
        }
        Shape::Tuple(parts) => {
            let parts: Vec<TokenStream> = parts.iter().map(|p| nest(*p, sizes, flat)).collect();
            quote!((#(#parts),*))
        }
    }
}

/// A body's statements and the function's tail: the results stored into `out` where they are
/// computed where the body says so ([`rust::Body::in_place`], never for a single result), else
/// one value at the end.
fn statements_and_tail(
    body: &rust::Body,
    shape: Shape,
    sizes: &Sizes,
    result: &impl Fn(TokenStream) -> TokenStream,
    mirror: Option<&Mirror>,
    paired_at_the_end: bool,
) -> (Vec<TokenStream>, TokenStream, usize) {
    let n = body.results.len();
    if !body.in_place || !(0..n).any(|k| body.is_bound(k)) {
        let results: Vec<TokenStream> = body.results.iter().cloned().map(result).collect();
        let (stmts, paired) = body.stmts_with(mirror.filter(|_| paired_at_the_end));
        return (stmts, nest(shape, sizes, &mut results.into_iter()), paired);
    }
    let places = places(shape, sizes);
    debug_assert_eq!(places.len(), n);
    let store = |k: usize| {
        let (place, value) = (&places[k], result(body.results[k].clone()));
        quote!(out #place = #value;)
    };
    let mut stmts = vec![{
        let zero = zeros(shape, sizes, &result(quote!(0.0)));
        quote!(let mut out = #zero;)
    }];
    let (bound, paired) = body.stmts_storing(store, mirror);
    stmts.extend(bound);
    stmts.extend((0..n).filter(|&k| !body.is_bound(k) && !body.is_zero(k)).map(store));
    (stmts, quote!(out), paired)
}

/// The place of each entry of a shape, in [`nest`]'s order: `[i]`, `[i][j]`, `.0[i]`.
fn places(shape: Shape, sizes: &Sizes) -> Vec<TokenStream> {
    let index = |i: usize| {
        let i = proc_macro2::Literal::usize_unsuffixed(i);
        quote!([#i])
    };
    match shape {
        Shape::Scalar => vec![TokenStream::new()],
        Shape::Vector(d) => (0..sizes.of(d)).map(index).collect(),
        Shape::Matrix(r, c) => (0..sizes.of(r))
            .flat_map(|i| (0..sizes.of(c)).map(move |j| (i, j)))
            .map(|(i, j)| {
                let (i, j) = (index(i), index(j));
                quote!(#i #j)
            })
            .collect(),
        Shape::Array3(p, r, c) => (0..sizes.of(p))
            .flat_map(|k| {
                let plane = index(k);
                places(Shape::Matrix(r, c), sizes).into_iter().map(move |rest| quote!(#plane #rest))
            })
            .collect(),
        Shape::Tuple(parts) => parts
            .iter()
            .enumerate()
            .flat_map(|(k, part)| {
                let field = proc_macro2::Literal::usize_unsuffixed(k);
                places(*part, sizes).into_iter().map(move |rest| quote!(.#field #rest))
            })
            .collect(),
    }
}

/// A value of a shape with every entry `zero`.
pub(super) fn zeros(shape: Shape, sizes: &Sizes, zero: &TokenStream) -> TokenStream {
    let len = |d: Dim| proc_macro2::Literal::usize_unsuffixed(sizes.of(d));
    match shape {
        Shape::Scalar => zero.clone(),
        Shape::Vector(n) => {
            let n = len(n);
            quote!([#zero; #n])
        }
        Shape::Matrix(r, c) => {
            let (r, c) = (len(r), len(c));
            quote!([[#zero; #c]; #r])
        }
        Shape::Array3(p, r, c) => {
            let (p, r, c) = (len(p), len(r), len(c));
            quote!([[[#zero; #c]; #r]; #p])
        }
        Shape::Tuple(parts) => {
            let parts = parts.iter().map(|p| zeros(*p, sizes, zero));
            quote!((#(#parts),*))
        }
    }
}

/// One function of a module: its entry of the table, and for a function of the model its
/// written body (which a batch module reuses as it is, over lane vectors).
pub(super) struct Function {
    pub output: &'static Output,
    pub body: Option<rust::Body>,
}

/// One function written over the entry type `types.real`, each result passed through `result`.
pub(super) fn function(
    f: &Function,
    types: &TypeNames,
    sizes: &Sizes,
    result: impl Fn(TokenStream) -> TokenStream,
    mirror: Option<&Mirror>,
) -> (TokenStream, usize) {
    let o = f.output;
    let name = format_ident!("{}", o.name);
    let ret = rust_type(o.shape, types);
    let doc = format!(" {}", o.doc);
    match (&f.body, o.body) {
        (Some(body), _) => {
            let params = parameters(o.args, types, |a| !body.reads(a));
            let at_the_end = PAIRED_AT_THE_END.contains(&o.name);
            let (stmts, value, paired) = statements_and_tail(body, o.shape, sizes, &result, mirror, at_the_end);
            let ops = format!(" Cost: {}.", body.ops);
            // A floating base's gravity in its own frame, from q's quaternion.
            let gravity = body.reads_gravity.then(|| quote!(let gravity_base = gravity_in_base(q);));
            let rotation = body.reads_rotation.then(|| quote!(let rotation = base_rotation(q);));
            // Constants such as 0.7071067811865476 are exact values of snapped angles'
            // sines and cosines, not approximations of FRAC_1_SQRT_2 to be replaced.
            let tokens = quote! {
                #[doc = #doc]
                #[doc = ""]
                #[doc = #ops]
                #[must_use]
                #[allow(clippy::approx_constant, clippy::type_complexity)]
                pub fn #name(#params) -> #ret {
                    #gravity
                    #rotation
                    #(#stmts)*
                    #value
                }
            };
            (tokens, paired)
        }
        (None, Body::Rust(write)) => {
            let params = parameters(o.args, types, |_| false);
            let body = write(types);
            let tokens = quote! {
                #[doc = #doc]
                #[must_use]
                #[allow(clippy::type_complexity)]
                pub fn #name(#params) -> #ret {
                    #body
                }
            };
            (tokens, 0)
        }
        (None, Body::Graph(_)) => unreachable!("a function of the model is written before it is emitted"),
    }
}

/// A function of the model written to store its results into `out` (of `slots`' entry type,
/// which is `Slot`) at lanes `chunk`, rather than to return them: a batch body over lane vectors
/// (`types`) whose public function hands it the caller's result, so that no result is built
/// and then copied into place. Each result goes through `result`, then into its place right
/// after its binding where the body stores in place, else after the statements.
///
/// With `raw`, `out` is a raw pointer to the result, which may be uninitialised, and every
/// entry is written, zeros included (an `unsafe fn`: the caller passes a valid pointer, and
/// `Slot::store` writes through it); without, `out` is a reference to a zeroed result and the
/// zeros are not written again.
pub(super) fn function_into(
    f: &Function,
    body: &rust::Body,
    types: &TypeNames,
    slots: &TypeNames,
    sizes: &Sizes,
    result: impl Fn(TokenStream) -> TokenStream,
    raw: bool,
) -> TokenStream {
    let o = f.output;
    let name = format_ident!("{}_into", o.name);
    let out = rust_type(o.shape, slots);
    let params = parameters(o.args, types, |a| !body.reads(a));
    let places = places(o.shape, sizes);
    let store = |k: usize| {
        let (place, value) = (&places[k], result(body.results[k].clone()));
        if raw {
            quote!(Slot::store(&raw mut (*out) #place, #value, chunk);)
        } else {
            quote!(out #place.store(#value, chunk);)
        }
    };
    let n = body.results.len();
    let mut stmts = if body.in_place { body.stmts_storing(store, None).0 } else { body.stmts_with(None).0 };
    let stored_already = |k: usize| body.in_place && body.is_bound(k);
    stmts.extend((0..n).filter(|&k| !stored_already(k) && (raw || !body.is_zero(k))).map(store));
    let gravity = body.reads_gravity.then(|| quote!(let gravity_base = gravity_in_base(q);));
    let rotation = body.reads_rotation.then(|| quote!(let rotation = base_rotation(q);));
    let lints = quote!(#[allow(clippy::approx_constant, clippy::type_complexity, clippy::too_many_arguments)]);
    if raw {
        quote! {
            /// # Safety
            /// `out` points to a result, initialised or not, that nothing else reads or writes
            /// during the call; `chunk` is below `LANES / WIDTH`. Every entry's lanes of this
            /// chunk are written.
            #lints
            #[allow(unsafe_code)]
            pub unsafe fn #name(out: *mut #out, chunk: usize, #params) {
                debug_assert!(chunk < LANES / super::WIDTH);
                // SAFETY: the caller's (see above); the places are in bounds (constant indices).
                unsafe {
                    #gravity
                    #rotation
                    #(#stmts)*
                }
            }
        }
    } else {
        quote! {
            #lints
            pub fn #name(out: &mut #out, chunk: usize, #params) {
                #gravity
                #rotation
                #(#stmts)*
            }
        }
    }
}

/// The functions whose results are kept to the end (not stored in place) that are paired over
/// mirrored limbs all the same: in one program on the floating Talos, ∂τ/∂x took −12% paired
/// and the frames' Jacobians −20% (and ∂q̈/∂x, which calls ∂τ/∂x, −6%). The others measured
/// slower paired: M +5%, the regressor +15%, and ∂q̈/∂x +71% with M's factor paired too.
const PAIRED_AT_THE_END: &[&str] = &["inverse_dynamics_derivatives", "frame_jacobians"];

/// Whether any function calls the kernel's `tanh`. Coulomb friction's smooth form is its one
/// user: a module without it has none.
pub(super) fn uses_tanh(functions: &[Function]) -> bool {
    functions.iter().any(|f| f.body.as_ref().is_some_and(|b| b.ops.tanh > 0))
}

/// Whether any function calls the kernel's `sin_of` or `cos_of` (a coupled joint's `sin(m q)`
/// for a multiplier other than 1 or -1).
pub(super) fn uses_trig(functions: &[Function]) -> bool {
    functions.iter().any(|f| f.body.as_ref().is_some_and(|b| b.ops.trig > 0))
}

/// A floating base's helpers: `gravity_in_base`, the world's gravity in the base frame
/// `R^T g` for the rotation R of q's unit quaternion, and `base_rotation` (each from a graph
/// of its own, so that the world's zero components drop out), over the entry type `real` (a
/// batch's lane vector too), each result passed through `result`.
pub(super) fn orientation_items(
    world_gravity: [f64; 3],
    scalar: Scalar,
    real: &TokenStream,
    result: impl Fn(&TokenStream) -> TokenStream,
) -> TokenStream {
    use crate::sym::{Graph, Var};
    let mut g = Graph::new(vec![0.0; 7]);
    let [x, y, z, w] = [3u8, 4, 5, 6].map(|k| g.var(Var::Q(k)));
    let two = |g: &mut Graph, a: (crate::sym::Id, crate::sym::Id), b: (crate::sym::Id, crate::sym::Id), sign: f64| {
        let (p, r) = (g.mul(a.0, a.1), g.mul(b.0, b.1));
        g.linear([(p, 2.0), (r, 2.0 * sign)], 0.0)
    };
    let one_less = |g: &mut Graph, a: crate::sym::Id, b: crate::sym::Id| {
        let (p, r) = (g.mul(a, a), g.mul(b, b));
        g.linear([(p, -2.0), (r, -2.0)], 1.0)
    };
    // R of the unit quaternion (x, y, z, w), row-major.
    let r = [
        [one_less(&mut g, y, z), two(&mut g, (x, y), (w, z), -1.0), two(&mut g, (x, z), (w, y), 1.0)],
        [two(&mut g, (x, y), (w, z), 1.0), one_less(&mut g, x, z), two(&mut g, (y, z), (w, x), -1.0)],
        [two(&mut g, (x, z), (w, y), -1.0), two(&mut g, (y, z), (w, x), 1.0), one_less(&mut g, x, y)],
    ];
    let roots: Vec<crate::sym::Id> =
        (0..3).map(|i| g.linear((0..3).map(|k| (r[k][i], world_gravity[k])), 0.0)).collect();
    // The world's gravity and the quaternion's 2s: numbers in place, as no robot's edit moves them.
    let body = rust::body(&g, &roots, Positions::Joints, &mut Constants::in_place(scalar));
    let stmts = &body.stmts();
    let results: Vec<TokenStream> = body.results.iter().map(&result).collect();
    let entries: Vec<crate::sym::Id> = r.iter().flatten().copied().collect();
    let rotation = rust::body(&g, &entries, Positions::Joints, &mut Constants::in_place(scalar));
    let r_stmts = &rotation.stmts();
    let r: Vec<TokenStream> = rotation.results.iter().map(&result).collect();
    let rows = [0, 1, 2].map(|i| {
        let row = &r[3 * i..3 * i + 3];
        quote!([#(#row),*])
    });
    let rotation_doc = format!(
        " The base's orientation R (base to world) from q's unit quaternion `q[3..7]` = (x, y, z, w), `[row][col]`. Cost: {}.",
        rotation.ops
    );
    let doc = format!(
        " Gravity in the base frame, `R^T g` for the world's `g = {world_gravity:?}` and the rotation R (base to world) of q's unit quaternion `q[3..7]`. Cost: {}.",
        body.ops
    );
    quote! {
        #[doc = #doc]
        #[inline(always)]
        #[allow(clippy::approx_constant, dead_code)]
        fn gravity_in_base(q: &[#real; NQ]) -> [#real; 3] {
            #(#stmts)*
            [#(#results),*]
        }
        #[doc = #rotation_doc]
        #[inline(always)]
        #[allow(dead_code)]
        fn base_rotation(q: &[#real; NQ]) -> [[#real; 3]; 3] {
            #(#r_stmts)*
            [#(#rows),*]
        }
    }
}
