// trybuild compiles this in target/tests/trybuild/dyngen-tests, so the path climbs back
// to the workspace (the default target folder is assumed).
mod panda {
    // Without a tip the Panda is a tree: the arm and two fingers, the second coupled to the
    // first by <mimic>, which is refused with its location. The stub has the tree's nine
    // joints, so the call below raises no follow-on error.
    dyngen_macros::dynamics!("../../../../robots/panda.urdf");
}

fn main() {
    let _ = panda::mass_matrix(&[0.0; 9]);
}
