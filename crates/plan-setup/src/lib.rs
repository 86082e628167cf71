//! # plan-setup
//!
//! What the workspace's tools fetch, build and run beside Rust, from the
//! package registries only, nothing of it committed:
//!
//! - [`pinned_venv`]: a Python venv of hash-pinned wheels, rebuilt
//!   whenever its requirement files change; [`succeed`] and
//!   [`json_output`] run a command (a script in it) and read its answer.
//! - [`code_fingerprint`]: the git hashes of the committed code, so
//!   results kept on disk are taken again only from the same code.
//! - [`wheels`]: members of pinned wheels, hashes checked, unpacked under
//!   `target/`; [`mujoco`] (MuJoCo 3.17.0's library and gymnasium's model
//!   files) and [`box2d`] (cmake for Box2D's build) are two such setups.
//! - [`EneBinary`]: the `ene` command built with every engine whose setup
//!   succeeds here ([`NativeCrate`]: what a crate's native feature needs).
//!
//! `cargo xtask` wires these into its commands; the benchmarks against
//! the reference and gymnasium use them too. Errors are one line of text
//! that says what failed and, where it knows, how to fix it.
//!
//! ```
//! use std::process::Command;
//!
//! plan_setup::succeed(Command::new("true").arg("--version"), "true")?;
//! let err = plan_setup::succeed(&mut Command::new("false"), "false").unwrap_err();
//! assert!(err.starts_with("false failed"));
//! # Ok::<(), String>(())
//! ```

pub mod box2d;
mod ene_binary;
mod fingerprint;
pub mod mujoco;
mod native_crate;
mod process;
mod venv;
pub mod wheels;

pub use ene_binary::{EneBinary, Engine, install as install_ene};
pub use fingerprint::code_fingerprint;
pub use native_crate::NativeCrate;
pub use process::{NO_SKIP, json_output, stdout_of, succeed};
pub use venv::pinned_venv;
