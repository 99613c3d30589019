//! The derivatives for optimal control (#13) on every robot in robots/: against central
//! differences of the emitted functions, D^-1 against D.

use dyngen_tests::{check_derivatives, robot};

const STATES: usize = 20;

macro_rules! check {
    ($test:ident, $m:ident, $file:expr, $($option:tt)*) => {
        #[allow(deprecated)] // the PUMA and Stanford files relax their consistency checks
        mod $m {
            dyngen_macros::dynamics!($($option)*);
        }
        #[test]
        fn $test() {
            check_derivatives!($m, robot($file), STATES);
        }
    };
}

check!(pendulum_derivatives, pendulum, "pendulum.toml", "../robots/pendulum.toml", identification = false);
check!(planar2_derivatives, planar2, "planar2.toml", "../robots/planar2.toml", identification = false);
check!(puma560_derivatives, puma560, "puma560.toml", "../robots/puma560.toml", identification = false);
check!(stanford_derivatives, stanford, "stanford.toml", "../robots/stanford.toml", identification = false);
check!(ur5_derivatives, ur5, "ur5.urdf", "../robots/ur5.urdf", identification = false);
check!(panda_derivatives, panda, "panda.urdf", "../robots/panda.urdf", tip = "panda_hand", identification = false);
check!(testarm_derivatives, testarm, "testarm.urdf", "../robots/testarm.urdf", tip = "link5", identification = false);
