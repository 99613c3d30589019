// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/singular_joint.toml");
}

fn main() {
    let _ = robot::forward_dynamics(&[0.0; 2], &[0.0; 2], &[0.0; 2]);
}
