//! Dense kernels on the small compact triangular system `R x ≈ c` left by the
//! sparse QR: the full-rank certificate, back substitution, the complete
//! orthogonal decomposition for rank-deficient systems, damped least
//! squares, and re-triangularisation after fixing columns (joint limits).
//!
//! Matrices are row-major `n × n` slices with stride `n` unless a function
//! says otherwise; the column-major work copy of the COD is private.

use super::house::{dot, reflector, reflector_strided, sum_sq};

/// An upper bound on the 2-norm condition number of the upper-triangular
/// `r`: `‖R‖_F · √n · ‖M(R)⁻¹‖_∞`, where `M(R)` is the comparison matrix
/// (`|r_ii|` on the diagonal, `−|r_ij|` above). Because `|R⁻¹| ≤ M(R)⁻¹`
/// entrywise, this never underestimates κ₂(R); it is `inf` when a diagonal
/// entry is zero. One `O(n²)` pass.
///
/// Also writes `1 / r_ii` to `inv` (for [`back_substitute`]); the
/// divisions are independent, so they pipeline.
///
/// `fro2`, if known, is `‖R‖_F²` (equal to `‖CJ‖_F²`, the sum of the
/// column norms the QR already has), saving a pass.
pub(crate) fn kappa_bound(
    r: &[f64],
    n: usize,
    y: &mut [f64],
    inv: &mut [f64],
    fro2: Option<f64>,
) -> f64 {
    let mut fro = 0.0;
    for i in 0..n {
        let d = r[i * n + i];
        if d == 0.0 {
            return f64::INFINITY;
        }
        inv[i] = 1.0 / d;
        if fro2.is_none() {
            fro += sum_sq(&r[i * n + i..i * n + n]);
        }
    }
    let fro = fro2.unwrap_or(fro);
    let mut ymax = 0.0_f64;
    for i in (0..n).rev() {
        let row = &r[i * n + i + 1..i * n + n];
        let mut s = 1.0;
        for (rij, yj) in row.iter().zip(&y[i + 1..n]) {
            s += rij.abs() * yj;
        }
        y[i] = s * inv[i].abs();
        ymax = ymax.max(y[i]);
    }
    fro.sqrt() * (n as f64).sqrt() * ymax
}

/// Solves `R x = c` for upper-triangular `r` with a nonzero diagonal.
pub(crate) fn back_substitute(r: &[f64], n: usize, c: &[f64], x: &mut [f64]) {
    for i in (0..n).rev() {
        let row = &r[i * n..i * n + n];
        let mut s = c[i];
        for j in i + 1..n {
            s -= row[j] * x[j];
        }
        x[i] = s / row[i];
    }
}

/// [`back_substitute`] with precomputed `inv[i] = 1 / r_ii`.
pub(crate) fn back_substitute_inv(r: &[f64], n: usize, c: &[f64], inv: &[f64], x: &mut [f64]) {
    for i in (0..n).rev() {
        let row = &r[i * n + i + 1..i * n + n];
        let mut s = c[i];
        for (rij, xj) in row.iter().zip(&x[i + 1..n]) {
            s -= rij * xj;
        }
        x[i] = s * inv[i];
    }
}

/// Work space of [`cod_solve`], [`damped_solve`] and [`retriangularize`]
/// for systems of up to `n` columns.
#[derive(Debug, Clone)]
pub(crate) struct DenseWork {
    a: Vec<f64>,
    perm: Vec<usize>,
    norms: Vec<f64>,
    d: Vec<f64>,
    y: Vec<f64>,
    ztau: Vec<f64>,
}

impl DenseWork {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            a: vec![0.0; n * n],
            perm: vec![0; n],
            norms: vec![0.0; n],
            d: vec![0.0; n],
            y: vec![0.0; n],
            ztau: vec![0.0; n],
        }
    }

    /// Scratch vectors of length ≥ n (used by the κ bound).
    pub(crate) fn scratch(&mut self) -> (&mut [f64], &mut [f64]) {
        (&mut self.y, &mut self.norms)
    }
}

