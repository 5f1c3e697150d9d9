//! TEMPORARY stand-in for the stepping core on the `fmi` branch, with the API
//! of COMMON.md, so the FMI layer compiles until the real one is merged.

use crate::machine::{FieldError, Machine};
use crate::model::{InputRamp, InputValues, Model, Outputs, RollOutputs, SpanOutputs};
use crate::solver::SolverStats;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoticeKind {
    Slack,
    Supercritical,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Notice {
    pub span: usize,
    pub kind: NoticeKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndReason {
    WinderAtCore { roll: usize },
    NonFinite,
}

#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    Ok,
    Warning(Vec<Notice>),
    Discard(EndReason),
}

#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    InvalidStep(String),
    Terminated,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    t: f64,
    y: Vec<f64>,
}

impl Snapshot {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = self.t.to_le_bytes().to_vec();
        for v in &self.y {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b
    }
    pub fn from_bytes(b: &[u8]) -> Result<Snapshot, String> {
        if b.len() % 8 != 0 || b.is_empty() {
            return Err("bad snapshot".into());
        }
        let mut it = b
            .chunks(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])));
        let t = it.next().unwrap_or(0.0);
        Ok(Snapshot { t, y: it.collect() })
    }
}

pub struct Simulation {
    model: Model,
    t: f64,
    y: Vec<f64>,
    outputs: Outputs,
}

impl Simulation {
    pub fn new(machine: Machine, start_time: f64, rtol: f64) -> Result<Simulation, Vec<FieldError>> {
        let _ = rtol;
        let model = Model::new(machine)?;
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        let outputs = Outputs {
            spans: vec![SpanOutputs::default(); model.machine().spans.len()],
            rolls: vec![RollOutputs::default(); model.machine().rolls.len()],
        };
        let mut s = Simulation { model, t: start_time, y, outputs };
        s.model.outputs(s.t, &s.y, &mut s.outputs);
        Ok(s)
    }
    pub fn time(&self) -> f64 {
        self.t
    }
    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
    pub fn set_inputs(&mut self, value: InputValues, rate: InputValues) {
        self.model.set_inputs(InputRamp { t0: self.t, value, rate });
    }
    pub fn do_step(&mut self, h: f64) -> Result<StepOutcome, SimError> {
        if !(h > 0.0) {
            return Err(SimError::InvalidStep("h".into()));
        }
        self.t += h;
        self.model.outputs(self.t, &self.y, &mut self.outputs);
        Ok(StepOutcome::Ok)
    }
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }
    pub fn state(&self) -> &[f64] {
        &self.y
    }
    pub fn snapshot(&self) -> Snapshot {
        Snapshot { t: self.t, y: self.y.clone() }
    }
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), String> {
        self.t = s.t;
        self.y = s.y.clone();
        self.model.outputs(self.t, &self.y, &mut self.outputs);
        Ok(())
    }
    pub fn stats(&self) -> SolverStats {
        SolverStats::default()
    }
    pub fn terminated(&self) -> Option<EndReason> {
        None
    }
}
