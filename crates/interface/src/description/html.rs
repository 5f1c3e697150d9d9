//! documentation/index.html of a machine's FMU: the rolls, the equations
//! in brief, the tolerances and every variable of the table.

use super::{xml_escape, DEFAULT_TOLERANCE};
use crate::{Binding, Value, VariableTable, LOG_CATEGORIES};
use r2r_core::machine::{DancerType, Machine};
use r2r_core::model::{DancerOutput, InputKind, LoadCellOutput, Model, StateKind, TractionOutput};
use r2r_core::numbers::{short, significant};
use std::fmt::Write;

fn kind_name(k: StateKind) -> &'static str {
    match k {
        StateKind::Angle => "roll angle theta (rad)",
        StateKind::Speed => "roll speed Omega (rad/s)",
        StateKind::Tension => "elastic tension T~ (N)",
        StateKind::Displacement => "transverse displacement w (m)",
        StateKind::Velocity => "transverse velocity wdot (m/s)",
        StateKind::DancerPosition => "dancer coordinate q (m or rad)",
        StateKind::DancerSpeed => "dancer rate qdot (m/s or rad/s)",
        StateKind::Force => "load cell force F_lc after its lag (N)",
    }
}

/// Range of the absolute tolerance of each kind of state at `rtol`.
fn tolerance_rows(machine: &Machine, rtol: f64) -> Vec<(StateKind, f64, f64)> {
    let Ok(model) = Model::new(machine.clone()) else {
        return Vec::new();
    };
    let atol = model.abs_tolerances(rtol);
    let kinds = model.layout().kinds();
    let mut rows = Vec::new();
    for kind in [
        StateKind::Angle,
        StateKind::Speed,
        StateKind::Tension,
        StateKind::Displacement,
        StateKind::Velocity,
        StateKind::DancerPosition,
        StateKind::DancerSpeed,
        StateKind::Force,
    ] {
        let vals: Vec<f64> = kinds
            .iter()
            .zip(&atol)
            .filter(|(k, _)| **k == kind)
            .map(|(_, a)| *a)
            .collect();
        if let (Some(lo), Some(hi)) = (
            vals.iter().copied().reduce(f64::min),
            vals.iter().copied().reduce(f64::max),
        ) {
            rows.push((kind, lo, hi));
        }
    }
    rows
}

