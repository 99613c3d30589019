//! The closed forms as text or LaTeX, indexed from 1 as in the lecture notes: d_ij (upper
//! triangle), c_kij (named `c_112` in text, `c_{1,1,2}` in LaTeX, apart from the cosine
//! abbreviations `c23`), the Coriolis-matrix entries C_kj, the velocity terms h_i, G_i, the
//! friction terms b_i, tau_i, the energies K and P, and with motors the voltages V_i.
//!
//! Entries are printed as expanded, reduced sums of products with angle sums folded
//! (see [`crate::sym::poly`]), after a list of the abbreviations they use. An entry too large to
//! expand is printed over shared temporaries `t1, t2, ...` instead. C_kj, h_i, tau_i, K and V_i
//! are written in terms of the entries above them, which is how the lecture defines them.
//!
//! A symbolic model's parameters print by name, and its coefficients as fractions where a
//! fraction is what they are (`m1*l1^2/3`).

use std::collections::BTreeSet;

use super::program::{Roots, schedule};
use crate::lagrange::Model;
use crate::sym::poly::{self, Atom, Poly};
use crate::sym::{Graph, Id, Mask, Node, Var};

/// Output flavour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Plain text, parseable back: `d11 = 2.5 + 0.6*c2`.
    Text,
    /// One LaTeX math line per equation: `d_{11} = 2.5 + 0.6\,c_{2}`.
    Latex,
}

/// Expansions larger than this many terms fall back to temporaries.
pub const EXPANSION_CAP: usize = 4000;

/// An entry of more terms than this prints as a short sum over named sub-terms
/// (`Style::split_poly`), not as one long line.
pub const SUB_TERM_TERMS: usize = 8;

/// What an entry is made of.
#[derive(Clone, Debug)]
enum Body {
    /// An expression of the graph.
    Expr(Id),
    /// `sum coef * entry * monomial`, referring to entries printed before (or to none).
    Refs(Vec<(f64, Option<String>, poly::Mono)>),
}

/// One named equation.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The name, as `--term` takes it: `d12`, `c_112`, `C12`, `h2`, `G3`, `b3`, `tau3`, `K`,
    /// `P`, `V1`.
    pub name: String,
    latex: String,
    body: Body,
}

fn sep(n: usize) -> &'static str {
    if n >= 10 { "_" } else { "" }
}

fn idx(n: usize, parts: &[usize]) -> String {
    parts.iter().map(|p| (p + 1).to_string()).collect::<Vec<_>>().join(sep(n))
}

fn latex_idx(n: usize, parts: &[usize]) -> String {
    parts.iter().map(|p| (p + 1).to_string()).collect::<Vec<_>>().join(if n >= 10 { "," } else { "" })
}

/// `qd_a qd_b` as a monomial.
fn velocities(a: usize, b: usize) -> poly::Mono {
    if a == b { vec![(Atom::Qd(a as u8), 2)] } else { vec![(Atom::Qd(a as u8), 1), (Atom::Qd(b as u8), 1)] }
}

