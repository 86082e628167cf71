//! The encoding of model bodies: bincode 2 over serde, in this one module
//! so that it can be swapped without touching the file format around it.

use serde::Serialize;
use serde::de::DeserializeOwned;

/// Largest body a decode may allocate for: a crafted length prefix cannot
/// make a load allocate more than this.
const DECODE_LIMIT: usize = 1 << 30;

fn config() -> impl bincode::config::Config {
    bincode::config::standard().with_limit::<DECODE_LIMIT>()
}

/// Encodes `value`.
pub(crate) fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, String> {
    bincode::serde::encode_to_vec(value, config()).map_err(|e| e.to_string())
}

/// Decodes a `T` that must take the whole of `bytes`.
pub(crate) fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    let (value, used) =
        bincode::serde::decode_from_slice(bytes, config()).map_err(|e| e.to_string())?;
    if used != bytes.len() {
        return Err(format!(
            "{} trailing bytes after the model",
            bytes.len() - used
        ));
    }
    Ok(value)
}