/// The dancers and load cells of a machine with geometry (LINES.md §2,
/// §4): each with its keys and the names of its input and outputs, taken
/// from the table (nothing for a machine without them).
fn real_line(h: &mut String, machine: &Machine, table: &VariableTable) {
    let e = xml_escape;
    let names = |bindings: &mut dyn Iterator<Item = Binding>| -> String {
        bindings
            .filter_map(|b| table.by_binding(b))
            .map(|v| format!("<code>{}</code>", e(&v.name)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if machine.dancers().next().is_some() {
        h.push_str("<h3>Dancers</h3>\n<p>M_q*q'' = F_web . dc/dq + Q_in - k_d*(q - q_0) - c_d*q' + m_g*(g . dc/dq), with plastic end stops q_min &lt;= q &lt;= q_max (a held dancer stays while the net force pushes into its stop).</p>\n<table>\n<tr><th>roll</th><th>dancer</th><th>q</th><th>stops</th><th>q_init</th><th>loading input (start)</th><th>outputs</th></tr>\n");
        for k in machine.dancers() {
            let r = &machine.rolls[k];
            let (kind, unit, input) = match r.dancer_type() {
                Some(DancerType::Linear) => ("linear", "m", InputKind::DancerForce),
                Some(DancerType::Pendulum) => ("pendulum", "rad", InputKind::DancerTorque),
                None => continue,
            };
            let stops = r
                .stops()
                .map(|(lo, hi)| format!("{} .. {} {unit}", short(lo), short(hi)))
                .unwrap_or_default();
            let loading = table
                .by_binding(Binding::Input(input, k))
                .map(|v| {
                    let start = v.start.as_ref().map(start_text).unwrap_or_default();
                    format!(
                        "<code>{}</code> ({start} {})",
                        e(&v.name),
                        e(v.unit.unwrap_or(""))
                    )
                })
                .unwrap_or_default();
            let outputs = names(&mut DancerOutput::ALL.iter().map(|&o| Binding::DancerOut(k, o)));
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{kind}</td><td>{unit}</td><td>{stops}</td><td>{} {unit}</td><td>{loading}</td><td>{outputs}</td></tr>",
                e(&r.name),
                short(r.initial_position())
            );
        }
        h.push_str("</table>\n");
    }
    if machine.load_cells().next().is_some() {
        h.push_str("<h3>Load cells</h3>\n<p>Each measures the web's force on its roll, F_web = T_out*d_out - T_in*d_in, along its axis a (after a first-order lag tau_lc when it is > 0); T_ind = F_lc/|(d_out - d_in) . a| is the tension an indicator calibrated for equal tensions shows.</p>\n<table>\n<tr><th>roll</th><th>axis (deg)</th><th>tau_lc (s)</th><th>outputs</th></tr>\n");
        for k in machine.load_cells() {
            let r = &machine.rolls[k];
            let outputs = names(&mut LoadCellOutput::ALL.iter().map(|&o| Binding::CellOut(k, o)));
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{outputs}</td></tr>",
                e(&r.name),
                r.load_cell_angle.map(short).unwrap_or_default(),
                short(r.tau_lc.unwrap_or(0.0))
            );
        }
        h.push_str("</table>\n");
    }
    if machine.traction_rolls().next().is_some() {
        h.push_str("<h3>Traction</h3>\n<p>The web sticks to a roll with mu while |T_down - T_up| &lt;= F_max(mu) = min(T_up, T_down)*(exp(mu*beta) - 1) + 2*mu*N_nip, and slips over it at its own speed V_web with T_down - T_up = sgn(V_web - R*omega)*F_max(mu_k) until V_web comes back to R*omega (state events). With web.sigma_air the air film h_air = 0.643*R*(6*eta_air*U/T_w)^(2/3) scales mu by clamp((3*sigma_air - h_air)/(2*sigma_air), 0, 1).</p>\n<table>\n<tr><th>roll</th><th>mu</th><th>mu_k</th><th>wrap</th><th>nip input</th><th>outputs</th></tr>\n");
        for k in machine.traction_rolls() {
            let r = &machine.rolls[k];
            let wrap = r
                .beta
                .map(|b| format!("beta = {} rad", short(b)))
                .unwrap_or_else(|| "from the geometry".into());
            let nip = table
                .by_binding(Binding::Input(InputKind::NipLoad, k))
                .map(|v| format!("<code>{}</code> (0 N)", e(&v.name)))
                .unwrap_or_else(|| "none".into());
            let outputs = names(
                &mut TractionOutput::ALL
                    .iter()
                    .map(|&o| Binding::TractionOut(k, o)),
            );
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{wrap}</td><td>{nip}</td><td>{outputs}</td></tr>",
                e(&r.name),
                r.mu.map(short).unwrap_or_default(),
                r.kinetic_friction().map(short).unwrap_or_default(),
            );
        }
        h.push_str("</table>\n");
    }
    let braked: Vec<String> = machine
        .braked_rolls()
        .map(|k| {
            let r = &machine.rolls[k];
            format!(
                "{} (C = {} N m, C_static = {} N m)",
                e(&r.name),
                short(r.C),
                r.C_static.map(short).unwrap_or_default()
            )
        })
        .collect();
    if !braked.is_empty() {
        let _ = writeln!(
            h,
            "<h3>Braked idlers</h3>\n<p>{}: exact Coulomb friction with stiction. The roll turns against C (no regularisation) and is held at rest (omega' = 0) while |R*(T_down - T_up)| &lt;= C_static; it is held where omega crosses 0 and breaks away where the torque reaches C_static (state events, indicator &lt;roll&gt;.brake).</p>",
            braked.join(", ")
        );
    }
}

