//! Replays the fuzz corpora in fuzz/corpus/<target>/ on stable, through the
//! same harness the libFuzzer targets run (tests/fuzz_harness), with the
//! C logger of tests/c/fuzz_logger.c. Every input that once crashed a
//! target is in its corpus; the named tests below pin those found by
//! fuzzing (docs/fuzzing.md).

use crate::fuzz_harness;

use libloading::Library;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// Compiles and loads the fuzz logger once; hands it to the harness.
fn setup() {
    static LIB: OnceLock<Library> = OnceLock::new();
    let lib = LIB.get_or_init(|| {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/fuzz_logger.c");
        let out = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("libfuzz_logger-{}.so", std::process::id()));
        let status = Command::new("gcc")
            .args(["-shared", "-fPIC", "-O1", "-o"])
            .arg(&out)
            .arg(&src)
            .status()
            .expect("gcc must be installed to build the fuzz logger");
        assert!(status.success(), "gcc failed on {}", src.display());
        // SAFETY: a plain C library without initializers.
        unsafe { Library::new(&out) }.expect("load the fuzz logger")
    });
    // SAFETY: fuzz_logger has the fmi2CallbackLogger signature.
    let logger = unsafe { lib.get::<fmi_sys::fmi2::fmi2CallbackLogger>(b"fuzz_logger\0") }
        .expect("fuzz_logger symbol");
    fuzz_harness::install_logger(*logger);
}

fn corpus(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no corpus in {}", dir.display());
    files
}

fn replay(target: &str, run: fn(&[u8])) {
    setup();
    for file in corpus(target) {
        let data = std::fs::read(&file).expect("read a corpus file");
        let result = std::panic::catch_unwind(|| run(&data));
        assert!(result.is_ok(), "{target}: {} fails", file.display());
    }
}

#[test]
fn call_sequence_corpus() {
    replay("call_sequence", fuzz_harness::calls::run);
}

#[test]
fn call_sequence3_corpus() {
    replay("call_sequence3", fuzz_harness::calls3::run);
}

#[test]
fn deserialize_state_corpus() {
    replay("deserialize_state", fuzz_harness::state_bytes::run);
}

#[test]
fn machine_toml_corpus() {
    replay("machine_toml", fuzz_harness::machine_text::run);
    fuzz_harness::machine_text::cleanup();
}

/// Edits of the end of the payload of preset `p`'s stepped state (base 2):
/// the core's snapshot ends the payload (inline, src/simulation/snapshot.rs),
/// and ends with the spans' slack and supercritical flags (u64 count + one
/// byte each), the end code and roll (u64 each), then the line's modes
/// (u64 count + a byte per dancer, none here; u64 count + a byte per span;
/// u64 count + a byte per traction roll, none here; u64 count + a byte per
/// braked roll, none here) and the line switches'
/// sides (u64 count, none here). `edits` gets the
/// offset of the supercritical count and the number of spans; the header's
/// payload length and checksum are made to match by the harness.
fn snapshot_tail_input(
    p: u8,
    edits: impl Fn(u32, u32) -> Vec<fuzz_harness::state_bytes::Edit>,
) -> fuzz_harness::state_bytes::Input {
    use fuzz_harness::state_bytes::{payload_len, Input, Mode};
    let spans = [1u32, 2, 4][usize::from(p)];
    let len = payload_len(usize::from(p), 2).expect("payload found");
    let modes = 8 + (8 + spans) + 8 + 8 + 8;
    let count_at = len as u32 - modes - 16 - spans - 8;
    Input {
        preset: p,
        base: 2,
        mode: Mode::Payload(edits(count_at, spans)),
    }
}

/// A crafted state (valid checksum) whose core snapshot has one
/// supercritical flag fewer than spans: fmi2SetFMUstate must refuse it
/// with fmi2Error. Found by reading the snapshot codec while the fuzzer ran
/// (the fuzzer needs three matching edits): it was accepted, and the next
/// fmi2DoStep indexed past the flags: a caught panic, fmi2Fatal.
#[test]
fn crafted_state_with_short_span_flags_is_refused() {
    use fuzz_harness::state_bytes::Edit;
    setup();
    for p in 0..3u8 {
        let input = snapshot_tail_input(p, |at, spans| {
            vec![
                Edit::Word {
                    at,
                    x: u64::from(spans - 1),
                },
                Edit::Delete { at: at + 8, n: 1 },
            ]
        });
        let status = fuzz_harness::state_bytes::set_status(&input);
        assert_eq!(status, Some(fuzz_harness::ERROR), "preset {p}");
        fuzz_harness::state_bytes::run_input(&input);
    }
}

/// The same with one disturbance rate fewer than spans in the snapshot's
/// inputs (before the flags: count, 8 bytes each, then v_ref's rate, then
/// the loads, count and 8 bytes per roll): it
/// was accepted (no step reads it: fmi2DoStep replaces the core's inputs
/// first), now refused like every other inconsistent length.
#[test]
fn crafted_state_with_short_input_vectors_is_refused() {
    use fuzz_harness::state_bytes::Edit;
    setup();
    for p in 0..3u8 {
        let input = snapshot_tail_input(p, |flags_at, spans| {
            // Back over the slack flags (count + spans), the loads (count
            // + one per roll: spans + 1), v_ref's rate and the disturbance
            // rates to their count.
            let rolls = spans + 1;
            let at = flags_at - spans - 8 - (8 + 8 * rolls) - 8 - 8 * spans - 8;
            vec![
                Edit::Word {
                    at,
                    x: u64::from(spans - 1),
                },
                Edit::Delete { at: at + 8, n: 8 },
            ]
        });
        let status = fuzz_harness::state_bytes::set_status(&input);
        assert_eq!(status, Some(fuzz_harness::ERROR), "preset {p}");
        fuzz_harness::state_bytes::run_input(&input);
    }
}
