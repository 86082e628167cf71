//! Atomic file writes: a temporary file in the same folder, synced, then
//! renamed over the destination, and the folder synced, so a crash leaves
//! the old file or the new one, never half of either.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Distinguishes the temporary files of concurrent writes in one process
/// (the process id distinguishes processes).
static WRITES: AtomicU64 = AtomicU64::new(0);

/// Writes `bytes` to `path` atomically: a reader sees the old file or the
/// new one, whole, never a part (as model files are saved). A `path` that
/// is a symbolic link is written through (its target is replaced, the link
/// kept); a link to nothing is an error, as is a folder in its place. On
/// any error no temporary file is left behind and the old file is intact.
pub fn write(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes)?;
    file.commit()
}

/// A file written in pieces that appears at its path only when
/// [`AtomicFile::commit`] is called, whole; dropped before that (an error,
/// a panic), it leaves no trace and the old file intact. [`write`] is one
/// `write_all` and a commit.
#[derive(Debug)]
pub struct AtomicFile {
    target: AtomicPath,
    file: std::io::BufWriter<std::fs::File>,
}

impl AtomicFile {
    /// Starts a file for `path` (see [`write`] for links and folders).
    pub fn create(path: &Path) -> std::io::Result<Self> {
        let target = AtomicPath::new(path, "")?;
        let file = std::io::BufWriter::new(std::fs::File::create(target.tmp())?);
        Ok(Self { target, file })
    }

    /// Flushes and syncs the file, renames it over the path and syncs the
    /// folder.
    pub fn commit(self) -> std::io::Result<()> {
        let Self { target, file } = self;
        // On an error `target` is dropped, which removes the temporary.
        file.into_inner()
            .map_err(std::io::IntoInnerError::into_error)?;
        target.commit()
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

/// A temporary path beside a destination, for writers that want a path
/// rather than a stream (a PNG encoder, an unpacker): write the whole file
/// at [`AtomicPath::tmp`], then [`AtomicPath::commit`] syncs it, renames
/// it over the destination and syncs the folder. Dropped before that, the
/// temporary is removed and the old file is intact. [`AtomicFile`] is this
/// with a buffered writer on the temporary.
#[derive(Debug)]
pub struct AtomicPath {
    tmp: PathBuf,
    path: PathBuf,
    dir: PathBuf,
    armed: bool,
}

impl AtomicPath {
    /// A temporary for `path` (see [`write`] for links and folders), its
    /// name ending in `suffix` (`".png"` for a writer that picks its format
    /// by extension; `""` otherwise).
    pub fn new(path: &Path, suffix: &str) -> std::io::Result<Self> {
        let path = resolve(path)?;
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_owned(),
            _ => PathBuf::from("."),
        };
        if path.is_dir() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::IsADirectory,
                "a folder is in the way of the file",
            ));
        }
        let name = path
            .file_name()
            .map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
        let n = WRITES.fetch_add(1, Ordering::Relaxed);
        let tmp = dir.join(format!(".{name}.{}.{n}.tmp{suffix}", std::process::id()));
        Ok(Self {
            tmp,
            path,
            dir,
            armed: true,
        })
    }

    /// Where the file is to be written.
    pub fn tmp(&self) -> &Path {
        &self.tmp
    }

    /// The destination (a symbolic link's target, if `path` was one).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Syncs the written temporary, renames it over the destination and
    /// syncs the folder; on an error the temporary is removed.
    pub fn commit(mut self) -> std::io::Result<()> {
        let result = (|| {
            std::fs::File::open(&self.tmp)?.sync_all()?;
            std::fs::rename(&self.tmp, &self.path)?;
            // The rename is durable once the folder's entry is on disk.
            if let Ok(d) = std::fs::File::open(&self.dir) {
                let _ = d.sync_all();
            }
            Ok(())
        })();
        if result.is_ok() {
            self.armed = false;
        }
        result
    }
}

impl Drop for AtomicPath {
    fn drop(&mut self) {
        if self.armed {
            // Not committed: leave no temporary behind.
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// The file a write to `path` replaces: `path`, or the target of the
/// symbolic link it is.
fn resolve(path: &Path) -> std::io::Result<PathBuf> {
    let Ok(meta) = std::fs::symlink_metadata(path) else {
        return Ok(path.to_owned());
    };
    if !meta.file_type().is_symlink() {
        return Ok(path.to_owned());
    }
    let target = std::fs::read_link(path)?;
    let target = match path.parent() {
        Some(dir) if target.is_relative() => dir.join(target),
        _ => target,
    };
    if std::fs::metadata(&target).is_err() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!(
                "a symbolic link to {}, which does not exist",
                target.display()
            ),
        ));
    }
    Ok(target)
}