/// Every entry of the model, in the lecture's order.
pub fn entries(model: &mut Model) -> Vec<Entry> {
    let n = model.dof;
    let (d, christoffel, gravity, friction, potential) =
        (model.mass_matrix(), model.christoffel(), model.gravity(), model.friction(), model.potential_energy());
    let motors = model.description.motors.clone();
    let pseudo = model.pseudo_inertias();
    // A symbolic model's V_i = R/(N K_T) tau_i + N K_E qd_i, over the atom tau_i.
    let coefficients = model.voltage_coefficients().map(<[[Id; 2]]>::to_vec);
    let voltage: Option<Vec<Id>> = coefficients.map(|c| {
        let g = &mut model.graph;
        c.iter()
            .enumerate()
            .map(|(i, &[inv_gain, emf])| {
                let (tau, qd) = (g.var(Var::Tau(i as u8)), g.var(Var::Qd(i as u8)));
                let (a, b) = (g.mul(inv_gain, tau), g.mul(emf, qd));
                g.add(a, b)
            })
            .collect()
    });
    let g = &model.graph;
    // A symbol whose expanded form is empty is zero, though its graph may not be the zero node
    // (the PUMA's c_166, c_213): it is left out of the list, of C and of h.
    let ids: Vec<Id> = christoffel.iter().flatten().flatten().copied().collect();
    let expanded = poly::expand(g, &ids, EXPANSION_CAP);
    let mut zero =
        expanded.iter().zip(&ids).map(|(p, &id)| id == g.zero() || p.as_ref().is_some_and(|p| p.terms.is_empty()));
    let christoffel: Vec<Vec<Vec<bool>>> = (0..n)
        .map(|_| (0..n).map(|_| (0..n).map(|_| !zero.next().expect("n^3 symbols")).collect()).collect())
        .collect();
    let nonzero = |k: usize, i: usize, j: usize| christoffel[k][i][j];
    let mut out = Vec::new();
    let d_name = |i: usize, j: usize| format!("d{}", idx(n, &[i.min(j), i.max(j)]));
    // "c_" keeps the Christoffel symbols apart from the cosine abbreviations (c234 = cos(q2 + q3 + q4)).
    let c_name = |k: usize, i: usize, j: usize| format!("c_{}", idx(n, &[k, i.min(j), i.max(j)]));
    let entry = |name: String, latex: String, body: Body| Entry { name, latex, body };
    let one = |i: usize, text: &str, latex: &str| (format!("{text}{}", i + 1), format!("{latex}_{{{}}}", i + 1));
    for i in 0..n {
        for j in i..n {
            out.push(entry(d_name(i, j), format!("d_{{{}}}", latex_idx(n, &[i, j])), Body::Expr(d[i][j])));
        }
    }
    for k in 0..n {
        for i in 0..n {
            for j in i..n {
                if nonzero(k, i, j) {
                    let id = ids[(k * n + i) * n + j];
                    let latex = format!("c_{{{},{},{}}}", k + 1, i + 1, j + 1);
                    out.push(entry(c_name(k, i, j), latex, Body::Expr(id)));
                }
            }
        }
    }
    for k in 0..n {
        for j in 0..n {
            let refs = (0..n)
                .filter(|&i| nonzero(k, i, j))
                .map(|i| (1.0, Some(c_name(k, i, j)), vec![(Atom::Qd(i as u8), 1)]))
                .collect();
            let latex = format!("C_{{{}}}", latex_idx(n, &[k, j]));
            out.push(entry(format!("C{}", idx(n, &[k, j])), latex, Body::Refs(refs)));
        }
    }
    // h_i = sum_jk c_ijk qd_j qd_k, each pair (j, k) with j < k twice.
    for i in 0..n {
        let mut refs = Vec::new();
        for j in 0..n {
            for k in j..n {
                if nonzero(i, j, k) {
                    refs.push((if j == k { 1.0 } else { 2.0 }, Some(c_name(i, j, k)), velocities(j, k)));
                }
            }
        }
        let (name, latex) = one(i, "h", "h");
        out.push(entry(name, latex, Body::Refs(refs)));
    }
    for i in 0..n {
        let (name, latex) = one(i, "G", "G");
        out.push(entry(name, latex, Body::Expr(gravity[i])));
    }
    for i in 0..n {
        let (name, latex) = one(i, "b", "b");
        out.push(entry(name, latex, Body::Expr(friction[i])));
    }
    for i in 0..n {
        let mut refs: Vec<(f64, Option<String>, poly::Mono)> =
            (0..n).map(|j| (1.0, Some(d_name(i, j)), vec![(Atom::Qdd(j as u8), 1)])).collect();
        refs.push((1.0, Some(format!("h{}", i + 1)), Vec::new()));
        refs.push((1.0, Some(format!("G{}", i + 1)), Vec::new()));
        if friction[i] != g.zero() {
            refs.push((1.0, Some(format!("b{}", i + 1)), Vec::new()));
        }
        let (name, latex) = one(i, "tau", "\\tau");
        out.push(entry(name, latex, Body::Refs(refs)));
    }
    // K = qd^T D qd / 2.
    let mut refs = Vec::new();
    for i in 0..n {
        for j in i..n {
            refs.push((if i == j { 0.5 } else { 1.0 }, Some(d_name(i, j)), velocities(i, j)));
        }
    }
    out.push(entry("K".into(), "K".into(), Body::Refs(refs)));
    out.push(entry("P".into(), "P".into(), Body::Expr(potential)));
    // J_i of each link, upper triangle row by row: not in the dynamics listing, asked for by
    // `--term J2` or `--pseudo-inertia`.
    for (i, j) in pseudo.iter().enumerate() {
        for r in 0..4 {
            for c in r..4 {
                let name = format!("J{}_{}{}", i + 1, r + 1, c + 1);
                out.push(entry(name, format!("J_{{{},{}{}}}", i + 1, r + 1, c + 1), Body::Expr(j[r][c])));
            }
        }
    }
    // V_i = tau_i / (N K_T / R) + N K_E qd_i: in symbols where the file names the constants.
    if let Some(voltage) = voltage {
        for (i, v) in voltage.into_iter().enumerate() {
            let (name, latex) = one(i, "V", "V");
            out.push(entry(name, latex, Body::Expr(v)));
        }
        return out;
    }
    for (i, m) in motors.iter().flatten().enumerate() {
        let refs = vec![
            (1.0 / m.gain, Some(format!("tau{}", i + 1)), Vec::new()),
            (m.emf, None, vec![(Atom::Qd(i as u8), 1)]),
        ];
        let (name, latex) = one(i, "V", "V");
        out.push(entry(name, latex, Body::Refs(refs)));
    }
    out
}

/// A number to `precision` significant digits, without trailing zeros.
pub fn number(v: f64, precision: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let exp = v.abs().log10().floor() as i32;
    if (-4..6).contains(&exp) {
        let decimals = (precision as i32 - 1 - exp).max(0) as usize;
        let s = format!("{v:.decimals$}");
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
    } else {
        let s = format!("{:.*e}", precision.saturating_sub(1), v);
        let (mantissa, e) = s.split_once('e').expect("exponent form");
        let mantissa =
            if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
        format!("{mantissa}e{e}")
    }
}

struct Style {
    format: Format,
    precision: usize,
    dof: usize,
    /// The parameters' names, for a symbolic model's `Atom::Param`.
    params: Vec<String>,
    /// Their LaTeX, where it is not [`latex_name`]'s (the recursion's quantities).
    param_latex: Vec<Option<String>>,
    /// Whether coefficients that are fractions print as fractions (a symbolic model's do).
    fractions: bool,
}

/// A parameter's name in LaTeX: `m2` is `m_{2}`, `Izz1` is `I_{zz1}`, `mass` is `\\mathrm{mass}`.
fn latex_name(name: &str) -> String {
    let mut chars = name.chars();
    let first: String = chars.next().into_iter().collect();
    let rest: String = chars.collect();
    let letters = name.chars().take_while(|c| c.is_alphabetic()).count();
    if rest.is_empty() {
        first
    } else if letters == 1 || rest.chars().all(|c| c.is_ascii_digit()) {
        format!("{first}_{{{}}}", rest.replace('_', ""))
    } else {
        format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
    }
}

