//! The rules of LINES.md §1, §2, §4, §5 that a machine description must
//! keep: each description that breaks one is refused, by
//! `Machine::validate` and by `Machine::from_toml` alike, with an error
//! that names the variable, the reason and, where there is one, the value.
//! The presets `dancer_line` and `pendulum_dancer` are the valid lines each
//! test breaks in one place.

use r2r_core::machine::{
    Access, DancerType, RollKind, Value, VarType, Wrap, LENGTH_AGREEMENT, PRESETS,
};
use r2r_core::{FieldError, Machine, MachineError};

const LINEAR: &str = "dancer_line";
const PENDULUM: &str = "pendulum_dancer";
const DANCER: usize = 2;

fn preset(name: &str) -> Machine {
    Machine::preset(name).unwrap_or_else(|| panic!("preset {name}"))
}

fn text(name: &str) -> &'static str {
    PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("preset {name}"))
}

/// The errors of `m`, from `validate` and from its TOML read back (a
/// machine written by hand and one read from a file are judged alike).
/// With geometry, every span length is first left to the geometry, as a
/// TOML without `L` leaves it, so that a change of a roll does not also
/// make the preset's resolved lengths disagree.
fn errors(mut m: Machine, keep_lengths: bool) -> Vec<FieldError> {
    if m.has_geometry() && !keep_lengths {
        for s in &mut m.spans {
            s.L = f64::NAN;
        }
    }
    let from_text = match Machine::from_toml(&m.to_toml()) {
        Err(MachineError::Invalid(errs)) => errs.0,
        other => panic!("from_toml accepted or failed to parse: {other:?}"),
    };
    m.resolve_lengths();
    let direct = m.validate().expect_err("validate accepted it").0;
    assert_eq!(direct, from_text, "validate and from_toml disagree");
    direct
}

/// Applies `change` to `preset` and checks that the description, its span
/// lengths left to the geometry, is accepted.
fn accepted(preset_name: &str, change: impl Fn(&mut Machine)) {
    let mut m = preset(preset_name);
    change(&mut m);
    for s in &mut m.spans {
        s.L = f64::NAN;
    }
    if let Err(e) = Machine::from_toml(&m.to_toml()) {
        panic!("{preset_name}: refused: {e}");
    }
}

/// Applies `change` to `preset` and checks that the description is refused
/// with an error on `field` whose reason contains every one of `parts`;
/// returns that reason.
fn refused(
    preset_name: &str,
    change: impl Fn(&mut Machine),
    field: &str,
    parts: &[&str],
) -> String {
    refused_with(preset_name, change, false, field, parts)
}

fn refused_with(
    preset_name: &str,
    change: impl Fn(&mut Machine),
    keep_lengths: bool,
    field: &str,
    parts: &[&str],
) -> String {
    let mut m = preset(preset_name);
    change(&mut m);
    let errs = errors(m, keep_lengths);
    errs.iter()
        .find(|e| e.field == field && parts.iter().all(|p| e.reason.contains(p)))
        .map(|e| e.reason.clone())
        .unwrap_or_else(|| panic!("{field}: expected a reason with {parts:?}, got {errs:?}"))
}

#[test]
fn the_dancer_presets_are_valid_lines() {
    for name in [LINEAR, PENDULUM] {
        let m = preset(name);
        assert!(m.has_geometry(), "{name}");
        assert_eq!(m.dancers().collect::<Vec<_>>(), [DANCER], "{name}");
        assert_eq!(m.load_cells().collect::<Vec<_>>(), [3], "{name}");
        // Every length came from the geometry (the TOML gives none).
        let geometric = m.geometric_lengths().expect("a web path");
        let given: Vec<f64> = m.spans.iter().map(|s| s.L).collect();
        assert_eq!(given, geometric, "{name}");
    }
}

