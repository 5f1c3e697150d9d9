//! Finding the machine description an FMU was built from:
//! `fmuResourceLocation` is a `file:` URI of the FMU's `resources/` folder,
//! which holds exactly one `*.toml`. No `unsafe` here.

use r2r_core::machine::{Machine, MachineError};
use std::fmt;
use std::path::{Path, PathBuf};

/// Why the FMU's machine description (or component) could not be found or
/// read from `fmuResourceLocation`: the URI or path concerned and the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ResourceError {
    /// Neither a `file:` URI nor a plain absolute path.
    NotFileUri { uri: String },
    /// A `file:` URI whose path is not absolute.
    NotAbsolute { uri: String },
    /// POSIX: a host other than `localhost` (there are no UNC paths).
    RemoteHost { uri: String, host: String },
    /// Windows: a host with no share on it.
    NoShare { uri: String, host: String },
    /// A `%` not followed by two hex digits, at `at`.
    BadEscape { uri: String, at: String },
    /// The %-decoded bytes are not UTF-8.
    NotUtf8 { uri: String },
    /// The resource folder cannot be listed.
    ReadFolder { dir: PathBuf, reason: String },
    /// No `*.toml` machine description in the folder.
    NoMachine { dir: PathBuf },
    /// More than one `*.toml` machine description in the folder.
    SeveralMachines { dir: PathBuf, files: Vec<PathBuf> },
    /// A file of the folder cannot be read.
    ReadFile { path: PathBuf, reason: String },
    /// The machine description is refused.
    Machine { path: PathBuf, error: MachineError },
    /// `component.toml` is refused (the reason names the file).
    Component { dir: PathBuf, reason: String },
}

impl fmt::Display for ResourceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ResourceError::*;
        match self {
            NotFileUri { uri } => write!(f, "fmuResourceLocation {uri:?} is not a file: URI"),
            NotAbsolute { uri } => write!(
                f,
                "fmuResourceLocation {uri:?} is not an absolute file: URI"
            ),
            RemoteHost { uri, host } => write!(
                f,
                "fmuResourceLocation {uri:?} names the remote host {host:?}; only local file: URIs are supported here"
            ),
            NoShare { uri, host } => write!(
                f,
                "fmuResourceLocation {uri:?} names the host {host:?} but no share on it"
            ),
            BadEscape { uri, at } => write!(
                f,
                "invalid %-escape in fmuResourceLocation {uri:?} at {at:?}"
            ),
            NotUtf8 { uri } => write!(
                f,
                "fmuResourceLocation {uri:?} is not valid UTF-8 after decoding"
            ),
            ReadFolder { dir, reason } => write!(
                f,
                "cannot read the resource folder {}: {reason}",
                dir.display()
            ),
            NoMachine { dir } => write!(
                f,
                "no machine description (*.toml) in the resource folder {}",
                dir.display()
            ),
            SeveralMachines { dir, files } => {
                let names: Vec<String> = files
                    .iter()
                    .map(|p| p.file_name().map_or_else(|| p.display().to_string(), |n| n.to_string_lossy().into_owned()))
                    .collect();
                write!(
                    f,
                    "more than one machine description (*.toml) in the resource folder {}: {}",
                    dir.display(),
                    names.join(", ")
                )
            }
            ReadFile { path, reason } => write!(f, "cannot read {}: {reason}", path.display()),
            Machine { path, error } => write!(f, "{}: {error}", path.display()),
            Component { dir, reason } => write!(
                f,
                "{reason} (in the resource folder {})",
                dir.display()
            ),
        }
    }
}

impl std::error::Error for ResourceError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ResourceError::Machine { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// How a local path is spelled: the FMU's own platform decides (a Windows
/// DLL gets `C:\\...` and UNC paths, a Linux library POSIX paths).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathStyle {
    Posix,
    Windows,
}

