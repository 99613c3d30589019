//! Plain-text equations: shared subexpressions as numbered abbreviations, then each entry as
//! a sum of products of c_j = cos q_j, s_j = sin q_j and the joint variables.

use super::program::schedule;
use crate::sym::{Graph, Id, Node, Var};

/// Renders named entries (`("d11", id)`, ...) as text lines: abbreviations first.
pub fn equations(g: &Graph, entries: &[(String, Id)], precision: usize) -> String {
    let roots: Vec<Id> = entries.iter().map(|(_, id)| *id).collect();
    let plan = schedule(g, &roots);
    let mut names: Vec<Option<String>> = vec![None; g.len()];
    let mut out = String::new();
    for &(j, _, _) in &plan.atoms {
        let off = g.angle_offset(j);
        let arg = if off == 0.0 { format!("q{}", j + 1) } else { format!("(q{} {:+})", j + 1, number(off, precision)) };
        out += &format!("c{0} = cos {arg}, s{0} = sin {arg}\n", j + 1);
    }
    for (n, &id) in plan.bound.iter().enumerate() {
        let name = format!("t{}", n + 1);
        out += &format!("{name} = {}\n", render(g, id, &names, precision));
        names[id.index()] = Some(name);
    }
    for (label, id) in entries {
        out += &format!("{label} = {}\n", operand(g, *id, &names, precision));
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

fn operand(g: &Graph, id: Id, names: &[Option<String>], p: usize) -> String {
    if let Some(n) = &names[id.index()] {
        return n.clone();
    }
    render(g, id, names, p)
}

fn factor(g: &Graph, id: Id, names: &[Option<String>], p: usize) -> String {
    let s = operand(g, id, names, p);
    match g.node(id) {
        Node::Add(..) | Node::Inv(_) if names[id.index()].is_none() => format!("({s})"),
        Node::Const(c) if c.get() < 0.0 => format!("({s})"),
        _ => s,
    }
}

fn render(g: &Graph, id: Id, names: &[Option<String>], p: usize) -> String {
    match g.node(id) {
        Node::Const(c) => number(c.get(), p),
        Node::Var(v) => match *v {
            Var::Q(j) => format!("q{}", j + 1),
            Var::Qd(j) => format!("qd{}", j + 1),
            Var::Qdd(j) => format!("qdd{}", j + 1),
            Var::Tau(j) => format!("tau{}", j + 1),
            Var::Sin(j) => format!("s{}", j + 1),
            Var::Cos(j) => format!("c{}", j + 1),
        },
        Node::Add(terms, k) => {
            let mut ordered: Vec<(Id, f64)> = terms.iter().map(|(t, c)| (*t, c.get())).collect();
            ordered.sort_by_key(|(_, c)| *c < 0.0);
            let mut s = String::new();
            for (n, (t, c)) in ordered.into_iter().enumerate() {
                let body = if c.abs() == 1.0 {
                    operand(g, t, names, p)
                } else {
                    format!("{}*{}", number(c.abs(), p), factor(g, t, names, p))
                };
                s += &match (n, c < 0.0) {
                    (0, false) => body,
                    (0, true) => format!("-{body}"),
                    (_, false) => format!(" + {body}"),
                    (_, true) => format!(" - {body}"),
                };
            }
            let k = k.get();
            if k != 0.0 {
                s += &format!(" {} {}", if k > 0.0 { '+' } else { '-' }, number(k.abs(), p));
            }
            s
        }
        Node::Mul(factors, k) => {
            let k = k.get();
            let mut parts: Vec<String> = Vec::new();
            if k.abs() != 1.0 {
                parts.push(number(k.abs(), p));
            }
            for (f, pow) in factors.iter() {
                let t = factor(g, *f, names, p);
                parts.push(if *pow == 1 { t } else { format!("{t}^{pow}") });
            }
            let body = parts.join("*");
            if k < 0.0 { format!("-{body}") } else { body }
        }
        Node::Inv(x) => format!("1/{}", factor(g, *x, names, p)),
        Node::Coulomb(x, plus, minus) => {
            format!("coulomb({}; {}, {})", operand(g, *x, names, p), number(plus.get(), p), number(minus.get(), p))
        }
    }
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
