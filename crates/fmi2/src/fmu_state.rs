//! A complete copy of an instance's state (fmi2GetFMUstate) and its byte
//! format (fmi2SerializeFMUstate), described in docs/fmi.md:
//!
//! ```text
//! magic "R2RWSTAT" | version u32 | GUID length u64 | GUID | payload length u64
//! | SHA-256 of the payload (32 bytes) | payload
//! ```
//!
//! all integers little-endian, written with the crate's one codec
//! (`r2r_core::codec`), which also writes the simulation snapshot inside.
//! No `unsafe` here.

use super::state_machine::{FmiState, MeState};
use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::exchange::ExchangeSnapshot;
use r2r_core::machine::{FieldError, Machine, Value};
use r2r_core::model::InputValues;
use r2r_core::simulation::{Snapshot, SnapshotError};
use sha2::{Digest, Sha256};
use std::fmt;

/// Why a serialized state was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    TooShort,
    WrongMagic,
    Version(u32),
    /// The GUID inside (another machine's).
    OtherMachine {
        found: String,
        expected: String,
    },
    Bytes(CodecError),
    ChecksumMismatch,
    /// A count that does not fit this machine.
    Count {
        what: &'static str,
        found: usize,
        expected: usize,
    },
    Parameter(FieldError),
    Snapshot(SnapshotError),
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StateError::TooShort => write!(f, "too short for a serialized FMU state"),
            StateError::WrongMagic => {
                write!(f, "not a serialized state of this FMU (wrong magic number)")
            }
            StateError::Version(v) => write!(
                f,
                "format version {v}, this FMU reads version {FORMAT_VERSION}"
            ),
            StateError::OtherMachine { found, expected } => write!(
                f,
                "the state belongs to another machine (GUID {found}, this FMU is {expected})"
            ),
            StateError::Bytes(CodecError::Truncated) => {
                write!(f, "the serialized state is truncated")
            }
            StateError::Bytes(CodecError::TrailingBytes) => {
                write!(f, "the serialized state has trailing bytes")
            }
            StateError::Bytes(e) => write!(f, "the serialized state is {e}"),
            StateError::ChecksumMismatch => {
                write!(f, "the serialized state is corrupted (checksum mismatch)")
            }
            StateError::Count {
                what,
                found,
                expected,
            } => write!(f, "{what}: {found} values, this machine has {expected}"),
            StateError::Parameter(e) => write!(f, "cannot restore parameter {e}"),
            StateError::Snapshot(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for StateError {}

impl From<CodecError> for StateError {
    fn from(e: CodecError) -> StateError {
        StateError::Bytes(e)
    }
}

pub const MAGIC: &[u8; 8] = b"R2RWSTAT";
/// Version 2: one length width (u64) and the snapshot carries the
/// tolerances (no separate origin machine); version 3: the rate inputs;
/// version 4: the dancers' loads and the line's modes (dancer stops,
/// breaks: LINES.md §2, §5), inside the core's snapshots; version 5: the
/// traction rolls' slips among those modes (LINES.md §3); version 6: the
/// braked rolls' modes (held or turning, MODEL.md §2).
pub const FORMAT_VERSION: u32 = 6;

/// The stepping core, or before it exists the parameters set so far.
// One value per fmi2GetFMUstate, not per step: the machine's size does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Core {
    /// Before fmi2ExitInitializationMode: the parameters (not yet validated
    /// as a whole).
    Setup(Machine),
    /// After it: the simulation's snapshot (machine included).
    Running(Box<Snapshot>),
    /// A Model Exchange run: its snapshot and mode (Event Mode,
    /// Continuous-Time Mode or Terminated).
    Exchange(Box<ExchangeSnapshot>, MeState),
    /// A hosted component's state (`r2r_interface::component`, its own bytes).
    Component(Vec<u8>),
}

/// Everything that decides what the instance does next.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuState {
    pub fmi_state: FmiState,
    pub core: Core,
    pub inputs: InputValues,
    /// Input derivatives pending for the next fmi2DoStep.
    pub rates: InputValues,
    pub start_time: f64,
    pub tolerance: Option<f64>,
    pub stop_time: Option<f64>,
    pub terminated: bool,
    pub last_successful_time: f64,
    pub last_step_status: u32,
}

