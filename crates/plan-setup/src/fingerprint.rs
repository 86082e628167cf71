//! A fingerprint of the workspace's committed code, for results kept on
//! disk and taken again only when the code that made them has not
//! changed (compare-strategies' cells).

use std::path::Path;
use std::process::Command;

use crate::process::stdout_of;

/// The paths whose content decides what the workspace computes: the
/// crates, the xtask that builds and drives them, the manifests and the
/// pinned dependencies.
const CODE: [&str; 4] = ["crates", "xtask", "Cargo.toml", "Cargo.lock"];

/// A fingerprint of the code in the git checkout at `root`: the git
/// hashes of its committed crates, xtask and manifests, so a commit of
/// docs keeps it. An `Err` says why there is none (not a checkout, no
/// git, or uncommitted changes there, which a hash of the commit would
/// not show).
pub fn code_fingerprint(root: &Path) -> Result<String, String> {
    let git = |args: &[&str]| -> Result<String, String> {
        let mut cmd = Command::new("git");
        cmd.arg("-C").arg(root).args(args);
        let out = stdout_of(&mut cmd, &format!("git {}", args.join(" ")))?;
        Ok(String::from_utf8_lossy(&out).trim().to_owned())
    };
    let mut status = vec!["status", "--porcelain", "--"];
    status.extend(CODE);
    let changed = git(&status)?;
    if let Some(first) = changed.lines().next() {
        return Err(format!("uncommitted changes in the code ({first} …)"));
    }
    let revs: Vec<String> = CODE.iter().map(|p| format!("HEAD:{p}")).collect();
    let mut parse = vec!["rev-parse"];
    parse.extend(revs.iter().map(String::as_str));
    Ok(git(&parse)?
        .split_whitespace()
        .collect::<Vec<_>>()
        .join("-"))
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "plan-setup-fingerprint-{name}-{}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn the_fingerprint_follows_the_committed_code_and_refuses_uncommitted_changes() {
        let dir = scratch("git");
        std::fs::create_dir_all(dir.join("crates")).unwrap();
        std::fs::create_dir_all(dir.join("xtask")).unwrap();
        for (file, text) in [
            ("crates/a.rs", "a"),
            ("xtask/b.rs", "b"),
            ("Cargo.toml", "t"),
            ("Cargo.lock", "l"),
            ("README.md", "r"),
        ] {
            std::fs::write(dir.join(file), text).unwrap();
        }
        let git = |args: &[&str]| {
            let ok = Command::new("git")
                .arg("-C")
                .arg(&dir)
                .args(["-c", "user.name=t", "-c", "user.email=t@t"])
                .args(args)
                .output()
                .unwrap()
                .status
                .success();
            assert!(ok, "git {args:?}");
        };
        git(&["init", "-q"]);
        git(&["add", "."]);
        git(&["commit", "-q", "-m", "one"]);
        let first = code_fingerprint(&dir).unwrap();
        // Docs are not code: a commit of them keeps the fingerprint.
        std::fs::write(dir.join("README.md"), "r2").unwrap();
        git(&["commit", "-q", "-am", "docs"]);
        assert_eq!(code_fingerprint(&dir).unwrap(), first);
        std::fs::write(dir.join("crates/a.rs"), "a2").unwrap();
        let e = code_fingerprint(&dir).unwrap_err();
        assert!(
            e.contains("uncommitted") && e.contains("crates/a.rs"),
            "{e}"
        );
        git(&["commit", "-q", "-am", "code"]);
        assert_ne!(code_fingerprint(&dir).unwrap(), first);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_folder_outside_git_has_no_fingerprint_and_says_why() {
        let dir = scratch("nogit");
        std::fs::create_dir_all(&dir).unwrap();
        let e = code_fingerprint(&dir).unwrap_err();
        assert!(e.contains("git"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
