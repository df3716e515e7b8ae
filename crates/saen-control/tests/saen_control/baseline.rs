//! The textbook baseline of `saen bench control --baseline` solves the same
//! problem as the controller (so the benchmark compares like with like, and
//! the baseline is a real one): issue 14.

use nalgebra::DVector;
use saen_control::baseline::Textbook;
use saen_control::workload::control_workload;

use crate::common::{rel_err, robot};

#[test]
fn issue_14_textbook_baseline_agrees_with_the_controller() {
    let robot = robot("left-hand-arm");
    for n in [1, 10, 50, 100] {
        let mut w = control_workload(&robot, n).unwrap();
        let r = w.controller.cycle(&w.q, w.forces.as_slice()).unwrap();
        assert_eq!(r.saturated, 0, "N = {n}: the workload saturates no joint");
        let (x, e) = (DVector::from_column_slice(&r.qdot), r.error.total);
        let mut base = Textbook::new(&w.controller);
        let xb = DVector::from_column_slice(base.cycle(&w.q, w.forces.as_slice()).unwrap());
        assert!(x.norm() > 1e-3, "N = {n}: a non-trivial command");
        let err = rel_err(&xb, &x, 1e-12);
        assert!(err < 1e-7, "N = {n}: θ̇ differs by {err:e}");
        assert!(
            (base.error() - e).abs() <= 1e-7 * e.max(1e-12),
            "N = {n}: E {} vs {e}",
            base.error()
        );
    }
}

#[test]
fn issue_14_baseline_follows_a_changed_reference() {
    // A baseline that ignored its inputs would still agree on one state.
    let robot = robot("left-hand-arm");
    let mut w = control_workload(&robot, 10).unwrap();
    let mut base = Textbook::new(&w.controller);
    let before = base.cycle(&w.q, w.forces.as_slice()).unwrap().to_vec();
    let forces: Vec<f64> = w.forces.iter().map(|f| f + 0.3).collect();
    let after = base.cycle(&w.q, forces.as_slice()).unwrap().to_vec();
    let r = w.controller.cycle(&w.q, forces.as_slice()).unwrap();
    let (x, xb) = (
        DVector::from_column_slice(&r.qdot),
        DVector::from_vec(after.clone()),
    );
    assert!(rel_err(&xb, &x, 1e-12) < 1e-7);
    assert!(rel_err(&DVector::from_vec(before), &xb, 1e-12) > 1e-6);
}
