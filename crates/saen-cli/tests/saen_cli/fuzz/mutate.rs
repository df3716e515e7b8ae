//! The mutations, as proptest strategies: a [`Plan`] is a few tree edits
//! (drop, duplicate or rename a key, swap a value's type, an extreme or
//! non-finite number, deep nesting, a huge array, a value copied from
//! elsewhere) and at most one text edit (a cut, a random byte, junk
//! inserted); a [`gentle_plan`] mostly edits values within their range. URDF text is edited by attribute and element instead of as a
//! tree. Proptest shrinks a failing plan to the fewest edits.

use proptest::prelude::*;
use proptest::sample::Index;

use super::tree::Tree;

/// Numbers that break things: overflow, non-finite, zero, denormal, sign.
pub const EXTREME: [f64; 14] = [
    1e308,
    -1e308,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    0.0,
    -0.0,
    1e-300,
    5e-324,
    -1.0,
    9e18,
    2147483648.0,
    1e5,
    -8.0,
];

/// Integers that break things.
const EXTREME_INT: [i64; 6] = [i64::MAX, i64::MIN, -1, 0, 1 << 31, 100_000];

/// Text-level junk: a stray bracket, quote, NUL, a table header, a
/// right-to-left mark.
const JUNK: [&str; 10] = [
    "[",
    "]]",
    "{",
    "\"",
    "=",
    "\0",
    "\n[states.x]\n",
    "é",
    "\u{202e}",
    "\n= 1\n",
];

#[derive(Debug, Clone)]
pub struct TreeOp {
    kind: u8,
    at: Index,
    other: Index,
    pick: u8,
}

#[derive(Debug, Clone)]
pub enum TextOp {
    Keep,
    Cut(Index),
    Byte(Index, u8),
    Junk(Index, u8),
    /// Brackets nested 20,000 deep at a position.
    Deep(Index),
}

#[derive(Debug, Clone)]
pub struct Plan {
    pub ops: Vec<TreeOp>,
    pub text: TextOp,
}

fn tree_op() -> impl Strategy<Value = TreeOp> {
    (0u8..9, any::<Index>(), any::<Index>(), any::<u8>()).prop_map(|(kind, at, other, pick)| {
        TreeOp {
            kind,
            at,
            other,
            pick,
        }
    })
}

fn text_op() -> impl Strategy<Value = TextOp> {
    prop_oneof![
        6 => Just(TextOp::Keep),
        1 => any::<Index>().prop_map(TextOp::Cut),
        1 => (any::<Index>(), any::<u8>()).prop_map(|(i, b)| TextOp::Byte(i, b)),
        1 => (any::<Index>(), any::<u8>()).prop_map(|(i, b)| TextOp::Junk(i, b)),
        1 => any::<Index>().prop_map(TextOp::Deep),
    ]
}

pub fn plan() -> impl Strategy<Value = Plan> {
    (prop::collection::vec(tree_op(), 1..4), text_op()).prop_map(|(ops, text)| Plan { ops, text })
}

/// In-range edits (kinds 9 and up in [`apply`]): a number nudged (×0.5,
/// ×0.9, ×1.1, ×2, a sign flipped, an integer ±1), a bool flipped, two
/// siblings reordered, two values of one type swapped (two servos' ids).
/// Strict files (a hardware file, a hand description) refuse nearly every
/// [`plan`]; these are mostly accepted, so that what runs on an accepted
/// file is fuzzed too.
fn gentle_op() -> impl Strategy<Value = TreeOp> {
    (9u8..13, any::<Index>(), any::<Index>(), any::<u8>()).prop_map(|(kind, at, other, pick)| {
        TreeOp {
            kind,
            at,
            other,
            pick,
        }
    })
}

/// Mostly in-range plans ([`gentle_op`], three in four), else a [`plan`].
pub fn gentle_plan() -> impl Strategy<Value = Plan> {
    prop_oneof![
        3 => prop::collection::vec(gentle_op(), 1..4).prop_map(|ops| Plan {
            ops,
            text: TextOp::Keep,
        }),
        1 => plan(),
    ]
}

