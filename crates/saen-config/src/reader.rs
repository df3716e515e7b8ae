//! [`TableReader`] and [`Value`]: typed access to a parsed TOML document that
//! records problems instead of returning at the first one.

use std::cell::{Cell, RefCell};
use std::ops::Range;

use nalgebra::Vector3;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::{Collector, Diagnostic, Source, did_you_mean};

/// Parses a TOML document, recording syntax errors in `diags`. Returns the
/// (possibly partial) root table; callers read it even when syntax errors
/// were found, so that later problems are reported too.
pub fn parse_document<'i>(source: &'i Source, diags: &Collector) -> Spanned<DeTable<'i>> {
    // The TOML parser recurses per nesting level: a file nested 20,000
    // levels deep would overflow the stack, so it is refused unread.
    if let Some(at) = super::toml_depth(source.text(), super::MAX_TOML_DEPTH) {
        diags.error(
            format!(
                "nested deeper than {} arrays and tables (docs/limits.md); the file was not read",
                super::MAX_TOML_DEPTH
            ),
            Some(at..at + 1),
        );
        return Spanned::new(0..0, DeTable::new());
    }
    let (table, errors) = DeTable::parse_recoverable(source.text());
    for e in errors {
        diags.error(format!("TOML syntax: {}", e.message()), e.span());
    }
    table
}

/// A TOML value with its position and dotted path (for messages).
#[derive(Clone)]
pub struct Value<'a> {
    value: &'a Spanned<DeValue<'a>>,
    path: String,
    diags: &'a Collector,
}

impl<'a> Value<'a> {
    /// Byte span of the value in the file.
    pub fn span(&self) -> Range<usize> {
        self.value.span()
    }

    /// Dotted path of the value, e.g. `hands[0].wrist.point`.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The collector problems go to.
    pub fn diags(&self) -> &'a Collector {
        self.diags
    }

    /// The raw value.
    pub fn raw(&self) -> &'a DeValue<'a> {
        self.value.get_ref()
    }

    fn wrong_type(&self, expected: &str) {
        self.diags.error(
            format!(
                "`{}` must be {expected}, found {}",
                self.path,
                self.value.get_ref().type_str()
            ),
            Some(self.span()),
        );
    }

    /// Records an error about this value.
    pub fn error(&self, message: impl Into<String>) {
        self.diags.error(message, Some(self.span()));
    }

    /// Records an error with a hint.
    pub fn error_with_help(&self, message: impl Into<String>, help: impl Into<String>) {
        self.diags
            .push(Diagnostic::error(message, Some(self.span())).with_help(help));
    }

    /// The value as a string.
    pub fn str(&self) -> Option<&'a str> {
        match self.value.get_ref() {
            DeValue::String(s) => Some(s.as_ref()),
            _ => {
                self.wrong_type("a string");
                None
            }
        }
    }

    /// The value as a finite number (integers are accepted).
    pub fn f64(&self) -> Option<f64> {
        let parsed = match self.value.get_ref() {
            DeValue::Float(x) => x.as_str().replace('_', "").parse::<f64>().ok(),
            DeValue::Integer(i) => parse_int(i.as_str(), i.radix()).map(|v| v as f64),
            _ => {
                self.wrong_type("a number");
                return None;
            }
        };
        match parsed {
            Some(v) if v.is_finite() => Some(v),
            _ => {
                self.error(format!("`{}` must be a finite number", self.path));
                None
            }
        }
    }

    /// The value as a number that must be ≥ 0.
    pub fn non_negative(&self) -> Option<f64> {
        let v = self.f64()?;
        if v < 0.0 {
            self.error(format!("`{}` must be ≥ 0, found {v}", self.path));
            return None;
        }
        Some(v)
    }

    /// The value as a number that must be > 0.
    pub fn positive(&self) -> Option<f64> {
        let v = self.f64()?;
        if v <= 0.0 {
            self.error(format!("`{}` must be > 0, found {v}", self.path));
            return None;
        }
        Some(v)
    }

    /// The value as a non-negative integer.
    pub fn usize(&self) -> Option<usize> {
        match self.value.get_ref() {
            DeValue::Integer(i) => {
                match parse_int(i.as_str(), i.radix()).and_then(|v| usize::try_from(v).ok()) {
                    Some(v) => Some(v),
                    None => {
                        self.error(format!("`{}` must be a non-negative integer", self.path));
                        None
                    }
                }
            }
            _ => {
                self.wrong_type("an integer");
                None
            }
        }
    }

    /// The value as a boolean.
    pub fn bool(&self) -> Option<bool> {
        match self.value.get_ref() {
            DeValue::Boolean(b) => Some(*b),
            _ => {
                self.wrong_type("a boolean");
                None
            }
        }
    }

    /// The value as an array of values.
    pub fn array(&self) -> Option<Vec<Value<'a>>> {
        match self.value.get_ref() {
            DeValue::Array(items) => Some(
                items
                    .iter()
                    .enumerate()
                    .map(|(i, v)| Value {
                        value: v,
                        path: format!("{}[{i}]", self.path),
                        diags: self.diags,
                    })
                    .collect(),
            ),
            _ => {
                self.wrong_type("an array");
                None
            }
        }
    }

    /// The value as an array of exactly `N` finite numbers.
    pub fn numbers<const N: usize>(&self) -> Option<[f64; N]> {
        let items = self.array()?;
        if items.len() != N {
            self.error(format!(
                "`{}` must have {N} numbers, found {}",
                self.path,
                items.len()
            ));
            return None;
        }
        let mut out = [0.0; N];
        let mut ok = true;
        for (o, item) in out.iter_mut().zip(&items) {
            match item.f64() {
                Some(v) => *o = v,
                None => ok = false,
            }
        }
        ok.then_some(out)
    }

    /// The value as an array of any number of finite numbers.
    pub fn number_list(&self) -> Option<Vec<f64>> {
        let items = self.array()?;
        let values: Vec<Option<f64>> = items.iter().map(Value::f64).collect();
        values.into_iter().collect()
    }

    /// The value as a 3-vector `[x, y, z]`.
    pub fn vec3(&self) -> Option<Vector3<f64>> {
        self.numbers::<3>().map(Vector3::from)
    }

    /// The value as a unit 3-vector; a zero-length vector is an error and
    /// other lengths are normalised.
    pub fn unit_vec3(&self) -> Option<Vector3<f64>> {
        let v = self.vec3()?;
        let n = v.norm();
        if n < 1e-9 {
            self.error(format!("`{}` must not be a zero vector", self.path));
            return None;
        }
        Some(v / n)
    }

    /// The value as a table.
    pub fn table(&self) -> Option<TableReader<'a>> {
        match self.value.get_ref() {
            DeValue::Table(t) => Some(TableReader::new(
                t,
                self.span(),
                self.path.clone(),
                self.diags,
            )),
            _ => {
                self.wrong_type("a table");
                None
            }
        }
    }

    /// The value as an array of tables (`[[x]]` or `x = [{..}, {..}]`).
    pub fn tables(&self) -> Vec<TableReader<'a>> {
        self.array()
            .unwrap_or_default()
            .iter()
            .filter_map(Value::table)
            .collect()
    }
}

