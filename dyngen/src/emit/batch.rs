//! The `batch` submodule (`lanes = 4 | 8`): every function of the module over `LANES` states at
//! once, in structure-of-arrays layout (`q: &[[f64; LANES]; DOF]`, joint-major, lane-minor).
//!
//! The bodies are the scalar module's own statements, unchanged, evaluated over a private lane
//! vector `V` (`[f64; WIDTH]`, aligned to its width) whose operators act lane by lane and take
//! plain literals. Every lane thus performs the same IEEE operations in the same order as the
//! scalar function on that lane's state, and gets the same bits; `fma` and the sines and
//! cosines call the scalar kernel per lane. The code is straight-line over fixed-size arrays,
//! which LLVM's SLP vectoriser turns into vector instructions with no dependency.
//!
//! The public functions convert the arrays to lane vectors and back (copies the optimiser
//! folds) around a private submodule `lanes`, which holds the bodies over `V`. A body computes
//! over `WIDTH` lanes at once: all of them, except for eight f64 lanes on a target without
//! AVX-512, where two AVX2 vectors per value would spill and the body runs twice over four.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::function::{Function, function, function_into, orientation_items, uses_tanh, uses_trig, zeros};
use super::integrators::support_items;
use super::options::{Lanes, Options, Scalar};
use super::outputs::{ArgType, Dim, Shape, Sizes, TypeNames, parameters, rust_type};

