//! [`TreeLeastSquares`]: row-block Householder QR of a sparse least-squares
//! problem whose blocks touch *chains* of columns, into a small triangular
//! `R`, without fill outside the chains.
//!
//! Each control point contributes up to six rows that are nonzero only in
//! the columns of the DOFs on its chain (root to link). With columns ordered
//! deepest DOF first (`position = n − 1 − dof`, DOF order being depth-first),
//! the rows of `R` keep the chain pattern: eliminating a point's columns in
//! ascending position only ever mixes rows whose patterns lie inside that
//! point's chain. So adding a point with `L` chain columns costs `O(m L²)`
//! instead of `O(m n²)` and columns that no point touches stay exactly zero.
//!
//! [`Symbolic`] computes, once at set-up, the padded pattern of each block so
//! that this holds for any structure (e.g. a coupled joint whose leader is on
//! another branch); for tree chains it adds nothing.

use super::house::reflector;

/// The reflection taking `[alpha; x]` to `[β; 0]` as `(β, α − β, 1/(β(α − β)))`,
/// or `None` when `x = 0` (nothing to eliminate).
#[inline(always)]
fn house<const M: usize>(alpha: f64, x: &[f64; M]) -> Option<(f64, f64, f64)> {
    let xx = pair_sum::<M>(|i| x[i] * x[i]);
    if xx == 0.0 {
        return None;
    }
    let beta = -(alpha * alpha + xx).sqrt().copysign(alpha);
    let v0 = alpha - beta;
    Some((beta, v0, 1.0 / (beta * v0)))
}

/// `Σ_{i<M} f(i)` summed in pairs (two independent chains), which halves
/// the dependent-add latency of these short sums on the critical path.
#[inline(always)]
fn pair_sum<const M: usize>(f: impl Fn(usize) -> f64) -> f64 {
    let (mut a, mut b) = (0.0, 0.0);
    let mut i = 0;
    while i + 1 < M {
        a += f(i);
        b += f(i + 1);
        i += 2;
    }
    if i < M {
        a += f(i);
    }
    a + b
}

/// Set-up time symbolic factorisation: the structure of each row of `R`
/// after each block, used to close block patterns so that the numeric
/// update is exact.
#[derive(Debug, Clone)]
pub struct Symbolic {
    n: usize,
    rows: Vec<Vec<usize>>,
    mark: Vec<bool>,
}

impl Symbolic {
    /// An empty structure for `n` columns.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            rows: vec![Vec::new(); n],
            mark: vec![false; n],
        }
    }

    /// Registers the next block (columns `cols`, any order, each `< n`) and
    /// returns its closed pattern, ascending: `cols` plus every column that
    /// the rows of `R` it will meet already have. Blocks must then be added
    /// to [`TreeLeastSquares`] in the same order with these patterns.
    pub fn add(&mut self, cols: &[usize]) -> Vec<usize> {
        for &c in cols {
            if c < self.n {
                self.mark[c] = true;
            }
        }
        // Ascending sweep: row c's structure lies in [c, n), so one pass closes.
        for c in 0..self.n {
            if self.mark[c] {
                for k in 0..self.rows[c].len() {
                    let e = self.rows[c][k];
                    self.mark[e] = true;
                }
            }
        }
        let pattern: Vec<usize> = (0..self.n).filter(|&c| self.mark[c]).collect();
        for (i, &c) in pattern.iter().enumerate() {
            self.rows[c] = pattern[i..].to_vec();
            self.mark[c] = false;
        }
        pattern
    }
}

/// The accumulated triangular system of one cycle: `R` (`n × n`, row-major,
/// upper triangular in elimination order) and `c = Qᵀ b`, such that
/// `‖A x − b‖² = ‖R x − c‖² + const` for every `x`. `R` and `c` are exact
/// orthogonal transforms of the weighted rows, so `AᵀA = RᵀR`, `Aᵀb = Rᵀc`,
/// and the minimum-norm least-squares solutions of both coincide.
#[derive(Debug, Clone)]
pub struct TreeLeastSquares {
    n: usize,
    r: Vec<f64>,
    c: Vec<f64>,
    colsq: Vec<f64>,
}

