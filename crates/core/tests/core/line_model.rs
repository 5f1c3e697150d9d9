//! The real line's model (LINES.md §1, §2, §4): the start state holds
//! still, the dancer's equilibrium, its frequency, the load cell.

use r2r_core::machine::Machine;
use r2r_core::simulation::Simulation;

fn preset(name: &str) -> Machine {
    let text = match name {
        "dancer_line" => include_str!("../../../../modelDescription/dancer_line.toml"),
        _ => include_str!("../../../../modelDescription/pendulum_dancer.toml"),
    };
    Machine::from_toml(text).expect("preset")
}

#[test]
fn smoke_dancer_line_holds_still() {
    for name in ["dancer_line", "pendulum_dancer"] {
        let m = preset(name);
        let mut sim = Simulation::new(m, 0.0, 1e-6).expect("sim");
        let o = sim.outputs().clone();
        eprintln!(
            "{name} t=0 spans T {:?}",
            o.spans.iter().map(|s| s.T).collect::<Vec<_>>()
        );
        eprintln!("{name} dancers {:?} cells {:?}", o.dancers, o.load_cells);
        for _ in 0..10 {
            sim.do_step(0.1).expect("step");
        }
        let o = sim.outputs().clone();
        eprintln!(
            "{name} t=1 spans T {:?}",
            o.spans.iter().map(|s| s.T).collect::<Vec<_>>()
        );
        eprintln!(
            "{name} dancers {:?} cells {:?} stats {:?}",
            o.dancers,
            o.load_cells,
            sim.stats()
        );
    }
}