fn start_text(v: &Value) -> String {
    match v {
        Value::Real(x) => short(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// documentation/index.html: every variable with unit, start and
/// description, and the equations in brief.
pub fn documentation_html(machine: &Machine) -> String {
    let table = VariableTable::new(machine);
    let id = machine.model_identifier();
    let e = xml_escape;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{id}</title>\n<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}pre{{background:#f6f6f6;padding:6px}}</style>\n</head>\n<body>\n<h1>{id}</h1>\n<p>{}</p>\n<p>FMI 2.0 FMU for Model Exchange and Co-Simulation generated by r2r-web {} from the machine description <code>resources/</code>. GUID <code>{}</code>.</p>\n",
        e(&machine.description),
        env!("CARGO_PKG_VERSION"),
        table.guid(&machine.guid())
    );
    h.push_str(
        "<h2>Rolls and spans</h2>\n<table>\n<tr><th>#</th><th>roll</th><th>kind</th></tr>\n",
    );
    for (k, r) in machine.rolls.iter().enumerate() {
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{:?}</td></tr>",
            k + 1,
            e(&r.name),
            r.kind
        );
    }
    h.push_str(
        "</table>\n<p>Span <code>span[i]</code> is the free web between roll i and roll i+1.</p>\n",
    );
    real_line(&mut h, machine, &table);
    // The drawing of src/schematic.rs, inline (HTML5 takes SVG as is).
    h.push_str("<figure>\n");
    h.push_str(&crate::schematic::svg(machine));
    h.push_str("<figcaption>The line from its description: rolls to scale, the spans with their lengths, the direction of travel.</figcaption>\n</figure>\n");

    h.push_str("<h2>Equations in brief</h2>\n<pre>\n");
    h.push_str(
        "Winder radius      R = R0 -/+ h*theta/(2*pi)   (unwinder -, rewinder +)\n\
         Winder inertia     J(R) = 0.5*pi*W*(Rc^4*(rho_r - rho_w) + rho_w*R^4)\n\
         Roll               J*dOmega/dt = R*(T_down - T_up) + tau - C*sgn(Omega) - b_v*Omega\n\
         \x20                  [- (dJ/dt)*Omega with inertia_rate_term = true]\n\
         \x20                  sgn(Omega) = Omega/sqrt(Omega^2 + friction_eps^2)\n\
         Span tension       L*dT~/dt = EA*(V_down - V_up) + T_in*V_up - T*V_down   (upwind transport)\n\
         \x20                  T = max(T~ + D*(V_down - V_up)/L, 0) when T~ > 0, else 0 (slack)\n\
         Transverse string  w_tt + 2*v*w_xt + (v^2 - c^2)*w_xx + dv/dt*w_x + (d/m)*(w_t + v*w_x) = 0\n\
         \x20                  c^2 = T/m, v = (V_up + V_down)/2, central differences on n intervals\n\
         Boundaries         w_0 = radius term + e*sin(theta) + disturbance; w_n = radius term + e*sin(theta)\n\
         \x20                  boundary control (g_v + g_c > 0): dw_n/dt = -max(g_v*v + g_c*c, 0)*(w_n - w_(n-1))/dx\n\
         \x20                  upstream control (g_v_up + g_c_up > 0): w_0 += z_0, dz_0/dt = max(g_c_up*c - g_v_up*v, 0)*(w_1 - w_0)/dx\n\
         Energy             E = 0.5*m*Int (w_t + v*w_x)^2 dx + 0.5*T*Int w_x^2 dx\n\
         First frequency    f1 = c/(2L)*(1 - v*^2), v* = |v|/max(c, 1e-9 m/s); 0 when slack or v* >= 1\n\
         Speed regulation   tau = d/dt(J*v_d/R) - lambda*(J/R)*(V - v_d) - R*(T_down - T_up) + friction  (control_mode = 1)\n\
         Prescribed speed   every roll at v_ref, tensions at T_init (r2r_coupled = false)\n\
         Initial state      Omega = v0/R0, theta = 0, T~ = T_init, w = a0*sin(a0_mode*pi*x/L), w_t = b0*exp(x/L)*sin(pi*x/L)\n\
         End of run         a winder at its core radius, or a non-finite state: fmi2Discard\n",
    );
    h.push_str("</pre>\n");

    h.push_str("<h2>Tolerances</h2>\n<p>The integrator's relative tolerance is the importer's (fmi2SetupExperiment) or else the parameter <code>rtol</code>. The integrator (parameter <code>integrator</code> = 0, the default) is classical Runge-Kutta 4 with an embedded 3rd-order error estimate and step-size control; every state is held to its own tolerance (maximum norm), and every communication step ends exactly on its time, so results do not depend on the communication step beyond the tolerance. <code>integrator</code> = 1 chooses Dormand-Prince 5(4), more accurate for the same work at tight tolerances and short communication steps, whose lightly damped fast modes may then make results depend on the communication step. <code>integrator</code> = 2 chooses Verner 6(5), 6th order and stable on the imaginary axis almost as far as RK4: on coarse string grids it needs fewer evaluations and its errors are much smaller; on fine grids (n = 200) the top string mode holds its step and it needs more. Absolute tolerances are set per kind of state from the machine's own magnitudes, so that results do not depend on the choice of units.");
    let rows = tolerance_rows(machine, DEFAULT_TOLERANCE);
    if rows.is_empty() {
        h.push_str("</p>\n");
    } else {
        let _ = writeln!(
            h,
            " For rtol = {}:</p>\n<table>\n<tr><th>state</th><th>absolute tolerance</th></tr>",
            short(DEFAULT_TOLERANCE)
        );
        for (k, lo, hi) in rows {
            // A tolerance is a scale: 4 digits say all of it.
            let (lo, hi) = (significant(lo, 4), significant(hi, 4));
            let range = if lo == hi {
                lo
            } else {
                format!("{lo} .. {hi}")
            };
            let _ = writeln!(h, "<tr><td>{}</td><td>{range}</td></tr>", kind_name(k));
        }
        h.push_str("</table>\n");
    }

    // What a Co-Simulation master can use; the order is the XML's
    // maxOutputDerivativeOrder (src/fmi2/instance/output_rates.rs gives it).
    let _ = writeln!(
        h,
        "<h2>Co-Simulation</h2>\n<p>Variable communication steps; first-order input derivatives (fmi2SetRealInputDerivatives: each input is <code>u + du*(t - t_c)</code> over the next step); output derivatives up to order {} (fmi2GetRealOutputDerivatives: the exact time derivative of every Real output at the communication point, for the inputs and input rates the FMU holds; one-sided where an output is piecewise, such as a tension at a slack span); FMU states (get, set, serialize); exact directional derivatives of the outputs with respect to the inputs.</p>",
        crate::OUTPUT_DERIVATIVE_ORDER
    );

    let n_states = crate::state_rows(machine).len();
    let _ = writeln!(
        h,
        "<h2>Model Exchange</h2>\n<p>The same binary is a Model Exchange FMU: the importer integrates the {n_states} continuous states, the model's state vector in its layout order (MODEL.md section 4): for every roll its angle and angular speed (<code>state.&lt;roll&gt;.theta</code>, <code>state.&lt;roll&gt;.Omega</code>), for every span its elastic tension (<code>state.span[i].T_elastic</code>), then every span's string block, displacements <code>state.span[i].w[j]</code> and velocities <code>state.span[i].wdot[j]</code> at the interior grid nodes, or with the modal string (<code>string_model = 1</code>) the sine coefficients <code>state.span[i].w_mode[k]</code> and <code>state.span[i].wdot_mode[k]</code>, k = 1..K (and <code>state.span[i].w_end</code> with boundary control); each has its derivative <code>der(...)</code>. The nominal values are the absolute-tolerance scales below. A span going slack or recovering and a winder reaching its core radius are state events (event indicators); at the core radius the run ends (terminateSimulation) with a message. Inputs are held between settings. <code>n</code>, <code>string_model</code>, <code>K</code> and switching boundary control on or off change the states and are refused in Model Exchange. fmi2GetDirectionalDerivative is exact (dual numbers): state derivatives and outputs with respect to states and inputs (Model Exchange), outputs with respect to inputs (Co-Simulation).</p>"
    );

    h.push_str("<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n");
    for v in table.variables() {
        // For reading: the exact text is the modelDescription.xml's.
        let start = v.start.as_ref().map(start_text).unwrap_or_default();
        let range = if v.range.min.is_some() || v.range.max.is_some() {
            v.range.describe()
        } else {
            String::new()
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            e(&v.name),
            v.vr,
            v.ty.name(),
            v.causality.name(),
            v.variability.name(),
            e(v.unit.unwrap_or("")),
            e(&start),
            e(&range),
            e(&v.description)
        );
    }
    h.push_str("</table>\n<h2>Log categories</h2>\n<ul>\n");
    for (name, what) in LOG_CATEGORIES {
        let _ = writeln!(h, "<li><code>{name}</code>: {}</li>", e(what));
    }
    h.push_str("</ul>\n</body>\n</html>\n");
    h
}
