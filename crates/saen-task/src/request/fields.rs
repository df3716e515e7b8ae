//! Requests' side of the control-point reader: a point of a parsed request
//! ([`PointRequest`]) as [`PointFields`], each part named by its JSON path
//! (`points[1].position.rotation`), problems collected as messages.

use std::cell::RefCell;
use std::ops::Range;

use crate::point_reader::{Field, Key, PointFields};

use super::{At, PointRequest};

/// Problems found while reading a request's points, each naming its JSON path.
#[derive(Debug, Default)]
pub(crate) struct Problems(RefCell<Vec<String>>);

impl Problems {
    pub(crate) fn push(&self, message: String) {
        self.0.borrow_mut().push(message);
    }

    pub(crate) fn into_inner(self) -> Vec<String> {
        self.0.into_inner()
    }
}

/// A typed value of a parsed request (serde has checked the JSON types).
#[derive(Debug, Clone, Copy)]
enum Typed<'a> {
    Str(&'a str),
    Number(f64),
    Numbers(&'a [f64]),
    Rows(&'a [[f64; 3]]),
}

/// One value of a request's point, with its JSON path.
pub(crate) struct JsonField<'a> {
    value: Typed<'a>,
    path: String,
    problems: &'a Problems,
}

impl JsonField<'_> {
    fn wrong(&self, expected: &str) {
        self.error(format!("`{}` must be {expected}", self.path));
    }
}

fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

impl Field for JsonField<'_> {
    fn path(&self) -> String {
        self.path.clone()
    }

    fn span(&self) -> Option<Range<usize>> {
        None
    }

    fn error(&self, message: String) {
        self.problems.push(message);
    }

    fn str(&self) -> Option<String> {
        match self.value {
            Typed::Str(s) => Some(s.to_string()),
            _ => {
                self.wrong("a string");
                None
            }
        }
    }

    fn f64(&self) -> Option<f64> {
        match self.value {
            Typed::Number(v) if v.is_finite() => Some(v),
            Typed::Number(_) => {
                self.error(format!("`{}` must be a finite number", self.path));
                None
            }
            _ => {
                self.wrong("a number");
                None
            }
        }
    }

    fn numbers<const N: usize>(&self) -> Option<[f64; N]> {
        let Typed::Numbers(v) = self.value else {
            self.wrong("an array of numbers");
            return None;
        };
        let Ok(out) = <[f64; N]>::try_from(v) else {
            self.error(format!(
                "`{}` must have {N} numbers, found {}",
                self.path,
                v.len()
            ));
            return None;
        };
        if !finite(&out) {
            self.error(format!("`{}` must be finite numbers", self.path));
            return None;
        }
        Some(out)
    }

    fn rows<const N: usize>(&self) -> Option<Vec<[f64; N]>> {
        let Typed::Rows(rows) = self.value else {
            self.wrong("rows of numbers");
            return None;
        };
        let out: Option<Vec<[f64; N]>> = rows
            .iter()
            .map(|r| <[f64; N]>::try_from(&r[..]).ok())
            .collect();
        match out {
            Some(out) if out.iter().all(|r| finite(r)) => Some(out),
            Some(_) => {
                self.error(format!("`{}` must be finite numbers", self.path));
                None
            }
            None => {
                self.error(format!("`{}` must be rows of {N} numbers", self.path));
                None
            }
        }
    }

    fn is_array(&self) -> bool {
        matches!(self.value, Typed::Numbers(_) | Typed::Rows(_))
    }

    fn is_nested_array(&self) -> bool {
        matches!(self.value, Typed::Rows(_))
    }
}

/// A request's point `points[index]`.
pub(crate) struct JsonPoint<'a> {
    pub point: &'a PointRequest,
    pub index: usize,
    pub problems: &'a Problems,
}

impl<'a> JsonPoint<'a> {
    fn field(&self, suffix: &str, value: Typed<'a>) -> JsonField<'a> {
        JsonField {
            value,
            path: format!("points[{}].{suffix}", self.index),
            problems: self.problems,
        }
    }
}

impl<'a> PointFields for JsonPoint<'a> {
    type Field = JsonField<'a>;

    fn get(&self, key: Key) -> Option<JsonField<'a>> {
        let p = self.point;
        let (suffix, value) = match (key, &p.at) {
            (Key::At, At::Location(name)) => ("at", Typed::Str(name)),
            (Key::Link, At::Body { link, .. }) => ("at.link", Typed::Str(link)),
            (Key::Point, At::Body { point, .. }) => ("at.point", Typed::Numbers(point)),
            (Key::Normal, At::Body { normal, .. }) => {
                ("at.normal", Typed::Numbers(normal.as_ref()?))
            }
            (Key::Twist, _) => ("velocity", Typed::Numbers(p.velocity.as_ref()?)),
            (Key::Position, _) => ("position.to", Typed::Numbers(&p.position.as_ref()?.to)),
            (Key::Rotation, _) => (
                "position.rotation",
                Typed::Rows(p.position.as_ref()?.rotation.as_ref()?),
            ),
            (Key::Kp, _) => (
                "position.kp",
                Typed::Numbers(p.position.as_ref()?.kp.as_ref()?),
            ),
            (Key::Force, _) => ("force.to", Typed::Number(p.force.as_ref()?.to)),
            (Key::Kf, _) => ("force.kf", Typed::Numbers(p.force.as_ref()?.kf.as_ref()?)),
            (Key::Weight, _) => ("weight", Typed::Numbers(p.weight.as_ref()?)),
            _ => return None,
        };
        Some(self.field(suffix, value))
    }

    fn path(&self) -> String {
        format!("points[{}]", self.index)
    }

    fn span(&self) -> Option<Range<usize>> {
        None
    }

    fn error(&self, message: String) {
        self.problems.push(message);
    }

    fn reference_keys(&self) -> &'static str {
        "`velocity`, `position` or `force`"
    }
}
