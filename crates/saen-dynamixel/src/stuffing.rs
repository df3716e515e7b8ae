//! Repairing status parameters that `dynamixel2` 0.9 left byte-stuffed.
//!
//! Protocol 2.0 inserts an `FD` after every `FF FF FD` in a packet's parameters. The
//! de-stuffing in `dynamixel2` 0.9.1 (`bytestuff::unstuff_inplace`) restarts its pattern
//! match on a third `FF` instead of keeping the two it has seen, so a stuffed `FF FF FF FD FD`
//! keeps its extra `FD`. Servos stuff correctly, and the 10-byte sync read of current,
//! velocity and position meets that pattern whenever a servo turns slowly backwards
//! (velocity bytes `xx FF FF FF`) at a raw position whose low byte is `FD` — one position in
//! 256 (found on the LEAP hand's emulated sideways joints resting at raw 2045). Without this
//! repair every such reply counts as corrupted and the watchdog trips the run.
//!
//! [`repair`] finds the data that, stuffed as a servo does and de-stuffed the way
//! `dynamixel2` does, gives exactly what `dynamixel2` handed out, and accepts it only if it
//! is the one such data: the repair cannot turn a corrupted packet into plausible data.
//! Fixed-size buffers, no allocation.

/// The largest parameter field repaired (bytes).
pub const MAX: usize = 32;

/// Correct stuffing of `data` into `out`; `None` if it does not fit.
fn stuff(data: &[u8], out: &mut [u8; MAX]) -> Option<usize> {
    let mut n = 0;
    for &b in data {
        *out.get_mut(n)? = b;
        n += 1;
        if n >= 3 && out[n - 3..n] == [0xFF, 0xFF, 0xFD] {
            *out.get_mut(n)? = 0xFD;
            n += 1;
        }
    }
    Some(n)
}

/// `dynamixel2` 0.9.1's de-stuffing (its state machine, reproduced to check a repair).
fn unstuff_as_dynamixel2(data: &mut [u8]) -> usize {
    const PATTERN: [u8; 4] = [0xFF, 0xFF, 0xFD, 0xFD];
    let (mut deleted, mut state) = (0, 0);
    for i in 0..data.len() {
        state = if data[i] == PATTERN[state] {
            state + 1
        } else {
            0
        };
        if state == 4 {
            state = 0;
            deleted += 1;
        } else if deleted > 0 {
            data[i - deleted] = data[i];
        }
    }
    data.len() - deleted
}

/// Whether `data`, stuffed by a servo and de-stuffed by `dynamixel2`, arrives as `params`.
fn arrives_as(data: &[u8], params: &[u8]) -> bool {
    let mut again = [0u8; MAX];
    let Some(m) = stuff(data, &mut again) else {
        return false;
    };
    let k = unstuff_as_dynamixel2(&mut again[..m]);
    again[..k] == *params
}

/// The most stuffing bytes `dynamixel2` may have missed in one repaired reply.
const MAX_MISSED: usize = 3;

/// The parameters `params` (as `dynamixel2` de-stuffed them) should have been `out.len()`
/// bytes: finds the data that arrives as `params` when `params.len() − out.len()` of its
/// `FD` bytes are dropped, fills `out` and returns `true` if exactly one such data exists
/// (an ambiguous or impossible reply stays unrepaired: it counts as corrupted).
pub fn repair(params: &[u8], out: &mut [u8]) -> bool {
    let Some(extra) = params.len().checked_sub(out.len()) else {
        return false;
    };
    if extra == 0 || extra > MAX_MISSED || params.len() > MAX {
        return false;
    }
    let mut fds = [0usize; MAX];
    let mut nfd = 0;
    for (i, _) in params.iter().enumerate().filter(|(_, b)| **b == 0xFD) {
        fds[nfd] = i;
        nfd += 1;
    }
    if nfd < extra {
        return false;
    }
    // Every choice of `extra` FD positions to drop, in lexicographic order.
    let mut pick = [0usize; MAX_MISSED];
    for (k, p) in pick.iter_mut().enumerate().take(extra) {
        *p = k;
    }
    let (mut found, mut candidate) = (false, [0u8; MAX]);
    loop {
        let mut n = 0;
        for (i, &b) in params.iter().enumerate() {
            if !pick[..extra].iter().any(|&k| fds[k] == i) {
                candidate[n] = b;
                n += 1;
            }
        }
        if arrives_as(&candidate[..n], params) {
            if found && out[..] != candidate[..n] {
                return false;
            }
            out.copy_from_slice(&candidate[..n]);
            found = true;
        }
        // Next combination.
        let mut j = extra;
        while j > 0 && pick[j - 1] == nfd - extra + j - 1 {
            j -= 1;
        }
        if j == 0 {
            return found;
        }
        pick[j - 1] += 1;
        for k in j..extra {
            pick[k] = pick[k - 1] + 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn as_dynamixel2_receives(data: &[u8]) -> Vec<u8> {
        let mut s = [0u8; MAX];
        let m = stuff(data, &mut s).unwrap();
        let k = unstuff_as_dynamixel2(&mut s[..m]);
        s[..k].to_vec()
    }

    #[test]
    fn issue_11_a_slow_backward_turn_at_raw_fd_is_repaired() {
        // current -1, velocity -3, position 0x07FD (2045): what the emulator sent.
        let data = [0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFF, 0xFD, 0x07, 0x00, 0x00];
        let got = as_dynamixel2_receives(&data);
        assert_eq!(got.len(), 11, "dynamixel2 0.9.1 leaves one stuffing byte");
        let mut out = [0u8; 10];
        assert!(repair(&got, &mut out));
        assert_eq!(out, data);
    }

    #[test]
    fn garbage_is_not_repaired() {
        let mut out = [0u8; 10];
        assert!(!repair(&[0xFF; 11], &mut out));
        assert!(!repair(&[1, 2, 3], &mut out));
        assert!(!repair(&[0u8; 40], &mut out));
    }

    proptest! {
        #[test]
        fn whatever_dynamixel2_makes_of_ten_bytes_is_repaired(
            data in proptest::collection::vec(
                prop_oneof![Just(0xFFu8), Just(0xFDu8), any::<u8>()], 10)
        ) {
            let got = as_dynamixel2_receives(&data);
            let mut out = [0u8; 10];
            if got.len() == 10 {
                prop_assert_eq!(&got, &data);
            } else if repair(&got, &mut out) {
                prop_assert_eq!(&out[..], &data[..]);
            } else {
                // Refused only when another data arrives the same way (ambiguous).
                let mut other = false;
                for i in 0..got.len() {
                    for j in i..got.len() {
                        let d: Vec<u8> = got.iter().enumerate()
                            .filter(|(k, _)| *k != i && (j == i || *k != j))
                            .map(|(_, b)| *b).collect();
                        other |= d.len() == 10 && d != data && arrives_as(&d, &got);
                    }
                }
                prop_assert!(other, "refused an unambiguous reply");
            }
        }
    }
}
