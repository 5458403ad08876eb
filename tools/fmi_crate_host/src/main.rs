//! `fmi_crate_host FMU [CYCLES] [--fmi3] [--outputs NAME,NAME,...]`: the `fmi` crate
//! (crates.io) loads the FMU (its own unpacking, platform folder and binding), instantiates it
//! for Co-Simulation and runs the default experiment (no start values: the paper's Table 2
//! case) over CYCLES gait cycles (default 10) of 1.44 s in 1 ms steps. Every call must return
//! fmi2OK / fmi3OK (not a warning): exit status 0, else 1 with the failing call named.
//!
//! The FMI version is the modelDescription.xml's fmiVersion (`--fmi3` insists on 3.0). An FMI
//! 3.0 FMU is instantiated without event mode and without early return; every fmi3DoStep must
//! also ask for no event handling and no termination, not return early, and reach t + h
//! (lastSuccessfulTime, to 1e-9 s). The outputs read and checked for finiteness are the three
//! pelvis angles unless `--outputs` names other Float64/Real variables (for trying the host on
//! another FMU, such as a Reference FMU).

use std::process::ExitCode;

/// The FMU's default gait.stride_time (s).
const STRIDE_S: f64 = 1.44;
/// The communication step (s).
const STEP_S: f64 = 1e-3;
/// The outputs read after every step unless `--outputs` says otherwise.
const ANGLES: [&str; 3] = ["pelvis.psi", "pelvis.theta", "pelvis.phi"];

/// What both runs share: the stop time, the step count and the check of the outputs.
struct Run {
    stop: f64,
    steps: usize,
    largest: f64,
}

impl Run {
    fn new(cycles: f64) -> Self {
        let stop = cycles * STRIDE_S;
        Run {
            stop,
            steps: (stop / STEP_S).round() as usize,
            largest: 0.0,
        }
    }

    fn t(&self, k: usize) -> f64 {
        k as f64 * STEP_S
    }

    /// The outputs after the step from t: finite, and their largest magnitude so far.
    fn outputs(&mut self, t: f64, q: &[f64]) -> Result<(), String> {
        if !q.iter().all(|x| x.is_finite()) {
            return Err(format!("non-finite outputs {q:?} at t = {} s", t + STEP_S));
        }
        self.largest = q.iter().fold(self.largest, |m, x| m.max(x.abs()));
        Ok(())
    }

    /// The FMU's time at the end, and the summary line.
    fn finish(&self, time: f64, status: &str) -> Result<String, String> {
        if (time - self.stop).abs() > 1e-9 {
            return Err(format!("the FMU's time is {time} s, not {} s", self.stop));
        }
        Ok(format!(
            "{} steps of {STEP_S} s to t = {time} s, every call {status}; largest |angle| {:.4} rad",
            self.steps, self.largest
        ))
    }
}

fn run_fmi2(path: &str, cycles: f64, names: &[String]) -> Result<String, String> {
    use fmi::fmi2::import::Fmi2Import;
    use fmi::fmi2::instance::{CoSimulation, Common};
    use fmi::fmi2::Fmi2Res;
    use fmi::traits::FmiImport;

    fn ok(what: &str, r: Result<Fmi2Res, fmi::fmi2::Fmi2Error>) -> Result<(), String> {
        match r {
            Ok(Fmi2Res::OK) => Ok(()),
            other => Err(format!("{what} returned {other:?}, not fmi2OK")),
        }
    }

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
    let outputs = names.iter().map(|n| vr(n)).collect::<Result<Vec<_>, _>>()?;
    let time_vr = vr("time")?;
    let mut inst = import
        .instantiate_cs("fmi-crate", false, true)
        .map_err(|e| format!("fmi2Instantiate: {e}"))?;
    let mut run = Run::new(cycles);
    ok(
        "fmi2SetupExperiment",
        inst.setup_experiment(None, 0.0, Some(run.stop)),
    )?;
    ok(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    )?;
    ok(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    )?;
    let mut q = vec![0.0; outputs.len()];
    for k in 0..run.steps {
        let t = run.t(k);
        ok(
            &format!("fmi2DoStep at t = {t} s"),
            inst.do_step(t, STEP_S, true),
        )?;
        ok("fmi2GetReal", inst.get_real(&outputs, &mut q))?;
        run.outputs(t, &q)?;
    }
    let mut time = [f64::NAN];
    ok("fmi2GetReal(time)", inst.get_real(&[time_vr], &mut time))?;
    ok("fmi2Terminate", inst.terminate())?;
    run.finish(time[0], "fmi2OK")
}

