//! The machine-description target: any text as the TOML file in an FMU's
//! resources folder. `Machine::from_toml` (parser and validator) must give
//! a machine or an error with a message, never panic; a machine it accepts
//! round-trips through `to_toml`, instantiates through the C ABI with its
//! GUID, initializes and steps without fmi2Fatal; a text it refuses makes
//! fmi2Instantiate return NULL.

use super::*;

/// The resources folder of this process for the fuzzed texts.
fn folder() -> String {
    format!("text-{}", std::process::id())
}

pub fn run(data: &[u8]) {
    let parsed = std::str::from_utf8(data).ok().map(Machine::from_toml);
    let machine = match parsed {
        Some(Ok(m)) => Some(m),
        Some(Err(e)) => {
            assert!(!e.to_string().is_empty(), "a refusal without a message");
            None
        }
        None => None,
    };
    if let Some(m) = &machine {
        let back = Machine::from_toml(&m.to_toml());
        assert!(
            matches!(&back, Ok(b) if b == m),
            "to_toml does not round-trip: {back:?}"
        );
    }
    // The same bytes as an FMU's resources (written raw: fmi2Instantiate
    // must also refuse a file that is not UTF-8).
    let dir = scratch().join(folder());
    std::fs::create_dir_all(&dir).expect("create the fuzz resources folder");
    std::fs::write(dir.join("machine.toml"), data).expect("write the machine description");
    let guid = machine
        .as_ref()
        .map(r2r_interface::fmu_guid)
        .unwrap_or_else(|| "{not-a-guid}".into());
    let files = FmuFiles {
        name: "fuzz".into(),
        guid: CString::new(guid).expect("GUID text"),
        uri: file_uri(&dir),
    };
    let c = instantiate(&files);
    assert_eq!(
        c.is_null(),
        machine.is_none(),
        "fmi2Instantiate disagrees with Machine::from_toml"
    );
    if c.is_null() {
        return;
    }
    // SAFETY: c is live until freed at the end.
    unsafe {
        let steps = [
            fmi::fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0),
            fmi::fmi2EnterInitializationMode(c),
            fmi::fmi2ExitInitializationMode(c),
        ];
        for s in steps {
            never_fatal("initialization", s);
        }
        if steps == [OK, OK, OK] {
            let s = fmi::fmi2DoStep(c, 0.0, 1e-4, 1);
            never_fatal("fmi2DoStep", s);
            assert!(
                [OK, WARNING, DISCARD].contains(&s),
                "fmi2DoStep of a valid machine returned {s}"
            );
            for vr in 0..64u32 {
                let mut x = 0.0;
                never_fatal("fmi2GetReal", fmi::fmi2GetReal(c, &vr, 1, &mut x));
            }
        }
        fmi::fmi2FreeInstance(c);
    }
}

/// Removes this process's resources folder (the replay test calls it).
pub fn cleanup() {
    let _ = std::fs::remove_dir_all(scratch().join(folder()));
}