impl PathStyle {
    /// The style of the platform this library was built for.
    pub const NATIVE: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// The local path of a `file:` URI (RFC 8089), spelled for this platform.
/// See [`uri_to_path_in`] for the forms accepted.
pub fn uri_to_path(uri: &str) -> Result<PathBuf, ResourceError> {
    uri_to_path_in(uri, PathStyle::NATIVE).map(PathBuf::from)
}

/// The local path of a `file:` URI for a platform of `style`; `%XX` escapes
/// are decoded, a query or fragment is dropped.
///
/// - Both: `file:///abs`, `file:/abs`, `file://localhost/abs` (any case).
/// - Windows: drive letters `file:///C:/x`, `file:/C:/x`, `file:C:/x`,
///   `file:///C|/x` (RFC 8089 appendix E.2) give `C:\x`; a host
///   `file://host/share/x` or `file:////host/share/x` gives the UNC path
///   `\\host\share\x` (E.3).
/// - POSIX: a host other than `localhost` is an error (no UNC there).
///
/// A plain absolute path is accepted as it is (some importers pass one).
pub fn uri_to_path_in(uri: &str, style: PathStyle) -> Result<String, ResourceError> {
    let Some(rest) = strip_prefix_ci(uri, "file:") else {
        if is_plain_absolute(uri, style) {
            return Ok(uri.to_string());
        }
        return Err(ResourceError::NotFileUri { uri: uri.into() });
    };
    // A query or fragment is not part of the path.
    let rest = rest.split(['?', '#']).next().unwrap_or_default();
    let (host, path) = match rest.strip_prefix("//") {
        Some(r) => r.split_at(r.find('/').unwrap_or(r.len())),
        None => ("", rest),
    };
    let host = percent_decode(uri, host)?;
    let path = percent_decode(uri, path)?;
    let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
    let not_absolute = || ResourceError::NotAbsolute { uri: uri.into() };
    match style {
        PathStyle::Posix => {
            if !local {
                return Err(ResourceError::RemoteHost {
                    uri: uri.into(),
                    host,
                });
            }
            if path.starts_with('/') {
                Ok(path)
            } else {
                Err(not_absolute())
            }
        }
        PathStyle::Windows => {
            let p = path.replace('/', "\\");
            if !local {
                // file://host/share/x: a UNC path; a host alone names no folder.
                if p.trim_start_matches('\\').is_empty() {
                    return Err(ResourceError::NoShare {
                        uri: uri.into(),
                        host,
                    });
                }
                return Ok(format!("\\\\{host}{p}"));
            }
            let d = p.strip_prefix('\\').unwrap_or(&p);
            let b = d.as_bytes();
            let drive = b.len() >= 2
                && b[0].is_ascii_alphabetic()
                && (b[1] == b':' || b[1] == b'|')
                && (b.len() == 2 || b[2] == b'\\');
            if drive {
                let tail = if b.len() == 2 { "\\" } else { &d[2..] };
                return Ok(format!("{}:{tail}", &d[..1]));
            }
            // \\host\share (file:////host/share) or \\x, rooted on the current drive.
            if p.starts_with('\\') {
                Ok(p)
            } else {
                Err(not_absolute())
            }
        }
    }
}

/// An absolute path given without `file:`: `/x` on POSIX; `C:\x`, `C:/x` or
/// `\\host\share` on Windows.
fn is_plain_absolute(s: &str, style: PathStyle) -> bool {
    match style {
        PathStyle::Posix => s.starts_with('/'),
        PathStyle::Windows => {
            let b = s.as_bytes();
            let drive = b.len() >= 3
                && b[0].is_ascii_alphabetic()
                && b[1] == b':'
                && (b[2] == b'\\' || b[2] == b'/');
            drive || s.starts_with("\\\\") || s.starts_with("//")
        }
    }
}

fn strip_prefix_ci<'a>(s: &'a str, prefix: &str) -> Option<&'a str> {
    let head = s.get(..prefix.len())?;
    head.eq_ignore_ascii_case(prefix)
        .then(|| &s[prefix.len()..])
}

/// `s` (a part of `uri`) with its `%XX` escapes decoded.
fn percent_decode(uri: &str, s: &str) -> Result<String, ResourceError> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| ResourceError::BadEscape {
                    uri: uri.into(),
                    at: s[i..].into(),
                })?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| ResourceError::NotUtf8 { uri: uri.into() })
}

