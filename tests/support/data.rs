//! Where the tests find their data: `tests/data/` of this repository, so a
//! clone needs nothing beside it. The one place that knows the layout
//! (tests/python/r2r.py has the Python twin, `golden_dir()`).

use std::path::PathBuf;

/// `tests/data/` of the repository, found from the package of the test
/// (the workspace root, or a crate below it such as `crates/core`).
pub fn data_dir() -> PathBuf {
    let package = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    package
        .ancestors()
        .map(|dir| dir.join("tests/data"))
        .find(|data| data.is_dir())
        .unwrap_or_else(|| panic!("no tests/data above {}", package.display()))
}

/// `tests/data/golden/`: the golden runs of the independent implementation
/// (their README says what each scenario is).
pub fn golden_dir() -> PathBuf {
    data_dir().join("golden")
}

/// The text of golden file `name`; panics naming the path when it is missing.
pub fn golden_text(name: &str) -> String {
    let path = golden_dir().join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}