fn run_fmi3(path: &str, cycles: f64, names: &[String]) -> Result<String, String> {
    use fmi::fmi3::import::Fmi3Import;
    use fmi::fmi3::schema::{AbstractVariableTrait, Variable};
    use fmi::fmi3::{CoSimulation, Common, Fmi3Error, Fmi3Model, Fmi3Res, GetSet};
    use fmi::traits::FmiImport;

    fn ok(what: &str, r: Result<Fmi3Res, Fmi3Error>) -> Result<(), String> {
        match r {
            Ok(Fmi3Res::OK) => Ok(()),
            other => Err(format!("{what} returned {other:?}, not fmi3OK")),
        }
    }

    let import: Fmi3Import =
        fmi::import::from_path(path).map_err(|e| format!("cannot load {path}: {e}"))?;
    let md = import.model_description();
    let vr = |name: &str| {
        md.model_variables
            .variables
            .iter()
            .find_map(|v| match v {
                Variable::Float64(f) if f.name() == name => Some(f.value_reference()),
                _ => None,
            })
            .ok_or_else(|| format!("no Float64 variable {name}"))
    };
    let outputs = names.iter().map(|n| vr(n)).collect::<Result<Vec<_>, _>>()?;
    let time_vr = vr("time")?;
    // No event mode, no early return, no intermediate variables.
    let mut inst = import
        .instantiate_cs("fmi-crate", false, true, false, false, &[])
        .map_err(|e| format!("fmi3InstantiateCoSimulation: {e}"))?;
    let mut run = Run::new(cycles);
    ok(
        "fmi3EnterInitializationMode",
        inst.enter_initialization_mode(None, 0.0, Some(run.stop)),
    )?;
    ok(
        "fmi3ExitInitializationMode",
        inst.exit_initialization_mode(),
    )?;
    let mut q = vec![0.0; outputs.len()];
    for k in 0..run.steps {
        let t = run.t(k);
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, f64::NAN);
        let what = format!("fmi3DoStep at t = {t} s");
        ok(
            &what,
            inst.do_step(
                t,
                STEP_S,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            ),
        )?;
        if event || terminate || early {
            return Err(format!(
                "{what}: eventHandlingNeeded {event}, terminateSimulation {terminate}, \
                 earlyReturn {early} (all must be false)"
            ));
        }
        if (last - (t + STEP_S)).abs() > 1e-9 {
            return Err(format!("{what}: lastSuccessfulTime {last} s, not t + h"));
        }
        ok("fmi3GetFloat64", inst.get_float64(&outputs, &mut q))?;
        run.outputs(t, &q)?;
    }
    let mut time = [f64::NAN];
    ok(
        "fmi3GetFloat64(time)",
        inst.get_float64(&[time_vr], &mut time),
    )?;
    ok("fmi3Terminate", inst.terminate())?;
    run.finish(time[0], "fmi3OK")
}

/// 2 or 3: the fmiVersion of the FMU's modelDescription.xml.
fn fmi_version(path: &str) -> Result<u8, String> {
    use fmi::schema::traits::FmiModelDescription;
    use fmi::schema::MajorVersion;
    let md = fmi::import::peek_descr_path(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    match md.major_version() {
        Ok(MajorVersion::FMI2) => Ok(2),
        Ok(MajorVersion::FMI3) => Ok(3),
        other => Err(format!("{path}: unsupported FMI version {other:?}")),
    }
}

const USAGE: &str = "usage: fmi_crate_host FMU [CYCLES] [--fmi3] [--outputs NAME,NAME,...]";

fn main() -> ExitCode {
    let mut positional = Vec::new();
    let mut fmi3 = false;
    let mut names: Vec<String> = ANGLES.iter().map(|s| s.to_string()).collect();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--fmi3" => fmi3 = true,
            "--outputs" => match args.next() {
                Some(list) if list.split(',').all(|n| !n.is_empty()) => {
                    names = list.split(',').map(str::to_string).collect();
                }
                _ => {
                    eprintln!("fmi_crate_host: --outputs needs NAME,NAME,...\n{USAGE}");
                    return ExitCode::FAILURE;
                }
            },
            _ if a.starts_with("--") => {
                eprintln!("fmi_crate_host: unknown option {a}\n{USAGE}");
                return ExitCode::FAILURE;
            }
            _ => positional.push(a),
        }
    }
    let (Some(path), true) = (positional.first(), positional.len() <= 2) else {
        eprintln!("{USAGE}");
        return ExitCode::FAILURE;
    };
    let cycles = match positional.get(1).map(|c| c.parse::<f64>()) {
        None => 10.0,
        Some(Ok(c)) if c > 0.0 && c <= 1000.0 => c,
        Some(_) => {
            eprintln!("fmi_crate_host: CYCLES must be a number in (0, 1000]");
            return ExitCode::FAILURE;
        }
    };
    let result = match fmi_version(path) {
        Ok(3) => run_fmi3(path, cycles, &names),
        Ok(_) if fmi3 => Err(format!("{path} is not an FMI 3.0 FMU (--fmi3)")),
        Ok(_) => run_fmi2(path, cycles, &names),
        Err(e) => Err(e),
    };
    match result {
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