/// Loads the one `*.toml` machine description in `dir`.
pub fn load_machine(dir: &Path) -> Result<Machine, ResourceError> {
    let entries = std::fs::read_dir(dir).map_err(|e| ResourceError::ReadFolder {
        dir: dir.into(),
        reason: e.to_string(),
    })?;
    let mut tomls: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "toml"))
        .filter(|p| {
            p.file_name()
                .is_none_or(|n| n != r2r_interface::component::SPEC_FILE)
        })
        .collect();
    tomls.sort();
    let path = match tomls.as_slice() {
        [one] => one,
        [] => return Err(ResourceError::NoMachine { dir: dir.into() }),
        _ => {
            return Err(ResourceError::SeveralMachines {
                dir: dir.into(),
                files: tomls,
            })
        }
    };
    let text = read(path)?;
    Machine::from_toml(&text).map_err(|error| ResourceError::Machine {
        path: path.clone(),
        error,
    })
}

/// The component named by `component.toml` in `dir`, if there is one
/// (`r2r_interface::component`): None for the plant's FMU.
pub fn load_component(
    dir: &Path,
) -> Result<Option<r2r_interface::component::ComponentKind>, ResourceError> {
    let path = dir.join(r2r_interface::component::SPEC_FILE);
    if !path.is_file() {
        return Ok(None);
    }
    let text = read(&path)?;
    r2r_interface::component::ComponentSpec::parse(&text)
        .map(Some)
        .map_err(|reason| ResourceError::Component {
            dir: dir.into(),
            reason,
        })
}

