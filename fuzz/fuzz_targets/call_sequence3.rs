//! libFuzzer target `call_sequence3`: the FMI 3.0 call sequences of
//! tests/fuzz_harness/calls3.rs.
#![no_main]

#[path = "../../tests/fuzz_harness/mod.rs"]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    harness::calls3::run(data);
});
