//! A randomized property test of the FMU's C ABI: random sequences of the FMI calls with
//! random arguments (sensible values, values just out of range, NaN, ±∞, huge and tiny
//! magnitudes, wrong value references, forged and corrupted serialized states, foreign state
//! pointers). Properties: every call returns a status in 0..=4 (and returns at all: the
//! limits bound each call's work), and an `fmi2GetReal` that returns `fmi2OK` never gives a
//! NaN. After `fmi2Fatal` the instance is freed and a new one made.
//!
//! CI runs [`DEFAULT_CALLS`] calls with seed [`DEFAULT_SEED`]; longer runs:
//! `PELVIC_FUZZ_CALLS=200000 PELVIC_FUZZ_SEED=7 cargo test --release -p pelvic-fmu --test fmu_fuzz`.

mod support;

use bipop_cmaes::rng::SplitMix64;
use std::ffi::{c_char, c_int, CString};
use support::*;

/// Calls per run in CI (a few seconds).
const DEFAULT_CALLS: usize = 20_000;
/// The seed in CI.
const DEFAULT_SEED: u64 = 1;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    match std::env::var(name) {
        Ok(s) => s
            .parse()
            .unwrap_or_else(|_| panic!("${name} = {s:?} is not a number")),
        Err(_) => default,
    }
}

struct Fuzz {
    rng: SplitMix64,
    inst: Inst,
    states: Vec<State>,
    blobs: Vec<Vec<u8>>,
    reals: Vec<Vr>,
    n_vars: u32,
    /// (call number, function, status) of every call, the last ones reported on failure.
    trace: Vec<(usize, &'static str, c_int)>,
    call: usize,
}

impl Fuzz {
    fn pick(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n as u64) as usize
    }

    /// A random one of the live states.
    fn some_state(&mut self) -> State {
        let k = self.pick(self.states.len());
        self.states[k]
    }

    fn chance(&mut self, p: f64) -> bool {
        self.rng.uniform() < p
    }