/// Every parameter in table order: a type tag and 8 bytes.
fn write_parameters(w: &mut Writer, m: &Machine) {
    let values: Vec<Value> = m
        .parameter_list()
        .iter()
        .filter_map(|p| m.parameter(p.at))
        .collect();
    w.len(values.len());
    for v in values {
        w.value(v);
    }
}

fn read_parameters(r: &mut Reader, base: &Machine) -> Result<Machine, StateError> {
    let list = base.parameter_list();
    let n = r.len(9)?;
    if n != list.len() {
        return Err(StateError::Count {
            what: "parameters",
            found: n,
            expected: list.len(),
        });
    }
    let mut machine = base.clone();
    for p in list {
        let value = r.value()?;
        machine
            .set_parameter(p.at, value)
            .map_err(StateError::Parameter)?;
    }
    Ok(machine)
}

fn write_values(w: &mut Writer, u: &InputValues) {
    w.f64s(&u.tau);
    w.f64s(&u.disturbance);
    w.f64(u.v_ref);
    w.f64s(&u.disturbance_rate);
    w.f64(u.v_ref_rate);
    w.f64s(&u.load);
}

fn read_vec(r: &mut Reader, expected: usize, what: &'static str) -> Result<Vec<f64>, StateError> {
    let v = r.f64s()?;
    if v.len() != expected {
        return Err(StateError::Count {
            what,
            found: v.len(),
            expected,
        });
    }
    Ok(v)
}

fn read_values(r: &mut Reader, rolls: usize, spans: usize) -> Result<InputValues, StateError> {
    Ok(InputValues {
        tau: read_vec(r, rolls, "torques")?,
        disturbance: read_vec(r, spans, "disturbances")?,
        v_ref: r.f64()?,
        disturbance_rate: read_vec(r, spans, "disturbance rates")?,
        v_ref_rate: r.f64()?,
        load: read_vec(r, rolls, "loads")?,
    })
}

impl FmuState {
    /// The serialized form, tied to the machine's GUID.
    pub fn to_bytes(&self, guid: &str) -> Vec<u8> {
        let mut w = Writer::new();
        w.u8(self.fmi_state.to_byte());
        w.f64(self.start_time);
        w.opt_f64(self.tolerance);
        w.opt_f64(self.stop_time);
        w.bool(self.terminated);
        w.f64(self.last_successful_time);
        w.u32(self.last_step_status);
        write_values(&mut w, &self.inputs);
        write_values(&mut w, &self.rates);
        match &self.core {
            Core::Setup(m) => {
                w.u8(0);
                write_parameters(&mut w, m);
            }
            Core::Running(s) => {
                w.u8(1);
                s.write(&mut w);
            }
            Core::Exchange(s, mode) => {
                w.u8(2);
                w.u8(mode.to_byte());
                w.bytes(&s.to_bytes());
            }
            Core::Component(bytes) => {
                w.u8(3);
                w.bytes(bytes);
            }
        }
        let payload = w.into_bytes();

        let mut out = Writer::with_capacity(payload.len() + 96);
        out.raw(MAGIC);
        out.u32(FORMAT_VERSION);
        out.str(guid);
        out.len(payload.len());
        out.raw(&Sha256::digest(&payload));
        out.raw(&payload);
        out.into_bytes()
    }

