//! Householder reflections and Givens-free helpers shared by the
//! factorizations.
//!
//! A reflection is `H = I − τ v vᵀ` with `v = [1; tail]` (LAPACK's `dlarfg`
//! convention): applied to `[α; x]` it gives `[β; 0]`.

/// `Σ a_i b_i` over the shorter of the two, in four independent partial
/// sums: a single running sum waits one add latency per element, which is
/// what bounded the (then dense) per-link reduction's long column dot
/// products.
#[inline(always)]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    let mut acc = [0.0; 4];
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut tail = 0.0;
    for (x, y) in ra.iter().zip(rb) {
        tail += x * y;
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
}

/// Sum of squares of a slice.
#[inline]
pub(crate) fn sum_sq(x: &[f64]) -> f64 {
    dot(x, x)
}

/// Builds the reflection that maps `[alpha; x]` to `[beta; 0]`. Overwrites
/// `x` with the reflector's tail and returns `(beta, tau)`. A zero `x` gives
/// `tau = 0` (the identity) and `beta = alpha`.
#[inline]
pub(crate) fn reflector(alpha: f64, x: &mut [f64]) -> (f64, f64) {
    let xx = sum_sq(x);
    if xx == 0.0 {
        return (alpha, 0.0);
    }
    let beta = -(alpha * alpha + xx).sqrt().copysign(alpha);
    let tau = (beta - alpha) / beta;
    let s = 1.0 / (alpha - beta);
    for v in x.iter_mut() {
        *v *= s;
    }
    (beta, tau)
}

/// Same as [`reflector`] for a strided tail (`x[k * stride]`, `k < len`),
/// used on row-major rows.
#[inline]
pub(crate) fn reflector_strided(
    alpha: f64,
    x: &mut [f64],
    start: usize,
    stride: usize,
    len: usize,
) -> (f64, f64) {
    let mut xx = 0.0;
    for k in 0..len {
        let v = x[start + k * stride];
        xx += v * v;
    }
    if xx == 0.0 {
        return (alpha, 0.0);
    }
    let beta = -(alpha * alpha + xx).sqrt().copysign(alpha);
    let tau = (beta - alpha) / beta;
    let s = 1.0 / (alpha - beta);
    for k in 0..len {
        x[start + k * stride] *= s;
    }
    (beta, tau)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflects_onto_first_axis() {
        let (a, mut x) = (3.0, [4.0, 0.0]);
        let (beta, tau) = reflector(a, &mut x);
        assert!((beta + 5.0).abs() < 1e-15);
        // H [a; x0] = [a; x0] - tau v (v·[a;x0]) with v = [1; x].
        let orig = [3.0, 4.0, 0.0];
        let v = [1.0, x[0], x[1]];
        let d: f64 = v.iter().zip(&orig).map(|(p, q)| p * q).sum();
        let out: Vec<f64> = orig.iter().zip(&v).map(|(o, v)| o - tau * v * d).collect();
        assert!((out[0] - beta).abs() < 1e-14 && out[1].abs() < 1e-14);
    }

    #[test]
    fn zero_tail_is_identity() {
        let mut x = [0.0; 3];
        assert_eq!(reflector(-2.0, &mut x), (-2.0, 0.0));
    }
}
