//! One FMI 3.0 instance: the shared instance core of `r2r_fmi2::instance`
//! (parameters, inputs, stepping, Model Exchange, FMU states: no ABI in
//! it) with what FMI 3.0 adds: its own state (`crate::state_machine`), the
//! structural parameters `n` and `nodes` of Configuration Mode, the array
//! variables and the event indicators as variables
//! (`r2r_interface::fmi3::Fmi3Layout`). No `unsafe` here. The derivatives
//! over scalars and arrays are in `derivatives.rs`, the variable
//! dependencies in `dependencies.rs`.

use crate::state_machine::{Kind, State};
use r2r_fmi2::instance::{Api, Instance as Core, ERROR, OK};
use r2r_fmi2::state_machine::MeState;
use r2r_interface::description::is_structural;
use r2r_interface::fmi3::{nodes_of, ArrayKind, Fmi3Layout, TIME_VR};
use r2r_interface::{Value, VarType, VariableTable};

mod dependencies;
mod derivatives;

pub use dependencies::Entry;

/// Statuses: FMI 3.0's numbers are FMI 2.0's (OK 0 .. Fatal 4).
pub type Status = fmi_sys::fmi3::fmi3Status;

/// What fmi3InstantiateCoSimulation asked of the stepping.
#[derive(Clone, Copy)]
pub struct CoSimMode {
    /// The importer enters Event Mode when fmi3DoStep says an event needs
    /// handling (a switch inside the step).
    pub event_mode_used: bool,
    /// fmi3DoStep may return early, at a switch.
    pub early_return_allowed: bool,
    /// The importer's intermediate update callback and its environment:
    /// asked, at a switch, whether to return there.
    pub intermediate_update: fmi_sys::fmi3::fmi3IntermediateUpdateCallback,
    pub env: fmi_sys::fmi3::fmi3InstanceEnvironment,
}

impl Default for CoSimMode {
    fn default() -> CoSimMode {
        CoSimMode {
            event_mode_used: false,
            early_return_allowed: false,
            intermediate_update: None,
            env: std::ptr::null_mut(),
        }
    }
}

pub struct Instance {
    pub core: Core,
    pub state: State,
    pub kind: Kind,
    pub cosim: CoSimMode,
    layout: Fmi3Layout,
    /// Value reference of `n` in the table.
    n_vr: Option<u32>,
    token: String,
    /// The machine as packed: what the XML's ModelStructure is of.
    packed: r2r_core::machine::Machine,
    /// Its dependencies (`dependencies.rs`), computed when first asked.
    dependencies: Option<r2r_interface::dependencies3::Dependencies3>,
    /// A hosted component's FMU (no arrays, no dependencies given).
    hosted: bool,
}

/// Where one value reference of a get or set points.
enum Target {
    /// A variable of the shared table.
    Scalar,
    Time,
    Nodes,
    Array(usize, ArrayKind),
    Indicator(usize),
}

/// The FMI 3.0 functions the core's messages name (FMI 2.0's
/// fmi2SetupExperiment is part of fmi3EnterInitializationMode; DoStep's
/// end of run is its `terminateSimulation`).
pub static FMI3: Api = Api {
    set_debug_logging: "fmi3SetDebugLogging",
    setup_experiment: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    do_step: "fmi3DoStep",
    reset: "fmi3Reset",
    terminated_flag: "terminateSimulation",
    set_time: "fmi3SetTime",
    set_continuous_states: "fmi3SetContinuousStates",
    get_continuous_states: "fmi3GetContinuousStates",
    get_derivatives: "fmi3GetContinuousStateDerivatives",
    get_event_indicators: "fmi3GetEventIndicators",
    get_nominals: "fmi3GetNominalsOfContinuousStates",
    new_discrete_states: "fmi3UpdateDiscreteStates",
    completed_integrator_step: "fmi3CompletedIntegratorStep",
    set_fmu_state: "fmi3SetFMUState",
    deserialize_fmu_state: "fmi3DeserializeFMUState",
    directional_derivative: "fmi3GetDirectionalDerivative",
    output_derivatives: "fmi3GetOutputDerivatives",
};

impl Instance {
    pub fn new(mut core: Core, kind: Kind) -> Instance {
        core.api = &FMI3;
        let machine = core.current_machine().clone();
        let layout = Fmi3Layout::new(&machine, core.table());
        let n_vr = core
            .table()
            .variables()
            .iter()
            .find(|v| is_structural(v))
            .map(|v| v.vr);
        Instance {
            core,
            state: State::Instantiated,
            kind,
            cosim: CoSimMode::default(),
            layout,
            n_vr,
            token: r2r_interface::fmu_token3(&machine),
            packed: machine,
            dependencies: None,
            hosted: false,
        }
    }

    /// An instance hosting component `kind` (Co-Simulation only): its
    /// rows alone, no arrays.
    pub fn hosting(
        mut core: Core,
        kind: r2r_interface::component::ComponentKind,
    ) -> Result<Instance, String> {
        core.api = &FMI3;
        let machine = core.current_machine().clone();
        let token = r2r_interface::description::component_token3(kind, &machine)?;
        Ok(Instance {
            core,
            state: State::Instantiated,
            kind: Kind::CoSimulation,
            cosim: CoSimMode::default(),
            layout: Fmi3Layout::none(),
            n_vr: None,
            token,
            packed: machine,
            dependencies: None,
            hosted: true,
        })
    }

