//! A complete copy of an instance's state (fmi2GetFMUstate) and its byte
//! format (fmi2SerializeFMUstate), described in docs/fmi.md:
//!
//! ```text
//! magic "R2RWSTAT" | version u32 | GUID length u32 | GUID | payload length u64
//! | SHA-256 of the payload (32 bytes) | payload
//! ```
//!
//! all integers little-endian. No `unsafe` here.

use super::state_machine::FmiState;
use super::variables::{read_parameter, write_parameter, Value, VariableTable};
use crate::machine::Machine;
use crate::model::InputValues;
use crate::simulation::Snapshot;
use sha2::{Digest, Sha256};

pub const MAGIC: &[u8; 8] = b"R2RWSTAT";
pub const FORMAT_VERSION: u32 = 1;

/// Everything that decides what the instance does next.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuState {
    pub fmi_state: FmiState,
    /// The current parameters.
    pub machine: Machine,
    pub inputs: InputValues,
    /// Input derivatives pending for the next fmi2DoStep.
    pub rates: InputValues,
    pub start_time: f64,
    pub tolerance: Option<f64>,
    pub stop_time: Option<f64>,
    pub terminated: bool,
    pub last_successful_time: f64,
    pub last_step_status: u32,
    /// The stepping core once initialization has been left: the machine
    /// and relative tolerance it was built with, and its snapshot.
    pub sim: Option<(Machine, f64, Snapshot)>,
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn f64(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn opt_f64(&mut self, x: Option<f64>) {
        self.u8(u8::from(x.is_some()));
        self.f64(x.unwrap_or(0.0));
    }
    /// Every parameter in table order: a type tag and 8 bytes.
    fn parameters(&mut self, table: &VariableTable, m: &Machine) {
        let params: Vec<Value> = table
            .parameters()
            .filter_map(|v| read_parameter(m, v.binding))
            .collect();
        self.u32(params.len() as u32);
        for p in params {
            match p {
                Value::Real(x) => {
                    self.u8(0);
                    self.f64(x);
                }
                Value::Integer(i) => {
                    self.u8(1);
                    self.u64(i as u64);
                }
                Value::Boolean(b) => {
                    self.u8(2);
                    self.u64(u64::from(b));
                }
            }
        }
    }

    fn values(&mut self, u: &InputValues) {
        self.u32(u.tau.len() as u32);
        u.tau.iter().for_each(|&x| self.f64(x));
        self.u32(u.disturbance.len() as u32);
        u.disturbance.iter().for_each(|&x| self.f64(x));
        self.f64(u.v_ref);
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        match end {
            Some(e) => {
                let s = &self.bytes[self.at..e];
                self.at = e;
                Ok(s)
            }
            None => Err("the serialized state is truncated".into()),
        }
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    fn flag(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("invalid flag byte {b}")),
        }
    }
    fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        let some = self.flag()?;
        let x = self.f64()?;
        Ok(some.then_some(x))
    }
    fn f64s(&mut self, expected: usize, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u32()? as usize;
        if n != expected {
            return Err(format!("{what}: {n} values, this machine has {expected}"));
        }
        (0..n).map(|_| self.f64()).collect()
    }
    fn parameters(&mut self, table: &VariableTable, base: &Machine) -> Result<Machine, String> {
        let np = self.u32()? as usize;
        let params: Vec<_> = table.parameters().collect();
        if np != params.len() {
            return Err(format!(
                "{np} parameters, this machine has {}",
                params.len()
            ));
        }
        let mut machine = base.clone();
        for v in params {
            let tag = self.u8()?;
            let raw = self.array::<8>()?;
            let value = match tag {
                0 => Value::Real(f64::from_le_bytes(raw)),
                1 => Value::Integer(u64::from_le_bytes(raw) as i64),
                2 => Value::Boolean(u64::from_le_bytes(raw) != 0),
                t => return Err(format!("invalid value tag {t}")),
            };
            if !write_parameter(&mut machine, v.binding, value) {
                return Err(format!("cannot restore parameter {}", v.name));
            }
        }
        Ok(machine)
    }

    fn values(&mut self, rolls: usize, spans: usize) -> Result<InputValues, String> {
        Ok(InputValues {
            tau: self.f64s(rolls, "torques")?,
            disturbance: self.f64s(spans, "disturbances")?,
            v_ref: self.f64()?,
        })
    }
}

impl FmuState {
    /// The serialized form, tied to the machine's GUID.
    pub fn to_bytes(&self, guid: &str, table: &VariableTable) -> Vec<u8> {
        let mut w = Writer(Vec::new());
        w.u8(self.fmi_state.to_byte());
        w.f64(self.start_time);
        w.opt_f64(self.tolerance);
        w.opt_f64(self.stop_time);
        w.u8(u8::from(self.terminated));
        w.f64(self.last_successful_time);
        w.u32(self.last_step_status);
        w.parameters(table, &self.machine);
        w.values(&self.inputs);
        w.values(&self.rates);
        match &self.sim {
            Some((origin, rtol, s)) => {
                w.u8(1);
                w.parameters(table, origin);
                w.f64(*rtol);
                let b = s.to_bytes();
                w.u64(b.len() as u64);
                w.0.extend_from_slice(&b);
            }
            None => w.u8(0),
        }
        let payload = w.0;

        let mut out = Writer(Vec::with_capacity(payload.len() + 96));
        out.0.extend_from_slice(MAGIC);
        out.u32(FORMAT_VERSION);
        out.u32(guid.len() as u32);
        out.0.extend_from_slice(guid.as_bytes());
        out.u64(payload.len() as u64);
        out.0.extend_from_slice(&Sha256::digest(&payload));
        out.0.extend_from_slice(&payload);
        out.0
    }

