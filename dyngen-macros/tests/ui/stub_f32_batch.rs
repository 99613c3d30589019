// A bad robot file with `scalar = "f32", lanes = 4`: the file's error is the only one, though
// the code calls the f32 functions and the batch ones.
mod robot {
    dyngen_macros::dynamics!("../../../../dyngen-macros/tests/ui/negative_mass.toml", scalar = "f32", lanes = 4);
}

fn main() {
    let g: [f32; 2] = robot::gravity(&[0.0f32; 2]);
    let b: [[f32; robot::batch::LANES]; 2] = robot::batch::gravity(&[[0.0f32; 4]; 2]);
    let _ = (g, b, robot::PARAMS[0] + 1.0f32);
}
