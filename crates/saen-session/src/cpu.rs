//! CPU time of the thread that runs the loop. On a machine shared with other
//! work the wall clock says how busy the machine was; the thread's CPU time
//! says what the run itself cost (simulation, control, touch, recording on
//! that thread), which is what "× real time on one core" means.

/// CPU time this thread has used so far (s), where the platform says.
pub(crate) fn thread_cpu_s() -> Option<f64> {
    #[cfg(unix)]
    {
        use nix::time::{ClockId, clock_gettime};
        let t = clock_gettime(ClockId::CLOCK_THREAD_CPUTIME_ID).ok()?;
        #[allow(clippy::cast_precision_loss)]
        Some(t.tv_sec() as f64 + t.tv_nsec() as f64 * 1e-9)
    }
    #[cfg(not(unix))]
    {
        None
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn cpu_time_grows_with_work() {
        let Some(a) = super::thread_cpu_s() else {
            return;
        };
        let mut x = 0u64;
        for i in 0..20_000_000u64 {
            x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(i));
        }
        let b = super::thread_cpu_s().unwrap();
        assert!(b > a, "{a} → {b} ({x})");
    }
}
