//! Link arguments of the FMI 3.0 cdylib (the FMU binary), as r2r-fmi2's:
//! it must export the FMI 3.0 functions alone, not the FMI 2.0 ones of the
//! r2r-fmi2 rlib it links.
//! rustc also exports every `#[no_mangle]` function of the dependencies, and
//! fmi-sys has one for importers (`callback_log`). On Linux
//! `--exclude-libs=ALL` keeps symbols from archives (the dependencies' rlibs)
//! out of the dynamic symbol table, while this crate's own objects, with the FMI
//! functions, are not archives. On Windows the export list is a .def file
//! that names them anyway: fmu-build/link-win64.sh narrows it.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    // GNU ld reads it (and lld); other platforms' linkers are left alone.
    if os == "linux" {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs=ALL");
    }
}
