//! The workspace's one way to write a file, and its one way to read an input file.
//!
//! **Writing** ([`write_with`], [`write`]): the bytes go to a private temporary file in the
//! target's own folder, created by `tempfile::NamedTempFile::new_in` (a random name opened with
//! `O_CREAT|O_EXCL`, mode 0600: a file or symlink planted at that name is never opened, so a
//! write can never be pointed outside its folder); the file is flushed and fsynced, renamed
//! over the target (a rename replaces a symlink at the target, it does not follow it), and the
//! folder is fsynced so the rename survives a crash. A write that fails or is interrupted leaves
//! the target as it was and no temporary file (it is removed on drop). The folder must exist:
//! nothing here creates folders.
//!
//! **Reading** ([`read_bounded`], [`read_text_bounded`]): only a regular file (a symlink is
//! followed, then what it names must be a regular file: not a device such as `/dev/zero`, a
//! FIFO or a folder), and at most `cap` bytes; a larger file is refused before it is read whole,
//! with the cap in the message. The caller names the file (every error here is about one path).

use std::fs::File;
use std::io::{self, BufWriter, Read, Write};
use std::path::Path;

/// One mebibyte (bytes).
pub const MIB: u64 = 1024 * 1024;

/// Largest design, job, sweep-spec, study or gait-reference JSON file read (bytes): 64 MiB.
pub const JSON_CAP_BYTES: u64 = 64 * MIB;

/// Largest trial (OpenSim Storage file) read (bytes): 512 MiB.
pub const TRIAL_CAP_BYTES: u64 = 512 * MIB;

/// Write `path` whole or not at all, its bytes produced by `fill` (see the module doc).
pub fn write_with<F>(path: &Path, fill: F) -> io::Result<()>
where
    F: FnOnce(&mut BufWriter<&File>) -> io::Result<()>,
{
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file name"))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let tmp = tempfile::Builder::new()
        .prefix(&format!(".{}.", name.to_string_lossy()))
        .suffix(".tmp")
        .tempfile_in(dir)?;
    {
        let mut w = BufWriter::new(tmp.as_file());
        fill(&mut w)?;
        w.flush()?;
    }
    set_final_mode(tmp.as_file(), path)?;
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    sync_dir(dir)
}

/// The mode of the file a write leaves: the temporary is created 0600 (private while it is
/// written); the file it becomes keeps the mode of the regular file it replaces, else gets
/// rw-r--r-- (0644), what a plain create under the usual umask 022 gives. A symlink at the
/// target is not followed for this either.
fn set_final_mode(file: &File, path: &Path) -> io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = match std::fs::symlink_metadata(path) {
            Ok(m) if m.is_file() => m.permissions().mode() & 0o7777,
            _ => 0o644,
        };
        file.set_permissions(std::fs::Permissions::from_mode(mode))
    }
    #[cfg(not(unix))]
    {
        let _ = (file, path);
        Ok(())
    }
}

/// Write `bytes` to `path` whole or not at all ([`write_with`]).
pub fn write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_with(path, |w| w.write_all(bytes))
}

/// fsync a folder, so a rename in it is durable (a no-op where folders cannot be opened).
fn sync_dir(dir: &Path) -> io::Result<()> {
    #[cfg(unix)]
    {
        File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

/// Megabytes of `bytes` for a message ("64 MiB").
fn mib(bytes: u64) -> String {
    if bytes % MIB == 0 {
        format!("{} MiB", bytes / MIB)
    } else {
        format!("{bytes} bytes")
    }
}

/// Read the regular file at `path`, at most `cap` bytes (see the module doc).
pub fn read_bounded(path: &Path, cap: u64) -> io::Result<Vec<u8>> {
    // stat before opening: a FIFO would block the open, a device need not be opened at all.
    regular(&std::fs::metadata(path)?, cap)?;
    let file = File::open(path)?;
    // fstat of what was opened: the path may have changed between the two.
    let len = regular(&file.metadata()?, cap)?;
    let mut bytes = Vec::new();
    bytes
        .try_reserve_exact(len as usize)
        .map_err(|e| io::Error::new(io::ErrorKind::OutOfMemory, e.to_string()))?;
    file.take(cap + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > cap {
        return Err(too_large(cap));
    }
    Ok(bytes)
}

/// Read the regular UTF-8 text file at `path`, at most `cap` bytes ([`read_bounded`]).
pub fn read_text_bounded(path: &Path, cap: u64) -> io::Result<String> {
    String::from_utf8(read_bounded(path, cap)?)
        .map_err(|_| io::Error::new(io::ErrorKind::InvalidData, "not UTF-8 text"))
}

/// The length of a regular file no larger than `cap`, or why not.
fn regular(meta: &std::fs::Metadata, cap: u64) -> io::Result<u64> {
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a folder"
        } else {
            "a device, FIFO or socket"
        };
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("not a regular file ({what}); only regular files are read"),
        ));
    }
    if meta.len() > cap {
        return Err(too_large(cap));
    }
    Ok(meta.len())
}

