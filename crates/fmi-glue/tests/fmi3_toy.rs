//! The FMI 3.0 C functions of the glue, driven for the toy lag through their generic Rust
//! functions (`fmi3DoStep::<Lag>`, ...) with a Rust logger: instantiation checks, the state
//! machine, Co-Simulation steps equal to the FMI 2.0 path's to the bit, FMU states, getters
//! of types without variables, unsupported functions.

mod lag;

use core::ffi::{c_char, c_int, c_void, CStr};
use fmi_glue::fmi2::abi as fmi2;
use fmi_glue::fmi3::abi::*;
use fmi_glue::FmuModel;
use lag::Lag;
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::Mutex;

const OK: c_int = 0;
const DISCARD: c_int = 2;
const ERROR: c_int = 3;
/// Value references of the lag: time, tau (s), u, y.
const TAU: u32 = 1;
const U: u32 = 2;
const Y: u32 = 3;

/// What the FMU logged: (status, category, message).
#[derive(Default)]
struct Log(Mutex<Vec<(c_int, String, String)>>);

impl Log {
    fn take(&self) -> Vec<(c_int, String, String)> {
        std::mem::take(&mut *self.0.lock().unwrap())
    }
    fn has(&self, status: c_int, text: &str) -> bool {
        self.0
            .lock()
            .unwrap()
            .iter()
            .any(|(s, _, m)| *s == status && m.contains(text))
    }
}

