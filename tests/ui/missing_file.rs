// trybuild compiles this in target/tests/trybuild/dyngen-tests, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    dyngen_macros::dynamics!("../../../../tests/ui/no_such_robot.toml");
}

fn main() {}
