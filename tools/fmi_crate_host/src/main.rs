//! `fmi_crate_host FMU [CYCLES]`: the `fmi` crate (crates.io) loads the FMU (its own unpacking,
//! platform folder and binding), instantiates it for Co-Simulation and runs the default
//! experiment (no start values: the paper's Table 2 case) over CYCLES gait cycles (default 10)
//! of 1.44 s in 1 ms steps. Every call must return fmi2OK (not fmi2Warning): exit status 0,
//! else 1 with the failing call named.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::Fmi2Res;
use fmi::traits::FmiImport;
use std::process::ExitCode;

/// The FMU's default gait.stride_time (s).
const STRIDE_S: f64 = 1.44;
/// The communication step (s).
const STEP_S: f64 = 1e-3;

fn ok(what: &str, r: Result<Fmi2Res, fmi::fmi2::Fmi2Error>) -> Result<(), String> {
    match r {
        Ok(Fmi2Res::OK) => Ok(()),
        other => Err(format!("{what} returned {other:?}, not fmi2OK")),
    }
}

fn run(path: &str, cycles: f64) -> Result<String, String> {
    let import: Fmi2Import =
        fmi::import::from_path(path).map_err(|e| format!("cannot load {path}: {e}"))?;
    let md = import.model_description();
    let vr = |name: &str| {
        md.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
            .ok_or_else(|| format!("no variable {name}"))
    };
    let angles = [vr("pelvis.psi")?, vr("pelvis.theta")?, vr("pelvis.phi")?];
    let time_vr = vr("time")?;
    let mut inst = import
        .instantiate_cs("fmi-crate", false, true)
        .map_err(|e| format!("fmi2Instantiate: {e}"))?;
    let stop = cycles * STRIDE_S;
    ok(
        "fmi2SetupExperiment",
        inst.setup_experiment(None, 0.0, Some(stop)),
    )?;
    ok(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    )?;
    ok(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    )?;
    let steps = (stop / STEP_S).round() as usize;
    let mut q = [0.0; 3];
    let mut largest = 0.0f64;
    for k in 0..steps {
        let t = k as f64 * STEP_S;
        ok(
            &format!("fmi2DoStep at t = {t} s"),
            inst.do_step(t, STEP_S, true),
        )?;
        ok("fmi2GetReal", inst.get_real(&angles, &mut q))?;
        if !q.iter().all(|x| x.is_finite()) {
            return Err(format!("non-finite angles {q:?} at t = {} s", t + STEP_S));
        }
        largest = q.iter().fold(largest, |m, x| m.max(x.abs()));
    }
    let mut time = [f64::NAN];
    ok("fmi2GetReal(time)", inst.get_real(&[time_vr], &mut time))?;
    if (time[0] - stop).abs() > 1e-9 {
        return Err(format!("the FMU's time is {} s, not {stop} s", time[0]));
    }
    ok("fmi2Terminate", inst.terminate())?;
    Ok(format!(
        "{steps} steps of {STEP_S} s to t = {} s, every call fmi2OK; largest |angle| {largest:.4} rad",
        time[0]
    ))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: fmi_crate_host FMU [CYCLES]");
        return ExitCode::FAILURE;
    };
    let cycles = match args.get(1).map(|c| c.parse::<f64>()) {
        None => 10.0,
        Some(Ok(c)) if c > 0.0 && c <= 1000.0 => c,
        Some(_) => {
            eprintln!("fmi_crate_host: CYCLES must be a number in (0, 1000]");
            return ExitCode::FAILURE;
        }
    };
    match run(path, cycles) {
        Ok(summary) => {
            println!("fmi_crate_host: {summary}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmi_crate_host: {e}");
            ExitCode::FAILURE
        }
    }
}
