//! `Population`: the genomes `Evolver.ask()` hands out, kept in Rust (so a
//! rollout plays them without conversion) and shown to Python as numpy
//! arrays, one `(population, rows, cols)` array per weight matrix.

use ene_evolve::ActivationGenes;
use ene_evolve::{Chromosomes, Genome};
use ene_train::{MlpGenome, PlanGenome};
use numpy::ndarray::{Array3, Axis};
use numpy::{IntoPyArray, PyArray3, PyReadonlyArray3, PyUntypedArrayMethods};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use pyo3::prelude::*;

use crate::error::{PlanError, to_py};

/// Genomes of one kind.
#[derive(Debug, Clone)]
pub(crate) enum Genomes {
    /// PLAN genomes: one weight matrix (outputs × inputs) and a potentiation.
    Plan(Vec<PlanGenome>),
    /// MLP genomes: one matrix per layer and one activation per hidden layer.
    Mlp(Vec<MlpGenome>),
    /// Flat genomes: one 1 × dim weight vector, no activations.
    Flat(Vec<Chromosomes>),
}

/// A genome type of [`Genomes`]: how its vector is wrapped and found.
pub(crate) trait Kind: Genome + Sized {
    fn wrap(genomes: Vec<Self>) -> Genomes;
    fn of(genomes: &Genomes) -> Option<&[Self]>;
}

/// `Kind` for the genome type held by one variant of [`Genomes`].
macro_rules! kind {
    ($genome:ty => $variant:ident) => {
        impl Kind for $genome {
            fn wrap(genomes: Vec<Self>) -> Genomes {
                Genomes::$variant(genomes)
            }
            fn of(genomes: &Genomes) -> Option<&[Self]> {
                match genomes {
                    Genomes::$variant(g) => Some(g),
                    _ => None,
                }
            }
        }
    };
}

kind!(PlanGenome => Plan);
kind!(MlpGenome => Mlp);
kind!(Chromosomes => Flat);

impl Genomes {
    fn chromosomes(&self) -> Vec<&Chromosomes> {
        match self {
            Genomes::Plan(g) => g.iter().map(Genome::chromosomes).collect(),
            Genomes::Mlp(g) => g.iter().map(Genome::chromosomes).collect(),
            Genomes::Flat(g) => g.iter().collect(),
        }
    }

    fn len(&self) -> usize {
        match self {
            Genomes::Plan(g) => g.len(),
            Genomes::Mlp(g) => g.len(),
            Genomes::Flat(g) => g.len(),
        }
    }

    fn slice(&self, start: usize, stop: usize) -> Genomes {
        match self {
            Genomes::Plan(g) => Genomes::Plan(g[start..stop].to_vec()),
            Genomes::Mlp(g) => Genomes::Mlp(g[start..stop].to_vec()),
            Genomes::Flat(g) => Genomes::Flat(g[start..stop].to_vec()),
        }
    }
}

/// A population of genomes of one kind (`"plan"`, `"mlp"` or `"flat"`).
#[pyclass(module = "plan_ene._plan_ene", frozen)]
#[derive(Debug, Clone)]
pub(crate) struct Population {
    pub(crate) genomes: Genomes,
}