#[test]
fn geometry_is_given_on_every_roll_or_none() {
    // A thesis line with one roll placed.
    for key in ["x", "y", "wrap"] {
        refused(
            "one_span",
            |m| {
                m.rolls[0].x = Some(0.0);
                m.rolls[0].y = Some(0.0);
                m.rolls[0].wrap = Some(Wrap::Cw);
            },
            &format!("rewinder.{key}"),
            &["missing", "all rolls or none"],
        );
    }
    // A line with geometry and one key left out.
    refused(
        LINEAR,
        |m| m.rolls[1].y = None,
        "idler1.y",
        &["missing", "all rolls or none"],
    );
    refused(
        LINEAR,
        |m| m.rolls[4].x = None,
        "rewinder.x",
        &["missing", "all rolls or none"],
    );
}

#[test]
fn wrap_is_required_and_spelled_ccw_or_cw() {
    refused(
        LINEAR,
        |m| m.rolls[3].wrap = None,
        "idler2.wrap",
        &["missing", "all rolls or none"],
    );
    let bad = text(LINEAR).replacen("wrap = \"cw\"", "wrap = \"left\"", 1);
    match Machine::from_toml(&bad) {
        Err(MachineError::Parse(e)) => {
            let msg = e.to_string();
            for part in ["wrap", "left", "ccw", "cw"] {
                assert!(msg.contains(part), "{part}: {msg}");
            }
        }
        other => panic!("wrap = \"left\" gave {other:?}"),
    }
}

#[test]
fn a_dancer_needs_the_geometry() {
    let reason = refused(
        "two_span",
        |m| {
            let r = &mut m.rolls[1];
            r.kind = RollKind::Dancer;
            r.dancer = Some(DancerType::Linear);
            r.angle = Some(-90.0);
            r.M = Some(1.0);
            r.q_min = Some(-0.01);
            r.q_max = Some(0.01);
        },
        "idler.dancer",
        &["needs the line's geometry"],
    );
    assert!(reason.contains("x, y, wrap"), "{reason}");
    // `kind = "dancer"` without saying how it moves.
    refused(
        LINEAR,
        |m| m.rolls[DANCER].dancer = None,
        "dancer.dancer",
        &["required", "linear", "pendulum"],
    );
    // A dancer's key on a roll that is none.
    refused(
        LINEAR,
        |m| m.rolls[1].k_d = Some(1.0),
        "idler1.k_d",
        &["no dancer"],
    );
    refused(
        LINEAR,
        |m| m.rolls[1].dancer = Some(DancerType::Linear),
        "idler1.dancer",
        &["kind = \"dancer\"", "kind = \"idler\""],
    );
}

#[test]
fn a_dancer_has_the_keys_of_its_kind() {
    refused(
        LINEAR,
        |m| m.rolls[DANCER].M = None,
        "dancer.M",
        &["required for a linear dancer"],
    );
    refused(
        LINEAR,
        |m| m.rolls[DANCER].angle = None,
        "dancer.angle",
        &["required for a linear dancer"],
    );
    for (key, change) in [
        (
            "J_arm",
            (|m: &mut Machine| m.rolls[DANCER].J_arm = None) as fn(&mut Machine),
        ),
        ("pivot_x", |m| m.rolls[DANCER].pivot_x = None),
        ("pivot_y", |m| m.rolls[DANCER].pivot_y = None),
    ] {
        refused(
            PENDULUM,
            change,
            &format!("dancer.{key}"),
            &["required for a pendulum dancer"],
        );
    }
    for preset_name in [LINEAR, PENDULUM] {
        for (key, change) in [
            (
                "q_min",
                (|m: &mut Machine| m.rolls[DANCER].q_min = None) as fn(&mut Machine),
            ),
            ("q_max", |m| m.rolls[DANCER].q_max = None),
        ] {
            refused(
                preset_name,
                change,
                &format!("dancer.{key}"),
                &["required", "two end stops"],
            );
        }
    }
    // The other kind's keys.
    refused(
        LINEAR,
        |m| m.rolls[DANCER].J_arm = Some(0.1),
        "dancer.J_arm",
        &["not a key of a linear dancer"],
    );
    refused(
        PENDULUM,
        |m| m.rolls[DANCER].M = Some(1.0),
        "dancer.M",
        &["not a key of a pendulum dancer"],
    );
    // An arm of length 0: the pivot on the roll's centre.
    refused(
        PENDULUM,
        |m| {
            let r = &mut m.rolls[DANCER];
            (r.pivot_x, r.pivot_y) = (r.x, r.y);
        },
        "dancer.pivot_x",
        &["(0.888, 0) m", "length 0"],
    );
}

