//! Prints, for each robot file given, the generation time per stage and the operation
//! counts of every emitted function: `cargo run --release -p dyngen --example ops -- robots/*.toml`.

use std::time::Instant;

fn main() {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: ops ROBOT.toml...");
        std::process::exit(2);
    }
    for file in files {
        let t0 = Instant::now();
        let robot = match dyngen::load(std::path::Path::new(&file), &file) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
        let t1 = Instant::now();
        let mut model = dyngen::Model::new(&robot);
        let t2 = Instant::now();
        let module = dyngen::emit::module(&mut model, &dyngen::Options::default());
        let t3 = Instant::now();
        let text = dyngen::emit::format_file(&robot.source, &module.tokens);
        let t4 = Instant::now();
        println!(
            "{file}: {} joints, {} graph nodes, {} lines; parse {:.2} ms, model {:.2} ms, emit {:.2} ms, format {:.2} ms",
            robot.dof(),
            model.graph.len(),
            text.lines().count(),
            ms(t1 - t0),
            ms(t2 - t1),
            ms(t3 - t2),
            ms(t4 - t3)
        );
        println!(
            "  {:<18} {:>6} {:>6} {:>6} {:>5} {:>5} {:>4} {:>4}",
            "function", "add", "sub", "mul", "div", "neg", "sin", "cos"
        );
        for s in &module.stats {
            let o = s.ops;
            println!(
                "  {:<18} {:>6} {:>6} {:>6} {:>5} {:>5} {:>4} {:>4}",
                s.name, o.add, o.sub, o.mul, o.div, o.neg, o.sin, o.cos
            );
        }
    }
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