    /// Reads a serialized state of the machine `base` (whose table and GUID
    /// are given), refusing other versions, other machines, truncated or
    /// corrupted buffers.
    pub fn from_bytes(
        bytes: &[u8],
        guid: &str,
        table: &VariableTable,
        base: &Machine,
    ) -> Result<FmuState, String> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(MAGIC.len())
            .map_err(|_| "too short for a serialized FMU state".to_string())?
            != MAGIC
        {
            return Err("not a serialized state of this FMU (wrong magic number)".into());
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let glen = r.u32()? as usize;
        if glen > 256 {
            return Err("the serialized state is corrupted (GUID length)".into());
        }
        let g = r.take(glen)?;
        if g != guid.as_bytes() {
            return Err(format!(
                "the state belongs to another machine (GUID {}, this FMU is {guid})",
                String::from_utf8_lossy(g)
            ));
        }
        let plen = r.u64()?;
        let sum: [u8; 32] = r.array()?;
        let rest = bytes.len() - r.at;
        if plen != rest as u64 {
            return Err(if (plen as u128) > rest as u128 {
                "the serialized state is truncated".into()
            } else {
                "the serialized state has trailing bytes".into()
            });
        }
        let payload = r.take(rest)?;
        if Sha256::digest(payload).as_slice() != sum {
            return Err("the serialized state is corrupted (checksum mismatch)".into());
        }

        let mut p = Reader {
            bytes: payload,
            at: 0,
        };
        let fmi_state = FmiState::from_byte(p.u8()?).ok_or("invalid FMI state byte")?;
        let start_time = p.f64()?;
        let tolerance = p.opt_f64()?;
        let stop_time = p.opt_f64()?;
        let terminated = p.flag()?;
        let last_successful_time = p.f64()?;
        let last_step_status = p.u32()?;
        let machine = p.parameters(table, base)?;
        let (nr, ns) = (base.rolls.len(), base.spans.len());
        let inputs = p.values(nr, ns)?;
        let rates = p.values(nr, ns)?;
        let sim = if p.flag()? {
            let origin = p.parameters(table, base)?;
            let rtol = p.f64()?;
            let n = usize::try_from(p.u64()?).map_err(|_| "snapshot length".to_string())?;
            Some((origin, rtol, Snapshot::from_bytes(p.take(n)?)?))
        } else {
            None
        };
        if p.at != payload.len() {
            return Err("the serialized state has trailing bytes".into());
        }
        Ok(FmuState {
            fmi_state,
            machine,
            inputs,
            rates,
            start_time,
            tolerance,
            stop_time,
            terminated,
            last_successful_time,
            last_step_status,
            sim,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::start_inputs;

    fn sample() -> (Machine, VariableTable, FmuState) {
        let m = Machine::preset("two_span").expect("preset");
        let t = VariableTable::new(&m);
        let mut changed = m.clone();
        changed.spans[1].x_probe = 0.3;
        changed.parameters.n = 17;
        let s = FmuState {
            fmi_state: FmiState::InitializationMode,
            machine: changed,
            inputs: start_inputs(&m),
            rates: InputValues::zeros(3, 2),
            start_time: 0.5,
            tolerance: Some(1e-7),
            stop_time: None,
            terminated: false,
            last_successful_time: 0.5,
            last_step_status: 0,
            sim: None,
        };
        (m, t, s)
    }

    #[test]
    fn round_trip_and_refusals() {
        let (m, t, s) = sample();
        let b = s.to_bytes("{g}", &t);
        let back = FmuState::from_bytes(&b, "{g}", &t, &m).expect("round trip");
        assert!(back == s);
        assert!(FmuState::from_bytes(&b, "{other}", &t, &m)
            .unwrap_err()
            .contains("another machine"));
        for cut in [0, 5, 20, b.len() - 1] {
            assert!(
                FmuState::from_bytes(&b[..cut], "{g}", &t, &m).is_err(),
                "cut {cut}"
            );
        }
        let mut bad = b.clone();
        let last = bad.len() - 3;
        bad[last] ^= 0x40;
        assert!(FmuState::from_bytes(&bad, "{g}", &t, &m)
            .unwrap_err()
            .contains("checksum"));
        let mut v2 = b.clone();
        v2[8] = 2;
        assert!(FmuState::from_bytes(&v2, "{g}", &t, &m)
            .unwrap_err()
            .contains("version"));
    }
}
