//! Reading control points of an Action from a task file, through the one control-point
//! reader ([`crate::point_reader`]) that `saen solve` requests share.

use std::ops::Range;

use saen_config::TableReader;

use crate::action::PointReference;
use crate::point_reader;

/// Where a point or event is on the hand, as written (spans always known in a file).
pub(crate) type AtIr = point_reader::At;

/// A control point as written, before locations are resolved.
#[derive(Debug, Clone)]
pub(crate) struct PointIr {
    pub at: AtIr,
    pub reference: PointReference,
    pub weight: Option<[f64; 6]>,
    pub span: Range<usize>,
}

/// `at = "…"` or `link = "…", point = [..]`.
pub(crate) fn read_at(t: &TableReader<'_>) -> Option<AtIr> {
    point_reader::read_at(t)
}

/// Reads one entry of `points = [...]`.
///
/// A point that does not read still gives its `at` (the second half), so
/// that an unknown location is reported beside the point's other errors.
pub(crate) fn read_point(t: &TableReader<'_>) -> Result<PointIr, Option<AtIr>> {
    point_reader::read_point(t).map(|p| PointIr {
        at: p.at,
        reference: p.reference,
        weight: p.weight,
        span: t.span(),
    })
}
