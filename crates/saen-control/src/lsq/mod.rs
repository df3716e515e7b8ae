//! The least-squares engine behind eq. 12: `θ̇ = (JᵀCᵀCJ)⁺ JᵀCᵀC V_r`, i.e.
//! the minimum-norm minimiser of `‖C J θ̇ − C V_r‖` — computed without ever
//! forming `JᵀCᵀCJ` (which would square the condition number).
//!
//! Three stages:
//! 1. [`TreeLeastSquares`]: the weighted rows are folded into a triangular
//!    `R` by Householder reflections restricted to each point's chain (the
//!    tree's sparsity: a fingertip touches its finger and the arm, nothing
//!    else).
//! 2. [`CompactSystem::load`]: the columns that no weighted row touches are
//!    dropped (their velocity is *exactly* zero) and the rest are packed into
//!    a dense `nₐ × nₐ` triangle.
//! 3. [`CompactSystem::solve`]: if a cheap certificate proves `κ₂(R) <
//!    1/τ` the system has full rank and one back substitution gives the
//!    exact solution; otherwise a complete orthogonal decomposition
//!    (column-pivoted QR plus RZ) gives the minimum-norm solution with the
//!    rank decided by `τ`. A damped mode solves `[R; λI]` instead.
//!
//! **Rank tolerance τ** (default `1e-10`): the fast path is taken only when
//! the certificate proves `κ₂ < 1/τ`, i.e. full rank under the SVD rule
//! `σ_min > τ·σ_max`. Otherwise a direction counts as lost when its pivot in
//! the column-pivoted QR falls to `τ` times the largest column norm of `CJ`
//! (LAPACK `xGELSY` style); that decision can differ from an SVD's only for
//! singular values within a small factor of the threshold.

mod dense;
mod house;
mod tree;

pub use tree::{Symbolic, TreeLeastSquares};

#[cfg(test)]
pub(crate) use dense::qr_in_place;

use dense::DenseWork;

/// How eq. 12 is solved.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Solver {
    /// The exact Moore–Penrose solution, with rank tolerance `τ` relative to
    /// the largest column norm of `CJ`.
    Exact {
        /// `τ`, in `[0, 1)`.
        rank_tolerance: f64,
    },
    /// Damped least squares, `(JᵀCᵀCJ + λ²I)⁻¹ JᵀCᵀC V_r`, over the joints
    /// that move some control point (the others stay exactly zero).
    Damped {
        /// `λ > 0`, in the units of `C V_r` per unit joint velocity.
        lambda: f64,
    },
}

impl Solver {
    /// The default rank tolerance.
    pub const DEFAULT_RANK_TOLERANCE: f64 = 1e-10;

    /// Whether the parameters are usable (finite, τ in `[0, 1)`, λ > 0).
    pub fn is_valid(&self) -> bool {
        match *self {
            Solver::Exact { rank_tolerance: t } => t.is_finite() && (0.0..1.0).contains(&t),
            Solver::Damped { lambda } => lambda.is_finite() && lambda > 0.0,
        }
    }

    fn tolerance(&self) -> f64 {
        match *self {
            Solver::Exact { rank_tolerance } => rank_tolerance,
            Solver::Damped { .. } => Self::DEFAULT_RANK_TOLERANCE,
        }
    }
}

impl Default for Solver {
    fn default() -> Self {
        Solver::Exact {
            rank_tolerance: Self::DEFAULT_RANK_TOLERANCE,
        }
    }
}

/// Which kernel produced a solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Certified full rank: one back substitution.
    Triangular,
    /// Complete orthogonal decomposition (rank-deficient or not certified).
    Cod,
    /// Damped least squares.
    Damped,
    /// Nothing to solve (no active column).
    Empty,
}

/// What a solve found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SolveInfo {
    /// Numerical rank of the (free part of the) weighted system.
    pub rank: usize,
    /// The kernel used.
    pub method: Method,
}

/// The compact dense triangle of the active columns, and the solvers on it.
#[derive(Debug, Clone)]
pub struct CompactSystem {
    na: usize,
    fro2: f64,
    active: Vec<usize>,
    r0: Vec<f64>,
    c0: Vec<f64>,
    rf: Vec<f64>,
    cf: Vec<f64>,
    free: Vec<usize>,
    xf: Vec<f64>,
    work: DenseWork,
}

