//! The per-link reduction: the weighted rows of all control points on one
//! link, reduced by an orthogonal transform to at most six rows on the link
//! twist `[v_o; ω]` (base frame, at the link origin), before the tree QR.
//!
//! A point `p` at `d` from the link origin contributes the rows `W_p T_p`,
//! `T_p = [[I, −[d]×], [0, I]]`. They are sparse: the linear-x row is
//! `w [1, 0, 0, 0, d_z, −d_y]`, nonzero in column 0 and two angular columns
//! only (y and z alike), and an angular row is a unit row. A dense QR of
//! the stacked `rows × 7` ignores that; this one does not:
//!
//! 1. for each linear axis `a`, the points' `a`-rows (columns `a`, `3 + a₁`,
//!    `3 + a₂` and the target) become one row with pivot `a`, from their
//!    `w²`-weighted means, and their *centred* rows, zero in column `a`
//!    (an isometry, so exact: see [`LinkRows::reduce`]);
//! 2. the angular `a`-rows of all points are unit rows in column `a`: one
//!    reflection folds them into `‖w‖` and `Σ w² v_r / ‖w‖`;
//! 3. the rows left on the three angular columns get a Householder QR into
//!    an upper triangle (column `ω_x`'s reflection skipping the linear-x
//!    rows, which are zero there).
//!
//! All sums come from one pass over the points, and the only dependent
//! square roots and divisions are the three of step 3: the kernels are this
//! short, so latency, not arithmetic, is what they cost.
//!
//! The result is at most six rows `R`, `c` with `RᵀR` and `Rᵀc` those of
//! the stacked rows (so every least-squares solution is the same); where
//! the rows have full rank, `R` is upper triangular (rows sorted by pivot)
//! and equals the dense QR's up to row signs. Every row has at most three
//! nonzero coefficients, which `R J_ℓ` uses too.

use nalgebra::{Vector3, Vector6};

/// One reduced row: coefficients on three link-twist columns and a target.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Row {
    cols: [usize; 3],
    coef: [f64; 3],
    rhs: f64,
}

/// The reduced rows of one link, with their scratch space (sized at set-up).
#[derive(Debug, Clone, Default)]
pub(crate) struct LinkRows {
    rows: [Row; 6],
    m: usize,
    /// The rows left on the angular columns (`[ω_x, ω_y, ω_z, target]`).
    rest: Vec<[f64; 4]>,
}

impl LinkRows {
    /// A workspace for links with up to `points` control points.
    pub(crate) fn new(points: usize) -> Self {
        Self {
            rows: [Row::default(); 6],
            m: 0,
            rest: vec![[0.0; 4]; 3 * points + 3],
        }
    }

