//! Weights as `.npy` (NumPy's array format, version 1.0): C×F
//! little-endian float32, C order, the reference's layout; and import of
//! such a matrix as a PLAN model.

use std::path::Path;

use plan_activations::Potentiation;
use plan_core::{Classes, InputTransform, Matrix, PlanModel, StandardScaler};

use crate::atomic;
use crate::error::ModelFileError;

const NPY_MAGIC: &[u8] = b"\x93NUMPY";

/// The `.npy` bytes of a matrix (float32, C order).
pub fn npy_bytes(m: &Matrix) -> Vec<u8> {
    let mut header = format!(
        "{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}",
        m.rows(),
        m.cols()
    );
    // Magic (6) + version (2) + length (2) + header + '\n', padded to 64.
    let unpadded = NPY_MAGIC.len() + 4 + header.len() + 1;
    header.push_str(&" ".repeat(unpadded.next_multiple_of(64) - unpadded));
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + 4 * m.len());
    out.extend_from_slice(NPY_MAGIC);
    out.extend_from_slice(&[1, 0]);
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for v in m.as_slice() {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// Writes the model's normalised weights (classes × features) as `.npy`,
/// atomically.
pub fn export_npy(model: &PlanModel, path: &Path) -> Result<(), ModelFileError> {
    atomic::write(path, &npy_bytes(model.weights())).map_err(|source| ModelFileError::Io {
        path: path.to_owned(),
        source,
    })
}

/// Reads a 2-D `.npy` array of little-endian float32 or float64 in C order.
pub fn read_npy(path: &Path) -> Result<Matrix, ModelFileError> {
    let bytes = std::fs::read(path).map_err(|source| ModelFileError::Io {
        path: path.to_owned(),
        source,
    })?;
    npy_from_bytes(&bytes, path)
}

/// [`read_npy`] of bytes already read; `path` names them in errors. It
/// allocates nothing before the data's length matches the header's shape,
/// so a header claiming 10¹² rows costs nothing.
pub fn npy_from_bytes(bytes: &[u8], path: &Path) -> Result<Matrix, ModelFileError> {
    let bad = |reason: &str| ModelFileError::Npy {
        path: path.to_owned(),
        reason: reason.to_owned(),
    };
    if bytes.len() < 10 || &bytes[..6] != NPY_MAGIC {
        return Err(bad("no .npy magic"));
    }
    let (header_len, start) = match bytes[6] {
        1 => (usize::from(u16::from_le_bytes([bytes[8], bytes[9]])), 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        _ => return Err(bad("unsupported .npy version")),
    };
    let header = bytes
        .get(start..start + header_len)
        .and_then(|h| std::str::from_utf8(h).ok())
        .ok_or_else(|| bad("truncated header"))?;
    let width = if header.contains("'<f4'") {
        4
    } else if header.contains("'<f8'") {
        8
    } else {
        return Err(bad("dtype must be little-endian float32 or float64"));
    };
    if !header.contains("'fortran_order': False") {
        return Err(bad(
            "Fortran-ordered arrays are not supported; save with C order",
        ));
    }
    let shape = header
        .split("'shape':")
        .nth(1)
        .and_then(|s| s.split(')').next())
        .map(|s| s.trim().trim_start_matches('('))
        .ok_or_else(|| bad("no shape"))?;
    let dims: Vec<usize> = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(str::parse)
        .collect::<Result<_, _>>()
        .map_err(|_| bad("unreadable shape"))?;
    let [rows, cols] = dims[..] else {
        return Err(bad("the array must be 2-D (classes × features)"));
    };
    let data = &bytes[start + header_len..];
    if rows.checked_mul(cols).and_then(|n| n.checked_mul(width)) != Some(data.len()) {
        return Err(bad("data length does not match the shape"));
    }
    let values = match width {
        4 => data
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
        _ => data
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]) as f32)
            .collect(),
    };
    Ok(Matrix::new(rows, cols, values)?)
}

/// A PLAN model from a `.npy` weight matrix (classes × features, e.g. one
/// the reference trained) and its potentiation; `scaler` is the one its
/// inputs were scaled with, if any.
pub fn import_npy(
    path: &Path,
    potentiation: Potentiation,
    scaler: Option<StandardScaler>,
    classes: Classes,
) -> Result<PlanModel, ModelFileError> {
    let weights = read_npy(path)?;
    Ok(PlanModel::from_weights(
        weights,
        InputTransform::new(potentiation, scaler, false),
        classes,
    )?)
}
