//! Every emitted function runs without touching the heap: a counting global allocator
//! sees zero allocations while they run.

use crate::robots::{panda, puma560, stanford, ur5};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if ARMED.with(Cell::get) {
            COUNT.with(|c| c.set(c.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|c| c.set(0));
    ARMED.with(|a| a.set(true));
    f();
    ARMED.with(|a| a.set(false));
    COUNT.with(Cell::get)
}

macro_rules! no_alloc {
    ($m:ident) => {{
        let q = [0.3; $m::DOF];
        let qd = [-0.2; $m::DOF];
        let qdd = [0.1; $m::DOF];
        let mut sink = 0.0;
        let n = allocations(|| {
            sink += $m::mass_matrix(&q)[0][0];
            sink += $m::christoffel(&q)[0][0][1];
            sink += $m::coriolis_matrix(&q, &qd)[0][1];
            sink += $m::coriolis(&q, &qd)[0];
            sink += $m::gravity(&q)[1];
            sink += $m::friction(&qd)[0];
            sink += $m::inverse_dynamics(&q, &qd, &qdd)[0];
            sink += $m::forward_dynamics(&q, &qd, &qdd)[0];
            sink += $m::kinetic_energy(&q, &qd);
            sink += $m::potential_energy(&q);
            sink += $m::end_effector_pose(&q)[0][3];
            sink += $m::jacobian(&q)[0][0];
            sink += $m::regressor(&q, &qd, &qdd)[0][9];
            sink += $m::base_regressor(&q, &qd, &qdd)[0][0];
            let p = $m::add_payload(
                &$m::PARAMS,
                1.0,
                &[0.0, 0.0, 0.1],
                &[[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]],
            );
            sink += $m::base_parameters(&p)[0];
            sink += $m::inverse_dynamics_with(&p, &q, &qd, &qdd)[0];
            sink += $m::mass_matrix_with(&p, &q)[0][0];
            sink += $m::gravity_with(&p, &q)[1];
            sink += $m::forward_dynamics_with(&p, &q, &qd, &qdd)[0];
            sink += $m::inverse_dynamics_derivatives(&q, &qd, &qdd).0[0][1];
            sink += $m::forward_dynamics_derivatives(&q, &qd, &qdd).1[1][0];
            sink += $m::mass_matrix_inverse(&q)[0][0];
            sink += $m::semi_implicit_euler_jacobians(&q, &qd, &qdd, 1e-3).0[0][0];
        });
        assert!(sink.is_finite());
        assert_eq!(n, 0, "{} allocated {n} times", stringify!($m));
    }};
}

#[test]
fn emitted_functions_never_allocate() {
    // The counter itself works:
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 10]))) >= 1);
    no_alloc!(puma560);
    no_alloc!(stanford);
}

#[test]
fn urdf_robots_never_allocate() {
    no_alloc!(ur5);
    no_alloc!(panda);
    let n = allocations(|| {
        let _ = std::hint::black_box(puma560::rk4_step(&[0.1; 6], &[0.2; 6], &[0.0; 6], 1e-3));
        let _ =
            std::hint::black_box(puma560::semi_implicit_euler_step_frictionless(&[0.1; 6], &[0.2; 6], &[0.0; 6], 1e-3));
        let _ = std::hint::black_box(puma560::motor_voltages(&[0.1; 6], &[0.2; 6], &[0.3; 6]));
    });
    assert_eq!(n, 0, "the integrators and motor functions allocated {n} times");
}
