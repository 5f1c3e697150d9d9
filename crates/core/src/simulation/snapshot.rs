//! A snapshot of the stepping core and its byte format, written through
//! the crate's one codec (`crate::codec`). The FMI layer wraps it in its own
//! header (magic, version, GUID, checksum: docs/fmi.md).

use super::EndReason;
use crate::codec::{CodecError, Reader, Writer};
use crate::machine::{InvalidMachine, Machine, MachineError};
use crate::model::line::Modes;
use crate::model::{InputRamp, InputValues};
use crate::solver::{Checkpoint, Method, Norm, SolverError, SolverStats, Tolerances};
use std::fmt;

/// Everything needed to continue a run exactly as it would have continued:
/// the machine (tunable parameters as they are now), the method, the state,
/// the integrator's checkpoint (tolerances included), the inputs, the
/// episodes and the line's modes.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub(super) machine: Machine,
    pub(super) method: Method,
    pub(super) t: f64,
    pub(super) y: Vec<f64>,
    pub(super) solver: Checkpoint,
    pub(super) inputs: InputRamp,
    pub(super) slack: Vec<bool>,
    pub(super) supercritical: Vec<bool>,
    pub(super) end: Option<EndReason>,
    /// The line's discrete state (LINES.md §2, §5) and the side of each of
    /// its switches (`switches::line_side`), as `slack` for the spans.
    pub(super) modes: Modes,
    pub(super) line_sides: Vec<bool>,
}

/// Why a snapshot could not be read or restored.
#[derive(Debug, Clone, PartialEq)]
pub enum SnapshotError {
    Version(u64),
    Bytes(CodecError),
    /// The machine text inside does not parse or validate.
    Machine(InvalidMachine),
    MachineText(String),
    /// A snapshot of a machine with another state layout, rolls or spans.
    OtherLayout,
    Solver(SolverError),
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SnapshotError::Version(v) => write!(
                f,
                "snapshot format version {v} is not supported (expected {SNAPSHOT_VERSION})"
            ),
            SnapshotError::Bytes(e) => write!(f, "snapshot {e}"),
            SnapshotError::Machine(e) => write!(f, "snapshot corrupted: {e}"),
            SnapshotError::MachineText(e) => write!(f, "snapshot corrupted: {e}"),
            SnapshotError::OtherLayout => write!(
                f,
                "the snapshot belongs to a machine with another state layout, rolls or spans"
            ),
            SnapshotError::Solver(e) => write!(f, "snapshot: {e}"),
        }
    }
}

impl std::error::Error for SnapshotError {}

impl From<CodecError> for SnapshotError {
    fn from(e: CodecError) -> SnapshotError {
        SnapshotError::Bytes(e)
    }
}

/// Version 2: the method and the tolerances are part of the snapshot;
/// version 3: the rate inputs (`disturbance_rate`, `v_ref_rate`);
/// version 4: the dancers' loading inputs and the line's modes (dancer
/// stops, breaks: LINES.md §2, §5); version 5: the traction rolls' slips
/// among the modes (LINES.md §3); version 6: the braked rolls' modes (held
/// or turning, MODEL.md §2).
pub const SNAPSHOT_VERSION: u64 = 6;

pub(crate) fn write_inputs(w: &mut Writer, v: &InputValues) {
    w.f64s(&v.tau);
    w.f64s(&v.disturbance);
    w.f64(v.v_ref);
    w.f64s(&v.disturbance_rate);
    w.f64(v.v_ref_rate);
    w.f64s(&v.load);
}

pub(crate) fn read_inputs(r: &mut Reader) -> Result<InputValues, CodecError> {
    Ok(InputValues {
        tau: r.f64s()?,
        disturbance: r.f64s()?,
        v_ref: r.f64()?,
        disturbance_rate: r.f64s()?,
        v_ref_rate: r.f64()?,
        load: r.f64s()?,
    })
}

/// The line's modes: each dancer's stop as a byte (its `i8`), then the
/// breaks, then each traction roll's slip as a byte, then each braked
/// roll's mode as a byte.
pub(crate) fn write_modes(w: &mut Writer, m: &Modes) {
    let stops: Vec<u8> = m.stops.iter().map(|&s| s as u8).collect();
    w.bytes(&stops);
    w.bools(&m.broken);
    let slip: Vec<u8> = m.slip.iter().map(|&s| s as u8).collect();
    w.bytes(&slip);
    let brake: Vec<u8> = m.brake.iter().map(|&s| s as u8).collect();
    w.bytes(&brake);
}

/// Signed bytes each -1, 0 or +1 (`what` names them in the error).
fn signs(bytes: &[u8], what: &str) -> Result<Vec<i8>, CodecError> {
    bytes
        .iter()
        .map(|&b| match b as i8 {
            s @ -1..=1 => Ok(s),
            _ => Err(CodecError::Corrupted(what.into())),
        })
        .collect()
}

