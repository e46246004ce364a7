//! Output files that are never left half-written and never overwrite an input.
//!
//! [`write_atomic`] writes a file the way an oracle must: the text goes to a temporary file
//! in the same directory, which is flushed, synced and renamed over the target only when
//! complete. A write that fails midway (a full disk, a file-size limit) removes the
//! temporary file and leaves the target as it was. Before anything is written,
//! [`check_output`] refuses a target that is the same file as one of the inputs (same
//! device and inode, so `--certificate P.ext` for the input `P.ext`, a hard link or a
//! symlink to it are all caught) and, when the results go to standard output, a target
//! that *is* standard output (`--certificate /dev/stdout`), whose text would interleave
//! with the results.
//!
//! Targets that exist and are not regular files (`/dev/null`, a FIFO, `/dev/full`) cannot
//! be replaced by a rename — renaming over `/dev/null` as root would replace the device —
//! so they are written in place; a failure is still reported.
//!
//! [`read_bounded`] is the input side: it reads any source (a file, a pipe, a device)
//! counting bytes as they arrive, and stops at a limit instead of trusting a reported
//! size.

use std::fs::{File, Metadata, OpenOptions};
use std::io::{Read, Write};
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::path::{Path, PathBuf};

/// Why an output file was not written. `Display` is one line naming the path.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The target is one of the inputs.
    #[error("{output}: this is the input file {input}; writing it would destroy the input, so choose another output path")]
    SameAsInput {
        /// The output path as given.
        output: String,
        /// The input path it is the same file as.
        input: String,
    },
    /// The target is standard output, where the results are being written.
    #[error("{output}: this is standard output, where the results go; the two would interleave, so write the file elsewhere (or redirect standard output)")]
    IsStdout {
        /// The output path as given.
        output: String,
    },
    /// The target is a directory.
    #[error("{output}: is a directory, not a file")]
    IsDirectory {
        /// The output path as given.
        output: String,
    },
    /// Creating, writing, syncing or renaming failed; the target is unchanged.
    #[error("{output}: cannot write: {source}{}", if *.unchanged { " (the existing file is unchanged)" } else { "" })]
    Write {
        /// The output path as given.
        output: String,
        /// `true` if a target existed before and still holds its old content.
        unchanged: bool,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
}

/// The `(device, inode)` pair that identifies a file.
fn identity(m: &Metadata) -> (u64, u64) {
    (m.dev(), m.ino())
}

/// The metadata of standard output (`fstat(1)`, through a duplicated descriptor), or
/// `None` if it is closed.
fn stdout_metadata() -> Option<Metadata> {
    use std::os::fd::AsFd;
    let fd = std::io::stdout().as_fd().try_clone_to_owned().ok()?;
    File::from(fd).metadata().ok()
}

/// `true` for the null device, which may receive output from any number of writers.
fn is_null_device(m: &Metadata) -> bool {
    // Linux: character device 1:3
    m.file_type().is_char_device() && m.rdev() == ((1 << 8) | 3)
}

/// Checks that `output` may be written: it is not the same file as any of `inputs`
/// (compared by device and inode after following symlinks; inputs that do not exist are
/// skipped), not a directory, and — when `stdout_busy` — not standard output itself
/// (the null device is always allowed).
pub fn check_output(output: &Path, inputs: &[&Path], stdout_busy: bool) -> Result<(), OutputError> {
    let name = output.display().to_string();
    let Ok(meta) = std::fs::metadata(output) else {
        // a new file: nothing to collide with, but its directory must take a file
        return probe_directory(output);
    };
    if meta.is_dir() {
        return Err(OutputError::IsDirectory { output: name });
    }
    let id = identity(&meta);
    for input in inputs {
        let same = if input.as_os_str() == "-" {
            stdin_metadata().is_some_and(|m| identity(&m) == id)
        } else {
            std::fs::metadata(input).is_ok_and(|m| identity(&m) == id)
        };
        if same && !is_null_device(&meta) {
            return Err(OutputError::SameAsInput {
                output: name,
                input: input.display().to_string(),
            });
        }
    }
    if stdout_busy && !is_null_device(&meta) {
        if let Some(out) = stdout_metadata() {
            if identity(&out) == id {
                return Err(OutputError::IsStdout { output: name });
            }
        }
    }
    if meta.is_file() {
        let real = std::fs::canonicalize(output).map_err(|source| OutputError::Write {
            output: name.clone(),
            unchanged: true,
            source,
        })?;
        return probe_directory(&real);
    }
    Ok(())
}

