//! The types a module is written in, at the bottom of `emit/`: the dimensions of arguments
//! and results, the sizes they stand for in one module, and how types are written
//! ([`TypeNames`]), which both the table of outputs and the Rust-written functions use.

use proc_macro2::TokenStream;
use quote::quote;

/// A dimension of a result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// The number of velocity coordinates, `DOF = NV`: the joints', and a floating base's six.
    Dof,
    /// The number of position coordinates, `NQ`: `DOF`, or `DOF + 1` on a floating base (its
    /// orientation is a quaternion).
    Nq,
    /// The number of standard parameters, `NPARAMS = 14 DOF`.
    Params,
    /// The number of base parameters, `NBASE`.
    Base,
    /// A fixed size, such as 4 for a homogeneous transform.
    Fixed(usize),
    /// The state `(q, qd)`: `2 DOF`, written as a literal.
    State,
    /// The number of named frames, `NFRAMES`.
    Frames,
    /// The rows of a contact, `CONTACT_ROWS`: 3 (a point's force), or 6 (force and torque)
    /// when any frame holds a surface contact.
    ContactRows,
}

/// The sizes the dimensions stand for in one module.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sizes {
    /// Velocity coordinates.
    pub dof: usize,
    /// Position coordinates.
    pub nq: usize,
    /// Standard parameters.
    pub params: usize,
    /// Base parameters.
    pub base: usize,
    /// Named frames.
    pub frames: usize,
    /// The rows of a contact: 3, or 6 with surface contacts.
    pub contact_rows: usize,
}

impl Sizes {
    /// The size of a dimension.
    pub fn of(&self, d: Dim) -> usize {
        match d {
            Dim::Dof => self.dof,
            Dim::Nq => self.nq,
            Dim::Params => self.params,
            Dim::Base => self.base,
            Dim::Frames => self.frames,
            Dim::ContactRows => self.contact_rows,
            Dim::Fixed(n) => n,
            Dim::State => 2 * self.dof,
        }
    }
}

/// How types are written: the dimensions (`DOF`, `NPARAMS` and `NBASE` in a module; the error
/// stub writes the const generic `N` for `DOF`) and the entries' type (`f64`, `f32`, or a
/// batch's lane array).
#[derive(Clone, Debug)]
pub struct TypeNames {
    /// For [`Dim::Dof`].
    pub dof: TokenStream,
    /// For [`Dim::Nq`].
    pub nq: TokenStream,
    /// For [`Dim::Params`].
    pub params: TokenStream,
    /// For [`Dim::Base`].
    pub base: TokenStream,
    /// For [`Dim::State`].
    pub state: TokenStream,
    /// For [`Dim::Frames`].
    pub frames: TokenStream,
    /// For [`Dim::ContactRows`].
    pub contact_rows: TokenStream,
    /// The type of one entry.
    pub real: TokenStream,
    /// Whether the base floats: the Rust-written functions then move q on its group
    /// (`integrate`).
    pub floating: bool,
    /// Whether a frame holds a surface contact (`CONTACT_ROWS` is 6): the contact functions
    /// then hold the surfaces' angular rows and spatial accelerations.
    pub surfaces: bool,
}

impl TypeNames {
    /// The module's constants, with entries of type `real`; the state's size as a literal.
    /// The positions are `DOF` long on a fixed base, `NQ` on a floating one.
    pub fn module(real: TokenStream, sizes: &Sizes) -> TypeNames {
        let state = proc_macro2::Literal::usize_unsuffixed(2 * sizes.dof);
        TypeNames {
            dof: quote!(DOF),
            nq: if sizes.nq == sizes.dof { quote!(DOF) } else { quote!(NQ) },
            params: quote!(NPARAMS),
            base: quote!(NBASE),
            state: quote!(#state),
            frames: quote!(NFRAMES),
            contact_rows: quote!(CONTACT_ROWS),
            real,
            floating: sizes.nq != sizes.dof,
            surfaces: sizes.contact_rows == 6,
        }
    }

    /// The dimension as a type-level length.
    pub fn dim(&self, d: Dim) -> TokenStream {
        match d {
            Dim::Dof => self.dof.clone(),
            Dim::Nq => self.nq.clone(),
            Dim::Params => self.params.clone(),
            Dim::Base => self.base.clone(),
            Dim::State => self.state.clone(),
            Dim::Frames => self.frames.clone(),
            Dim::ContactRows => self.contact_rows.clone(),
            Dim::Fixed(k) => {
                let k = proc_macro2::Literal::usize_unsuffixed(k);
                quote!(#k)
            }
        }
    }
}
