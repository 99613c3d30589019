// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/negative_mass.toml");
}

fn main() {
    let _ = robot::mass_matrix(&[0.0]);
}
