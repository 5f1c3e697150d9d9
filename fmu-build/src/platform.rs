//! The FMI 2.0 platforms an FMU carries a binary for (FMI 2.0 section 2.1.5:
//! `binaries/<platform>/<modelIdentifier>.<so|dll>`), and which Rust target
//! builds each.

use std::fmt;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Platform {
    /// x86-64 Linux: `binaries/linux64/*.so`.
    Linux64,
    /// x86-64 Windows: `binaries/win64/*.dll`.
    Win64,
    /// aarch64 Linux (glibc): FMI 3.0's `binaries/aarch64-linux/*.so`
    /// only (FMI 2.0 names no aarch64 platform), cross-built.
    Aarch64Linux,
}

impl Platform {
    /// The platforms of the FMI 2.0 FMUs.
    pub const ALL: [Platform; 2] = [Platform::Linux64, Platform::Win64];
    /// The platforms of the FMI 3.0 FMUs.
    pub const ALL3: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Aarch64Linux];

    /// The folder name under `binaries/`.
    pub fn fmi_name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            // No FMI 2.0 name: FMI 3.0's (also the cross build's folder).
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// The folder name under `binaries/` in an FMI 3.0 FMU (FMI 3.0
    /// section 2.5.1.4: `<arch>-<sys>`).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-linux",
            Platform::Win64 => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// The file cargo writes for the FMI 3.0 cdylib (`r2r-fmi3`).
    pub fn cargo_library_name3(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "libr2r_fmi3.so",
            Platform::Win64 => "r2r_fmi3.dll",
        }
    }

    /// The entry of the binary inside the FMI 3.0 FMU.
    pub fn fmu_entry3(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi3_name(),
            self.library_extension()
        )
    }

    /// The Rust target triple that builds this platform's binary.
    pub fn target_triple(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu",
            Platform::Win64 => "x86_64-pc-windows-gnu",
            Platform::Aarch64Linux => "aarch64-unknown-linux-gnu",
        }
    }

    /// `.so` or `.dll`, as FMI 2.0 names the binary.
    pub fn library_extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "so",
            Platform::Win64 => "dll",
        }
    }

    /// The file cargo writes for the r2r-web cdylib on this platform.
    pub fn cargo_library_name(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "libr2r_fmi2.so",
            Platform::Win64 => "r2r_fmi2.dll",
        }
    }

    /// The entry of the binary inside the FMU.
    pub fn fmu_entry(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi_name(),
            self.library_extension()
        )
    }

    /// The platform this program runs on, whose binary a plain `cargo build`
    /// makes; `None` where FMI 2.0 has no platform name we build for.
    pub fn host() -> Option<Platform> {
        match (std::env::consts::OS, std::env::consts::ARCH) {
            ("linux", "x86_64") => Some(Platform::Linux64),
            ("windows", "x86_64") => Some(Platform::Win64),
            _ => None,
        }
    }

    /// Parses a comma-separated list such as `linux64,win64` (sorted, no duplicates).
    pub fn parse_list(list: &str) -> Result<Vec<Platform>, String> {
        let mut out = Vec::new();
        for word in list.split(',').map(str::trim).filter(|w| !w.is_empty()) {
            let p = Platform::ALL3
                .into_iter()
                .find(|p| p.fmi_name() == word)
                .ok_or_else(|| {
                    format!("unknown platform '{word}' (known: linux64, win64, aarch64-linux)")
                })?;
            if !out.contains(&p) {
                out.push(p);
            }
        }
        if out.is_empty() {
            return Err("--platforms needs at least one of linux64, win64, aarch64-linux".into());
        }
        out.sort();
        Ok(out)
    }
}

impl fmt::Display for Platform {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.fmi_name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists() {
        assert_eq!(
            Platform::parse_list("win64, linux64,win64"),
            Ok(vec![Platform::Linux64, Platform::Win64])
        );
        assert_eq!(Platform::parse_list("linux64"), Ok(vec![Platform::Linux64]));
        assert!(Platform::parse_list("win32").unwrap_err().contains("win32"));
        assert!(Platform::parse_list(" , ").is_err());
        assert_eq!(
            Platform::Win64.fmu_entry("r2r_uflex"),
            "binaries/win64/r2r_uflex.dll"
        );
    }
}
