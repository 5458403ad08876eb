//! `fmu_build` names what it writes: a build for this machine only goes to `fmu/host/` and says
//! so, the three-platform set of `scripts/cross-build.sh` to `fmu/`, and an archive that holds
//! more platforms than a new build is never replaced. Run with `--so` (package the given files,
//! no cargo build) in a target folder of the test's own.

use pelvic_fmu::package::platforms_in;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmu_build-{name}.{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn fmu_build(target: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu_build"))
        .args(args)
        .env("CARGO_TARGET_DIR", target)
        .output()
        .unwrap()
}

fn folders(fmu: &Path) -> Vec<&'static str> {
    platforms_in(fmu)
        .unwrap()
        .unwrap_or_else(|| panic!("{} missing", fmu.display()))
        .iter()
        .map(|p| p.fmi2)
        .collect()
}

/// Three stand-in libraries (the packager copies bytes; nothing loads them here).
fn libraries(d: &Path) -> [String; 3] {
    let names = ["linux64.so", "win64.dll", "aarch64.so"];
    names.map(|n| {
        let p = d.join(n);
        std::fs::write(&p, n.as_bytes()).unwrap();
        p.to_string_lossy().into_owned()
    })
}

#[test]
fn a_host_build_goes_to_host_and_never_replaces_the_portable_fmu() {
    let target = dir("target");
    let [linux, win, arm] = libraries(&target);
    let fmu = target.join("fmu");

    // This machine's library alone: fmu/host/, and the output says it is host-only.
    let host = fmu_build(&target, &["--so", &linux]);
    assert!(host.status.success(), "{host:?}");
    let say = String::from_utf8_lossy(&host.stdout);
    assert!(say.contains("host-only"), "{say}");
    assert!(say.contains("scripts/cross-build.sh"), "{say}");
    assert_eq!(folders(&fmu.join("host/PelvicAssist.fmu")), ["linux64"]);
    assert_eq!(
        folders(&fmu.join("host/PelvicAssist-fmi3.fmu")),
        ["linux64"]
    );
    assert!(!fmu.join("PelvicAssist.fmu").exists());

    // The portable set (what cross-build.sh passes): fmu/ itself, no host-only note.
    let bins = [
        format!("linux64={linux}"),
        format!("win64={win}"),
        format!("aarch64-linux={arm}"),
    ];
    let mut args = vec!["--so", linux.as_str()];
    for b in &bins {
        args.extend(["--binary", b.as_str()]);
    }
    let portable = fmu_build(&target, &args);
    assert!(portable.status.success(), "{portable:?}");
    assert!(!String::from_utf8_lossy(&portable.stdout).contains("host-only"));
    let three = ["win64", "linux64", "aarch64-linux"];
    assert_eq!(folders(&fmu.join("PelvicAssist.fmu")), three);
    assert_eq!(folders(&fmu.join("PelvicAssist-fmi3.fmu")), three);
    let before = std::fs::read(fmu.join("PelvicAssist.fmu")).unwrap();

    // A host-only build aimed at the portable FMU is refused and leaves both archives whole.
    let out = fmu.join("PelvicAssist.fmu");
    let refused = fmu_build(&target, &["--so", &linux, "--out", out.to_str().unwrap()]);
    assert!(!refused.status.success());
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        err.contains("holds binaries for win64, linux64, aarch64-linux")
            && err.contains("linux64 only")
            && err.contains("not replaced")
            && err.contains("scripts/cross-build.sh"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), before);
    assert_eq!(folders(&fmu.join("PelvicAssist-fmi3.fmu")), three);

    // The same set again replaces it (a rebuild is no loss).
    assert!(fmu_build(&target, &args).status.success());
    std::fs::remove_dir_all(&target).unwrap();
}

/// The modelDescription.xml of an archive.
fn description(fmu: &Path) -> String {
    let f = std::fs::File::open(fmu).unwrap();
    let mut z = zip::ZipArchive::new(f).unwrap();
    let mut s = String::new();
    std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml").unwrap(), &mut s).unwrap();
    s
}

#[test]
fn rods_n_writes_its_own_archives_beside_the_six_rod_ones() {
    let target = dir("rods");
    let [linux, ..] = libraries(&target);
    let host = target.join("fmu/host");
    assert!(fmu_build(&target, &["--so", &linux]).status.success());
    let six = std::fs::read(host.join("PelvicAssist.fmu")).unwrap();
    for n in ["1", "8"] {
        let o = fmu_build(&target, &["--rods", n, "--so", &linux]);
        assert!(o.status.success(), "{o:?}");
        let fmu = host.join(format!("PelvicAssist-rods{n}.fmu"));
        assert_eq!(folders(&fmu), ["linux64"]);
        assert_eq!(
            folders(&host.join(format!("PelvicAssist-rods{n}-fmi3.fmu"))),
            ["linux64"]
        );
        let xml = description(&fmu);
        assert!(xml.contains(&format!("name=\"device.rod[{n}].k\"")));
        let past = n.parse::<usize>().unwrap() + 1;
        assert!(!xml.contains(&format!("name=\"device.rod[{past}].k\"")));
    }
    // The six-rod archive is untouched, and is the default's.
    assert_eq!(std::fs::read(host.join("PelvicAssist.fmu")).unwrap(), six);
    assert!(description(&host.join("PelvicAssist.fmu")).contains("name=\"device.rod[6].k\""));
    for bad in ["0", "13", "six"] {
        let o = fmu_build(&target, &["--rods", bad, "--so", &linux]);
        assert_eq!(o.status.code(), Some(1));
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains("--rods") && !e.contains("panicked"), "{e}");
    }
}