#[test]
fn the_stops_are_ordered_and_hold_the_start() {
    for (lo, hi) in [(0.0, 0.0), (0.05, -0.05)] {
        refused(
            LINEAR,
            |m| (m.rolls[DANCER].q_min, m.rolls[DANCER].q_max) = (Some(lo), Some(hi)),
            "dancer.q_max",
            &[
                &format!("greater than q_min = {lo}"),
                &format!("(got {hi})"),
            ],
        );
    }
    for (preset_name, q) in [(LINEAR, 0.06), (LINEAR, -0.051), (PENDULUM, 0.2)] {
        let m = preset(preset_name);
        let (lo, hi) = m.rolls[DANCER].stops().expect("stops");
        refused(
            preset_name,
            |m| m.rolls[DANCER].q_init = Some(q),
            "dancer.q_init",
            &[
                &format!("between the stops q_min = {lo} and q_max = {hi}"),
                &format!("(got {q})"),
            ],
        );
    }
    // Either stop itself is a start.
    for q in [-0.05, 0.05] {
        accepted(LINEAR, |m| m.rolls[DANCER].q_init = Some(q));
    }
}

#[test]
fn a_pendulum_turns_less_than_once() {
    let reason = refused(
        PENDULUM,
        |m| (m.rolls[DANCER].q_min, m.rolls[DANCER].q_max) = (Some(-3.2), Some(3.2)),
        "dancer.q_max",
        &["below one turn", "6.4 rad"],
    );
    assert!(reason.contains("q_max - q_min"), "{reason}");
    // Exactly one turn is refused; just below it the arm may swing round.
    let pi = std::f64::consts::PI;
    refused(
        PENDULUM,
        |m| (m.rolls[DANCER].q_min, m.rolls[DANCER].q_max) = (Some(-pi), Some(pi)),
        "dancer.q_max",
        &["below one turn"],
    );
    accepted(PENDULUM, |m| {
        (m.rolls[DANCER].q_min, m.rolls[DANCER].q_max) = (Some(-3.1), Some(3.1))
    });
    // A linear stroke has no such limit (here 7 m down, where nothing is).
    accepted(LINEAR, |m| m.rolls[DANCER].q_max = Some(7.0));
}

#[test]
fn the_web_path_is_checked_at_both_stops_and_at_the_end_of_the_run() {
    // On a guide 10 degrees off the vertical, pointing up to the right, the
    // dancer at q_max = 0.6 m is at (0.992, 0.591): inside idler2 (0.976,
    // 0.6). The error is on the stop, the key that takes it there.
    let reason = refused(
        LINEAR,
        |m| {
            m.rolls[DANCER].angle = Some(80.0);
            m.rolls[DANCER].q_max = Some(0.6);
        },
        "dancer.q_max",
        &["overlap", "with dancer at q_max = 0.6"],
    );
    assert!(
        reason.contains("roll 2 is dancer, roll 3 is idler2"),
        "{reason}"
    );
    // The same guide with a short stroke is a valid line.
    accepted(LINEAR, |m| m.rolls[DANCER].angle = Some(80.0));
    // On the vertical guide the dancer passes beside the idlers (its
    // centre 0.088 m from theirs, the sum of the radii): a long stroke up
    // is a web path still, wrapping the idlers the other way.
    accepted(LINEAR, |m| m.rolls[DANCER].q_min = Some(-0.5));
    // The rewinder close to idler2: apart at its R0 = 0.04 m (0.159 m
    // apart, 0.078 m of radii), overlapping at the end of the run, when it
    // has grown to 0.15 m (0.188 m of radii).
    refused(
        LINEAR,
        |m| (m.rolls[4].x, m.rolls[4].y) = (Some(1.1), Some(0.5)),
        "rewinder.x",
        &["overlap", "at the end of the run"],
    );
    // Two rolls on top of each other at the start.
    refused(
        LINEAR,
        |m| (m.rolls[3].x, m.rolls[3].y) = (Some(0.8), Some(0.6)),
        "idler2.x",
        &["overlap", "at the start"],
    );
}

