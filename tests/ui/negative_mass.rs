// trybuild compiles this in target/tests/trybuild/dyngen-tests, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    dyngen_macros::dynamics!("../../../../tests/ui/negative_mass.toml");
}

fn main() {
    let _ = robot::mass_matrix(&[0.0]);
}
