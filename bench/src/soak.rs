//! Long runs through the C ABI (the `r2r_fmi2::fmi2Xxx` exports, as an
//! importer drives the FMU), shared by the `soak` program (one simulated
//! hour, scripts/soak.sh, results in docs/fuzzing.md) and the scaled-down
//! `tests/fmi_soak.rs`. Variables are found by name in the FMU's
//! modelDescription.xml, as an importer finds them.

use fmi_sys::fmi2::*;
use r2r_core::Machine;
use r2r_fmi2 as fmi;
use std::collections::HashMap;
use std::ffi::{c_char, CString};
use std::ptr;
use std::time::Instant;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;

/// Resident set size of this process in kB (Linux /proc/self/statm).
pub fn rss_kb() -> u64 {
    let text = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = text
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(0);
    pages * 4
}

/// CPU time of the calling thread in s (wall clock where unavailable).
pub fn cpu_seconds(start: Instant) -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|t| t.split_whitespace().next()?.parse::<f64>().ok())
        .map_or_else(|| start.elapsed().as_secs_f64(), |ns| ns * 1e-9)
}

/// Sums with Kahan compensation: millions of terms of one sign and size.
#[derive(Default, Clone, Copy)]
struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let y = x - self.c;
        let t = self.s + y;
        self.c = (t - self.s) - y;
        self.s = t;
    }
}

/// One instance of a preset's FMU with its resources folder.
pub struct Fmu {
    pub c: fmi2Component,
    vrs: HashMap<String, u32>,
    _dir: tempfile::TempDir,
}

