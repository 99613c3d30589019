// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
mod gripper {
    // A mimic joint with multiplier 0 never moves (any other multiplier is modelled): the error
    // is at the multiplier, and the stub has the one coordinate, so the call below raises no
    // follow-on.
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/urdf_mimic_multiplier.urdf");
}

fn main() {
    let _ = gripper::mass_matrix(&[0.0; 1]);
}
