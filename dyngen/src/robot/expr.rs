//! Values written over named parameters: `"l1"`, `"-l1/2"`, `"m2*l2^2/12"`, `"0.1 + l3"`.
//!
//! The language is numbers, parameter names, `+ - * /`, `^` with an integer power, and
//! parentheses, with the usual precedence (`^` binds tightest and to the right, a leading minus
//! applies to what follows it: `-l^2` is `-(l^2)`). A small precedence-climbing parser keeps
//! the byte offset of every name and fault, so that errors point inside the string.

/// A parsed expression. Parameters are indices into the file's `[parameters]` table.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number.
    Num(f64),
    /// A parameter.
    Param(usize),
    /// `-e`.
    Neg(Box<Expr>),
    /// `a + b`.
    Add(Box<Expr>, Box<Expr>),
    /// `a - b`.
    Sub(Box<Expr>, Box<Expr>),
    /// `a * b`.
    Mul(Box<Expr>, Box<Expr>),
    /// `a / b`.
    Div(Box<Expr>, Box<Expr>),
    /// `a ^ k` for an integer k.
    Pow(Box<Expr>, i32),
}

impl Expr {
    /// The value, with `params` the parameters' values.
    pub fn eval(&self, params: &[f64]) -> f64 {
        match self {
            Expr::Num(v) => *v,
            Expr::Param(k) => params[*k],
            Expr::Neg(a) => -a.eval(params),
            Expr::Add(a, b) => a.eval(params) + b.eval(params),
            Expr::Sub(a, b) => a.eval(params) - b.eval(params),
            Expr::Mul(a, b) => a.eval(params) * b.eval(params),
            Expr::Div(a, b) => a.eval(params) / b.eval(params),
            Expr::Pow(a, k) => a.eval(params).powi(*k),
        }
    }

    /// The parameters it names, each once.
    pub fn params(&self, out: &mut Vec<usize>) {
        match self {
            Expr::Num(_) => {}
            Expr::Param(k) => {
                if !out.contains(k) {
                    out.push(*k);
                }
            }
            Expr::Neg(a) | Expr::Pow(a, _) => a.params(out),
            Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
                a.params(out);
                b.params(out);
            }
        }
    }
}

/// A fault in an expression: its byte offset in the expression's text, and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    /// Byte offset in the text.
    pub at: usize,
    /// What is wrong.
    pub message: String,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Token<'a> {
    Num(f64),
    Name(&'a str),
    Op(char),
    End,
}

struct Parser<'a, 'n> {
    text: &'a str,
    pos: usize,
    names: &'n dyn Fn(&str) -> Result<usize, String>,
}

