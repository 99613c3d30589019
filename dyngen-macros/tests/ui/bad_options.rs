// Every bad option is reported at once, each at its place with its hint (`floating` is short
// for `floating_base`), and the stub after them keeps the file's DOF: no follow-on error.
mod robot {
    dyngen_macros::dynamics!("../../../../robots/puma560.toml", floating = true, lanes = 3, nalgebra = "yes");
}

fn main() {
    let q = [0.0; robot::DOF];
    let _ = robot::inverse_dynamics(&q, &q, &q);
}
