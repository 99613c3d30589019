// trybuild compiles this in target/tests/trybuild/dyngen-macros, so the path climbs back
// to the workspace (the default target folder is assumed).
mod robot {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/no_such_robot.toml");
}

fn main() {}
