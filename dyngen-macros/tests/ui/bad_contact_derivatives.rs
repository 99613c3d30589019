// contact_derivatives on a chain without frames (nothing to differentiate) is an error at the
// option, with the robot's stub after it.
mod robot {
    dyngen_macros::dynamics!("../../../../robots/puma560.toml", contact_derivatives = true);
}

fn main() {
    let q = [0.0; robot::DOF];
    let _ = robot::inverse_dynamics(&q, &q, &q);
}