/// A number nudged within its range, or a bool flipped.
fn nudged(v: &Tree, pick: u8) -> Tree {
    const FACTORS: [f64; 5] = [0.5, 0.9, 1.1, 2.0, -1.0];
    match v {
        Tree::Float(x) => Tree::Float(x * FACTORS[pick as usize % FACTORS.len()]),
        Tree::Int(i) => Tree::Int(match pick % 5 {
            0 => i.saturating_add(1),
            1 => i.saturating_sub(1),
            2 => i.saturating_mul(2),
            3 => i / 2,
            _ => i.saturating_neg(),
        }),
        Tree::Bool(b) => Tree::Bool(!b),
        other => other.clone(),
    }
}

fn same_type(a: &Tree, b: &Tree) -> bool {
    std::mem::discriminant(a) == std::mem::discriminant(b)
        && !matches!(a, Tree::Table(_) | Tree::Array(_))
}

fn renamed(k: &str, pick: u8) -> String {
    match pick % 5 {
        0 => format!("{k}s"),
        1 => k.chars().skip(1).collect(),
        2 => k.to_uppercase(),
        3 => k.chars().rev().collect(),
        _ => String::new(),
    }
}

fn swapped(v: &Tree, pick: u8) -> Tree {
    let options = [
        Tree::Str("oops".into()),
        Tree::Int(7),
        Tree::Float(0.5),
        Tree::Bool(true),
        Tree::Array(Vec::new()),
        Tree::Table(Vec::new()),
        Tree::Array(vec![v.clone()]),
        Tree::Table(vec![("x".into(), v.clone())]),
        Tree::Str("1e308".into()),
    ];
    options[pick as usize % options.len()].clone()
}

fn extreme(v: &Tree, pick: u8) -> Tree {
    let i = pick as usize;
    match v {
        Tree::Int(_) if i.is_multiple_of(2) => Tree::Int(EXTREME_INT[(i / 2) % EXTREME_INT.len()]),
        Tree::Array(a) if !a.is_empty() => {
            // One element of a vector extreme, the others kept.
            let mut a = a.clone();
            let k = i % a.len();
            a[k] = extreme(&a[k], pick / 3);
            Tree::Array(a)
        }
        _ => Tree::Float(EXTREME[i % EXTREME.len()]),
    }
}

fn nested(v: Tree, pick: u8) -> Tree {
    // Deeper nesting is a text edit ([`TextOp::Deep`]): the tree's own
    // recursion would overflow the test's stack.
    let depth = [3, 63, 64, 65, 300][pick as usize % 5];
    (0..depth).fold(v, |v, _| Tree::Array(vec![v]))
}

/// The number of copies for a huge array: big enough to find quadratic
/// work, small enough that a CI case stays fast.
pub fn huge_len(pick: u8) -> usize {
    [10, 1_000, 20_000][pick as usize % 3]
}

fn apply(doc: &mut Tree, op: &TreeOp) {
    let n = doc.count();
    if n < 2 {
        return;
    }
    let at = 1 + op.at.index(n - 1);
    let other = doc.node(op.other.index(n)).cloned();
    let pick = op.pick;
    if op.kind == 12 {
        // Two scalars of one type swap values (two servos' ids).
        let o = 1 + op.other.index(n - 1);
        if let (Some(a), Some(b)) = (doc.node(at).cloned(), doc.node(o).cloned())
            && same_type(&a, &b)
        {
            doc.with_parent(at, &mut |p, k| *p.child_mut(k) = b.clone());
            doc.with_parent(o, &mut |p, k| *p.child_mut(k) = a.clone());
        }
        return;
    }
    doc.with_parent(at, &mut |parent, k| match op.kind {
        0 => match parent {
            Tree::Table(t) => {
                t.remove(k);
            }
            Tree::Array(a) => {
                a.remove(k);
            }
            _ => {}
        },
        1 => match parent {
            Tree::Table(t) => {
                let e = t[k].clone();
                t.insert(k, e);
            }
            Tree::Array(a) => {
                let e = a[k].clone();
                a.insert(k, e);
            }
            _ => {}
        },
        2 => {
            if let Tree::Table(t) = parent {
                t[k].0 = renamed(&t[k].0, pick);
            }
        }
        3 => {
            let c = parent.child_mut(k);
            *c = swapped(c, pick);
        }
        4 | 5 => {
            let c = parent.child_mut(k);
            *c = extreme(c, pick);
        }
        6 => {
            let c = parent.child_mut(k);
            *c = nested(c.clone(), pick);
        }
        7 => match parent {
            Tree::Array(a) => {
                let e = a[k].clone();
                let more = huge_len(pick);
                a.splice(k..k, std::iter::repeat_n(e, more));
            }
            Tree::Table(t) => {
                let e = t[k].1.clone();
                t[k].1 = Tree::Array(vec![e; huge_len(pick)]);
            }
            _ => {}
        },
        9 | 10 => {
            let c = parent.child_mut(k);
            *c = nudged(c, pick);
        }
        11 => {
            // Reorder: the node and its next sibling swap places.
            match parent {
                Tree::Table(t) if k + 1 < t.len() => t.swap(k, k + 1),
                Tree::Array(a) if k + 1 < a.len() => a.swap(k, k + 1),
                _ => {}
            }
        }
        _ => {
            if let Some(o) = &other {
                *parent.child_mut(k) = o.clone();
            }
        }
    });
}