impl Fmu {
    pub fn new(machine: &Machine) -> Fmu {
        let dir = tempfile::tempdir().expect("tempdir");
        std::fs::write(dir.path().join("machine.toml"), machine.to_toml()).expect("write toml");
        let xml = r2r_interface::description::model_description_xml(machine);
        let mut vrs = HashMap::new();
        for chunk in xml.split("<ScalarVariable ").skip(1) {
            let attr = |key: &str| {
                let at = chunk.find(&format!("{key}=\""))? + key.len() + 2;
                chunk[at..].split('"').next().map(str::to_string)
            };
            if let (Some(name), Some(vr)) = (attr("name"), attr("valueReference")) {
                vrs.insert(name, vr.parse().expect("valueReference"));
            }
        }
        let uri = CString::new(format!("file://{}", dir.path().display())).expect("uri");
        let guid = CString::new(r2r_interface::fmu_guid(machine)).expect("guid");
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        };
        // SAFETY: every pointer lives across the call.
        let c = unsafe {
            fmi::fmi2Instantiate(
                c"soak".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate");
        Fmu { c, vrs, _dir: dir }
    }

    pub fn vr(&self, name: &str) -> u32 {
        *self
            .vrs
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    pub fn reals(&self, vrs: &[u32], out: &mut [f64]) {
        // SAFETY: c is live; vrs and out hold vrs.len() values.
        let s = unsafe { fmi::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, OK, "fmi2GetReal");
    }

    pub fn real(&self, name: &str) -> f64 {
        let mut x = [0.0];
        self.reals(&[self.vr(name)], &mut x);
        x[0]
    }

    pub fn set_real(&self, vr: u32, x: f64) {
        // SAFETY: c is live; one value.
        assert_eq!(
            unsafe { fmi::fmi2SetReal(self.c, &vr, 1, &x) },
            OK,
            "fmi2SetReal"
        );
    }

    pub fn set_rate(&self, vr: u32, dx: f64) {
        // SAFETY: c is live; one value.
        let s = unsafe { fmi::fmi2SetRealInputDerivatives(self.c, &vr, 1, &1, &dx) };
        assert_eq!(s, OK, "fmi2SetRealInputDerivatives");
    }

    pub fn set_integer(&self, name: &str, k: i32) {
        let vr = self.vr(name);
        // SAFETY: c is live; one value.
        assert_eq!(
            unsafe { fmi::fmi2SetInteger(self.c, &vr, 1, &k) },
            OK,
            "fmi2SetInteger"
        );
    }

    pub fn initialize(&self, tolerance: f64) {
        // SAFETY: c is live.
        unsafe {
            assert_eq!(
                fmi::fmi2SetupExperiment(self.c, 1, tolerance, 0.0, 0, 0.0),
                OK
            );
            assert_eq!(fmi::fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi::fmi2ExitInitializationMode(self.c), OK);
        }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: c is live.
        unsafe { fmi::fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: c is live and freed once.
        unsafe { fmi::fmi2FreeInstance(self.c) };
    }
}

/// The slowly varying speed reference: 0 to 0.1 m/s and back every
/// `period` s (uflex's unwinder holds ~239 m of web: an hour at a mean
/// 0.05 m/s moves 180 m of it), and its rate.
pub fn v_ref(t: f64, period: f64) -> (f64, f64) {
    let w = 2.0 * std::f64::consts::PI / period;
    (0.05 * (1.0 - (w * t).cos()), 0.05 * w * (w * t).sin())
}

/// One sample of the long run, every `sample_every` steps.
#[derive(Debug, Clone)]
pub struct Sample {
    pub t: f64,
    pub rss_kb: u64,
    /// CPU µs per fmi2DoStep (with the input calls) since the last sample.
    pub us_per_step: f64,
    /// MODEL.md §10 identity error relative to the web moved so far.
    pub identity: f64,
    /// The quadrature's own uncertainty, relative to the same.
    pub quadrature: f64,
    pub moved: f64,
}

/// uflex in speed regulation (`control_mode = 1`) following [`v_ref`]
/// (period 10 min, or `period` s) for
/// `duration` s in communication steps of `h`, with the importer's
/// `tolerance`. The web-length identity is computed as in
/// tests/model_machine.rs (`web_length_error`), from the FMU's outputs:
/// the tension rates summed over the spans against the lengths wound
/// (theta (R(0) + R)/2 of the winders) and the tension flux integrated by
/// composite Simpson over the communication points (the trapezoid rule
/// beside it bounds the quadrature's error).
pub fn long_run(duration: f64, h: f64, tolerance: f64, samples: usize, period: f64) -> Vec<Sample> {
    let m = Machine::preset("uflex").expect("preset");
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let f = Fmu::new(&m);
    f.set_integer("control_mode", 1);
    let vref = f.vr("v_ref");
    f.set_real(vref, v_ref(0.0, period).0);
    f.initialize(tolerance);
    let roll = |k: usize, q: &str| format!("{}.{q}", m.rolls[k].name);
    let span = |i: usize, q: &str| format!("span[{}].{q}", i + 1);
    let ea = f.real("web.E") * f.real("web.h") * f.real("web.b");
    let t_unwind = f.real("T_unwind");
    let r0: Vec<f64> = (0..nr).map(|k| f.real(&roll(k, "R0"))).collect();
    let len: Vec<f64> = (0..ns).map(|i| f.real(&span(i, "L"))).collect();
    // Read each communication point: the spans' T, then V, theta, R of the winders.
    let mut vrs: Vec<u32> = (0..ns).map(|i| f.vr(&span(i, "T"))).collect();
    for k in [0, nr - 1] {
        for q in ["V", "theta", "R"] {
            vrs.push(f.vr(&roll(k, q)));
        }
    }
    let mut y = vec![0.0; vrs.len()];
    f.reals(&vrs, &mut y);
    let t0: Vec<f64> = y[..ns].to_vec();
    let flux = |y: &[f64]| {
        let (v1, vn) = (y[ns], y[ns + 3]);
        let inflow = if v1 >= 0.0 { t_unwind } else { y[0] } * v1;
        (inflow - y[ns - 1] * vn, v1.abs())
    };
    // Simpson weights 1, 4, 2, 4, ..., 4, 1 over the points so far.
    let (mut odd, mut even, mut moved_odd, mut moved_even) = (
        Sum::default(),
        Sum::default(),
        Sum::default(),
        Sum::default(),
    );
    let mut trap = Sum::default();
    let first = flux(&y);
    even.add(first.0);
    moved_even.add(first.1);
    let mut prev = first.0;

    let steps = (duration / h).round() as usize;
    let every = (steps / samples.max(1)).max(2) & !1;
    let start = Instant::now();
    let mut cpu_mark = cpu_seconds(start);
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        let (v, dv) = v_ref(t, period);
        f.set_real(vref, v);
        f.set_rate(vref, dv);
        let s = f.do_step(t, h);
        assert!(
            s == OK || s == WARNING,
            "fmi2DoStep at t = {t} returned {s}"
        );
        f.reals(&vrs, &mut y);
        let (q, a) = flux(&y);
        trap.add(0.5 * h * (prev + q));
        prev = q;
        let j = k + 1;
        if j % 2 == 1 {
            odd.add(q);
            moved_odd.add(a);
        } else {
            even.add(q);
            moved_even.add(a);
        }
        if j % every == 0 || j == steps {
            let cpu = cpu_seconds(start);
            // Simpson on points 0..=j (j even): interior evens count twice.
            let simpson = |odd: Sum, even: Sum, f0: f64, fj: f64| {
                h / 3.0 * (4.0 * odd.s + 2.0 * even.s - f0 - fj)
            };
            let net = simpson(odd, even, first.0, q);
            let moved = simpson(moved_odd, moved_even, first.1, a);
            let lhs: f64 = (0..ns).map(|i| len[i] * (y[i] - t0[i]) / ea).sum();
            let length = |k: usize, at: usize| y[at + 1] * (r0[k] + y[at + 2]) / 2.0;
            let rhs = length(nr - 1, ns + 3) - length(0, ns) + net / ea;
            out.push(Sample {
                t: t + h,
                rss_kb: rss_kb(),
                us_per_step: (cpu - cpu_mark) * 1e6 / every as f64,
                identity: (lhs - rhs).abs() / moved,
                quadrature: (net - trap.s).abs() / ea / moved,
                moved,
            });
            cpu_mark = cpu;
        }
    }
    out
}

/// `cycles` rounds of fmi2GetFMUstate (into a new state), fmi2DoStep,
/// fmi2SetFMUstate, fmi2FreeFMUstate on uflex, with a serialize and
/// deserialize round trip every 10th; RSS in kB after each tenth of them.
pub fn state_cycles(cycles: usize) -> Vec<u64> {
    let m = Machine::preset("uflex").expect("preset");
    let f = Fmu::new(&m);
    f.initialize(1e-6);
    let mut rss = Vec::new();
    let mut t = 0.0;
    for k in 0..cycles {
        let mut s: fmi2FMUstate = ptr::null_mut();
        // SAFETY: c is live; every state is freed in the same round.
        unsafe {
            assert_eq!(fmi::fmi2GetFMUstate(f.c, &mut s), OK, "fmi2GetFMUstate");
            assert_eq!(f.do_step(t, 1e-4), OK, "fmi2DoStep");
            assert_eq!(fmi::fmi2SetFMUstate(f.c, s), OK, "fmi2SetFMUstate");
            if k % 10 == 0 {
                let mut n = 0;
                assert_eq!(fmi::fmi2SerializedFMUstateSize(f.c, s, &mut n), OK);
                let mut buf = vec![0u8; n];
                let p = buf.as_mut_ptr() as *mut c_char;
                assert_eq!(fmi::fmi2SerializeFMUstate(f.c, s, p, n), OK);
                let mut s2: fmi2FMUstate = ptr::null_mut();
                assert_eq!(fmi::fmi2DeSerializeFMUstate(f.c, p, n, &mut s2), OK);
                assert_eq!(fmi::fmi2SetFMUstate(f.c, s2), OK);
                assert_eq!(fmi::fmi2FreeFMUstate(f.c, &mut s2), OK);
            }
            assert_eq!(fmi::fmi2FreeFMUstate(f.c, &mut s), OK, "fmi2FreeFMUstate");
        }
        // Every tenth round goes on from the step instead of going back.
        if k % 10 == 5 {
            assert_eq!(f.do_step(t, 1e-4), OK);
            t += 1e-4;
        }
        if (k + 1) % (cycles / 10).max(1) == 0 {
            rss.push(rss_kb());
        }
    }
    rss
}