    pub fn token(&self) -> &str {
        &self.token
    }

    pub fn table(&self) -> &VariableTable {
        self.core.table()
    }

    pub fn error(&self, msg: &str) -> Status {
        self.core.error(msg) as Status
    }

    /// The core's Model Exchange state follows ours (it is part of an FMU
    /// state the core takes).
    pub fn sync_me_state(&mut self) {
        self.core.me_state = match self.state {
            State::Instantiated | State::ConfigurationMode => MeState::Instantiated,
            State::InitializationMode => MeState::InitializationMode,
            State::EventMode | State::StepMode => MeState::EventMode,
            State::ContinuousTimeMode => MeState::ContinuousTimeMode,
            State::Terminated => MeState::Terminated,
            State::Error => MeState::Error,
            State::Fatal => MeState::Fatal,
        };
    }

    fn target(&self, vr: u32) -> Option<Target> {
        if vr == TIME_VR {
            return Some(Target::Time);
        }
        if self.table().get(vr).is_some() {
            return Some(Target::Scalar);
        }
        if vr == self.layout.nodes_vr {
            return Some(Target::Nodes);
        }
        if let Some(a) = self.layout.array(vr) {
            return Some(Target::Array(a.span, a.kind));
        }
        self.layout
            .indicator(vr)
            .map(|i| Target::Indicator(i.index))
    }

    /// The grid's current node count.
    pub fn nodes(&self) -> usize {
        nodes_of(self.core.current_machine().parameters.n) as usize
    }