/// `(n, d)` with `v = n / d`, for the denominators the textbook formulas make (`2^a 3^b` up
/// to 64: halves, thirds, twelfths): `m1*l1^2/3` reads as the lecture writes it, while a
/// number such as 9.81 or 0.82 stays a decimal.
fn fraction(v: f64) -> Option<(i64, i64)> {
    if v.fract() == 0.0 {
        return None;
    }
    [2, 3, 4, 6, 8, 9, 12, 16, 18, 24, 27, 32, 36, 48, 54, 64].into_iter().find_map(|d: i64| {
        let n = (v * d as f64).round();
        ((v * d as f64 - n).abs() <= 1e-12 * n.abs().max(1.0) && n.abs() <= 1000.0).then_some((n as i64, d))
    })
}

/// `(k, d)` with `x = k pi / d` to rounding, for d up to 36 (the multiples of 5 degrees and
/// of pi/12): an angle offset written as `"pi/6"` or `"30deg"` prints as `pi/6`.
fn pi_fraction(x: f64) -> Option<(i64, i64)> {
    (1..=36).find_map(|d: i64| {
        let k = (x * d as f64 / std::f64::consts::PI).round();
        let exact = k * std::f64::consts::PI / d as f64;
        (k != 0.0 && k.abs() <= 1000.0 && (x - exact).abs() <= 4.0 * f64::EPSILON * x.abs()).then_some((k as i64, d))
    })
}

impl Style {
    /// A positive angle: a multiple of pi exactly (`pi/6`, `2*pi/3`; `\frac{\pi}{6}` in
    /// LaTeX), any other as a number.
    fn angle(&self, x: f64) -> String {
        let Some((k, d)) = pi_fraction(x) else { return self.num(x) };
        match (self.format, k, d) {
            (Format::Text, 1, 1) => "pi".into(),
            (Format::Text, 1, _) => format!("pi/{d}"),
            (Format::Text, _, 1) => format!("{k}*pi"),
            (Format::Text, _, _) => format!("{k}*pi/{d}"),
            (Format::Latex, 1, 1) => "\\pi".into(),
            (Format::Latex, _, 1) => format!("{k}\\pi"),
            (Format::Latex, 1, _) => format!("\\frac{{\\pi}}{{{d}}}"),
            (Format::Latex, _, _) => format!("\\frac{{{k}\\pi}}{{{d}}}"),
        }
    }

    fn num(&self, v: f64) -> String {
        let s = number(v, self.precision);
        match (self.format, s.split_once('e')) {
            (Format::Latex, Some((m, e))) => format!("{m} \\times 10^{{{e}}}"),
            _ => s,
        }
    }

    fn joints(&self, mask: Mask) -> Vec<usize> {
        (0..64).filter(|j| mask & (1 << j) != 0).collect()
    }

    fn atom(&self, a: Atom) -> String {
        let n = self.dof;
        let text = self.format == Format::Text;
        match a {
            Atom::Param(k) => {
                let name = self.params.get(k as usize).cloned().unwrap_or_else(|| format!("p{k}"));
                match self.param_latex.get(k as usize) {
                    Some(Some(latex)) if !text => latex.clone(),
                    _ if text => name,
                    _ => latex_name(&name),
                }
            }
            // gbx for gravity's x component in the base frame.
            Atom::Gravity(k) => {
                let axis = ["x", "y", "z"][usize::from(k)];
                if text { format!("gb{axis}") } else { format!("g_{{b,{axis}}}") }
            }
            // R12 for the base orientation's entry in row 1, column 2.
            Atom::Rotation(k) => {
                let (r, c) = (k / 3 + 1, k % 3 + 1);
                if text { format!("R{r}{c}") } else { format!("R_{{{r}{c}}}") }
            }
            // w3 for the tip wrench's third component; w2_3 for frame 2's.
            Atom::Wrench(f, k) => {
                let name = if f == crate::sym::TIP { format!("w{}", k + 1) } else { format!("w{}_{}", f + 1, k + 1) };
                if text { name } else { format!("w_{{{}}}", &name[1..].replace('_', ",")) }
            }
            Atom::AbsParam(k) => {
                let name = self.params.get(k as usize).cloned().unwrap_or_else(|| format!("p{k}"));
                if text { format!("abs({name})") } else { format!("\\left|{}\\right|", latex_name(&name)) }
            }
            Atom::Sin(m) | Atom::Cos(m) => {
                let letter = if matches!(a, Atom::Sin(_)) { "s" } else { "c" };
                let js = self.joints(m);
                if text { format!("{letter}{}", idx(n, &js)) } else { format!("{letter}_{{{}}}", latex_idx(n, &js)) }
            }
            Atom::Q(j) => {
                if text {
                    format!("q{}", j + 1)
                } else {
                    format!("q_{{{}}}", j + 1)
                }
            }
            Atom::Qd(j) => {
                if text {
                    format!("qd{}", j + 1)
                } else {
                    format!("\\dot{{q}}_{{{}}}", j + 1)
                }
            }
            Atom::Qdd(j) => {
                if text {
                    format!("qdd{}", j + 1)
                } else {
                    format!("\\ddot{{q}}_{{{}}}", j + 1)
                }
            }
            Atom::Tau(j) => {
                if text {
                    format!("tau{}", j + 1)
                } else {
                    format!("\\tau_{{{}}}", j + 1)
                }
            }
            Atom::Forward(j) => {
                if text {
                    format!("[qd{} > 0]", j + 1)
                } else {
                    format!("[\\dot{{q}}_{{{}}} > 0]", j + 1)
                }
            }
            Atom::Backward(j) => {
                if text {
                    format!("[qd{} < 0]", j + 1)
                } else {
                    format!("[\\dot{{q}}_{{{}}} < 0]", j + 1)
                }
            }
        }
    }

    fn power(&self, base: String, p: u32) -> String {
        match (p, self.format) {
            (1, _) => base,
            (_, Format::Text) => format!("{base}^{p}"),
            (_, Format::Latex) => format!("{base}^{{{p}}}"),
        }
    }

