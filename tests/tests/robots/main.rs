//! Every robot of `robots/` against the independent references: one test binary, so that each
//! robot's module is expanded and compiled once for all of these suites (a newcomer's
//! `cargo test --workspace` builds it once, not once per file).

mod closed_forms;
mod derivatives;
mod no_alloc;
mod pinocchio;
mod properties;
mod reference;
mod reliability;
mod simulation;
mod toolbox;

/// The robots of `robots/` with the default options (the Panda and the test arm as chains to
/// their tips, the PUMA with its nalgebra functions too), shared by the suites above.
mod robots {
    pub mod pendulum {
        dyngen_macros::dynamics!("../robots/pendulum.toml");
    }
    pub mod planar2 {
        dyngen_macros::dynamics!("../robots/planar2.toml");
    }
    #[allow(deprecated)] // the file relaxes its consistency checks: known warnings
    pub mod puma560 {
        dyngen_macros::dynamics!("../robots/puma560.toml", nalgebra = true);
    }
    #[allow(deprecated)] // the file relaxes its consistency checks: known warnings
    pub mod stanford {
        dyngen_macros::dynamics!("../robots/stanford.toml");
    }
    pub mod ur5 {
        dyngen_macros::dynamics!("../robots/ur5.urdf", snap_tolerance = 1e-9);
    }
    pub mod panda {
        dyngen_macros::dynamics!("../robots/panda.urdf", tip = "panda_hand");
    }
    pub mod testarm {
        dyngen_macros::dynamics!("../robots/testarm.urdf", tip = "link5");
    }
    pub mod motor_pendulum {
        dyngen_macros::dynamics!("robots/motor_pendulum.toml");
    }
    pub mod sprung {
        dyngen_macros::dynamics!("robots/sprung.toml");
    }
}
