//! The FMU-state deserialiser (`src/instance/serialized.rs`) on arbitrary bytes.
//!
//! Each input is tried three ways: as it is (nearly always refused at the header or the
//! checksum); as a payload under a valid header and CRC-32; and as edits (byte flips, a
//! truncation) of a real state of one of the four algorithms, resealed — the last two reach
//! the payload checks, the rebuild of the pipeline and the state reader. Oracles: no panic;
//! a state that is accepted re-encodes to the same bytes, and can be set into an instance
//! and stepped.
#![no_main]

use libfuzzer_sys::fuzz_target;
use motion_cueing::fmi2::instance::{Instance, Status};
use motion_cueing::fmi2::serialized::{MAGIC, VERSION, crc32, decode, encode, guid_hash};
use motion_cueing::variables::{GUID, integer};
use std::sync::OnceLock;

/// Real serialised states: each algorithm after some steps, one in initialisation mode.
fn real_states() -> &'static [Vec<u8>] {
    static STATES: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    STATES.get_or_init(|| {
        let mut out = Vec::new();
        for algorithm in [1, 2, 3, 4, 0] {
            let mut i = Instance::new("seed", true, GUID, false, Box::new(|_, _, _| {})).unwrap();
            i.setup_experiment(None, 0.0, Some(100.0));
            i.enter_initialization_mode();
            if algorithm > 0 {
                i.set_integer(&[integer::ALGORITHM], &[algorithm]);
                i.set_real(&[0, 4], &[2.0, 0.3]);
                assert_eq!(i.exit_initialization_mode(), Status::Ok);
                for k in 0..50 {
                    i.do_step(k as f64 * 1e-2, 1e-2);
                }
            }
            let id = i.get_fmu_state(0).unwrap();
            let mut b = vec![0; i.serialized_fmu_state_size(id).unwrap()];
            assert_eq!(i.serialize_fmu_state(id, &mut b), Status::Ok);
            out.push(b);
        }
        out
    })
}

/// `data` as edits of a real state: byte 0 picks the state, then (offset, offset, xor)
/// triples flip bytes (xor 0 truncates there); the length and checksum are made valid.
fn edited(data: &[u8]) -> Option<Vec<u8>> {
    let states = real_states();
    let mut b = states
        .get(usize::from(*data.first()?) % states.len())?
        .clone();
    for e in data[1..].chunks_exact(3) {
        let at = (usize::from(e[0]) << 8 | usize::from(e[1])) % b.len();
        if e[2] == 0 {
            b.truncate(at.max(32));
        } else if at >= 28 && at + 4 < b.len() {
            b[at] ^= e[2];
        }
    }
    let n = (b.len() - 32) as u64;
    b[20..28].copy_from_slice(&n.to_le_bytes());
    let body = b.len() - 4;
    let crc = crc32(&b[..body]);
    b[body..].copy_from_slice(&crc.to_le_bytes());
    Some(b)
}

fn sealed(payload: &[u8]) -> Vec<u8> {
    let mut b = Vec::with_capacity(payload.len() + 32);
    b.extend_from_slice(&MAGIC);
    b.extend_from_slice(&VERSION.to_le_bytes());
    b.extend_from_slice(&guid_hash().to_le_bytes());
    b.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    b.extend_from_slice(payload);
    let crc = crc32(&b);
    b.extend_from_slice(&crc.to_le_bytes());
    b
}

fn check(bytes: &[u8]) {
    let Ok(mut state) = decode(bytes) else {
        return;
    };
    assert_eq!(
        encode(&mut state),
        bytes,
        "an accepted state has one encoding"
    );
    let mut inst = Instance::new("fuzz", true, GUID, false, Box::new(|_, _, _| {})).unwrap();
    let id = inst
        .deserialize_fmu_state(0, bytes)
        .expect("decoded once, decodes again");
    assert_eq!(inst.set_fmu_state(id), Status::Ok);
    let t = inst.last_successful_time();
    for k in 0..3 {
        // Allowed or not (the state may not be stepComplete), it must not panic.
        let _ = inst.do_step(t + k as f64 * 1e-3, 1e-3);
    }
}

fuzz_target!(|data: &[u8]| {
    check(data);
    check(&sealed(data));
    if let Some(b) = edited(data) {
        check(&b);
    }
});
