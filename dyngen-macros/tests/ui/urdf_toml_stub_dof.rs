// The chain could be read, so the stub has the chain's DOF: code written for six joints sees
// the one error about the file, not follow-on type errors.
mod arm {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/urdf_toml_stub_dof.toml");
}

fn main() {
    let q: [f64; 6] = [0.0; arm::DOF];
    let _tau: [f64; 6] = arm::gravity(&q);
}