impl TreeLeastSquares {
    /// A workspace for `n` columns.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            r: vec![0.0; n * n],
            c: vec![0.0; n],
            colsq: vec![0.0; n],
        }
    }

    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.n
    }

    /// Starts a new system (zeros `R`, `c` and the column norms).
    pub fn clear(&mut self) {
        self.r.fill(0.0);
        self.c.fill(0.0);
        self.colsq.fill(0.0);
    }

    /// Adds `m` rows. `pattern` (ascending, from [`Symbolic::add`]) names the
    /// columns of `block`, which is column-major `m × (L + 1)` with `L =
    /// pattern.len()` and the right-hand side as its last column. `block` is
    /// consumed (overwritten by the elimination).
    pub fn add_block(&mut self, pattern: &[usize], m: usize, block: &mut [f64]) {
        let l = pattern.len();
        assert!(block.len() >= m * (l + 1), "block too small");
        for (j, &c) in pattern.iter().enumerate() {
            self.colsq[c] += block[j * m..j * m + m].iter().map(|v| v * v).sum::<f64>();
        }
        // One monomorphised kernel per row count, so the row loops unroll.
        match m {
            0 => {}
            1 => self.fold::<1>(pattern, block),
            2 => self.fold::<2>(pattern, block),
            3 => self.fold::<3>(pattern, block),
            4 => self.fold::<4>(pattern, block),
            5 => self.fold::<5>(pattern, block),
            6 => self.fold::<6>(pattern, block),
            _ => self.fold_dyn(pattern, m, block),
        }
    }

    /// Householder-folds an `M`-row block into `R` and `c` (see `add_block`).
    ///
    /// The reflection of column `j` uses the unnormalised vector
    /// `v = [α − β; x]`, for which `H y = y + v (vᵀy) / (β (α − β))`: one
    /// division per column and no scaling pass. Column `j + 1` is updated
    /// first and its reflector computed before the rest of column `j`'s
    /// updates, so that the square root and division overlap them.
    fn fold<const M: usize>(&mut self, pattern: &[usize], block: &mut [f64]) {
        let l = pattern.len();
        if l == 0 {
            return;
        }
        let n = self.n;
        let (cols, rest) = block.split_at_mut(l * M);
        let Ok(rhs) = <&mut [f64; M]>::try_from(&mut rest[..M]) else {
            return;
        };
        let cols: &mut [[f64; M]] = cols.as_chunks_mut::<M>().0;
        let mut cur = house::<M>(self.r[pattern[0] * n + pattern[0]], &cols[0]);
        for j in 0..l {
            let cj = pattern[j];
            let Some((beta, v0, k)) = cur else {
                cur = (j + 1 < l)
                    .then(|| house::<M>(self.r[pattern[j + 1] * n + pattern[j + 1]], &cols[j + 1]))
                    .flatten();
                continue;
            };
            let x = cols[j];
            let (rrow, rnext) = {
                let (a, b) = self.r.split_at_mut((cj + 1) * n);
                (&mut a[cj * n..], b)
            };
            rrow[cj] = beta;
            let apply = |r: &mut f64, col: &mut [f64; M]| {
                let s = (v0 * *r + pair_sum::<M>(|i| x[i] * col[i])) * k;
                *r += s * v0;
                for i in 0..M {
                    col[i] += s * x[i];
                }
            };
            let mut next = None;
            if j + 1 < l {
                let c1 = pattern[j + 1];
                apply(&mut rrow[c1], &mut cols[j + 1]);
                // Row c1 lies below row cj (c1 > cj): its diagonal is untouched.
                next = house::<M>(rnext[(c1 - cj - 1) * n + c1], &cols[j + 1]);
            }
            for (kk, &ck) in pattern.iter().enumerate().skip(j + 2) {
                apply(&mut rrow[ck], &mut cols[kk]);
            }
            apply(&mut self.c[cj], rhs);
            cur = next;
        }
    }

    /// The same fold for any row count (blocks of more than six rows).
    fn fold_dyn(&mut self, pattern: &[usize], m: usize, block: &mut [f64]) {
        let l = pattern.len();
        let n = self.n;
        for j in 0..l {
            let cj = pattern[j];
            let (head, tail) = block.split_at_mut((j + 1) * m);
            let (beta, tau) = reflector(self.r[cj * n + cj], &mut head[j * m..]);
            if tau == 0.0 {
                continue;
            }
            self.r[cj * n + cj] = beta;
            let v = &head[j * m..];
            // Remaining columns, then the right-hand side (the last column).
            for k in 0..l - j {
                let col = &mut tail[k * m..k * m + m];
                let target = if k + j + 1 < l {
                    &mut self.r[cj * n + pattern[j + 1 + k]]
                } else {
                    &mut self.c[cj]
                };
                let mut s = *target;
                for (a, b) in col.iter().zip(v) {
                    s += a * b;
                }
                s *= tau;
                *target -= s;
                for (a, b) in col.iter_mut().zip(v) {
                    *a -= s * b;
                }
            }
        }
    }

    /// Row-major `R` (`n × n`).
    pub fn r(&self) -> &[f64] {
        &self.r
    }

    /// `c = Qᵀ b` (first `n` entries).
    pub fn c(&self) -> &[f64] {
        &self.c
    }

    /// Squared norm of each column of the weighted system; exactly zero for
    /// a column no row touches with a nonzero weight.
    pub fn column_norms_sq(&self) -> &[f64] {
        &self.colsq
    }
}
