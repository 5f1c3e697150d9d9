//! FMU states of an instance (fmi2GetFMUstate, fmi2SetFMUstate and the
//! serialization): what a state holds and how it is set back; the byte
//! format is `crate::fmu_state`'s.

use super::{Instance, Kind, Phase, OK};
use crate::fmu_state::{Core, FmuState};
use crate::state_machine::{FmiState, MeState};
use fmi_sys::fmi2::fmi2Status;
use r2r_core::exchange::Exchange;
use r2r_core::simulation::Simulation;

impl Instance {
    pub fn get_fmu_state(&self) -> FmuState {
        FmuState {
            fmi_state: self.state,
            core: match (&self.component, &self.phase) {
                (Some(c), _) => Core::Component(c.save()),
                (None, phase) => match phase {
                    Phase::Setup { machine, .. } => Core::Setup(machine.clone()),
                    Phase::Running(sim) => Core::Running(Box::new(sim.snapshot())),
                    Phase::Exchange(ex) => Core::Exchange(Box::new(ex.snapshot()), self.me_state),
                },
            },
            inputs: self.inputs.clone(),
            rates: self.rates.clone(),
            start_time: self.start_time,
            tolerance: self.tolerance,
            stop_time: self.stop_time,
            terminated: self.terminated,
            last_successful_time: self.last_successful_time,
            last_step_status: self.last_step_status,
        }
    }

    /// What a state holds of the FMI record for plant and component alike:
    /// the machine's state, the experiment's times, the last step's outcome.
    pub(crate) fn restore_fmi_record(&mut self, s: &FmuState) {
        self.state = s.fmi_state;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.terminated = s.terminated;
        self.last_successful_time = s.last_successful_time;
        self.last_step_status = s.last_step_status;
    }

    pub fn set_fmu_state(&mut self, s: &FmuState) -> fmi2Status {
        let f = self.api.set_fmu_state;
        if matches!(s.fmi_state, FmiState::Error | FmiState::Fatal) {
            return self.error(&format!(
                "{f}: the state was taken in state {:?}",
                s.fmi_state
            ));
        }
        if self.component.is_some() {
            return crate::hosted::set_fmu_state(self, s);
        }
        let me_core = matches!(s.core, Core::Exchange(..));
        if matches!(s.core, Core::Exchange(..) | Core::Running(_))
            && me_core != (self.kind == Kind::ModelExchange)
        {
            return self.error(&format!(
                "{f}: the state was taken from an instance of the other kind (Model Exchange / Co-Simulation) than this one ({:?})",
                self.kind
            ));
        }
        self.phase = match &s.core {
            Core::Setup(machine) => Phase::Setup {
                machine: machine.clone(),
                preview: None,
            },
            // The snapshot carries machine, method and tolerances.
            Core::Running(snap) => match Simulation::from_snapshot(snap) {
                Ok(sim) => Phase::Running(sim),
                Err(e) => return self.error(&format!("{f}: {e}")),
            },
            Core::Component(_) => {
                return self.error(&format!("{f}: the state is a component's, not the plant's"))
            }
            Core::Exchange(snap, _) => match Exchange::new(snap.machine().clone(), snap.time()) {
                Ok(mut ex) => match ex.restore(snap) {
                    Ok(()) => Phase::Exchange(ex),
                    Err(e) => return self.error(&format!("{f}: {e}")),
                },
                Err(e) => return self.error(&format!("{f}: {e}")),
            },
        };
        self.me_state = match &s.core {
            Core::Exchange(_, mode) => *mode,
            Core::Setup(_) if s.fmi_state == FmiState::InitializationMode => {
                MeState::InitializationMode
            }
            _ => MeState::Instantiated,
        };
        self.restore_fmi_record(s);
        self.inputs = s.inputs.clone();
        self.rates = s.rates.clone();
        self.tolerance = s.tolerance;
        // The core's inputs are those of the snapshot (so its outputs are
        // as they were when the state was taken).
        OK
    }

    pub fn serialize(&self, s: &FmuState) -> Vec<u8> {
        s.to_bytes(&self.guid)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState, fmi2Status> {
        let f = self.api.deserialize_fmu_state;
        let s = FmuState::from_bytes(bytes, &self.guid, &self.base)
            .map_err(|msg| self.error(&format!("{f}: {msg}")))?;
        if self.component.is_some() {
            crate::hosted::check_state(self, &s)?;
        }
        Ok(s)
    }
}
