//! Packing: layout and contents of the archive, and the errors on bad input.

use fmu_build::{load_machine, write_fmu, BuildError, Platform};
use std::io::Read;
use std::path::Path;

fn preset_path(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("modelDescription")
        .join(format!("{name}.toml"))
}

fn read_entry(archive: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut f = archive
        .by_name(name)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes).expect("read entry");
    bytes
}

#[test]
fn fmu_has_the_layout_of_fmu_md() {
    let dir = tempfile::tempdir().expect("tempdir");
    let lib = dir.path().join("libfake.so");
    std::fs::write(&lib, b"\x7fELF not really").expect("write lib");
    let dll = dir.path().join("fake.dll");
    std::fs::write(&dll, b"MZ not really").expect("write dll");
    let source = load_machine(&preset_path("two_span")).expect("preset");
    let out = dir.path().join("fmu");
    let binaries = [(Platform::Linux64, lib), (Platform::Win64, dll)];
    let written = write_fmu(&source, &binaries, &out).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(written, out.join("r2r_two_span.fmu"));
    let mut archive =
        zip::ZipArchive::new(std::fs::File::open(&written).expect("open")).expect("zip");
    let mut names: Vec<String> = archive.file_names().map(String::from).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/r2r_two_span.so",
            "binaries/win64/r2r_two_span.dll",
            "documentation/index.html",
            "modelDescription.xml",
            "resources/two_span.toml",
        ]
    );
    assert_eq!(
        read_entry(&mut archive, "binaries/linux64/r2r_two_span.so"),
        b"\x7fELF not really"
    );
    assert_eq!(
        read_entry(&mut archive, "binaries/win64/r2r_two_span.dll"),
        b"MZ not really"
    );
    assert_eq!(
        read_entry(&mut archive, "resources/two_span.toml"),
        std::fs::read(preset_path("two_span")).expect("toml")
    );
    let xml = String::from_utf8(read_entry(&mut archive, "modelDescription.xml")).expect("utf8");
    assert_eq!(
        xml,
        r2r_interface::description::model_description_xml(&source.machine)
    );
    let doc =
        String::from_utf8(read_entry(&mut archive, "documentation/index.html")).expect("utf8");
    let platforms = doc.find("<h2>Platforms</h2>").expect("platforms section");
    assert!(platforms < doc.find("</body>").expect("</body>"));
    assert!(
        doc.contains("<code>binaries/linux64/</code>")
            && doc.contains("<code>binaries/win64/</code>")
    );
    assert!(
        doc[platforms..].contains("bit for bit"),
        "the platforms' agreement"
    );
    assert!(!out.join(".r2r_two_span.fmu.partial").exists());
}

#[test]
fn missing_file_is_named() {
    let err = load_machine(Path::new("no/such/machine.toml")).expect_err("missing");
    let msg = err.to_string();
    assert!(
        msg.contains("no/such/machine.toml") && msg.contains("cannot read"),
        "{msg}"
    );
}

#[test]
fn every_invalid_field_is_reported() {
    let dir = tempfile::tempdir().expect("tempdir");
    let text = std::fs::read_to_string(preset_path("one_span"))
        .expect("preset")
        .replace("n = 50", "n = 1")
        .replace("L = 1.0", "L = -1.0")
        .replace(
            "Rc = 0.04\nrho_r = 8050.0\nW = 0.1\nC = 0.004",
            "Rc = 0.2\nrho_r = 8050.0\nW = 0.1\nC = 0.004",
        );
    let path = dir.path().join("broken.toml");
    std::fs::write(&path, text).expect("write");
    let err = load_machine(&path).expect_err("invalid");
    let msg = err.to_string();
    for field in ["n:", "span[1].L:", "unwinder.Rc:"] {
        assert!(msg.contains(field), "{field} missing from: {msg}");
    }
    assert!(
        msg.contains("broken.toml") && msg.contains("3 errors"),
        "{msg}"
    );
}

/// Issue 17 item 6: a real line's bad keys named with their values, as
/// fmi2Instantiate names them (tests/fmi_real_line.rs).
#[test]
fn real_line_refusals_are_named() {
    let dir = tempfile::tempdir().expect("tempdir");
    let text = std::fs::read_to_string(preset_path("dancer_line"))
        .expect("preset")
        .replacen("q_init = 0.0", "q_init = 0.2", 1)
        .replacen("x = 0.976\ny = 0.6\nwrap = \"cw\"", "x = 0.976\ny = 0.6", 1);
    let path = dir.path().join("line.toml");
    std::fs::write(&path, text).expect("write");
    let err = load_machine(&path).expect_err("invalid");
    let msg = err.to_string();
    for words in [["dancer.q_init", "0.2"], ["idler2.wrap", "wrap"]] {
        assert!(
            words.iter().all(|w| msg.contains(w)),
            "{words:?} missing from: {msg}"
        );
    }
}

#[test]
fn toml_syntax_error_is_a_parse_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("garbage.toml");
    std::fs::write(&path, "name = \n").expect("write");
    assert!(matches!(load_machine(&path), Err(BuildError::Parse { .. })));
}

#[test]
fn missing_library_is_named() {
    let dir = tempfile::tempdir().expect("tempdir");
    let source = load_machine(&preset_path("one_span")).expect("preset");
    let lib = dir.path().join("absent.dll");
    let binaries = [(Platform::Win64, lib.clone())];
    match write_fmu(&source, &binaries, dir.path()) {
        Err(BuildError::Library { path, .. }) => assert_eq!(path, lib),
        other => panic!("expected a library error, got {other:?}"),
    }
}

#[test]
fn linux64_only_when_asked() {
    let dir = tempfile::tempdir().expect("tempdir");
    let lib = dir.path().join("libfake.so");
    std::fs::write(&lib, b"\x7fELF").expect("write lib");
    let source = load_machine(&preset_path("one_span")).expect("preset");
    let written = write_fmu(&source, &[(Platform::Linux64, lib)], dir.path())
        .unwrap_or_else(|e| panic!("{e}"));
    let archive = zip::ZipArchive::new(std::fs::File::open(&written).expect("open")).expect("zip");
    let bins: Vec<&str> = archive
        .file_names()
        .filter(|n| n.starts_with("binaries/"))
        .collect();
    assert_eq!(bins, ["binaries/linux64/r2r_one_span.so"]);
    let mut archive = archive;
    let doc =
        String::from_utf8(read_entry(&mut archive, "documentation/index.html")).expect("utf8");
    assert!(doc.contains("binaries/linux64/") && !doc.contains("binaries/win64/"));
    assert!(matches!(
        write_fmu(&source, &[], dir.path()),
        Err(BuildError::Description { .. })
    ));
}
