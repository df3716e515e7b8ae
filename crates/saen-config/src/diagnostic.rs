//! Diagnostics: problems found in a configuration file, with positions.

use std::cell::RefCell;
use std::fmt;
use std::ops::Range;

use super::Source;

/// How serious a problem is: errors refuse the file, warnings do not.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// The file cannot be used.
    Error,
    /// The file can be used but probably does not do what was meant.
    Warning,
}

/// One problem found in a file.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong, one sentence.
    pub message: String,
    /// Byte range in the file that the problem is about, if there is one.
    pub span: Option<Range<usize>>,
    /// A hint, such as "did you mean `index.tip`?".
    pub help: Option<String>,
}

impl Diagnostic {
    /// An error at a span.
    pub fn error(message: impl Into<String>, span: Option<Range<usize>>) -> Self {
        Self {
            severity: Severity::Error,
            message: message.into(),
            span,
            help: None,
        }
    }

    /// A warning at a span.
    pub fn warning(message: impl Into<String>, span: Option<Range<usize>>) -> Self {
        Self {
            severity: Severity::Warning,
            ..Self::error(message, span)
        }
    }

    /// Adds a hint.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

/// Collects diagnostics while a file is read (interior mutability so that
/// many readers can share one).
#[derive(Debug, Default)]
pub struct Collector {
    items: RefCell<Vec<Diagnostic>>,
}

impl Collector {
    /// An empty collector.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records a diagnostic.
    pub fn push(&self, d: Diagnostic) {
        self.items.borrow_mut().push(d);
    }

    /// Records an error.
    pub fn error(&self, message: impl Into<String>, span: Option<Range<usize>>) {
        self.push(Diagnostic::error(message, span));
    }

    /// Whether any error (not warning) was recorded.
    pub fn has_errors(&self) -> bool {
        self.items
            .borrow()
            .iter()
            .any(|d| d.severity == Severity::Error)
    }

    /// Ends collection, attaching the file the spans refer to. Diagnostics are
    /// sorted by position (unpositioned ones last), keeping insertion order
    /// among equals.
    pub fn finish(self, source: &Source) -> Diagnostics {
        let mut items = self.items.into_inner();
        items.sort_by_key(|d| d.span.as_ref().map_or(usize::MAX, |s| s.start));
        Diagnostics {
            source: source.clone(),
            items,
        }
    }
}

/// All problems found in one file.
#[derive(Debug, Clone)]
pub struct Diagnostics {
    /// The file the spans point into.
    pub source: Source,
    /// The problems, in file order.
    pub items: Vec<Diagnostic>,
}

impl Diagnostics {
    /// Whether any of the problems is an error.
    pub fn has_errors(&self) -> bool {
        self.items.iter().any(|d| d.severity == Severity::Error)
    }

    /// Number of errors.
    pub fn error_count(&self) -> usize {
        self.items
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .count()
    }

    /// `file:line:col` of a diagnostic (just `file` when it has no span).
    pub fn position(&self, d: &Diagnostic) -> String {
        match &d.span {
            Some(span) => {
                let (line, col) = self.source.line_col(span.start);
                format!("{}:{line}:{col}", self.source.name())
            }
            None => self.source.name().to_string(),
        }
    }
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.items.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            let sev = match d.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
            };
            write!(f, "{}: {sev}: {}", self.position(d), d.message)?;
            if let Some(help) = &d.help {
                write!(f, "\n  help: {help}")?;
            }
        }
        Ok(())
    }
}