pub(crate) fn read_modes(r: &mut Reader) -> Result<Modes, CodecError> {
    let stops = signs(r.bytes()?, "dancer stop")?;
    let broken = r.bools()?;
    let slip = signs(r.bytes()?, "roll slip")?;
    let brake = signs(r.bytes()?, "roll brake")?;
    Ok(Modes {
        stops,
        broken,
        slip,
        brake,
    })
}

/// Why a run ended, as two u64: a code and the roll (winder at its core).
pub(crate) fn write_end(w: &mut Writer, end: Option<EndReason>) {
    let (code, roll) = match end {
        None => (0, 0),
        Some(EndReason::WinderAtCore { roll }) => (1, roll as u64),
        Some(EndReason::NonFinite) => (2, 0),
        Some(EndReason::StepSizeUnderflow) => (3, 0),
    };
    w.u64(code);
    w.u64(roll);
}

pub(crate) fn read_end(r: &mut Reader) -> Result<Option<EndReason>, CodecError> {
    Ok(match (r.u64()?, r.u64()?) {
        (0, _) => None,
        (1, roll) => Some(EndReason::WinderAtCore {
            roll: usize::try_from(roll).map_err(|_| CodecError::Corrupted("end roll".into()))?,
        }),
        (2, _) => Some(EndReason::NonFinite),
        (3, _) => Some(EndReason::StepSizeUnderflow),
        _ => return Err(CodecError::Corrupted("end code".into())),
    })
}

impl Snapshot {
    pub fn time(&self) -> f64 {
        self.t
    }

    pub fn machine(&self) -> &Machine {
        &self.machine
    }

    pub fn write(&self, w: &mut Writer) {
        w.u64(SNAPSHOT_VERSION);
        w.str(&self.machine.to_toml());
        w.u8(match self.method {
            Method::Rk43 => 0,
            Method::DormandPrince54 => 1,
            Method::Verner65 => 2,
        });
        w.f64(self.t);
        w.f64s(&self.y);
        let c = &self.solver;
        w.f64(c.tolerances.rtol);
        w.f64s(&c.tolerances.atol);
        w.u8(match c.tolerances.norm {
            Norm::Rms => 0,
            Norm::Max => 1,
        });
        w.f64(c.h_next);
        w.f64(c.err_old);
        w.bool(c.last_rejected);
        w.bool(c.derivative_valid);
        w.f64s(&c.derivative);
        w.f64(c.t_stop);
        w.u64(c.stats.rhs_evals);
        w.u64(c.stats.accepted);
        w.u64(c.stats.rejected);
        w.f64(self.inputs.t0);
        write_inputs(w, &self.inputs.value);
        write_inputs(w, &self.inputs.rate);
        w.bools(&self.slack);
        w.bools(&self.supercritical);
        write_end(w, self.end);
        write_modes(w, &self.modes);
        w.bools(&self.line_sides);
    }

    pub fn read(r: &mut Reader) -> Result<Snapshot, SnapshotError> {
        let version = r.u64()?;
        if version != SNAPSHOT_VERSION {
            return Err(SnapshotError::Version(version));
        }
        let machine = Machine::from_toml(r.str()?).map_err(|e| match e {
            MachineError::Invalid(e) => SnapshotError::Machine(e),
            MachineError::Parse(e) => SnapshotError::MachineText(e.to_string()),
        })?;
        let corrupted = |what: &str| CodecError::Corrupted(what.into());
        let method = match r.u8()? {
            0 => Method::Rk43,
            1 => Method::DormandPrince54,
            2 => Method::Verner65,
            _ => return Err(corrupted("method").into()),
        };
        let t = r.f64()?;
        let y = r.f64s()?;
        let tolerances = Tolerances {
            rtol: r.f64()?,
            atol: r.f64s()?,
            norm: match r.u8()? {
                0 => Norm::Rms,
                1 => Norm::Max,
                _ => return Err(corrupted("norm").into()),
            },
        };
        let solver = Checkpoint {
            tolerances,
            h_next: r.f64()?,
            err_old: r.f64()?,
            last_rejected: r.bool()?,
            derivative_valid: r.bool()?,
            derivative: r.f64s()?,
            t_stop: r.f64()?,
            stats: SolverStats {
                rhs_evals: r.u64()?,
                accepted: r.u64()?,
                rejected: r.u64()?,
            },
        };
        let inputs = InputRamp {
            t0: r.f64()?,
            value: read_inputs(r)?,
            rate: read_inputs(r)?,
        };
        let slack = r.bools()?;
        let supercritical = r.bools()?;
        let end = read_end(r)?;
        let modes = read_modes(r)?;
        let line_sides = r.bools()?;
        Ok(Snapshot {
            machine,
            method,
            t,
            y,
            solver,
            inputs,
            slack,
            supercritical,
            end,
            modes,
            line_sides,
        })
    }

    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(64 + 8 * (3 * self.y.len()));
        self.write(&mut w);
        w.into_bytes()
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Snapshot, SnapshotError> {
        let mut r = Reader::new(bytes);
        let s = Snapshot::read(&mut r)?;
        r.finish()?;
        Ok(s)
    }
}
