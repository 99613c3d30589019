//! Bad robot files given to `dynamics!` fail to compile with one located error at the
//! path literal, and no follow-on errors (trybuild; expected messages beside each case).

#[test]
fn bad_robot_files_are_compile_errors() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