    /// A number of any kind: ordinary, boundary, absurd.
    fn value(&mut self) -> f64 {
        const SPECIAL: [f64; 14] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            5e16,
            -1e17,
            1e6,
            -1e6,
            f64::MIN_POSITIVE,
        ];
        if self.chance(0.3) {
            SPECIAL[self.pick(SPECIAL.len())]
        } else {
            let e = self.rng.uniform_in(-4.0, 4.0);
            let sign = if self.chance(0.3) { -1.0 } else { 1.0 };
            sign * self.rng.uniform() * 10f64.powf(e)
        }
    }

    /// A value reference: mostly of the table, sometimes not.
    fn vr(&mut self) -> Vr {
        if self.chance(0.05) {
            self.n_vars + self.pick(10) as Vr
        } else {
            self.pick(self.n_vars as usize) as Vr
        }
    }

    fn check(&mut self, func: &'static str, s: c_int) -> c_int {
        self.trace.push((self.call, func, s));
        assert!(
            (0..=4).contains(&s),
            "call {} {func}: status {s} not in 0..=4; last calls {:?}",
            self.call,
            &self.trace[self.trace.len().saturating_sub(20)..]
        );
        if s == FATAL {
            self.renew();
        }
        s
    }

    /// Free the instance (after fmi2Fatal, or now and then) and make a new one.
    fn renew(&mut self) {
        self.states.clear(); // freed with the instance
        let name = format!("fuzz{}", self.call);
        let on = self.chance(0.5);
        self.inst = fmu()
            .instantiate(Some(&name), CO_SIMULATION, Some(&fmu().guid), on)
            .unwrap_or_else(|log| panic!("instantiate failed: {:?}", log.lock().unwrap()));
    }

    /// The FMU's time when it tells it, else something near 0.
    fn now(&mut self) -> f64 {
        let (s, v) = self.inst.get_real(&[fmu().vr("time")]);
        if s == OK {
            v[0]
        } else {
            0.0
        }
    }

    fn step(&mut self) {
        let api = &fmu().api;
        if self.chance(0.08) {
            // Back to a steppable instance now and then (errors are frequent).
            let s = self.inst.reset();
            self.check("fmi2Reset", s);
            let s = self.inst.setup(0.0, None);
            self.check("fmi2SetupExperiment", s);
            let s = self.inst.enter_init();
            self.check("fmi2EnterInitializationMode", s);
            let s = self.inst.exit_init();
            self.check("fmi2ExitInitializationMode", s);
        }
        let c = self.inst.c();
        match self.pick(24) {
            0 => {
                let start = if self.chance(0.6) { 0.0 } else { self.value() };
                let stop = self.chance(0.3).then(|| start + self.value());
                let s = self.inst.setup(start, stop);
                self.check("fmi2SetupExperiment", s);
            }
            1 | 2 => {
                let s = self.inst.enter_init();
                self.check("fmi2EnterInitializationMode", s);
                let s = self.inst.exit_init();
                self.check("fmi2ExitInitializationMode", s);
            }
            3..=7 => {
                let now = self.now();
                let t = if self.chance(0.9) { now } else { self.value() };
                let h = if self.chance(0.9) {
                    [1e-3, 0.01, 0.05, 0.1][self.pick(4)]
                } else {
                    self.value()
                };
                let s = self.inst.do_step(t, h);
                self.check("fmi2DoStep", s);
            }
            8 | 9 => {
                let n = 1 + self.pick(3);
                let vrs: Vec<Vr> = (0..n).map(|_| self.vr()).collect();
                let vals: Vec<f64> = vrs
                    .iter()
                    .map(|&vr| {
                        if self.chance(0.6) {
                            // Near the current value: mostly accepted.
                            let (s, v) = self.inst.get_real(&[vr]);
                            if s == OK {
                                return v[0] * self.rng.uniform_in(0.8, 1.2);
                            }
                        }
                        self.value()
                    })
                    .collect();
                let s = self.inst.set_real(&vrs, &vals);
                self.check("fmi2SetReal", s);
            }
            10 | 11 => {
                let reals = self.reals.clone();
                let (s, v) = self.inst.get_real(&reals);
                self.check("fmi2GetReal", s);
                if s == OK {
                    for (vr, x) in reals.iter().zip(&v) {
                        assert!(
                            !x.is_nan(),
                            "call {}: fmi2GetReal gave NaN for vr {vr} with fmi2OK",
                            self.call
                        );
                    }
                }
            }
            12 => {
                let vr = self.vr();
                let x = self.value().clamp(-1e9, 1e9) as c_int;
                let s = if self.chance(0.5) {
                    self.inst.set_integer(&[vr], &[x])
                } else {
                    self.inst.set_boolean(&[vr], &[x])
                };
                self.check("fmi2SetInteger/Boolean", s);
                let vr = self.vr();
                let (s, _) = self.inst.get_integer(&[vr]);
                self.check("fmi2GetInteger", s);
                let vr = self.vr();
                let (s, _) = self.inst.get_boolean(&[vr]);
                self.check("fmi2GetBoolean", s);
            }
            13 => {
                let mut st: State = if !self.states.is_empty() && self.chance(0.3) {
                    self.some_state()
                } else {
                    std::ptr::null_mut()
                };
                let fresh = st.is_null();
                let s = self.inst.get_state(&mut st);
                self.check("fmi2GetFMUstate", s);
                if s == OK && fresh && self.states.len() < 6 {
                    self.states.push(st);
                }
            }
            14 => {
                let st = if !self.states.is_empty() && self.chance(0.9) {
                    self.some_state()
                } else {
                    0x1000 as State // not one of the instance's: refused, never read
                };
                let s = self.inst.set_state(st);
                self.check("fmi2SetFMUstate", s);
            }
            15 => {
                if !self.states.is_empty() {
                    let k = self.pick(self.states.len());
                    let mut st = self.states.swap_remove(k);
                    let s = self.inst.free_state(&mut st);
                    self.check("fmi2FreeFMUstate", s);
                }
            }
            16 => {
                if !self.states.is_empty() {
                    let st = self.some_state();
                    let mut n = 0usize;
                    // SAFETY: a live instance, a state of it, a writable size.
                    let s = unsafe { (api.fmi2SerializedFMUstateSize)(c, st, &mut n) };
                    if self.check("fmi2SerializedFMUstateSize", s) == OK {
                        let mut buf = vec![0u8; n];
                        let size = if self.chance(0.9) { n } else { n / 2 };
                        // SAFETY: `buf` holds n ≥ size writable bytes.
                        let s = unsafe {
                            (api.fmi2SerializeFMUstate)(c, st, buf.as_mut_ptr().cast(), size)
                        };
                        if self.check("fmi2SerializeFMUstate", s) == OK && self.blobs.len() < 8 {
                            self.blobs.push(buf);
                        }
                    }
                }
            }
            17 | 18 => {
                if !self.blobs.is_empty() {
                    let k = self.pick(self.blobs.len());
                    let mut b = self.blobs[k].clone();
                    match self.pick(5) {
                        0 => {}
                        1 => {
                            let k = self.pick(b.len());
                            b[k] ^= 1 << self.pick(8);
                        }
                        2 => b.truncate(self.pick(b.len())),
                        _ => {
                            // A forger: an f64 of the payload replaced, checksum redone.
                            if b.len() > 48 {
                                let k = 40 + self.pick(b.len() - 48);
                                let x = self.value();
                                b[k..k + 8].copy_from_slice(&x.to_le_bytes());
                                b = rechecksum(b);
                            }
                        }
                    }
                    let mut st: State = std::ptr::null_mut();
                    let s = self.inst.deserialize(&b, &mut st);
                    if self.check("fmi2DeSerializeFMUstate", s) == OK && self.states.len() < 6 {
                        self.states.push(st);
                    }
                }
            }
            19 => {
                let s = self.inst.reset();
                self.check("fmi2Reset", s);
            }
            20 => {
                let s = self.inst.terminate();
                self.check("fmi2Terminate", s);
            }
            21 => {
                const CATS: [&str; 5] = [
                    "logStatusError",
                    "logStatusWarning",
                    "logFmiCall",
                    "logEvents",
                    "logNothing",
                ];
                let n = self.pick(3);
                let cats: Vec<&str> = (0..n).map(|_| CATS[self.pick(CATS.len())]).collect();
                let on = self.chance(0.5);
                let s = self.inst.set_debug_logging(on, &cats);
                self.check("fmi2SetDebugLogging", s);
            }
            22 => {
                let kind = self.pick(6) as c_int - 1;
                let (s, v) = self.inst.real_status(kind);
                self.check("fmi2GetRealStatus", s);
                if s == OK {
                    assert!(!v.is_nan(), "fmi2LastSuccessfulTime NaN with fmi2OK");
                }
                let (s, _) = self.inst.boolean_status(kind);
                self.check("fmi2GetBooleanStatus", s);
                let mut st = 0;
                // SAFETY: live instance, writable status.
                let s = unsafe { (api.fmi2GetStatus)(c, kind, &mut st) };
                self.check("fmi2GetStatus", s);
            }
            _ => {
                // The refused capabilities and a call with no step in progress.
                // SAFETY: live instance.
                let s = unsafe { (api.fmi2CancelStep)(c) };
                self.check("fmi2CancelStep", s);
                let vr = [self.vr()];
                let order: [c_int; 1] = [1];
                let mut out = [0.0];
                // SAFETY: arrays of length 1.
                let s = unsafe {
                    (api.fmi2GetRealOutputDerivatives)(
                        c,
                        vr.as_ptr(),
                        1,
                        order.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                self.check("fmi2GetRealOutputDerivatives", s);
                let name = CString::new("x").unwrap();
                let p: [*const c_char; 1] = [name.as_ptr()];
                // SAFETY: arrays of length 1.
                let s = unsafe { (api.fmi2SetString)(c, vr.as_ptr(), 1, p.as_ptr()) };
                self.check("fmi2SetString", s);
                if self.chance(0.2) {
                    self.renew();
                }
            }
        }
        // The host's log is the test's memory: keep it small.
        self.inst.clear_messages();
    }
}

#[test]
fn random_call_sequences_return_valid_statuses_and_no_nan() {
    let calls: usize = env_or("PELVIC_FUZZ_CALLS", DEFAULT_CALLS);
    let seed: u64 = env_or("PELVIC_FUZZ_SEED", DEFAULT_SEED);
    let f = fmu();
    let reals = f
        .vars
        .iter()
        .filter(|v| v.ty == "Real")
        .map(|v| v.vr)
        .collect();
    let mut fz = Fuzz {
        rng: SplitMix64::new(seed),
        inst: fmu().instance("fuzz"),
        states: Vec::new(),
        blobs: Vec::new(),
        reals,
        n_vars: f.vars.len() as u32,
        trace: Vec::new(),
        call: 0,
    };
    let mut steps_ok = 0usize;
    for k in 0..calls {
        fz.call = k;
        fz.step();
        steps_ok += fz
            .trace
            .last()
            .is_some_and(|&(n, f, s)| n == k && f == "fmi2DoStep" && s == OK)
            as usize;
    }
    // The sequences reach the interesting states, not only errors.
    let count = |name: &str, status: c_int| {
        fz.trace
            .iter()
            .filter(|&&(_, f, s)| f == name && s == status)
            .count()
    };
    println!(
        "seed {seed}, {calls} calls: {} fmi2DoStep OK, {} fmi2DeSerializeFMUstate OK, {} \
         refused",
        count("fmi2DoStep", OK),
        count("fmi2DeSerializeFMUstate", OK),
        count("fmi2DeSerializeFMUstate", ERROR)
    );
    if calls >= DEFAULT_CALLS {
        assert!(
            steps_ok > 0 && count("fmi2DoStep", OK) >= 20,
            "too few good steps"
        );
        assert!(count("fmi2DeSerializeFMUstate", OK) > 0);
        assert!(count("fmi2DeSerializeFMUstate", ERROR) > 0);
    }
}
