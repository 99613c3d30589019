//! The derivatives for optimal control (#13) on every robot in robots/: against central
//! differences of the emitted functions, D^-1 against D.

use crate::robots::{panda, pendulum, planar2, puma560, stanford, testarm, ur5};
use dyngen_tests::{check_derivatives, robot};

const STATES: usize = 20;

macro_rules! check {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            check_derivatives!($m, robot($file), STATES);
        }
    };
}

check!(pendulum_derivatives, pendulum, "pendulum.toml");
check!(planar2_derivatives, planar2, "planar2.toml");
check!(puma560_derivatives, puma560, "puma560.toml");
check!(stanford_derivatives, stanford, "stanford.toml");
check!(ur5_derivatives, ur5, "ur5.urdf");
check!(panda_derivatives, panda, "panda.urdf");
check!(testarm_derivatives, testarm, "testarm.urdf");