impl CompactSystem {
    /// A workspace for systems of up to `n` columns.
    pub fn new(n: usize) -> Self {
        Self {
            na: 0,
            fro2: 0.0,
            active: vec![0; n],
            r0: vec![0.0; n * n],
            c0: vec![0.0; n],
            rf: vec![0.0; n * n],
            cf: vec![0.0; n],
            free: vec![0; n],
            xf: vec![0.0; n],
            work: DenseWork::new(n),
        }
    }

    /// Packs the columns of `ls` with a nonzero norm; returns their number.
    pub fn load(&mut self, ls: &TreeLeastSquares) -> usize {
        let n = ls.ncols();
        let mut na = 0;
        let mut fro2 = 0.0;
        for (c, &sq) in ls.column_norms_sq().iter().enumerate() {
            if sq > 0.0 {
                self.active[na] = c;
                na += 1;
                fro2 += sq;
            }
        }
        self.na = na;
        // ‖R‖_F = ‖CJ‖_F, slightly enlarged against rounding so that the
        // κ bound stays an upper bound.
        self.fro2 = fro2 * (1.0 + 1e-12);
        let r = ls.r();
        if na == n {
            self.r0[..n * n].copy_from_slice(r);
            self.c0[..n].copy_from_slice(ls.c());
            return na;
        }
        for (i, &ri) in self.active[..na].iter().enumerate() {
            for (j, &rj) in self.active[..na].iter().enumerate() {
                self.r0[i * na + j] = r[ri * n + rj];
            }
            self.c0[i] = ls.c()[ri];
        }
        na
    }

    /// Active columns (indices into the [`TreeLeastSquares`] columns).
    pub fn active(&self) -> &[usize] {
        &self.active[..self.na]
    }

    /// Solves for all active columns; `x[i]` belongs to `active()[i]`.
    pub fn solve(&mut self, solver: &Solver, x: &mut [f64]) -> SolveInfo {
        let na = self.na;
        let fro2 = Some(self.fro2);
        solve_triangle(&self.r0, &self.c0, na, fro2, solver, &mut self.work, x)
    }

    /// Solves with some columns held at given values (`fixed[i] = Some(v)`,
    /// indexed like `active()`): the free columns minimise the remaining
    /// residual. `x` gets every column, the fixed ones set to their value.
    pub fn solve_fixed(
        &mut self,
        solver: &Solver,
        fixed: &[Option<f64>],
        x: &mut [f64],
    ) -> SolveInfo {
        let na = self.na;
        let m = dense::retriangularize(
            &self.r0,
            &self.c0,
            na,
            fixed,
            &mut self.work,
            dense::Reduced {
                free: &mut self.free,
                r: &mut self.rf,
                c: &mut self.cf,
            },
        );
        let info = solve_triangle(
            &self.rf,
            &self.cf,
            m,
            None,
            solver,
            &mut self.work,
            &mut self.xf,
        );
        for (i, f) in fixed[..na].iter().enumerate() {
            if let Some(v) = f {
                x[i] = *v;
            }
        }
        for (k, &j) in self.free[..m].iter().enumerate() {
            x[j] = self.xf[k];
        }
        info
    }
}

/// The solve of an `n × n` upper triangle with the chosen method.
fn solve_triangle(
    r: &[f64],
    c: &[f64],
    n: usize,
    fro2: Option<f64>,
    solver: &Solver,
    work: &mut DenseWork,
    x: &mut [f64],
) -> SolveInfo {
    if n == 0 {
        return SolveInfo {
            rank: 0,
            method: Method::Empty,
        };
    }
    let tol = solver.tolerance();
    let (y, inv) = work.scratch();
    let certified = dense::kappa_bound(r, n, y, inv, fro2) * tol < 1.0;
    match *solver {
        Solver::Exact { .. } if certified => {
            let (_, inv) = work.scratch();
            dense::back_substitute_inv(r, n, c, inv, x);
            SolveInfo {
                rank: n,
                method: Method::Triangular,
            }
        }
        Solver::Exact { .. } => SolveInfo {
            rank: dense::cod_solve(r, n, c, tol, work, x),
            method: Method::Cod,
        },
        Solver::Damped { lambda } => {
            let rank = if certified {
                n
            } else {
                dense::cod_solve(r, n, c, tol, work, x)
            };
            dense::damped_solve(r, n, c, lambda, work, x);
            SolveInfo {
                rank,
                method: Method::Damped,
            }
        }
    }
}