/// Genome `i`'s matrices out of `(population, rows, cols)` arrays, of any
/// layout (an unpickled array need not be C-contiguous; each genome is
/// copied in any case).
fn matrices_of(layers: &[PyReadonlyArray3<'_, f32>], i: usize) -> PyResult<Vec<Matrix>> {
    layers
        .iter()
        .map(|a| {
            let a = a.as_array();
            let genome = a.index_axis(Axis(0), i);
            let (rows, cols) = genome.dim();
            Matrix::new(rows, cols, genome.iter().copied().collect()).map_err(to_py)
        })
        .collect()
}

fn activations_of(names: &[String]) -> PyResult<Vec<Activation>> {
    names
        .iter()
        .map(|n| n.parse::<Activation>().map_err(to_py))
        .collect()
}

/// The `n` genomes of kind `G`, genome `i` made by `make(i)`.
fn each<G: Kind>(n: usize, make: impl Fn(usize) -> PyResult<G>) -> PyResult<Genomes> {
    (0..n).map(make).collect::<PyResult<Vec<G>>>().map(G::wrap)
}

#[pymethods]
impl Population {
    /// A population from its parts, as `kind`, `matrices` and
    /// `activations` give them (what pickling stores): genomes of your own,
    /// to evaluate or to start an evolver from.
    #[staticmethod]
    fn from_arrays(
        kind: &str,
        matrices: Vec<PyReadonlyArray3<'_, f32>>,
        activations: Vec<Vec<String>>,
    ) -> PyResult<Self> {
        let n = activations.len();
        if let Some(a) = matrices.iter().find(|a| a.shape()[0] != n) {
            return Err(PlanError::new_err(format!(
                "an array of {} genomes for {n} activation lists",
                a.shape()[0]
            )));
        }
        if matrices.is_empty() {
            return Err(PlanError::new_err(
                "a genome needs at least one weight matrix",
            ));
        }
        let genomes = match kind {
            "plan" => {
                if matrices.len() != 1 {
                    return Err(PlanError::new_err("a PLAN genome has one weight matrix"));
                }
                each(n, |i| {
                    let potentiation =
                        Potentiation::new(activations_of(&activations[i])?).map_err(to_py)?;
                    let w = matrices_of(&matrices, i)?.remove(0);
                    Ok(PlanGenome::new(w, &potentiation))
                })?
            }
            "mlp" => each(n, |i| {
                MlpGenome::new(matrices_of(&matrices, i)?, activations_of(&activations[i])?)
                    .map_err(to_py)
            })?,
            "flat" => each(n, |i| {
                Chromosomes::new(
                    matrices_of(&matrices, i)?,
                    ActivationGenes::PerLayer(activations_of(&activations[i])?),
                )
                .map_err(to_py)
            })?,
            other => {
                return Err(PlanError::new_err(format!(
                    "unknown genome kind `{other}`; valid: plan, mlp, flat"
                )));
            }
        };
        Ok(Self { genomes })
    }

    /// Pickling: the population's arrays (so it travels to Ray actors and
    /// Dask workers).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let from_arrays = py.get_type::<Population>().getattr("from_arrays")?;
        let args = (self.kind(), self.matrices(py)?, self.activations()).into_pyobject(py)?;
        Ok((from_arrays, args.into_any()))
    }

    /// `"plan"`, `"mlp"` or `"flat"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.genomes {
            Genomes::Plan(_) => "plan",
            Genomes::Mlp(_) => "mlp",
            Genomes::Flat(_) => "flat",
        }
    }

    fn __len__(&self) -> usize {
        self.genomes.len()
    }

    /// One array per weight matrix of the genomes, each of shape
    /// `(population, rows, cols)`: for PLAN `(population, outputs,
    /// inputs)`, for an MLP one per layer `(population, units, inputs)`,
    /// for flat genomes `(population, 1, dim)`.
    #[getter]
    fn matrices<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyArray3<f32>>>> {
        let genomes = self.genomes.chromosomes();
        let Some(first) = genomes.first() else {
            return Ok(Vec::new());
        };
        (0..first.matrices().len())
            .map(|l| {
                let (rows, cols) = (first.matrices()[l].rows(), first.matrices()[l].cols());
                let mut data = Vec::with_capacity(genomes.len() * rows * cols);
                for g in &genomes {
                    data.extend_from_slice(g.matrices()[l].as_slice());
                }
                let a = Array3::from_shape_vec((genomes.len(), rows, cols), data).map_err(to_py)?;
                Ok(a.into_pyarray(py))
            })
            .collect()
    }

    /// Each genome's activations by name: its potentiation for PLAN, one
    /// per hidden layer for an MLP, none for flat genomes.
    #[getter]
    fn activations(&self) -> Vec<Vec<String>> {
        self.genomes
            .chromosomes()
            .iter()
            .map(|g| {
                g.activations()
                    .as_slice()
                    .iter()
                    .map(ToString::to_string)
                    .collect()
            })
            .collect()
    }

    /// Genomes `start..stop`, as a population (a sub-batch).
    fn slice(&self, start: usize, stop: usize) -> PyResult<Self> {
        if start > stop || stop > self.genomes.len() {
            return Err(PlanError::new_err(format!(
                "slice {start}..{stop} of a population of {}",
                self.genomes.len()
            )));
        }
        Ok(Self {
            genomes: self.genomes.slice(start, stop),
        })
    }
}
