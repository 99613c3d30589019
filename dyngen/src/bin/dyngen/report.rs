//! `dyngen report`: one self-contained HTML page about a robot, for a person to read.
//!
//! In order: the kinematic tree drawn as an SVG (joints with their types and parents, the
//! frames), D's pattern as a picture, the checks (`dyngen check`'s summary, its warnings and
//! snapped constants), the operation counts of every emitted function and of the Newton-Euler
//! stages, then every closed form grouped by output, typeset as MathML (which browsers render
//! natively), long entries broken into named sub-terms. The page has no script and fetches
//! nothing; the same robot gives the same bytes.

use std::fmt::Write as _;

use dyngen::emit::text::{self, Format};
use dyngen::{MassEntry, Model, Options, Robot};

/// The page, or what stopped it (a closed form the MathML converter refuses).
pub fn page(robot: &Robot, model: &mut Model, summary: &str) -> Result<String, String> {
    let floating = model.is_floating();
    dyngen::emit::derive(model, &Options::default());
    let module = dyngen::emit::module(model, &Options::default());
    let stages = (!floating).then(|| dyngen::emit::inverse_dynamics_stages(model));
    let pattern = model.mass_matrix_pattern(text::EXPANSION_CAP);

    let mut html = String::new();
    let title = format!("{} — dyngen report", robot.name);
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n",
        escape(&title)
    );
    let base = if floating { "on a floating base (Pinocchio's free flyer)" } else { "on a fixed base" };
    let _ = writeln!(
        html,
        "<header><h1>{}</h1><p>{} · {} joints {base} · dyngen {}</p></header>",
        escape(&robot.name),
        escape(&robot.source),
        robot.dof(),
        env!("CARGO_PKG_VERSION")
    );
    html += "<nav><a href=\"#tree\">Tree</a> <a href=\"#pattern\">D pattern</a> <a href=\"#checks\">Checks</a> <a href=\"#ops\">Operations</a> <a href=\"#equations\">Equations</a></nav>\n";

    html += "<section id=\"tree\"><h2>Kinematic tree</h2>\n";
    html += "<p>Each joint with its type, hanging from its parent; the frames of <code>FRAMES</code> below the joint that moves them.</p>\n";
    html += &tree_svg(robot);
    html += "</section>\n";

    html += "<section id=\"pattern\"><h2>The pattern of D(q)</h2>\n";
    html += &pattern_svg(robot, &pattern);
    html += "</section>\n";

    html += "<section id=\"checks\"><h2>Checks</h2>\n<pre class=\"checks\">";
    html += &escape(summary);
    html += "</pre></section>\n";

    html += "<section id=\"ops\"><h2>Operations</h2>\n";
    html += "<p>Per emitted function, after simplification and fused multiply-adds; <em>paired</em> counts the statements computed two lanes at a time over mirrored limbs.</p>\n";
    html += "<table><thead><tr><th>function</th><th>add</th><th>sub</th><th>mul</th><th>div</th><th>neg</th><th>sin</th><th>cos</th><th>sqrt</th><th>fma</th><th>paired</th><th>form</th></tr></thead><tbody>\n";
    for s in &module.stats {
        let o = s.ops;
        let _ = writeln!(
            html,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(s.name),
            o.add,
            o.sub,
            o.mul,
            o.div,
            o.neg,
            o.sin,
            o.cos,
            o.sqrt,
            o.fma,
            s.paired,
            escape(s.form)
        );
    }
    html += "</tbody></table>\n";
    if let Some(stages) = &stages {
        html += "<h3>inverse_dynamics by Newton-Euler stage</h3>\n<p>Graph operations, before fma fusion.</p>\n<table><thead><tr><th>stage</th><th>operations</th></tr></thead><tbody>\n";
        for (name, n) in stages {
            let _ = writeln!(html, "<tr><td>{}</td><td>{n}</td></tr>", escape(name));
        }
        let total: u64 = stages.iter().map(|(_, n)| n).sum();
        let _ = writeln!(html, "<tr><td><strong>total</strong></td><td><strong>{total}</strong></td></tr>");
        html += "</tbody></table>\n";
    }
    html += "</section>\n";

    html += "<section id=\"equations\"><h2>Closed forms</h2>\n";
    html += &equations(robot, model)?;
    html += "</section>\n</body>\n</html>\n";
    Ok(html)
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}\
header p{color:#555}nav a{margin-right:1em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\
pre{background:#f6f6f6;padding:1em;overflow-x:auto;font-size:13px}table{border-collapse:collapse;font-size:13px}\
td,th{border:1px solid #ddd;padding:2px 8px;text-align:right}td:first-child,th:first-child,td:last-child,th:last-child{text-align:left}\
.eq{overflow-x:auto;margin:.3em 0}.eq math{font-size:15px;math-style:normal}pre.checks{white-space:pre-wrap}svg text{font-family:system-ui,sans-serif}\
details{margin:.5em 0}summary{cursor:pointer;font-weight:600}";

/// `&`, `<`, `>` and `"` as entities.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The tree, laid out by depth (rows) and by leaves in joint order (columns): each joint a box
/// with its name and type, an edge to its parent (the base at the top), the frames below the
/// joints that move them.
fn tree_svg(robot: &Robot) -> String {
    let n = robot.joints.len();
    let children = |p: Option<usize>| -> Vec<usize> { (0..n).filter(|&k| robot.joints[k].parent == p).collect() };
    let mut depth = vec![1usize; n];
    for k in 0..n {
        depth[k] = robot.joints[k].parent.map_or(1, |p| depth[p] + 1);
    }
    // Columns: leaves take the next slot, a joint sits over the middle of its children.
    let mut x = vec![0.0f64; n];
    let mut next = 0.0;
    fn place(k: usize, robot: &Robot, x: &mut [f64], next: &mut f64, children: &dyn Fn(Option<usize>) -> Vec<usize>) {
        let kids = children(Some(k));
        let frames = robot.frames.iter().filter(|f| f.joint == Some(k)).count();
        if kids.is_empty() {
            x[k] = *next;
            *next += 1.0 + (frames.max(1) - 1) as f64;
        } else {
            for &c in &kids {
                place(c, robot, x, next, children);
            }
            x[k] = (x[kids[0]] + x[kids[kids.len() - 1]]) / 2.0;
        }
    }
    let roots = children(None);
    for &r in &roots {
        place(r, robot, &mut x, &mut next, &children);
    }
    let base_frames: Vec<&dyngen::robot::NamedFrame> = robot.frames.iter().filter(|f| f.joint.is_none()).collect();
    let (col, row, w, h) = (170.0, 78.0, 150.0, 40.0);
    let width = (next.max(1.0) + base_frames.len() as f64) * col + 40.0;
    let max_depth = depth.iter().copied().max().unwrap_or(0);
    let frames_below = robot.frames.iter().any(|f| f.joint.is_some());
    let height = 20.0 + max_depth as f64 * row + h / 2.0 + if frames_below { 40.0 } else { 10.0 };
    let cx = |k: usize| 20.0 + x[k] * col + w / 2.0;
    let cy = |d: usize| 20.0 + d as f64 * row;
    let root_x = if roots.is_empty() {
        20.0 + w / 2.0
    } else {
        (roots.iter().map(|&r| cx(r)).fold(f64::INFINITY, f64::min)
            + roots.iter().map(|&r| cx(r)).fold(f64::NEG_INFINITY, f64::max))
            / 2.0
    };
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" role=\"img\" aria-label=\"kinematic tree\">\n"
    );
    // Edges first, under the boxes.
    for k in 0..n {
        let (px, py) = robot.joints[k].parent.map_or((root_x, cy(0)), |p| (cx(p), cy(depth[p])));
        let _ = writeln!(
            s,
            "<line x1=\"{px:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"#888\"/>",
            py + h / 2.0,
            cx(k),
            cy(depth[k]) - h / 2.0
        );
    }
    let base_label = if robot.floating_base { "base (free flyer)" } else { "base (fixed)" };
    let _ = writeln!(
        s,
        "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{w}\" height=\"{h}\" rx=\"6\" fill=\"#eee\" stroke=\"#555\"/><text x=\"{root_x:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"13\">{base_label}</text>",
        root_x - w / 2.0,
        cy(0) - h / 2.0,
        cy(0) + 4.0
    );
    for (i, f) in base_frames.iter().enumerate() {
        let fx = root_x + w / 2.0 + 20.0 + i as f64 * col;
        frame_mark(&mut s, fx, cy(0), &f.name);
    }
    for (k, j) in robot.joints.iter().enumerate() {
        let kind = match (j.kind, j.continuous, &j.mimic) {
            (_, _, Some(m)) => format!("mimic of {}", robot.joints[m.primary].name),
            (dyngen::robot::JointKind::Prismatic, _, _) => "prismatic".into(),
            (_, true, _) => "continuous".into(),
            _ => "revolute".into(),
        };
        let fill = if j.mimic.is_some() { "#fde9c9" } else { "#dde8f7" };
        let (x0, y0) = (cx(k) - w / 2.0, cy(depth[k]) - h / 2.0);
        let _ = writeln!(
            s,
            "<rect x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{w}\" height=\"{h}\" rx=\"6\" fill=\"{fill}\" stroke=\"#3a5f95\"/><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"600\">{}. {}</text><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\">{}</text>",
            cx(k),
            y0 + 16.0,
            k + 1,
            escape(&clip(&j.name, 20)),
            cx(k),
            y0 + 32.0,
            escape(&kind)
        );
        for (i, f) in robot.frames.iter().filter(|f| f.joint == Some(k)).enumerate() {
            frame_mark(&mut s, cx(k) + i as f64 * col, cy(depth[k]) + h / 2.0 + 26.0, &f.name);
        }
    }
    s += "</svg>\n";
    s
}

/// A frame: a diamond with its name.
fn frame_mark(s: &mut String, x: f64, y: f64, name: &str) {
    let _ = writeln!(
        s,
        "<path d=\"M{x:.1} {:.1} l6 6 l-6 6 l-6 -6 z\" fill=\"#c0392b\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" fill=\"#c0392b\">{}</text>",
        y - 6.0,
        x + 9.0,
        y + 4.0,
        escape(&clip(name, 22))
    );
}

/// A name cut to `n` characters, with an ellipsis.
fn clip(s: &str, n: usize) -> String {
    if s.chars().count() <= n { s.to_string() } else { s.chars().take(n - 1).chain(['…']).collect() }
}

/// D's pattern as a grid: an entry that varies with q dark, a nonzero constant light, a
/// constant zero grey, a zero of the topology (different branches) blank; rows named.
fn pattern_svg(robot: &Robot, pattern: &[Vec<MassEntry>]) -> String {
    let n = pattern.len();
    let base = n - robot.dof();
    let names: Vec<String> = ["base vx", "base vy", "base vz", "base wx", "base wy", "base wz"][..base]
        .iter()
        .map(|s| (*s).to_string())
        .chain(robot.joints.iter().map(|j| j.name.clone()))
        .collect();
    let count = |e: fn(&MassEntry) -> bool| pattern.iter().flatten().filter(|x| e(x)).count();
    let (varies, constant, zero, branches) = (
        count(|e| matches!(e, MassEntry::Varies(_))),
        count(|e| matches!(e, MassEntry::Constant)),
        count(|e| matches!(e, MassEntry::Zero)),
        count(|e| matches!(e, MassEntry::Branches)),
    );
    let mut s = format!(
        "<p>{n} × {n}: {varies} entries vary with q, {constant} are nonzero constants, {zero} constant zeros, and {branches} are exact zeros of the topology (joints on different branches).</p>\n"
    );
    let cell = if n > 30 { 12.0 } else { 18.0 };
    let label = 9.0 * names.iter().map(|x| x.chars().count().min(24)).max().unwrap_or(4) as f64 + 30.0;
    let size = label + cell * n as f64 + 10.0;
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{size:.0}\" height=\"{:.0}\" role=\"img\" aria-label=\"pattern of D\">",
        30.0 + cell * n as f64 + 10.0
    );
    let top = 30.0;
    for (i, name) in names.iter().enumerate() {
        let y = top + cell * i as f64;
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\" font-size=\"11\">{} {}</text>",
            label - 6.0,
            y + cell * 0.7,
            i + 1,
            escape(&clip(name, 24))
        );
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"10\">{}</text>",
            label + cell * (i as f64 + 0.5),
            top - 8.0,
            i + 1
        );
    }
    for (i, row) in pattern.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            let fill = match e {
                MassEntry::Varies(_) => "#1f4e99",
                MassEntry::Constant => "#f0a030",
                MassEntry::Zero => "#cccccc",
                MassEntry::Branches => "#ffffff",
            };
            let _ = writeln!(
                s,
                "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{cell}\" height=\"{cell}\" fill=\"{fill}\" stroke=\"#e4e4e4\"><title>d{}_{}: {}</title></rect>",
                label + cell * j as f64,
                top + cell * i as f64,
                i + 1,
                j + 1,
                match e {
                    MassEntry::Varies(_) => "varies with q",
                    MassEntry::Constant => "a nonzero constant",
                    MassEntry::Zero => "a constant zero",
                    MassEntry::Branches => "zero: different branches",
                }
            );
        }
    }
    s += "</svg>\n<p><span style=\"color:#1f4e99\">■</span> varies with q &nbsp; <span style=\"color:#f0a030\">■</span> nonzero constant &nbsp; <span style=\"color:#aaa\">■</span> constant zero &nbsp; □ zero of the topology</p>\n";
    s
}

