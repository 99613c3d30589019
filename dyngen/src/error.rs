//! Diagnostics: every problem names FILE:LINE:COL and says what is wrong.

use std::fmt;

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// The model is still generated; the user should look.
    Warning,
    /// No model is generated.
    Error,
}

/// One message about a robot file, located in it where possible.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// The file as the user named it.
    pub file: String,
    /// 1-based line and column of the fault, when it is known.
    pub location: Option<(usize, usize)>,
    /// What is wrong, in words.
    pub message: String,
    /// The option (of the macro, the Builder or the CLI) the fault is in, such as `tip`, when it
    /// is in one rather than in the file: the macro places the error there.
    pub option: Option<&'static str>,
    /// Which entry of the option's list the fault is in (`frames[k]`), for the macro to place
    /// the error at that entry.
    pub item: Option<usize>,
}

impl Diagnostic {
    /// An error at a byte span of `src`.
    pub fn at(file: &str, src: &str, offset: usize, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            file: file.to_string(),
            location: Some(line_col(src, offset)),
            message: message.into(),
            option: None,
            item: None,
        }
    }

    /// An error about the whole file (for example, it cannot be read).
    pub fn file(file: &str, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            file: file.to_string(),
            location: None,
            message: message.into(),
            option: None,
            item: None,
        }
    }

    /// The same diagnostic, about the value of the option `name`.
    pub fn in_option(mut self, name: &'static str) -> Self {
        self.option = Some(name);
        self
    }

    /// The same diagnostic, about entry `k` of the list the option `name` gives.
    pub fn in_option_item(mut self, name: &'static str, k: usize) -> Self {
        self.option = Some(name);
        self.item = Some(k);
        self
    }

    /// The same diagnostic as a warning.
    pub fn warning(mut self) -> Self {
        self.severity = Severity::Warning;
        self
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        match self.location {
            Some((line, col)) => write!(f, "{}:{}:{}: {}: {}", self.file, line, col, kind, self.message),
            None => write!(f, "{}: {}: {}", self.file, kind, self.message),
        }
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(src.len());
    while !src.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

/// A failed load or generation: one or more errors, collected rather than stopping at the first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// All diagnostics, each file's in file order; never empty once returned.
    pub diagnostics: Vec<Diagnostic>,
    /// The number of joints, when the chain could be read before the fault was found: the
    /// macro's error stub then has the right `DOF`, so that no follow-on errors appear.
    pub dof: Option<usize>,
}

impl Error {
    /// Wraps collected diagnostics.
    pub fn new(diagnostics: Vec<Diagnostic>) -> Self {
        Error { diagnostics, dof: None }
    }

    /// The same error, knowing that the chain has `dof` joints.
    pub fn with_dof(mut self, dof: usize) -> Self {
        self.dof = Some(dof);
        self
    }
}

impl From<Diagnostic> for Error {
    fn from(d: Diagnostic) -> Self {
        Error::new(vec![d])
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}

/// Collects the diagnostics about one source text, so that a reader reports every fault it
/// finds rather than stopping at the first (serde_derive's `Ctxt`). Every format's reader and
/// the shared checks of [`crate::robot`] write into one of these.
pub(crate) struct Collector<'a> {
    /// The file as the user named it.
    pub file: &'a str,
    /// Its text, for turning byte offsets into lines and columns.
    pub src: &'a str,
    /// Errors so far, in the order found.
    pub errors: Vec<Diagnostic>,
    /// Warnings so far.
    pub warnings: Vec<Diagnostic>,
}

impl<'a> Collector<'a> {
    /// An empty collector for `src`, named `file` in messages.
    pub fn new(file: &'a str, src: &'a str) -> Self {
        Collector { file, src, errors: Vec::new(), warnings: Vec::new() }
    }

    /// An error at a byte offset of the source.
    pub fn error(&mut self, offset: usize, message: impl Into<String>) {
        self.errors.push(Diagnostic::at(self.file, self.src, offset, message));
    }

    /// A warning at a byte offset of the source.
    pub fn warn(&mut self, offset: usize, message: impl Into<String>) {
        self.warnings.push(Diagnostic::at(self.file, self.src, offset, message).warning());
    }

    /// An error about the whole file.
    pub fn file_error(&mut self, message: impl Into<String>) {
        self.errors.push(Diagnostic::file(self.file, message));
    }

    /// An error about the value of an option (`tip`, `base`, `frames`) given with the file.
    #[cfg_attr(not(feature = "urdf"), allow(dead_code))]
    pub fn option_error(&mut self, option: &'static str, message: impl Into<String>) {
        self.errors.push(Diagnostic::file(self.file, message).in_option(option));
    }

    /// An error about entry `k` of an option's list (`frames`).
    #[cfg_attr(not(feature = "urdf"), allow(dead_code))]
    pub fn option_item_error(&mut self, option: &'static str, k: usize, message: impl Into<String>) {
        self.errors.push(Diagnostic::file(self.file, message).in_option_item(option, k));
    }

    /// A finding that is an error unless the user relaxed physical consistency, and a warning
    /// then. One wording for every format; the hint says how to relax it.
    pub fn implausible(&mut self, strict: bool, offset: usize, message: impl Into<String>) {
        let message = message.into();
        if strict {
            self.error(offset, format!("{message} (set physical_consistency = \"warn\" to accept it)"));
        } else {
            self.warnings.push(Diagnostic::at(self.file, self.src, offset, message).warning());
        }
    }

    /// Whether any error was found.
    pub fn failed(&self) -> bool {
        !self.errors.is_empty()
    }

    /// The errors found so far, in file order, as a failed result (call when
    /// [`Collector::failed`]).
    pub fn into_error(mut self) -> Error {
        self.errors.sort_by_key(|d| d.location);
        Error::new(self.errors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one() {
        let src = "a = 1\nbé = 2\n";
        assert_eq!(line_col(src, 0), (1, 1));
        assert_eq!(line_col(src, 6), (2, 1));
        // 'é' is two bytes but one column.
        assert_eq!(line_col(src, 9), (2, 3));
    }
}
