//! PelvicAssist.fmu for the C-ABI tests and the benchmark, loaded (once per process) with the
//! workspace's one FMU test host (`fmu-test-host`), which unpacks it, reads its
//! modelDescription.xml and binds the FMI 2.0 functions of the binary for this platform.
//!
//! The FMU is `$PELVIC_FMU` when set (the multi-platform FMU under Wine and qemu); otherwise
//! the release cdylib is built (`cargo build --release -p pelvic-fmu --lib`, skipped when it
//! is newer than its inputs) and packaged with the library's own packaging code into
//! `<target>/fmu-test/<test binary>/PelvicAssist.fmu`. Also here: what only the pelvis tests
//! use (a watchdog for calls that used to hang, forging serialized states,
//! the n-rod design of the rod-count tests).
#![allow(dead_code)]

pub use fmu_test_host::*;
use pelvic_core::model::Design;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// An instance of the pelvis FMU.
pub type Inst = fmu_test_host::Inst<'static>;

/// The release cdylib packaged into `<target>/fmu-test/<test binary>/PelvicAssist.fmu`.
fn build() -> PathBuf {
    let target = cargo::target_dir();
    let so = target
        .join("release")
        .join(pelvic_fmu::package::cdylib_name());
    // `cargo build` and `cargo test` resolve features differently (dev-dependencies), so a
    // nested build would recompile the library every time: reuse a release cdylib that is
    // newer than every input of the library.
    if !is_fresh(&so) {
        cargo::cargo(&[
            "build",
            "--release",
            "-p",
            pelvic_fmu::package::CDYLIB_PACKAGE,
            "--lib",
        ]);
    }
    let out = target
        .join("fmu-test")
        .join(cargo::test_binary_name())
        .join("PelvicAssist.fmu");
    pelvic_fmu::package::build_fmu(&out, &so).expect("package the FMU");
    out
}

/// Newest modification time of the files under `p`.
fn newest(p: &Path) -> std::time::SystemTime {
    let mut t = std::time::SystemTime::UNIX_EPOCH;
    let Ok(meta) = std::fs::metadata(p) else {
        return t;
    };
    if meta.is_dir() {
        for e in std::fs::read_dir(p).into_iter().flatten().flatten() {
            t = t.max(newest(&e.path()));
        }
    } else if let Ok(m) = meta.modified() {
        t = m;
    }
    t
}

/// Whether `so` exists and is newer than the library's sources, manifests, lock file and the
/// data and documentation it embeds.
fn is_fresh(so: &Path) -> bool {
    let Ok(built) = std::fs::metadata(so).and_then(|m| m.modified()) else {
        return false;
    };
    let root = cargo::workspace_root();
    [
        "crates",
        "data",
        "docs/FMU.md",
        "docs/fmu-licenses.txt",
        "LICENSE",
        "Cargo.toml",
        "Cargo.lock",
    ]
    .iter()
    .all(|p| newest(&root.join(p)) <= built)
}

/// The FMU, built and loaded once per process.
pub fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| Fmu::load(&env_path("PELVIC_FMU").unwrap_or_else(build)))
}

/// Run `body` in a child process (this test binary again, only the test `test_name`, with
/// `$PELVIC_FMU_CHILD` = `test_name` and `$PELVIC_FMU` = the FMU already built) and fail if it
/// has not ended after `limit`. The watchdog only catches a hang: the child's own assertions
/// decide everything else (its exit status and output are reported when it fails). In the
/// child, `body` runs directly.
pub fn with_watchdog(test_name: &str, limit: std::time::Duration, body: impl FnOnce()) {
    if std::env::var("PELVIC_FMU_CHILD").as_deref() == Ok(test_name) {
        body();
        return;
    }
    let path = fmu().path.clone();
    let mut child = std::process::Command::new(std::env::current_exe().expect("test binary"))
        .args([test_name, "--exact", "--nocapture", "--test-threads=1"])
        .env("PELVIC_FMU_CHILD", test_name)
        .env("PELVIC_FMU", &path)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn the child test");
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for the child") {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{test_name}: the FMU call hung (the child did not end within {limit:?})");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let read = |r: Option<&mut dyn std::io::Read>| {
        let mut s = String::new();
        if let Some(r) = r {
            let _ = r.read_to_string(&mut s);
        }
        s
    };
    let out = read(child.stdout.as_mut().map(|r| r as &mut dyn std::io::Read));
    let err = read(child.stderr.as_mut().map(|r| r as &mut dyn std::io::Read));
    assert!(
        status.success() && out.contains("1 passed"),
        "{test_name}: the child failed ({status}):\n{out}\n{err}"
    );
}

/// The bytes of a serialized state with its payload checksum (FNV-1a 64 of the bytes after
/// the 40-byte header, at bytes 32..40) recomputed, as a forger would.
pub fn rechecksum(mut bytes: Vec<u8>) -> Vec<u8> {
    const HEADER: usize = 40;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in &bytes[HEADER..] {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    bytes[32..40].copy_from_slice(&h.to_le_bytes());
    bytes
}

/// Replace every occurrence of the f64 `from` (little endian, as postcard writes it) in the
/// payload of a serialized state by `to`; returns the new bytes and the number replaced.
pub fn replace_f64(bytes: &[u8], from: f64, to: f64) -> (Vec<u8>, usize) {
    let (f, t) = (from.to_le_bytes(), to.to_le_bytes());
    let mut out = bytes.to_vec();
    let mut n = 0;
    let mut i = 40;
    while i + 8 <= out.len() {
        if out[i..i + 8] == f {
            out[i..i + 8].copy_from_slice(&t);
            n += 1;
            i += 8;
        } else {
            i += 1;
        }
    }
    (out, n)
}

/// An n-rod design whose every rod acts: Table 2's first rods, beyond six copies of rods 1
/// and 2 with other directions and heights, a damper on the last rod.
pub fn rods_design(n: usize) -> Design {
    let t = Design::table2();
    let mut d = t.with_rod_count(n);
    for i in 6..n {
        let mut r: pelvic_core::model::device::Rod = t.rods[i - 6];
        r.beta_rad = -r.beta_rad;
        r.z_o_m += 0.2;
        d.rods[i] = r;
    }
    d.rods[n - 1].c_n_s_per_m = 20.0;
    d.f_g_n = 600.0;
    d
}
