//! The encoding of model bodies: bincode 2 over serde, in this one module
//! so that it can be swapped without touching the file format around it.

use serde::Serialize;
use serde::de::DeserializeOwned;

/// How many bytes a decode may claim (allocate for) per byte of body: a
/// valid body claims at most 24 (an empty string's 24-byte `String` from
/// its 1-byte length), so 32 leaves room and a crafted length prefix
/// cannot make a small file allocate much. bincode reads a string's
/// length and allocates it before it finds the bytes missing, so without
/// this bound a 400-byte file could allocate 350 MB (found by the fuzz
/// harness).
const CLAIM_PER_BYTE: usize = 32;

/// Encodes `value`.
pub(crate) fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, String> {
    bincode::serde::encode_to_vec(value, bincode::config::standard()).map_err(|e| e.to_string())
}

/// Decodes a `T` that must take the whole of `bytes`, allocating at most
/// [`CLAIM_PER_BYTE`] times the length of the smallest tier that holds
/// `bytes` (64 KiB, then ×4 up to 16 MiB, then 1 GiB in all).
pub(crate) fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    // bincode takes its limit as a constant: one per tier.
    const KIB: usize = 1024;
    let decoded = match bytes.len() {
        n if n <= 64 * KIB => decode_limited::<T, { CLAIM_PER_BYTE * 64 * KIB }>(bytes),
        n if n <= 256 * KIB => decode_limited::<T, { CLAIM_PER_BYTE * 256 * KIB }>(bytes),
        n if n <= 1024 * KIB => decode_limited::<T, { CLAIM_PER_BYTE * 1024 * KIB }>(bytes),
        n if n <= 4096 * KIB => decode_limited::<T, { CLAIM_PER_BYTE * 4096 * KIB }>(bytes),
        n if n <= 16384 * KIB => decode_limited::<T, { CLAIM_PER_BYTE * 16384 * KIB }>(bytes),
        _ => decode_limited::<T, { 1 << 30 }>(bytes),
    };
    let (value, used) = decoded?;
    if used != bytes.len() {
        return Err(format!(
            "{} trailing bytes after the model",
            bytes.len() - used
        ));
    }
    Ok(value)
}

fn decode_limited<T: DeserializeOwned, const LIMIT: usize>(
    bytes: &[u8],
) -> Result<(T, usize), String> {
    let config = bincode::config::standard().with_limit::<LIMIT>();
    bincode::serde::decode_from_slice(bytes, config).map_err(|e| e.to_string())
}