    /// Reads a serialized state of the machine `base` (the one this FMU was
    /// built from, GUID `guid`), refusing other versions, other machines,
    /// truncated or corrupted buffers.
    pub fn from_bytes(bytes: &[u8], guid: &str, base: &Machine) -> Result<FmuState, StateError> {
        let mut r = Reader::new(bytes);
        if r.raw(MAGIC.len()).map_err(|_| StateError::TooShort)? != MAGIC {
            return Err(StateError::WrongMagic);
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(StateError::Version(version));
        }
        let g = r
            .bytes()
            .map_err(|_| CodecError::Corrupted("GUID length".into()))?;
        if g != guid.as_bytes() {
            return Err(StateError::OtherMachine {
                found: String::from_utf8_lossy(g).into_owned(),
                expected: guid.to_string(),
            });
        }
        let plen = r.u64()?;
        let sum: [u8; 32] = r.array()?;
        let rest = r.remaining();
        if plen != rest as u64 {
            return Err(StateError::Bytes(if (plen as u128) > rest as u128 {
                CodecError::Truncated
            } else {
                CodecError::TrailingBytes
            }));
        }
        let payload = r.raw(rest)?;
        if Sha256::digest(payload).as_slice() != sum {
            return Err(StateError::ChecksumMismatch);
        }

        let mut p = Reader::new(payload);
        let fmi_state = FmiState::from_byte(p.u8()?)
            .ok_or_else(|| CodecError::Corrupted("FMI state byte".into()))?;
        let start_time = p.f64()?;
        let tolerance = p.opt_f64()?;
        let stop_time = p.opt_f64()?;
        let terminated = p.bool()?;
        let last_successful_time = p.f64()?;
        let last_step_status = p.u32()?;
        let (nr, ns) = (base.rolls.len(), base.spans.len());
        let inputs = read_values(&mut p, nr, ns)?;
        let rates = read_values(&mut p, nr, ns)?;
        let core = match p.u8()? {
            0 => Core::Setup(read_parameters(&mut p, base)?),
            1 => Core::Running(Box::new(
                Snapshot::read(&mut p).map_err(StateError::Snapshot)?,
            )),
            2 => {
                let mode = MeState::from_byte(p.u8()?)
                    .ok_or_else(|| CodecError::Corrupted("Model Exchange mode byte".into()))?;
                let snap = ExchangeSnapshot::from_bytes(p.bytes()?)
                    .map_err(|e| CodecError::Corrupted(format!("Model Exchange snapshot: {e}")))?;
                Core::Exchange(Box::new(snap), mode)
            }
            3 => Core::Component(p.bytes()?.to_vec()),
            t => return Err(CodecError::Corrupted(format!("core tag {t}")).into()),
        };
        p.finish()?;
        Ok(FmuState {
            fmi_state,
            core,
            inputs,
            rates,
            start_time,
            tolerance,
            stop_time,
            terminated,
            last_successful_time,
            last_step_status,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use r2r_core::model::start_inputs;
    use r2r_core::simulation::Simulation;

    fn sample(core: Core) -> (Machine, FmuState) {
        let m = Machine::preset("two_span").expect("preset");
        let s = FmuState {
            fmi_state: FmiState::InitializationMode,
            core,
            inputs: start_inputs(&m),
            rates: InputValues::zeros(3, 2),
            start_time: 0.5,
            tolerance: Some(1e-7),
            stop_time: None,
            terminated: false,
            last_successful_time: 0.5,
            last_step_status: 0,
        };
        (m, s)
    }

    #[test]
    fn round_trip_and_refusals() {
        let mut changed = Machine::preset("two_span").expect("preset");
        changed.spans[1].x_probe = 0.3;
        changed.parameters.n = 17;
        let mut sim = Simulation::new(changed.clone(), 0.0, 1e-6).expect("valid");
        sim.do_step(1e-3).expect("step");
        let mut ex = r2r_core::exchange::Exchange::new(changed.clone(), 0.0).expect("valid");
        ex.set_time(1e-3).expect("finite");
        for core in [
            Core::Setup(changed),
            Core::Running(Box::new(sim.snapshot())),
            Core::Exchange(Box::new(ex.snapshot()), MeState::ContinuousTimeMode),
            Core::Component(vec![1, 2, 3, 250]),
        ] {
            let (m, s) = sample(core);
            let b = s.to_bytes("{g}");
            let back = FmuState::from_bytes(&b, "{g}", &m).expect("round trip");
            assert!(back == s);
            assert!(FmuState::from_bytes(&b, "{other}", &m)
                .unwrap_err()
                .to_string()
                .contains("another machine"));
            for cut in [0, 5, 20, b.len() - 1] {
                assert!(
                    FmuState::from_bytes(&b[..cut], "{g}", &m).is_err(),
                    "cut {cut}"
                );
            }
            let mut bad = b.clone();
            let last = bad.len() - 3;
            bad[last] ^= 0x40;
            assert!(FmuState::from_bytes(&bad, "{g}", &m)
                .unwrap_err()
                .to_string()
                .contains("checksum"));
            let mut v2 = b.clone();
            v2[8] = 7;
            assert!(FmuState::from_bytes(&v2, "{g}", &m)
                .unwrap_err()
                .to_string()
                .contains("version"));
        }
    }
}