pub fn apply_text(text: String, op: &TextOp) -> String {
    if text.is_empty() {
        return text;
    }
    let mut b = text.into_bytes();
    match op {
        TextOp::Keep => {}
        TextOp::Cut(i) => b.truncate(i.index(b.len())),
        TextOp::Byte(i, v) => {
            let i = i.index(b.len());
            b[i] = *v;
        }
        TextOp::Junk(i, v) => {
            let i = i.index(b.len());
            let j = JUNK[*v as usize % JUNK.len()].as_bytes();
            b.splice(i..i, j.iter().copied());
        }
        TextOp::Deep(i) => {
            let i = i.index(b.len());
            let deep = format!("{}{}", "[".repeat(20_000), "]".repeat(20_000));
            b.splice(i..i, deep.bytes());
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// A TOML file mutated by a plan.
pub fn toml_input(base: &Tree, plan: &Plan) -> String {
    let mut doc = base.clone();
    for op in &plan.ops {
        apply(&mut doc, op);
    }
    apply_text(doc.to_toml(), &plan.text)
}

/// A JSON file mutated by a plan.
pub fn json_input(base: &Tree, plan: &Plan) -> String {
    let mut doc = base.clone();
    for op in &plan.ops {
        apply(&mut doc, op);
    }
    apply_text(doc.to_json(), &plan.text)
}

/// Attribute values that break a URDF.
const BAD_ATTR: [&str; 14] = [
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "1e-300",
    "",
    "x",
    "1 2 3 4",
    "1e308 0 0",
    "0 0 1e308",
    "1e5",
];

/// A URDF mutated by a plan: each tree op becomes an edit of an attribute
/// value, of an element's line (drop, duplicate, swap, rename) or nesting.
pub fn urdf_input(base: &str, plan: &Plan) -> String {
    let mut lines: Vec<String> = base.lines().map(str::to_string).collect();
    for op in &plan.ops {
        let n = lines.len();
        if n == 0 {
            break;
        }
        let i = op.at.index(n);
        let pick = op.pick as usize;
        match op.kind {
            0..=3 => {
                // An attribute value, e.g. <mass value="…"/>.
                let spans: Vec<(usize, usize)> = attr_spans(&lines[i]);
                if !spans.is_empty() {
                    let (s, e) = spans[pick % spans.len()];
                    lines[i].replace_range(s..e, BAD_ATTR[(pick / 3) % BAD_ATTR.len()]);
                }
            }
            4 => {
                lines.remove(i);
            }
            5 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            6 => lines.swap(i, op.other.index(n)),
            7 => {
                // Rename a tag or an attribute.
                let l = &mut lines[i];
                if let Some(p) = l.find(['<', '=']) {
                    let at = if l.as_bytes()[p] == b'<' {
                        p + 1
                    } else {
                        p.saturating_sub(1)
                    };
                    if at < l.len() && l.is_char_boundary(at) && l.is_char_boundary(at + 1) {
                        l.replace_range(at..at + 1, "q");
                    }
                }
            }
            _ => {
                let depth = [10, 64, 65, 20_000][pick % 4];
                let deep = format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth));
                lines.insert(i, deep);
            }
        }
    }
    apply_text(lines.join("\n"), &plan.text)
}

fn attr_spans(line: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut rest = 0;
    while let Some(p) = line[rest..].find("=\"") {
        let s = rest + p + 2;
        let Some(e) = line[s..].find('"') else { break };
        out.push((s, s + e));
        rest = s + e + 1;
    }
    out
}
