//! Generates the Stanford arm's dynamics into OUT_DIR with dyngen's build.rs API.

fn main() {
    if let Err(e) = dyngen::Builder::new().robot("../robots/stanford.toml").compile() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
