//! Gains and weights of a control point (and a task's default gains): a number, 6 numbers
//! (diagonal) or 6×6 rows.

use super::Field;
use crate::Gain;

/// A gain: `k` (same on all six axes), `[k1..k6]` or `[[..6]; 6]`; a
/// negative one (an eigenvalue with negative real part) is an error: the
/// loop would push the error up instead of down.
pub(crate) fn gain<F: Field>(v: &F) -> Option<Gain> {
    let g = gain_any_sign(v)?;
    let negative = match &g {
        Gain::Diagonal(d) => d.iter().any(|k| *k < 0.0),
        Gain::Full(m) => nalgebra::Matrix6::from_fn(|r, c| m[r][c])
            .complex_eigenvalues()
            .iter()
            .any(|l| l.re < 0.0),
    };
    if negative {
        v.error(format!(
            "`{}` is negative: a negative gain makes the loop diverge",
            v.path()
        ));
        return None;
    }
    Some(g)
}

fn gain_any_sign<F: Field>(v: &F) -> Option<Gain> {
    if v.is_nested_array() {
        let rows = v.rows::<6>()?;
        let Ok(m) = <[[f64; 6]; 6]>::try_from(rows) else {
            v.error(format!("`{}` must be 6 rows of 6 numbers", v.path()));
            return None;
        };
        return Some(Gain::Full(Box::new(m)));
    }
    if v.is_array() {
        return v.numbers::<6>().map(Gain::Diagonal);
    }
    v.f64().map(|k| Gain::Diagonal([k; 6]))
}

/// Weights: one number (all axes) or six, each from 0 to
/// [`saen_control::MAX_WEIGHT`].
pub(crate) fn weight<F: Field>(v: &F) -> Option<[f64; 6]> {
    let w = if v.is_array() {
        v.numbers::<6>()?
    } else {
        [v.f64()?; 6]
    };
    if w.iter().any(|x| *x < 0.0) {
        v.error(format!("`{}`: weights must be ≥ 0", v.path()));
        return None;
    }
    if let Some(x) = w.iter().find(|x| **x > saen_control::MAX_WEIGHT) {
        v.error(format!(
            "`{}`: weight {x:e} is above the limit of 1e6 (weights are relative: scale them down)",
            v.path()
        ));
        return None;
    }
    Some(w)
}
