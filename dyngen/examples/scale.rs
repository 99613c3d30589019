//! Scale study: synthetic serial chains of N = 2..12 revolute joints (twists alternating
//! 90°, 0, -90°, offsets and link lengths on every joint, full COMs). For each N it prints the
//! operation counts and the generation time of every stage, fits the growth exponent of the
//! counts, and writes `docs/scale.svg`.
//!
//! `cargo run --release -p dyngen --example scale`; with an argument N it only writes the
//! chain's TOML to standard output (used to measure build times).

use std::time::Instant;

fn chain(n: usize) -> String {
    let mut s = format!("name = \"chain{n}\"\ndh = \"standard\"\n");
    for k in 0..n {
        let alpha = ["90deg", "0", "-90deg"][k % 3];
        let (a, d) = (0.3 + 0.05 * (k % 4) as f64, 0.1 + 0.02 * (k % 3) as f64);
        let m = 4.0 / (1.0 + k as f64 * 0.3);
        s += &format!(
            "\n[[joints]]\ntype = \"revolute\"\na = {a}\nalpha = \"{alpha}\"\nd = {d}\nmass = {m:.3}\ncom = [{:.3}, 0.01, {:.3}]\n\
             inertia = {{ xx = {:.4}, yy = {:.4}, zz = {:.4} }}\nactuator = {{ rotor_inertia = 1e-4, gear_ratio = 50, viscous = 1e-3 }}\n",
            -a / 2.0,
            d / 3.0,
            0.02 * m,
            0.03 * m,
            0.035 * m
        );
    }
    s
}

fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::MAX;
    let mut out = None;
    for _ in 0..runs {
        let t = Instant::now();
        let v = f();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        out = Some(v);
    }
    (out.expect("one run"), best)
}

const FUNCTIONS: [&str; 6] =
    ["mass_matrix", "christoffel", "coriolis", "gravity", "inverse_dynamics", "forward_dynamics"];

fn main() {
    if let Some(n) = std::env::args().nth(1).and_then(|a| a.parse().ok()) {
        print!("{}", chain(n));
        return;
    }
    let mut rows = Vec::new();
    println!(
        "| N | nodes | lines | model ms | emit ms | format ms | {} |",
        FUNCTIONS.map(|f| format!("{f} mul")).join(" | ")
    );
    println!("|---|---|---|---|---|---|{}", "---|".repeat(FUNCTIONS.len()));
    for n in 2..=12 {
        let src = chain(n);
        let robot = dyngen::parse(&src, "chain.toml").expect("a valid chain");
        let (model, t_model) = best_of(3, || {
            let mut m = dyngen::Model::new(&robot);
            dyngen::emit::derive(&mut m, &dyngen::Options::default());
            m
        });
        let (module, t_emit) = best_of(3, || dyngen::emit::module(&mut model.clone(), &dyngen::Options::default()));
        let (text, t_format) = best_of(3, || dyngen::emit::format_file("chain.toml", &module.tokens));
        let muls: Vec<u32> =
            FUNCTIONS.iter().map(|f| module.stats.iter().find(|s| s.name == *f).expect("emitted").ops.mul).collect();
        println!(
            "| {n} | {} | {} | {t_model:.1} | {t_emit:.1} | {t_format:.1} | {} |",
            model.graph.len(),
            text.lines().count(),
            muls.iter().map(u32::to_string).collect::<Vec<_>>().join(" | ")
        );
        rows.push((n, muls, t_model + t_emit + t_format));
    }
    // Growth exponents: least squares of log(count) against log(N), for N >= 4.
    println!();
    for (k, f) in FUNCTIONS.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            rows.iter().filter(|r| r.0 >= 4).map(|r| ((r.0 as f64).ln(), f64::from(r.1[k]).ln())).collect();
        println!("{f}: multiplications grow as N^{:.2}", slope(&pts));
    }
    let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.0 >= 4).map(|r| ((r.0 as f64).ln(), r.2.ln())).collect();
    println!("generation time grows as N^{:.2}", slope(&pts));
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/scale.svg");
    match plot(&path, &rows) {
        Ok(()) => println!("plot: docs/scale.svg"),
        Err(e) => eprintln!("cannot write the plot: {e}"),
    }
}

fn slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let num: f64 = pts.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = pts.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    num / den
}

fn plot(path: &std::path::Path, rows: &[(usize, Vec<u32>, f64)]) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let top = rows.iter().flat_map(|r| r.1.iter().copied()).max().unwrap_or(1) as f64;
    let mut chart = ChartBuilder::on(&root)
        .caption("Multiplications per emitted function against the number of joints", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d((2.0..12.0f64).log_scale(), (10.0..top * 1.5).log_scale())?;
    chart.configure_mesh().x_desc("joints N (log)").y_desc("multiplications (log)").draw()?;
    for (k, f) in FUNCTIONS.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        chart
            .draw_series(LineSeries::new(rows.iter().map(|r| (r.0 as f64, f64::from(r.1[k]))), color.stroke_width(2)))?
            .label(*f)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