fn parse_int(text: &str, radix: u32) -> Option<i64> {
    let clean = text.replace('_', "");
    let digits = clean
        .trim_start_matches("0x")
        .trim_start_matches("0o")
        .trim_start_matches("0b");
    i64::from_str_radix(digits, radix).ok()
}

/// A TOML table being read. Every key the code asks for is remembered; when
/// the reader is dropped, keys that were never asked for are reported as
/// unknown, with the closest asked-for key as a suggestion.
pub struct TableReader<'a> {
    table: &'a DeTable<'a>,
    span: Range<usize>,
    path: String,
    diags: &'a Collector,
    queried: RefCell<Vec<&'static str>>,
    open: Cell<bool>,
}

impl<'a> TableReader<'a> {
    /// Wraps a parsed table; `path` names it in messages (empty for the root).
    pub fn new(
        table: &'a DeTable<'a>,
        span: Range<usize>,
        path: String,
        diags: &'a Collector,
    ) -> Self {
        Self {
            table,
            span,
            path,
            diags,
            queried: RefCell::new(Vec::new()),
            open: Cell::new(false),
        }
    }

    /// A reader over a document's root table.
    pub fn root(doc: &'a Spanned<DeTable<'a>>, diags: &'a Collector) -> Self {
        Self::new(doc.get_ref(), doc.span(), String::new(), diags)
    }

    /// Byte span of the whole table.
    pub fn span(&self) -> Range<usize> {
        self.span.clone()
    }