/// Minimum-norm least-squares solution of `R x ≈ c` (square `n × n`, any
/// rank) by a complete orthogonal decomposition: column-pivoted Householder
/// QR `R P = Q T`, rank `k` = the number of pivots whose remaining column
/// norm exceeds `tol · |T₁₁|`, then an RZ step that folds the trailing
/// columns `[T₁₁ T₁₂] Z = [T̃₁₁ 0]` so that `x = P Z [T̃₁₁⁻¹ (Qᵀc)₁; 0]`.
/// Returns the rank.
pub(crate) fn cod_solve(
    r: &[f64],
    n: usize,
    c: &[f64],
    tol: f64,
    w: &mut DenseWork,
    x: &mut [f64],
) -> usize {
    let a = &mut w.a[..n * n];
    // Column-major copy: a[j * n + i] = r[i][j].
    for i in 0..n {
        for j in 0..n {
            a[j * n + i] = r[i * n + j];
        }
    }
    w.d[..n].copy_from_slice(&c[..n]);
    for (k, p) in w.perm[..n].iter_mut().enumerate() {
        *p = k;
    }
    let mut t11 = 0.0;
    let mut rank = n;
    for k in 0..n {
        // Pivot: the largest remaining column (norms recomputed: n ≤ a few dozen).
        let mut best = k;
        for j in k..n {
            w.norms[j] = sum_sq(&a[j * n + k..j * n + n]);
            if w.norms[j] > w.norms[best] {
                best = j;
            }
        }
        let pivot = w.norms[best].sqrt();
        if k == 0 {
            t11 = pivot;
        }
        if pivot == 0.0 || pivot <= tol * t11 {
            rank = k;
            break;
        }
        if best != k {
            for i in 0..n {
                a.swap(k * n + i, best * n + i);
            }
            w.perm.swap(k, best);
        }
        let (head, tail) = a.split_at_mut(k * n + k + 1);
        let (beta, tau) = reflector(head[k * n + k], &mut tail[..n - k - 1]);
        head[k * n + k] = beta;
        apply_left(a, n, k, tau, &mut w.d);
    }
    rz_and_solve(w, n, rank, x);
    rank
}

/// Applies the reflector stored in column `k` (rows `k+1..n`, `v₀ = 1`) to
/// the columns `k+1..n` of `a` and to `d`.
fn apply_left(a: &mut [f64], n: usize, k: usize, tau: f64, d: &mut [f64]) {
    if tau == 0.0 {
        return;
    }
    let (left, right) = a.split_at_mut((k + 1) * n);
    let v = &left[k * n + k + 1..k * n + n];
    for j in 0..n - k - 1 {
        let col = &mut right[j * n + k..j * n + n];
        let s = (col[0] + dot(&col[1..], v)) * tau;
        col[0] -= s;
        for (ci, vi) in col[1..].iter_mut().zip(v) {
            *ci -= s * vi;
        }
    }
    let mut s = d[k];
    for (di, vi) in d[k + 1..n].iter().zip(v) {
        s += di * vi;
    }
    s *= tau;
    d[k] -= s;
    for (di, vi) in d[k + 1..n].iter_mut().zip(v) {
        *di -= s * vi;
    }
}

/// The RZ step and the solve of a pivoted QR with rank `rank` held in the
/// column-major `a`, right-hand side `w.d`, permutation `w.perm`.
fn rz_and_solve(w: &mut DenseWork, n: usize, rank: usize, x: &mut [f64]) {
    let DenseWork {
        a,
        d,
        y,
        ztau,
        perm,
        ..
    } = w;
    let a = &mut a[..n * n];
    let k = rank;
    // Fold T₁₂ into T₁₁ row by row from the bottom: reflector on columns
    // {i} ∪ {k..n} of row i, applied to the rows above.
    for i in (0..k).rev() {
        if k == n {
            break;
        }
        let (beta, tau) = reflector_strided(a[i * n + i], a, k * n + i, n, n - k);
        a[i * n + i] = beta;
        ztau[i] = tau;
        if tau == 0.0 {
            continue;
        }
        for l in 0..i {
            let mut s = a[i * n + l];
            for j in 0..n - k {
                s += a[(k + j) * n + l] * a[(k + j) * n + i];
            }
            s *= tau;
            a[i * n + l] -= s;
            for j in 0..n - k {
                let v = a[(k + j) * n + i];
                a[(k + j) * n + l] -= s * v;
            }
        }
    }
    // Back substitution with T̃₁₁ (column-major, upper).
    let y = &mut y[..n];
    y.fill(0.0);
    for i in (0..k).rev() {
        let mut s = d[i];
        for j in i + 1..k {
            s -= a[j * n + i] * y[j];
        }
        y[i] = s / a[i * n + i];
    }
    // y ← Z y = H_{k−1} ⋯ H_0 y.
    if k < n {
        for i in 0..k {
            let tau = ztau[i];
            if tau == 0.0 {
                continue;
            }
            let mut s = y[i];
            for j in 0..n - k {
                s += a[(k + j) * n + i] * y[k + j];
            }
            s *= tau;
            y[i] -= s;
            for j in 0..n - k {
                y[k + j] -= s * a[(k + j) * n + i];
            }
        }
    }
    for (kk, &p) in perm[..n].iter().enumerate() {
        x[p] = y[kk];
    }
}

