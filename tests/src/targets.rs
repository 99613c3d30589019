//! Helpers for the other targets' tests (`tests/tests/targets.rs`): results flattened to f64
//! entries, and the structure-of-arrays layout of the `batch` modules.

/// A result of any emitted shape, as its entries in row-major order (lanes innermost for a
/// batch result).
pub trait Flat {
    /// Appends the entries.
    fn flat_into(&self, out: &mut Vec<f64>);
}

impl Flat for f64 {
    fn flat_into(&self, out: &mut Vec<f64>) {
        out.push(*self);
    }
}

impl Flat for f32 {
    fn flat_into(&self, out: &mut Vec<f64>) {
        out.push(f64::from(*self));
    }
}

impl<T: Flat, const N: usize> Flat for [T; N] {
    fn flat_into(&self, out: &mut Vec<f64>) {
        for x in self {
            x.flat_into(out);
        }
    }
}

impl<A: Flat, B: Flat> Flat for (A, B) {
    fn flat_into(&self, out: &mut Vec<f64>) {
        self.0.flat_into(out);
        self.1.flat_into(out);
    }
}

impl<A: Flat, B: Flat, C: Flat> Flat for (A, B, C) {
    fn flat_into(&self, out: &mut Vec<f64>) {
        self.0.flat_into(out);
        self.1.flat_into(out);
        self.2.flat_into(out);
    }
}

/// The entries of a result.
pub fn flat(x: &impl Flat) -> Vec<f64> {
    let mut out = Vec::new();
    x.flat_into(&mut out);
    out
}

/// Per-lane values `[lane][entry]` in a batch's layout `[entry][lane]`.
pub fn lanes<T: Copy, const N: usize, const L: usize>(per_lane: &[[T; N]; L]) -> [[T; L]; N] {
    std::array::from_fn(|j| std::array::from_fn(|l| per_lane[l][j]))
}

/// Asserts that lane `l` of a batch result (`batch`, flattened) is the scalar result of lane
/// `l` (`scalar(l)`, flattened), bit for bit.
pub fn assert_lanes_equal(name: &str, lanes: usize, batch: &[f64], scalar: impl Fn(usize) -> Vec<f64>) {
    for l in 0..lanes {
        let s = scalar(l);
        assert_eq!(batch.len(), s.len() * lanes, "{name}: entries");
        for (k, v) in s.iter().enumerate() {
            let b = batch[k * lanes + l];
            assert!(
                v.to_bits() == b.to_bits() || (v.is_nan() && b.is_nan()),
                "{name}: entry {k} of lane {l}: batch {b:e}, scalar {v:e}"
            );
        }
    }
}

/// Calls `$m::batch::$f` on the per-lane arguments laid out as lanes and `$m::$f` on each
/// lane's own, and asserts them equal bit for bit; records `$f` in `$checked`. Array arguments
/// come first, then arguments passed by value (`dt`, `mass`).
#[macro_export]
macro_rules! lanes_agree {
    ($m:ident, $checked:ident, $f:ident($($r:ident),* $(; $($v:ident),*)?)) => {{
        const L: usize = $m::batch::LANES;
        let batch = $crate::targets::flat(&$m::batch::$f($(&$crate::targets::lanes(&$r)),* $(, $($v),*)?));
        $crate::targets::assert_lanes_equal(stringify!($f), L, &batch, |l| {
            $crate::targets::flat(&$m::$f($(&$r[l]),* $(, $($v[l]),*)?))
        });
        $checked.insert(stringify!($f));
    }};
}