/// The `fmi3LogMessageCallback` of the tests: the environment is a `Log`.
unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: every instance of these tests gets a live `Log` as its environment, and the FMU
    // passes NUL-terminated strings.
    let (log, category, message) = unsafe {
        (
            &*(env as *const Log),
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    log.0.lock().unwrap().push((status, category, message));
}

fn token() -> CString {
    CString::new(Lag::description().fmi3_token()).unwrap()
}

/// A Co-Simulation instance logging into `log`, or null.
fn instantiate_cs(log: &Log, name: &str, token: Option<&CString>, event_mode: bool) -> *mut c_void {
    let name = CString::new(name).unwrap();
    // SAFETY: valid C strings (or null), and `log` outlives the instance in every test.
    unsafe {
        fmi3InstantiateCoSimulation::<Lag>(
            name.as_ptr(),
            token.map_or(null(), |t| t.as_ptr()),
            c"/tmp/lag/resources".as_ptr(),
            false,
            false,
            event_mode,
            true,
            null(),
            0,
            log as *const Log as *mut c_void,
            Some(record),
            None,
        )
    }
}

/// An initialized Co-Simulation instance (τ = 0.5 s, u = 2, start 0 s, stop 10 s).
fn initialized(log: &Log) -> *mut c_void {
    let c = instantiate_cs(log, "lag", Some(&token()), false);
    assert!(!c.is_null());
    // SAFETY: `c` is a live instance; the arrays have the lengths given.
    unsafe {
        assert_eq!(
            fmi3SetFloat64::<Lag>(c, [TAU, U].as_ptr(), 2, [0.5, 2.0].as_ptr(), 2),
            OK
        );
        assert_eq!(
            fmi3EnterInitializationMode::<Lag>(c, false, 0.0, 0.0, true, 10.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode::<Lag>(c), OK);
    }
    c
}

/// One `fmi3DoStep` of `h` s from `t`: (status, terminateSimulation, lastSuccessfulTime).
fn step(c: *mut c_void, t: f64, h: f64) -> (c_int, bool, f64) {
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    // SAFETY: `c` is a live instance and the outputs are writable.
    let s = unsafe {
        fmi3DoStep::<Lag>(
            c,
            t,
            h,
            false,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    };
    if s == OK || s == DISCARD {
        assert!(!event && !early, "no event, no early return");
    }
    (s, terminate, last)
}

/// An FMI 2.0 Co-Simulation instance of the lag, without a logger.
fn fmi2_lag() -> *mut c_void {
    let callbacks = fmi2::Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
    let guid = CString::new(Lag::description().guid()).unwrap();
    // SAFETY: valid C strings and callbacks (copied by the FMU).
    let c = unsafe {
        fmi2::fmi2Instantiate::<Lag>(c"two".as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 0)
    };
    assert!(!c.is_null());
    c
}

fn y3(c: *mut c_void) -> f64 {
    let mut y = f64::NAN;
    // SAFETY: `c` is a live instance; one value reference, one value.
    assert_eq!(unsafe { fmi3GetFloat64::<Lag>(c, &Y, 1, &mut y, 1) }, OK);
    y
}

#[test]
fn instantiation_checks_its_arguments() {
    let log = Log::default();
    let c = instantiate_cs(&log, "lag", Some(&token()), false);
    assert!(!c.is_null());
    // SAFETY: `c` is live and freed once.
    unsafe { fmi3FreeInstance::<Lag>(c) };
    assert!(log.take().is_empty(), "nothing to report");

    let wrong = CString::new("{wrong}").unwrap();
    assert!(instantiate_cs(&log, "lag", Some(&wrong), false).is_null());
    assert!(log.has(
        ERROR,
        "fmi3InstantiateCoSimulation: wrong instantiationToken {wrong}"
    ));
    assert!(log.has(ERROR, Lag::description().fmi3_token()));
    // The FMI 2.0 GUID is not the FMI 3.0 token.
    let guid = CString::new(Lag::description().guid()).unwrap();
    assert_ne!(guid, token());
    assert!(instantiate_cs(&log, "lag", Some(&guid), false).is_null());
    assert!(instantiate_cs(&log, "lag", None, false).is_null());
    assert!(log.has(ERROR, "instantiationToken is NULL"));
    assert!(instantiate_cs(&log, " \t", Some(&token()), false).is_null());
    assert!(log.has(ERROR, "white space"));
    assert!(instantiate_cs(&log, "", Some(&token()), false).is_null());
    assert!(log.has(ERROR, "instance name is NULL or empty"));
    assert!(instantiate_cs(&log, "lag", Some(&token()), true).is_null());
    assert!(log.has(ERROR, "eventModeUsed = true"));
    log.take();

    // The lag is Co-Simulation only: no Model Exchange instance.
    let t = token();
    // SAFETY: valid C strings; `log` outlives the call.
    let me = unsafe {
        fmi3InstantiateModelExchange::<Lag>(
            c"me".as_ptr(),
            t.as_ptr(),
            null(),
            false,
            false,
            &log as *const Log as *mut c_void,
            Some(record),
        )
    };
    assert!(me.is_null());
    assert!(log.has(
        ERROR,
        "fmi3InstantiateModelExchange: this FMU implements Co-Simulation only"
    ));
    // SAFETY: as above.
    let se = unsafe {
        fmi3InstantiateScheduledExecution::<Lag>(
            c"se".as_ptr(),
            t.as_ptr(),
            null(),
            false,
            false,
            &log as *const Log as *mut c_void,
            Some(record),
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
    assert!(log.has(ERROR, "Scheduled Execution is not supported"));
    // No logger: refused all the same, nothing called.
    // SAFETY: as above, without a logger.
    let quiet = unsafe {
        fmi3InstantiateCoSimulation::<Lag>(
            c"q".as_ptr(),
            wrong.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(quiet.is_null());
    // SAFETY: a static C string.
    assert_eq!(unsafe { CStr::from_ptr(fmi3GetVersion()) }, c"3.0");
}

#[test]
fn illegal_calls_and_foreign_pointers_are_errors() {
    let log = Log::default();
    let c = instantiate_cs(&log, "lag", Some(&token()), false);
    // A step before initialization.
    assert_eq!(step(c, 0.0, 0.1).0, ERROR);
    assert!(log.has(ERROR, "fmi3DoStep: illegal call sequence"));
    // FMI 3.0 has no Error state: Terminated, where values can still be read and the FMU
    // reset, but not stepped or terminated.
    let mut tau = f64::NAN;
    // SAFETY: `c` is live; one value reference, one value.
    unsafe {
        assert_eq!(fmi3GetFloat64::<Lag>(c, &TAU, 1, &mut tau, 1), OK);
        assert_eq!(tau, 1.0);
        assert_eq!(fmi3Terminate::<Lag>(c), ERROR);
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        // Start values are readable right after instantiation (FMI 2.0 did not allow it).
        assert_eq!(fmi3GetFloat64::<Lag>(c, &TAU, 1, &mut tau, 1), OK);
        // Co-Simulation has no Event Mode and no Model Exchange functions.
        assert_eq!(
            fmi3EnterInitializationMode::<Lag>(c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode::<Lag>(c), OK);
        assert_eq!(fmi3EnterEventMode::<Lag>(c), ERROR);
        assert!(log.has(ERROR, "fmi3EnterEventMode: illegal call sequence"));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        assert_eq!(fmi3EnterStepMode::<Lag>(c), ERROR);
        assert_eq!(fmi3SetTime::<Lag>(c, 0.0), ERROR);
        let mut n = 7usize;
        assert_eq!(fmi3GetNumberOfContinuousStates::<Lag>(c, &mut n), ERROR);
        assert_eq!(n, 7, "nothing written on an error");
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        // Null and foreign instances: an error, no crash, nothing logged through them.
        assert_eq!(fmi3Terminate::<Lag>(null_mut()), ERROR);
        fmi3FreeInstance::<Lag>(null_mut());
        let c2 = fmi2_lag();
        assert!(!c2.is_null());
        assert_eq!(
            fmi3Reset::<Lag>(c2),
            ERROR,
            "an FMI 2.0 instance is foreign here"
        );
        assert_eq!(fmi2::fmi2Reset::<Lag>(c), ERROR, "and the reverse");
        assert_eq!(fmi2::fmi2Reset::<Lag>(c2), OK);
        fmi3FreeInstance::<Lag>(c2); // ignored: not an FMI 3.0 instance
        assert_eq!(fmi2::fmi2Reset::<Lag>(c2), OK, "still alive");
        fmi2::fmi2FreeInstance::<Lag>(c2);
        fmi3FreeInstance::<Lag>(c);
    }
}

/// The same experiment through FMI 2.0 and FMI 3.0: the same outputs to the bit.
#[test]
fn steps_equal_the_fmi2_path_to_the_bit() {
    let h = 0.1;
    let fmi2_y: Vec<f64> = {
        // SAFETY: valid C strings and callbacks; the arrays have the lengths given; `c` is
        // freed once.
        unsafe {
            let c = fmi2_lag();
            assert_eq!(
                fmi2::fmi2SetupExperiment::<Lag>(c, 0, 0.0, 0.0, 1, 10.0),
                OK
            );
            assert_eq!(
                fmi2::fmi2SetReal::<Lag>(c, [TAU, U].as_ptr(), 2, [0.5, 2.0].as_ptr()),
                OK
            );
            assert_eq!(fmi2::fmi2EnterInitializationMode::<Lag>(c), OK);
            assert_eq!(fmi2::fmi2ExitInitializationMode::<Lag>(c), OK);
            let ys = (0..20)
                .map(|k| {
                    assert_eq!(fmi2::fmi2DoStep::<Lag>(c, k as f64 * h, h, 1), OK);
                    let mut y = f64::NAN;
                    assert_eq!(fmi2::fmi2GetReal::<Lag>(c, &Y, 1, &mut y), OK);
                    y
                })
                .collect();
            fmi2::fmi2FreeInstance::<Lag>(c);
            ys
        }
    };
    let log = Log::default();
    let c = initialized(&log);
    // The lag's time is the sum of its steps (s).
    let mut t = 0.0;
    let fmi3_y: Vec<f64> = (0..20)
        .map(|k| {
            let (s, terminate, last) = step(c, k as f64 * h, h);
            t += h;
            assert_eq!((s, terminate, last.to_bits()), (OK, false, t.to_bits()));
            y3(c)
        })
        .collect();
    let bits = |v: &[f64]| v.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&fmi3_y), bits(&fmi2_y));
    assert!(fmi3_y[19] > 1.9 && fmi3_y[19] < 2.0, "{fmi3_y:?}");
    // A step from another time than the FMU's is an error naming both.
    assert_eq!(step(c, 5.0, h).0, ERROR);
    assert!(log.has(
        ERROR,
        "fmi3DoStep: currentCommunicationPoint = 5 s does not match"
    ));
    // SAFETY: `c` is live and freed once.
    unsafe { fmi3FreeInstance::<Lag>(c) };
}

#[test]
fn discard_ends_stepping() {
    let log = Log::default();
    let c = initialized(&log);
    // A huge step diverges (|y| > 10): Discard, the time reached, no further step.
    let (s, terminate, last) = step(c, 0.0, 5.0);
    assert_eq!(s, DISCARD);
    assert!(!terminate, "the lag never asks to terminate");
    assert_eq!(last, 5.0);
    assert!(y3(c) > 10.0);
    assert_eq!(step(c, 5.0, 0.1).0, ERROR);
    assert!(log.has(ERROR, "not allowed in state StepFailed"));
    // SAFETY: `c` is live and freed once.
    unsafe { fmi3FreeInstance::<Lag>(c) };
}

#[test]
fn fmu_states_round_trip_through_bytes() {
    let log = Log::default();
    let c = initialized(&log);
    step(c, 0.0, 0.1);
    let mut state: *mut c_void = null_mut();
    // SAFETY: `c` is live; the state slots and byte buffers are valid for the calls.
    unsafe {
        assert_eq!(fmi3GetFMUState::<Lag>(c, &mut state), OK);
        assert!(!state.is_null());
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize::<Lag>(c, state, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState::<Lag>(c, state, bytes.as_mut_ptr(), size),
            OK
        );
        assert_eq!(
            fmi3SerializeFMUState::<Lag>(c, state, bytes.as_mut_ptr(), size - 1),
            ERROR,
            "a wrong size is refused"
        );
        // The error left the instance in Terminated: states still work there.
        let mut back: *mut c_void = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState::<Lag>(c, bytes.as_ptr(), size, &mut back),
            OK
        );
        assert_eq!(fmi3SetFMUState::<Lag>(c, back), OK);
        let y_then = y3(c);
        step(c, 0.1, 0.1);
        let y_next = y3(c);
        assert_ne!(y_next, y_then);
        // Back to the state and the same step again: the same value to the bit.
        assert_eq!(fmi3SetFMUState::<Lag>(c, state), OK);
        assert_eq!(y3(c).to_bits(), y_then.to_bits());
        step(c, 0.1, 0.1);
        assert_eq!(y3(c).to_bits(), y_next.to_bits());
        // A state of one version is a state of the other (the same model and table).
        let c2 = fmi2_lag();
        let mut s2: *mut c_void = null_mut();
        assert_eq!(
            fmi2::fmi2DeSerializeFMUstate::<Lag>(c2, bytes.as_ptr().cast(), size, &mut s2),
            OK
        );
        assert_eq!(fmi2::fmi2SetFMUstate::<Lag>(c2, s2), OK);
        let mut y2 = f64::NAN;
        assert_eq!(fmi2::fmi2GetReal::<Lag>(c2, &Y, 1, &mut y2), OK);
        assert_eq!(y2.to_bits(), y_then.to_bits());
        // A state of another instance is refused.
        assert_eq!(fmi3SetFMUState::<Lag>(c, s2), ERROR);
        assert!(log.has(ERROR, "is not an FMU state of this instance"));
        fmi2::fmi2FreeInstance::<Lag>(c2);
        // Corrupt bytes are refused.
        bytes[HEADER_BYTE] ^= 1;
        let mut bad: *mut c_void = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState::<Lag>(c, bytes.as_ptr(), size, &mut bad),
            ERROR
        );
        assert!(bad.is_null());
        assert_eq!(fmi3FreeFMUState::<Lag>(c, &mut back), OK);
        assert!(back.is_null());
        assert_eq!(fmi3FreeFMUState::<Lag>(c, &mut state), OK);
        fmi3FreeInstance::<Lag>(c);
    }
}

/// A byte of the serialized header (the magic).
const HEADER_BYTE: usize = 0;

#[test]
fn values_of_types_without_variables_and_counts() {
    let log = Log::default();
    let c = instantiate_cs(&log, "lag", Some(&token()), false);
    // SAFETY: `c` is live; every array has the length given (or is null with length 0).
    unsafe {
        assert_eq!(fmi3GetFloat32::<Lag>(c, null(), 0, null_mut(), 0), OK);
        assert_eq!(fmi3SetUInt64::<Lag>(c, null(), 0, null(), 0), OK);
        let mut f = 0f32;
        assert_eq!(fmi3GetFloat32::<Lag>(c, &Y, 1, &mut f, 1), ERROR);
        assert!(log.has(
            ERROR,
            "fmi3GetFloat32: value reference 3: this FMU has no Float32 variables"
        ));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        let mut s: Fmi3String = null();
        assert_eq!(
            fmi3GetString::<Lag>(c, [2, 1].as_ptr(), 2, &mut s, 2),
            ERROR
        );
        assert!(log.has(ERROR, "value reference 2: this FMU has no String variables"));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        let mut sizes = 0usize;
        let mut bin: Fmi3Binary = null();
        assert_eq!(
            fmi3GetBinary::<Lag>(c, &U, 1, &mut sizes, &mut bin, 1),
            ERROR
        );
        assert!(log.has(ERROR, "no Binary variables"));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        // The lag's variables are Float64: another family names the type.
        let mut i = 0i32;
        assert_eq!(fmi3GetInt32::<Lag>(c, &Y, 1, &mut i, 1), ERROR);
        assert!(log.has(
            ERROR,
            "value reference 3 is `y`, a Float64 variable, not Int32"
        ));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        let mut b = false;
        assert_eq!(fmi3GetBoolean::<Lag>(c, &Y, 1, &mut b, 1), ERROR);
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        // nValues must equal nValueReferences.
        let mut two = [0.0; 2];
        assert_eq!(fmi3GetFloat64::<Lag>(c, &Y, 1, two.as_mut_ptr(), 2), ERROR);
        assert!(log.has(ERROR, "nValues = 2 but nValueReferences = 1"));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        // Set checks as in FMI 2.0: bounds, causality, atomic.
        assert_eq!(
            fmi3SetFloat64::<Lag>(c, [U, TAU].as_ptr(), 2, [5.0, 0.01].as_ptr(), 2),
            ERROR
        );
        assert!(log.has(ERROR, "below its minimum 0.1 s"));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        let mut u = f64::NAN;
        assert_eq!(fmi3GetFloat64::<Lag>(c, &U, 1, &mut u, 1), OK);
        assert_eq!(u, 1.0, "nothing was set");
        assert_eq!(fmi3SetFloat64::<Lag>(c, &Y, 1, &1.0, 1), ERROR);
        assert!(log.has(ERROR, "`y` is an output and cannot be set"));
        fmi3FreeInstance::<Lag>(c);
    }
}

#[test]
fn unsupported_functions_name_their_capability() {
    let log = Log::default();
    let c = initialized(&log);
    // SAFETY: `c` is live; the unused arrays are null with length 0.
    unsafe {
        let s =
            fmi3GetDirectionalDerivative::<Lag>(c, null(), 0, null(), 0, null(), 0, null_mut(), 0);
        assert_eq!(s, ERROR);
        assert!(log.has(
            ERROR,
            "fmi3GetDirectionalDerivative: not supported: providesDirectionalDerivatives = false"
        ));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        let mut n = 0usize;
        assert_eq!(
            fmi3GetNumberOfVariableDependencies::<Lag>(c, Y, &mut n),
            ERROR
        );
        assert!(log.has(ERROR, "providesPerElementDependencies = false"));
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        assert_eq!(fmi3EnterConfigurationMode::<Lag>(c), ERROR);
        assert!(log.has(ERROR, "no structural parameters"));
        // Never legal: the modes they belong to are never entered.
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        assert_eq!(fmi3ExitConfigurationMode::<Lag>(c), ERROR);
        assert_eq!(fmi3Reset::<Lag>(c), OK);
        assert_eq!(fmi3ActivateModelPartition::<Lag>(c, 0, 0.0), ERROR);
        assert!(log.has(ERROR, "fmi3ActivateModelPartition: illegal call sequence"));
        fmi3FreeInstance::<Lag>(c);
    }
}