/// The `batch` submodule of a module whose functions are `functions`.
pub(super) fn items(
    functions: &[Function],
    sizes: &Sizes,
    options: &Options,
    lanes: Lanes,
    world_gravity: Option<[f64; 3]>,
) -> TokenStream {
    let r = options.scalar.ty();
    let count = Literal::usize_unsuffixed(lanes.count());
    // Eight f64 lanes are one AVX-512 vector, but two AVX2 ones, and a body over two-register
    // values spills: without AVX-512 the bodies run twice over four lanes (`split`).
    let split = matches!((options.scalar, lanes), (Scalar::F64, Lanes::Eight));
    let width = if split {
        quote! {
            /// The lanes each body computes over at once: all eight with AVX-512, else four
            /// (twice), which fit one AVX2 vector.
            #[cfg(target_feature = "avx512f")]
            const WIDTH: usize = 8;
            /// The lanes each body computes over at once: all eight with AVX-512, else four
            /// (twice), which fit one AVX2 vector.
            #[cfg(not(target_feature = "avx512f"))]
            const WIDTH: usize = 4;
        }
    } else {
        quote! {
            /// The lanes each body computes over at once: all of them.
            const WIDTH: usize = LANES;
        }
    };
    // Whether the module may hold `unsafe` (`mirror_lanes = false` promises none): then the
    // lane vector is a register where the target has one, and the bodies write each result
    // into the caller's uninitialised one, where a zeroed result cost the Panda's four-lane
    // `batch::regressor` half its time (22 KB of `memset` per call, rewritten).
    let raw = options.mirror_lanes;
    let vector = lane_vector(options, lanes, split, raw);
    // The lane vector's operators and helpers are `#[inline]`, not `#[inline(always)]`: an
    // optimised build inlines them all the same (the Panda's batch module, native, release:
    // the same calls and 151,160 against 151,280 lines of assembly), and a debug build no
    // longer inlines each of tens of thousands of operator calls (that module's debug build:
    // 15.6 -> 4.8 s, 1.0 -> 0.49 GB).
    let cat = if split {
        quote! {
            /// An entry over eight lanes from the two halves the body computed.
            #[cfg(not(target_feature = "avx512f"))]
            #[allow(dead_code)]
            #[inline]
            fn cat(a: V, b: V) -> [f64; LANES] {
                let [a0, a1, a2, a3] = a.lanes();
                let [b0, b1, b2, b3] = b.lanes();
                [a0, a1, a2, a3, b0, b1, b2, b3]
            }
        }
    } else {
        TokenStream::new()
    };
    // The fast path of the lanes' `sin_cos`. Over f32 lanes, `map` writes the result in
    // place, where a zeroed array filled in a loop was copied out: the Panda's f32
    // `batch::mass_matrix` over eight lanes 149 -> 116 ns a call, its τ 177 -> 152 ns (AVX2,
    // one binary holding both). Over f64 lanes the same `map` was slower (the Panda's
    // four-lane `mass_matrix` 129 -> 164 ns, eight lanes 274 -> 325 ns), so there the loop stays.
    let slow_path = quote! {
        let x: [[#r; WIDTH]; M] = ::core::array::from_fn(|j| x[j].lanes());
        let (mut s, mut c) = ([[0.0; WIDTH]; M], [[0.0; WIDTH]; M]);
        for l in 0..WIDTH {
            let lane: [(#r, #r); M] = super::sin_cos(::core::array::from_fn(|j| x[j][l]));
            for (j, (sj, cj)) in lane.into_iter().enumerate() {
                (s[j][l], c[j][l]) = (sj, cj);
            }
        }
        for (o, (s, c)) in out.iter_mut().zip(s.into_iter().zip(c)) {
            *o = (V::of(s), V::of(c));
        }
    };
    let by_fast_path = match options.scalar {
        Scalar::F32 => quote! {
            if fast {
                return x.map(|v| {
                    let (v, mut s, mut c) = (v.lanes(), [0.0; WIDTH], [0.0; WIDTH]);
                    for l in 0..WIDTH {
                        (s[l], c[l]) = super::sin_cos_reduced(v[l]);
                    }
                    (V::of(s), V::of(c))
                });
            }
            let mut out = [(zero, zero); M];
            #slow_path
            out
        },
        Scalar::F64 => quote! {
            let mut out = [(zero, zero); M];
            if fast {
                for (o, v) in out.iter_mut().zip(x) {
                    let (v, mut s, mut c) = (v.lanes(), [0.0; WIDTH], [0.0; WIDTH]);
                    for l in 0..WIDTH {
                        (s[l], c[l]) = super::sin_cos_reduced(v[l]);
                    }
                    *o = (V::of(s), V::of(c));
                }
            } else {
                #slow_path
            }
            out
        },
    };
    let lane_types = TypeNames::module(quote!(V), sizes);
    let public = TypeNames::module(quote!([#r; LANES]), sizes);
    // On a floating base, the functions written in Rust rather than from the model (integrate,
    // its Jacobians, the steps, the contacts) branch on each state's values: each lane goes
    // through the scalar function; so do the contact functions on either base (their solve
    // drops a vanishing pivot). The others run over the lanes, their orientation helpers too.
    let floating = world_gravity.is_some();
    let inner: Vec<TokenStream> = functions
        .iter()
        .map(|f| {
            let contacts = f.output.args.contains(&super::outputs::Arg::Contacts);
            match &f.body {
                None if floating || contacts => lanewise(f, &lane_types),
                None => function(f, &lane_types, sizes, |x| quote!(lift(#x)), None).0,
                Some(body) => {
                    let mut items = function_into(f, body, &lane_types, &public, sizes, |x| quote!(lift(#x)), raw);
                    items.extend(by_value(f, &lane_types, raw));
                    items
                }
            }
        })
        .collect();
    // The integrators' helpers serve the functions that run over the lanes (on a fixed base).
    let support = if floating { TokenStream::new() } else { support_items(&lane_types) };
    let orientation = world_gravity.map(|g| orientation_items(g, options.scalar, &quote!(V), |x| quote!(lift(#x))));

    let wrappers = functions.iter().map(|f| wrapper(f, &public, sizes, split, raw));
    let (tanh, use_tanh) = if uses_tanh(functions) {
        let item = quote! {
            /// The scalar kernel's `tanh`, lane by lane.
            #[inline]
            fn tanh(x: V) -> V {
                V::of(x.lanes().map(super::tanh))
            }
        };
        (
            item,
            quote!(
                use super::tanh;
            ),
        )
    } else {
        (TokenStream::new(), TokenStream::new())
    };
    let (trig, use_trig) = if uses_trig(functions) {
        let item = quote! {
            /// The scalar kernel's `sin_of` and `cos_of`, lane by lane.
            #[inline]
            fn sin_of(x: V) -> V {
                V::of(x.lanes().map(super::sin_of))
            }
            #[inline]
            fn cos_of(x: V) -> V {
                V::of(x.lanes().map(super::cos_of))
            }
        };
        (
            item,
            quote!(
                use super::{cos_of, sin_of};
            ),
        )
    } else {
        (TokenStream::new(), TokenStream::new())
    };
    let slot = if raw {
        quote! {
            trait Slot {
                /// # Safety
                /// `at` points to an entry of a result, which may be uninitialised, and
                /// `chunk` is below `LANES / WIDTH`.
                unsafe fn store(at: *mut Self, v: V, chunk: usize);
            }

            #[allow(unsafe_code)]
            impl Slot for [#r; LANES] {
                #[inline]
                unsafe fn store(at: *mut [#r; LANES], v: V, chunk: usize) {
                    // SAFETY: the caller's; lanes `chunk * WIDTH ..` of the entry are within it.
                    unsafe { at.cast::<[#r; WIDTH]>().add(chunk).write(v.lanes()) }
                }
            }
        }
    } else {
        quote! {
            trait Slot {
                fn store(&mut self, v: V, chunk: usize);
            }

            impl Slot for [#r; LANES] {
                #[inline]
                fn store(&mut self, v: V, chunk: usize) {
                    self[chunk * WIDTH..chunk * WIDTH + WIDTH].copy_from_slice(&v.lanes());
                }
            }
        }
    };
    let doc = format!(
        " The module's functions over {n} states at once: each argument and result one dimension \
         wider, lane-minor (`q: &[[{r}; {n}]; DOF]`, `[{r}; DOF]` becomes `[[{r}; {n}]; DOF]`). \
         Lane `l` of every result equals the scalar function on lane `l` of the arguments, bit \
         for bit.",
        n = lanes.count(),
        r = options.scalar.name(),
    );
    quote! {
        #[doc = #doc]
        pub mod batch {
            #[allow(unused_imports)]
            use super::*;

            /// The number of states each function takes at once.
            pub const LANES: usize = #count;

            #width

            #vector

            impl V {
                /// Lanes `chunk * WIDTH ..` of an argument.
                #[inline]
                fn at(x: &[#r; LANES], chunk: usize) -> V {
                    V::of(::core::array::from_fn(|l| x[chunk * WIDTH + l]))
                }

                /// Lanes `chunk * WIDTH ..` of each entry of an argument (a loop, which
                /// inlines, where `map` is a call that copies).
                #[allow(dead_code)]
                #[inline]
                fn all<const N: usize>(x: &[[#r; LANES]; N], chunk: usize) -> [V; N] {
                    let mut out = [V::ZERO; N];
                    for (o, x) in out.iter_mut().zip(x) {
                        *o = V::at(x, chunk);
                    }
                    out
                }
            }

            #cat

            /// A body's result over `WIDTH` lanes (a lane vector, or arrays and tuples of them),
            /// written into its place in the result over all lanes.
            /// (And read back from it: `take`.)
            trait Part: Sized {
                type Whole: Copy;
                const ZERO: Self::Whole;
                fn put(&self, whole: &mut Self::Whole, at: usize);
                fn take(whole: &Self::Whole, at: usize) -> Self;
            }

            impl Part for V {
                type Whole = [#r; LANES];
                const ZERO: [#r; LANES] = [0.0; LANES];
                #[inline]
                fn put(&self, whole: &mut [#r; LANES], at: usize) {
                    whole[at..at + WIDTH].copy_from_slice(&self.lanes());
                }
                #[inline]
                fn take(whole: &[#r; LANES], at: usize) -> V {
                    V::at(whole, at / WIDTH)
                }
            }

            impl<P: Part, const N: usize> Part for [P; N] {
                type Whole = [P::Whole; N];
                const ZERO: Self::Whole = [P::ZERO; N];
                #[inline]
                fn put(&self, whole: &mut Self::Whole, at: usize) {
                    for (p, w) in self.iter().zip(whole.iter_mut()) {
                        p.put(w, at);
                    }
                }
                #[inline]
                fn take(whole: &Self::Whole, at: usize) -> Self {
                    ::core::array::from_fn(|k| P::take(&whole[k], at))
                }
            }

            impl<A: Part, B: Part> Part for (A, B) {
                type Whole = (A::Whole, B::Whole);
                const ZERO: Self::Whole = (A::ZERO, B::ZERO);
                #[inline]
                fn put(&self, whole: &mut Self::Whole, at: usize) {
                    self.0.put(&mut whole.0, at);
                    self.1.put(&mut whole.1, at);
                }
                #[inline]
                fn take(whole: &Self::Whole, at: usize) -> Self {
                    (A::take(&whole.0, at), B::take(&whole.1, at))
                }
            }

            impl<A: Part, B: Part, C: Part> Part for (A, B, C) {
                type Whole = (A::Whole, B::Whole, C::Whole);
                const ZERO: Self::Whole = (A::ZERO, B::ZERO, C::ZERO);
                #[inline]
                fn put(&self, whole: &mut Self::Whole, at: usize) {
                    self.0.put(&mut whole.0, at);
                    self.1.put(&mut whole.1, at);
                    self.2.put(&mut whole.2, at);
                }
                #[inline]
                fn take(whole: &Self::Whole, at: usize) -> Self {
                    (A::take(&whole.0, at), B::take(&whole.1, at), C::take(&whole.2, at))
                }
            }

            impl<A: Part, B: Part, C: Part, D: Part, E: Part, F: Part> Part for (A, B, C, D, E, F) {
                type Whole = (A::Whole, B::Whole, C::Whole, D::Whole, E::Whole, F::Whole);
                const ZERO: Self::Whole = (A::ZERO, B::ZERO, C::ZERO, D::ZERO, E::ZERO, F::ZERO);
                #[inline]
                fn put(&self, whole: &mut Self::Whole, at: usize) {
                    self.0.put(&mut whole.0, at);
                    self.1.put(&mut whole.1, at);
                    self.2.put(&mut whole.2, at);
                    self.3.put(&mut whole.3, at);
                    self.4.put(&mut whole.4, at);
                    self.5.put(&mut whole.5, at);
                }
                #[inline]
                fn take(whole: &Self::Whole, at: usize) -> Self {
                    (
                        A::take(&whole.0, at),
                        B::take(&whole.1, at),
                        C::take(&whole.2, at),
                        D::take(&whole.3, at),
                        E::take(&whole.4, at),
                        F::take(&whole.5, at),
                    )
                }
            }

            /// An entry of a batch function's result, into which a body over `WIDTH` lanes stores
            /// its lane vector at `chunk` (lanes `chunk * WIDTH ..`).
            #slot

            /// A value over `WIDTH` lanes (a lane vector, or arrays and tuples of them), read and
            /// written one lane at a time: what a function that runs lane by lane takes and gives.
            #[allow(dead_code)]
            trait Lane: Copy {
                type Scalar: Copy;
                const ZERO: Self;
                fn get(&self, l: usize) -> Self::Scalar;
                fn set(&mut self, l: usize, x: Self::Scalar);
            }

            impl Lane for V {
                type Scalar = #r;
                const ZERO: V = V::ZERO;
                #[inline]
                fn get(&self, l: usize) -> #r {
                    self.lanes()[l]
                }
                #[inline]
                fn set(&mut self, l: usize, x: #r) {
                    let mut lanes = self.lanes();
                    lanes[l] = x;
                    *self = V::of(lanes);
                }
            }

            impl<P: Lane, const N: usize> Lane for [P; N] {
                type Scalar = [P::Scalar; N];
                const ZERO: Self = [P::ZERO; N];
                #[inline]
                fn get(&self, l: usize) -> Self::Scalar {
                    ::core::array::from_fn(|k| self[k].get(l))
                }
                #[inline]
                fn set(&mut self, l: usize, x: Self::Scalar) {
                    for (p, x) in self.iter_mut().zip(x) {
                        p.set(l, x);
                    }
                }
            }

            impl<A: Lane, B: Lane> Lane for (A, B) {
                type Scalar = (A::Scalar, B::Scalar);
                const ZERO: Self = (A::ZERO, B::ZERO);
                #[inline]
                fn get(&self, l: usize) -> Self::Scalar {
                    (self.0.get(l), self.1.get(l))
                }
                #[inline]
                fn set(&mut self, l: usize, x: Self::Scalar) {
                    self.0.set(l, x.0);
                    self.1.set(l, x.1);
                }
            }

            impl<A: Lane, B: Lane, C: Lane> Lane for (A, B, C) {
                type Scalar = (A::Scalar, B::Scalar, C::Scalar);
                const ZERO: Self = (A::ZERO, B::ZERO, C::ZERO);
                #[inline]
                fn get(&self, l: usize) -> Self::Scalar {
                    (self.0.get(l), self.1.get(l), self.2.get(l))
                }
                #[inline]
                fn set(&mut self, l: usize, x: Self::Scalar) {
                    self.0.set(l, x.0);
                    self.1.set(l, x.1);
                    self.2.set(l, x.2);
                }
            }

            impl<A: Lane, B: Lane, C: Lane, D: Lane, E: Lane, F: Lane> Lane for (A, B, C, D, E, F) {
                type Scalar = (A::Scalar, B::Scalar, C::Scalar, D::Scalar, E::Scalar, F::Scalar);
                const ZERO: Self = (A::ZERO, B::ZERO, C::ZERO, D::ZERO, E::ZERO, F::ZERO);
                #[inline]
                fn get(&self, l: usize) -> Self::Scalar {
                    (self.0.get(l), self.1.get(l), self.2.get(l), self.3.get(l), self.4.get(l), self.5.get(l))
                }
                #[inline]
                fn set(&mut self, l: usize, x: Self::Scalar) {
                    self.0.set(l, x.0);
                    self.1.set(l, x.1);
                    self.2.set(l, x.2);
                    self.3.set(l, x.3);
                    self.4.set(l, x.4);
                    self.5.set(l, x.5);
                }
            }

            /// The result over all lanes of a body run on each `WIDTH` of them in turn.
            #[allow(dead_code)]
            #[inline]
            fn gather<P: Part>(mut body: impl FnMut(usize) -> P) -> P::Whole {
                let mut whole = P::ZERO;
                for chunk in 0..LANES / WIDTH {
                    body(chunk).put(&mut whole, chunk * WIDTH);
                }
                whole
            }

            /// A value as a lane vector: literals are splatted.
            #[allow(dead_code)]
            #[inline]
            fn lift(x: impl Into<V>) -> V {
                x.into()
            }

            /// The scalar kernel's `coulomb`, lane by lane (a select).
            #[allow(dead_code)]
            #[inline]
            fn coulomb(x: V, plus: #r, minus: #r) -> V {
                V::of(x.lanes().map(|v| super::coulomb(v, plus, minus)))
            }

            #tanh
            #trig

            /// The scalar kernel's `sin_cos` of every lane's angles. When every angle of every
            /// lane is within the fast path, each goes through the inlined reduction, which
            /// vectorises across lanes; otherwise each lane's angles go through the scalar
            /// batch as that lane's scalar call would.
            #[allow(dead_code)]
            #[inline(never)]
            fn sin_cos<const M: usize>(x: [V; M]) -> [(V, V); M] {
                let zero = V::from(0.0);
                // Every comparison, not the first that fails: a branch-free reduction that
                // vectorises, where `all` branched once per angle and lane.
                let mut fast = true;
                for v in &x {
                    for a in v.lanes() {
                        fast &= a.abs() <= super::SIN_COS_FAST;
                    }
                }
                #by_fast_path
            }

            /// The module's functions over lane vectors.
            mod lanes {
                #[allow(unused_imports)]
                use super::super::*;
                #[allow(unused_imports)]
                use super::{V, coulomb, fma, lift, sin_cos};
                #[allow(unused_imports)]
                use super::{LANES, Lane, Part, Slot};
                #use_tanh
                #use_trig
                #support
                #orientation
                #(#inner)*
            }

            #(#wrappers)*
        }
    }
}

/// A function over lane vectors that runs the scalar function on each lane in turn.
fn lanewise(f: &Function, lane_types: &TypeNames) -> TokenStream {
    let o = f.output;
    let name = format_ident!("{}", o.name);
    let params = parameters(o.args, lane_types, |_| false);
    let ret = rust_type(o.shape, lane_types);
    let args = o.args.iter().map(|a| {
        let n = format_ident!("{}", a.name());
        match a.ty() {
            ArgType::Scalar => quote!(#n.get(l)),
            ArgType::Array(_) | ArgType::Matrix(..) => quote!(&#n.get(l)),
            ArgType::Flags(_) => quote!(#n),
        }
    });
    quote! {
        #[allow(clippy::type_complexity)]
        pub fn #name(#params) -> #ret {
            let mut out: #ret = Lane::ZERO;
            for l in 0..super::WIDTH {
                out.set(l, super::super::#name(#(#args),*));
            }
            out
        }
    }
}

/// A model function over lane vectors by value, for the Rust-written functions that call it
/// (the integrators): its `_into` form's result at lanes `0..WIDTH`, read back.
fn by_value(f: &Function, lane_types: &TypeNames, raw: bool) -> TokenStream {
    let o = f.output;
    let (name, into) = (format_ident!("{}", o.name), format_ident!("{}_into", o.name));
    let params = parameters(o.args, lane_types, |_| false);
    let ret = rust_type(o.shape, lane_types);
    let args = o.args.iter().map(|a| format_ident!("{}", a.name()));
    let (call, lint) = if raw {
        // SAFETY: `whole` is a whole result, and chunk 0 is in every batch.
        (quote!(unsafe { #into(&raw mut whole, 0, #(#args),*) };), quote!(#[allow(unsafe_code)]))
    } else {
        (quote!(#into(&mut whole, 0, #(#args),*);), TokenStream::new())
    };
    quote! {
        #lint
        #[allow(dead_code, clippy::type_complexity)]
        pub fn #name(#params) -> #ret {
            let mut whole = <#ret as Part>::ZERO;
            #call
            Part::take(&whole, 0)
        }
    }
}

/// Outputs with more entries than this are gathered into the result by a loop over the bodies
/// (`gather`) even where the body runs twice; smaller ones are then written out entry by entry
/// (see [`wrapper`]).
const WRITTEN_OUT: usize = 256;

/// The public batch function: the arguments as lane vectors, the inner function, the result
/// back as arrays.
///
/// A function of the model has its body write into the result (`lanes::NAME_into`, one call
/// per chunk of `WIDTH` lanes); where the body runs twice (eight f64 lanes without AVX-512),
/// the chunks are filled by one call of a function that is not inlined there (`fill`), so that
/// the result is built in the caller's return slot rather than on the stack and copied out.
///
/// A function written in Rust (its lanes computed by `lanes::NAME`, by value): where one body
/// computes every lane, `gather` moves its result into place, and LLVM has the body write
/// straight into the caller's return slot. Where it runs twice, `gather` zeroes the whole
/// result, copies each half into it and copies it out again: on the Panda's
/// `batch::mass_matrix`, before its body wrote in place, those three 3 KB `memset` and
/// `memcpy` calls took a third of the call. There the result is an array expression with one
/// entry per `f64` (up to [`WRITTEN_OUT`] of them), the two halves' lane vectors joined
/// (`cat`), which rustc builds in the return slot from the halves' results (498 -> 387 ns per
/// call on that function then). The same written-out form where one body computes every lane
/// was slower than `gather` (the Panda's `mass_matrix` over four lanes 157 -> 197 ns): it
/// copies each entry where `gather` copies nothing.
fn wrapper(f: &Function, public: &TypeNames, sizes: &Sizes, split: bool, raw: bool) -> TokenStream {
    let o = f.output;
    let name = format_ident!("{}", o.name);
    let params = parameters(o.args, public, |_| false);
    let ret = rust_type(o.shape, public);
    let args = |chunk: TokenStream| -> Vec<TokenStream> {
        o.args
            .iter()
            .map(|a| {
                let n = format_ident!("{}", a.name());
                match a.ty() {
                    ArgType::Scalar => quote!(V::at(&#n, #chunk)),
                    ArgType::Array(_) => quote!(&V::all(#n, #chunk)),
                    ArgType::Matrix(..) => quote!(&#n.map(|row| row.map(|x| V::at(&x, #chunk)))),
                    // Flags are the same for every lane.
                    ArgType::Flags(_) => quote!(#n),
                }
            })
            .collect()
    };
    let call = |chunk: TokenStream| {
        let args = args(chunk);
        quote!(lanes::#name(#(#args),*))
    };
    let doc = format!(" [`super::{}`] over `LANES` states.", o.name);
    // A function of the model stores into the result where its body computes each entry.
    if f.body.is_some() {
        let into = format_ident!("{}_into", o.name);
        let args = args(quote!(chunk));
        let names: Vec<_> = o.args.iter().map(|a| format_ident!("{}", a.name())).collect();
        // The chunks are filled by one call of `fill`. Where the bodies run twice (eight f64
        // lanes without AVX-512), two calls in the public function kept LLVM from building the
        // result in the caller's return slot: it was built on the stack and copied out (13.8 KB
        // a call for the UR5's Christoffel symbols, 1.6x the four-lane time per state), so
        // there `fill` is not inlined; where one body computes every lane, it is.
        let fill_attr = if split {
            quote!(#[cfg_attr(not(target_feature = "avx512f"), inline(never))])
        } else {
            quote!(#[inline(always)])
        };
        if raw {
            return quote! {
                #[doc = #doc]
                #[must_use]
                #[allow(unsafe_code, clippy::type_complexity)]
                pub fn #name(#params) -> #ret {
                    /// Each chunk's body in turn, writing into `out`.
                    ///
                    /// # Safety
                    /// `out` points to a result that nothing else reads or writes meanwhile.
                    #fill_attr
                    unsafe fn fill(out: *mut #ret, #params) {
                        for chunk in 0..LANES / WIDTH {
                            // SAFETY: as `fill`'s, and `chunk` below LANES / WIDTH.
                            unsafe { lanes::#into(out, chunk, #(#args),*) };
                        }
                    }
                    let mut out = ::core::mem::MaybeUninit::<#ret>::uninit();
                    // SAFETY: `out` is this call's own.
                    unsafe { fill(out.as_mut_ptr(), #(#names),*) };
                    // SAFETY: each chunk's body wrote every entry's lanes of that chunk.
                    unsafe { out.assume_init() }
                }
            };
        }
        let zero = zeros(o.shape, sizes, &quote!([0.0; LANES]));
        return quote! {
            #[doc = #doc]
            #[must_use]
            #[allow(clippy::type_complexity)]
            pub fn #name(#params) -> #ret {
                /// Each chunk's body in turn, writing into `out`.
                #fill_attr
                fn fill(out: &mut #ret, #params) {
                    for chunk in 0..LANES / WIDTH {
                        lanes::#into(out, chunk, #(#args),*);
                    }
                }
                let mut out: #ret = #zero;
                fill(&mut out, #(#names),*);
                out
            }
        };
    }
    let item = |cfg: TokenStream, body: TokenStream| {
        quote! {
            #cfg
            #[doc = #doc]
            #[must_use]
            #[allow(clippy::type_complexity)]
            pub fn #name(#params) -> #ret {
                #body
            }
        }
    };
    let gathered = {
        let body = call(quote!(chunk));
        quote!(gather(|chunk| #body))
    };
    if !split || o.shape.len(sizes) > WRITTEN_OUT {
        return item(TokenStream::new(), gathered);
    }
    let (first, second) = (call(quote!(0)), call(quote!(1)));
    let joined = written_out(o.shape, sizes, quote!(), &|at| quote!(cat(a #at, b #at)));
    let mut items = item(quote!(#[cfg(target_feature = "avx512f")]), gathered);
    items.extend(item(
        quote!(#[cfg(not(target_feature = "avx512f"))]),
        quote! {
            let a = #first;
            let b = #second;
            #joined
        },
    ));
    items
}

/// An expression of `shape` whose entry at each index path `at` (such as `[2][3]`, or `.1[0]`
/// in a tuple) is `entry(at)`.
fn written_out(
    shape: Shape,
    sizes: &Sizes,
    at: TokenStream,
    entry: &dyn Fn(&TokenStream) -> TokenStream,
) -> TokenStream {
    let along = |n: Dim, inner: &dyn Fn(TokenStream) -> TokenStream| {
        let entries = (0..sizes.of(n)).map(|i| {
            let i = Literal::usize_unsuffixed(i);
            inner(quote!(#at[#i]))
        });
        quote!([#(#entries),*])
    };
    match shape {
        Shape::Scalar => entry(&at),
        Shape::Vector(n) => along(n, &|at| entry(&at)),
        Shape::Matrix(r, c) => along(r, &|at| written_out(Shape::Vector(c), sizes, at, entry)),
        Shape::Array3(p, r, c) => along(p, &|at| written_out(Shape::Matrix(r, c), sizes, at, entry)),
        Shape::Tuple(parts) => {
            let parts = parts.iter().enumerate().map(|(k, part)| {
                let k = Literal::usize_unsuffixed(k);
                written_out(*part, sizes, quote!(#at.#k), entry)
            });
            quote!((#(#parts),*))
        }
    }
}

/// One native vector type the lane vector `V` is on a target: where `cfg` holds, `V` wraps
/// `ty` (`core::arch::x86_64`), whose intrinsics are `{prefix}{op}_{suffix}`.
struct Native {
    cfg: TokenStream,
    ty: TokenStream,
    prefix: &'static str,
    suffix: &'static str,
}

/// The native vector types of a batch over these lanes, each under its target feature (which
/// also decides `WIDTH`).
fn natives(scalar: Scalar, lanes: Lanes) -> Vec<Native> {
    let native = |cfg: TokenStream, ty: &str, prefix, suffix| {
        let ty = format_ident!("{}", ty);
        Native { cfg, ty: quote!(::core::arch::x86_64::#ty), prefix, suffix }
    };
    match (scalar, lanes) {
        (Scalar::F64, Lanes::Four) => {
            vec![native(quote!(all(target_arch = "x86_64", target_feature = "avx")), "__m256d", "_mm256_", "pd")]
        }
        (Scalar::F64, Lanes::Eight) => vec![
            native(quote!(all(target_arch = "x86_64", target_feature = "avx512f")), "__m512d", "_mm512_", "pd"),
            native(
                quote!(all(target_arch = "x86_64", not(target_feature = "avx512f"), target_feature = "avx")),
                "__m256d",
                "_mm256_",
                "pd",
            ),
        ],
        (Scalar::F32, Lanes::Four) => {
            vec![native(quote!(all(target_arch = "x86_64", target_feature = "sse")), "__m128", "_mm_", "ps")]
        }
        (Scalar::F32, Lanes::Eight) => {
            vec![native(quote!(all(target_arch = "x86_64", target_feature = "avx")), "__m256", "_mm256_", "ps")]
        }
    }
}

/// The lane vector `V` over `WIDTH` lanes and its operators.
///
/// With `native` (the module may hold `unsafe`), on x86-64 with AVX (SSE for four f32
/// lanes, AVX-512 for eight f64 lanes computed at once) `V` is one vector register and each
/// operator one intrinsic: every statement of a body is then a vector instruction whatever
/// the body's size, where over an array LLVM's SLP vectoriser had to find the vectors again
/// and gave up on the largest bodies (the regressor, the derivatives). Elsewhere, and
/// without `native`, `V` is an array whose operators act lane by lane. Both compute each
/// lane's IEEE operations as the scalar function does: the same bits, `fma` fused exactly where
/// the scalar kernel's is (with the `fma` target feature, in a std module).
fn lane_vector(options: &Options, lanes: Lanes, split: bool, native: bool) -> TokenStream {
    let r = options.scalar.ty();
    let bytes = lanes.count()
        * match options.scalar {
            Scalar::F64 => 8,
            Scalar::F32 => 4,
        };
    let natives = if native { natives(options.scalar, lanes) } else { Vec::new() };
    let cfgs: Vec<&TokenStream> = natives.iter().map(|n| &n.cfg).collect();
    let array_cfg = if cfgs.is_empty() { TokenStream::new() } else { quote!(#[cfg(not(any(#(#cfgs),*)))]) };
    let align = Literal::usize_unsuffixed(bytes);
    let repr = if split {
        quote! {
            #[cfg_attr(target_feature = "avx512f", repr(C, align(64)))]
            #[cfg_attr(not(target_feature = "avx512f"), repr(C, align(32)))]
        }
    } else {
        quote!(#[repr(C, align(#align))])
    };
    let doc = quote! {
        /// One entry over `WIDTH` lanes. Its operators act lane by lane and take plain
        /// literals on either side, so that the scalar module's statements compile over it as
        /// they are.
    };
    let mut items = quote! {
        #array_cfg
        #doc
        #[derive(Clone, Copy)]
        #repr
        struct V([#r; WIDTH]);

        #array_cfg
        impl V {
            /// Every lane `x`.
            #[inline]
            fn splat(x: #r) -> V {
                V([x; WIDTH])
            }
            /// The lanes as an array.
            #[inline]
            fn lanes(self) -> [#r; WIDTH] {
                self.0
            }
            /// A vector of the array's lanes.
            #[inline]
            fn of(x: [#r; WIDTH]) -> V {
                V(x)
            }
            /// Zero on every lane.
            const ZERO: V = V([0.0; WIDTH]);
        }

        #array_cfg
        macro_rules! lane_op {
            ($op:ident, $f:ident, $sym:tt) => {
                impl<R: Into<V>> ::core::ops::$op<R> for V {
                    type Output = V;
                    #[inline]
                    fn $f(self, rhs: R) -> V {
                        let rhs = rhs.into();
                        V(::core::array::from_fn(|l| self.0[l] $sym rhs.0[l]))
                    }
                }
            };
        }

        #array_cfg
        impl ::core::ops::Neg for V {
            type Output = V;
            #[inline]
            fn neg(self) -> V {
                V(self.0.map(|x| -x))
            }
        }

        /// The scalar kernel's `fma`, lane by lane.
        #array_cfg
        #[allow(dead_code)]
        #[inline]
        fn fma(a: impl Into<V>, b: impl Into<V>, c: impl Into<V>) -> V {
            let (a, b, c) = (a.into(), b.into(), c.into());
            V(::core::array::from_fn(|l| super::fma(a.0[l], b.0[l], c.0[l])))
        }
    };
    for n in &natives {
        let Native { cfg, ty, prefix, suffix } = n;
        let op = |name: &str| format_ident!("{}{}_{}", prefix, name, suffix);
        let (add, sub, mul, div, set1, fmadd) = (op("add"), op("sub"), op("mul"), op("div"), op("set1"), op("fmadd"));
        // AVX-512F has no floating-point xor (that is AVX-512DQ): the sign flips go through
        // the integer one.
        let xor = if *prefix == "_mm512_" {
            quote! {{
                use ::core::arch::x86_64::{_mm512_castpd_si512, _mm512_castsi512_pd, _mm512_xor_si512};
                let sign = _mm512_castpd_si512(::core::arch::x86_64::#set1(-0.0));
                _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(self.0), sign))
            }}
        } else {
            let xor = op("xor");
            quote!(::core::arch::x86_64::#xor(self.0, ::core::arch::x86_64::#set1(-0.0)))
        };
        // The scalar kernel's `fma` is `mul_add` with the `fma` feature in a std module, and a
        // product then a sum otherwise.
        let fused = if options.std {
            quote! {
                #[cfg(target_feature = "fma")]
                {
                    unsafe { V(::core::arch::x86_64::#fmadd(a.0, b.0, c.0)) }
                }
                #[cfg(not(target_feature = "fma"))]
                {
                    a * b + c
                }
            }
        } else {
            quote!(a * b + c)
        };
        items.extend(quote! {
            #[cfg(#cfg)]
            #doc
            #[derive(Clone, Copy)]
            struct V(#ty);

            // SAFETY, for every `unsafe` block of `V`'s items: the intrinsics are those of the
            // target feature the type's `cfg` requires, enabled for the whole build; none
            // touches memory, and the transmutes are between a vector and an array of its size.
            #[cfg(#cfg)]
            #[allow(unsafe_code)]
            impl V {
                /// Every lane `x`.
                #[inline]
                fn splat(x: #r) -> V {
                    unsafe { V(::core::arch::x86_64::#set1(x)) }
                }
                /// The lanes as an array.
                #[inline]
                fn lanes(self) -> [#r; WIDTH] {
                    unsafe { ::core::mem::transmute::<#ty, [#r; WIDTH]>(self.0) }
                }
                /// A vector of the array's lanes.
                #[inline]
                fn of(x: [#r; WIDTH]) -> V {
                    unsafe { V(::core::mem::transmute::<[#r; WIDTH], #ty>(x)) }
                }
                /// Zero on every lane.
                const ZERO: V = unsafe { V(::core::mem::transmute::<[#r; WIDTH], #ty>([0.0; WIDTH])) };
            }

            #[cfg(#cfg)]
            macro_rules! lane_op {
                ($op:ident, $f:ident, $intrinsic:ident) => {
                    impl<R: Into<V>> ::core::ops::$op<R> for V {
                        type Output = V;
                        #[inline]
                        #[allow(unsafe_code)]
                        fn $f(self, rhs: R) -> V {
                            unsafe { V(::core::arch::x86_64::$intrinsic(self.0, rhs.into().0)) }
                        }
                    }
                };
            }

            #[cfg(#cfg)]
            impl ::core::ops::Neg for V {
                type Output = V;
                /// The sign bit flipped, as the scalar negation does.
                #[inline]
                #[allow(unsafe_code)]
                fn neg(self) -> V {
                    unsafe { V(#xor) }
                }
            }

            /// The scalar kernel's `fma`, lane by lane.
            #[cfg(#cfg)]
            #[allow(dead_code, unsafe_code)]
            #[inline]
            fn fma(a: impl Into<V>, b: impl Into<V>, c: impl Into<V>) -> V {
                let (a, b, c): (V, V, V) = (a.into(), b.into(), c.into());
                #fused
            }
        });
        // The operators by intrinsic name, under this type's cfg.
        items.extend(quote! {
            #[cfg(#cfg)]
            lane_op!(Add, add, #add);
            #[cfg(#cfg)]
            lane_op!(Sub, sub, #sub);
            #[cfg(#cfg)]
            lane_op!(Mul, mul, #mul);
            #[cfg(#cfg)]
            lane_op!(Div, div, #div);
        });
    }
    let array_ops = quote! {
        #array_cfg
        lane_op!(Add, add, +);
        #array_cfg
        lane_op!(Sub, sub, -);
        #array_cfg
        lane_op!(Mul, mul, *);
        #array_cfg
        lane_op!(Div, div, /);
    };
    items.extend(array_ops);
    items.extend(quote! {
        impl From<#r> for V {
            #[inline]
            fn from(x: #r) -> V {
                V::splat(x)
            }
        }

        macro_rules! scalar_op {
            ($op:ident, $f:ident) => {
                impl ::core::ops::$op<V> for #r {
                    type Output = V;
                    #[inline]
                    fn $f(self, rhs: V) -> V {
                        ::core::ops::$op::$f(V::splat(self), rhs)
                    }
                }
            };
        }
        scalar_op!(Add, add);
        scalar_op!(Sub, sub);
        scalar_op!(Mul, mul);
        scalar_op!(Div, div);
    });
    items
}
