// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/bad_joint_type.toml");
}

fn main() {
    // The stub keeps the API: no follow-on error here.
    let _ = robot::inverse_dynamics(&[0.0], &[0.0], &[0.0]);
}
