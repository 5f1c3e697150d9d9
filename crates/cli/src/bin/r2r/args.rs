//! Command-line arguments: `--flag value`, `--flag=value`, repeated
//! `--set NAME=VALUE`, one positional machine.

use r2r_core::numbers::repr;
use r2r_core::Machine;
use r2r_interface::VariableTable;
use std::collections::BTreeMap;

/// Why a command gives no result: help asked for, a usage error (exit 2),
/// or a refused machine or a failed analysis (exit 1).
#[derive(Debug)]
pub enum CliError {
    Help(String),
    Usage(String),
    Failed(String),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Format {
    Csv,
    Json,
}

/// Parsed arguments of one command.
pub struct Args {
    pub machine: Option<String>,
    pub sets: Vec<String>,
    pub flags: BTreeMap<String, String>,
    pub format: Format,
}

impl Args {
    /// `allowed`: the command's flags (besides --set, --format, --help).
    pub fn parse(argv: &[String], allowed: &[&str], help: &str) -> Result<Args, CliError> {
        let mut a = Args {
            machine: None,
            sets: Vec::new(),
            flags: BTreeMap::new(),
            format: Format::Csv,
        };
        let mut i = 0;
        while i < argv.len() {
            let arg = &argv[i];
            i += 1;
            if arg == "--help" || arg == "-h" {
                return Err(CliError::Help(help.to_string()));
            }
            if let Some(flag) = arg.strip_prefix("--") {
                let (name, value) = match flag.split_once('=') {
                    Some((n, v)) => (n.to_string(), v.to_string()),
                    None => {
                        let v = argv
                            .get(i)
                            .cloned()
                            .ok_or_else(|| CliError::Usage(format!("--{flag} needs a value")))?;
                        i += 1;
                        (flag.to_string(), v)
                    }
                };
                match name.as_str() {
                    "set" => a.sets.push(value),
                    "format" => {
                        a.format = match value.as_str() {
                            "csv" => Format::Csv,
                            "json" => Format::Json,
                            _ => {
                                return Err(CliError::Usage(format!(
                                    "--format {value}: must be csv or json"
                                )))
                            }
                        }
                    }
                    n if allowed.contains(&n) => {
                        a.flags.insert(name, value);
                    }
                    _ => return Err(CliError::Usage(format!("unknown option --{name}"))),
                }
            } else if a.machine.is_none() {
                a.machine = Some(arg.clone());
            } else {
                return Err(CliError::Usage(format!("unexpected argument '{arg}'")));
            }
        }
        Ok(a)
    }

    /// The machine (preset name or TOML path) with every `--set` applied
    /// through the FMU's own variable table, validated.
    pub fn machine(&self) -> Result<Machine, CliError> {
        let arg = self.machine.as_deref().ok_or_else(|| {
            CliError::Usage("no machine given (a preset name or a TOML path)".into())
        })?;
        let mut machine = match Machine::preset(arg) {
            Some(m) => m,
            None => {
                let text = std::fs::read_to_string(arg).map_err(|e| {
                    CliError::Failed(format!(
                        "{arg}: not a preset (one_span, two_span, uflex) and not readable: {e}"
                    ))
                })?;
                Machine::from_toml(&text).map_err(|e| CliError::Failed(format!("{arg}: {e}")))?
            }
        };
        let vars = VariableTable::new(&machine);
        for s in &self.sets {
            let (name, value) = s
                .split_once('=')
                .ok_or_else(|| CliError::Usage(format!("--set {s}: expected NAME=VALUE")))?;
            vars.set_parameter_text(&mut machine, name.trim(), value.trim())
                .map_err(|e| CliError::Failed(format!("--set {s}: {e}")))?;
        }
        machine
            .validate()
            .map_err(|e| CliError::Failed(e.to_string()))?;
        Ok(machine)
    }

    pub fn f64_or(&self, name: &str, default: f64) -> Result<f64, CliError> {
        match self.flags.get(name) {
            None => Ok(default),
            Some(v) => v
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| CliError::Usage(format!("--{name} {v}: not a finite number"))),
        }
    }

    pub fn usize_or(&self, name: &str, default: usize) -> Result<usize, CliError> {
        match self.flags.get(name) {
            None => Ok(default),
            Some(v) => v
                .trim()
                .parse::<usize>()
                .map_err(|_| CliError::Usage(format!("--{name} {v}: not a non-negative integer"))),
        }
    }

    pub fn str(&self, name: &str) -> Option<&str> {
        self.flags.get(name).map(String::as_str)
    }
}

/// A number as text that reads back bit for bit, in the shortest form a
/// person reads (`r2r_core::numbers::repr`: `520.8465766639872`, `0`,
/// `1e-05`). NaN and the infinities, which JSON cannot hold, are null in
/// JSON; in CSV `nan`, `inf`, `-inf`.
pub fn num(x: f64, format: Format) -> String {
    if !x.is_finite() && format == Format::Json {
        "null".into()
    } else {
        repr(x)
    }
}

/// A table as CSV (header row) or JSON (`{"columns": [...], "rows": [[...]]}`).
pub fn table(columns: &[String], rows: &[Vec<f64>], format: Format) -> String {
    let mut s = String::new();
    match format {
        Format::Csv => {
            s.push_str(&columns.join(","));
            s.push('\n');
            for r in rows {
                let cells: Vec<String> = r.iter().map(|x| num(*x, format)).collect();
                s.push_str(&cells.join(","));
                s.push('\n');
            }
        }
        Format::Json => {
            let cols: Vec<String> = columns.iter().map(|c| json_str(c)).collect();
            s.push_str(&format!("{{\"columns\":[{}],\"rows\":[", cols.join(",")));
            let rows: Vec<String> = rows
                .iter()
                .map(|r| {
                    let cells: Vec<String> = r.iter().map(|x| num(*x, format)).collect();
                    format!("[{}]", cells.join(","))
                })
                .collect();
            s.push_str(&rows.join(","));
            s.push_str("]}\n");
        }
    }
    s
}

pub fn json_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}
