//! The rows of `r2r_drive.fmu` (docs/coupling.md, `controllers::drive`).

use super::{above, real, state, Hosted, Row, Table};
use crate::Causality;
use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::controllers::drive::{Drive, DriveInputs, DriveParameters};
use r2r_core::controllers::{Block, BlockError, LimitNotice};
use r2r_core::machine::{Range, Value, VarType, Variability};

#[derive(Debug, Clone)]
pub struct DriveData {
    params: DriveParameters,
    inputs: DriveInputs,
    block: Drive,
}

impl Hosted for DriveData {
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

fn param(
    name: &str,
    unit: &'static str,
    variability: Variability,
    range: Range,
    description: &str,
    get: fn(&DriveData, usize) -> Value,
    set: fn(&mut DriveData, usize, Value),
) -> Row<DriveData> {
    Row {
        name: name.into(),
        ty: VarType::Real,
        causality: Causality::Parameter,
        variability,
        unit: Some(unit),
        range,
        description: description.into(),
        at: 0,
        get,
        set: Some(set),
    }
}

fn output(
    name: &str,
    ty: VarType,
    unit: Option<&'static str>,
    description: &str,
    get: fn(&DriveData, usize) -> Value,
) -> Row<DriveData> {
    Row {
        name: name.into(),
        ty,
        causality: Causality::Output,
        variability: if ty == VarType::Real {
            Variability::Continuous
        } else {
            Variability::Discrete
        },
        unit,
        range: Range::NONE,
        description: description.into(),
        at: 0,
        get,
        set: None,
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
    use Variability::{Fixed, Tunable};
    let rows = vec![
        param(
            "T_i",
            "s",
            Tunable,
            above(0.0, true),
            "current-loop time constant",
            |d, _| Value::Real(d.params.T_i),
            |d, _, v| d.params.T_i = real(v),
        ),
        param(
            "tau_max",
            "N.m",
            Tunable,
            above(0.0, true),
            "torque limit (both directions)",
            |d, _| Value::Real(d.params.tau_max),
            |d, _, v| d.params.tau_max = real(v),
        ),
        param(
            "rate_max",
            "N.m/s",
            Tunable,
            above(0.0, true),
            "torque rate limit",
            |d, _| Value::Real(d.params.rate_max),
            |d, _, v| d.params.rate_max = real(v),
        ),
        param(
            "tau_start",
            "N.m",
            Fixed,
            Range::NONE,
            "shaft torque at the start (set it to the plant's holding torque), within tau_max",
            |d, _| Value::Real(d.params.tau_start),
            |d, _, v| {
                d.params.tau_start = real(v);
                d.inputs.tau_ref = real(v);
            },
        ),
        Row {
            name: "tau_ref".into(),
            ty: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit: Some("N.m"),
            range: Range::NONE,
            description: "torque command".into(),
            at: 0,
            get: |d, _| Value::Real(d.inputs.tau_ref),
            set: Some(|d, _, v| d.inputs.tau_ref = real(v)),
        },
        output("tau", VarType::Real, Some("N.m"), "shaft torque", |d, _| {
            Value::Real(d.block.outputs().tau)
        }),
        output(
            "torque_limited",
            VarType::Boolean,
            None,
            "command beyond tau_max",
            |d, _| Value::Boolean(d.block.outputs().torque_limited),
        ),
        output(
            "rate_limited",
            VarType::Boolean,
            None,
            "shaft torque moving at rate_max",
            |d, _| Value::Boolean(d.block.outputs().rate_limited),
        ),
    ];
    Ok(Table::new(super::ComponentKind::Drive, rows, data))
}
