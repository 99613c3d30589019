// A snapping tolerance out of [0, 1e-3) is an error at its value.
mod robot {
    dyngen_macros::dynamics!("../../../../robots/ur5.urdf", snap_tolerance = 0.01);
}

fn main() {
    let q = [0.0; robot::DOF];
    let _ = robot::inverse_dynamics(&q, &q, &q);
}