fn read(path: &Path) -> Result<String, ResourceError> {
    std::fs::read_to_string(path).map_err(|e| ResourceError::ReadFile {
        path: path.into(),
        reason: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The path, or the error's message.
    fn posix(s: &str) -> Result<String, String> {
        uri_to_path_in(s, PathStyle::Posix).map_err(|e| e.to_string())
    }

    fn windows(s: &str) -> Result<String, String> {
        uri_to_path_in(s, PathStyle::Windows).map_err(|e| e.to_string())
    }

    #[test]
    fn posix_forms() {
        assert_eq!(
            posix("file:///tmp/a%20b/resources/").as_deref(),
            Ok("/tmp/a b/resources/")
        );
        assert_eq!(posix("file:/tmp/x/").as_deref(), Ok("/tmp/x/"));
        assert_eq!(posix("FILE://localhost/tmp/x").as_deref(), Ok("/tmp/x"));
        assert_eq!(posix("file://LocalHost/tmp/x").as_deref(), Ok("/tmp/x"));
        assert_eq!(posix("/tmp/x").as_deref(), Ok("/tmp/x"));
        assert_eq!(posix("file:///tmp/%C3%A9").as_deref(), Ok("/tmp/\u{e9}"));
        assert_eq!(posix("file:///tmp/x?q=1#f").as_deref(), Ok("/tmp/x"));
        assert_eq!(posix("file:///tmp/%23x").as_deref(), Ok("/tmp/#x"));
        // A drive letter means nothing on POSIX: the path stays what it says.
        assert_eq!(posix("file:///C:/x").as_deref(), Ok("/C:/x"));
    }

    #[test]
    fn posix_rejects() {
        let remote = posix("file://server/share").unwrap_err();
        assert!(remote.contains("\"server\""), "{remote}");
        assert!(posix("http://x/y").is_err());
        assert!(posix("file:///tmp/%zz").unwrap_err().contains("%-escape"));
        assert!(posix("file:///tmp/%4").is_err());
        assert!(posix("file:///tmp/%FF").unwrap_err().contains("UTF-8"));
        assert!(posix("relative/path").is_err());
        assert!(posix("file:relative").unwrap_err().contains("absolute"));
        assert!(posix("C:\\x").is_err());
    }

    #[test]
    fn windows_drive_letters() {
        let want = Ok("C:\\Users\\me\\r2r one\\resources\\");
        for uri in [
            "file:///C:/Users/me/r2r%20one/resources/",
            "file:/C:/Users/me/r2r%20one/resources/",
            "file:C:/Users/me/r2r%20one/resources/",
            "file://localhost/C:/Users/me/r2r%20one/resources/",
            "FILE://LOCALHOST/C:/Users/me/r2r%20one/resources/",
            "file:///C|/Users/me/r2r%20one/resources/",
            "file:///C%3A/Users/me/r2r%20one/resources/",
        ] {
            assert_eq!(windows(uri).as_deref(), want.as_deref(), "{uri}");
        }
        assert_eq!(windows("file:///z:/tmp/x").as_deref(), Ok("z:\\tmp\\x"));
        assert_eq!(windows("file:///D:").as_deref(), Ok("D:\\"));
        assert_eq!(
            windows("file:///C:/Program%20Files/%C3%A9").as_deref(),
            Ok("C:\\Program Files\\\u{e9}")
        );
    }

    #[test]
    fn windows_unc_and_rooted() {
        let want = Ok("\\\\host\\share\\dir x\\resources");
        assert_eq!(
            windows("file://host/share/dir%20x/resources").as_deref(),
            want
        );
        assert_eq!(
            windows("file:////host/share/dir%20x/resources").as_deref(),
            want
        );
        assert_eq!(
            windows("file://my%20host/share").as_deref(),
            Ok("\\\\my host\\share")
        );
        // No drive: the root of the current drive, as Windows reads \x.
        assert_eq!(windows("file:///tmp/x").as_deref(), Ok("\\tmp\\x"));
    }

    #[test]
    fn errors_are_typed_and_name_the_uri() {
        let uri = "file:///tmp/a%2";
        assert_eq!(
            uri_to_path_in(uri, PathStyle::Posix),
            Err(ResourceError::BadEscape {
                uri: uri.into(),
                at: "%2".into()
            })
        );
        let msg = posix(uri).unwrap_err();
        assert!(msg.contains(uri) && msg.contains("%-escape"), "{msg}");
        assert_eq!(
            uri_to_path_in("http://x/y", PathStyle::Windows),
            Err(ResourceError::NotFileUri {
                uri: "http://x/y".into()
            })
        );
        assert!(matches!(
            uri_to_path_in("file://server/share", PathStyle::Posix),
            Err(ResourceError::RemoteHost { host, .. }) if host == "server"
        ));
    }

    #[test]
    fn folder_errors_name_the_folder_and_files() {
        let dir = std::env::temp_dir().join(format!("r2r-resources-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let err = load_machine(&dir).unwrap_err();
        assert_eq!(err, ResourceError::NoMachine { dir: dir.clone() });
        assert!(err.to_string().contains(&dir.display().to_string()));
        std::fs::write(dir.join("a.toml"), "").unwrap();
        std::fs::write(dir.join("b.toml"), "").unwrap();
        let msg = load_machine(&dir).unwrap_err().to_string();
        assert!(
            msg.contains("more than one") && msg.contains("a.toml, b.toml"),
            "{msg}"
        );
        std::fs::remove_file(dir.join("b.toml")).unwrap();
        std::fs::write(dir.join("a.toml"), "not = [toml").unwrap();
        let err = load_machine(&dir).unwrap_err();
        assert!(matches!(&err, ResourceError::Machine { path, .. } if path.ends_with("a.toml")));
        assert!(std::error::Error::source(&err).is_some());
        std::fs::write(
            dir.join(r2r_interface::component::SPEC_FILE),
            "kind = \"pid\"\n",
        )
        .unwrap();
        let msg = load_component(&dir).unwrap_err().to_string();
        assert!(
            msg.contains("\"pid\"") && msg.contains(&dir.display().to_string()),
            "{msg}"
        );
        let missing = dir.join("missing");
        assert!(matches!(
            load_machine(&missing),
            Err(ResourceError::ReadFolder { dir, .. }) if dir == missing
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn windows_plain_paths_and_rejects() {
        assert_eq!(windows("C:\\x\\y").as_deref(), Ok("C:\\x\\y"));
        assert_eq!(windows("C:/x/y").as_deref(), Ok("C:/x/y"));
        assert_eq!(windows("\\\\h\\s").as_deref(), Ok("\\\\h\\s"));
        assert!(windows("file://host").unwrap_err().contains("no share"));
        assert!(windows("file://host/").is_err());
        assert!(windows("file:x/y").unwrap_err().contains("absolute"));
        assert!(windows("file:///C:/%zz").is_err());
        assert!(windows("C:relative").is_err());
        assert!(windows("x\\y").is_err());
        assert!(windows("http://host/share").is_err());
        // C:x is not a drive root: a relative path on drive C.
        assert!(windows("file:C:x").is_err());
    }
}