/// Checks every function of a module `$m` with a `batch` submodule, on `$states` groups of
/// random states, lane against scalar, bit for bit; `$real` is the module's scalar type. One
/// lane of every fourth group has an angle of 1e7 rad, beyond the sine kernel's fast path, so
/// that the batch's per-lane fallback is checked too. Returns the names of the functions
/// checked (the caller compares them with the module's table).
#[macro_export]
macro_rules! check_lanes {
    ($m:ident, $real:ty, $robot:expr, $states:expr, identification: $ident:tt, motors: $motors:tt) => {{
        const N: usize = $m::DOF;
        const L: usize = $m::batch::LANES;
        let robot = $robot;
        let mut rng = $crate::Rng::new(0x5eed_1a2e);
        let mut checked = ::std::collections::BTreeSet::new();
        for s in 0..$states {
            let mut state = || -> [[$real; N]; L] {
                ::std::array::from_fn(|_| {
                    let v = rng.positions(&robot);
                    ::std::array::from_fn(|j| v[j] as $real)
                })
            };
            let mut q = state();
            let (qd, qdd, tau, volts) = (state(), state(), state(), state());
            if s % 4 == 3 {
                q[L - 1][0] = 1.0e7;
            }
            let dt: [$real; L] = ::std::array::from_fn(|l| 1.0e-3 * (1.0 + l as $real));
            $crate::lanes_agree!($m, checked, mass_matrix(q));
            $crate::lanes_agree!($m, checked, christoffel(q));
            $crate::lanes_agree!($m, checked, coriolis_matrix(q, qd));
            $crate::lanes_agree!($m, checked, coriolis(q, qd));
            $crate::lanes_agree!($m, checked, gravity(q));
            $crate::lanes_agree!($m, checked, friction(qd));
            $crate::lanes_agree!($m, checked, inverse_dynamics(q, qd, qdd));
            $crate::lanes_agree!($m, checked, forward_dynamics(q, qd, tau));
            $crate::lanes_agree!($m, checked, kinetic_energy(q, qd));
            $crate::lanes_agree!($m, checked, potential_energy(q));
            let w: [[$real; 6]; L] = ::std::array::from_fn(|_| ::std::array::from_fn(|_| rng.uniform(-10.0, 10.0) as $real));
            $crate::lanes_agree!($m, checked, inverse_dynamics_external(q, qd, qdd, w));
            $crate::lanes_agree!($m, checked, forward_dynamics_external(q, qd, tau, w));
            $crate::lanes_agree!($m, checked, end_effector_pose(q));
            $crate::lanes_agree!($m, checked, jacobian(q));
            $crate::lanes_agree!($m, checked, rk4_step(q, qd, tau; dt));
            $crate::lanes_agree!($m, checked, rk4_step_frictionless(q, qd, tau; dt));
            $crate::lanes_agree!($m, checked, semi_implicit_euler_step(q, qd, tau; dt));
            $crate::lanes_agree!($m, checked, semi_implicit_euler_step_frictionless(q, qd, tau; dt));
            $crate::lanes_agree!($m, checked, inverse_dynamics_derivatives(q, qd, qdd));
            $crate::lanes_agree!($m, checked, forward_dynamics_derivatives(q, qd, tau));
            $crate::lanes_agree!($m, checked, mass_matrix_inverse(q));
            $crate::lanes_agree!($m, checked, semi_implicit_euler_jacobians(q, qd, tau; dt));
            $crate::check_lanes!(@identification $ident, $m, $real, checked, rng, q, qd, qdd, tau);
            $crate::check_lanes!(@motors $motors, $m, checked, q, qd, qdd, volts);
        }
        checked
    }};
    (@identification true, $m:ident, $real:ty, $checked:ident, $rng:ident, $q:ident, $qd:ident, $qdd:ident, $tau:ident) => {{
        const L: usize = $m::batch::LANES;
        // Each lane's own parameters: this robot's, scaled by up to 10 %.
        let p: [[$real; $m::NPARAMS]; L] =
            ::std::array::from_fn(|_| $m::PARAMS.map(|v| v * (1.0 + 0.1 * $rng.uniform(-1.0, 1.0) as $real)));
        $crate::lanes_agree!($m, $checked, regressor($q, $qd, $qdd));
        $crate::lanes_agree!($m, $checked, base_regressor($q, $qd, $qdd));
        $crate::lanes_agree!($m, $checked, base_parameters(p));
        $crate::lanes_agree!($m, $checked, inverse_dynamics_with(p, $q, $qd, $qdd));
        $crate::lanes_agree!($m, $checked, mass_matrix_with(p, $q));
        $crate::lanes_agree!($m, $checked, gravity_with(p, $q));
        $crate::lanes_agree!($m, $checked, forward_dynamics_with(p, $q, $qd, $tau));
        let mass: [$real; L] = ::std::array::from_fn(|l| 0.5 + l as $real);
        let com: [[$real; 3]; L] = ::std::array::from_fn(|l| [0.01 * l as $real, -0.02, 0.05]);
        let inertia: [[[$real; 3]; 3]; L] = ::std::array::from_fn(|l| {
            let d = 1.0e-3 * (1.0 + l as $real);
            [[d, 1.0e-5, 0.0], [1.0e-5, 2.0 * d, -2.0e-5], [0.0, -2.0e-5, 1.5 * d]]
        });
        let inertia_lanes: [[[$real; L]; 3]; 3] =
            ::std::array::from_fn(|a| ::std::array::from_fn(|b| ::std::array::from_fn(|l| inertia[l][a][b])));
        let batch = $crate::targets::flat(&$m::batch::add_payload(
            &$crate::targets::lanes(&p),
            mass,
            &$crate::targets::lanes(&com),
            &inertia_lanes,
        ));
        $crate::targets::assert_lanes_equal("add_payload", L, &batch, |l| {
            $crate::targets::flat(&$m::add_payload(&p[l], mass[l], &com[l], &inertia[l]))
        });
        $checked.insert("add_payload");
    }};
    (@identification false, $($rest:tt)*) => {};
    (@motors true, $m:ident, $checked:ident, $q:ident, $qd:ident, $qdd:ident, $volts:ident) => {{
        $crate::lanes_agree!($m, $checked, motor_voltages($q, $qd, $qdd));
        $crate::lanes_agree!($m, $checked, forward_dynamics_voltage($q, $qd, $volts));
    }};
    (@motors false, $($rest:tt)*) => {};
}

