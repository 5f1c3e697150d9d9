//! `r2r_drive.fmu` (docs/coupling.md, `controllers::drive`): its rows are
//! `r2r_core::controllers::rows::DRIVE_PARAMETERS` and `DRIVE_SIGNALS`.

use super::{state, Entry, Hosted, Table};
use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::controllers::drive::{Drive, DriveInputs, DriveOutputs, DriveParameters};
use r2r_core::controllers::rows::{DRIVE_PARAMETERS, DRIVE_SIGNALS, DRIVE_TAU_START};
use r2r_core::controllers::{Block, BlockError, LimitNotice};

#[derive(Debug, Clone)]
pub struct DriveData {
    params: DriveParameters,
    inputs: DriveInputs,
    block: Drive,
}

impl Hosted for DriveData {
    type Params = DriveParameters;
    type Inputs = DriveInputs;
    type Outputs = DriveOutputs;
    fn params(&self) -> &DriveParameters {
        &self.params
    }
    fn params_mut(&mut self) -> &mut DriveParameters {
        &mut self.params
    }
    fn inputs(&self) -> &DriveInputs {
        &self.inputs
    }
    fn inputs_mut(&mut self) -> &mut DriveInputs {
        &mut self.inputs
    }
    fn outputs(&self) -> DriveOutputs {
        self.block.outputs()
    }
    fn wrote(&mut self, name: &'static str) {
        // The command starts where the shaft torque does.
        if name == DRIVE_TAU_START.name {
            self.inputs.tau_ref = self.params.tau_start;
        }
    }
    fn apply(&mut self, restart: Option<f64>) -> Result<(), BlockError> {
        match restart {
            Some(t0) => {
                let mut d = Drive::starting_at(self.params.clone(), t0)?;
                d.set_inputs(&self.inputs)?;
                self.block = d;
            }
            None => {
                self.block.set_parameters(self.params.clone())?;
                self.block.set_inputs(&self.inputs)?;
            }
        }
        Ok(())
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        self.block.step(t, h)
    }
    fn time(&self) -> f64 {
        self.block.time()
    }
    fn write_block(&self, w: &mut Writer) {
        state::write_drive(w, &self.block.snapshot());
    }
    fn read_block(&mut self, r: &mut Reader) -> Result<(), CodecError> {
        let s = state::read_drive(r)?;
        self.block.restore(&s);
        Ok(())
    }
}

pub fn table() -> Result<Table<DriveData>, BlockError> {
    let params = DriveParameters::default();
    let inputs = DriveInputs {
        tau_ref: params.tau_start,
    };
    let data = DriveData {
        params: params.clone(),
        inputs,
        block: Drive::new(params.clone())?,
    };
    let rows = Entry::expand(&[&DRIVE_PARAMETERS, &DRIVE_SIGNALS], None, &[], &[]);
    Ok(Table::new(super::ComponentKind::Drive, rows, data))
}
