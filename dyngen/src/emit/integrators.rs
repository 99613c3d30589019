//! The functions written in Rust over other outputs: integrators over `forward_dynamics` and
//! the DC-motor functions, and the payload helper. Allocation-free, no dependency. Each is
//! written over the entry type `real` (`f64`, `f32`, or a batch's lane vector, whose operators
//! take plain literals), so that one text serves every target.

use proc_macro2::TokenStream;
use quote::quote;

use super::types::TypeNames;

/// Private helpers the integrators call.
pub fn support_items(types: &TypeNames) -> TokenStream {
    if types.floating {
        return floating_support_items(&types.real);
    }
    let r = &types.real;
    quote! {
        fn without_friction(qd: &[#r; DOF], tau: &[#r; DOF]) -> [#r; DOF] {
            let b = friction(qd);
            ::core::array::from_fn(|i| tau[i] + b[i])
        }
        fn rk4(q: &[#r; DOF], qd: &[#r; DOF], dt: #r, qdd: impl Fn(&[#r; DOF], &[#r; DOF]) -> [#r; DOF]) -> ([#r; DOF], [#r; DOF]) {
            let step = |x: &[#r; DOF], d: &[#r; DOF], h: #r| -> [#r; DOF] { ::core::array::from_fn(|i| x[i] + h * d[i]) };
            let a1 = qdd(q, qd);
            let (q2, v2) = (step(q, qd, dt / 2.0), step(qd, &a1, dt / 2.0));
            let a2 = qdd(&q2, &v2);
            let (q3, v3) = (step(q, &v2, dt / 2.0), step(qd, &a2, dt / 2.0));
            let a3 = qdd(&q3, &v3);
            let (q4, v4) = (step(q, &v3, dt), step(qd, &a3, dt));
            let a4 = qdd(&q4, &v4);
            (
                ::core::array::from_fn(|i| q[i] + dt / 6.0 * (qd[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i])),
                ::core::array::from_fn(|i| qd[i] + dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i])),
            )
        }
    }
}

/// The floating base's helpers: `without_friction`, the RK4 of the Lie group (Munthe-Kaas),
/// and `dexp_inv`, which maps a velocity at `q exp(theta)` back to the tangent space at q.
fn floating_support_items(r: &TokenStream) -> TokenStream {
    quote! {
        fn without_friction(qd: &[#r; DOF], tau: &[#r; DOF]) -> [#r; DOF] {
            let b = friction(qd);
            ::core::array::from_fn(|i| tau[i] + b[i])
        }
        /// The velocity `qd` at `integrate(q, theta, 1)` as the rate of `theta`: the inverse
        /// of the exponential's differential, `qd + [theta, qd] / 2 + [theta, [theta, qd]] / 12`
        /// on the base's twist (truncated where RK4's order needs no more), `qd` on the joints.
        fn dexp_inv(theta: &[#r; DOF], qd: &[#r; DOF]) -> [#r; DOF] {
            // The bracket of se(3) twists [v, w]: [w1 x v2 - w2 x v1, w1 x w2].
            let bracket = |a: &[#r; 6], b: &[#r; 6]| -> [#r; 6] {
                let cross = |x: [#r; 3], y: [#r; 3]| [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
                let (va, wa, vb, wb) = ([a[0], a[1], a[2]], [a[3], a[4], a[5]], [b[0], b[1], b[2]], [b[3], b[4], b[5]]);
                let (l1, l2, w) = (cross(wa, vb), cross(wb, va), cross(wa, wb));
                [l1[0] - l2[0], l1[1] - l2[1], l1[2] - l2[2], w[0], w[1], w[2]]
            };
            let t: [#r; 6] = ::core::array::from_fn(|i| theta[i]);
            let v: [#r; 6] = ::core::array::from_fn(|i| qd[i]);
            let once = bracket(&t, &v);
            let twice = bracket(&t, &once);
            ::core::array::from_fn(|i| if i < 6 { qd[i] + once[i] / 2.0 + twice[i] / 12.0 } else { qd[i] })
        }
        /// RK4 on the configuration group (Runge-Kutta-Munthe-Kaas): each stage's q is
        /// `integrate(q, theta, 1)` for a tangent step theta, and the stages' velocities are
        /// carried back to q's tangent space by `dexp_inv`: fourth order, with q's quaternion
        /// unit at every stage.
        fn rk4(q: &[#r; NQ], qd: &[#r; DOF], dt: #r, qdd: impl Fn(&[#r; NQ], &[#r; DOF]) -> [#r; DOF]) -> ([#r; NQ], [#r; DOF]) {
            let step = |x: &[#r; DOF], d: &[#r; DOF], h: #r| -> [#r; DOF] { ::core::array::from_fn(|i| x[i] + h * d[i]) };
            let scaled = |d: &[#r; DOF], h: #r| -> [#r; DOF] { ::core::array::from_fn(|i| h * d[i]) };
            let a1 = qdd(q, qd);
            let k1 = *qd;
            let t2 = scaled(&k1, dt / 2.0);
            let v2 = step(qd, &a1, dt / 2.0);
            let a2 = qdd(&integrate(q, &t2, 1.0), &v2);
            let k2 = dexp_inv(&t2, &v2);
            let t3 = scaled(&k2, dt / 2.0);
            let v3 = step(qd, &a2, dt / 2.0);
            let a3 = qdd(&integrate(q, &t3, 1.0), &v3);
            let k3 = dexp_inv(&t3, &v3);
            let t4 = scaled(&k3, dt);
            let v4 = step(qd, &a3, dt);
            let a4 = qdd(&integrate(q, &t4, 1.0), &v4);
            let k4 = dexp_inv(&t4, &v4);
            let theta: [#r; DOF] = ::core::array::from_fn(|i| dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            (
                integrate(q, &theta, 1.0),
                ::core::array::from_fn(|i| qd[i] + dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i])),
            )
        }
    }
}

/// A floating base's q moved along qd for dt: the base's pose `(p, R)` goes to `(p + R V(w) v,
/// R exp(w))` for the twist `(v, w) = qd[0..6] dt` in the base frame, with
/// `V(w) = 1 + b [w]x + c [w]x^2`, `b = (1 - cos t) / t^2`, `c = (t - sin t) / t^3` and `t = |w|`; the quaternion
/// is multiplied by `(sin(t/2) w / t, cos(t/2))` and renormalised to first order,
/// `q (3 - |q|^2) / 2` (Pinocchio's `firstOrderNormalize`). Below `t^2 = 1e-2` the four
/// coefficients are their Taylor series to `t^6` (truncation below 3e-15 relative), which
/// avoids their cancellation near 0.
pub fn integrate(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    quote! {
        let v = [qd[0] * dt, qd[1] * dt, qd[2] * dt];
        let w = [qd[3] * dt, qd[4] * dt, qd[5] * dt];
        let cross = |x: [#r; 3], y: [#r; 3]| [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
        let t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        // sin(t/2)/t, cos(t/2), (1 - cos t)/t^2, (t - sin t)/t^3.
        let (sh, ch, b, c) = if t2 < 1e-2 {
            (
                0.5 - t2 * (1.0 / 48.0 - t2 * (1.0 / 3840.0 - t2 / 645120.0)),
                1.0 - t2 * (1.0 / 8.0 - t2 * (1.0 / 384.0 - t2 / 46080.0)),
                0.5 - t2 * (1.0 / 24.0 - t2 * (1.0 / 720.0 - t2 / 40320.0)),
                1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 * (1.0 / 5040.0 - t2 / 362880.0)),
            )
        } else {
            let t = sqrt(t2);
            let [(s, co)] = sin_cos([0.5 * t]);
            (s / t, co, 2.0 * s * s / t2, (t - 2.0 * s * co) / (t2 * t))
        };
        let wv = cross(w, v);
        let wwv = cross(w, wv);
        let dp: [#r; 3] = ::core::array::from_fn(|i| v[i] + b * wv[i] + c * wwv[i]);
        // R dp for the unit quaternion (u, s): dp + 2 s (u x dp) + 2 u x (u x dp).
        let (u, s) = ([q[3], q[4], q[5]], q[6]);
        let udp = cross(u, dp);
        let uudp = cross(u, udp);
        let (rx, ry, rz, rw) = (sh * w[0], sh * w[1], sh * w[2], ch);
        let x = s * rx + rw * u[0] + (u[1] * rz - u[2] * ry);
        let y = s * ry + rw * u[1] + (u[2] * rx - u[0] * rz);
        let z = s * rz + rw * u[2] + (u[0] * ry - u[1] * rx);
        let qw = s * rw - (u[0] * rx + u[1] * ry + u[2] * rz);
        let k = (3.0 - (x * x + y * y + z * z + qw * qw)) / 2.0;
        ::core::array::from_fn(|i| match i {
            0..=2 => q[i] + dp[i] + 2.0 * (s * udp[i] + uudp[i]),
            3 => k * x,
            4 => k * y,
            5 => k * z,
            6 => k * qw,
            _ => q[i] + dt * qd[i - 1],
        })
    }
}

/// The Jacobians of [`integrate`] in the tangent spaces, as Pinocchio's `dIntegrate`: with
/// respect to q (ARG0), the base's block `Ad(exp(xi)^-1) = [[R^T, -R^T [p]x], [0, R^T]]` for
/// the step `xi = (v, w) = qd[0..6] dt` and `(R, p) = exp(xi)`; with respect to qd (ARG1 times
/// dt), the base's block `dt Jr(xi)`, SE(3)'s right Jacobian `[[Jr3(w), Q], [0, Jr3(w)]]`,
/// `Jr3(w) = 1 - b [w]x + c [w]x^2` and Barfoot's `Q(-v, -w)` (its four coefficients by their
/// Taylor series below `t^2 = 1e-2`, t = |w|). The joints' blocks are 1 and dt 1.
pub fn integrate_jacobians(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    quote! {
        let _ = q;
        type M3 = [[#r; 3]; 3];
        let v = [qd[0] * dt, qd[1] * dt, qd[2] * dt];
        let w = [qd[3] * dt, qd[4] * dt, qd[5] * dt];
        let hat = |x: [#r; 3]| -> M3 { [[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]] };
        let mul = |a: &M3, b: &M3| -> M3 {
            ::core::array::from_fn(|i| ::core::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]))
        };
        let lin = |terms: &[(#r, &M3)]| -> M3 {
            ::core::array::from_fn(|i| ::core::array::from_fn(|j| terms.iter().fold(0.0, |s, (k, m)| s + *k * m[i][j])))
        };
        let eye: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        // sin t / t, (1 - cos t)/t^2, (t - sin t)/t^3, (t^2 + 2 cos t - 2)/(2 t^4),
        // (2 t - 3 sin t + t cos t)/(2 t^5).
        let (a, b, c, d, e) = if t2 < 1e-2 {
            (
                1.0 - t2 * (1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 / 5040.0)),
                0.5 - t2 * (1.0 / 24.0 - t2 * (1.0 / 720.0 - t2 / 40320.0)),
                1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 * (1.0 / 5040.0 - t2 / 362880.0)),
                1.0 / 24.0 - t2 * (1.0 / 720.0 - t2 * (1.0 / 40320.0 - t2 / 3628800.0)),
                1.0 / 120.0 - t2 * (1.0 / 2520.0 - t2 * (1.0 / 120960.0 - t2 / 5702400.0)),
            )
        } else {
            let t = sqrt(t2);
            let [(s, co)] = sin_cos([t]);
            (
                s / t,
                (1.0 - co) / t2,
                (t - s) / (t2 * t),
                (t2 + 2.0 * co - 2.0) / (2.0 * t2 * t2),
                (2.0 * t - 3.0 * s + t * co) / (2.0 * t2 * t2 * t),
            )
        };
        let (wx, vx) = (hat(w), hat(v));
        let wx2 = mul(&wx, &wx);
        // exp(xi): R = 1 + a [w]x + b [w]x^2, p = V v with V = 1 + b [w]x + c [w]x^2.
        let rot = lin(&[(1.0, &eye), (a, &wx), (b, &wx2)]);
        let vmat = lin(&[(1.0, &eye), (b, &wx), (c, &wx2)]);
        let p: [#r; 3] = ::core::array::from_fn(|i| vmat[i][0] * v[0] + vmat[i][1] * v[1] + vmat[i][2] * v[2]);
        let rt: M3 = ::core::array::from_fn(|i| ::core::array::from_fn(|j| rot[j][i]));
        let rt_px = mul(&rt, &hat(p));
        // Jr3(w) and Q(-v, -w).
        let jr = lin(&[(1.0, &eye), (-b, &wx), (c, &wx2)]);
        let (wv, vw) = (mul(&wx, &vx), mul(&vx, &wx));
        let wvw = mul(&wv, &wx);
        let (wwv, vww) = (mul(&wx, &wv), mul(&vw, &wx));
        let (wvww, wwvw) = (mul(&wvw, &wx), mul(&wx, &wvw));
        let qm = lin(&[
            (-0.5, &vx),
            (c, &wv),
            (c, &vw),
            (-c, &wvw),
            (-d, &wwv),
            (-d, &vww),
            (3.0 * d, &wvw),
            (e, &wvww),
            (e, &wwvw),
        ]);
        let mut dq = [[0.0 as #r; DOF]; DOF];
        let mut dv = [[0.0 as #r; DOF]; DOF];
        for i in 0..3 {
            for j in 0..3 {
                dq[i][j] = rt[i][j];
                dq[i][j + 3] = -rt_px[i][j];
                dq[i + 3][j + 3] = rt[i][j];
                dv[i][j] = dt * jr[i][j];
                dv[i][j + 3] = dt * qm[i][j];
                dv[i + 3][j + 3] = dt * jr[i][j];
            }
        }
        // The joints' blocks (an iterator: a range 6..DOF is empty for a single body).
        for (k, (a, b)) in dq.iter_mut().zip(dv.iter_mut()).enumerate().skip(6) {
            a[k] = 1.0;
            b[k] = dt;
        }
        (dq, dv)
    }
}

pub fn rk4_step(_: &TypeNames) -> TokenStream {
    quote!(rk4(q, qd, dt, |q, qd| forward_dynamics(q, qd, tau)))
}

pub fn rk4_step_frictionless(_: &TypeNames) -> TokenStream {
    quote!(rk4(q, qd, dt, |q, qd| forward_dynamics(q, qd, &without_friction(qd, tau))))
}

/// qd' = qd + dt qdd, then q' = q + dt qd' (on a floating base, [`integrate`]`(q, qd', dt)`).
pub fn semi_implicit_euler_step(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let position = if types.floating {
        quote!(integrate(q, &qd1, dt))
    } else {
        quote!(::core::array::from_fn(|i| q[i] + dt * qd1[i]))
    };
    quote! {
        let qdd = forward_dynamics(q, qd, tau);
        let qd1: [#r; DOF] = ::core::array::from_fn(|i| qd[i] + dt * qdd[i]);
        (#position, qd1)
    }
}

/// With qd' = qd + dt qdd and q' = q + dt qd': dqd'/dx = [dt a, I + dt b] and
/// dq'/dx = [I + dt^2 a, dt (I + dt b)], where (a, b, m) are qdd's derivatives; the inputs give
/// dqd'/dtau = dt m and dq'/dtau = dt^2 m.
pub fn semi_implicit_euler_jacobians(types: &TypeNames) -> TokenStream {
    if types.floating {
        return floating_euler_jacobians(&types.real);
    }
    quote! {
        let (a, b, m) = forward_dynamics_derivatives(q, qd, tau);
        let delta = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
        // The joint of a state index: r for q_r, r - DOF for qd_(r - DOF).
        let joint = |r: usize| if r < DOF { r } else { r - DOF };
        (
            ::core::array::from_fn(|r| {
                ::core::array::from_fn(|c| {
                    let (i, j) = (joint(r), joint(c));
                    // dqd'_i / dx_c.
                    let velocity = if c < DOF { dt * a[i][j] } else { dt * b[i][j] + delta(i, j) };
                    if r >= DOF { velocity } else if c < DOF { dt * velocity + delta(i, j) } else { dt * velocity }
                })
            }),
            ::core::array::from_fn(|r| {
                let i = joint(r);
                ::core::array::from_fn(|j| if r >= DOF { dt * m[i][j] } else { dt * (dt * m[i][j]) })
            }),
        )
    }
}

pub fn semi_implicit_euler_step_frictionless(_: &TypeNames) -> TokenStream {
    quote!(semi_implicit_euler_step(q, qd, &without_friction(qd, tau), dt))
}

/// With the armature inductance neglected, at joint i: `(N K_T / R) V = tau + (N^2 K_T K_E / R) qd`,
/// where `tau` is the full inverse dynamics (rotor inertia and friction included).
pub fn motor_voltages(_: &TypeNames) -> TokenStream {
    quote! {
        let tau = inverse_dynamics(q, qd, qdd);
        ::core::array::from_fn(|i| tau[i] / MOTOR_GAIN[i] + MOTOR_EMF[i] * qd[i])
    }
}

pub fn forward_dynamics_voltage(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    quote! {
        let tau: [#r; DOF] = ::core::array::from_fn(|i| MOTOR_GAIN[i] * volts[i] - MOTOR_DAMPING[i] * qd[i]);
        forward_dynamics(q, qd, &tau)
    }
}

/// The last body's (the last joint's, mimic joints included) ten parameters `[m, m c, I about the origin]` plus the payload's, by the
/// parallel-axis theorem: `I_o += I_c + m (|c|^2 1 - c c^T)`.
pub fn add_payload(types: &TypeNames) -> TokenStream {
    // Fourteen parameters per joint (its body's ten, then four of its own), after a floating
    // base's ten: the last body's ten end where the joints' four per joint begin. A floating
    // body without joints carries the payload itself.
    let last = if types.floating {
        quote!(let last = 10 * ((NPARAMS - 10) / 14);)
    } else {
        quote!(let last = 10 * (NPARAMS / 14 - 1);)
    };
    quote! {
        let (m, c, ic) = (mass, com, inertia_about_com);
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        // The diagonal's |c|^2 as `cc * 1.0` (and `cc * 0.0` off it): exact, and one
        // expression for every entry type.
        let io = |a: usize, b: usize| ic[a][b] + m * (cc * (if a == b { 1.0 } else { 0.0 }) - c[a] * c[b]);
        let add = [m, m * c[0], m * c[1], m * c[2], io(0, 0), io(0, 1), io(1, 1), io(0, 2), io(1, 2), io(2, 2)];
        #last
        ::core::array::from_fn(|k| if (last..last + 10).contains(&k) { p[k] + add[k - last] } else { p[k] })
    }
}

/// The contact system shared by every contact function: over the active contacts' Jacobian
/// rows J (row m = CONTACT_ROWS i + c is frame i's row c: the linear three of a point, all six
/// of a surface), `B = M^-1 J^T` and the LDL^T factors of `K = J B` (`contact_factor`); a pivot
/// below 1e-12 of the largest diagonal entry drops its direction (a redundant contact).
/// Inactive rows (a frame off contact, a point's angular rows) are unit rows, and their
/// right-hand sides are 0, so their solutions are 0. `contact_back` solves `K x = b` in place
/// on the factors, for any number of right-hand sides. `held(contacts, m)` says whether row m is active.
fn contact_solve_item(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let held = if types.surfaces {
        quote!(contacts[m / CONTACT_ROWS] && (m % CONTACT_ROWS < 3 || SURFACE_CONTACTS[m / CONTACT_ROWS]))
    } else {
        quote!(contacts[m / CONTACT_ROWS])
    };
    let inverse = if types.floating {
        let fns = solve_fns(r);
        quote! {
            #fns
            /// `x` turned into `M^-1 x` through M's factor along `PARENTS`.
            fn inverse_times<const W: usize>(factor: &[[#r; DOF]; DOF], x: &mut [[#r; W]; DOF]) {
                solve(factor, x);
            }
        }
    } else {
        quote! {
            /// `x` turned into `M^-1 x`, a row of `M^-1 x` a sum of multiples of x's rows.
            fn inverse_times<const W: usize>(minv: &[[#r; DOF]; DOF], x: &mut [[#r; W]; DOF]) {
                let y = *x;
                for (row, m) in x.iter_mut().zip(minv) {
                    *row = [0.0; W];
                    for (a, yl) in m.iter().zip(&y) {
                        if *a != 0.0 {
                            for (t, s) in row.iter_mut().zip(yl) {
                                *t += a * s;
                            }
                        }
                    }
                }
            }
        }
    };
    quote! {
        #inverse
        const N: usize = CONTACT_ROWS * NFRAMES;
        fn held(contacts: &[bool; NFRAMES], m: usize) -> bool {
            #held
        }
        #[allow(clippy::type_complexity)]
        fn contact_factor(
            inverse: &[[#r; DOF]; DOF],
            jacobians: &[[[#r; DOF]; 6]; NFRAMES],
            contacts: &[bool; NFRAMES],
        ) -> ([[#r; N]; DOF], [[#r; N]; DOF], [[#r; N]; N], [#r; N]) {
            // J^T over the active rows, `jt[l][m]` (0 on the others).
            let mut jt = [[0.0 as #r; N]; DOF];
            for m in (0..N).filter(|&m| held(contacts, m)) {
                let j = &jacobians[m / CONTACT_ROWS][m % CONTACT_ROWS];
                for l in 0..DOF {
                    jt[l][m] = j[l];
                }
            }
            // B = M^-1 J^T, then K = J B a row at a time (a multiple of a row of B added in),
            // which vectorises over the contact rows.
            let mut b = jt;
            inverse_times(inverse, &mut b);
            let mut system = [[0.0 as #r; N]; N];
            for l in 0..DOF {
                for m in 0..N {
                    let a = jt[l][m];
                    if a != 0.0 {
                        for n in 0..N {
                            system[m][n] += a * b[l][n];
                        }
                    }
                }
            }
            // The pivots' scale is the active rows' largest diagonal entry; the others are unit rows.
            let mut scale: #r = 0.0;
            for m in 0..N {
                if held(contacts, m) {
                    scale = if system[m][m] > scale { system[m][m] } else { scale };
                } else {
                    system[m][m] = 1.0;
                }
            }
            // LDL^T, in place below the diagonal; a vanishing pivot's direction is dropped.
            let mut d = [0.0 as #r; N];
            for c in 0..N {
                let pivot = system[c][c] - (0..c).fold(0.0, |s, k| s + system[c][k] * system[c][k] * d[k]);
                if !(pivot > 1e-12 * scale) {
                    for i in c + 1..N {
                        system[i][c] = 0.0;
                    }
                    continue;
                }
                d[c] = pivot;
                for i in c + 1..N {
                    let e = system[i][c] - (0..c).fold(0.0, |s, k| s + system[i][k] * system[c][k] * d[k]);
                    system[i][c] = e / pivot;
                }
            }
            (jt, b, system, d)
        }
        /// `K x = b` in place on the factors, for W right-hand sides at once (`x[m]` is row m of
        /// each), a row of x at a time; a dropped direction's row is 0.
        fn contact_back<const W: usize>(system: &[[#r; N]; N], d: &[#r; N], x: &mut [[#r; W]; N]) {
            for i in 0..N {
                for k in 0..i {
                    let a = system[i][k];
                    if a != 0.0 {
                        for c in 0..W {
                            x[i][c] -= a * x[k][c];
                        }
                    }
                }
            }
            for i in 0..N {
                let inv = if d[i] > 0.0 { 1.0 / d[i] } else { 0.0 };
                for c in 0..W {
                    x[i][c] *= inv;
                }
            }
            for i in (0..N).rev() {
                for k in i + 1..N {
                    let a = system[k][i];
                    if a != 0.0 {
                        for c in 0..W {
                            x[i][c] -= a * x[k][c];
                        }
                    }
                }
            }
        }
    }
}

/// The columns of a derivative by the KKT identity, for the derivative functions, all at once:
/// the solution of `M dx - J^T dy = r1`, `J dx = r2` on the contact system's factors, in place:
/// `x` holds `M^-1 r1` (`[coordinate][column]`) and becomes dx, `y` holds `r2` (`[contact
/// row][column]`, read on the active rows) and becomes dy: `dy` from `K dy = r2 - J M^-1 r1`
/// and `dx = M^-1 r1 + B dy`. Every step adds multiples of whole rows, which vectorises over
/// the W columns.
fn contact_column_item(r: &TokenStream) -> TokenStream {
    quote! {
        fn contact_columns<const W: usize>(
            (jt, b, system, d): (&[[#r; N]; DOF], &[[#r; N]; DOF], &[[#r; N]; N], &[#r; N]),
            contacts: &[bool; NFRAMES],
            x: &mut [[#r; W]; DOF],
            y: &mut [[#r; W]; N],
        ) {
            for m in (0..N).filter(|&m| !held(contacts, m)) {
                y[m] = [0.0; W];
            }
            for l in 0..DOF {
                for m in 0..N {
                    let a = jt[l][m];
                    if a != 0.0 {
                        for (t, s) in y[m].iter_mut().zip(&x[l]) {
                            *t -= a * *s;
                        }
                    }
                }
            }
            contact_back(system, d, y);
            for i in 0..DOF {
                for m in 0..N {
                    let a = b[i][m];
                    if a != 0.0 {
                        for (t, s) in x[i].iter_mut().zip(&y[m]) {
                            *t += a * *s;
                        }
                    }
                }
            }
        }
    }
}

/// A surface's linear rows hold its spatial acceleration `p'' - w x p'`: the classical
/// acceleration less `w x v` for the twist `(v, w) = J qd`. With surfaces, `twists` (each
/// surface's `J qd`, zero for points) and `spin(i, c)`, row c of frame i's `w x v` (0 on a
/// point's rows and on angular rows); without, nothing.
fn spin_items(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    if !types.surfaces {
        return quote!();
    }
    quote! {
        let twists: [[#r; 6]; NFRAMES] = ::core::array::from_fn(|i| {
            if !SURFACE_CONTACTS[i] {
                return [0.0; 6];
            }
            ::core::array::from_fn(|k| (0..DOF).fold(0.0, |s, l| s + jacobians[i][k][l] * qd[l]))
        });
        let cross = |x: [#r; 3], y: [#r; 3]| [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
        let spin = |i: usize, c: usize| -> #r {
            if !SURFACE_CONTACTS[i] || c >= 3 {
                return 0.0;
            }
            let t = &twists[i];
            cross([t[3], t[4], t[5]], [t[0], t[1], t[2]])[c]
        };
    }
}

/// The statements that solve the contact dynamics (stabilised or not), for it and for its
/// derivatives: the free accelerations `free` (`forward_dynamics`, or on a floating base
/// `M^-1 (tau - h)` through the factor), `inverse` ([`inverse_of`]), `jacobians`, the contact system's factors
/// `(b, system, d)`, the forces `f` over the N rows from `K f = -(J qdd_free + drift - spin +
/// correction)`, and `qdd = qdd_free + B f`. Baumgarte's correction is `kp (p - reference) + kd
/// J qd` on a linear row and `kd J qd` on an angular one, 0 without it.
fn contact_solution(types: &TypeNames, stabilised: bool) -> TokenStream {
    let r = &types.real;
    let (poses, correction) = if stabilised {
        (
            quote!(let poses = frame_poses(q);),
            quote!(
                (if c < 3 { kp * (poses[i][c][3] - references[i][c]) } else { 0.0 })
                    + kd * (0..DOF).fold(0.0, |s, l| s + j[l] * qd[l])
            ),
        )
    } else {
        (quote!(), quote!(0.0))
    };
    let (spin, spun) = (spin_items(types), if types.surfaces { quote!(-spin(i, c)) } else { quote!() });
    let inverse = inverse_of(types);
    // On a floating base the free accelerations come through the factor the contacts need
    // anyway, M^-1 (tau - h) with h the inverse dynamics at rest: a Newton-Euler pass and a
    // solve, where the articulated-body pass is twice the operations and code that competes
    // with the derivatives' for the cache.
    let free = if types.floating {
        quote! {
            let free: [#r; DOF] = {
                let h = inverse_dynamics(q, qd, &[0.0; DOF]);
                let mut x: [[#r; 1]; DOF] = ::core::array::from_fn(|i| [tau[i] - h[i]]);
                inverse_times(&inverse, &mut x);
                x.map(|x| x[0])
            };
        }
    } else {
        quote!(let free = forward_dynamics(q, qd, tau);)
    };
    quote! {
        let drifts = frame_drifts(q, qd);
        let (inverse, jacobians) = (#inverse, frame_jacobians(q));
        #free
        #poses
        #spin
        let (jt, b, system, d) = contact_factor(&inverse, &jacobians, contacts);
        let mut f: [[#r; 1]; N] = ::core::array::from_fn(|m| {
            if !held(contacts, m) {
                return [0.0];
            }
            let (i, c) = (m / CONTACT_ROWS, m % CONTACT_ROWS);
            let j = &jacobians[i][c];
            [-((0..DOF).fold(0.0, |s, l| s + j[l] * free[l]) + drifts[i][c] #spun + #correction)]
        });
        contact_back(&system, &d, &mut f);
        let f: [#r; N] = f.map(|x| x[0]);
        let qdd: [#r; DOF] = ::core::array::from_fn(|k| free[k] + (0..N).fold(0.0, |s, m| s + b[k][m] * f[m]));
    }
}

/// What the contact functions apply M^-1 with (`inverse_times`): a floating base's factor
/// along `PARENTS`, whose solve skips the tree's zeros, or a fixed base's M^-1.
fn inverse_of(types: &TypeNames) -> TokenStream {
    if types.floating { quote!(mass_matrix_factor(q)) } else { quote!(mass_matrix_inverse(q)) }
}

/// The statements that solve an impact: the factors as in [`contact_solution`], the impulses
/// `l` over the N rows from `K l = -(1 + e) J qd`, and `after = qd + B l`, so that
/// `J after = -e J qd`.
fn impulse_solution(types: &TypeNames) -> TokenStream {
    let (r, inverse) = (&types.real, inverse_of(types));
    quote! {
        let (inverse, jacobians) = (#inverse, frame_jacobians(q));
        let (jt, b, system, d) = contact_factor(&inverse, &jacobians, contacts);
        let mut l: [[#r; 1]; N] = ::core::array::from_fn(|m| {
            if !held(contacts, m) {
                return [0.0];
            }
            let j = &jacobians[m / CONTACT_ROWS][m % CONTACT_ROWS];
            [-(1.0 + restitution) * (0..DOF).fold(0.0, |s, k| s + j[k] * qd[k])]
        });
        contact_back(&system, &d, &mut l);
        let l: [#r; N] = l.map(|x| x[0]);
        let after: [#r; DOF] = ::core::array::from_fn(|k| qd[k] + (0..N).fold(0.0, |s, m| s + b[k][m] * l[m]));
    }
}

/// The N rows of a per-contact result `x` as `[frame][row]`, zero off contact.
fn per_frame(r: &TokenStream, x: &TokenStream) -> TokenStream {
    quote! {
        {
            let per_frame: [[#r; CONTACT_ROWS]; NFRAMES] = ::core::array::from_fn(|i| {
                if contacts[i] { ::core::array::from_fn(|c| #x[CONTACT_ROWS * i + c]) } else { [0.0; CONTACT_ROWS] }
            });
            per_frame
        }
    }
}

/// Forward dynamics with rigid contacts ([`contact_solution`]): `(qdd, forces)`.
pub fn contact_dynamics(types: &TypeNames) -> TokenStream {
    contact_dynamics_body(types, false)
}

/// [`contact_dynamics`] with Baumgarte's correction: the contacts' accelerations held at
/// `-kp (p - reference) - kd J qd` rather than 0.
pub fn contact_dynamics_stabilised(types: &TypeNames) -> TokenStream {
    contact_dynamics_body(types, true)
}

fn contact_dynamics_body(types: &TypeNames, stabilised: bool) -> TokenStream {
    let r = &types.real;
    let (solve, solution, forces) =
        (contact_solve_item(types), contact_solution(types, stabilised), per_frame(r, &quote!(f)));
    quote! {
        #solve
        #solution
        (qdd, #forces)
    }
}

/// An impact's velocity jump ([`impulse_solution`]): `(qd_after, impulses)`.
pub fn impulse_dynamics(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let (solve, solution, impulses) = (contact_solve_item(types), impulse_solution(types), per_frame(r, &quote!(l)));
    quote! {
        #solve
        #solution
        (after, #impulses)
    }
}

/// The derivatives of the contact dynamics by the KKT identity: at `(qdd, f)` of
/// [`contact_solution`] (solved once, its factors reused), for each column x of q, qd and tau,
/// `r1 = dtau/dx - dphi/dx` (phi the inverse dynamics under the contact forces as wrenches,
/// `inverse_dynamics_external_derivatives`) and `r2 = -dpsi/dx` over the active rows (psi the
/// contacts' accelerations: `frame_acceleration_derivatives`, less a surface's `d(w x v)/dx`),
/// then `contact_column`: `M dqdd - J^T df = r1` and `J dqdd = r2`.
pub fn contact_dynamics_derivatives(types: &TypeNames) -> TokenStream {
    contact_derivatives_body(types, false)
}

/// The same for [`contact_dynamics_stabilised`]: the correction adds `-kp J` to a q column's
/// linear `r2` (the contact point moves with J) and `-kd d(J qd)/dx` to the q and qd columns'
/// (with `d(J qd)/dq` from `frame_velocity_derivatives` and `d(J qd)/dqd = J`).
pub fn contact_dynamics_stabilised_derivatives(types: &TypeNames) -> TokenStream {
    contact_derivatives_body(types, true)
}

fn contact_derivatives_body(types: &TypeNames, stabilised: bool) -> TokenStream {
    let r = &types.real;
    let (solve, column, solution) =
        (contact_solve_item(types), contact_column_item(r), contact_solution(types, stabilised));
    // d(J qd)/dq, for the velocity gain and a surface's spin.
    let velocity =
        if stabilised || types.surfaces { quote!(let dv_q = frame_velocity_derivatives(q, qd);) } else { quote!() };
    // The gains' terms of r2: -kp J on a linear row's q columns, -kd d(J qd)/dx.
    let correction = if stabilised {
        quote! {
            for (m, row) in rows.iter_mut().enumerate() {
                let (i, c) = (m / CONTACT_ROWS, m % CONTACT_ROWS);
                let (j, v) = (&jacobians[i][c], &dv_q[i][c]);
                let p = if c < 3 { kp } else { 0.0 };
                for col in 0..DOF {
                    row[col] -= p * j[col] + kd * v[col];
                    row[DOF + col] -= kd * j[col];
                }
            }
        }
    } else {
        quote!()
    };
    // d(w x v)/dx = dw x v + w x dv on a surface's linear rows, for the twist t = (v, w) and
    // its derivative dt (d(J qd)/dq for q, J for qd): row c gains dw[p] v[n] - dw[n] v[p] +
    // w[p] dv[n] - w[n] dv[p], (p, n) the axes after c; four multiples of rows.
    let spin = if types.surfaces {
        quote! {
            for i in (0..NFRAMES).filter(|&i| SURFACE_CONTACTS[i]) {
                let t = &twists[i];
                for c in 0..3 {
                    let (p, n) = ((c + 1) % 3, (c + 2) % 3);
                    let row = &mut rows[CONTACT_ROWS * i + c];
                    for (x, dt) in [&dv_q[i], &jacobians[i]].into_iter().enumerate() {
                        for col in 0..DOF {
                            row[x * DOF + col] +=
                                dt[3 + p][col] * t[n] - dt[3 + n][col] * t[p] + t[3 + p] * dt[n][col] - t[3 + n] * dt[p][col];
                        }
                    }
                }
            }
        }
    } else {
        quote!()
    };
    quote! {
        #solve
        #column
        #solution
        let w: [[#r; 6]; NFRAMES] =
            ::core::array::from_fn(|i| ::core::array::from_fn(|k| if k < CONTACT_ROWS { f[CONTACT_ROWS * i + k] } else { 0.0 }));
        let (phi_q, phi_qd) = inverse_dynamics_external_derivatives(q, qd, &qdd, &w);
        let (psi_q, psi_qd) = frame_acceleration_derivatives(q, qd, &qdd);
        #velocity
        // The columns of q (x = 0), qd (1) and tau (2) side by side, column c of x at x DOF + c:
        // M^-1 r1, r1 being -dphi/dx (the identity for tau), and r2 = -dpsi/dx with the gains'
        // and a surface's spin's terms; whole rows at a time.
        let mut columns = [[0.0 as #r; 3 * DOF]; DOF];
        for (i, row) in columns.iter_mut().enumerate() {
            for col in 0..DOF {
                row[col] = -phi_q[i][col];
                row[DOF + col] = -phi_qd[i][col];
            }
            row[2 * DOF + i] = 1.0;
        }
        inverse_times(&inverse, &mut columns);
        let mut rows = [[0.0 as #r; 3 * DOF]; N];
        for (m, row) in rows.iter_mut().enumerate() {
            let (i, c) = (m / CONTACT_ROWS, m % CONTACT_ROWS);
            for col in 0..DOF {
                row[col] = -psi_q[i][c][col];
                row[DOF + col] = -psi_qd[i][c][col];
            }
        }
        #correction
        #spin
        contact_columns((&jt, &b, &system, &d), contacts, &mut columns, &mut rows);
        let dqdd: [[[#r; DOF]; DOF]; 3] =
            ::core::array::from_fn(|x| ::core::array::from_fn(|i| ::core::array::from_fn(|col| columns[i][x * DOF + col])));
        let df: [[[[#r; DOF]; CONTACT_ROWS]; NFRAMES]; 3] = ::core::array::from_fn(|x| {
            ::core::array::from_fn(|i| {
                ::core::array::from_fn(|c| ::core::array::from_fn(|col| rows[CONTACT_ROWS * i + c][x * DOF + col]))
            })
        });
        let [da_dq, da_dqd, da_dtau] = dqdd;
        let [df_dq, df_dqd, df_dtau] = df;
        (da_dq, da_dqd, da_dtau, df_dq, df_dqd, df_dtau)
    }
}

/// The derivatives of an impact's jump by the KKT identity, as [`contact_dynamics_derivatives`]:
/// at `(qd_after, L)` of [`impulse_solution`] (solved once, its factors reused), `u = qd_after -
/// qd` and the constraint's target velocity `t = qd_after + e qd`. A q column has `r1 = -d(M u -
/// J^T L)/dq`, `impulse_torque_derivatives` at (u, L), and `r2 = -d(J t)/dq`,
/// `frame_velocity_derivatives` at t. A qd column
/// has `r1 = M e_c` (so `M^-1 r1 = e_c`) and `r2 = -e J e_c`.
pub fn impulse_dynamics_derivatives(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let (solve, column, solution) = (contact_solve_item(types), contact_column_item(r), impulse_solution(types));
    quote! {
        #solve
        #column
        #solution
        let u: [#r; DOF] = ::core::array::from_fn(|k| after[k] - qd[k]);
        let target: [#r; DOF] = ::core::array::from_fn(|k| after[k] + restitution * qd[k]);
        let w: [[#r; 6]; NFRAMES] =
            ::core::array::from_fn(|i| ::core::array::from_fn(|k| if k < CONTACT_ROWS { l[CONTACT_ROWS * i + k] } else { 0.0 }));
        let phi = impulse_torque_derivatives(q, &u, &w);
        let psi = frame_velocity_derivatives(q, &target);
        // The q columns: M^-1 r1 of -d(M u - J^T L)/dq, and r2.
        let mut x: [[#r; DOF]; DOF] = phi.map(|row| row.map(|v| -v));
        inverse_times(&inverse, &mut x);
        let mut y: [[#r; DOF]; N] = ::core::array::from_fn(|n| psi[n / CONTACT_ROWS][n % CONTACT_ROWS].map(|v| -v));
        contact_columns((&jt, &b, &system, &d), contacts, &mut x, &mut y);
        // The qd columns: M^-1 r1 is the identity (M^-1 M), and r2 = -e J.
        let mut xd: [[#r; DOF]; DOF] = ::core::array::from_fn(|i| ::core::array::from_fn(|c| if i == c { 1.0 } else { 0.0 }));
        let mut yd: [[#r; DOF]; N] =
            ::core::array::from_fn(|n| jacobians[n / CONTACT_ROWS][n % CONTACT_ROWS].map(|v| -restitution * v));
        contact_columns((&jt, &b, &system, &d), contacts, &mut xd, &mut yd);
        let per_frame = |y: &[[#r; DOF]; N]| -> [[[#r; DOF]; CONTACT_ROWS]; NFRAMES] {
            ::core::array::from_fn(|i| ::core::array::from_fn(|c| y[CONTACT_ROWS * i + c]))
        };
        let (dv_dq, dv_dqd, dl_dq, dl_dqd) = (x, xd, per_frame(&y), per_frame(&yd));
        (dv_dq, dv_dqd, dl_dq, dl_dqd)
    }
}

/// The solve through a floating base's factored M (`mass_matrix_factor`): `fn solve(&f, &mut
/// x)` turns `x` into `M^-1 x`, each row of `x` coordinate i of `W` right-hand sides, so that
/// every entry of L is one operation over a row, for all the right-hand sides at once:
/// `L^T z = x` from the leaves, `z` times `D^-1`, then `L x = z` from the root, along
/// `PARENTS`; `fn inverse(&f)`, M^-1 from it. Then `let f = mass_matrix_factor(q);`.
fn solve_items(r: &TokenStream) -> TokenStream {
    let fns = solve_fns(r);
    quote! {
        #fns
        let f = mass_matrix_factor(q);
    }
}

/// [`solve_items`]' two functions, `solve` and `inverse`, without the factor.
fn solve_fns(r: &TokenStream) -> TokenStream {
    quote! {
        fn solve<const W: usize>(f: &[[#r; DOF]; DOF], x: &mut [[#r; W]; DOF]) {
            for i in (1..DOF).rev() {
                let row = x[i];
                let mut j = PARENTS[i];
                while let Some(p) = j {
                    let l = f[i][p];
                    for (t, s) in x[p].iter_mut().zip(&row) {
                        *t -= l * *s;
                    }
                    j = PARENTS[p];
                }
            }
            for (i, row) in x.iter_mut().enumerate() {
                let d = f[i][i];
                for t in row.iter_mut() {
                    *t *= d;
                }
            }
            for i in 1..DOF {
                let mut row = x[i];
                let mut j = PARENTS[i];
                while let Some(p) = j {
                    let l = f[i][p];
                    for (t, s) in row.iter_mut().zip(&x[p]) {
                        *t -= l * *s;
                    }
                    j = PARENTS[p];
                }
                x[i] = row;
            }
        }
        // M^-1 from the identity, its lower triangle the upper's mirror: exactly symmetric.
        fn inverse(f: &[[#r; DOF]; DOF]) -> [[#r; DOF]; DOF] {
            let mut m = [[0.0 as #r; DOF]; DOF];
            for (i, row) in m.iter_mut().enumerate() {
                row[i] = 1.0;
            }
            solve(f, &mut m);
            for i in 1..DOF {
                for j in 0..i {
                    m[i][j] = m[j][i];
                }
            }
            m
        }
    }
}

/// On a floating base: `M^-1`, solved at run time ([`solve_items`]) from the identity, exactly
/// symmetric.
pub fn floating_mass_matrix_inverse(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let factored = solve_items(r);
    quote! {
        #factored
        inverse(&f)
    }
}

/// On a floating base: `(dqdd/dq, dqdd/dqd, M^-1) = M^-1 (-dtau/dq, -dtau/dqd, 1)` at
/// `qdd = M^-1 (tau - inverse_dynamics(q, qd, 0))` (the forward dynamics, to rounding), with
/// M factored once ([`solve_items`]) and each right-hand side matrix solved whole.
pub fn floating_forward_dynamics_derivatives(types: &TypeNames) -> TokenStream {
    let r = &types.real;
    let factored = solve_items(r);
    quote! {
        #factored
        let bias = inverse_dynamics(q, qd, &[0.0; DOF]);
        let mut qdd: [[#r; 1]; DOF] = ::core::array::from_fn(|i| [tau[i] - bias[i]]);
        solve(&f, &mut qdd);
        let (dq, dqd) = inverse_dynamics_derivatives(q, qd, &qdd.map(|a| a[0]));
        // -dtau/dq, -dtau/dqd and the identity side by side, solved in one pass.
        let mut x = [[0.0 as #r; 3 * DOF]; DOF];
        for (i, row) in x.iter_mut().enumerate() {
            for j in 0..DOF {
                row[j] = -dq[i][j];
                row[DOF + j] = -dqd[i][j];
            }
            row[2 * DOF + i] = 1.0;
        }
        solve(&f, &mut x);
        // The three blocks copied out by rows (nested `from_fn` closures were calls here).
        let mut out = ([[0.0 as #r; DOF]; DOF], [[0.0 as #r; DOF]; DOF], [[0.0 as #r; DOF]; DOF]);
        for (i, row) in x.iter().enumerate() {
            out.0[i].copy_from_slice(&row[..DOF]);
            out.1[i].copy_from_slice(&row[DOF..2 * DOF]);
            out.2[i].copy_from_slice(&row[2 * DOF..]);
        }
        for i in 1..DOF {
            for j in 0..i {
                out.2[i][j] = out.2[j][i];
            }
        }
        out
    }
}

/// On a floating base, in the tangent spaces: with `qd' = qd + dt qdd` and
/// `q' = integrate(q, qd', dt)`, whose Jacobians are `(D0, D1)` ([`integrate_jacobians`]):
/// `dqd'/dx = [dt a, 1 + dt b]`, `dq'/dq = D0 + D1 dt a`, `dq'/dqd = D1 (1 + dt b)`, and
/// `dqd'/dtau = dt m`, `dq'/dtau = D1 dt m`, for qdd's derivatives `(a, b, m)`.
fn floating_euler_jacobians(r: &TokenStream) -> TokenStream {
    quote! {
        let (a, b, m) = forward_dynamics_derivatives(q, qd, tau);
        let qdd = forward_dynamics(q, qd, tau);
        let qd1: [#r; DOF] = ::core::array::from_fn(|i| qd[i] + dt * qdd[i]);
        let (d0, d1) = integrate_jacobians(q, &qd1, dt);
        let delta = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
        // dqd'/dx for a state column c (q's tangent first, then qd).
        let velocity = |i: usize, c: usize| -> #r { if c < DOF { dt * a[i][c] } else { dt * b[i][c - DOF] + delta(i, c - DOF) } };
        (
            ::core::array::from_fn(|row| {
                ::core::array::from_fn(|c| {
                    if row >= DOF {
                        return velocity(row - DOF, c);
                    }
                    let through = (0..DOF).fold(0.0, |s, k| s + d1[row][k] * velocity(k, c));
                    if c < DOF { d0[row][c] + through } else { through }
                })
            }),
            ::core::array::from_fn(|row| {
                ::core::array::from_fn(|j| {
                    if row >= DOF {
                        dt * m[row - DOF][j]
                    } else {
                        (0..DOF).fold(0.0, |s, k| s + d1[row][k] * (dt * m[k][j]))
                    }
                })
            }),
        )
    }
}
