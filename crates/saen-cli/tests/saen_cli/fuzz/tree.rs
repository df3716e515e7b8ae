//! A neutral document tree for structure-aware mutation: TOML and JSON files
//! are read into it, mutated node by node, and written back as text (with
//! what neither format's own writer would produce: duplicate keys, NaN in
//! JSON, nesting past the limits).

use std::fmt::Write as _;

/// A document node. Tables keep their order and may hold a key twice.
#[derive(Debug, Clone, PartialEq)]
pub enum Tree {
    Table(Vec<(String, Tree)>),
    Array(Vec<Tree>),
    Str(String),
    Int(i64),
    Float(f64),
    Bool(bool),
}

impl Tree {
    pub fn from_toml(text: &str) -> Tree {
        let t: toml::Table = toml::from_str(text).expect("a valid shipped TOML file");
        Self::of_toml(&toml::Value::Table(t))
    }

    fn of_toml(v: &toml::Value) -> Tree {
        match v {
            toml::Value::Table(t) => Tree::Table(
                t.iter()
                    .map(|(k, v)| (k.clone(), Self::of_toml(v)))
                    .collect(),
            ),
            toml::Value::Array(a) => Tree::Array(a.iter().map(Self::of_toml).collect()),
            toml::Value::String(s) => Tree::Str(s.clone()),
            toml::Value::Integer(i) => Tree::Int(*i),
            toml::Value::Float(f) => Tree::Float(*f),
            toml::Value::Boolean(b) => Tree::Bool(*b),
            toml::Value::Datetime(d) => Tree::Str(d.to_string()),
        }
    }

    pub fn from_json(text: &str) -> Tree {
        let v: serde_json::Value = serde_json::from_str(text).expect("a valid shipped JSON file");
        Self::of_json(&v)
    }

    fn of_json(v: &serde_json::Value) -> Tree {
        match v {
            serde_json::Value::Object(o) => Tree::Table(
                o.iter()
                    .map(|(k, v)| (k.clone(), Self::of_json(v)))
                    .collect(),
            ),
            serde_json::Value::Array(a) => Tree::Array(a.iter().map(Self::of_json).collect()),
            serde_json::Value::String(s) => Tree::Str(s.clone()),
            serde_json::Value::Number(n) => match n.as_i64() {
                Some(i) => Tree::Int(i),
                None => Tree::Float(n.as_f64().unwrap_or(0.0)),
            },
            serde_json::Value::Bool(b) => Tree::Bool(*b),
            serde_json::Value::Null => Tree::Table(Vec::new()),
        }
    }

    /// Number of nodes (preorder), the root included.
    pub fn count(&self) -> usize {
        1 + self.children().map(|(_, c)| c.count()).sum::<usize>()
    }

    fn children(&self) -> Box<dyn Iterator<Item = (Option<&String>, &Tree)> + '_> {
        match self {
            Tree::Table(t) => Box::new(t.iter().map(|(k, v)| (Some(k), v))),
            Tree::Array(a) => Box::new(a.iter().map(|v| (None, v))),
            _ => Box::new(std::iter::empty()),
        }
    }

    /// The node at preorder index `i` (0 = the root).
    pub fn node(&self, i: usize) -> Option<&Tree> {
        if i == 0 {
            return Some(self);
        }
        let mut i = i - 1;
        for (_, c) in self.children() {
            let n = c.count();
            if i < n {
                return c.node(i);
            }
            i -= n;
        }
        None
    }

    /// Calls `f` with the container holding node `i` (≥ 1) and the node's
    /// index in it.
    pub fn with_parent(&mut self, i: usize, f: &mut dyn FnMut(&mut Tree, usize)) -> bool {
        let mut rest = i;
        let len = match self {
            Tree::Table(t) => t.len(),
            Tree::Array(a) => a.len(),
            _ => return false,
        };
        rest -= 1;
        for k in 0..len {
            let n = match self {
                Tree::Table(t) => t[k].1.count(),
                Tree::Array(a) => a[k].count(),
                _ => unreachable!(),
            };
            if rest == 0 {
                f(self, k);
                return true;
            }
            if rest < n {
                let child = match self {
                    Tree::Table(t) => &mut t[k].1,
                    Tree::Array(a) => &mut a[k],
                    _ => unreachable!(),
                };
                return child.with_parent(rest, f);
            }
            rest -= n;
        }
        false
    }

    /// The `k`-th child of a container.
    pub fn child_mut(&mut self, k: usize) -> &mut Tree {
        match self {
            Tree::Table(t) => &mut t[k].1,
            Tree::Array(a) => &mut a[k],
            _ => panic!("not a container"),
        }
    }

    /// TOML text: the root's plain values, then one `[table]` per table
    /// value, everything below inline.
    pub fn to_toml(&self) -> String {
        let Tree::Table(root) = self else {
            return format!("value = {}\n", inline_toml(self));
        };
        let mut out = String::new();
        for (k, v) in root.iter().filter(|(_, v)| !matches!(v, Tree::Table(_))) {
            let _ = writeln!(out, "{} = {}", key(k), inline_toml(v));
        }
        for (k, v) in root {
            if let Tree::Table(t) = v {
                let _ = writeln!(out, "\n[{}]", key(k));
                for (k, v) in t {
                    let _ = writeln!(out, "{} = {}", key(k), inline_toml(v));
                }
            }
        }
        out
    }

    pub fn to_json(&self) -> String {
        let mut out = String::new();
        json(self, &mut out);
        out
    }
}

fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn key(k: &str) -> String {
    let bare = !k.is_empty()
        && k.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare { k.to_string() } else { quoted(k) }
}

fn toml_float(f: f64) -> String {
    if f.is_nan() {
        "nan".into()
    } else if f.is_infinite() {
        if f > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        // Debug keeps a '.' or an exponent, so TOML reads a float back.
        format!("{f:?}")
    }
}

fn inline_toml(v: &Tree) -> String {
    match v {
        Tree::Table(t) => {
            let items: Vec<String> = t
                .iter()
                .map(|(k, v)| format!("{} = {}", key(k), inline_toml(v)))
                .collect();
            format!("{{ {} }}", items.join(", "))
        }
        Tree::Array(a) => {
            let items: Vec<String> = a.iter().map(inline_toml).collect();
            format!("[{}]", items.join(", "))
        }
        Tree::Str(s) => quoted(s),
        Tree::Int(i) => i.to_string(),
        Tree::Float(f) => toml_float(*f),
        Tree::Bool(b) => b.to_string(),
    }
}

fn json(v: &Tree, out: &mut String) {
    match v {
        Tree::Table(t) => {
            out.push('{');
            for (i, (k, v)) in t.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&quoted(k));
                out.push(':');
                json(v, out);
            }
            out.push('}');
        }
        Tree::Array(a) => {
            out.push('[');
            for (i, v) in a.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                json(v, out);
            }
            out.push(']');
        }
        Tree::Str(s) => out.push_str(&quoted(s)),
        Tree::Int(i) => {
            let _ = write!(out, "{i}");
        }
        // JSON has no NaN or infinity: write what a user would try.
        Tree::Float(f) if f.is_nan() => out.push_str("NaN"),
        Tree::Float(f) if f.is_infinite() => {
            out.push_str(if *f > 0.0 { "1e999" } else { "-1e999" })
        }
        Tree::Float(f) => {
            let _ = write!(out, "{f:?}");
        }
        Tree::Bool(b) => {
            let _ = write!(out, "{b}");
        }
    }
}

#[test]
fn shipped_files_round_trip() {
    for f in [
        "tasks/scissors.toml",
        "tasks/chopsticks.scenario.toml",
        "models/right-hand.hand.toml",
    ] {
        let text = std::fs::read_to_string(super::root().join(f)).unwrap();
        let t = Tree::from_toml(&text);
        // The writer puts the root's tables last.
        let Tree::Table(root) = &t else { panic!() };
        let (mut plain, tables): (Vec<_>, Vec<_>) = root
            .iter()
            .cloned()
            .partition(|(_, v)| !matches!(v, Tree::Table(_)));
        plain.extend(tables);
        assert_eq!(Tree::from_toml(&t.to_toml()), Tree::Table(plain), "{f}");
        assert!(t.node(t.count() - 1).is_some());
        assert!(t.node(t.count()).is_none());
    }
    let text =
        std::fs::read_to_string(super::root().join("crates/saen-cli/tests/data/solve-pinch.json"))
            .unwrap();
    let t = Tree::from_json(&text);
    assert_eq!(Tree::from_json(&t.to_json()), t);
}
