//! The one comparison with Pinocchio 4.1: a generated module against a committed fixture of
//! `tests/fixtures/` (`pinocchio.json` for the chains, `pinocchio_trees.json` for the trees,
//! `pinocchio_floating.json` for the free flyers, each made by its `make_*.py`), at every state
//! of the fixture's robot, section by section. A section checks functions a module has on one
//! kind of robot: [`against_pinocchio!`] takes the list that the module has.
//!
//! Pinocchio has no friction: ours is compared less b(qd), its forward dynamics handed
//! `tau + b(qd)`, and its derivatives with the viscous coefficients added (zero where the
//! module has no friction, as on the floating bases).

/// Compares the module `$m` with the fixture `$fixture`'s robot `$file`, every state, in the
/// sections listed:
/// - `dynamics`: M, g, C qd (or `h = C v + g`), tau, qdd (ABA), K and P;
/// - `derivatives`: dtau/dq, dtau/dqd, M^-1, dqdd/dq, dqdd/dqd and dqdd/dtau;
/// - `regressor`: the regressor's body columns;
/// - `tip`: the tip's pose and Jacobian, and tau and qdd under a wrench on the tip;
/// - `payload`: tau and M with the fixture's payload on the last body;
/// - `frames`: the frames' names, poses and Jacobians;
/// - `wrenches`: tau and qdd under a wrench on every frame, where the fixture has them;
/// - `floating`: C(q, v), the factor of M along `PARENTS`, `integrate` and its Jacobians;
/// - `centroidal`: the centre of mass, its Jacobian, A_G and its drift, the frames' drifts;
/// - `contacts`: `contact_dynamics` for each set of contacts of the fixture.
///
/// Relative errors below 1e-10, the derivatives 1e-9; on a floating base the solves through M
/// (qdd, dqdd/dx) below 1e-9 and 5e-9 (the free flyer couples every joint).
#[macro_export]
macro_rules! against_pinocchio {
    ($m:ident, $fixture:expr, $file:expr, [$($section:ident),* $(,)?]) => {{
        let data = $crate::fixture($fixture);
        let robot = &data["robots"][$file];
        let names: Vec<&str> = robot["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        assert_eq!(names, $m::JOINT_NAMES.to_vec(), "{}: Pinocchio's joints in Pinocchio's order", $file);
        let states = robot["states"].as_array().unwrap();
        assert!(states.len() >= 3, "{}: states to compare at", $file);
        $( $crate::against_pinocchio!(@once $section, $m, robot, $file); )*
        for s in states {
            let q: [f64; $m::NQ] = $crate::array(&s["q"]);
            let (v, a, tau_in): ([f64; $m::NV], [f64; $m::NV], [f64; $m::NV]) =
                ($crate::array(&s["v"]), $crate::array(&s["a"]), $crate::array(&s["tau_in"]));
            let b = $m::friction(&v);
            let with_b: [f64; $m::NV] = std::array::from_fn(|i| tau_in[i] + b[i]);
            let at = |key: &str| format!("{key} of {} at q = {q:?}", $file);
            let close = |ours: &[f64], key: &str, bound: f64| {
                $crate::assert_close(&at(key), ours, &$crate::numbers(&s[key]), bound);
            };
            let less_b = |tau: &[f64]| -> Vec<f64> { tau.iter().zip(&b).map(|(t, b)| t - b).collect() };
            // A floating base's solves through M amplify rounding by its condition number.
            let solved = if $m::NQ == $m::NV { 1e-10 } else { 1e-9 };
            $( $crate::against_pinocchio!(@$section $m, s, q, v, a, with_b, close, less_b, solved, at, robot); )*
            // Not every section reads every value.
            let _ = (&a, &with_b, &close, &less_b, solved);
        }
    }};

    (@once frames, $m:ident, $robot:ident, $file:expr) => {{
        let frames: Vec<&str> = $robot["frames"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        assert_eq!(frames, $m::FRAMES.to_vec(), "{}: the frames", $file);
    }};
    (@once $other:ident, $m:ident, $robot:ident, $file:expr) => {};

    (@dynamics $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        $close($m::mass_matrix(&$q).as_flattened(), "M", 1e-10);
        let g = $m::gravity(&$q);
        $close(&g, "G", 1e-10);
        let cv = $m::coriolis(&$q, &$v);
        if $s["Cv"].is_null() {
            let h: Vec<f64> = cv.iter().zip(&g).map(|(c, g)| c + g).collect();
            $close(&h, "nle", 1e-10);
        } else {
            $close(&cv, "Cv", 1e-10);
        }
        $close(&$less_b(&$m::inverse_dynamics(&$q, &$v, &$a)), "tau", 1e-10);
        $close(&$m::forward_dynamics(&$q, &$v, &$with_b), "aba", $solved);
        $close(&[$m::kinetic_energy(&$q, &$v)], "kinetic", 1e-10);
        $close(&[$m::potential_energy(&$q)], "potential", 1e-10);
    }};

    (@derivatives $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        const N: usize = $m::NV;
        // Each coordinate's viscous coefficient, mimic joints' included: b_i(2 e_i) - b_i(e_i).
        let fv: [f64; N] = std::array::from_fn(|i| {
            let unit = |x: f64| -> [f64; N] { std::array::from_fn(|k| if k == i { x } else { 0.0 }) };
            $m::friction(&unit(2.0))[i] - $m::friction(&unit(1.0))[i]
        });
        // Pinocchio's dtau/dv plus diag(fv), or its dqdd/dv less M^-1 diag(fv).
        let viscous = |key: &str, sign: f64, minv: Option<&[f64]>| -> Vec<f64> {
            let theirs = $crate::numbers(&$s[key]);
            (0..N * N)
                .map(|k| {
                    let (i, j) = (k / N, k % N);
                    theirs[k] + sign * minv.map_or(if i == j { fv[j] } else { 0.0 }, |w| w[k] * fv[j])
                })
                .collect()
        };
        let bound = |key: &str, ours: &[f64], theirs: &[f64], tol: f64| $crate::assert_close(&$at(key), ours, theirs, tol);
        let (dq, dqd) = $m::inverse_dynamics_derivatives(&$q, &$v, &$a);
        $close(dq.as_flattened(), "dtau_dq", 1e-9);
        bound("dtau_dv", dqd.as_flattened(), &viscous("dtau_dv", 1.0, None), 1e-9);
        let minv = $crate::numbers(&$s["Minv"]);
        bound("Minv", $m::mass_matrix_inverse(&$q).as_flattened(), &minv, 1e-9);
        let (aq, aqd, atau) = $m::forward_dynamics_derivatives(&$q, &$v, &$with_b);
        // The forward derivatives carry M^-1 twice: on a floating tree (qdd up to 2000 at these
        // states) rounding reaches 2e-9.
        let twice = 5.0 * $solved.max(2e-10);
        $close(aq.as_flattened(), "daba_dq", twice);
        bound("daba_dv", aqd.as_flattened(), &viscous("daba_dv", -1.0, Some(&minv)), twice);
        bound("dqdd/dtau", atau.as_flattened(), &minv, 1e-9);
    }};

    (@regressor $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        // Ten columns per body (a floating base's own first, mimic joints' too), then the
        // joints' friction and rotor columns, which Pinocchio has not.
        let bodies = 10 * $m::NPARAMS.div_ceil(14);
        let ours: Vec<f64> = $m::regressor(&$q, &$v, &$a).iter().flat_map(|row| row[..bodies].to_vec()).collect();
        $close(&ours, "regressor", 1e-10);
    }};

    (@tip $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        $close($m::end_effector_pose(&$q).as_flattened(), "pose", 1e-10);
        let jacobian = $m::jacobian(&$q);
        $close(jacobian.as_flattened(), "jacobian", 1e-10);
        // An external wrench on the tip: Pinocchio's rnea and aba with fext.
        let w: [f64; 6] = $crate::array(&$s["wrench"]);
        $close(&$less_b(&$m::inverse_dynamics_external(&$q, &$v, &$a, &w)), "tau_fext", 1e-10);
        $close(&$m::forward_dynamics_external(&$q, &$v, &$with_b, &w), "aba_fext", 1e-10);
        // And tau - J^T w from the module's own Jacobian; with w = 0 the plain functions.
        let plain = $m::inverse_dynamics(&$q, &$v, &$a);
        let by_jacobian: Vec<f64> =
            (0..$m::NV).map(|j| plain[j] - (0..6).map(|r| jacobian[r][j] * w[r]).sum::<f64>()).collect();
        $crate::assert_close(&$at("tau - J^T w"), &$m::inverse_dynamics_external(&$q, &$v, &$a, &w), &by_jacobian, 1e-10);
        assert_eq!($m::inverse_dynamics_external(&$q, &$v, &$a, &[0.0; 6]), plain);
    }};

    (@payload $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        let payload = &$robot["payload"];
        let (com, inertia): ([f64; 3], [[f64; 3]; 3]) = ($crate::array(&payload["com"]), {
            let flat: [f64; 9] = $crate::array(&payload["inertia"]);
            std::array::from_fn(|r| std::array::from_fn(|c| flat[3 * r + c]))
        });
        let loaded = $m::add_payload(&$m::PARAMS, payload["mass"].as_f64().unwrap(), &com, &inertia);
        $close(&$less_b(&$m::inverse_dynamics_with(&loaded, &$q, &$v, &$a)), "tau_payload", 1e-10);
        $close($m::mass_matrix_with(&loaded, &$q).as_flattened(), "M_payload", 1e-10);
    }};

    (@frames $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        $close($m::frame_poses(&$q).as_flattened().as_flattened(), "frame_poses", 1e-10);
        $close($m::frame_jacobians(&$q).as_flattened().as_flattened(), "frame_jacobians", 1e-10);
    }};

    (@wrenches $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        // An external wrench on every frame: Pinocchio's rnea and aba with fext (none in the
        // fixture on the trees with mimic joints).
        if !$s["wrenches"].is_null() {
            let flat = $crate::numbers(&$s["wrenches"]);
            let w: [[f64; 6]; $m::NFRAMES] = std::array::from_fn(|f| std::array::from_fn(|k| flat[6 * f + k]));
            let (tau, qdd) = if $s["tau_fext"].is_null() { ("rnea_external", "aba_external") } else { ("tau_fext", "aba_fext") };
            $close(&$less_b(&$m::inverse_dynamics_external(&$q, &$v, &$a, &w)), tau, 1e-10);
            $close(&$m::forward_dynamics_external(&$q, &$v, &$with_b, &w), qdd, $solved);
        }
    }};

    (@floating $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        assert_eq!(($m::NQ, $m::NV, $m::DOF), ($m::NJ + 7, $m::NJ + 6, $m::NV));
        let c = $m::coriolis_matrix(&$q, &$v);
        $close(c.as_flattened(), "coriolis_matrix", 1e-10);
        let cv: Vec<f64> = c.iter().map(|row| row.iter().zip(&$v).map(|(x, y)| x * y).sum()).collect();
        $crate::assert_close(&$at("C v"), &cv, &$m::coriolis(&$q, &$v), 1e-10);
        // The factor: L^T D L is M, with L's pattern the coordinates' tree.
        let f = $m::mass_matrix_factor(&$q);
        let ancestor = |i: usize, mut k: usize| loop {
            match $m::PARENTS[k] {
                Some(p) if p == i => break true,
                Some(p) => k = p,
                None => break false,
            }
        };
        let l = |k: usize, i: usize| if k == i { 1.0 } else if ancestor(i, k) { f[k][i] } else { 0.0 };
        for i in 0..$m::NV {
            for j in 0..$m::NV {
                if i != j && !ancestor(j, i) {
                    assert_eq!(f[i][j], 0.0, "mass_matrix_factor[{i}][{j}] is off the tree's pattern");
                }
            }
        }
        let ltdl: Vec<f64> = (0..$m::NV * $m::NV)
            .map(|e| (0..$m::NV).map(|k| l(k, e / $m::NV) * l(k, e % $m::NV) / f[k][k]).sum())
            .collect();
        $crate::assert_close(&$at("L^T D L"), &ltdl, &$crate::numbers(&$s["M"]), 1e-10);
        for (k, &dt) in $crate::numbers(&$robot["steps"]).iter().enumerate() {
            let ours = $m::integrate(&$q, &$v, dt);
            let mut theirs = $crate::numbers(&$s["integrate"][k]);
            // A quaternion and its negative are one rotation.
            let dot: f64 = (3..7).map(|i| ours[i] * theirs[i]).sum();
            if dot < 0.0 {
                theirs[3..7].iter_mut().for_each(|x| *x = -*x);
            }
            $crate::assert_close(&$at(&format!("integrate, dt = {dt}")), &ours, &theirs, 1e-12);
            let (d0, d1) = $m::integrate_jacobians(&$q, &$v, dt);
            // Our coefficients and Pinocchio's round differently (1.3e-12 on ANYmal).
            let theirs = |j: usize| $crate::numbers(&$s["integrate_jacobians"][k][j]);
            $crate::assert_close(&$at(&format!("dIntegrate/dq, dt = {dt}")), d0.as_flattened(), &theirs(0), 1e-11);
            $crate::assert_close(&$at(&format!("dIntegrate/dv dt, dt = {dt}")), d1.as_flattened(), &theirs(1), 1e-11);
            let norm: f64 = (3..7).map(|i| ours[i] * ours[i]).sum();
            assert!((norm - 1.0).abs() < 1e-14, "the quaternion stays unit: |q|^2 = {norm}");
        }
    }};

    (@centroidal $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        $close(&$m::center_of_mass(&$q), "com", 1e-10);
        $close($m::com_jacobian(&$q).as_flattened(), "com_jacobian", 1e-10);
        $close($m::centroidal_momentum_matrix(&$q).as_flattened(), "centroidal_map", 1e-10);
        $close(&$m::centroidal_momentum_drift(&$q, &$v), "centroidal_drift", 1e-10);
        $close($m::frame_drifts(&$q, &$v).as_flattened(), "frame_drifts", 1e-10);
    }};

    (@contacts $m:ident, $s:ident, $q:ident, $v:ident, $a:ident, $with_b:ident, $close:ident, $less_b:ident, $solved:ident, $at:ident, $robot:ident) => {{
        for case in $s["contacts"].as_array().unwrap() {
            let flags: Vec<bool> = case["contacts"].as_array().unwrap().iter().map(|b| b.as_bool().unwrap()).collect();
            let flags: [bool; $m::NFRAMES] = flags.try_into().unwrap();
            let tau: [f64; $m::NV] = $crate::array(&$s["tau_in"]);
            let (qdd, forces) = $m::contact_dynamics(&$q, &$v, &tau, &flags);
            // The solve amplifies rounding by the condition numbers of M and of the contact
            // system, as for the forward dynamics.
            let theirs = |key: &str| $crate::numbers(&case[key]);
            $crate::assert_close(&$at(&format!("contact qdd {flags:?}")), &qdd, &theirs("a"), 1e-9);
            $crate::assert_close(&$at(&format!("contact forces {flags:?}")), forces.as_flattened(), &theirs("forces"), 1e-9);
        }
    }};
}