    /// The number of values each of `vrs` holds (arrays: `nodes`), or the
    /// refusal: an unknown reference or one of another type than `ty`.
    fn sizes(&self, fname: &str, vrs: &[u32], ty: VarType) -> Result<Vec<usize>, String> {
        let mut out = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let size = match self.target(vr) {
                None => return Err(format!("{fname}: unknown value reference {vr}")),
                Some(Target::Scalar) => {
                    let v = self
                        .table()
                        .get(vr)
                        .ok_or_else(|| format!("{fname}: unknown value reference {vr}"))?;
                    if v.ty != ty {
                        return Err(format!(
                            "{fname}: value reference {vr} ({}) is a {}, not a {}",
                            v.name,
                            r2r_interface::description::type_name3(v.ty),
                            r2r_interface::description::type_name3(ty)
                        ));
                    }
                    1
                }
                Some(Target::Nodes) => {
                    return Err(format!("{fname}: value reference {vr} (nodes) is a UInt64"))
                }
                Some(Target::Time | Target::Indicator(_)) if ty == VarType::Real => 1,
                Some(Target::Array(..)) if ty == VarType::Real => self.nodes(),
                Some(_) => {
                    return Err(format!(
                        "{fname}: value reference {vr} is a Float64, not a {}",
                        r2r_interface::description::type_name3(ty)
                    ))
                }
            };
            out.push(size);
        }
        Ok(out)
    }

    fn check_count(&self, fname: &str, sizes: &[usize], n_values: usize) -> Result<(), String> {
        let total: usize = sizes.iter().sum();
        if total == n_values {
            Ok(())
        } else {
            Err(format!(
                "{fname}: nValues = {n_values}, but the value references hold {total} values"
            ))
        }
    }

    /// The values of `vrs` (arrays expanded in place), `n_values` in all.
    pub fn get(
        &mut self,
        fname: &str,
        vrs: &[u32],
        ty: VarType,
        n_values: usize,
    ) -> Result<Vec<Value>, Status> {
        let sizes = self
            .sizes(fname, vrs, ty)
            .and_then(|s| self.check_count(fname, &s, n_values).map(|()| s))
            .map_err(|m| self.error(&m))?;
        let scalars: Vec<u32> = vrs
            .iter()
            .copied()
            .filter(|&vr| matches!(self.target(vr), Some(Target::Scalar)))
            .collect();
        let mut scalar_values = self
            .core
            .get(fname, &scalars, ty)
            .map_err(|s| s as Status)?
            .into_iter();
        let needs_profiles = vrs
            .iter()
            .any(|&vr| matches!(self.target(vr), Some(Target::Array(..))));
        let profiles = if needs_profiles {
            self.core
                .span_profiles()
                .map_err(|m| self.error(&format!("{fname}: {m}")))?
        } else {
            Vec::new()
        };
        let indicators = if vrs
            .iter()
            .any(|&vr| matches!(self.target(vr), Some(Target::Indicator(_))))
        {
            let mut z = vec![0.0; self.core.declared_indicators()];
            if self.kind != Kind::ModelExchange || self.core.get_event_indicators(&mut z) != OK {
                return Err(self.error(&format!(
                    "{fname}: the event indicators are available in Model Exchange, from fmi3ExitInitializationMode on"
                )));
            }
            z
        } else {
            Vec::new()
        };
        let mut out = Vec::with_capacity(n_values);
        for (&vr, _) in vrs.iter().zip(&sizes) {
            match self.target(vr) {
                Some(Target::Scalar) => match scalar_values.next() {
                    Some(v) => out.push(v),
                    None => return Err(self.error(&format!("{fname}: internal: missing value"))),
                },
                Some(Target::Time) => out.push(Value::Real(self.time())),
                Some(Target::Array(span, kind)) => {
                    let Some(p) = profiles.get(span) else {
                        return Err(self.error(&format!("{fname}: internal: no span {span}")));
                    };
                    let values = match kind {
                        ArrayKind::W => &p.w,
                        ArrayKind::Wdot => &p.wdot,
                        ArrayKind::X => &p.x,
                    };
                    out.extend(values.iter().map(|&x| Value::Real(x)));
                }
                Some(Target::Indicator(i)) => {
                    out.push(Value::Real(indicators.get(i).copied().unwrap_or(0.0)))
                }
                Some(Target::Nodes) | None => {
                    return Err(self.error(&format!("{fname}: internal: {vr}")))
                }
            }
        }
        Ok(out)
    }

    /// The current time: the core's.
    fn time(&self) -> f64 {
        self.core.current_time()
    }

    /// Writes `values` to the scalars `vrs`: arrays, time and indicators
    /// are calculated (refused), `n` only in Configuration Mode, the rest
    /// as the core checks it (all or nothing).
    pub fn set(&mut self, fname: &str, vrs: &[u32], values: &[Value], ty: VarType) -> Status {
        let sizes = match self.sizes(fname, vrs, ty) {
            Ok(s) => s,
            Err(m) => return self.error(&m),
        };
        if let Err(m) = self.check_count(fname, &sizes, values.len()) {
            return self.error(&m);
        }
        for &vr in vrs {
            if !matches!(self.target(vr), Some(Target::Scalar)) {
                return self.error(&format!(
                    "{fname}: value reference {vr} is calculated by the FMU and cannot be set"
                ));
            }
            // Structural parameters in Configuration Mode, and (as fmpy
            // sets every start value there) in Instantiated; nothing else in
            // Configuration Mode.
            let structural = Some(vr) == self.n_vr;
            let configuring = self.state == State::ConfigurationMode;
            let refusal = if structural && !configuring && self.state != State::Instantiated {
                Some("is a structural parameter: it is set in Configuration Mode (fmi3EnterConfigurationMode) or before fmi3EnterInitializationMode")
            } else if !structural && configuring {
                Some(
                    "is not a structural parameter: only n and nodes are set in Configuration Mode",
                )
            } else {
                None
            };
            if let Some(why) = refusal {
                let name = self
                    .table()
                    .get(vr)
                    .map_or("?", |v| v.name.as_str())
                    .to_string();
                return self.error(&format!("{fname}: {name} {why}"));
            }
        }
        self.core.set(fname, vrs, values, ty) as Status
    }

    /// fmi3GetUInt64: the structural parameter `nodes` alone.
    pub fn get_nodes(&self, fname: &str, vrs: &[u32]) -> Result<Vec<u64>, Status> {
        let mut out = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            if vr != self.layout.nodes_vr {
                return Err(self.error(&format!(
                    "{fname}: value reference {vr} is not a UInt64 (this FMU's only UInt64 is nodes, {})",
                    self.layout.nodes_vr
                )));
            }
            out.push(self.nodes() as u64);
        }
        Ok(out)
    }

    /// fmi3SetUInt64 of `nodes` (Configuration Mode): sets `n = nodes - 1`.
    pub fn set_nodes(&mut self, fname: &str, vrs: &[u32], values: &[u64]) -> Status {
        let Some(n_vr) = self.n_vr else {
            return self.error(&format!("{fname}: internal: no n"));
        };
        let mut ns = Vec::new();
        for (&vr, &v) in vrs.iter().zip(values) {
            if vr != self.layout.nodes_vr {
                return self.error(&format!(
                    "{fname}: value reference {vr} is not a UInt64 (this FMU's only UInt64 is nodes, {})",
                    self.layout.nodes_vr
                ));
            }
            let Some(n) = v.checked_sub(1).and_then(|n| i32::try_from(n).ok()) else {
                return self.error(&format!(
                    "{fname}: nodes = {v} is out of range: it must be n + 1 for n in [2, 5000]"
                ));
            };
            ns.push(Value::Integer(n.into()));
        }
        let vr_n: Vec<u32> = vec![n_vr; ns.len()];
        self.core.set(fname, &vr_n, &ns, VarType::Integer) as Status
    }

    /// fmi3ExitConfigurationMode: the grid set there holds from now on
    /// (the arrays' sizes follow `nodes()`; the parameters are checked as
    /// a whole at fmi3ExitInitializationMode, as every parameter is).
    pub fn exit_configuration_mode(&mut self) -> Status {
        OK as Status
    }

    /// fmi3Reset: back to Instantiated with the start values.
    pub fn reset(&mut self) -> Status {
        self.core.reset() as Status
    }
}

/// fmi3Error, for the exports.
pub const STATUS_ERROR: Status = ERROR as Status;
