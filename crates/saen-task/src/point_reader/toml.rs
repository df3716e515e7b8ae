//! Task files' side of the control-point reader: a point is a TOML table
//! ([`saen_config::TableReader`]), its keys named as in docs/task-files.md, its problems
//! reported at their byte spans.

use std::ops::Range;

use saen_config::{TableReader, Value};

use super::{Field, Key, PointFields};

impl Field for Value<'_> {
    fn path(&self) -> String {
        Value::path(self).to_string()
    }

    fn span(&self) -> Option<Range<usize>> {
        Some(Value::span(self))
    }

    fn error(&self, message: String) {
        Value::error(self, message);
    }

    fn str(&self) -> Option<String> {
        Value::str(self).map(str::to_string)
    }

    fn f64(&self) -> Option<f64> {
        Value::f64(self)
    }

    fn numbers<const N: usize>(&self) -> Option<[f64; N]> {
        Value::numbers::<N>(self)
    }

    fn rows<const N: usize>(&self) -> Option<Vec<[f64; N]>> {
        // Every row is read, so that each bad one is reported.
        let rows: Vec<Option<[f64; N]>> = self.array()?.iter().map(Value::numbers::<N>).collect();
        rows.into_iter().collect()
    }

    fn is_array(&self) -> bool {
        self.raw().as_array().is_some()
    }

    fn is_nested_array(&self) -> bool {
        self.raw()
            .as_array()
            .is_some_and(|items| items.iter().all(|i| i.get_ref().is_array()))
    }

    fn non_negative(&self) -> Option<f64> {
        Value::non_negative(self)
    }
}

/// The task-file key of each part of a point (`None`: task files have no such key).
fn toml_key(key: Key) -> Option<&'static str> {
    Some(match key {
        Key::At => "at",
        Key::Link => "link",
        Key::Point => "point",
        Key::Position => "position",
        Key::By => "by",
        Key::EndVelocity => "end_velocity",
        Key::Duration => "duration",
        Key::Orientation => "orientation",
        Key::Rotation => "rotation",
        Key::Rpy => "rpy",
        Key::Kp => "kp",
        Key::Velocity => "velocity",
        Key::Angular => "angular",
        Key::Ramp => "ramp",
        Key::Force => "force",
        Key::Kf => "kf",
        Key::Weight => "weight",
        Key::Normal | Key::Twist => return None,
    })
}

impl<'a> PointFields for TableReader<'a> {
    type Field = Value<'a>;

    fn get(&self, key: Key) -> Option<Value<'a>> {
        TableReader::get(self, toml_key(key)?)
    }

    fn path(&self) -> String {
        TableReader::path(self).to_string()
    }

    fn span(&self) -> Option<Range<usize>> {
        Some(TableReader::span(self))
    }

    fn error(&self, message: String) {
        self.diags().error(message, Some(TableReader::span(self)));
    }

    fn reference_keys(&self) -> &'static str {
        "`position`/`by` (position), `velocity`/`angular` (velocity) or `force`"
    }
}