impl<'a> Parser<'a, '_> {
    fn skip_space(&mut self) {
        while self.text[self.pos..].starts_with(char::is_whitespace) {
            self.pos += self.text[self.pos..].chars().next().map_or(1, char::len_utf8);
        }
    }

    /// The next token and where it starts, without consuming it.
    fn peek(&mut self) -> Result<(Token<'a>, usize, usize), Fault> {
        self.skip_space();
        let start = self.pos;
        let rest = &self.text[start..];
        let Some(c) = rest.chars().next() else {
            return Ok((Token::End, start, start));
        };
        if c.is_ascii_digit() || c == '.' {
            // A decimal number, with an optional exponent: 1, 0.5, .5, 2e-3.
            let mut end = 0;
            let bytes = rest.as_bytes();
            while end < bytes.len() && (bytes[end].is_ascii_digit() || bytes[end] == b'.') {
                end += 1;
            }
            if end < bytes.len() && (bytes[end] == b'e' || bytes[end] == b'E') {
                let mut e = end + 1;
                if e < bytes.len() && (bytes[e] == b'+' || bytes[e] == b'-') {
                    e += 1;
                }
                if e < bytes.len() && bytes[e].is_ascii_digit() {
                    while e < bytes.len() && bytes[e].is_ascii_digit() {
                        e += 1;
                    }
                    end = e;
                }
            }
            let word = &rest[..end];
            return match word.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok((Token::Num(v), start, start + end)),
                _ => Err(Fault { at: start, message: format!("`{word}` is not a number") }),
            };
        }
        if c.is_alphabetic() || c == '_' {
            let end = rest.find(|ch: char| !(ch.is_alphanumeric() || ch == '_')).unwrap_or(rest.len());
            return Ok((Token::Name(&rest[..end]), start, start + end));
        }
        if "+-*/^()".contains(c) {
            return Ok((Token::Op(c), start, start + 1));
        }
        Err(Fault {
            at: start,
            message: format!("unexpected `{c}`: write numbers, parameter names, + - * / ^ and parentheses"),
        })
    }

    fn next(&mut self) -> Result<(Token<'a>, usize), Fault> {
        let (t, start, end) = self.peek()?;
        self.pos = end;
        Ok((t, start))
    }

    /// sum := product (('+' | '-') product)*
    fn sum(&mut self) -> Result<Expr, Fault> {
        let mut e = self.product()?;
        loop {
            match self.peek()?.0 {
                Token::Op('+') => {
                    self.next()?;
                    e = Expr::Add(Box::new(e), Box::new(self.product()?));
                }
                Token::Op('-') => {
                    self.next()?;
                    e = Expr::Sub(Box::new(e), Box::new(self.product()?));
                }
                _ => return Ok(e),
            }
        }
    }

    /// product := unary (('*' | '/') unary)*
    fn product(&mut self) -> Result<Expr, Fault> {
        let mut e = self.unary()?;
        loop {
            match self.peek()?.0 {
                Token::Op('*') => {
                    self.next()?;
                    e = Expr::Mul(Box::new(e), Box::new(self.unary()?));
                }
                Token::Op('/') => {
                    self.next()?;
                    e = Expr::Div(Box::new(e), Box::new(self.unary()?));
                }
                _ => return Ok(e),
            }
        }
    }

    /// unary := ('-' | '+') unary | power
    fn unary(&mut self) -> Result<Expr, Fault> {
        match self.peek()?.0 {
            Token::Op('-') => {
                self.next()?;
                Ok(Expr::Neg(Box::new(self.unary()?)))
            }
            Token::Op('+') => {
                self.next()?;
                self.unary()
            }
            _ => self.power(),
        }
    }

    /// power := atom ('^' integer)?, the integer signed; `a^b^c` is not allowed.
    fn power(&mut self) -> Result<Expr, Fault> {
        let base = self.atom()?;
        if self.peek()?.0 != Token::Op('^') {
            return Ok(base);
        }
        self.next()?;
        let (mut t, mut at) = self.next()?;
        let negative = t == Token::Op('-');
        if negative {
            (t, at) = self.next()?;
        }
        match t {
            Token::Num(v) if v.fract() == 0.0 && v.abs() <= 64.0 => {
                let k = if negative { -(v as i32) } else { v as i32 };
                if self.peek()?.0 == Token::Op('^') {
                    let (_, at) = self.next()?;
                    return Err(Fault { at, message: "write powers of powers with parentheses: (a^2)^3".into() });
                }
                Ok(Expr::Pow(Box::new(base), k))
            }
            _ => Err(Fault { at, message: "`^` takes an integer power from -64 to 64".into() }),
        }
    }

    /// atom := number | name | '(' sum ')'
    fn atom(&mut self) -> Result<Expr, Fault> {
        let (t, at) = self.next()?;
        match t {
            Token::Num(v) => Ok(Expr::Num(v)),
            Token::Name(name) => (self.names)(name).map(Expr::Param).map_err(|message| Fault { at, message }),
            Token::Op('(') => {
                let e = self.sum()?;
                match self.next()? {
                    (Token::Op(')'), _) => Ok(e),
                    (_, at) => Err(Fault { at, message: "expected `)`".into() }),
                }
            }
            Token::End => Err(Fault { at, message: "the expression ends where a value is expected".into() }),
            Token::Op(c) => Err(Fault { at, message: format!("expected a number, a parameter or `(`, found `{c}`") }),
        }
    }
}

