//! Unpacking an `.fmu` archive into a folder of this process's own.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Where this host unpacks: `<temporary folder>/fmu-test-host`.
fn root() -> PathBuf {
    std::env::temp_dir().join("fmu-test-host")
}

/// A new folder for `fmu`: `<root>/<archive name without .fmu>.<pid>.<n>`, unique to this
/// process (and the `n`-th archive it unpacks). On Linux the folders of processes that have
/// ended are removed first; elsewhere (no `/proc` to ask) they are left to the temporary
/// folder's own cleaning.
fn unpack_dir(fmu: &Path) -> PathBuf {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let root = root();
    #[cfg(target_os = "linux")]
    for e in std::fs::read_dir(&root).into_iter().flatten().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let pid = name.rsplit('.').nth(1).unwrap_or("");
        if !pid.is_empty()
            && pid.bytes().all(|b| b.is_ascii_digit())
            && !Path::new("/proc").join(pid).exists()
        {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
    remove_legacy_folders(fmu);
    let stem = fmu
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let n = COUNT.fetch_add(1, Ordering::Relaxed);
    let dir = root.join(format!("{stem}.{}.{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Remove the `<stem>.unpacked.<pid>` folders that earlier versions of the tests unpacked
/// beside the archive (`target/fmu/PelvicAssist.unpacked.364`) and never removed, for
/// processes that have ended (Linux: no `/proc/<pid>`); this host unpacks under the temporary
/// folder only.
fn remove_legacy_folders(fmu: &Path) {
    #[cfg(target_os = "linux")]
    {
        let Some(dir) = fmu.parent().filter(|d| !d.as_os_str().is_empty()) else {
            return;
        };
        for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let Some((_, pid)) = name.rsplit_once(".unpacked.") else {
                continue;
            };
            if !pid.is_empty()
                && pid.bytes().all(|b| b.is_ascii_digit())
                && !Path::new("/proc").join(pid).exists()
                && e.path().is_dir()
            {
                let _ = std::fs::remove_dir_all(e.path());
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = fmu;
}

/// Unzip `fmu` into a new folder ([`unpack_dir`]), asserting every entry name uses forward
/// slashes (FMI 2.0 §2.3 names paths inside the archive with `/`).
pub(crate) fn unpack(fmu: &Path) -> PathBuf {
    let dir = unpack_dir(fmu);
    let f = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("open {}: {e}", fmu.display()));
    let mut z = zip::ZipArchive::new(f)
        .unwrap_or_else(|e| panic!("{} is not a zip archive: {e}", fmu.display()));
    for i in 0..z.len() {
        let name = z.by_index(i).unwrap().name().unwrap().into_owned();
        assert!(!name.contains('\\'), "forward slashes only: {name}");
    }
    z.extract(&dir)
        .unwrap_or_else(|e| panic!("unzip {} into {}: {e}", fmu.display(), dir.display()));
    dir
}

/// A `file:` URI of the absolute path `path`: `file:///home/...` or `file:///C:/Users/...`
/// (backslashes as slashes; spaces and `%` escaped).
pub(crate) fn file_uri(path: &Path) -> String {
    let p = path.to_string_lossy().replace('\\', "/");
    let p = p.replace('%', "%25").replace(' ', "%20");
    if p.starts_with('/') {
        format!("file://{p}")
    } else {
        format!("file:///{p}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    /// Unpacking leaves nothing beside the archive and removes what earlier versions left
    /// there (a folder of an ended process), not a live process's or another name's.
    #[test]
    fn unpacking_leaves_nothing_beside_the_archive() {
        let dir = std::env::temp_dir().join(format!("fmu-host-beside.{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let fmu = dir.join("M.fmu");
        let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
        z.start_file(
            "modelDescription.xml",
            zip::write::SimpleFileOptions::default(),
        )
        .unwrap();
        z.write_all(b"<x/>").unwrap();
        z.finish().unwrap();
        // pid_max on Linux is at most 2^22: this pid has ended (or never was).
        let stale = dir.join("M.unpacked.4999999");
        let live = dir.join(format!("M.unpacked.{}", std::process::id()));
        let other = dir.join("notes.unpacked.txt");
        for d in [&stale, &live, &other] {
            std::fs::create_dir_all(d).unwrap();
        }
        let before = std::fs::read_dir(&dir).unwrap().count();
        let out = unpack(&fmu);
        assert!(out.join("modelDescription.xml").is_file());
        assert!(!out.starts_with(&dir), "unpacked under the temporary root");
        #[cfg(target_os = "linux")]
        assert!(!stale.exists(), "an ended process's folder is removed");
        assert!(live.is_dir() && other.is_dir());
        // The archive, the live and the other folder: nothing added, the stale one gone.
        let after = std::fs::read_dir(&dir).unwrap().count();
        #[cfg(target_os = "linux")]
        assert_eq!((before, after), (4, 3), "nothing added beside the archive");
        #[cfg(not(target_os = "linux"))]
        assert_eq!(before, after, "nothing added beside the archive");
        let _ = std::fs::remove_dir_all(&out);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