/// Creates and removes a temporary file beside `target`, so that a missing or read-only
/// directory is reported before the work that produces the output, not after it.
fn probe_directory(target: &Path) -> Result<(), OutputError> {
    match temporary_beside(target) {
        Ok((tmp, file)) => {
            drop(file);
            let _ = std::fs::remove_file(tmp);
            Ok(())
        }
        Err(source) => Err(OutputError::Write {
            output: target.display().to_string(),
            unchanged: target.exists(),
            source,
        }),
    }
}

/// The metadata of standard input, or `None` if it is closed.
fn stdin_metadata() -> Option<Metadata> {
    use std::os::fd::AsFd;
    let fd = std::io::stdin().as_fd().try_clone_to_owned().ok()?;
    File::from(fd).metadata().ok()
}

/// A fresh temporary file beside `target` (same directory, so the rename is atomic).
fn temporary_beside(target: &Path) -> std::io::Result<(PathBuf, File)> {
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let base = target
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    let pid = std::process::id();
    let mut last = None;
    for attempt in 0..64u32 {
        let path = dir.join(format!(".{base}.polardual-{pid}-{attempt}.tmp"));
        match OpenOptions::new().write(true).create_new(true).open(&path) {
            Ok(f) => return Ok((path, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no temporary file name is free")))
}

/// Writes `output` with the text produced by `fill`, atomically: see the module
/// documentation. [`check_output`] runs first with `inputs` and `stdout_busy`.
///
/// On success the target holds exactly what `fill` wrote. On any failure (including an
/// error returned by `fill`) the temporary file is removed and an existing regular target
/// keeps its old content.
pub fn write_atomic<F>(
    output: &Path,
    inputs: &[&Path],
    stdout_busy: bool,
    fill: F,
) -> Result<(), OutputError>
where
    F: FnOnce(&mut dyn Write) -> std::io::Result<()>,
{
    check_output(output, inputs, stdout_busy)?;
    let name = output.display().to_string();
    let existing = std::fs::metadata(output).ok();
    let fail = |source: std::io::Error, unchanged: bool| OutputError::Write {
        output: name.clone(),
        unchanged,
        source,
    };
    // A device, FIFO or socket is written in place: it has no content to protect and a
    // rename would replace the node itself.
    if existing.as_ref().is_some_and(|m| !m.is_file()) {
        let mut f = OpenOptions::new()
            .write(true)
            .open(output)
            .map_err(|e| fail(e, false))?;
        let mut w = std::io::BufWriter::with_capacity(1 << 16, &mut f);
        fill(&mut w)
            .and_then(|()| w.flush())
            .map_err(|e| fail(e, false))?;
        return Ok(());
    }
    // Write beside the real file when the target is a symlink, so that the link survives.
    let target = if existing.is_some() {
        std::fs::canonicalize(output).map_err(|e| fail(e, true))?
    } else {
        output.to_path_buf()
    };
    let had_file = existing.is_some();
    let (tmp, file) = temporary_beside(&target).map_err(|e| fail(e, had_file))?;
    let result = (|| {
        let mut w = std::io::BufWriter::with_capacity(1 << 16, &file);
        fill(&mut w)?;
        w.flush()?;
        drop(w);
        if let Some(m) = &existing {
            file.set_permissions(m.permissions())?;
        }
        file.sync_all()?;
        std::fs::rename(&tmp, &target)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(fail(e, had_file));
    }
    Ok(())
}

/// Why [`read_bounded`] stopped.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// More than the limit arrived.
    #[error("more than {limit} bytes")]
    TooLarge {
        /// The limit.
        limit: u64,
    },
    /// A NUL byte: the input is binary, not text.
    #[error("byte {offset} is a NUL byte: this is binary data, not a text file")]
    Binary {
        /// 0-based offset of the first NUL byte.
        offset: u64,
    },
    /// The operating system's error.
    #[error("{0}")]
    Io(#[from] std::io::Error),
}

/// Reads the file at `path` (`-`: standard input) with [`read_bounded`] under `limit`.
/// Returns the name to show for it (`<stdin>` or the path) with the bytes or the error; a
/// directory and a file that does not open are [`ReadError::Io`].
pub(crate) fn read_path_bounded(path: &Path, limit: u64) -> (String, Result<Vec<u8>, ReadError>) {
    if path.as_os_str() == "-" {
        let read = read_bounded(std::io::stdin().lock(), limit);
        return ("<stdin>".to_string(), read);
    }
    let file = path.display().to_string();
    let read = match File::open(path) {
        Ok(f) if f.metadata().is_ok_and(|m| m.is_dir()) => {
            Err(ReadError::Io(std::io::Error::other("is a directory")))
        }
        Ok(f) => read_bounded(f, limit),
        Err(source) => Err(ReadError::Io(source)),
    };
    (file, read)
}

/// Reads all of `src`, counting bytes as they arrive: stops with
/// [`ReadError::TooLarge`] as soon as more than `limit` bytes have arrived (so a pipe or a
/// device such as `/dev/zero` cannot exhaust memory), and with [`ReadError::Binary`] at
/// the first NUL byte. Memory is at most about `limit` plus one chunk of 64 KiB.
pub fn read_bounded<R: Read>(mut src: R, limit: u64) -> Result<Vec<u8>, ReadError> {
    let mut out = Vec::new();
    let mut chunk = vec![0u8; 1 << 16];
    loop {
        let n = match src.read(&mut chunk) {
            Ok(0) => return Ok(out),
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e.into()),
        };
        let got = chunk.get(..n).unwrap_or(&[]);
        if let Some(i) = got.iter().position(|&b| b == 0) {
            return Err(ReadError::Binary {
                offset: out.len() as u64 + i as u64,
            });
        }
        if out.len() as u64 + n as u64 > limit {
            return Err(ReadError::TooLarge { limit });
        }
        out.extend_from_slice(got);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("polardual-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_complete_write_replaces_the_file_and_leaves_no_temporary() {
        let dir = scratch("complete");
        let out = dir.join("a.json");
        std::fs::write(&out, "old").unwrap();
        write_atomic(&out, &[], false, |w| w.write_all(b"new")).unwrap();
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "new");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    }

    #[test]
    fn a_failed_write_keeps_the_old_content() {
        let dir = scratch("failed");
        let out = dir.join("a.json");
        std::fs::write(&out, "old").unwrap();
        let e = write_atomic(&out, &[], false, |w| {
            w.write_all(b"half")?;
            Err(std::io::Error::other("disk full (simulated)"))
        })
        .unwrap_err();
        assert!(e.to_string().contains("unchanged"), "{e}");
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    }

    #[test]
    fn the_input_is_refused_as_output_also_through_a_link() {
        let dir = scratch("input");
        let input = dir.join("p.ext");
        std::fs::write(&input, "keep").unwrap();
        let link = dir.join("q.ext");
        std::fs::hard_link(&input, &link).unwrap();
        for out in [&input, &link] {
            let e = write_atomic(out, &[&input], false, |w| w.write_all(b"x")).unwrap_err();
            assert!(matches!(e, OutputError::SameAsInput { .. }), "{e}");
        }
        assert_eq!(std::fs::read_to_string(&input).unwrap(), "keep");
        let dir_err = check_output(&dir, &[], false).unwrap_err();
        assert!(matches!(dir_err, OutputError::IsDirectory { .. }));
    }

    #[test]
    fn the_null_device_is_written_in_place_and_the_full_device_fails() {
        write_atomic(
            Path::new("/dev/null"),
            &[Path::new("/dev/null")],
            true,
            |w| w.write_all(b"x"),
        )
        .unwrap();
        if Path::new("/dev/full").exists() {
            let e = write_atomic(Path::new("/dev/full"), &[], false, |w| {
                w.write_all(&[b'x'; 1 << 17])
            })
            .unwrap_err();
            assert!(matches!(e, OutputError::Write { .. }), "{e}");
        }
    }

    #[test]
    fn a_missing_directory_is_reported_before_any_work() {
        let dir = scratch("missing");
        let e = check_output(&dir.join("no/such/dir/a.json"), &[], false).unwrap_err();
        assert!(matches!(e, OutputError::Write { .. }), "{e}");
        check_output(&dir.join("a.json"), &[], false).unwrap();
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "the probe is removed"
        );
    }

    #[test]
    fn bounded_reads_stop_at_the_limit_and_at_nul() {
        assert_eq!(read_bounded(&b"abc"[..], 3).unwrap(), b"abc");
        assert!(matches!(
            read_bounded(&b"abcd"[..], 3),
            Err(ReadError::TooLarge { limit: 3 })
        ));
        assert!(matches!(
            read_bounded(&b"ab\0d"[..], 10),
            Err(ReadError::Binary { offset: 2 })
        ));
        // an endless source stops too
        let endless = std::io::repeat(b' ');
        assert!(matches!(
            read_bounded(endless, 1 << 20),
            Err(ReadError::TooLarge { .. })
        ));
        assert!(matches!(
            read_bounded(std::io::repeat(0), 1 << 20),
            Err(ReadError::Binary { offset: 0 })
        ));
    }
}