    fn times(&self) -> &'static str {
        match self.format {
            Format::Text => "*",
            Format::Latex => "\\,",
        }
    }

    /// `coef * f1 * f2`, sign handled by the caller.
    fn product(&self, mag: f64, factors: Vec<String>) -> String {
        if let Some((n, d)) = self.fractions.then(|| fraction(mag)).flatten() {
            // m1*l1^2/3, 3*m2*l1/2 in text; \frac{1}{3}\,m_{1}\,l_{1}^{2} in LaTeX.
            return match self.format {
                Format::Text => {
                    let mut parts: Vec<String> = Vec::new();
                    if n != 1 || factors.is_empty() {
                        parts.push(n.to_string());
                    }
                    parts.extend(factors);
                    format!("{}/{d}", parts.join("*"))
                }
                Format::Latex => {
                    let mut parts = vec![format!("\\frac{{{n}}}{{{d}}}")];
                    parts.extend(factors);
                    parts.join(self.times())
                }
            };
        }
        let mut parts = Vec::new();
        if mag != 1.0 || factors.is_empty() {
            parts.push(self.num(mag));
        }
        parts.extend(factors);
        parts.join(self.times())
    }

    /// Joins signed terms: `a + b - c`.
    fn sum(&self, terms: Vec<(bool, String)>) -> String {
        if terms.is_empty() {
            return "0".into();
        }
        let mut s = String::new();
        for (n, (neg, body)) in terms.into_iter().enumerate() {
            match (n, neg) {
                (0, false) => s += &body,
                (0, true) => s += &format!("-{body}"),
                (_, false) => s += &format!(" + {body}"),
                (_, true) => s += &format!(" - {body}"),
            }
        }
        s
    }

    fn poly(&self, p: &Poly) -> String {
        let mut monomials: Vec<(&poly::Mono, &f64)> = p.terms.iter().collect();
        if self.fractions {
            // In symbols, the terms free of q first, as the lecture writes D11.
            monomials.sort_by_key(|(m, _)| m.iter().any(|(a, _)| !matches!(a, Atom::Param(_))));
        }
        let terms = monomials
            .into_iter()
            .map(|(m, c)| {
                let factors = m.iter().map(|(a, e)| self.power(self.atom(*a), *e)).collect();
                (*c < 0.0, self.product(c.abs(), factors))
            })
            .collect();
        self.sum(terms)
    }

    /// A polynomial of more than [`SUB_TERM_TERMS`] terms as a short sum over named sub-terms,
    /// each pushed to `subs` as (name, body) after the sub-terms it uses: the atom (a sine, a
    /// cosine, a rate, a parameter) in the most terms is factored out, `a*name`, and again on
    /// what is left until it is short or no atom is in two terms. Each sub-term is split the
    /// same way. A sub-term's name is its entry's with letters: `d13_13a`, then `d13_13ab` (in
    /// LaTeX `d_{13,13}^{[a]}`, `d_{13,13}^{[ab]}`), an identifier no entry has.
    fn split_poly(&self, p: &Poly, lhs: (&str, &str), path: &str, subs: &mut Vec<(String, String)>) -> String {
        if p.terms.len() <= SUB_TERM_TERMS {
            return self.poly(p);
        }
        let mut rest = p.clone();
        let mut parts: Vec<(bool, String)> = Vec::new();
        let mut k = 0;
        while rest.terms.len() > SUB_TERM_TERMS {
            let mut counts: std::collections::BTreeMap<Atom, usize> = std::collections::BTreeMap::new();
            for m in rest.terms.keys() {
                for (a, _) in m {
                    *counts.entry(*a).or_default() += 1;
                }
            }
            // The most frequent atom, the first in atom order among equals.
            let Some((atom, count)) = counts.into_iter().fold(None, |best: Option<(Atom, usize)>, (a, c)| match best {
                Some((_, b)) if b >= c => best,
                _ => Some((a, c)),
            }) else {
                break;
            };
            if count < 2 {
                break;
            }
            let mut factored = Poly::default();
            rest.terms.retain(|m, c| {
                let Some(at) = m.iter().position(|(a, _)| *a == atom) else { return true };
                let mut m = m.clone();
                if m[at].1 == 1 {
                    m.remove(at);
                } else {
                    m[at].1 -= 1;
                }
                factored.terms.insert(m, *c);
                false
            });
            let path = format!("{path}{}", letters(k));
            k += 1;
            let body = self.split_poly(&factored, lhs, &path, subs);
            let name = match self.format {
                Format::Text => format!("{}{path}", lhs.0),
                Format::Latex => format!("{}^{{[{path}]}}", lhs.1),
            };
            subs.push((name.clone(), body));
            parts.push((false, self.product(1.0, vec![self.atom(atom), name])));
        }
        let mut terms = if rest.terms.is_empty() { Vec::new() } else { vec![(false, self.poly(&rest))] };
        terms.extend(parts);
        self.sum(terms)
    }

    fn entry_ref(&self, entries: &[Entry], name: &str) -> String {
        match self.format {
            Format::Text => name.to_string(),
            Format::Latex => entries.iter().find(|e| e.name == name).map_or(name.to_string(), |e| e.latex.clone()),
        }
    }
}

