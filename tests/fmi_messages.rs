//! Numbers in log messages and on the documentation page are printed for
//! people (src/numbers.rs): no binary tails such as `0.10999999999999999`
//! or `2.9999999999999997e-5`; the modelDescription.xml keeps exact text.

use crate::fmi_support;
use fmi_support::*;
use r2r_core::machine::Machine;
use r2r_interface::description::documentation_html;

/// The longest run of consecutive digits in `s`.
fn longest_digit_run(s: &str) -> usize {
    s.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

#[test]
fn slack_warning_prints_the_step_end_without_binary_tail() {
    // As tests/fmi_events.rs: the holding torques dropped, the span goes
    // slack. The importer's clock advances by t += h, so after 10 steps of
    // 0.01 s it is 0.09999999999999999 and the next step ends at
    // 0.10999999999999999 (measured: the warning comes in that step), which
    // prints `0.11`.
    let r = Resources::preset("one_span");
    let f = r.instantiate();
    f.initialize();
    f.take_log();
    let h = 0.01;
    let mut t = 0.0;
    let mut warned_at = None;
    for k in 0..100 {
        if k == 10 {
            assert_eq!(f.set_real("unwinder.tau", 0.0), OK);
            assert_eq!(f.set_real("rewinder.tau", 0.0), OK);
        }
        let s = f.do_step(t, h);
        t += h;
        match s {
            WARNING if warned_at.is_none() => warned_at = Some(t),
            OK | WARNING => {}
            DISCARD => break,
            s => panic!("status {s}: {:?}", f.take_log()),
        }
    }
    let t_w = warned_at.expect("no slack warning in 1 s");
    let log = f.take_log();
    let line = log
        .iter()
        .find(|l| l.message.contains("went slack"))
        .expect("slack line");
    let expected = format!(
        "in the step ending at t = {} s",
        r2r_core::numbers::short(t_w)
    );
    assert!(line.message.contains(&expected), "{}", line.message);
    assert_eq!(t_w, 0.10999999999999999);
    assert!(line.message.contains("at t = 0.11 s"), "{}", line.message);
    let printed: f64 = line
        .message
        .split("t = ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .expect("a time");
    assert!(
        (printed - t_w).abs() <= 1e-12 * t_w.max(1.0),
        "{printed} vs {t_w}"
    );
}

#[test]
fn documentation_page_has_no_float_tails_and_the_machine_drawn() {
    for name in ["one_span", "two_span", "uflex"] {
        let m = Machine::preset(name).expect(name);
        let html = documentation_html(&m);
        let tol = html
            .split("<h2>Tolerances</h2>")
            .nth(1)
            .and_then(|s| s.split("<h2>").next())
            .expect("tolerance section");
        assert!(tol.contains("<table>"), "{name}: no tolerance table");
        // Measured: the longest digit run in the tolerance tables is 4
        // (before: 17, as in 2.9999999999999997e-5).
        assert!(longest_digit_run(tol) <= 10, "{name}: {tol}");
        // Every number on the page, the variables' start values included.
        assert!(
            longest_digit_run(&html.replace(&r2r_interface::fmu_guid(&m), "")) <= 12,
            "{name}"
        );
        // The schematic of src/schematic.rs, inline, once per roll.
        assert_eq!(html.matches("<svg ").count(), 1, "{name}");
        assert_eq!(
            html.matches("class=\"roll\"").count(),
            m.rolls.len(),
            "{name}"
        );
        assert!(html.contains(&r2r_interface::schematic::svg(&m)), "{name}");
    }
}
