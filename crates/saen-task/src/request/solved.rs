//! [`Solved`]: the answer to a `saen solve` request, and its JSON form.

use saen_control::{Method, PointError};

use super::At;

/// The answer to a request.
#[derive(Debug, Clone)]
pub struct Solved {
    /// `θ̇` (DOF order).
    pub qdot: Vec<f64>,
    /// `E`.
    pub error: f64,
    /// Rank of `C J`.
    pub rank: usize,
    /// DOFs moving some weighted point.
    pub active: usize,
    /// Kernel used.
    pub method: Method,
    /// Per point: its `at` and its part of `E`.
    pub points: Vec<(At, PointError)>,
    /// Names of the DOFs the limits saturated.
    pub saturated: Vec<String>,
    /// Whether `E` passed `conflict_threshold` (and the worst point).
    pub conflict: Option<usize>,
    /// Stability warnings of the gains.
    pub warnings: Vec<String>,
}

impl Solved {
    /// The answer as `saen solve --json` writes it (and `saen.solve` returns it):
    /// `dof_names`, `qdot`, `E`, `rank`, `active`, `method`, `points` (`at`,
    /// `share`, `contribution`, `residual`), `saturated`, `conflict`, `warnings`.
    pub fn to_json(&self, dof_names: &[&str]) -> serde_json::Value {
        use serde_json::json;
        let at_json = |at: &At| match at {
            At::Location(n) => json!(n),
            At::Body { link, point, .. } => json!({"link": link, "point": point}),
        };
        let points: Vec<serde_json::Value> = self
            .points
            .iter()
            .map(|(at, e)| {
                json!({"at": at_json(at), "share": e.share, "contribution": e.contribution, "residual": e.residual})
            })
            .collect();
        json!({
            "dof_names": dof_names,
            "qdot": self.qdot,
            "E": self.error,
            "rank": self.rank,
            "active": self.active,
            "method": self.method,
            "points": points,
            "saturated": self.saturated,
            "conflict": self.conflict.map(|p| json!({"worst_point": p})),
            "warnings": self.warnings,
        })
    }
}
