//! The long run of bench/src/bin/soak.rs scaled down (20 s simulated
//! instead of an hour, v_ref's period 20 s instead of 10 min, 1000
//! FMU-state cycles instead of 10 000), through the same driver
//! (`r2r_bench::soak`), same checks but the time per step (speed is
//! measured by the soak program, never asserted in a test): web-length
//! identity within 1e-9 of the web moved, RSS flat. docs/fuzzing.md has
//! the full run's numbers.

use r2r_bench::soak;

use std::sync::Mutex;

/// RSS is per process: the two tests must not run at once.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

#[test]
fn uflex_long_run_holds_identity_and_memory() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let samples = soak::long_run(20.0, 1e-3, 1e-10, 10, 20.0);
    for s in &samples {
        eprintln!("{s:?}");
    }
    let last = samples.last().expect("samples");
    // Measured: 1.3e-13 of the 1.0 m moved (quadrature 2e-19).
    assert!(last.identity < 1e-9, "identity {:e}", last.identity);
    assert!(last.quadrature < 1e-10, "quadrature {:e}", last.quadrature);
    // RSS after the first sample: measured flat (4376 kB throughout, run
    // alone); 1 MB allows for allocator noise.
    let rss0 = samples[0].rss_kb;
    assert!(
        samples.iter().all(|s| s.rss_kb <= rss0 + 1024),
        "RSS grew: {:?}",
        samples.iter().map(|s| s.rss_kb).collect::<Vec<_>>()
    );
}

#[test]
fn fmu_state_cycles_do_not_grow_memory() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rss = soak::state_cycles(1000);
    eprintln!("RSS after each tenth [kB]: {rss:?}");
    // Measured: 4464 -> 4484 kB over the 1000 cycles (the full 10 000 of
    // bench/src/bin/soak.rs: docs/fuzzing.md); 256 kB would be a leak of over
    // 250 bytes a cycle.
    assert!(
        rss.last().copied().unwrap_or(0) <= rss[0] + 256,
        "RSS grew: {rss:?}"
    );
}
