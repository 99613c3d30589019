//! The expansion of `dyngen_macros::dynamics!`, as an ordinary function that tests can call.
//!
//! `dynamics!("robots/puma560.toml")`, `dynamics!("robots/puma560.toml", nalgebra = true)`,
//! `dynamics!("robots/panda.urdf", tip = "panda_hand", base = "panda_link0", gravity = [0.0, 0.0, -9.81])`.
//! The path is relative to the calling crate's `CARGO_MANIFEST_DIR`.

use std::path::{Path, PathBuf};

use proc_macro2::{Group, Ident, Literal, Punct, Span, TokenStream, TokenTree};
use quote::quote;
use syn::parse::{Parse, ParseStream};
use syn::{LitStr, Token};

use crate::emit::{self, Options};
use crate::robot::UrdfOptions;

pub mod cache;

/// The macro's arguments.
pub struct Args {
    /// The robot file as written.
    pub path: LitStr,
    /// Emission options given after the path.
    pub options: Options,
    /// URDF chain options given after the path.
    pub urdf: UrdfOptions,
    /// Where each option's value is written, for errors about it.
    pub spans: Vec<(String, Span)>,
    /// Every fault in the options (an unknown name, a bad value), each at its place: the
    /// macro reports them all, with a stub after them.
    pub errors: Option<syn::Error>,
    /// Where each entry of a list option is written (the `frames`' strings), for errors about
    /// one of them.
    pub item_spans: Vec<(String, Vec<Span>)>,
}

fn number(e: &syn::Expr) -> syn::Result<f64> {
    match e {
        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Float(f), .. }) => f.base10_parse(),
        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(i), .. }) => i.base10_parse::<i64>().map(|v| v as f64),
        syn::Expr::Unary(syn::ExprUnary { op: syn::UnOp::Neg(_), expr, .. }) => number(expr).map(|v| -v),
        other => Err(syn::Error::new_spanned(other, "expected a number")),
    }
}

/// The options, each with the values it takes, as the error about an unknown one lists them.
const OPTIONS: &[(&str, &str)] = &[
    ("nalgebra", "true|false"),
    ("identification", "true|false"),
    ("derivatives", "true|false"),
    ("contact_derivatives", "true|false"),
    ("std", "true|false"),
    ("scalar", "\"f64\"|\"f32\""),
    ("lanes", "4|8"),
    ("mirror_lanes", "true|false"),
    ("smooth_coulomb", "0.01"),
    ("floating_base", "true"),
    ("tip", "\"link\""),
    ("base", "\"link\""),
    ("frames", "[\"link\", ..]"),
    ("surface_contacts", "[\"link\", ..]"),
    ("mimic", "\"independent\""),
    ("friction", "false"),
    ("gravity", "[x, y, z]"),
    ("snap_tolerance", "1e-9"),
    ("physical_consistency", "\"error\"|\"warn\""),
];

/// The options that apply to URDF files only, from `tip` on in [`OPTIONS`].
const FIRST_URDF_OPTION: usize = 10;

/// Where an expression starts: its first token's span (an error there points at the value, as
/// rustc points at one token), or `fallback` for an empty one.
fn first_span(e: &syn::Expr, fallback: Span) -> Span {
    quote::ToTokens::to_token_stream(e).into_iter().next().map_or(fallback, |t| t.span())
}

fn boolean(e: &syn::Expr) -> syn::Result<bool> {
    match e {
        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Bool(b), .. }) => Ok(b.value),
        other => Err(syn::Error::new_spanned(other, "expected `true` or `false`")),
    }
}

fn string(e: &syn::Expr) -> syn::Result<&LitStr> {
    match e {
        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) => Ok(s),
        other => Err(syn::Error::new_spanned(other, "expected a string literal")),
    }
}

fn array<'e>(e: &'e syn::Expr, what: &str) -> syn::Result<Vec<&'e syn::Expr>> {
    match e {
        syn::Expr::Array(a) => Ok(a.elems.iter().collect()),
        other => Err(syn::Error::new_spanned(other, format!("expected an array: {what}"))),
    }
}

