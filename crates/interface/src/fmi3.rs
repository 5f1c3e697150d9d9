//! What the FMI 3.0 face adds to a machine's table ([`VariableTable`]),
//! numbered after it so that every FMI 2.0 variable keeps its value
//! reference: the independent variable `time` (value reference 0, free in
//! the table, which starts at 1), the structural parameter `nodes` (the
//! grid's node count, `n + 1`, that dimensions the arrays), each span's
//! arrays `span[i].w`, `span[i].wdot` and `span[i].x` over the nodes, and
//! the event indicators as variables (FMI 3.0 declares them by value
//! reference). The XML (`crate::description::model_description_xml3`) and
//! the binary (`r2r-fmi3`) both read this layout.

use crate::VariableTable;
use r2r_core::machine::Machine;
use r2r_core::model::Model;

/// Value reference of the independent variable `time`.
pub const TIME_VR: u32 = 0;

/// Which of a span's profiles an array variable holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArrayKind {
    /// Displacement at each node (output, m).
    W,
    /// Its rate (output, m/s).
    Wdot,
    /// The node positions along the span (calculated parameter, m).
    X,
}

impl ArrayKind {
    pub const ALL: [ArrayKind; 3] = [ArrayKind::W, ArrayKind::Wdot, ArrayKind::X];

    pub fn suffix(self) -> &'static str {
        match self {
            ArrayKind::W => "w",
            ArrayKind::Wdot => "wdot",
            ArrayKind::X => "x",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            ArrayKind::W | ArrayKind::X => "m",
            ArrayKind::Wdot => "m/s",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            ArrayKind::W => "transverse displacement at every grid node, end nodes included",
            ArrayKind::Wdot => "rate of the transverse displacement at every grid node",
            ArrayKind::X => "position of every grid node along the span's length L",
        }
    }
}

/// One array variable: span `span`'s profile `kind`.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayVar {
    pub name: String,
    pub vr: u32,
    pub span: usize,
    pub kind: ArrayKind,
}

/// One event indicator as a variable (index into the model's
/// `r2r_core::exchange::events::indicators`).
#[derive(Debug, Clone, PartialEq)]
pub struct IndicatorVar {
    pub name: String,
    pub vr: u32,
    pub index: usize,
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

/// The FMI 3.0 additions of one machine's FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct Fmi3Layout {
    /// Value reference of the UInt64 structural parameter `nodes`.
    pub nodes_vr: u32,
    pub arrays: Vec<ArrayVar>,
    pub indicators: Vec<IndicatorVar>,
}

/// The name of the structural parameter that dimensions the arrays.
pub const NODES_NAME: &str = "nodes";

impl Fmi3Layout {
    /// The layout for `machine` over its `table`.
    pub fn new(machine: &Machine, table: &VariableTable) -> Fmi3Layout {
        let nodes_vr = table.variables().len() as u32 + 1;
        let mut vr = nodes_vr;
        let mut arrays = Vec::new();
        for span in 0..machine.spans.len() {
            for kind in ArrayKind::ALL {
                vr += 1;
                arrays.push(ArrayVar {
                    name: format!("{}.{}", Machine::span_name(span), kind.suffix()),
                    vr,
                    span,
                    kind,
                });
            }
        }
        let mut indicators = Vec::new();
        if let Ok(model) = Model::new(machine.clone()) {
            for (index, ind) in r2r_core::exchange::events::indicators(&model)
                .iter()
                .enumerate()
            {
                vr += 1;
                let row = ind.row();
                indicators.push(IndicatorVar {
                    name: ind.name(&model),
                    vr,
                    index,
                    unit: row.unit.filter(|u| !u.is_empty()),
                    description: row.description,
                });
            }
        }
        Fmi3Layout {
            nodes_vr,
            arrays,
            indicators,
        }
    }

    /// The layout of an FMU without arrays or indicators (a hosted
    /// controller's or drive's): `nodes` is a value reference no variable has.
    pub fn none() -> Fmi3Layout {
        Fmi3Layout {
            nodes_vr: u32::MAX,
            arrays: Vec::new(),
            indicators: Vec::new(),
        }
    }

    pub fn array(&self, vr: u32) -> Option<&ArrayVar> {
        self.arrays.iter().find(|a| a.vr == vr)
    }

    pub fn indicator(&self, vr: u32) -> Option<&IndicatorVar> {
        self.indicators.iter().find(|a| a.vr == vr)
    }
}

/// The node count the grid size `n` (intervals) gives.
pub fn nodes_of(n: i64) -> u64 {
    n.max(0) as u64 + 1
}
