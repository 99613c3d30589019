// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    // Three faults, reported together at the literal: a misspelt key, an unreadable angle and
    // an inertia that is not positive semi-definite.
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/collected_errors.toml");
}

fn main() {
    let _ = robot::gravity(&[0.0]);
}
