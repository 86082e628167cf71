//! Where the data sets are: `--data-dir`, `PLAN_DATA_DIR`, or the
//! splits shipped in fixtures/.

use std::path::PathBuf;

/// The folder holding heart-splits/: the flag, else `PLAN_DATA_DIR` (an
/// empty value counts as unset, as shells mean by `PLAN_DATA_DIR=`), else
/// the splits shipped in fixtures/datasets/.
pub fn data_dir(flag: Option<&std::path::Path>) -> PathBuf {
    data_dir_from(flag, std::env::var_os("PLAN_DATA_DIR"))
}

/// [`data_dir`] with the variable's value given.
fn data_dir_from(flag: Option<&std::path::Path>, variable: Option<std::ffi::OsString>) -> PathBuf {
    flag.map(PathBuf::from)
        .or_else(|| variable.filter(|v| !v.is_empty()).map(PathBuf::from))
        .unwrap_or_else(crate::datasets_dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_plan_data_dir_is_unset() {
        let shipped = crate::datasets_dir();
        assert_eq!(data_dir_from(None, Some("".into())), shipped);
        assert_eq!(data_dir_from(None, None), shipped);
        assert_eq!(data_dir_from(None, Some("d".into())), PathBuf::from("d"));
        let flag = std::path::Path::new("f");
        assert_eq!(
            data_dir_from(Some(flag), Some("d".into())),
            PathBuf::from("f")
        );
    }
}
