//! The items around the functions: the module's constants, and the `@generated` file header.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::options::Scalar;
use super::words;
use crate::lagrange::MotorConstants;

/// `DOF`, the coordinate counts `NJ`, `NQ` and `NV`, and `JOINT_NAMES`. On a floating base
/// `q` has the base's position and quaternion before the joints (`NQ = 7 + NJ`), and the
/// velocities its twist (`NV = 6 + NJ`); on a fixed base all four are the joint count.
pub fn constants(robot_name: &str, names: &[String], floating: bool) -> TokenStream {
    let nj = Literal::usize_unsuffixed(names.len());
    let counts = if floating {
        let (nq, nv) = (Literal::usize_unsuffixed(names.len() + 7), Literal::usize_unsuffixed(names.len() + 6));
        let doc =
            format!(" Degrees of freedom of `{robot_name}` on its floating base: the velocity coordinates, `NV`.");
        quote! {
            #[doc = #doc]
            pub const DOF: usize = NV;
            /// The joints (`JOINT_NAMES`).
            pub const NJ: usize = #nj;
            /// The position coordinates: `q = [x, y, z, qx, qy, qz, qw, joints..]`, the base's
            /// position in the world and the unit quaternion of its orientation (base to world),
            /// then the joints.
            pub const NQ: usize = #nq;
            /// The velocity coordinates: `[v, w, joints..]`, the base's linear and angular
            /// velocity in its own frame (Pinocchio's free flyer), then the joints'. Accelerations
            /// and torques follow the same layout, the base's six the wrench `[f, n]` on it.
            pub const NV: usize = #nv;
        }
    } else {
        let doc = format!(" Degrees of freedom of `{robot_name}`.");
        quote! {
            #[doc = #doc]
            pub const DOF: usize = #nj;
            /// The joints: `DOF` on a fixed base.
            pub const NJ: usize = DOF;
            /// The position coordinates: `DOF` on a fixed base.
            pub const NQ: usize = DOF;
            /// The velocity coordinates: `DOF` on a fixed base.
            pub const NV: usize = DOF;
        }
    };
    quote! {
        #counts
        /// The joint names, from base to tip.
        pub const JOINT_NAMES: [&str; NJ] = [#(#names),*];
    }
}

/// `POSITION_LIMITS`, `VELOCITY_LIMITS` and `EFFORT_LIMITS`, per coordinate, with infinities
/// where the file gives none.
pub fn limit_constants(
    position: &[Option<[f64; 2]>],
    velocity: &[Option<f64>],
    effort: &[Option<f64>],
    scalar: Scalar,
) -> TokenStream {
    let real = scalar.ty();
    let value = |v: Option<f64>, infinite: TokenStream| match v {
        Some(v) => words::float_signed(v, scalar),
        None => quote!(#real::#infinite),
    };
    let position = position.iter().map(|l| {
        let lo = value(l.map(|l| l[0]), quote!(NEG_INFINITY));
        let hi = value(l.map(|l| l[1]), quote!(INFINITY));
        quote!([#lo, #hi])
    });
    let velocity = velocity.iter().map(|v| value(*v, quote!(INFINITY)));
    let effort = effort.iter().map(|v| value(*v, quote!(INFINITY)));
    quote! {
        /// Each joint's position limits `[lower, upper]` (rad or m), infinite where the file
        /// gives none (a continuous joint, a TOML joint without `limits`). The functions do not
        /// enforce them.
        #[allow(clippy::approx_constant)]
        pub const POSITION_LIMITS: [[#real; 2]; NJ] = [#(#position),*];
        /// Each joint's velocity limit (rad/s or m/s), from a URDF's `<limit velocity>`;
        /// infinite where none (or 0) is given.
        pub const VELOCITY_LIMITS: [#real; NJ] = [#(#velocity),*];
        /// Each joint's effort limit (N·m or N), from a URDF's `<limit effort>`; infinite where
        /// none (or 0) is given.
        pub const EFFORT_LIMITS: [#real; NJ] = [#(#effort),*];
    }
}

/// `NFRAMES` and `FRAMES`: the frames `frame_poses` and `frame_jacobians` give.
pub fn frame_constants(names: &[String], surfaces: &[bool]) -> TokenStream {
    let n = Literal::usize_unsuffixed(names.len());
    let rows = Literal::usize_unsuffixed(contact_rows(surfaces));
    quote! {
        /// The number of named frames.
        pub const NFRAMES: usize = #n;
        /// The named frames (links of the robot file), in the order `frame_poses` and
        /// `frame_jacobians` give them.
        pub const FRAMES: [&str; NFRAMES] = [#(#names),*];
        /// Which frames hold a surface contact (the option `surface_contacts`): a contact there
        /// holds the frame's whole motion (Pinocchio's CONTACT_6D in LOCAL_WORLD_ALIGNED), a
        /// point's holds its origin (CONTACT_3D).
        pub const SURFACE_CONTACTS: [bool; NFRAMES] = [#(#surfaces),*];
        /// The rows of each contact's force in the contact functions: 3 (world-axis force), or
        /// 6 (force, then torque about the frame's origin) when any frame holds a surface.
        pub const CONTACT_ROWS: usize = #rows;
    }
}

/// A contact's rows: 6 when any frame holds a surface, 3 otherwise.
pub fn contact_rows(surfaces: &[bool]) -> usize {
    if surfaces.contains(&true) { 6 } else { 3 }
}

/// `PARENTS`, a floating base's tree of velocity coordinates (Featherstone's lambda): the base's
/// six a chain at the root, each joint's coordinate under its parent joint's, or under the
/// base's last. M's entry `[i][j]` (i > j) is structurally zero unless `j` is among `i`'s
/// ancestors; the factorisation of M at run time follows it.
pub fn parent_constants(parents: &[Option<usize>]) -> TokenStream {
    let entries = parents.iter().map(|p| match p {
        Some(p) => {
            let p = Literal::usize_unsuffixed(*p);
            quote!(Some(#p))
        }
        None => quote!(None),
    });
    quote! {
        /// Each velocity coordinate's parent in the tree the coordinates form (Featherstone's
        /// lambda): the base's six a chain at the root, each joint under its parent joint, or
        /// under the base's last coordinate. `mass_matrix(q)[i][j]` with `j < i` is zero unless
        /// `j` is an ancestor of `i`.
        pub const PARENTS: [Option<usize>; NV] = [#(#entries),*];
    }
}

/// `NMIMIC` and `MIMIC_JOINTS`: the joints that follow others, `q = multiplier q_primary +
/// offset`, which are not coordinates.
pub fn mimic_constants(mimics: &[(String, String, f64, f64)]) -> TokenStream {
    let n = Literal::usize_unsuffixed(mimics.len());
    let rows = mimics.iter().map(|(name, primary, m, o)| {
        let (m, o) = (words::float_signed(*m, Scalar::F64), words::float_signed(*o, Scalar::F64));
        quote!((#name, #primary, #m, #o))
    });
    quote! {
        /// The number of mimic joints.
        pub const NMIMIC: usize = #n;
        /// The mimic joints, each `(name, primary, multiplier, offset)` with `q = multiplier *
        /// q_primary + offset`: they move bodies of the tree but are not coordinates (not in
        /// `JOINT_NAMES`).
        pub const MIMIC_JOINTS: [(&str, &str, f64, f64); NMIMIC] = [#(#rows),*];
    }
}

/// The standard parameters (names and this robot's values) and the base parameters' names.
pub fn parameter_constants(standard: &[(String, f64)], base: &[String], scalar: Scalar) -> TokenStream {
    let real = scalar.ty();
    let (np, nb) = (Literal::usize_unsuffixed(standard.len()), Literal::usize_unsuffixed(base.len()));
    let names = standard.iter().map(|(n, _)| n);
    let values = standard.iter().map(|(_, v)| words::float_signed(*v, scalar));
    quote! {
        /// The number of standard parameters: ten per body, then four per joint.
        pub const NPARAMS: usize = #np;
        /// The standard parameters: per body `[m, mx, my, mz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]`
        /// (first moments `m c` and the inertia about the link frame's origin, in the link
        /// frame; products of inertia as tensor elements), then per joint `[Ia, fv, fcp, fcn]`
        /// (reflected rotor inertia, viscous coefficient, Coulomb levels for qd > 0 and qd < 0).
        pub const PARAM_NAMES: [&str; NPARAMS] = [#(#names),*];
        /// This robot's own standard parameters.
        pub const PARAMS: [#real; NPARAMS] = [#(#values),*];
        /// The number of base parameters: the rank of the regressor over generic states.
        pub const NBASE: usize = #nb;
        /// The base parameters, each written as the combination of standard parameters it is.
        pub const BASE_PARAM_NAMES: [&str; NBASE] = [#(#base),*];
    }
}

/// The DC-motor constants, per joint.
pub fn motor_constants(motors: &[MotorConstants], scalar: Scalar) -> TokenStream {
    let real = scalar.ty();
    let gain = motors.iter().map(|m| words::float_signed(m.gain, scalar));
    let emf = motors.iter().map(|m| words::float_signed(m.emf, scalar));
    let damping = motors.iter().map(|m| words::float_signed(m.damping, scalar));
    quote! {
        /// Joint-side DC-motor gain N K_T / R per joint (torque per volt).
        pub const MOTOR_GAIN: [#real; NJ] = [#(#gain),*];
        /// Back-EMF per joint velocity, N K_E (volt per rad/s or per m/s).
        pub const MOTOR_EMF: [#real; NJ] = [#(#emf),*];
        /// Electrical damping N^2 K_T K_E / R per joint.
        pub const MOTOR_DAMPING: [#real; NJ] = [#(#damping),*];
    }
}

/// The lints a user crate may turn on that generated code cannot satisfy: its items go unused,
/// its constants are long literals, its functions are long, its docs name symbols without
/// backticks. Lints do not look into a macro's expansion, so the macro's module needs none of
/// this; a file that `include!` reads is the crate's own code, so each of its items carries it.
/// (`warnings` covers every lint at warn level, `-D warnings` included; the clippy groups, those
/// a crate denies by name, and the deny-by-default correctness lints.)
const ALLOW: &str = "#[allow(warnings, clippy::all, clippy::pedantic, clippy::nursery, clippy::restriction)]";

/// The module as formatted source text with its `@generated` header, as `dyngen::Builder`
/// writes it: the macro's items, each with the `ALLOW` attribute.
pub fn format_file(source: &str, tokens: &TokenStream) -> String {
    let mut file: syn::File =
        syn::parse2(tokens.clone()).unwrap_or_else(|e| panic!("emitted tokens parse as a Rust file: {e}"));
    // (syn's Clone impls are off, to keep builds lean: parsed afresh for each item.)
    let allow = || syn::parse::Parser::parse_str(syn::Attribute::parse_outer, ALLOW).expect("the allow list parses");
    for item in &mut file.items {
        if let Some(attrs) = item_attrs(item) {
            attrs.extend(allow());
        }
    }
    let body = prettyplease::unparse(&file);
    format!(
        "// @generated by dyngen {} from `{}`. DO NOT EDIT.\n// Closed-form Lagrange-Euler dynamics; regenerate by rebuilding.\n\n{}",
        env!("CARGO_PKG_VERSION"),
        source,
        body
    )
}

/// An item's attributes, for the kinds of item a module has.
fn item_attrs(item: &mut syn::Item) -> Option<&mut Vec<syn::Attribute>> {
    match item {
        syn::Item::Const(i) => Some(&mut i.attrs),
        syn::Item::Fn(i) => Some(&mut i.attrs),
        syn::Item::Mod(i) => Some(&mut i.attrs),
        syn::Item::Static(i) => Some(&mut i.attrs),
        syn::Item::Struct(i) => Some(&mut i.attrs),
        syn::Item::Type(i) => Some(&mut i.attrs),
        syn::Item::Use(i) => Some(&mut i.attrs),
        syn::Item::Impl(i) => Some(&mut i.attrs),
        syn::Item::Trait(i) => Some(&mut i.attrs),
        syn::Item::Enum(i) => Some(&mut i.attrs),
        _ => None,
    }
}
