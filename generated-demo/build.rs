//! Generates the Stanford arm's dynamics into OUT_DIR with dyngen's build.rs API.

fn main() {
    // The Stanford arm's textbook data relaxes two consistency checks (its file says why):
    // known warnings, not printed at every build.
    if let Err(e) = dyngen::Builder::new().robot("../robots/stanford.toml").emit_warnings(false).compile() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