/// Parses an expression. `names` resolves a parameter name to its index, or says why it can't
/// (an unknown name, with a hint).
pub fn parse(text: &str, names: &dyn Fn(&str) -> Result<usize, String>) -> Result<Expr, Fault> {
    let mut p = Parser { text, pos: 0, names };
    let e = p.sum()?;
    match p.next()? {
        (Token::End, _) => Ok(e),
        (_, at) => Err(Fault { at, message: "expected an operator or the end of the expression".into() }),
    }
}

/// Whether a parameter name would read as one of the equations' own names: an angle's sine or
/// cosine (`c2`, `s23`), a joint variable (`q1`, `qd1`, `qdd1`, `tau1`), an entry (`d12`,
/// `c_112`, `C12`, `G1`, `b1`, `h1`, `V1`), a temporary (`t1`), or the energies `K` and `P`.
pub fn clashes(name: &str) -> bool {
    if name == "K" || name == "P" {
        return true;
    }
    let digits = |rest: &str| !rest.is_empty() && rest.chars().all(|c| c.is_ascii_digit() || c == '_');
    ["c_", "qdd", "qd", "tau", "q", "c", "s", "d", "C", "G", "b", "h", "V", "t"]
        .iter()
        .any(|prefix| name.strip_prefix(prefix).is_some_and(digits))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(name: &str) -> Result<usize, String> {
        ["m1", "l1", "l2", "g"].iter().position(|n| *n == name).ok_or_else(|| format!("unknown parameter `{name}`"))
    }

    fn value(text: &str) -> f64 {
        parse(text, &names).unwrap().eval(&[2.0, 1.0, 0.8, 9.81])
    }

    #[test]
    fn precedence_and_values() {
        assert_eq!(value("l1"), 1.0);
        assert_eq!(value("-l1/2"), -0.5);
        assert!((value("m1*l2^2/12") - 2.0 * 0.64 / 12.0).abs() < 1e-15);
        assert!((value("0.1 + l2") - 0.9).abs() < 1e-15);
        assert_eq!(value("-l2^2"), -(0.8f64 * 0.8), "the minus applies to the power");
        assert_eq!(value("(1 + l1) * 3"), 6.0);
        assert_eq!(value("2 - 3 - 4"), -5.0, "left to right");
        assert_eq!(value("12 / 2 / 3"), 2.0);
        assert_eq!(value("l2^-1"), 1.25);
        assert_eq!(value("1.5e-3 * 2"), 3e-3);
        let mut used = Vec::new();
        parse("m1*l2 + g - l2", &names).unwrap().params(&mut used);
        assert_eq!(used, [0, 2, 3]);
    }

    #[test]
    fn faults_point_inside_the_text() {
        let f = parse("m1 * l3", &names).unwrap_err();
        assert_eq!((f.at, f.message.as_str()), (5, "unknown parameter `l3`"));
        assert_eq!(parse("m1 *", &names).unwrap_err().at, 4);
        assert_eq!(parse("(m1 + l1", &names).unwrap_err().message, "expected `)`");
        assert_eq!(parse("l1^0.5", &names).unwrap_err().at, 3);
        assert!(parse("l1^2^2", &names).unwrap_err().message.contains("parentheses"));
        assert_eq!(parse("m1 l1", &names).unwrap_err().at, 3);
        assert_eq!(parse("2 % l1", &names).unwrap_err().at, 2);
        assert_eq!(parse("", &names).unwrap_err().at, 0);
    }

    #[test]
    fn abbreviations_are_taken() {
        for taken in [
            "c2", "s23", "q1", "qd1", "qdd3", "tau1", "d12", "c_112", "C12", "G1", "b1", "t7", "K", "P", "h2", "V1",
            "d1_12",
        ] {
            assert!(clashes(taken), "{taken}");
        }
        for free in ["m1", "l1", "g", "L", "m", "lc2", "d", "c", "Izz1", "mass2"] {
            assert!(!clashes(free), "{free}");
        }
    }
}
