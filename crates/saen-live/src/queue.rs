//! [`Queue`]: the bounded hand-over between the thread that produces messages (the control
//! loop, or a replay) and the thread that publishes them.
//!
//! Pushing never waits for the publisher: when the queue is full the **oldest** message is
//! overwritten and counted as dropped. Slots keep their byte buffers, and a pop swaps a slot
//! with the caller's, so once every buffer has grown to the largest message nothing allocates.
//! The lock is held only to copy one message in or swap one slot out.

use std::collections::VecDeque;
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::Duration;

/// One queued message.
#[derive(Debug, Default)]
pub(crate) struct Slot {
    /// Topic (one of the record's channels).
    pub(crate) topic: &'static str,
    /// Log time (simulated ns).
    pub(crate) log_time: u64,
    /// The message bytes.
    pub(crate) data: Vec<u8>,
}

struct Ring {
    /// Occupied slots, oldest first.
    full: VecDeque<Slot>,
    /// Empty slots with their buffers, reused by `push`.
    spare: Vec<Slot>,
    capacity: usize,
    pushed: u64,
    dropped: u64,
    closed: bool,
}

/// A bounded, drop-oldest, multi-producer single-consumer message queue.
pub(crate) struct Queue {
    ring: Mutex<Ring>,
    ready: Condvar,
}

/// Counts of a queue.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Counts {
    pub(crate) pushed: u64,
    pub(crate) dropped: u64,
}

impl Queue {
    /// A queue of `capacity` messages (at least 1), with its slots allocated now.
    pub(crate) fn new(capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            ring: Mutex::new(Ring {
                full: VecDeque::with_capacity(capacity),
                spare: (0..capacity).map(|_| Slot::default()).collect(),
                capacity,
                pushed: 0,
                dropped: 0,
                closed: false,
            }),
            ready: Condvar::new(),
        }
    }

    fn lock(&self) -> MutexGuard<'_, Ring> {
        // A panicking publisher must not take the control loop down with it.
        self.ring.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Copies a message in; drops the oldest one when full. Never waits for the consumer.
    pub(crate) fn push(&self, topic: &'static str, log_time: u64, data: &[u8]) {
        let mut ring = self.lock();
        if ring.closed {
            return;
        }
        let mut slot = match ring.spare.pop() {
            Some(s) => s,
            None => {
                ring.dropped += 1;
                ring.full.pop_front().unwrap_or_default()
            }
        };
        slot.topic = topic;
        slot.log_time = log_time;
        slot.data.clear();
        slot.data.extend_from_slice(data);
        ring.full.push_back(slot);
        ring.pushed += 1;
        debug_assert!(ring.full.len() <= ring.capacity);
        drop(ring);
        self.ready.notify_one();
    }

    /// Takes the oldest message into `into` (whose old buffer goes back to the queue), waiting
    /// up to `timeout`. `false` when nothing came in time, or the queue is closed and empty.
    pub(crate) fn pop(&self, into: &mut Slot, timeout: Duration) -> bool {
        let mut ring = self.lock();
        if ring.full.is_empty() && !ring.closed {
            ring = self
                .ready
                .wait_timeout(ring, timeout)
                .map_or_else(|e| e.into_inner().0, |(g, _)| g);
        }
        match ring.full.pop_front() {
            Some(mut slot) => {
                std::mem::swap(&mut slot, into);
                ring.spare.push(slot);
                true
            }
            None => false,
        }
    }

    /// Refuses further pushes and wakes the consumer; what is queued can still be popped.
    pub(crate) fn close(&self) {
        self.lock().closed = true;
        self.ready.notify_all();
    }

    /// Messages waiting.
    pub(crate) fn len(&self) -> usize {
        self.lock().full.len()
    }

    /// Pushed and dropped so far.
    pub(crate) fn counts(&self) -> Counts {
        let ring = self.lock();
        Counts {
            pushed: ring.pushed,
            dropped: ring.dropped,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn full_queue_drops_the_oldest_and_counts_it() {
        let q = Queue::new(3);
        for k in 0..5u64 {
            q.push("/a", k, &[k as u8]);
        }
        assert_eq!(
            q.counts(),
            Counts {
                pushed: 5,
                dropped: 2
            }
        );
        let mut slot = Slot::default();
        let mut got = Vec::new();
        while q.pop(&mut slot, Duration::from_millis(1)) {
            got.push((slot.log_time, slot.data[0]));
        }
        assert_eq!(got, vec![(2, 2), (3, 3), (4, 4)]);
    }

    #[test]
    fn closed_queue_refuses_pushes_but_drains() {
        let q = Queue::new(4);
        q.push("/a", 1, b"x");
        q.close();
        q.push("/a", 2, b"y");
        let mut slot = Slot::default();
        assert!(q.pop(&mut slot, Duration::from_millis(1)));
        assert_eq!(slot.log_time, 1);
        assert!(!q.pop(&mut slot, Duration::from_millis(1)));
        assert_eq!(q.len(), 0);
    }

    #[test]
    fn slots_are_reused_without_growing() {
        let q = Queue::new(2);
        let mut slot = Slot::default();
        for k in 0..100u64 {
            q.push("/a", k, &[0; 64]);
            assert!(q.pop(&mut slot, Duration::from_millis(1)));
        }
        let ring = q.lock();
        assert_eq!(ring.full.len() + ring.spare.len(), 2);
    }
}
