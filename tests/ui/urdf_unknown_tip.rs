// trybuild compiles this in target/tests/trybuild/dyngen-tests, so the path climbs back
// to the workspace (the default target folder is assumed).
mod panda {
    dyngen_macros::dynamics!("../../../../robots/panda.urdf", tip = "panda_hnd");
}

fn main() {}