/// Damped least squares: `x = (RᵀR + λ²I)⁻¹ Rᵀ c`, the minimiser of
/// `‖R x − c‖² + λ²‖x‖²`, by Givens rotations of the stacked `[R; λI]`
/// (never forms `RᵀR`). `lambda` must be positive.
pub(crate) fn damped_solve(
    r: &[f64],
    n: usize,
    c: &[f64],
    lambda: f64,
    w: &mut DenseWork,
    x: &mut [f64],
) {
    let a = &mut w.a[..n * n];
    a.copy_from_slice(&r[..n * n]);
    let g = &mut w.d[..n];
    g.copy_from_slice(&c[..n]);
    let row = &mut w.y[..n];
    for j in 0..n {
        row.fill(0.0);
        row[j] = lambda;
        let mut e = 0.0;
        for k in j..n {
            let dk = row[k];
            if dk == 0.0 {
                continue;
            }
            let akk = a[k * n + k];
            let h = akk.hypot(dk);
            let (cs, sn) = (akk / h, dk / h);
            for l in k..n {
                let (p, q) = (a[k * n + l], row[l]);
                a[k * n + l] = cs * p + sn * q;
                row[l] = cs * q - sn * p;
            }
            let (p, q) = (g[k], e);
            g[k] = cs * p + sn * q;
            e = cs * q - sn * p;
        }
    }
    back_substitute(a, n, g, x);
}

/// Where [`retriangularize`] writes: the free columns' indices and the
/// reduced triangle with its right-hand side.
pub(crate) struct Reduced<'a> {
    pub(crate) free: &'a mut [usize],
    pub(crate) r: &'a mut [f64],
    pub(crate) c: &'a mut [f64],
}

/// Removes the columns of the upper-triangular `r0` (`n × n`) whose
/// `fixed[j]` is `Some(value)`, moving `value · r0[:, j]` to the right-hand
/// side, and re-triangularises what is left with Householder reflections
/// that exploit the staircase shape. Writes the `m × m` result (row-major,
/// stride `m`, `m` = number of free columns) and returns `m`.
pub(crate) fn retriangularize(
    r0: &[f64],
    c0: &[f64],
    n: usize,
    fixed: &[Option<f64>],
    w: &mut DenseWork,
    out: Reduced<'_>,
) -> usize {
    let Reduced {
        free,
        r: out_r,
        c: out_c,
    } = out;
    let g = &mut w.d[..n];
    g.copy_from_slice(&c0[..n]);
    let mut m = 0;
    for (j, f) in fixed[..n].iter().enumerate() {
        match f {
            Some(v) => {
                for i in 0..=j {
                    g[i] -= r0[i * n + j] * v;
                }
            }
            None => {
                free[m] = j;
                m += 1;
            }
        }
    }
    // Column-major n × m copy of the free columns.
    let a = &mut w.a[..n * m];
    for (jj, &o) in free[..m].iter().enumerate() {
        for i in 0..n {
            a[jj * n + i] = if i <= o { r0[i * n + o] } else { 0.0 };
        }
    }
    for jj in 0..m {
        // Column jj is nonzero in rows ..= free[jj] only.
        let last = free[jj];
        let (head, tail) = a.split_at_mut(jj * n + jj + 1);
        let (beta, tau) = reflector(head[jj * n + jj], &mut tail[..last - jj]);
        head[jj * n + jj] = beta;
        if tau == 0.0 {
            continue;
        }
        let (left, right) = a.split_at_mut((jj + 1) * n);
        let v = &left[jj * n + jj + 1..jj * n + last + 1];
        for k in 0..m - jj - 1 {
            let col = &mut right[k * n + jj..k * n + last + 1];
            let mut s = col[0];
            for (ci, vi) in col[1..].iter().zip(v) {
                s += ci * vi;
            }
            s *= tau;
            col[0] -= s;
            for (ci, vi) in col[1..].iter_mut().zip(v) {
                *ci -= s * vi;
            }
        }
        let gg = &mut g[jj..=last];
        let mut s = gg[0];
        for (gi, vi) in gg[1..].iter().zip(v) {
            s += gi * vi;
        }
        s *= tau;
        gg[0] -= s;
        for (gi, vi) in gg[1..].iter_mut().zip(v) {
            *gi -= s * vi;
        }
    }
    for i in 0..m {
        for j in 0..m {
            out_r[i * m + j] = if j >= i { a[j * n + i] } else { 0.0 };
        }
        out_c[i] = g[i];
    }
    m
}