    /// Dotted path of the table.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The collector problems go to.
    pub fn diags(&self) -> &'a Collector {
        self.diags
    }

    fn child_path(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    /// The value at `key`, if present.
    pub fn get(&self, key: &'static str) -> Option<Value<'a>> {
        self.queried.borrow_mut().push(key);
        self.table
            .iter()
            .find(|(k, _)| k.get_ref().as_ref() == key)
            .map(|(_, v)| Value {
                value: v,
                path: self.child_path(key),
                diags: self.diags,
            })
    }

    /// The value at `key`; records "missing key" when absent.
    pub fn require(&self, key: &'static str) -> Option<Value<'a>> {
        let v = self.get(key);
        if v.is_none() {
            let what = if self.path.is_empty() {
                "the file".to_string()
            } else {
                format!("`{}`", self.path)
            };
            self.diags.error(
                format!("missing key `{key}` in {what}"),
                Some(self.span.start..self.span.start),
            );
        }
        v
    }

    /// Whether `key` is present (counts as asking for it).
    pub fn has(&self, key: &'static str) -> bool {
        self.get(key).is_some()
    }

    /// Shorthand: optional string.
    pub fn str(&self, key: &'static str) -> Option<&'a str> {
        self.get(key).and_then(|v| v.str())
    }

    /// Shorthand: optional finite number.
    pub fn f64(&self, key: &'static str) -> Option<f64> {
        self.get(key).and_then(|v| v.f64())
    }

    /// Shorthand: optional 3-vector.
    pub fn vec3(&self, key: &'static str) -> Option<Vector3<f64>> {
        self.get(key).and_then(|v| v.vec3())
    }

    /// Shorthand: optional array of tables (empty when absent).
    pub fn tables(&self, key: &'static str) -> Vec<TableReader<'a>> {
        self.get(key).map(|v| v.tables()).unwrap_or_default()
    }

    /// All entries as `(key, key span, value)`, in file order. Marks the table
    /// open: no key is reported unknown (the caller judges the keys).
    pub fn entries(&self) -> Vec<(&'a str, Range<usize>, Value<'a>)> {
        self.open.set(true);
        self.table
            .iter()
            .map(|(k, v)| {
                let key: &'a str = k.get_ref().as_ref();
                (
                    key,
                    k.span(),
                    Value {
                        value: v,
                        path: self.child_path(key),
                        diags: self.diags,
                    },
                )
            })
            .collect()
    }
}

impl Drop for TableReader<'_> {
    fn drop(&mut self) {
        if self.open.get() {
            return;
        }
        let queried = self.queried.borrow();
        for (k, _) in self.table.iter() {
            let key: &str = k.get_ref().as_ref();
            if queried.contains(&key) {
                continue;
            }
            let where_ = if self.path.is_empty() {
                String::from("at the top level")
            } else {
                format!("in `{}`", self.path)
            };
            let mut d = Diagnostic::error(format!("unknown key `{key}` {where_}"), Some(k.span()));
            if let Some(s) = did_you_mean(key, queried.iter().copied()) {
                d = d.with_help(format!("did you mean `{s}`?"));
            } else if !queried.is_empty() {
                let mut known: Vec<&str> = queried.clone();
                known.sort_unstable();
                known.dedup();
                d = d.with_help(format!("known keys: {}", known.join(", ")));
            }
            self.diags.push(d);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str, f: impl FnOnce(&TableReader<'_>)) -> Vec<Diagnostic> {
        let source = Source::new("t.toml", text);
        let diags = Collector::new();
        let doc = parse_document(&source, &diags);
        {
            let root = TableReader::root(&doc, &diags);
            f(&root);
        }
        diags.finish(&source).items
    }

    #[test]
    fn unknown_keys_get_suggestions() {
        let d = read("name = \"x\"\nlenght = 2.0\n", |t| {
            assert_eq!(t.str("name"), Some("x"));
            assert_eq!(t.f64("length"), None);
        });
        assert_eq!(d.len(), 1);
        assert!(d[0].message.contains("unknown key `lenght`"));
        assert_eq!(d[0].help.as_deref(), Some("did you mean `length`?"));
    }

    #[test]
    fn every_problem_is_reported() {
        let d = read("a = \"no\"\nb = [1, 2]\nc = nan\n", |t| {
            assert!(t.f64("a").is_none());
            assert!(t.vec3("b").is_none());
            assert!(t.f64("c").is_none());
            assert!(t.require("d").is_none());
        });
        assert_eq!(d.len(), 4, "{d:?}");
    }

    #[test]
    fn syntax_errors_have_spans() {
        let d = read("a = [1, 2\nb = 3\n", |_| {});
        assert!(!d.is_empty());
        assert!(d[0].span.is_some());
    }
}
