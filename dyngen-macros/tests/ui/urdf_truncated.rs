// A URDF cut short is an XML syntax error at the end of the file.
mod arm {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/urdf_truncated.urdf");
}

fn main() {}
