//! `r2r_<machine>_speed_law.fmu` and `r2r_<machine>_tension_pi.fmu`
//! (docs/coupling.md): the measurements of the plant in, one torque per
//! motor roll out. Their rows are `r2r_core::controllers::rows`'s (the
//! speed law's parameters the plant's own), expanded per motor roll and
//! span here.

use super::{state, ComponentKind, Entry, Hosted, Table};
use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::controllers::rows::{
    tension_pi_parameters, LAW_INPUTS, LAW_TORQUES, PI_INPUTS, PI_LIMITED, PI_SET_POINTS_IN_EFFECT,
    PI_TORQUES,
};
use r2r_core::controllers::speed_law::{SpeedLaw, SpeedLawOutputs};
use r2r_core::controllers::tension_pi::{TensionPi, TensionPiOutputs, TensionPiParameters};
use r2r_core::controllers::winder_rows;
use r2r_core::controllers::{motor_rolls, Block, BlockError, LimitNotice, LineInputs};
use r2r_core::machine::{
    Machine, Parameter, ParameterRow, COULOMB_FRICTION, FRICTION_EPS, INERTIA_RATE_TERM, LAMBDA,
    VISCOUS_FRICTION,
};

/// Held inputs in a state that an importer could not have set.
fn held_inputs(e: BlockError) -> CodecError {
    CodecError::Corrupted(format!("held inputs: {e}"))
}

// ---------------------------------------------------------------------------
// Speed law
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
pub struct SpeedLawData {
    machine: Machine,
    inputs: LineInputs,
    block: SpeedLaw,
    /// [`super::STRICT_INPUTS`].
    strict_inputs: bool,
}

impl Hosted for SpeedLawData {
    type Params = Machine;
    type Inputs = LineInputs;
    type Outputs = SpeedLawOutputs;
    fn params(&self) -> &Machine {
        &self.machine
    }
    fn params_mut(&mut self) -> &mut Machine {
        &mut self.machine
    }
    fn inputs(&self) -> &LineInputs {
        &self.inputs
    }
    fn inputs_mut(&mut self) -> &mut LineInputs {
        &mut self.inputs
    }
    fn outputs(&self) -> SpeedLawOutputs {
        self.block.outputs()
    }
    fn strict_inputs(&self) -> Option<bool> {
        Some(self.strict_inputs)
    }
    fn strict_inputs_mut(&mut self) -> Option<&mut bool> {
        Some(&mut self.strict_inputs)
    }
    fn plant(&self) -> Option<&Machine> {
        Some(&self.machine)
    }
    fn plant_mut(&mut self) -> Option<&mut Machine> {
        Some(&mut self.machine)
    }
    fn apply(&mut self, restart: Option<f64>) -> Result<(), BlockError> {
        match restart {
            Some(t0) => self.block = SpeedLaw::new(self.machine.clone(), t0)?,
            None => self.block.set_machine(self.machine.clone())?,
        }
        self.block.set_inputs(&self.inputs)
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        self.block.step(t, h)
    }
    fn time(&self) -> f64 {
        self.block.time()
    }
    fn write_block(&self, w: &mut Writer) {
        state::write_speed_law(w, &self.block.snapshot());
    }
    fn read_block(&mut self, r: &mut Reader) -> Result<(), CodecError> {
        let s = state::read_speed_law(r, &state::Shape::of(&self.machine))?;
        // The held inputs pass the checks of fmi2SetReal.
        self.block.set_inputs(&s.inputs).map_err(held_inputs)?;
        self.block.restore(&s);
        Ok(())
    }
}

pub fn speed_law_table(machine: &Machine) -> Result<Table<SpeedLawData>, BlockError> {
    let block = SpeedLaw::new(machine.clone(), 0.0)?;
    let spans = block.tension_inputs();
    let motors = block.motors().to_vec();
    // The law's parameters are the plant's own rows (same names, units,
    // ranges, checks): `lambda`, `friction_eps`, `inertia_rate_term` and the
    // friction of the motor rolls, found by row (its name is the row's).
    let plant = machine.parameter_list();
    let of = |row: &ParameterRow, at: Option<usize>| {
        plant
            .iter()
            .find(|p| p.row.name == row.name && at.is_none_or(|k| p.at.at == k))
    };
    let mut shared: Vec<Option<&Parameter>> = [LAMBDA, FRICTION_EPS, INERTIA_RATE_TERM]
        .iter()
        .map(|r| of(r, None))
        .collect();
    for &k in &motors {
        for r in [COULOMB_FRICTION, VISCOUS_FRICTION] {
            shared.push(of(&r, Some(k)));
        }
    }
    let mut rows: Vec<Entry<SpeedLawData>> =
        shared.into_iter().flatten().map(Entry::plant).collect();
    let data = SpeedLawData {
        machine: machine.clone(),
        inputs: block.snapshot().inputs,
        block,
        strict_inputs: false,
    };
    let line = LAW_INPUTS.groups();
    let groups = [line[0], line[1], line[2], &LAW_TORQUES[..]];
    rows.extend(Entry::expand(&groups, Some(machine), &motors, &spans));
    super::push_parameter(&mut rows, Entry::strict_inputs());
    Ok(Table::new(ComponentKind::SpeedLaw, rows, data))
}