    /// Reduces the points' weighted rows (each point: its weights, its
    /// offset `d` from the link origin and `v_r`, base frame). Returns the
    /// number of rows (0 when no weight is positive). Points beyond the
    /// capacity given to [`new`](Self::new) are ignored.
    ///
    /// Linear axis `a`: its rows `w [1, d_{a+2}, −d_{a+1}, v_a]` (on columns
    /// `a`, `3 + a₁`, `3 + a₂`, target; `a₁ = a + 1`, `a₂ = a + 2` mod 3)
    /// are mapped by the isometry `[uᵀ; I − u uᵀ]`, `u = w / ‖w‖`, to one
    /// row `‖w‖ [1, d̄_{a+2}, −d̄_{a+1}, v̄_a]` (means weighted by `w²`) and
    /// the centred rows `w [0, d_{a+2} − d̄_{a+2}, …]`, zero in column `a`.
    /// That keeps `RᵀR` and `Rᵀc` exactly, like a reflection, with all
    /// three axes and the angular sums in one pass and no square root on
    /// the way to the angular QR but its own three.
    pub(crate) fn reduce<'a, I>(&mut self, points: I) -> usize
    where
        I: Iterator<Item = (&'a [f64; 6], &'a Vector3<f64>, &'a Vector6<f64>)> + Clone,
    {
        // Per linear axis Σw², Σw² d_{a+2}, Σw² d_{a+1}, Σw² v_a and the
        // count; per angular axis Σw², Σw² v.
        let (mut lin, mut cnt, mut ang) = ([[0.0; 4]; 3], [0usize; 3], [[0.0; 2]; 3]);
        for (w, d, vr) in points.clone() {
            for a in 0..3 {
                let (a1, a2) = ((a + 1) % 3, (a + 2) % 3);
                let w2 = w[a] * w[a];
                lin[a][0] += w2;
                lin[a][1] += w2 * d[a2];
                lin[a][2] += w2 * d[a1];
                lin[a][3] += w2 * vr[a];
                cnt[a] += usize::from(w[a] > 0.0);
                let w2 = w[3 + a] * w[3 + a];
                ang[a][0] += w2;
                ang[a][1] += w2 * vr[3 + a];
            }
        }
        self.m = 0;
        let mut mean = [[0.0; 3]; 3];
        for a in 0..3 {
            let [s, m2, m1, mv] = lin[a];
            if s > 0.0 {
                let inv = 1.0 / s;
                mean[a] = [m2 * inv, m1 * inv, mv * inv];
                let n = s.sqrt();
                self.rows[self.m] = Row {
                    cols: [a, 3 + (a + 1) % 3, 3 + (a + 2) % 3],
                    coef: [n, n * mean[a][0], -n * mean[a][1]],
                    rhs: n * mean[a][2],
                };
                self.m += 1;
            }
        }
        // The centred rows: those with a nonzero ω_x first (linear y and z,
        // angular x), so that column 0's reflection can leave out the rest.
        let rest = &mut self.rest;
        let mut nr = 0;
        for a in [1, 2] {
            nr += centred_rows(points.clone(), a, cnt[a], &mean[a], &mut rest[nr..]);
        }
        if ang[0][0] > 0.0 {
            rest[nr] = angular_row(0, ang[0]);
            nr += 1;
        }
        let with_x = nr;
        nr += centred_rows(points, 0, cnt[0], &mean[0], &mut rest[nr..]);
        for (a, sums) in ang.iter().enumerate().skip(1) {
            if sums[0] > 0.0 {
                rest[nr] = angular_row(a, *sums);
                nr += 1;
            }
        }
        let t = triangularize(&mut rest[..nr], with_x);
        for r in &rest[..t] {
            self.rows[self.m] = Row {
                cols: [3, 4, 5],
                coef: [r[0], r[1], r[2]],
                rhs: r[3],
            };
            self.m += 1;
        }
        self.m
    }

    /// The rows times the link Jacobian `J_ℓ` (column-major `6 × L`) into
    /// `block`, column-major `m × (L + 1)` with the targets last.
    pub(crate) fn times_jacobian(&self, jac: &[f64], block: &mut [f64]) {
        let m = self.m;
        let l = jac.len() / 6;
        for (k, jk) in jac.chunks_exact(6).enumerate() {
            for (i, r) in self.rows[..m].iter().enumerate() {
                block[k * m + i] = r.coef[0] * jk[r.cols[0]]
                    + r.coef[1] * jk[r.cols[1]]
                    + r.coef[2] * jk[r.cols[2]];
            }
        }
        for (i, r) in self.rows[..m].iter().enumerate() {
            block[l * m + i] = r.rhs;
        }
    }

    /// The rows as a dense `m × 6` matrix (row-major) and the targets.
    #[cfg(test)]
    fn dense(&self) -> (Vec<[f64; 6]>, Vec<f64>) {
        let rows = &self.rows[..self.m];
        let r = rows
            .iter()
            .map(|row| {
                let mut d = [0.0; 6];
                for (c, v) in row.cols.iter().zip(row.coef) {
                    d[*c] += v;
                }
                d
            })
            .collect();
        (r, rows.iter().map(|row| row.rhs).collect())
    }
}

/// Householder QR in place of the rows `a` (three coefficient columns and
/// a target): afterwards the first `min(rows, 3)` rows hold the upper
/// triangle (zeros below its diagonal) and its targets, the rest only
/// residual. Returns that count. Rows from `with_x` on must be zero in
/// column 0: its reflection leaves them out.
fn triangularize(a: &mut [[f64; 4]], with_x: usize) -> usize {
    let n = a.len();
    if n > 1 {
        eliminate::<0>(&mut a[..with_x.min(n)]);
    }
    if n > 2 {
        eliminate::<1>(&mut a[1..]);
    }
    if n > 3 {
        eliminate::<2>(&mut a[2..]);
    }
    n.min(3)
}

/// Column `J` of `a[0]` reflected onto the first row: one pass for `‖x‖²`
/// and the dot products of all later columns, one for the updates. The
/// reflection uses the unnormalised `v = [α − β; x]`, for which `H y = y +
/// v (vᵀy) / (β (α − β))` (as the tree QR does).
#[inline(always)]
fn eliminate<const J: usize>(a: &mut [[f64; 4]]) {
    let Some((top, tail)) = a.split_first_mut() else {
        return;
    };
    let (mut xx, mut s) = (0.0, [0.0; 4]);
    for r in tail.iter() {
        xx += r[J] * r[J];
        for c in J + 1..4 {
            s[c] += r[J] * r[c];
        }
    }
    if xx == 0.0 {
        return;
    }
    let alpha = top[J];
    let beta = -(alpha * alpha + xx).sqrt().copysign(alpha);
    let v0 = alpha - beta;
    let k = 1.0 / (beta * v0);
    for c in J + 1..4 {
        s[c] = (v0 * top[c] + s[c]) * k;
        top[c] += s[c] * v0;
    }
    top[J] = beta;
    for r in tail.iter_mut() {
        let x = r[J];
        for c in J + 1..4 {
            r[c] += s[c] * x;
        }
        r[J] = 0.0;
    }
}

/// The centred rows of linear axis `a` (see [`LinkRows::reduce`]) on the
/// angular columns, into `out`; returns their number. None for fewer than
/// two weighted points: a single centred row is zero.
fn centred_rows<'a, I>(
    points: I,
    a: usize,
    count: usize,
    mean: &[f64; 3],
    out: &mut [[f64; 4]],
) -> usize
where
    I: Iterator<Item = (&'a [f64; 6], &'a Vector3<f64>, &'a Vector6<f64>)>,
{
    if count < 2 {
        return 0;
    }
    let (a1, a2) = ((a + 1) % 3, (a + 2) % 3);
    let [m2, m1, mv] = *mean;
    let mut n = 0;
    for ((w, d, vr), row) in points.filter(|p| p.0[a] > 0.0).zip(out) {
        let wa = w[a];
        *row = [0.0; 4];
        row[a1] = wa * (d[a2] - m2);
        row[a2] = -wa * (d[a1] - m1);
        row[3] = wa * (vr[a] - mv);
        n += 1;
    }
    n
}

/// The angular unit rows of all points on axis `a`, folded by one
/// reflection: `‖w‖` in column `a`, target `Σ w² v / ‖w‖`.
fn angular_row(a: usize, [s, t]: [f64; 2]) -> [f64; 4] {
    let n = s.sqrt();
    let mut row = [0.0; 4];
    (row[a], row[3]) = (n, t / n);
    row
}

/// Floating-point operations of [`LinkRows::reduce`] and
/// [`LinkRows::times_jacobian`] (see `stages` for what counts): the points'
/// weights, `L` chain columns; and the number of rows it gives.
#[cfg(feature = "stages")]
pub(crate) fn reduce_flops<'a>(
    weights: impl Iterator<Item = &'a [f64; 6]> + Clone,
    l: usize,
) -> (f64, usize) {
    let count = |a: usize| weights.clone().filter(|w| w[a] > 0.0).count();
    let centred = |a: usize| if count(a) >= 2 { count(a) } else { 0 };
    // The sums: per point and axis w² and three (linear) or one (angular)
    // products, and their additions.
    let mut f = 36.0 * weights.clone().count() as f64;
    let mut m = 0;
    for a in 0..3 {
        if count(a) > 0 {
            // 1/Σw², three means, √Σw², three coefficients.
            f += 8.0;
            m += 1;
        }
        // Three differences and three products per centred row.
        f += 6.0 * centred(a) as f64;
    }
    let ang = (3..6).filter(|&a| count(a) > 0).count();
    f += 2.0 * ang as f64;
    let with_x = centred(1) + centred(2) + usize::from(count(3) > 0);
    let nr = centred(0) + centred(1) + centred(2) + ang;
    f += eliminate_flops(with_x, 0) + eliminate_flops(nr, 1) + eliminate_flops(nr, 2);
    m += nr.min(3);
    // R J_ℓ: three products and two sums per row and column.
    (f + 5.0 * (m * l) as f64, m)
}

