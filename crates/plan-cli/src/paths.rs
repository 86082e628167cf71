//! Output paths that must not be an input: writing predictions over the
//! data they came from destroys it.

use std::path::Path;

use crate::error::CliError;

/// Whether `a` and `b` are the same file: the same device and inode where
/// the platform has them (hard links, `./x` and `x`), else the same
/// canonical path. A path that does not exist yet is no existing file.
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    let (Ok(ma), Ok(mb)) = (std::fs::metadata(a), std::fs::metadata(b)) else {
        return false;
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if (ma.dev(), ma.ino()) == (mb.dev(), mb.ino()) {
            return true;
        }
    }
    let _ = (ma, mb);
    matches!(
        (std::fs::canonicalize(a), std::fs::canonicalize(b)),
        (Ok(ca), Ok(cb)) if ca == cb
    )
}

/// An error when `out` (given as `out_flag`) is one of `inputs`.
pub(crate) fn refuse_overwrite(
    out_flag: &str,
    out: &Path,
    inputs: &[(&str, &Path)],
) -> Result<(), CliError> {
    for (flag, input) in inputs {
        if same_file(out, input) {
            return Err(CliError(format!(
                "{out_flag} {} is the same file as {flag} {}; refusing to overwrite an input",
                out.display(),
                input.display()
            )));
        }
    }
    Ok(())
}
