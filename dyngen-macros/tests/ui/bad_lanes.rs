// A lane count other than 4 or 8 is an error at its literal.
mod robot {
    dyngen_macros::dynamics!("../../../../robots/puma560.toml", lanes = 3);
}

fn main() {}