// ---------------------------------------------------------------------------
// Tension PI
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
pub struct TensionPiData {
    machine: Machine,
    params: TensionPiParameters,
    inputs: LineInputs,
    block: TensionPi,
    /// [`super::STRICT_INPUTS`].
    strict_inputs: bool,
}

impl Hosted for TensionPiData {
    type Params = TensionPiParameters;
    type Inputs = LineInputs;
    type Outputs = TensionPiOutputs;
    fn params(&self) -> &TensionPiParameters {
        &self.params
    }
    fn params_mut(&mut self) -> &mut TensionPiParameters {
        &mut self.params
    }
    fn inputs(&self) -> &LineInputs {
        &self.inputs
    }
    fn inputs_mut(&mut self) -> &mut LineInputs {
        &mut self.inputs
    }
    fn outputs(&self) -> TensionPiOutputs {
        self.block.outputs()
    }
    fn strict_inputs(&self) -> Option<bool> {
        Some(self.strict_inputs)
    }
    fn strict_inputs_mut(&mut self) -> Option<&mut bool> {
        Some(&mut self.strict_inputs)
    }
    fn apply(&mut self, restart: Option<f64>) -> Result<(), BlockError> {
        match restart {
            Some(t0) => {
                let mut block = TensionPi::new(self.machine.clone(), self.params.clone(), t0)?;
                block.set_inputs(&self.inputs)?;
                block.settle_acceleration_filter();
                self.block = block;
                Ok(())
            }
            None => {
                self.block.set_parameters(self.params.clone())?;
                self.block.set_inputs(&self.inputs)
            }
        }
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        self.block.step(t, h)
    }
    fn time(&self) -> f64 {
        self.block.time()
    }
    fn write_block(&self, w: &mut Writer) {
        state::write_tension_pi(w, &self.block.snapshot());
    }
    fn read_block(&mut self, r: &mut Reader) -> Result<(), CodecError> {
        let s = state::read_tension_pi(r, &state::Shape::of(&self.machine))?;
        self.block.set_inputs(&s.inputs).map_err(held_inputs)?;
        self.block.restore(&s);
        Ok(())
    }
}

pub fn tension_pi_table(machine: &Machine) -> Result<Table<TensionPiData>, BlockError> {
    let params = TensionPiParameters::for_machine(machine)?;
    let block = TensionPi::new(machine.clone(), params.clone(), 0.0)?;
    let motors = motor_rolls(machine);
    let spans: Vec<usize> = r2r_core::controllers::speed_law::adjacent_spans(machine, &motors);
    let [set_points, loops, winder_loops, line, winder_line, schedule, dancers] =
        tension_pi_parameters();
    let inputs = PI_INPUTS.groups();
    let [v_line, dancer_inputs, cells] = winder_rows::winder_inputs();
    let groups = [
        set_points,
        loops,
        winder_loops,
        line,
        winder_line,
        schedule,
        dancers,
        inputs[0],
        v_line,
        inputs[1],
        inputs[2],
        dancer_inputs,
        cells,
        &PI_TORQUES[..],
        &PI_LIMITED[..],
        &winder_rows::RADIUS_ESTIMATE[..],
        &PI_SET_POINTS_IN_EFFECT[..],
        &winder_rows::DANCER_FORCE[..],
        &winder_rows::BREAK_OUTPUTS[..],
    ];
    let mut rows = Entry::expand(&groups, Some(machine), &motors, &spans);
    super::push_parameter(&mut rows, Entry::strict_inputs());
    let data = TensionPiData {
        machine: machine.clone(),
        params,
        inputs: block.snapshot().inputs,
        block,
        strict_inputs: false,
    };
    Ok(Table::new(ComponentKind::TensionPi, rows, data))
}