#[test]
fn a_load_cell_needs_the_geometry() {
    refused(
        "one_span",
        |m| m.rolls[0].load_cell_angle = Some(0.0),
        "unwinder.load_cell_angle",
        &["needs the line's geometry"],
    );
    refused(
        "uflex",
        |m| m.rolls[1].tau_lc = Some(0.01),
        "idler1.tau_lc",
        &["needs the line's geometry"],
    );
    refused(
        LINEAR,
        |m| m.rolls[1].tau_lc = Some(0.01),
        "idler1.tau_lc",
        &["without load_cell_angle"],
    );
}

#[test]
fn radius_coupling_stays_on_with_geometry() {
    refused(
        PENDULUM,
        |m| m.parameters.radius_coupling = false,
        "radius_coupling",
        &["false is not available with geometry"],
    );
    // Without geometry it is a choice of the model (MODEL.md).
    let mut m = preset("two_span");
    m.parameters.radius_coupling = false;
    assert!(m.validate().is_ok());
}

#[test]
fn gravity_belongs_to_a_machine_with_dancers() {
    refused(
        "two_span",
        |m| m.parameters.gravity = Some(true),
        "gravity",
        &["only a machine with dancers"],
    );
    // With geometry too: the dancer_line with its dancer made an idler.
    refused(
        LINEAR,
        |m| {
            let r = &mut m.rolls[DANCER];
            r.kind = RollKind::Idler;
            r.dancer = None;
            (r.angle, r.M, r.k_d, r.q_0, r.c_d) = (None, None, None, None, None);
            (r.q_min, r.q_max, r.q_init) = (None, None, None);
        },
        "gravity",
        &["only a machine with dancers"],
    );
}

#[test]
fn a_given_length_agrees_with_the_geometry() {
    let m = preset(LINEAR);
    let geometric = m.geometric_lengths().expect("a web path");
    for (i, l) in geometric.iter().copied().enumerate() {
        let field = format!("span[{}].L", i + 1);
        // Off by twice the tolerance: refused, with both numbers.
        let bad = l * (1.0 + 2.0 * LENGTH_AGREEMENT);
        let reason = refused_with(LINEAR, |m| m.spans[i].L = bad, true, &field, &["agree"]);
        let shown = |x: f64| r2r_core::numbers::short(x);
        assert_ne!(shown(l), shown(bad), "the two numbers print apart");
        for part in [
            format!("gives {} m", shown(l)),
            format!("L = {} m", shown(bad)),
        ] {
            assert!(reason.contains(&part), "{part}: {reason}");
        }
        // Within the tolerance (half of it, either side): accepted as given.
        for within in [
            l * (1.0 + 0.5 * LENGTH_AGREEMENT),
            l * (1.0 - 0.5 * LENGTH_AGREEMENT),
        ] {
            let mut ok = m.clone();
            ok.spans[i].L = within;
            assert!(ok.validate().is_ok(), "{field} = {within:e}");
            let back = Machine::from_toml(&ok.to_toml()).expect("agreeing L");
            assert_eq!(back.spans[i].L, within, "{field}: the given L is kept");
        }
    }
    // Far off, in the TOML: the message names both spans' rolls.
    let given = text(LINEAR).replacen("[[span]]\n", "[[span]]\nL = 0.75\n", 1);
    match Machine::from_toml(&given) {
        Err(MachineError::Invalid(errs)) => {
            let e = errs
                .iter()
                .find(|e| e.field == "span[1].L")
                .expect("span[1].L");
            for part in ["0.8061984867 m from unwinder to idler1", "L = 0.75 m"] {
                assert!(e.reason.contains(part), "{part}: {e}");
            }
        }
        other => panic!("L = 0.75 gave {other:?}"),
    }
}

