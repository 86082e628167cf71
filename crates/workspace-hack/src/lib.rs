//! No code: a dependency that makes every build of the workspace resolve
//! each third-party crate to the same features (README.md says why and
//! how to regenerate it).
