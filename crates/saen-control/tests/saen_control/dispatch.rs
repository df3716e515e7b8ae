//! The cycle's SIMD kernels (picked at run time) and its portable fallback
//! give the same command (issue 14).

use nalgebra::DVector;
use saen_control::workload::control_workload;

use crate::common::{rel_err, robot};

#[test]
fn issue_14_portable_and_dispatched_kernels_agree() {
    for name in ["left-hand-arm", "right-hand"] {
        let robot = robot(name);
        for n in [1, 10, 50, 100] {
            let mut w = control_workload(&robot, n).unwrap();
            let fast = w.controller.cycle(&w.q, w.forces.as_slice()).unwrap().clone();
            w.controller.set_portable(true);
            let portable = w.controller.cycle(&w.q, w.forces.as_slice()).unwrap().clone();
            assert_eq!((fast.rank, fast.method), (portable.rank, portable.method));
            let (a, b) = (DVector::from_vec(fast.qdot), DVector::from_vec(portable.qdot));
            assert!(b.norm() > 0.0);
            assert!(rel_err(&a, &b, 1e-12) < 1e-12, "{name} N = {n}");
            let (ea, eb) = (fast.error.total, portable.error.total);
            assert!((ea - eb).abs() <= 1e-9 * eb.max(1e-12), "{name} N = {n}: E {ea} vs {eb}");
        }
    }
}