/// Which output a printed line belongs to, by its left-hand side (and, for the sines and
/// cosines, its right-hand side).
fn group(lhs: &str, rhs: &str) -> &'static str {
    if rhs.starts_with("\\cos") || rhs.starts_with("\\sin") {
        return "Abbreviations";
    }
    let head = lhs.split(['_', '^']).next().unwrap_or(lhs);
    match head {
        "d" => "Mass matrix D(q)",
        "c" => "Christoffel symbols",
        "C" => "Coriolis matrix C(q, q̇)",
        "h" => "Velocity terms h = C(q, q̇) q̇",
        "G" => "Gravity G(q)",
        "b" => "Friction b(q̇)",
        "\\tau" => "Joint torques τ",
        "K" | "P" => "Energies",
        "V" => "Motor voltages",
        "t" => "Shared sub-expressions",
        _ => "Other",
    }
}

/// Every closed form, grouped by output, as MathML; on a floating base the joints' block of M,
/// which is the fixed-base D of the same tree.
fn equations(robot: &Robot, model: &mut Model) -> Result<String, String> {
    let mut html = String::new();
    let latex = if model.is_floating() {
        html += "<p>On a floating base this page prints the joints' block of M(q), which is the fixed-base D of the same tree (the base's rows, C, G and τ in closed form are not printed yet: <code>dyngen equations</code> works on fixed bases).</p>\n";
        let fixed = Robot { floating_base: false, ..robot.clone() };
        let mut fixed_model = Model::of(&fixed);
        let n = fixed.dof();
        let sep = if n >= 10 { "_" } else { "" };
        let terms: Vec<String> =
            (0..n).flat_map(|i| (i..n).map(move |j| format!("d{}{sep}{}", i + 1, j + 1))).collect();
        text::render(&mut fixed_model, &terms, Format::Latex, 6)?
    } else {
        text::render(model, &[], Format::Latex, 6)?
    };
    let mut groups: Vec<(&str, Vec<String>)> = Vec::new();
    let mut zeros = 0;
    for line in latex.lines() {
        let (lhs, rhs) = line.split_once(" = ").unwrap_or((line, ""));
        // Exact zeros are in the pattern, not listed one by one.
        if rhs == "0" {
            zeros += 1;
            continue;
        }
        let name = group(lhs, rhs);
        // A thin space after a sine or cosine, which the converter leaves out: `cos q₁`.
        let spaced = line.replace("\\cos q", "\\cos\\, q").replace("\\sin q", "\\sin\\, q");
        // Inline, so that it sits at the left (CSS gives it display size).
        let math = latex2mathml::latex_to_mathml(&spaced, latex2mathml::DisplayStyle::Inline)
            .map_err(|e| format!("cannot typeset `{line}`: {e}"))?;
        match groups.iter_mut().find(|(g, _)| *g == name) {
            Some((_, lines)) => lines.push(math),
            None => groups.push((name, vec![math])),
        }
    }
    if zeros > 0 {
        let _ =
            writeln!(html, "<p>{zeros} entries that are exactly 0 are left out (D's are in its pattern above).</p>");
    }
    for (name, lines) in groups {
        // The abbreviations and the largest groups folded, the others open.
        let open = if name != "Abbreviations" && lines.len() <= 400 { " open" } else { "" };
        let _ = writeln!(html, "<details{open}><summary>{} ({} lines)</summary>", escape(name), lines.len());
        for m in lines {
            let _ = writeln!(html, "<div class=\"eq\">{m}</div>");
        }
        html += "</details>\n";
    }
    Ok(html)
}