/// A term as the user names it: `d12` or `d21`, `c112`, `c_121` or `c_1_2_1`, `C12`, `G3`, `b3`,
/// `tau3`, indices from 1. With ten joints or more the indices need `_` between them.
fn parse_term(term: &str, n: usize) -> Option<(&'static str, Vec<usize>)> {
    match term {
        "K" => return Some(("K", Vec::new())),
        "P" => return Some(("P", Vec::new())),
        _ => {}
    }
    let prefixes = [
        ("tau", "tau"),
        ("c_", "c"),
        ("d", "d"),
        ("c", "c"),
        ("C", "C"),
        ("h", "h"),
        ("G", "G"),
        ("b", "b"),
        ("V", "V"),
    ];
    let (kind, rest) = prefixes.iter().find_map(|(prefix, kind)| term.strip_prefix(prefix).map(|r| (*kind, r)))?;
    let arity = match kind {
        "c" => 3,
        "d" | "C" => 2,
        _ => 1,
    };
    let parts: Vec<&str> = if rest.contains('_') {
        rest.split('_').collect()
    } else if arity == 1 || n < 10 {
        if arity == 1 { vec![rest] } else { rest.char_indices().map(|(i, c)| &rest[i..i + c.len_utf8()]).collect() }
    } else {
        return None;
    };
    let idx: Vec<usize> =
        parts.iter().map(|p| p.parse::<usize>().ok().filter(|&i| (1..=n).contains(&i))).collect::<Option<_>>()?;
    (idx.len() == arity).then(|| (kind, idx.iter().map(|i| i - 1).collect()))
}

/// Renders the selected entries (all when `terms` is empty). Symmetric entries can be named in
/// either order (`d21` is d12, `c121` is c112); a Christoffel symbol that is exactly zero prints
/// as `c_kij = 0`. Unknown names are an error that says how terms are named.
pub fn render(model: &mut Model, terms: &[String], format: Format, precision: usize) -> Result<String, String> {
    render_listing(model, terms, format, precision, Listing::Dynamics)
}

/// What a listing without `--term` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Listing {
    /// The equations of motion: d, c, C, h, G, b, tau, K, P (and V).
    Dynamics,
    /// The pseudo-inertia J_i of each link (`--pseudo-inertia`).
    PseudoInertia,
}

/// Whether an entry is a pseudo-inertia entry (`J2_14`).
fn is_pseudo(name: &str) -> bool {
    name.starts_with('J')
}

/// [`render`], with the listing printed when `terms` is empty. `--term J2` selects link 2's
/// pseudo-inertia (its ten entries), `J2_14` one entry (either order).
pub fn render_listing(
    model: &mut Model,
    terms: &[String],
    format: Format,
    precision: usize,
    listing: Listing,
) -> Result<String, String> {
    let all = entries(model);
    let n = model.dof;
    let bodies = model.pseudo_inertias().len();
    let selected: Vec<Entry> = if terms.is_empty() {
        all.iter().filter(|e| is_pseudo(&e.name) == (listing == Listing::PseudoInertia)).cloned().collect()
    } else {
        let mut v = Vec::new();
        for t in terms {
            if let Some(rest) = t.strip_prefix('J') {
                let (link, entry) = rest.split_once('_').map_or((rest, None), |(l, e)| (l, Some(e)));
                let link = link.parse::<usize>().ok().filter(|l| (1..=bodies).contains(l));
                let entry = match entry.map(|e| e.as_bytes()) {
                    None => Some(None),
                    Some(&[r, c]) if (b'1'..=b'4').contains(&r) && (b'1'..=b'4').contains(&c) => {
                        Some(Some((r.min(c) - b'0', r.max(c) - b'0')))
                    }
                    Some(_) => None,
                };
                let (Some(link), Some(entry)) = (link, entry) else {
                    return Err(format!(
                        "unknown term `{t}`: a link's pseudo-inertia is J<i> (links 1 to {bodies}), one entry J<i>_<rc> with r, c from 1 to 4"
                    ));
                };
                let prefix = format!("J{link}_");
                v.extend(
                    all.iter()
                        .filter(|e| match entry {
                            None => e.name.starts_with(&prefix),
                            Some((r, c)) => e.name == format!("{prefix}{r}{c}"),
                        })
                        .cloned(),
                );
                continue;
            }
            let Some((kind, ix)) = parse_term(t, n) else {
                let sep = if n >= 10 { "_" } else { "" };
                return Err(format!(
                    "unknown term `{t}`: terms are d<i>{sep}<j>, c<k>{sep}<i>{sep}<j> (or c_<k>{sep}<i>{sep}<j>), C<k>{sep}<j>, h<i>, G<i>, b<i>, tau<i>, K, P and (with motors) V<i>, with indices from 1 to {n}, and a link's pseudo-inertia J<i>"
                ));
            };
            // The entry under its canonical name: symmetric indices sorted.
            let canonical = match kind {
                "d" => format!("d{}", idx(n, &[ix[0].min(ix[1]), ix[0].max(ix[1])])),
                "c" => format!("c_{}", idx(n, &[ix[0], ix[1].min(ix[2]), ix[1].max(ix[2])])),
                _ => format!("{kind}{}", idx(n, &ix)),
            };
            let (name, latex) = match kind {
                "d" => (format!("d{}", idx(n, &ix)), format!("d_{{{}}}", latex_idx(n, &ix))),
                "c" => (format!("c_{}", idx(n, &ix)), format!("c_{{{},{},{}}}", ix[0] + 1, ix[1] + 1, ix[2] + 1)),
                _ => (canonical.clone(), String::new()),
            };
            match all.iter().find(|e| e.name == canonical) {
                Some(e) if kind == "d" || kind == "c" => v.push(Entry { name, latex, body: e.body.clone() }),
                Some(e) => v.push(e.clone()),
                // Only Christoffel symbols are left out of the list, and only when exactly zero.
                None if kind == "c" => v.push(Entry { name, latex, body: Body::Expr(model.graph.zero()) }),
                None => {
                    return Err(format!(
                        "`{t}`: this robot has no such entry (V<i> needs every joint's motor constants)"
                    ));
                }
            }
        }
        v
    };
    let style = Style {
        format,
        precision,
        dof: model.dof,
        params: model.description.parameters.iter().map(|(n, _)| n.clone()).collect(),
        param_latex: Vec::new(),
        fractions: model.description.symbolic,
    };
    Ok(write(&model.graph, &selected, &all, &style))
}