/// [`eliminate`] of column `j` on rows `j..rows` (`rows` counted from the
/// first row of the QR).
#[cfg(feature = "stages")]
fn eliminate_flops(rows: usize, j: usize) -> f64 {
    if rows < j + 2 {
        return 0.0;
    }
    let t = (rows - j - 1) as f64;
    // ‖x‖², β, v₀, 1/(β v₀); per later column the dot, s and the updates.
    2.0 * t + 6.0 + (3 - j) as f64 * (4.0 * t + 5.0)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::lsq::qr_in_place;
    use nalgebra::{DMatrix, DVector, Matrix6, Vector6};
    use proptest::prelude::*;

    /// One point: weights, offset, `v_r`.
    type Point = ([f64; 6], Vector3<f64>, Vector6<f64>);

    /// The stacked rows `W_p T_p` and targets `W_p v_r` (zero weights skipped).
    fn stacked(points: &[Point]) -> (DMatrix<f64>, DVector<f64>) {
        let mut rows: Vec<([f64; 6], f64)> = Vec::new();
        for (w, d, vr) in points {
            for a in 0..6 {
                if w[a] <= 0.0 {
                    continue;
                }
                let mut r = [0.0; 6];
                r[a] = w[a];
                if a < 3 {
                    let (a1, a2) = ((a + 1) % 3, (a + 2) % 3);
                    r[3 + a1] = w[a] * d[a2];
                    r[3 + a2] = -w[a] * d[a1];
                }
                rows.push((r, w[a] * vr[a]));
            }
        }
        let a = DMatrix::from_fn(rows.len(), 6, |i, j| rows[i].0[j]);
        let b = DVector::from_fn(rows.len(), |i, _| rows[i].1);
        (a, b)
    }

    /// The dense reduction this module replaces: a Householder QR of the
    /// stacked `rows × 7`; its first `min(rows, 6)` rows.
    fn dense_reduction(a: &DMatrix<f64>, b: &DVector<f64>) -> (DMatrix<f64>, DVector<f64>) {
        let rows = a.nrows();
        let mut st: Vec<f64> = a.as_slice().to_vec();
        st.extend(b.iter());
        qr_in_place(&mut st, rows, 7);
        let m = rows.min(6);
        let r = DMatrix::from_fn(m, 6, |i, j| if i <= j { st[j * rows + i] } else { 0.0 });
        (r, DVector::from_fn(m, |i, _| st[6 * rows + i]))
    }

    fn sparse_reduction(points: &[Point]) -> (DMatrix<f64>, DVector<f64>) {
        let mut lr = LinkRows::new(points.len());
        let m = lr.reduce(points.iter().map(|(w, d, v)| (w, d, v)));
        let (r, c) = lr.dense();
        assert_eq!((r.len(), c.len()), (m, m));
        (
            DMatrix::from_fn(m, 6, |i, j| r[i][j]),
            DVector::from_column_slice(&c),
        )
    }

    /// Rows scaled to a nonnegative diagonal (the QR's `R` up to row signs).
    fn signed(r: &DMatrix<f64>, c: &DVector<f64>) -> (DMatrix<f64>, DVector<f64>) {
        let (mut r, mut c) = (r.clone(), c.clone());
        for i in 0..r.nrows() {
            if r[(i, i)] < 0.0 {
                r.row_mut(i).neg_mut();
                c[i] = -c[i];
            }
        }
        (r, c)
    }

    fn weight() -> impl Strategy<Value = [f64; 6]> {
        let w = 0.05..3.0f64;
        prop_oneof![
            Just([1.0; 6]),
            Just([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]),
            Just([0.0; 6]),
            proptest::array::uniform6(w.clone()),
            proptest::array::uniform6(prop_oneof![Just(0.0), w]),
        ]
    }

    fn point() -> impl Strategy<Value = Point> {
        let v = proptest::array::uniform6(-1.0..1.0f64);
        (
            weight(),
            proptest::array::uniform3(-0.2..0.2f64),
            any::<bool>(),
            v,
        )
            .prop_map(|(w, d, force, mut v)| {
                if force {
                    // A force point's v_r is along its normal, angular zero.
                    v[3..].fill(0.0);
                }
                (w, Vector3::from(d), Vector6::from(v))
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Issue 14: the sparse reduction is exact. Its `RᵀR`, `Rᵀc` are
        /// the stacked rows' (so every least-squares solution is the same),
        /// and where the dense QR's `R` is unique (full rank) both `R` and
        /// `c` equal it up to row signs.
        #[test]
        fn issue_14_sparse_reduction_equals_the_dense_one(
            points in proptest::collection::vec(point(), 1..=12)
        ) {
            let (a, b) = stacked(&points);
            let (rs, cs) = sparse_reduction(&points);
            prop_assert_eq!(rs.nrows() == 0, a.nrows() == 0);
            // At most six rows (a link with few weighted rows may get more
            // than the dense QR's: k centred rows of one axis have rank k − 1).
            prop_assert!(rs.nrows() <= 6);
            let scale = 1.0 + a.norm_squared() + b.norm_squared();
            let gram = (rs.transpose() * &rs - a.transpose() * &a).abs().max();
            let rhs = (rs.transpose() * &cs - a.transpose() * &b).abs().max();
            prop_assert!(gram < 1e-13 * scale, "RᵀR off by {gram:e}");
            prop_assert!(rhs < 1e-13 * scale, "Rᵀc off by {rhs:e}");
            let ata = Matrix6::from_iterator((a.transpose() * &a).iter().copied());
            let sv = ata.symmetric_eigenvalues();
            let (lo, hi) = (sv.min(), sv.max());
            if a.nrows() >= 6 && lo > 1e-6 * hi {
                let (rd, cd) = dense_reduction(&a, &b);
                let (rd, cd) = signed(&rd, &cd);
                let (rs, cs) = signed(&rs, &cs);
                prop_assert_eq!(rs.nrows(), 6);
                let tol = 1e-9 * (1.0 + rd.abs().max());
                prop_assert!((&rs - &rd).abs().max() < tol, "R:\n{rs}\nvs\n{rd}");
                prop_assert!((&cs - &cd).abs().max() < tol * (1.0 + cd.abs().max()));
            }
        }
    }

    #[test]
    fn no_weight_gives_no_rows() {
        let p: Point = ([0.0; 6], Vector3::new(0.1, 0.0, 0.0), Vector6::zeros());
        assert_eq!(sparse_reduction(&[p, p]).0.nrows(), 0);
    }

    #[test]
    fn times_jacobian_is_r_times_j() {
        let pts: Vec<Point> = (0..3)
            .map(|i| {
                let f = i as f64;
                (
                    [1.0, 0.5 + f, 1.0, 2.0, 0.0, 1.0],
                    Vector3::new(0.1 * f, -0.05, 0.02 + 0.01 * f),
                    Vector6::new(f, 1.0, -1.0, 0.5, 0.2, f),
                )
            })
            .collect();
        let mut lr = LinkRows::new(3);
        let m = lr.reduce(pts.iter().map(|(w, d, v)| (w, d, v)));
        let j = DMatrix::from_fn(6, 4, |i, k| ((i * 7 + k * 3) % 5) as f64 - 2.0);
        let mut block = vec![0.0; m * 5];
        lr.times_jacobian(j.as_slice(), &mut block);
        let (r, c) = lr.dense();
        let r = DMatrix::from_fn(m, 6, |i, k| r[i][k]);
        let want = &r * &j;
        for k in 0..4 {
            for i in 0..m {
                assert!((block[k * m + i] - want[(i, k)]).abs() < 1e-14);
            }
        }
        assert_eq!(&block[4 * m..], &c[..]);
    }
}