/// The worst error of an f32 module `$m32` against the f64 module `$m64` of the same robot over
/// `$states` random states, per output, relative to that output's largest entry (its max
/// norm): `[D, G, tau, qdd]`. The f64 functions are evaluated at the f32 states, so that only
/// the arithmetic differs.
#[macro_export]
macro_rules! f32_errors {
    ($m32:ident, $m64:ident, $robot:expr, $states:expr) => {{
        const N: usize = $m64::DOF;
        let robot = $robot;
        let mut rng = $crate::Rng::new(0xf32);
        let mut worst = [0.0f64; 4];
        let err = |a: &[f64], b: &[f64]| -> f64 {
            let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale.max(1e-300)
        };
        for _ in 0..$states {
            let mut state = || -> ([f32; N], [f64; N]) {
                let v = rng.positions(&robot);
                let s: [f32; N] = ::std::array::from_fn(|j| v[j] as f32);
                (s, s.map(f64::from))
            };
            let ((q, q64), (qd, qd64), (qdd, qdd64), (tau, tau64)) = (state(), state(), state(), state());
            use $crate::targets::flat;
            let pairs = [
                (flat(&$m32::mass_matrix(&q)), flat(&$m64::mass_matrix(&q64))),
                (flat(&$m32::gravity(&q)), flat(&$m64::gravity(&q64))),
                (flat(&$m32::inverse_dynamics(&q, &qd, &qdd)), flat(&$m64::inverse_dynamics(&q64, &qd64, &qdd64))),
                (flat(&$m32::forward_dynamics(&q, &qd, &tau)), flat(&$m64::forward_dynamics(&q64, &qd64, &tau64))),
            ];
            for (w, (a, b)) in worst.iter_mut().zip(&pairs) {
                *w = w.max(err(a, b));
            }
        }
        worst
    }};
}
