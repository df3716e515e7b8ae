//! The one rotation-matrix check of saen's readers: task files (saen-task)
//! (`rotation = [[…], […], […]]`) and `saen solve` requests
//! (`"rotation": [[…], …]`) accept and refuse the same matrices.

use nalgebra::{Matrix3, Rotation3};

/// Largest `‖MᵀM − I‖` (Frobenius) accepted as orthonormal.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-6;

/// Why a matrix was refused, for both readers' messages.
pub const NOT_A_ROTATION: &str =
    "is not a rotation matrix (orthonormal rows within 1e-6, determinant +1)";

/// Rows of a 3×3 matrix as a rotation, or `None` when it is not one
/// (not finite, not orthonormal within [`ORTHONORMAL_TOLERANCE`], or a
/// reflection: determinant −1). Re-orthonormalised, so that a matrix
/// rounded to a few digits in a file is an exact rotation afterwards.
pub fn from_rows(rows: &[[f64; 3]; 3]) -> Option<Rotation3<f64>> {
    let m = Matrix3::from_fn(|i, j| rows[i][j]);
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    let ortho = (m.transpose() * m - Matrix3::identity()).norm();
    if ortho > ORTHONORMAL_TOLERANCE || m.determinant() <= 0.0 {
        return None;
    }
    Some(Rotation3::from_matrix_eps(
        &m,
        1e-15,
        50,
        Rotation3::identity(),
    ))
}

#[cfg(test)]
mod tests {
    use super::from_rows;

    #[test]
    fn issue_11_one_rotation_check_for_task_files_and_requests() {
        let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(from_rows(&id).is_some());
        let c = std::f64::consts::FRAC_1_SQRT_2;
        // A file's 7-digit rounding of a 45° turn passes and comes out exact.
        let a = (c * 1e7).round() / 1e7;
        let r = from_rows(&[[a, -a, 0.0], [a, a, 0.0], [0.0, 0.0, 1.0]]).unwrap();
        assert!((r.matrix()[(0, 0)] - c).abs() < 1e-12);
        let reflection = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
        assert!(from_rows(&reflection).is_none());
        let singular = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
        assert!(from_rows(&singular).is_none());
        let nan = [[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(from_rows(&nan).is_none());
    }
}