/// The rows a line with geometry, dancers, load cells or a breaking stress
/// adds to the table: those of the dancer presets that no thesis preset has.
fn new_rows(name: &str) -> Vec<r2r_core::machine::Parameter> {
    let thesis: Vec<&str> = ["one_span", "two_span", "uflex"]
        .iter()
        .flat_map(|n| preset(n).parameter_list())
        .map(|p| p.row.name)
        .collect();
    preset(name)
        .parameter_list()
        .into_iter()
        .filter(|p| !thesis.contains(&p.row.name))
        .collect()
}

/// Every new row refuses a value outside its range (the bound, or past it),
/// and every Real row refuses NaN and the infinities: through
/// `set_parameter` and, written around it, through validation, naming the
/// variable, the rule and the value.
#[test]
fn every_new_row_refuses_a_value_outside_its_range() {
    let mut seen: Vec<&str> = Vec::new();
    for name in [LINEAR, PENDULUM] {
        let m = preset(name);
        for p in new_rows(name) {
            let row = p.row;
            if row.ty != VarType::Real {
                // `gravity`: a Boolean has no value outside its range.
                assert_eq!(row.ty, VarType::Boolean, "{}", p.name);
                continue;
            }
            let range = row.range;
            let mut outside = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
            match (range.min, range.max) {
                (Some(a), _) if range.min_exclusive => outside.extend([a, a - 1.0]),
                (Some(a), _) => outside.push(a - 1.0),
                _ => {}
            }
            if let Some(b) = range.max {
                outside.push(b + 1.0);
            }
            for x in outside {
                let value = Value::Real(x);
                let rule = range.rule(VarType::Real);
                let got = format!("(got {})", r2r_core::machine::row::shown(value));
                let mut bad = m.clone();
                let e = bad.set_parameter(p.at, value).expect_err(&p.name);
                assert!(
                    e.field == p.name && e.reason.contains(&rule) && e.reason.contains(&got),
                    "set {} = {x}: {e}",
                    p.name
                );
                // Written around the row check, validation refuses it too.
                match row.access {
                    Access::Machine(_, set) | Access::MachineIf(_, set) => set(&mut bad, value),
                    Access::Roll(a) => (a.set)(&mut bad.rolls[p.at.at], value),
                    Access::Span(_, set) => set(&mut bad.spans[p.at.at], value),
                }
                .expect("a Real");
                let errs = bad.validate().expect_err(&p.name);
                assert!(
                    errs.iter().any(|e| e.field == p.name
                        && e.reason.contains(&rule)
                        && e.reason.contains(&got)),
                    "validate {} = {x}: {errs:?}",
                    p.name
                );
            }
            seen.push(row.name);
        }
    }
    seen.sort_unstable();
    seen.dedup();
    // Every Real row of LINES.md §1, §2, §4, §5 that the presets use.
    let want = [
        "J_arm",
        "M",
        "angle",
        "c_d",
        "k_d",
        "load_cell_angle",
        "m_g",
        "pivot_x",
        "pivot_y",
        "q_0",
        "q_init",
        "q_max",
        "q_min",
        "tau_lc",
        "web.sigma_break",
        "x",
        "y",
    ];
    assert_eq!(seen, want);
}

/// A pendulum's coordinate is an angle (LINES.md §2): its rows carry the
/// units of one, where a linear dancer's carry lengths.
#[test]
fn a_pendulums_rows_are_in_angles() {
    for (name, units) in [
        (LINEAR, ["m", "m", "m", "m", "N/m", "N.s/m"]),
        (
            PENDULUM,
            ["rad", "rad", "rad", "rad", "N.m/rad", "N.m.s/rad"],
        ),
    ] {
        let list = preset(name).parameter_list();
        for (key, unit) in ["q_min", "q_max", "q_init", "q_0", "k_d", "c_d"]
            .iter()
            .zip(units)
        {
            let field = format!("dancer.{key}");
            let p = list.iter().find(|p| p.name == field).expect(&field);
            assert_eq!(p.row.unit, Some(unit), "{name}: {field}");
        }
    }
}
