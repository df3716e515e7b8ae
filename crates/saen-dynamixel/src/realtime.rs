//! Real-time settings for the control thread: SCHED_FIFO at a priority and locked memory
//! (`mlockall`), each only when asked for, and an error — never a silent fallback — where
//! the system does not permit it.

use nix::sys::mman::{MlockAllFlags, mlockall};
use thread_priority::unix::{
    RealtimeThreadSchedulePolicy, ThreadSchedulePolicy, set_thread_priority_and_policy,
    thread_native_id,
};
use thread_priority::{ThreadPriority, ThreadPriorityValue};

/// What to ask of the system for the thread that runs the cycle.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RealtimeOptions {
    /// SCHED_FIFO at this priority (1–99), or the normal scheduler.
    pub fifo_priority: Option<u8>,
    /// Lock all current and future memory of the process (no page faults in the cycle).
    pub lock_memory: bool,
}

/// The system refused a real-time setting.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RealtimeError {
    /// A priority outside 1–99.
    #[error("SCHED_FIFO priority {priority} is outside 1..=99")]
    Priority {
        /// What was asked for.
        priority: u8,
    },
    /// SCHED_FIFO was refused.
    #[error(
        "SCHED_FIFO at priority {priority} is not permitted here ({reason}); run with \
         CAP_SYS_NICE or an `rtprio` limit (/etc/security/limits.conf), or leave out --rt-priority"
    )]
    Fifo {
        /// The priority.
        priority: u8,
        /// The system's answer.
        reason: String,
    },
    /// `mlockall` was refused.
    #[error(
        "locking memory is not permitted here ({source}); raise the `memlock` limit \
         (ulimit -l, /etc/security/limits.conf) or run with CAP_IPC_LOCK, or leave out --lock-memory"
    )]
    LockMemory {
        /// The system's answer.
        #[source]
        source: nix::Error,
    },
}

impl RealtimeOptions {
    /// Applies the options to the calling thread (and, for memory, the process); returns
    /// what was set, for the log line.
    pub fn apply(&self) -> Result<String, RealtimeError> {
        let mut done = Vec::new();
        if self.lock_memory {
            mlockall(MlockAllFlags::MCL_CURRENT | MlockAllFlags::MCL_FUTURE)
                .map_err(|source| RealtimeError::LockMemory { source })?;
            done.push("memory locked".to_string());
        }
        if let Some(priority) = self.fifo_priority {
            let value = ThreadPriorityValue::try_from(priority)
                .ok()
                .filter(|_| (1..=99).contains(&priority))
                .ok_or(RealtimeError::Priority { priority })?;
            set_thread_priority_and_policy(
                thread_native_id(),
                ThreadPriority::Crossplatform(value),
                ThreadSchedulePolicy::Realtime(RealtimeThreadSchedulePolicy::Fifo),
            )
            .map_err(|e| RealtimeError::Fifo {
                priority,
                reason: match e {
                    thread_priority::Error::OS(code) => {
                        std::io::Error::from_raw_os_error(code).to_string()
                    }
                    other => format!("{other:?}"),
                },
            })?;
            done.push(format!("SCHED_FIFO priority {priority}"));
        }
        Ok(if done.is_empty() {
            "normal scheduling".to_string()
        } else {
            done.join(", ")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_asked_is_nothing_done_and_a_bad_priority_is_refused() {
        assert_eq!(
            RealtimeOptions::default().apply().unwrap(),
            "normal scheduling"
        );
        let bad = RealtimeOptions {
            fifo_priority: Some(0),
            lock_memory: false,
        };
        assert!(matches!(bad.apply(), Err(RealtimeError::Priority { .. })));
    }
}