/// A list option's strings, each entry's place kept in `item_spans` for errors about it.
fn names(
    item_spans: &mut Vec<(String, Vec<Span>)>,
    key: &syn::Ident,
    value: &syn::Expr,
    what: &str,
) -> syn::Result<Vec<String>> {
    let entries = array(value, what)?;
    let spans = entries.iter().map(|e| first_span(e, key.span())).collect();
    item_spans.push((key.to_string(), spans));
    entries
        .into_iter()
        .map(|e| match e {
            syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) => Ok(s.value()),
            other => Err(syn::Error::new_spanned(other, what)),
        })
        .collect()
}

impl Args {
    /// Sets one option from its value, or says what is wrong with it at its place.
    fn set(&mut self, key: &syn::Ident, value: &syn::Expr) -> syn::Result<()> {
        let Args { options, urdf, item_spans, .. } = self;
        match key.to_string().as_str() {
            "nalgebra" => options.nalgebra = boolean(value)?,
            "identification" => options.identification = boolean(value)?,
            "derivatives" => options.derivatives = boolean(value)?,
            "contact_derivatives" => options.contact_derivatives = boolean(value)?,
            "std" => options.std = boolean(value)?,
            "mirror_lanes" => options.mirror_lanes = boolean(value)?,
            "scalar" => {
                let v = string(value)?;
                options.scalar = crate::Scalar::parse(&v.value())
                    .ok_or_else(|| syn::Error::new(v.span(), "scalar is \"f64\" or \"f32\""))?;
            }
            "lanes" => {
                let n = match value {
                    syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(i), .. }) => i.base10_parse::<u64>()?,
                    other => return Err(syn::Error::new_spanned(other, "lanes is 4 or 8")),
                };
                options.lanes =
                    Some(crate::Lanes::new(n).ok_or_else(|| syn::Error::new_spanned(value, "lanes is 4 or 8"))?);
            }
            "smooth_coulomb" => {
                let scale = number(value)?;
                crate::robot::check_smooth_coulomb(scale).map_err(|m| syn::Error::new_spanned(value, m))?;
                options.smooth_coulomb = Some(scale);
            }
            "floating_base" => urdf.floating_base = boolean(value)?,
            "tip" => urdf.tip = Some(string(value)?.value()),
            "mimic" => {
                let v = string(value)?;
                urdf.mimic_independent = match v.value().as_str() {
                    "coupled" => false,
                    "independent" => true,
                    _ => return Err(syn::Error::new(v.span(), "mimic is \"coupled\" or \"independent\"")),
                };
            }
            "frames" => {
                urdf.frames = Some(names(item_spans, key, value, "frames are link names: [\"left_hand\", ..]")?)
            }
            "surface_contacts" => {
                urdf.surface_contacts =
                    names(item_spans, key, value, "surface_contacts are frames' link names: [\"left_sole_link\", ..]")?
            }
            "base" => urdf.base = Some(string(value)?.value()),
            "friction" => urdf.joint_friction = boolean(value)?,
            "physical_consistency" => {
                let v = string(value)?;
                urdf.strict_consistency = match v.value().as_str() {
                    "error" => true,
                    "warn" => false,
                    _ => return Err(syn::Error::new(v.span(), "physical_consistency is \"error\" or \"warn\"")),
                };
            }
            "snap_tolerance" => {
                let t = number(value)?;
                let max = crate::robot::MAX_SNAP_TOLERANCE;
                if !(0.0..max).contains(&t) {
                    let message = format!("snap_tolerance is in [0, {max:e}): larger would change geometry");
                    return Err(syn::Error::new_spanned(value, message));
                }
                urdf.snap_tolerance = Some(t);
            }
            "gravity" => {
                let values = array(value, "gravity takes three numbers [x, y, z]")?
                    .into_iter()
                    .map(number)
                    .collect::<syn::Result<Vec<f64>>>()?;
                urdf.gravity = values
                    .try_into()
                    .map_err(|_| syn::Error::new_spanned(value, "gravity takes three numbers [x, y, z]"))?;
            }
            other => {
                let names: Vec<&str> = OPTIONS.iter().map(|(n, _)| *n).collect();
                let mut hint = crate::robot::did_you_mean(other, &names);
                // A shortened or lengthened name (`floating` for `floating_base`).
                if hint.is_empty() {
                    if let Some(n) = names.iter().find(|n| n.starts_with(other) || other.starts_with(*n)) {
                        hint = format!(", did you mean `{n}`?");
                    }
                }
                let lead = if hint.is_empty() { ": the".to_string() } else { format!("{hint} The") };
                let list = |range: std::ops::Range<usize>| -> String {
                    OPTIONS[range].iter().map(|(n, v)| format!("`{n} = {v}`")).collect::<Vec<_>>().join(", ")
                };
                return Err(syn::Error::new(
                    key.span(),
                    format!(
                        "unknown option `{other}`{lead} options are {}, and for URDF files {}",
                        list(0..FIRST_URDF_OPTION),
                        list(FIRST_URDF_OPTION..OPTIONS.len())
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl Parse for Args {
    /// The path, then every `key = value`: a syntax error stops the reading, and every option
    /// that is unknown or has a bad value is reported, each at its place ([`Args::errors`]).
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let path: LitStr = input.parse()?;
        let mut pairs: Vec<(syn::Ident, syn::Expr)> = Vec::new();
        while !input.is_empty() {
            input.parse::<Token![,]>()?;
            if input.is_empty() {
                break;
            }
            let key: syn::Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            let value: syn::Expr = input.parse()?;
            pairs.push((key, value));
        }
        let mut args = Args {
            path,
            options: Options::default(),
            urdf: UrdfOptions::default(),
            spans: Vec::new(),
            errors: None,
            item_spans: Vec::new(),
        };
        for (key, value) in &pairs {
            args.spans.push((key.to_string(), first_span(value, key.span())));
            if let Err(e) = args.set(key, value) {
                match &mut args.errors {
                    Some(all) => all.combine(e),
                    None => args.errors = Some(e),
                }
            }
        }
        Ok(args)
    }
}

/// Expands the macro: parse the arguments, then serve the cached expansion ([`cache`]) or
/// generate (and cache it), or report errors at the literal. `lex` reads a cached expansion's
/// text back into tokens: the macro passes the compiler's own lexer
/// (`proc_macro::TokenStream::from_str`), which skips the check that proc-macro2's parsing
/// makes first with a lexer of its own, the larger part of a hit's time.
pub fn expand(input: TokenStream, lex: impl FnOnce(&str) -> Option<TokenStream>) -> TokenStream {
    let written = input.to_string();
    let args: Args = match syn::parse2(input) {
        Ok(a) => a,
        Err(e) => return e.into_compile_error(),
    };
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from).unwrap_or_default();
    let cache = args.errors.is_none().then(|| cache::Cache::for_macro(&written, &manifest)).flatten();
    if let Some(entry) = cache.as_ref().and_then(cache::Cache::lookup) {
        if let Some(tokens) = lex(&entry.tokens) {
            return finish(&args, tokens, &entry.files, &entry.warnings);
        }
    }
    expand_cached(&args, &manifest, cache.as_ref())
}

/// Expands with an explicit manifest folder, without the cache.
pub fn expand_with(args: &Args, manifest_dir: &Path) -> TokenStream {
    expand_cached(args, manifest_dir, None)
}

/// The module's tokens at the path literal's place, after the tracked files and before the
/// warnings: the expansion, generated or cached.
fn finish(args: &Args, tokens: TokenStream, files: &[PathBuf], warnings: &[String]) -> TokenStream {
    // Every token at the path literal's place (with the call site's resolution): a span over
    // several lines, which a formatted invocation has, makes clippy's line-based lints
    // (`possible_missing_comma`) misfire on every `[a - b, ..]`.
    let tokens = respan(tokens, Span::call_site().located_at(args.path.span()));
    // Makes cargo rebuild the calling crate when any file the robot was read from changes
    // (`proc_macro::tracked` is unstable; askama does the same).
    let tracked = files.iter().map(|f| f.to_string_lossy().into_owned());
    // Each warning about the robot reaches the build as a deprecation warning at the path
    // literal (the one kind of warning a macro can raise on stable Rust).
    let warnings = warnings.iter().enumerate().map(|(k, w)| {
        proc_macro_warning::FormattedWarning::new_deprecated(
            format!("dyngen_warning_{k}"),
            format!(
                "{w}\n(a warning of dyngen's about the robot file; `#[allow(deprecated)]` on the module silences it)"
            ),
            args.path.span(),
        )
    });
    // Placed in a block whose clippy lints are off (the warning's carrier is a unit `let`),
    // rustc's own lints on, so that the deprecation shows.
    let warnings: Vec<_> = warnings.collect();
    let warnings = (!warnings.is_empty()).then(|| {
        quote! {
            #[allow(clippy::all, clippy::pedantic, clippy::nursery, clippy::restriction)]
            const _: () = { #(#warnings)* };
        }
    });
    quote! {
        #(const _: &[u8] = include_bytes!(#tracked);)*
        #tokens
        #warnings
    }
}

/// [`expand_with`], storing a generated expansion in `cache` when there is one.
fn expand_cached(args: &Args, manifest_dir: &Path, cache: Option<&cache::Cache>) -> TokenStream {
    let display = args.path.value();
    let full = manifest_dir.join(&display);
    if let Some(e) = &args.errors {
        // Every bad option, then a stub with the file's DOF where it can be read, so that the
        // options' errors are the only ones.
        let dof =
            crate::load_with(&full, &display, &args.urdf).map(|r| r.dof()).ok().or_else(|| joints_of_dh_table(&full));
        let stub = stub_of(args, dof, &full);
        let error = e.to_compile_error();
        return quote!(#error #stub);
    }
    let robot = crate::load_with(&full, &display, &args.urdf);
    let result = robot.and_then(|robot| match in_fallback(|| crate::generate(&robot, &args.options)) {
        Ok(module) => Ok((robot, module)),
        Err(e) => Err(e.with_dof(robot.dof())),
    });
    match result {
        Ok((robot, module)) => {
            let warnings: Vec<String> = module.warnings.iter().map(ToString::to_string).collect();
            if let Some(cache) = cache {
                let text = in_fallback(|| module.tokens.to_string());
                cache.store(&cache::Entry { tokens: text, warnings: warnings.clone(), files: robot.files.clone() });
            }
            finish(args, module.tokens, &robot.files, &warnings)
        }
        Err(e) => {
            // A fault in an option's value (an unknown `tip`) at that value; the file's at the
            // path literal, all of them in one message.
            // A fault in one entry of a list (a frame's name) at that entry's string.
            let at_option = |d: &crate::Diagnostic| {
                let entry = d.option.zip(d.item).and_then(|(o, k)| {
                    args.item_spans.iter().find(|(name, _)| name == o).and_then(|(_, spans)| spans.get(k).copied())
                });
                entry.or_else(|| d.option.and_then(|o| args.spans.iter().find(|(k, _)| k == o)).map(|(_, span)| *span))
            };
            let (in_options, in_file): (Vec<_>, Vec<_>) = e.diagnostics.iter().partition(|d| at_option(d).is_some());
            let mut errors: Vec<syn::Error> =
                in_options.iter().map(|d| syn::Error::new(at_option(d).expect("partitioned"), d.to_string())).collect();
            if !in_file.is_empty() {
                let message: Vec<String> = in_file.iter().map(|d| d.to_string()).collect();
                errors.push(syn::Error::new(args.path.span(), message.join("\n")));
            }
            let error: TokenStream = errors.into_iter().map(|e| e.into_compile_error()).collect();
            // A stub with the chain's DOF when it could be read (generic otherwise), so that
            // the error above is the only one.
            let dof = e.dof.or_else(|| joints_of_dh_table(&full));
            let stub = stub_of(args, dof, &full);
            quote!(#error #stub)
        }
    }
}

/// Runs `f` with proc-macro2's own token types rather than the compiler's.
///
/// Inside a proc macro, every token, and every stream that `quote!` builds and joins, is
/// otherwise a call across the bridge into the compiler: the emitter builds millions of small
/// streams for a large robot. `respan` turns the result into the compiler's tokens, one call per
/// group.
fn in_fallback<T>(f: impl FnOnce() -> T) -> T {
    struct Restore;
    impl Drop for Restore {
        fn drop(&mut self) {
            proc_macro2::fallback::unforce();
        }
    }
    proc_macro2::fallback::force();
    let _restore = Restore;
    f()
}

/// The tokens, every one (and every group's delimiters) with `span`, rebuilt as the tokens of
/// the running proc-macro2 (the compiler's inside a proc macro, whatever `tokens` were built as).
fn respan(tokens: TokenStream, span: Span) -> TokenStream {
    tokens
        .into_iter()
        .map(|t| -> TokenTree {
            match t {
                TokenTree::Group(g) => {
                    let mut inner = Group::new(g.delimiter(), respan(g.stream(), span));
                    inner.set_span(span);
                    inner.into()
                }
                TokenTree::Ident(i) => {
                    let name = i.to_string();
                    match name.strip_prefix("r#") {
                        Some(raw) => Ident::new_raw(raw, span),
                        None => Ident::new(&name, span),
                    }
                    .into()
                }
                TokenTree::Punct(p) => {
                    let mut out = Punct::new(p.as_char(), p.spacing());
                    out.set_span(span);
                    out.into()
                }
                TokenTree::Literal(l) => {
                    let text = l.to_string();
                    let mut out = match text.parse::<usize>() {
                        Ok(n) if n.to_string() == text => Literal::usize_unsuffixed(n),
                        _ => text.parse().expect("a literal's text reads back as a literal"),
                    };
                    out.set_span(span);
                    out.into()
                }
            }
        })
        .collect()
}

/// The stub that follows the errors: `dof` when it is known, the layout the options (or a TOML
/// file's own key) float, and the frames and surfaces the options name.
fn stub_of(args: &Args, dof: Option<usize>, full: &Path) -> TokenStream {
    let floating = args.urdf.floating_base || floats_by_its_key(full);
    let frames = args.urdf.frames.as_deref().unwrap_or(&[]);
    emit::stub(dof, &args.options, floating, frames, &args.urdf.surface_contacts)
}

/// Whether a TOML file says `floating_base = true` at its top, so that the stub has the
/// floating layout: read as text, since the file has faults.
fn floats_by_its_key(path: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(path) else { return false };
    path.extension().is_some_and(|e| e == "toml")
        && text.lines().take_while(|l| !l.trim_start().starts_with('[')).any(|l| {
            let l = l.split('#').next().unwrap_or("");
            l.split_once('=').is_some_and(|(k, v)| k.trim() == "floating_base" && v.trim() == "true")
        })
}

/// For a DH-table TOML file too broken to read, the number of its `[[joints]]` tables: what the
/// user's code most likely expects `DOF` to be.
fn joints_of_dh_table(path: &Path) -> Option<usize> {
    let text = std::fs::read_to_string(path).ok()?;
    let is_dh =
        path.extension().is_some_and(|e| e == "toml") && !text.lines().any(|l| l.trim_start().starts_with("urdf"));
    is_dh.then(|| text.lines().filter(|l| l.trim() == "[[joints]]").count())
}
