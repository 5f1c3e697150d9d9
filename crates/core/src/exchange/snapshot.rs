//! Snapshot of a Model Exchange run and its byte format (little-endian,
//! versioned), for `fmi2GetFMUstate` and `fmi2SerializeFMUstate`. The FMI
//! layer wraps the bytes with its own header, as for the CS snapshot of
//! `crate::simulation` (whose codec is private to that module).

use crate::codec::{CodecError, Reader, Writer};
use crate::machine::Machine;
use crate::model::line::Modes;
use crate::model::InputValues;
use crate::simulation::{
    read_end, read_inputs, read_modes, write_end, write_inputs, write_modes, EndReason,
};

/// Everything an [`super::Exchange`] needs to continue exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct ExchangeSnapshot {
    /// Parameters as they are now (tunable ones may have changed).
    pub(super) machine: Machine,
    pub(super) t: f64,
    pub(super) y: Vec<f64>,
    pub(super) inputs: InputValues,
    pub(super) slack: Vec<bool>,
    pub(super) supercritical: Vec<bool>,
    pub(super) end: Option<EndReason>,
    /// The line's discrete state (LINES.md §2, §5).
    pub(super) modes: Modes,
}

/// Distinguishes an ME snapshot from a CS one (whose stream starts with
/// its version, a small integer); the last byte is the ME version (2: the
/// rate inputs; 3: the dancers' loads and the line's modes; 4: the traction
/// rolls' slips among the modes; 5: the braked rolls' modes).
const MAGIC: u64 = u64::from_le_bytes(*b"r2r-ME\0\x05");

impl ExchangeSnapshot {
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The machine of the run (its parameters when the snapshot was taken).
    pub fn machine(&self) -> &Machine {
        &self.machine
    }

    /// The bytes of the snapshot, in the crate's one codec (src/codec.rs).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(256 + 8 * self.y.len());
        w.u64(MAGIC);
        w.str(&self.machine.to_toml());
        w.f64(self.t);
        w.f64s(&self.y);
        write_inputs(&mut w, &self.inputs);
        w.bools(&self.slack);
        w.bools(&self.supercritical);
        write_end(&mut w, self.end);
        write_modes(&mut w, &self.modes);
        w.into_bytes()
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<ExchangeSnapshot, String> {
        let corrupted = |e: CodecError| format!("snapshot corrupted: {e}");
        let mut r = Reader::new(bytes);
        if r.u64().map_err(corrupted)? != MAGIC {
            return Err("not a Model Exchange snapshot of this FMU version".into());
        }
        let toml = r.str().map_err(corrupted)?;
        let machine = Machine::from_toml(toml).map_err(|e| format!("snapshot corrupted: {e}"))?;
        let t = r.f64().map_err(corrupted)?;
        let y = r.f64s().map_err(corrupted)?;
        let inputs = read_inputs(&mut r).map_err(corrupted)?;
        let slack = r.bools().map_err(corrupted)?;
        let supercritical = r.bools().map_err(corrupted)?;
        let end = read_end(&mut r).map_err(corrupted)?;
        let modes = read_modes(&mut r).map_err(corrupted)?;
        if let Some(EndReason::WinderAtCore { roll }) = end {
            if roll >= machine.rolls.len() {
                return Err(format!("snapshot corrupted (end of web at roll {roll})"));
            }
        }
        r.finish().map_err(corrupted)?;
        Ok(ExchangeSnapshot {
            machine,
            t,
            y,
            inputs,
            slack,
            supercritical,
            end,
            modes,
        })
    }
}
