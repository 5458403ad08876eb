//! Designs of 1 and 8 rods through the command line: `simulate` (its CSV has a column pair per
//! rod and the run is that of the library), `optimize --rods N` (the stable objective with
//! dampers, a tiny budget), `stability` (the Table 3 tolerances per rod) and a refused count.

mod common;

use common::run;
use pelvic_core::model::Design;
use pelvic_core::sim::{SimContext, Simulator};
use std::path::PathBuf;
use std::process::Output;

fn ok(o: &Output) -> String {
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn temp(name: &str) -> PathBuf {
    common::fresh_dir("rods", name)
}

#[test]
fn one_and_eight_rods_simulate_optimize_and_check() {
    let dir = temp("cli");
    for n in [1, 8] {
        let d = Design::table2().with_rod_count(n);
        let path = dir.join(format!("d{n}.json"));
        std::fs::write(&path, d.to_json()).unwrap();
        let p = path.to_str().unwrap();
        // simulate: a length and tension column per rod, the library's final angles.
        let csv = dir.join(format!("d{n}.csv"));
        ok(&run(&[
            "simulate",
            "--design",
            p,
            "--cycles",
            "1",
            "--out",
            csv.to_str().unwrap(),
        ]));
        let text = std::fs::read_to_string(&csv).unwrap();
        let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        assert!(header.contains(&format!("device.rod[{n}].length").as_str()));
        assert!(!header.contains(&format!("device.rod[{}].length", n + 1).as_str()));
        let last: Vec<f64> = text
            .lines()
            .last()
            .unwrap()
            .split(',')
            .map(|c| c.parse().unwrap_or(f64::NAN))
            .collect();
        let theta = header.iter().position(|h| *h == "pelvis.theta").unwrap();
        let mut sim = Simulator::new(SimContext::default_context(), &d, 0.0, 0.0).unwrap();
        sim.run_cycles(1, None);
        assert!((last[theta] - sim.q()[1]).abs() < 1e-9, "{n} rods");
        // optimize --rods n from Table 2: the optimum has n rods.
        let out = dir.join(format!("o{n}.json"));
        let n_text = n.to_string();
        ok(&run(&[
            "optimize",
            "--rods",
            &n_text,
            "--objective",
            "stable",
            "--dampers",
            "--evals",
            "30",
            "--ability",
            "0.6",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ]));
        let r = Design::load(out.to_str().unwrap()).unwrap();
        assert_eq!(r.rods.len(), n);
        // stability: the robustness check with the Table 3 tolerances of n rods.
        let s = ok(&run(&["stability", "--design", p]));
        assert!(
            s.contains("Table 3 tolerances") && !s.contains("NaN"),
            "{s}"
        );
    }
    let o = run(&[
        "optimize", "--rods", "13", "--evals", "10", "--out", "x.json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("rods") && !e.contains("panicked"), "{e}");
}
