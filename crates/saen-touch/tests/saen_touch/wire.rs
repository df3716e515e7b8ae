//! The taxel-frame wire format: any bytes decode to a frame or an error, never a panic;
//! what is encoded decodes back.

use proptest::prelude::*;
use saen_touch::wire::{HEADER_LEN, MAX_TAXELS, decode, encode};

proptest! {
    #[test]
    fn any_bytes_decode_or_are_refused(bytes in proptest::collection::vec(any::<u8>(), 0..200)) {
        if let Ok(f) = decode(&bytes) {
            prop_assert_eq!(bytes.len(), HEADER_LEN + 4 * f.taxel_count());
            prop_assert!(f.taxel_count() >= 1 && f.taxel_count() <= MAX_TAXELS);
        }
    }

    #[test]
    fn a_valid_header_with_any_tail_is_checked(
        count in 0u16..40, seq: u32, us: u64,
        tail in proptest::collection::vec(any::<u8>(), 0..200),
    ) {
        let mut bytes = b"SKIN\x01\x00".to_vec();
        bytes.extend_from_slice(&count.to_le_bytes());
        bytes.extend_from_slice(&seq.to_le_bytes());
        bytes.extend_from_slice(&us.to_le_bytes());
        bytes.extend_from_slice(&tail);
        let ok = count > 0 && tail.len() == 4 * usize::from(count);
        prop_assert_eq!(decode(&bytes).is_ok(), ok);
    }

    #[test]
    fn frames_round_trip(seq: u32, us: u64, p in proptest::collection::vec(-1e6f32..1e6, 1..50)) {
        let mut out = Vec::new();
        encode(seq, us, &p, &mut out).unwrap();
        let f = decode(&out).unwrap();
        prop_assert_eq!((f.seq, f.sensor_us), (seq, us));
        prop_assert_eq!(f.pressures().collect::<Vec<_>>(), p);
    }
}