/// Householder QR in place of a small column-major `rows × cols` matrix
/// whose last column is a right-hand side: the first `min(rows, cols − 1)`
/// columns are triangularised (the right-hand side transformed alongside),
/// leaving `R` and `Qᵀb` in the top rows. The per-link reduction's dense
/// reference (the cycle uses the sparse one, `crate::reduce`).
#[cfg(test)]
pub(crate) fn qr_in_place(a: &mut [f64], rows: usize, cols: usize) {
    let k_end = rows.min(cols - 1);
    for k in 0..k_end {
        let (head, tail) = a.split_at_mut(k * rows + k + 1);
        let (beta, tau) = reflector(head[k * rows + k], &mut tail[..rows - k - 1]);
        head[k * rows + k] = beta;
        if tau == 0.0 {
            continue;
        }
        let (left, right) = a.split_at_mut((k + 1) * rows);
        let v = &left[k * rows + k + 1..k * rows + rows];
        for j in 0..cols - k - 1 {
            let col = &mut right[j * rows + k..j * rows + rows];
            let s = (col[0] + dot(&col[1..], v)) * tau;
            col[0] -= s;
            for (ci, vi) in col[1..].iter_mut().zip(v) {
                *ci -= s * vi;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    fn pinv_solve(r: &[f64], n: usize, c: &[f64], tol: f64) -> DVector<f64> {
        let a = DMatrix::from_row_slice(n, n, r);
        let svd = a.svd(true, true);
        let smax = svd.singular_values.max();
        let u = svd.u.unwrap();
        let vt = svd.v_t.unwrap();
        let b = DVector::from_column_slice(c);
        let mut x = DVector::zeros(n);
        for k in 0..n {
            let s = svd.singular_values[k];
            if s > tol * smax {
                x += vt.row(k).transpose() * (u.column(k).dot(&b) / s);
            }
        }
        x
    }

    /// A deterministic pseudo-random upper triangle with chosen zero rows
    /// folded in (rank-deficient), via a simple LCG.
    fn triangle(n: usize, seed: u64, dep: bool) -> Vec<f64> {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut r = vec![0.0; n * n];
        for i in 0..n {
            for j in i..n {
                r[i * n + j] = next();
            }
        }
        if dep && n > 2 {
            // Column 1 := 2 * column 0 (rank n-1), row 1 then has r11 = 0.
            for i in 0..n {
                r[i * n + 1] = 2.0 * r[i * n];
            }
        }
        r
    }

    #[test]
    fn cod_matches_svd_on_triangles() {
        for seed in 0..50u64 {
            for &n in &[1usize, 2, 3, 5, 8] {
                for dep in [false, true] {
                    let r = triangle(n, seed, dep);
                    let c: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
                    let mut w = DenseWork::new(n);
                    let mut x = vec![0.0; n];
                    cod_solve(&r, n, &c, 1e-10, &mut w, &mut x);
                    let xr = pinv_solve(&r, n, &c, 1e-10);
                    let err = (DVector::from_column_slice(&x) - &xr).norm() / xr.norm().max(1e-12);
                    assert!(err < 1e-9, "n {n} seed {seed} dep {dep}: err {err}");
                }
            }
        }
    }

    #[test]
    fn retriangularize_keeps_the_free_least_squares() {
        let n = 6;
        let r = triangle(n, 7, false);
        let c: Vec<f64> = (0..n).map(|i| i as f64 - 2.0).collect();
        let fixed = [None, Some(0.5), None, None, Some(-1.0), None];
        let mut w = DenseWork::new(n);
        let (mut free, mut rf, mut cf) = (vec![0; n], vec![0.0; n * n], vec![0.0; n]);
        let out = Reduced {
            free: &mut free,
            r: &mut rf,
            c: &mut cf,
        };
        let m = retriangularize(&r, &c, n, &fixed, &mut w, out);
        assert_eq!(m, 4);
        let mut xf = vec![0.0; m];
        back_substitute(&rf, m, &cf, &mut xf);
        // Reference: least squares of the free columns against c - fixed part.
        let a = DMatrix::from_row_slice(n, n, &r);
        let mut b = DVector::from_column_slice(&c);
        b -= a.column(1) * 0.5 + a.column(4) * -1.0;
        let sub = a.select_columns(&[0, 2, 3, 5]);
        let xr = (sub.transpose() * &sub)
            .lu()
            .solve(&(sub.transpose() * b))
            .unwrap();
        for k in 0..m {
            assert!((xf[k] - xr[k]).abs() < 1e-10, "{k}: {} vs {}", xf[k], xr[k]);
        }
    }
}