fn too_large(cap: u64) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidData,
        format!("larger than the {} limit for this kind of file", mib(cap)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn a_written_file_is_readable_as_a_plain_create_and_keeps_a_replaced_files_mode() {
        use std::os::unix::fs::PermissionsExt;
        let d = dir("mode");
        let new = d.path().join("new.csv");
        write(&new, b"a").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o7777;
        assert_eq!(mode(&new), 0o644);
        let kept = d.path().join("kept.csv");
        std::fs::write(&kept, b"old").unwrap();
        std::fs::set_permissions(&kept, std::fs::Permissions::from_mode(0o640)).unwrap();
        write(&kept, b"new").unwrap();
        assert_eq!(mode(&kept), 0o640);
        assert_eq!(std::fs::read(&kept).unwrap(), b"new");
    }

    fn dir(tag: &str) -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix(&format!("atomic-file-{tag}-"))
            .tempdir()
            .unwrap()
    }

    #[test]
    fn a_write_leaves_the_whole_file_and_no_temporary() {
        let d = dir("whole");
        let path = d.path().join("a.csv");
        std::fs::write(&path, "old").unwrap();
        write(&path, b"new text").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new text");
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
        // A failing fill leaves the old file and nothing else.
        let e = write_with(&path, |_| Err(io::Error::other("boom"))).unwrap_err();
        assert_eq!(e.to_string(), "boom");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new text");
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
        // A missing folder is an error, never created.
        assert!(write(&d.path().join("no/such/a.csv"), b"x").is_err());
        assert!(!d.path().join("no").exists());
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_at_the_target_is_replaced_not_followed() {
        let d = dir("link");
        let victim = d.path().join("victim.txt");
        std::fs::write(&victim, "ORIGINAL").unwrap();
        std::fs::create_dir(d.path().join("out")).unwrap();
        let target = d.path().join("out/sim.csv");
        std::os::unix::fs::symlink(&victim, &target).unwrap();
        write(&target, b"csv").unwrap();
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "ORIGINAL");
        assert!(!std::fs::symlink_metadata(&target)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "csv");
    }

    #[test]
    fn a_read_refuses_what_is_not_a_small_regular_file() {
        let d = dir("read");
        let path = d.path().join("a.json");
        std::fs::write(&path, "0123456789").unwrap();
        assert_eq!(read_bounded(&path, 10).unwrap(), b"0123456789");
        let e = read_bounded(&path, 9).unwrap_err().to_string();
        assert!(e.contains("9 bytes limit"), "{e}");
        let e = read_bounded(d.path(), 10).unwrap_err().to_string();
        assert!(e.contains("not a regular file"), "{e}");
        #[cfg(unix)]
        {
            let e = read_bounded(Path::new("/dev/zero"), MIB)
                .unwrap_err()
                .to_string();
            assert!(e.contains("not a regular file"), "{e}");
            let link = d.path().join("zero.json");
            std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
            assert!(read_bounded(&link, MIB).is_err());
        }
        assert_eq!(mib(JSON_CAP_BYTES), "64 MiB");
    }

    /// Property: whatever symlinks are planted in the target's folder (at the target, at the
    /// names the old writer used, `.<name>.tmp-<pid>`, and at names of the temporary pattern),
    /// a write touches no file outside it. Names and plantings from a seeded generator.
    #[cfg(unix)]
    #[test]
    fn writes_through_a_folder_of_planted_symlinks_leave_every_file_outside_untouched() {
        let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for case in 0..40 {
            let d = dir("planted");
            let outside = d.path().join("outside");
            let out = d.path().join("out");
            std::fs::create_dir(&outside).unwrap();
            std::fs::create_dir(&out).unwrap();
            let names: Vec<String> = (0..1 + next() % 4)
                .map(|i| format!("f{case}_{i}_{}.csv", next() % 1000))
                .collect();
            let mut victims = Vec::new();
            let mut plant = |link: &Path, k: usize| {
                let v = outside.join(format!("victim{k}.txt"));
                std::fs::write(&v, format!("ORIGINAL {k}")).unwrap();
                std::os::unix::fs::symlink(&v, link).unwrap();
                victims.push(v);
            };
            let mut k = 0;
            for n in &names {
                let pid = std::process::id();
                let mut links = vec![
                    format!(".{n}.tmp-{pid}"),
                    format!(".{n}.tmp{pid}"),
                    format!("{n}.tmp{pid}"),
                ];
                for _ in 0..8 {
                    links.push(format!(".{n}.{:06x}.tmp", next() % 0xFF_FFFF));
                }
                if next() % 2 == 0 {
                    links.push(n.clone());
                }
                for l in links {
                    plant(&out.join(l), k);
                    k += 1;
                }
            }
            // A dangling link too: created through, it would make a file outside.
            std::os::unix::fs::symlink(outside.join("new.txt"), out.join(".dangling.tmp")).unwrap();
            for n in &names {
                let text = format!("written {n} {}", next());
                write(&out.join(n), text.as_bytes()).unwrap();
                assert_eq!(std::fs::read_to_string(out.join(n)).unwrap(), text);
            }
            for (k, v) in victims.iter().enumerate() {
                assert_eq!(std::fs::read_to_string(v).unwrap(), format!("ORIGINAL {k}"));
            }
            assert!(!outside.join("new.txt").exists());
            assert_eq!(std::fs::read_dir(&outside).unwrap().count(), victims.len());
        }
    }
}
