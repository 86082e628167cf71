//! The frame every file of this project is written in: magic bytes, a
//! format version, a kind, the body's length and a CRC-32 over all of it.
//!
//! ```text
//! offset  size  field
//!      0     8  magic (b"PLANMODL" for model files, b"ENEPOLCY" for policies)
//!      8     2  format version (u16 LE)
//!     10     1  kind (what the body holds)
//!     11     1  reserved, 0
//!     12     8  body length (u64 LE)
//!     20     4  CRC-32 of bytes 0..20 and of the body
//!     24     …  body, encoded by `codec` (bincode 2)
//! ```
//!
//! The checksum covers the header too, so a single flipped bit anywhere is
//! caught; the length catches truncation and padding. Model files
//! ([`crate::ModelFile`]) and ene-control's policy files share it.

use serde::Serialize;
use serde::de::DeserializeOwned;
use thiserror::Error;

/// Bytes of the header before the body.
pub const HEADER_LEN: usize = 24;

/// A checked frame: its version, kind and body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame<'a> {
    /// The format version, 1 to the newest the reader knows.
    pub version: u16,
    /// The kind byte.
    pub kind: u8,
    /// The body, whole and with a matching checksum.
    pub body: &'a [u8],
}

/// Why bytes are not a frame of a format (before its body is decoded).
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum FrameError {
    /// No bytes at all.
    #[error("the file is empty")]
    Empty,
    /// Other magic bytes: another kind of file.
    #[error("wrong magic bytes")]
    WrongMagic,
    /// A version newer than the reader's.
    #[error("format {found}, newer than {supported}")]
    NewerVersion {
        /// The file's.
        found: u16,
        /// The newest the reader knows.
        supported: u16,
    },
    /// Version 0, which no writer ever wrote.
    #[error("format version 0 does not exist")]
    VersionZero,
    /// Shorter or longer than the header says.
    #[error("the header promises {expected} bytes, the file has {found}")]
    Length {
        /// Length the header implies.
        expected: u64,
        /// Length found.
        found: u64,
    },
    /// The checksum does not match.
    #[error("checksum {found:08x}, expected {expected:08x}")]
    Checksum {
        /// Stored in the file.
        expected: u32,
        /// Of the bytes read.
        found: u32,
    },
}

/// `body` behind a header of `magic`, `version` and `kind`, with its
/// checksum.
pub fn frame(magic: [u8; 8], version: u16, kind: u8, body: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER_LEN + body.len());
    out.extend_from_slice(&magic);
    out.extend_from_slice(&version.to_le_bytes());
    out.push(kind);
    out.push(0);
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    let crc = checksum(&out, body);
    out.extend_from_slice(&crc.to_le_bytes());
    out.extend_from_slice(body);
    out
}

/// Checks `bytes` as a frame of `magic` of a version up to `newest`, in
/// the order a reader wants the reasons: empty, foreign, newer, short or
/// long, corrupted.
///
/// ```
/// use plan_io::frame::{frame, unframe, FrameError};
/// let bytes = frame(*b"EXAMPLE!", 1, 0, b"body");
/// assert_eq!(unframe(&bytes, *b"EXAMPLE!", 1)?.body, b"body");
/// assert_eq!(unframe(&bytes, *b"PLANMODL", 1), Err(FrameError::WrongMagic));
/// let mut flipped = bytes.clone();
/// flipped[25] ^= 1;
/// assert!(matches!(unframe(&flipped, *b"EXAMPLE!", 1), Err(FrameError::Checksum { .. })));
/// # Ok::<(), FrameError>(())
/// ```
pub fn unframe(bytes: &[u8], magic: [u8; 8], newest: u16) -> Result<Frame<'_>, FrameError> {
    if bytes.is_empty() {
        return Err(FrameError::Empty);
    }
    let head = &bytes[..bytes.len().min(magic.len())];
    if head != &magic[..head.len()] {
        return Err(FrameError::WrongMagic);
    }
    let length = |expected: u64| FrameError::Length {
        expected,
        found: bytes.len() as u64,
    };
    if bytes.len() < HEADER_LEN {
        return Err(length(HEADER_LEN as u64));
    }
    let version = u16::from_le_bytes([bytes[8], bytes[9]]);
    if version > newest {
        return Err(FrameError::NewerVersion {
            found: version,
            supported: newest,
        });
    }
    let mut len8 = [0u8; 8];
    len8.copy_from_slice(&bytes[12..20]);
    let expected = (HEADER_LEN as u64).saturating_add(u64::from_le_bytes(len8));
    if bytes.len() as u64 != expected {
        return Err(length(expected));
    }
    let body = &bytes[HEADER_LEN..];
    let mut crc4 = [0u8; 4];
    crc4.copy_from_slice(&bytes[20..24]);
    let stored = u32::from_le_bytes(crc4);
    let found = checksum(&bytes[..20], body);
    if stored != found {
        return Err(FrameError::Checksum {
            expected: stored,
            found,
        });
    }
    if version == 0 {
        return Err(FrameError::VersionZero);
    }
    Ok(Frame {
        version,
        kind: bytes[10],
        body,
    })
}

/// Encodes a body (bincode 2 over serde, this crate's one codec).
pub fn encode_body<T: Serialize>(value: &T) -> Result<Vec<u8>, String> {
    crate::codec::encode(value)
}

/// Decodes a body that must take the whole of `bytes`, with the codec's
/// bound on what a crafted length prefix may allocate.
pub fn decode_body<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    crate::codec::decode(bytes)
}

fn checksum(header: &[u8], body: &[u8]) -> u32 {
    let mut h = crc32fast::Hasher::new();
    h.update(&header[..20.min(header.len())]);
    h.update(body);
    h.finalize()
}
