//! Class labels between Python and Rust: a Python int is an integer
//! label, a str a text one (the Python side turns any other label into
//! its text), as the CLI's CSV labels are.

use std::borrow::Cow;

use plan_core::{Classes, Label};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt};

use crate::error::{PlanError, to_py};

/// A label from a Python int or str.
fn label(value: &Bound<'_, PyAny>) -> PyResult<Label> {
    if value.is_instance_of::<PyInt>() && !value.is_instance_of::<PyBool>() {
        return Ok(Label::Int(value.extract()?));
    }
    match value.extract::<String>() {
        Ok(s) => Ok(Label::Text(s)),
        Err(_) => Err(PlanError::new_err(format!(
            "a class label must be an int or a str, found {}",
            value.get_type().name()?
        ))),
    }
}

/// The labels of Python ints and strs.
pub(crate) fn labels_of(values: &[Bound<'_, PyAny>]) -> PyResult<Vec<Label>> {
    values.iter().map(label).collect()
}

/// A label as a Python int or str.
pub(crate) fn to_py_label<'py>(py: Python<'py>, l: &Label) -> PyResult<Bound<'py, PyAny>> {
    Ok(match l {
        Label::Int(i) => i.into_pyobject(py)?.into_any(),
        Label::Text(s) => s.into_pyobject(py)?.into_any(),
    })
}

/// Each sample's index into `classes` from its index into `labels`
/// (`labels[targets[i]]` is sample i's label), checked.
pub(crate) fn reindex(
    labels: &[Label],
    targets: &[i64],
    classes: &Classes,
) -> PyResult<Vec<usize>> {
    let map = labels
        .iter()
        .map(|l| classes.index_of(l))
        .collect::<Result<Vec<_>, _>>()
        .map_err(to_py)?;
    targets
        .iter()
        .map(|&t| {
            usize::try_from(t)
                .ok()
                .and_then(|t| map.get(t).copied())
                .ok_or_else(|| {
                    PlanError::new_err(format!(
                        "label index {t} is not below the {} labels given",
                        labels.len()
                    ))
                })
        })
        .collect()
}

/// Labels spanning fewer values than this are encoded through a table.
const TABLE_SPAN: u64 = 1 << 20;

/// The classes of integer labels `y` (sorted) and each sample's index
/// among them: through a table when they span under 2²⁰ values (class
/// codes), a sort otherwise. Labels that are their own indices (`0..k`,
/// each present, the usual class codes) are read in place.
pub(crate) fn encode_ints(y: &[i64]) -> PyResult<(Classes, Cow<'_, [usize]>)> {
    let Some((min, max)) = y.iter().fold(None, |m: Option<(i64, i64)>, &v| {
        Some(m.map_or((v, v), |(lo, hi)| (lo.min(v), hi.max(v))))
    }) else {
        return Err(to_py(plan_core::CoreError::Empty("no samples")));
    };
    if i128::from(max) - i128::from(min) >= i128::from(TABLE_SPAN) {
        let (classes, targets) = Classes::encode(y.iter().map(|&v| Label::Int(v)));
        return Ok((classes, Cow::Owned(targets)));
    }
    // max − min < 2²⁰, so every offset fits (wrapping_sub cannot wrap).
    let offset = |v: i64| v.wrapping_sub(min) as usize;
    let mut index = vec![usize::MAX; offset(max) + 1];
    for &v in y {
        index[offset(v)] = 0;
    }
    let mut labels = Vec::new();
    for (k, slot) in index.iter_mut().enumerate() {
        if *slot == 0 {
            *slot = labels.len();
            labels.push(Label::Int(min + k as i64));
        }
    }
    let own_indices = min == 0 && labels.len() == index.len();
    let classes = Classes::new(labels).map_err(to_py)?;
    // Non-negative i64 values are the same bits as usize ones (on 64-bit
    // targets; elsewhere the cast fails and they are mapped).
    let targets = match bytemuck::try_cast_slice::<i64, usize>(y) {
        Ok(same) if own_indices => Cow::Borrowed(same),
        _ => Cow::Owned(y.iter().map(|&v| index[offset(v)]).collect()),
    };
    Ok((classes, targets))
}
