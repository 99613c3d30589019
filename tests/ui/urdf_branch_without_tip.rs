// trybuild compiles this in target/tests/trybuild/dyngen-tests, so the path climbs back
// to the workspace (the default target folder is assumed).
mod panda {
    // The Panda's hand branches into two fingers: without a tip the chain is ambiguous.
    dyngen_macros::dynamics!("../../../../robots/panda.urdf");
}

fn main() {
    let _ = panda::mass_matrix(&[0.0; 7]);
}