/// The recursive Newton-Euler algorithm as the lectures write it (`--newton-euler`; see
/// [`crate::lagrange::recursion`]): the base's acceleration `vd0x..`, then outward for each
/// body k the components of ω (`w1x`), ω̇ (`wd1x`), v̇ (`vd1x`), v̇_c (`vdc1x`), F (`F1x`) and N
/// (`N1x`), inward f (`f1x`) and n (`n1x`), and the torques `tau1 ..`. Each line is in terms of
/// the lines before it; in LaTeX `\omega_{1,x}`, `\dot{\omega}_{1,x}`, `\dot{v}_{1,x}`,
/// `\dot{v}_{c1,x}`, `F_{1,x}`, `N_{1,x}`, `f_{1,x}`, `n_{1,x}`, `\tau_{1}`.
pub fn render_newton_euler(model: &mut Model, format: Format, precision: usize) -> Result<String, String> {
    use crate::lagrange::recursion::Quantity;
    let params: Vec<String> = model.description.parameters.iter().map(|(n, _)| n.clone()).collect();
    let first = u16::try_from(params.len()).map_err(|_| "too many parameters".to_string())?;
    let lines = model.newton_euler_recursion(first)?;
    let names: Vec<(String, String)> = lines
        .iter()
        .map(|l| {
            let (text, latex) = match l.quantity {
                Quantity::AngularVelocity => ("w", "\\omega"),
                Quantity::AngularAcceleration => ("wd", "\\dot{\\omega}"),
                Quantity::Acceleration => ("vd", "\\dot{v}"),
                Quantity::ComAcceleration => ("vdc", "\\dot{v}_{c"),
                Quantity::InertialForce => ("F", "F"),
                Quantity::InertialMoment => ("N", "N"),
                Quantity::Force => ("f", "f"),
                Quantity::Moment => ("n", "n"),
                Quantity::Torque => ("tau", "\\tau"),
            };
            let axis = l.axis.map_or(String::new(), |a| ["x", "y", "z"][a].to_string());
            let text_name = format!("{text}{}{axis}", l.body);
            let sub = match l.axis {
                Some(_) => format!("{},{axis}", l.body),
                None => l.body.to_string(),
            };
            // v̇_c's subscript opens inside its name: \dot{v}_{c1,x}.
            let latex_name = if l.quantity == Quantity::ComAcceleration {
                format!("{latex}{sub}}}")
            } else {
                format!("{latex}_{{{sub}}}")
            };
            (text_name, latex_name)
        })
        .collect();
    let entries: Vec<Entry> = lines
        .iter()
        .zip(&names)
        .map(|(l, (text, latex))| Entry { name: text.clone(), latex: latex.clone(), body: Body::Expr(l.value) })
        .collect();
    let mut all_params = params.clone();
    all_params.extend(names.iter().map(|(t, _)| t.clone()));
    let mut param_latex: Vec<Option<String>> = vec![None; params.len()];
    param_latex.extend(names.iter().map(|(_, l)| Some(l.clone())));
    let style = Style {
        format,
        precision,
        dof: model.dof,
        params: all_params,
        param_latex,
        fractions: model.description.symbolic,
    };
    Ok(write(&model.graph, &entries, &entries, &style))
}

/// The listing of `selected` (abbreviations, temporaries, then one line per entry); `all`
/// holds every entry a reference can name.
fn write(g: &Graph, selected: &[Entry], all: &[Entry], style: &Style) -> String {
    let format = style.format;
    let exprs: Vec<Id> =
        selected.iter().filter_map(|e| if let Body::Expr(id) = e.body { Some(id) } else { None }).collect();
    let selected: Vec<&Entry> = selected.iter().collect();
    let polys = poly::expand(g, &exprs, EXPANSION_CAP);
    let mut bodies: Vec<Option<Poly>> = Vec::new();
    let mut fallback = Vec::new();
    let mut k = 0;
    for e in &selected {
        if let Body::Expr(id) = e.body {
            let mut p = polys[k].clone();
            k += 1;
            if let Some(p) = &mut p {
                p.fold_angle_sums();
            } else {
                fallback.push(id);
            }
            bodies.push(p);
        } else {
            bodies.push(None);
        }
    }
    // Abbreviations used anywhere, then temporaries for entries too large to expand.
    let mut atoms: BTreeSet<Atom> = BTreeSet::new();
    for p in bodies.iter().flatten() {
        for m in p.terms.keys() {
            atoms.extend(m.iter().map(|(a, _)| *a).filter(|a| matches!(a, Atom::Sin(_) | Atom::Cos(_))));
        }
    }
    let plan = schedule(g, &fallback, Roots::Inline);
    for &(j, _, _) in &plan.atoms {
        atoms.insert(Atom::Sin(1 << j));
        atoms.insert(Atom::Cos(1 << j));
    }
    let mut out = String::new();
    for a in
        atoms.iter().filter(|a| matches!(a, Atom::Cos(_))).chain(atoms.iter().filter(|a| matches!(a, Atom::Sin(_))))
    {
        let (Atom::Sin(mask) | Atom::Cos(mask)) = *a else { unreachable!() };
        out += &style.abbreviation(g, *a, mask);
        out.push('\n');
    }
    let mut names: Vec<Option<String>> = vec![None; g.len()];
    for (n, &id) in plan.bound.iter().enumerate() {
        let name = match format {
            Format::Text => format!("t{}", n + 1),
            Format::Latex => format!("t_{{{}}}", n + 1),
        };
        out += &format!("{name} = {}\n", style.node(g, id, &names));
        names[id.index()] = Some(name);
    }
    // In LaTeX, a link's whole pseudo-inertia is one matrix, in the lecture's layout.
    let mut matrices: std::collections::BTreeMap<String, [[String; 4]; 4]> = std::collections::BTreeMap::new();
    for (e, body) in selected.iter().zip(&bodies) {
        let lhs = match format {
            Format::Text => e.name.clone(),
            Format::Latex => e.latex.clone(),
        };
        let pseudo_entry = (format == Format::Latex && is_pseudo(&e.name)).then(|| {
            let (link, rc) = e.name[1..].split_once('_').expect("J<i>_<rc>");
            let rc = rc.as_bytes();
            (link.to_string(), usize::from(rc[0] - b'1'), usize::from(rc[1] - b'1'))
        });
        let mut subs = Vec::new();
        let rhs = match (&e.body, body) {
            (_, Some(p)) if pseudo_entry.is_some() => style.poly(p),
            (_, Some(p)) => style.split_poly(p, (&e.name, &e.latex), "", &mut subs),
            (&Body::Expr(id), None) => style.operand(g, id, &names),
            (Body::Refs(refs), None) => {
                let terms = refs
                    .iter()
                    .map(|(c, name, mono)| {
                        let mut f: Vec<String> = name.iter().map(|n| style.entry_ref(all, n)).collect();
                        f.extend(mono.iter().map(|(a, p)| style.power(style.atom(*a), *p)));
                        (*c < 0.0, style.product(c.abs(), f))
                    })
                    .collect();
                style.sum(terms)
            }
        };
        if let Some((link, r, c)) = pseudo_entry {
            let m = matrices.entry(link.clone()).or_default();
            (m[r][c], m[c][r]) = (rhs.clone(), rhs.clone());
            // The last entry of a whole matrix (4, 4) prints it.
            let whole = selected.iter().filter(|x| x.name.starts_with(&format!("J{link}_"))).count() == 10;
            if whole && (r, c) == (3, 3) {
                let rows: Vec<String> = m.iter().map(|row| row.join(" & ")).collect();
                out += &format!("J_{{{link}}} = \\begin{{bmatrix}} {} \\end{{bmatrix}}\n", rows.join(" \\\\ "));
            } else if !whole {
                out += &format!("{lhs} = {rhs}\n");
            }
            continue;
        }
        // The sub-terms first, each after those it uses, as the temporaries are.
        for (name, body) in subs {
            out += &format!("{name} = {body}\n");
        }
        out += &format!("{lhs} = {rhs}\n");
    }
    out
}

