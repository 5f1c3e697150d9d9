//! The checked-in modelDescription/<preset>.xml files are exactly what the
//! generator writes. After a deliberate change of the variable table,
//! regenerate them with
//!
//!     REGENERATE=1 cargo test --test integration fmi_description
//!
//! which writes the files and then fails on purpose (a run that regenerates
//! proves nothing); review the diff and run the test again without it.

use r2r_core::machine::{Machine, PRESETS};
use r2r_interface::description::{documentation_html, model_description_xml};
use r2r_interface::{Causality, VariableTable};
use std::path::PathBuf;

fn xml_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription")
        .join(format!("{name}.xml"))
}

#[test]
fn checked_in_model_descriptions_match_the_generator() {
    let regenerate = std::env::var_os("REGENERATE").is_some();
    let mut stale = Vec::new();
    for (name, _) in PRESETS {
        let m = Machine::preset(name).expect("preset");
        let xml = model_description_xml(&m);
        let path = xml_path(name);
        if regenerate {
            std::fs::write(&path, &xml).expect("write");
            stale.push(format!("{} (regenerated)", path.display()));
            continue;
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        if on_disk != xml {
            stale.push(path.display().to_string());
        }
    }
    assert!(
        !regenerate,
        "REGENERATE is set: wrote {stale:?}; review the diff and rerun without REGENERATE"
    );
    assert!(
        stale.is_empty(),
        "generated modelDescription differs from {stale:?}; regenerate with \
         `REGENERATE=1 cargo test --test integration fmi_description` and review the diff"
    );
}

/// Minimal structural checks of the XML (the full XSD check runs through
/// fmpy in the Python tests).
#[test]
fn model_structure_lists_every_output_once_in_order() {
    for (name, _) in PRESETS {
        let m = Machine::preset(name).expect("preset");
        let xml = model_description_xml(&m);
        let table = VariableTable::new(&m);
        assert!(xml.contains(&format!("guid=\"{}\"", table.guid(&m.guid()))));
        assert!(xml.contains(&format!("modelIdentifier=\"r2r_{name}\"")));
        let outputs: Vec<u32> = table
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.vr)
            .collect();
        let section = |tag: &str| {
            let a = xml.find(&format!("<{tag}>")).expect(tag);
            let b = xml.find(&format!("</{tag}>")).expect(tag);
            xml[a..b].to_string()
        };
        // Initial unknowns: the outputs, then the states and derivatives
        // (Model Exchange; all calculated), in index order.
        let initial: Vec<u32> = table
            .variables()
            .iter()
            .filter(|v| matches!(v.causality, Causality::Output | Causality::Local))
            .map(|v| v.vr)
            .collect();
        for (tag, expected) in [("Outputs", &outputs), ("InitialUnknowns", &initial)] {
            let s = section(tag);
            let idx: Vec<u32> = s
                .split("index=\"")
                .skip(1)
                .map(|p| p.split('"').next().unwrap_or("").parse().expect("index"))
                .collect();
            assert_eq!(&idx, expected, "{name}: {tag}");
        }
        // tau_motor depends on its own torque, on v_ref and on its rate.
        let tm = table.by_name("unwinder.tau_motor").expect("tau_motor");
        let tau = table.by_name("unwinder.tau").expect("tau");
        let v_ref = table.by_name("v_ref").expect("v_ref");
        let v_ref_rate = table.by_name("v_ref_rate").expect("v_ref_rate");
        // (A nip would add itself through a slipping roll next to the
        // unwinder: MODEL.md §16; no preset has one there.)
        assert_eq!(tm.depends_on, vec![tau.vr, v_ref.vr, v_ref_rate.vr]);
        // In the XML also on the states it reads (Model Exchange).
        let line = xml
            .lines()
            .find(|l| l.contains(&format!("<Unknown index=\"{}\" dependencies=", tm.vr)))
            .expect("tau_motor in Outputs");
        let deps: Vec<u32> = line
            .split("dependencies=\"")
            .nth(1)
            .and_then(|p| p.split('"').next())
            .map(|p| p.split(' ').filter_map(|x| x.parse().ok()).collect())
            .unwrap_or_default();
        assert!(
            deps.contains(&tau.vr) && deps.contains(&v_ref.vr) && deps.contains(&v_ref_rate.vr),
            "{line}"
        );
        // Every variable is documented.
        let html = documentation_html(&m);
        for v in table.variables() {
            assert!(
                html.contains(&format!("<code>{}</code>", v.name)),
                "{}",
                v.name
            );
        }
    }
}

/// The GUID covers every variable's declaration, not only the machine: an
/// XML and a binary that name or number one variable differently (say, a
/// row added in a later build of the same version) refuse to pair.
#[test]
fn the_guid_changes_with_any_variable_declaration() {
    let m = Machine::preset("one_span").expect("preset");
    let table = VariableTable::new(&m);
    let guid = table.guid(&m.guid());
    assert_eq!(guid, VariableTable::new(&m).guid(&m.guid()));
    assert_ne!(guid, m.guid());
    let changed = |edit: &dyn Fn(&mut Vec<r2r_interface::Variable>)| {
        let mut vars = table.variables().to_vec();
        edit(&mut vars);
        VariableTable::from_variables(vars).guid(&m.guid())
    };
    let last = table.variables().len() - 1;
    assert_ne!(changed(&|v| v[last].name.push('_')), guid);
    assert_ne!(changed(&|v| v[last].vr += 1), guid);
    assert_ne!(changed(&|v| v.swap(0, 1)), guid);
    assert_ne!(
        changed(&|v| {
            v.pop();
        }),
        guid
    );
    assert_eq!(changed(&|v| v[last].description.push('.')), guid);
}

/// The page of a real line lists its dancers (with the loading input and
/// its start, from the table) and its load cells; a thesis line's has
/// neither section.
#[test]
fn the_page_lists_the_dancers_and_load_cells() {
    use r2r_interface::{Binding, InputKind, Value};
    for (name, _) in PRESETS {
        let m = Machine::preset(name).expect("preset");
        let html = documentation_html(&m);
        let table = VariableTable::new(&m);
        let has = |s: &str| html.contains(s);
        assert_eq!(
            has("<h3>Dancers</h3>"),
            m.dancers().next().is_some(),
            "{name}"
        );
        assert_eq!(
            has("<h3>Load cells</h3>"),
            m.load_cells().next().is_some(),
            "{name}"
        );
        for k in m.dancers() {
            let input = [InputKind::DancerForce, InputKind::DancerTorque]
                .into_iter()
                .find_map(|kind| table.by_binding(Binding::Input(kind, k)))
                .expect("the dancer's loading input");
            let Some(Value::Real(start)) = input.start else {
                panic!("{}: no start", input.name)
            };
            let cell = format!(
                "<code>{}</code> ({} {})",
                input.name,
                r2r_core::numbers::short(start),
                input.unit.unwrap_or("")
            );
            assert!(has(&cell), "{name}: {cell}");
        }
        for k in m.load_cells() {
            let row = format!("<tr><td>{}</td>", m.rolls[k].name);
            assert!(has(&row), "{name}: {row}");
        }
    }
}
