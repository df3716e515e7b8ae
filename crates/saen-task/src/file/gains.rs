//! Reading gains and weights: a number, 6 numbers (diagonal) or 6×6 rows.

use saen_config::Value;

use crate::Gain;

/// A gain: `k` (same on all six axes), `[k1..k6]` or `[[..6]; 6]`; a
/// negative one (an eigenvalue with negative real part) is an error: the
/// loop would push the error up instead of down.
pub(crate) fn gain(v: &Value<'_>) -> Option<Gain> {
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

fn gain_any_sign(v: &Value<'_>) -> Option<Gain> {
    if let Some(items) = v.raw().as_array() {
        let rows = v.array()?;
        if items.iter().all(|i| i.get_ref().is_array()) {
            if rows.len() != 6 {
                v.error(format!("`{}` must be 6 rows of 6 numbers", v.path()));
                return None;
            }
            let mut m = [[0.0; 6]; 6];
            let mut ok = true;
            for (r, row) in rows.iter().enumerate() {
                match row.numbers::<6>() {
                    Some(vals) => m[r] = vals,
                    None => ok = false,
                }
            }
            return ok.then(|| Gain::Full(Box::new(m)));
        }
        return v.numbers::<6>().map(Gain::Diagonal);
    }
    v.f64().map(|k| Gain::Diagonal([k; 6]))
}

/// Weights: one number (all axes) or six, each from 0 to
/// [`saen_control::MAX_WEIGHT`].
pub(crate) fn weight(v: &Value<'_>) -> Option<[f64; 6]> {
    let w = if v.raw().as_array().is_some() {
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
