//! Atomic file creation: write under a temporary name in the same directory, fsync,
//! rename over the final name, fsync the directory.
//!
//! Owns the temporary-name convention (`.<final name>.tmp-<pid>`), so that a crash at any
//! moment leaves either the old file, the new file, or a temporary that `cleanup_temps`
//! removes; never a half-written file under its final name. Does not know file formats:
//! callers hand it the bytes, or a closure that writes the temporary path (HDF5).

use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Marker in the names of temporary files.
const TMP_MARK: &str = ".tmp-";

/// The temporary name used while `path` is being written.
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}{TMP_MARK}{}", std::process::id()))
}

/// Writes `bytes` to `path` atomically.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_with(path, |tmp| {
        let mut f = File::create(tmp)?;
        f.write_all(bytes)?;
        Ok(())
    })
}

/// Lets `write` create the temporary file, then fsyncs and renames it to `path`.
/// On any error the temporary is removed and `path` is untouched.
pub fn write_with<E>(path: &Path, write: impl FnOnce(&Path) -> Result<(), E>) -> Result<(), E>
where
    E: From<io::Error>,
{
    let tmp = temp_path(path);
    let result = write(&tmp).and_then(|()| commit(&tmp, path).map_err(E::from));
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

fn commit(tmp: &Path, path: &Path) -> io::Result<()> {
    File::open(tmp)?.sync_all()?;
    fs::rename(tmp, path)?;
    sync_dir(path)
}

/// Fsyncs the directory holding `path`, so a rename survives a power cut.
pub fn sync_dir(path: &Path) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    File::open(dir)?.sync_all()
}

/// Removes temporaries left by a killed process in `dir` (any pid) whose final name
/// satisfies `owned`. Returns how many. Callers pass only the files of the jobs they are
/// about to run, so a second process working on other jobs of the same directory (a Slurm
/// array) does not lose a temporary it is still writing.
pub fn cleanup_temps(dir: &Path, owned: impl Fn(&str) -> bool) -> io::Result<usize> {
    let mut n = 0;
    if !dir.is_dir() {
        return Ok(0);
    }
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some(final_name) = name
            .strip_prefix('.')
            .and_then(|rest| rest.rsplit_once(TMP_MARK))
            .map(|(f, _pid)| f)
        else {
            continue;
        };
        if owned(final_name) {
            fs::remove_file(entry.path())?;
            n += 1;
        }
    }
    Ok(n)
}

/// Renames `path` aside to `<path>.<tag>-<n>` with the first free n; returns the new name.
pub fn move_aside(path: &Path, tag: &str) -> io::Result<PathBuf> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut n = 1;
    loop {
        let target = path.with_file_name(format!("{name}.{tag}-{n}"));
        if !target.exists() {
            fs::rename(path, &target)?;
            return Ok(target);
        }
        n += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("sweep-atomic-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn write_replaces_and_leaves_no_temporary() {
        let d = scratch("replace");
        let p = d.join("a.json");
        write_bytes(&p, b"one").unwrap();
        write_bytes(&p, b"two").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"two");
        assert_eq!(fs::read_dir(&d).unwrap().count(), 1);
    }

    #[test]
    fn failed_write_leaves_final_name_untouched() {
        let d = scratch("fail");
        let p = d.join("a.json");
        write_bytes(&p, b"old").unwrap();
        let r: io::Result<()> = write_with(&p, |tmp| {
            fs::write(tmp, b"half")?;
            Err(io::Error::other("disk full"))
        });
        assert!(r.is_err());
        assert_eq!(fs::read(&p).unwrap(), b"old");
        assert_eq!(fs::read_dir(&d).unwrap().count(), 1);
    }

    #[test]
    fn cleanup_removes_only_owned_temporaries() {
        let d = scratch("cleanup");
        fs::write(d.join(".x.h5.tmp-123"), b"").unwrap();
        fs::write(d.join(".y.h5.tmp-456"), b"").unwrap();
        fs::write(d.join("x.h5"), b"").unwrap();
        assert_eq!(cleanup_temps(&d, |f| f.starts_with("x.")).unwrap(), 1);
        assert!(d.join("x.h5").exists());
        assert!(
            d.join(".y.h5.tmp-456").exists(),
            "another job's temporary is kept"
        );
        assert_eq!(
            temp_path(&d.join("x.h5"))
                .file_name()
                .unwrap()
                .to_string_lossy()
                .rsplit_once(TMP_MARK)
                .unwrap()
                .0,
            ".x.h5"
        );
    }

    #[test]
    fn move_aside_picks_a_free_name() {
        let d = scratch("aside");
        let p = d.join("x.h5");
        fs::write(&p, b"1").unwrap();
        assert_eq!(move_aside(&p, "corrupt").unwrap(), d.join("x.h5.corrupt-1"));
        fs::write(&p, b"2").unwrap();
        assert_eq!(move_aside(&p, "corrupt").unwrap(), d.join("x.h5.corrupt-2"));
    }
}
