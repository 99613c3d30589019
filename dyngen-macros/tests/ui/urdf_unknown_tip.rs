// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
//
// The error is at the `tip` option, and the stub has the DOF of the chain to the link the hint
// offers (the Panda's seven arm joints), so that code written for that chain compiles: no
// follow-on error ("this operation will panic at runtime") from `JOINT_NAMES[6]`.
mod panda {
    dyngen_macros::dynamics!("../../../../robots/panda.urdf", tip = "panda_hnd");
}

fn main() {
    let q = [0.1; panda::DOF];
    let _ = panda::mass_matrix(&q);
    let _ = panda::JOINT_NAMES[6];
}
