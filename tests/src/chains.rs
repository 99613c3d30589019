//! The long synthetic chains' suite (`tests/tests/chains.rs` on the 12-joint chain,
//! `chain24.rs` on the 24-joint one): a module with every function and one with a batch
//! module, compiled in the test profile with full debug info as a user's dev build compiles them,
//! against the reference, the properties, the derivatives and the identification checks.

/// The suite on the chain `$file` of `tests/robots/` (a path literal from the test crate's
/// folder, as `dynamics!` takes it, and the file's name for the reference).
#[macro_export]
macro_rules! chain_suite {
    ($path:tt, $file:expr) => {
        // The chains write pi/2 to 11 digits, as exporters do: snapping it moves a result by
        // 5e-12, which the default tolerance would warn of; the tolerance given is quiet.
        mod chain {
            dyngen_macros::dynamics!($path, snap_tolerance = 1e-9);
        }

        // The same chain with a batch module, as a user would build it (dev profile, full debug
        // info): its lane-vector code compiles and each lane equals the scalar function.
        mod chain_lanes {
            dyngen_macros::dynamics!(
                $path,
                snap_tolerance = 1e-9,
                lanes = 4,
                identification = false,
                derivatives = false
            );
        }

        /// Runs `f` on a thread with a large stack: unoptimised, the long functions keep a stack
        /// slot for each of their values (about 100,000 on the 24-joint chain's derivatives).
        fn big_stack(f: impl FnOnce() + Send + 'static) {
            std::thread::Builder::new().stack_size(256 << 20).spawn(f).unwrap().join().unwrap();
        }

        #[test]
        fn lanes_equal_scalar() {
            big_stack(|| {
                let robot = $crate::test_robot($file);
                let mut rng = $crate::Rng::new(0x24);
                let mut checked = std::collections::BTreeSet::new();
                const N: usize = chain_lanes::DOF;
                const L: usize = chain_lanes::batch::LANES;
                for _ in 0..3 {
                    let mut state =
                        || -> [[f64; N]; L] { std::array::from_fn(|_| rng.positions(&robot).try_into().unwrap()) };
                    let (q, qd, qdd, tau) = (state(), state(), state(), state());
                    $crate::lanes_agree!(chain_lanes, checked, mass_matrix(q));
                    $crate::lanes_agree!(chain_lanes, checked, gravity(q));
                    $crate::lanes_agree!(chain_lanes, checked, inverse_dynamics(q, qd, qdd));
                    $crate::lanes_agree!(chain_lanes, checked, forward_dynamics(q, qd, tau));
                    $crate::lanes_agree!(chain_lanes, checked, coriolis_matrix(q, qd));
                    $crate::lanes_agree!(chain_lanes, checked, jacobian(q));
                }
                assert_eq!(checked.len(), 6);
            });
        }

        #[test]
        fn matches_newton_euler() {
            big_stack(|| $crate::check_against_reference!(chain, $crate::test_robot($file), 10));
        }

        #[test]
        fn derivatives() {
            // Against central differences of the chain's own functions.
            big_stack(|| $crate::check_derivatives!(chain, $crate::test_robot($file), 2));
        }

        #[test]
        fn properties() {
            big_stack(|| $crate::check_properties!(chain, $crate::test_robot($file), 5));
        }

        #[test]
        fn identification() {
            // The regressor, base parameters and runtime-parameter functions of a chain with
            // prismatic joints, fixed brackets and unaligned axes, on random inertial data. The
            // base form at the robot's own parameters agrees to about 6e-12 of the largest
            // torque on the 24-joint chain (1e-12 on the robots of robots/): its 250
            // coefficients come from f64 least squares.
            big_stack(|| $crate::check_identification!(chain, $crate::test_robot($file), 3, 1e-10));
        }
    };
}
