//! Long-run check of the FMU through its C ABI (issue 11 item 3; not a
//! test, scripts/soak.sh runs it, docs/fuzzing.md records the results):
//!
//!     cargo run --release -p r2r-bench --bin soak -- [SECONDS] [TOLERANCE] [CYCLES]
//!
//! uflex in speed regulation following a slowly varying `v_ref` (0 to
//! 0.1 m/s and back every 10 min, value and rate given at every point) for
//! SECONDS (default 3600) simulated in 1 ms communication steps with the
//! importer's TOLERANCE (default 1e-10, the web-length test's), sampling
//! RSS, CPU time per step and the MODEL.md §10 web-length identity 60
//! times; then CYCLES (default 10000) get/set/free FMU-state rounds.
//! Exits non-zero when the identity exceeds 1e-9 of the web moved, RSS
//! grows by more than 1 MB after the first sample, or the time per step of
//! the last tenth is above twice that of the first tenth.

use r2r_bench::soak;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: f64| args.get(i).and_then(|a| a.parse().ok()).unwrap_or(default);
    let (seconds, tolerance, cycles) = (arg(0, 3600.0), arg(1, 1e-10), arg(2, 10000.0) as usize);
    println!("uflex, {seconds} s simulated in 1 ms steps, tolerance {tolerance:e}");
    println!("     t [s]   RSS [kB]  CPU us/step  identity/moved  quadrature/moved  moved [m]");
    let wall = std::time::Instant::now();
    let samples = soak::long_run(seconds, 1e-3, tolerance, 60, 600.0);
    for s in &samples {
        println!(
            "{:10.1} {:10} {:12.1} {:15.3e} {:17.3e} {:10.4}",
            s.t, s.rss_kb, s.us_per_step, s.identity, s.quadrature, s.moved
        );
    }
    let mut failed = Vec::new();
    let last = samples.last().expect("samples");
    let rss0 = samples[0].rss_kb;
    let rss_max = samples.iter().map(|s| s.rss_kb).max().unwrap_or(0);
    let tenth = (samples.len() / 10).max(1);
    let mean = |s: &[soak::Sample]| s.iter().map(|x| x.us_per_step).sum::<f64>() / s.len() as f64;
    let (early, late) = (
        mean(&samples[..tenth]),
        mean(&samples[samples.len() - tenth..]),
    );
    println!(
        "identity {:.3e} (quadrature {:.3e}); RSS {rss0} -> {} kB (max {rss_max}); \
         CPU us/step first tenth {early:.1}, last tenth {late:.1}; wall {:.0} s",
        last.identity,
        last.quadrature,
        last.rss_kb,
        wall.elapsed().as_secs_f64()
    );
    if last.identity > 1e-9 {
        failed.push("web-length identity above 1e-9");
    }
    if rss_max > rss0 + 1024 {
        failed.push("RSS grew by more than 1 MB");
    }
    if late > 2.0 * early {
        failed.push("time per step grew");
    }
    let rss = soak::state_cycles(cycles);
    println!("{cycles} get/set/free FMU-state cycles: RSS after each tenth [kB] {rss:?}");
    if rss.last().copied().unwrap_or(0) > rss[0] + 256 {
        failed.push("RSS grew over the FMU-state cycles");
    }
    if failed.is_empty() {
        println!("soak: ok");
    } else {
        println!("soak: FAILED: {}", failed.join("; "));
        std::process::exit(1);
    }
}
