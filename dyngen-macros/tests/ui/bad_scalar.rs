// An unknown scalar type is an error at its literal.
mod robot {
    dyngen_macros::dynamics!("../../../../robots/puma560.toml", scalar = "f16");
}

fn main() {}
