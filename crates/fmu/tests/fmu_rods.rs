//! FMUs of 1 and 8 rods (`fmu_build --rods n`) through the C ABI: the same shared library
//! as the six-rod FMU, packaged with the model description of n rods; each archive's GUID
//! selects its count at instantiation. Runs against the library's own Simulator of the same
//! n-rod design, and the refusal of another count's GUID by a copy that serves one.

mod support;

use pelvic_core::model::device::DEFAULT_RODS;
use pelvic_core::sim::{SimContext, Simulator};
use pelvic_fmu::rods;
use pelvic_fmu::variables::{self as table, Access};
use support::*;

/// The counts tested: those of the `$PELVIC_FMU_RODS<n>` set (n = 1, 8), if any (one
/// multi-platform archive per emulated platform keeps that run short), else 1 and 8.
fn counts() -> Vec<usize> {
    let given: Vec<usize> = [1, 8]
        .into_iter()
        .filter(|n| env_path(&format!("PELVIC_FMU_RODS{n}")).is_some())
        .collect();
    if given.is_empty() {
        vec![1, 8]
    } else {
        given
    }
}

/// The n-rod FMU: `$PELVIC_FMU_RODS<n>` when set (the multi-platform archive of
/// scripts/cross-build.sh, under Wine and qemu), else packaged by this test from the tested
/// library.
fn rods_fmu(n: usize) -> Fmu {
    if let Some(p) = env_path(&format!("PELVIC_FMU_RODS{n}")) {
        return Fmu::load(&p);
    }
    let so = fmu().so.clone();
    let out = fmu()
        .path
        .with_file_name(format!("PelvicAssist-rods{n}.fmu"));
    rods::describing(n, || pelvic_fmu::package::build_fmu(&out, &so)).expect("package");
    Fmu::load(&out)
}

#[test]
fn one_and_eight_rod_fmus_run_as_the_library_and_refuse_another_count() {
    // The six-rod FMU's GUID (its golden file checks it), without loading that archive: under
    // qemu, unpacking it would be most of this test's time.
    let six_guid = rods::describing(DEFAULT_RODS, || pelvic_fmu::guid().to_string());
    let ability = 0.3;
    for n in counts() {
        let f = rods_fmu(n);
        // Its description is the table of n rods, its GUID that table's.
        assert_eq!(
            f.guid,
            rods::describing(n, || pelvic_fmu::guid().to_string())
        );
        assert_ne!(f.guid, six_guid);
        assert_eq!(rods::count_of_token(&f.guid), Some(n));
        for k in 1..=n {
            f.vr(&format!("device.rod[{k}].k"));
            f.vr(&format!("device.rod[{k}].c"));
        }
        assert!(!f.by_name.contains_key(&format!("device.rod[{}].k", n + 1)));
        assert!(f.by_name.contains_key(&format!("device.rod[{n}].length")));
        // The design as start values, then one cycle against the library's simulator.
        let d = rods_design(n);
        let inst = f.instance(&format!("rods{n}"));
        let mut start = d.structured_values();
        start.insert("subject.ability".into(), ability);
        for (name, v) in &start {
            assert_eq!(
                inst.set_real_by(name, *v),
                OK,
                "{name}: {:?}",
                inst.messages()
            );
        }
        inst.init(0.0, None);
        let ctx = SimContext::default_context();
        let mut sim = Simulator::new(ctx, &d, ability, 0.0).unwrap();
        let outputs = f.real_outputs();
        let vrs: Vec<Vr> = outputs.iter().map(|(_, v)| *v).collect();
        let h = 0.0072;
        for k in 0..200 {
            let t = k as f64 * h;
            let status = inst.do_step(t, h);
            let lib = sim.advance_to(t + h);
            if lib.is_err() {
                assert_eq!(status, DISCARD, "{n} rods: the library diverged at {t} s");
                break;
            }
            assert_eq!(status, OK, "{n} rods, step {k}: {:?}", inst.messages());
            let (s, a) = inst.get_real(&vrs);
            assert_eq!(s, OK);
            let o = sim.outputs();
            let b: Vec<f64> = rods::describing(n, || {
                outputs
                    .iter()
                    .map(|(name, _)| match table::by_name(name).unwrap().access {
                        Access::Output(id) => id.value(&o),
                        _ => unreachable!(),
                    })
                    .collect()
            });
            for ((name, _), (x, y)) in outputs.iter().zip(a.iter().zip(&b)) {
                assert!(
                    x == y || (x - y).abs() <= 1e-12 * y.abs().max(1.0),
                    "{n} rods, t = {}: {name} = {x} (FMU) vs {y} (library)",
                    t + h
                );
            }
        }
        assert!(sim.time() > 0.5, "{n} rods: ran {} s only", sim.time());
        // This copy of the library serves n rods: the six-rod GUID is refused, naming both.
        let e = f
            .instantiate(Some("six"), CO_SIMULATION, Some(&six_guid), false)
            .err()
            .expect("another count's GUID is refused");
        let log = format!("{:?}", e.lock().unwrap());
        assert!(
            log.contains(&format!("already serves the FMU of {n} rods")),
            "{log}"
        );
        // So is a Model Exchange instance of it: one message, no panic.
        let e = f
            .instantiate(Some("six-me"), MODEL_EXCHANGE, Some(&six_guid), false)
            .err()
            .expect("another count's GUID is refused for Model Exchange too");
        let texts: Vec<String> = e.lock().unwrap().iter().map(|m| m.text.clone()).collect();
        let refusals: Vec<&String> = texts
            .iter()
            .filter(|t| t.contains("already serves"))
            .collect();
        assert_eq!(refusals.len(), 1, "{texts:?}");
        assert!(
            refusals[0].contains(&format!("the FMU of {n} rods; an FMU of 6 rods"))
                && !refusals[0].contains('\n'),
            "{texts:?}"
        );
        assert!(
            !texts.iter().any(|t| t.to_lowercase().contains("panic")),
            "{texts:?}"
        );
    }
}
