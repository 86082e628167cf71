//! Every way CI and the README build the workspace resolves each
//! third-party crate to the same features; otherwise each build compiles
//! its own copy of faer, serde and what depends on them. When this fails,
//! a dependency changed: run `cargo hakari generate` (crates/workspace-hack/README.md).

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

/// Third-party package (name and version) → the feature sets it resolves to.
type Features = BTreeMap<String, BTreeSet<String>>;

/// `cargo tree` of one selection, reduced to third-party packages.
fn features(args: &[&str]) -> Features {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["tree", "--locked", "--prefix", "none"])
        .args(["--format", "{p}|{f}"])
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .unwrap_or_else(|e| panic!("cargo tree {args:?}: {e}"));
    assert!(
        out.status.success(),
        "cargo tree {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut packages = Features::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let line = line.trim_end_matches(" (*)");
        let Some((package, features)) = line.split_once('|') else {
            continue;
        };
        // Path packages are the workspace's own crates.
        if !package.contains(" (/") {
            packages
                .entry(package.trim().to_owned())
                .or_default()
                .insert(features.trim().to_owned());
        }
    }
    packages
}

#[test]
fn every_build_of_the_workspace_shares_one_feature_set() {
    let whole = features(&["--workspace", "--all-features", "-e", "normal,build,dev"]);
    // What CI builds: the xtask, the native crates' tests and examples,
    // the wheel, the CLI; and the README's test command.
    let selections: [&[&str]; 6] = [
        &["--workspace", "-e", "normal,build,dev"],
        &["-p", "xtask", "-e", "normal,build"],
        &[
            "-p",
            "ene-mujoco",
            "--features",
            "mujoco",
            "-e",
            "normal,build,dev",
        ],
        &[
            "-p",
            "ene-box2d",
            "--features",
            "box2d",
            "-e",
            "normal,build,dev",
        ],
        &["-p", "plan-py", "-e", "normal,build"],
        &["-p", "plan-cli", "-e", "normal,build"],
    ];
    for selection in selections {
        let differ: Vec<String> = features(selection)
            .into_iter()
            .filter(|(package, sets)| whole.get(package) != Some(sets))
            .map(|(package, sets)| format!("{package}: {sets:?} vs {:?}", whole.get(&package)))
            .collect();
        assert!(
            differ.is_empty(),
            "`cargo tree {}` resolves {} third-party crates to features the whole workspace does not; \
             run `cargo hakari generate`:\n{}",
            selection.join(" "),
            differ.len(),
            differ.join("\n")
        );
    }
}