/// The k-th sub-term's letters (from 0): `a` .. `z`, then `ba`, `bb` ..
fn letters(k: usize) -> String {
    let letter = |i: usize| char::from(b'a' + (i % 26) as u8);
    if k < 26 { letter(k).to_string() } else { format!("{}{}", letters(k / 26), letter(k)) }
}

impl Style {
    fn abbreviation(&self, g: &Graph, atom: Atom, mask: Mask) -> String {
        let args: Vec<String> = self
            .joints(mask)
            .into_iter()
            .map(|j| {
                let q = match self.format {
                    Format::Text => format!("q{}", j + 1),
                    Format::Latex => format!("q_{{{}}}", j + 1),
                };
                let off = g.angle_offset(j as u8);
                if off == 0.0 {
                    q
                } else {
                    format!("{q} {} {}", if off > 0.0 { '+' } else { '-' }, self.angle(off.abs()))
                }
            })
            .collect();
        let single = args.len() == 1 && !args[0].contains(' ');
        let arg = if single { args[0].clone() } else { format!("({})", args.join(" + ")) };
        let f = match (atom, self.format) {
            (Atom::Sin(_), Format::Text) => "sin",
            (Atom::Cos(_), Format::Text) => "cos",
            (Atom::Sin(_), Format::Latex) => "\\sin",
            _ => "\\cos",
        };
        let sp = if single { " " } else { "" };
        format!("{} = {f}{sp}{arg}", self.atom(atom))
    }

    fn operand(&self, g: &Graph, id: Id, names: &[Option<String>]) -> String {
        if let Some(n) = &names[id.index()] {
            return n.clone();
        }
        self.node(g, id, names)
    }

    fn factor(&self, g: &Graph, id: Id, names: &[Option<String>]) -> String {
        let s = self.operand(g, id, names);
        let unnamed = names[id.index()].is_none();
        match g.node(id) {
            Node::Add(..) | Node::Inv(_) | Node::Coulomb(..) if unnamed => format!("({s})"),
            Node::Mul(_, k) if unnamed && k.get() < 0.0 => format!("({s})"),
            Node::Const(c) if c.get() < 0.0 => format!("({s})"),
            _ => s,
        }
    }

    /// A denominator: in parentheses unless it is one name or number.
    fn denominator(&self, g: &Graph, id: Id, names: &[Option<String>]) -> String {
        let s = self.operand(g, id, names);
        let single = names[id.index()].is_some() || matches!(g.node(id), Node::Var(_) | Node::Const(_));
        if single && !s.starts_with('-') { s } else { format!("({s})") }
    }

