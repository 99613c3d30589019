//! The functions written in Rust over other outputs: integrators over `forward_dynamics` and
//! the DC-motor functions, and the payload helper. Allocation-free, no dependency. Each is
//! written over the entry type `real` (`f64`, `f32`, or a batch's lane vector, whose operators
//! take plain literals), so that one text serves every target.

use proc_macro2::TokenStream;
use quote::quote;

/// Private helpers the integrators call.
pub fn support_items(real: &TokenStream) -> TokenStream {
    let r = real;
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

pub fn rk4_step(_: &TokenStream) -> TokenStream {
    quote!(rk4(q, qd, dt, |q, qd| forward_dynamics(q, qd, tau)))
}

pub fn rk4_step_frictionless(_: &TokenStream) -> TokenStream {
    quote!(rk4(q, qd, dt, |q, qd| forward_dynamics(q, qd, &without_friction(qd, tau))))
}

pub fn semi_implicit_euler_step(r: &TokenStream) -> TokenStream {
    quote! {
        let qdd = forward_dynamics(q, qd, tau);
        let qd1: [#r; DOF] = ::core::array::from_fn(|i| qd[i] + dt * qdd[i]);
        (::core::array::from_fn(|i| q[i] + dt * qd1[i]), qd1)
    }
}

/// With qd' = qd + dt qdd and q' = q + dt qd': dqd'/dx = [dt a, I + dt b] and
/// dq'/dx = [I + dt^2 a, dt (I + dt b)], where (a, b, m) are qdd's derivatives; the inputs give
/// dqd'/dtau = dt m and dq'/dtau = dt^2 m.
pub fn semi_implicit_euler_jacobians(_: &TokenStream) -> TokenStream {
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

pub fn semi_implicit_euler_step_frictionless(_: &TokenStream) -> TokenStream {
    quote!(semi_implicit_euler_step(q, qd, &without_friction(qd, tau), dt))
}

/// With the armature inductance neglected, at joint i: `(N K_T / R) V = tau + (N^2 K_T K_E / R) qd`,
/// where `tau` is the full inverse dynamics (rotor inertia and friction included).
pub fn motor_voltages(_: &TokenStream) -> TokenStream {
    quote! {
        let tau = inverse_dynamics(q, qd, qdd);
        ::core::array::from_fn(|i| tau[i] / MOTOR_GAIN[i] + MOTOR_EMF[i] * qd[i])
    }
}

pub fn forward_dynamics_voltage(r: &TokenStream) -> TokenStream {
    quote! {
        let tau: [#r; DOF] = ::core::array::from_fn(|i| MOTOR_GAIN[i] * volts[i] - MOTOR_DAMPING[i] * qd[i]);
        forward_dynamics(q, qd, &tau)
    }
}

/// The last body's (the last joint's, mimic joints included) ten parameters `[m, m c, I about the origin]` plus the payload's, by the
/// parallel-axis theorem: `I_o += I_c + m (|c|^2 1 - c c^T)`.
pub fn add_payload(_: &TokenStream) -> TokenStream {
    quote! {
        let (m, c, ic) = (mass, com, inertia_about_com);
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        // The diagonal's |c|^2 as `cc * 1.0` (and `cc * 0.0` off it): exact, and one
        // expression for every entry type.
        let io = |a: usize, b: usize| ic[a][b] + m * (cc * (if a == b { 1.0 } else { 0.0 }) - c[a] * c[b]);
        let add = [m, m * c[0], m * c[1], m * c[2], io(0, 0), io(0, 1), io(1, 1), io(0, 2), io(1, 2), io(2, 2)];
        // Fourteen parameters per body: ten, then four of its joint's.
        let last = 10 * (NPARAMS / 14 - 1);
        ::core::array::from_fn(|k| if (last..last + 10).contains(&k) { p[k] + add[k - last] } else { p[k] })
    }
}
