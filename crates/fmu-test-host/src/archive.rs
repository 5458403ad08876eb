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
    let stem = fmu
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let n = COUNT.fetch_add(1, Ordering::Relaxed);
    let dir = root.join(format!("{stem}.{}.{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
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