    fn node(&self, g: &Graph, id: Id, names: &[Option<String>]) -> String {
        match g.node(id) {
            Node::Const(c) => self.num(c.get()),
            Node::Var(v) => self.atom(match *v {
                Var::Q(j) => Atom::Q(j),
                Var::Qd(j) => Atom::Qd(j),
                Var::Qdd(j) => Atom::Qdd(j),
                Var::Tau(j) => Atom::Tau(j),
                Var::Sin(j) => Atom::Sin(1 << j),
                Var::Cos(j) => Atom::Cos(1 << j),
                Var::Param(k) => Atom::Param(k),
                Var::Wrench(f, k) => Atom::Wrench(f, k),
                Var::Gravity(k) => Atom::Gravity(k),
                Var::Rotation(k) => Atom::Rotation(k),
            }),
            Node::Add(terms, k) => {
                let mut parts: Vec<(bool, String)> = terms
                    .iter()
                    .map(|(t, c)| {
                        let c = c.get();
                        // A sum as a term (graphs built without flattening) keeps its parentheses.
                        let body = if c.abs() != 1.0 {
                            self.product(c.abs(), vec![self.factor(g, *t, names)])
                        } else if matches!(g.node(*t), Node::Add(..)) {
                            self.factor(g, *t, names)
                        } else {
                            self.operand(g, *t, names)
                        };
                        (c < 0.0, body)
                    })
                    .collect();
                if k.get() != 0.0 {
                    parts.push((k.get() < 0.0, self.num(k.get().abs())));
                }
                self.sum(parts)
            }
            Node::Mul(factors, k) => {
                // Inverses not bound to a name are divisors: `R*tau1/(N*KT)`.
                let divisor = |f: &Id| match g.node(*f) {
                    Node::Inv(x) if names[f.index()].is_none() => Some(*x),
                    _ => None,
                };
                let over: Vec<(Id, u32)> = factors.iter().filter_map(|(f, p)| divisor(f).map(|x| (x, *p))).collect();
                let f = factors
                    .iter()
                    .filter(|(f, _)| divisor(f).is_none())
                    .map(|(f, p)| self.power(self.factor(g, *f, names), *p))
                    .collect();
                let mut body = self.product(k.get().abs(), f);
                if !over.is_empty() {
                    let den: Vec<String> = over
                        .iter()
                        .map(|&(x, p)| match (p, self.format) {
                            (1, Format::Latex) => self.operand(g, x, names),
                            (1, Format::Text) => self.denominator(g, x, names),
                            _ => self.power(self.denominator(g, x, names), p),
                        })
                        .collect();
                    body = match self.format {
                        Format::Text if den.len() == 1 => format!("{body}/{}", den[0]),
                        Format::Text => format!("{body}/({})", den.join("*")),
                        Format::Latex => format!("\\frac{{{body}}}{{{}}}", den.join(self.times())),
                    };
                }
                if k.get() < 0.0 { format!("-{body}") } else { body }
            }
            Node::Inv(x) => match self.format {
                Format::Text => format!("1/{}", self.denominator(g, *x, names)),
                Format::Latex => format!("\\frac{{1}}{{{}}}", self.operand(g, *x, names)),
            },
            Node::Coulomb(x, plus, minus) => {
                let x = self.operand(g, *x, names);
                let (gt, lt) = (format!("[{x} > 0]"), format!("[{x} < 0]"));
                let parts: Vec<(bool, String)> = [(plus.get(), gt), (minus.get(), lt)]
                    .into_iter()
                    .filter(|(c, _)| *c != 0.0)
                    .map(|(c, bracket)| (c < 0.0, self.product(c.abs(), vec![bracket])))
                    .collect();
                self.sum(parts)
            }
            Node::Abs(x) => match self.format {
                Format::Text => format!("abs({})", self.operand(g, *x, names)),
                Format::Latex => format!("\\left|{}\\right|", self.operand(g, *x, names)),
            },
            Node::Sin(x) => match self.format {
                Format::Text => format!("sin({})", self.operand(g, *x, names)),
                Format::Latex => format!("\\sin\\left({}\\right)", self.operand(g, *x, names)),
            },
            Node::Cos(x) => match self.format {
                Format::Text => format!("cos({})", self.operand(g, *x, names)),
                Format::Latex => format!("\\cos\\left({}\\right)", self.operand(g, *x, names)),
            },
            Node::Tanh(x) => match self.format {
                Format::Text => format!("tanh({})", self.operand(g, *x, names)),
                Format::Latex => format!("\\tanh\\left({}\\right)", self.operand(g, *x, names)),
            },
        }
    }
}

/// A standard parameter's or a length's name in LaTeX: `Izz1` as `I_{zz,1}`, `m2` as `m_{2}`,
/// `mx2` as `\mathrm{mx}_{2}`, `fcp1` as `f_{c+,1}`, `a2` as `a_{2}`.
fn latex_parameter(name: &str) -> String {
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (stem, index) = name.split_at(split);
    match stem {
        "Ixx" | "Ixy" | "Iyy" | "Ixz" | "Iyz" | "Izz" => format!("I_{{{},{index}}}", &stem[1..]),
        "mx" | "my" | "mz" => format!("\\mathrm{{{stem}}}_{{{index}}}"),
        "Ia" => format!("I_{{a,{index}}}"),
        "fv" => format!("f_{{v,{index}}}"),
        "fcp" => format!("f_{{c+,{index}}}"),
        "fcn" => format!("f_{{c-,{index}}}"),
        _ => format!("{stem}_{{{index}}}"),
    }
}

/// A base parameter in LaTeX from its terms, each a coefficient as
/// [`crate::lagrange::base::BaseParameter::coefficients`] writes it and a parameter's name.
pub fn latex_combination(terms: &[(String, String)]) -> String {
    let mut out = String::new();
    for (k, (coefficient, name)) in terms.iter().enumerate() {
        let (negative, rest) = match coefficient.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, coefficient.as_str()),
        };
        out.push_str(match (k, negative) {
            (0, false) => "",
            (0, true) => "-",
            (_, false) => " + ",
            (_, true) => " - ",
        });
        for factor in rest.trim_end_matches('*').split('*').filter(|f| !f.is_empty()) {
            let latex = match factor.split_once('^') {
                _ if factor.parse::<f64>().is_ok() => factor.to_string(),
                Some((base, power)) => format!("{}^{{{power}}}", latex_parameter(base)),
                None => latex_parameter(factor),
            };
            out.push_str(&latex);
            out.push_str("\\,");
        }
        out.push_str(&latex_parameter(name));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(number(2.486666666666667, 6), "2.48667");
        assert_eq!(number(0.6000000000000001, 6), "0.6");
        assert_eq!(number(-9.81, 6), "-9.81");
        assert_eq!(number(1.5e-7, 6), "1.5e-7");
        assert_eq!(number(123456789.0, 6), "1.23457e8");
        assert_eq!(number(100.0, 6), "100");
    }
}
