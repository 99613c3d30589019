// contact_derivatives on a floating base (not emitted yet) is an error at the option, with the
// robot's stub after it.
mod robot {
    dyngen_macros::dynamics!("../../../../tests/robots/solo12.urdf", floating_base = true, contact_derivatives = true);
}

fn main() {
    let q = [0.0; robot::DOF];
    let _ = q;
}
