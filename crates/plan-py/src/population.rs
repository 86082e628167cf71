//! `Population`: the genomes `Evolver.ask()` hands out, kept in Rust (so a
//! rollout plays them without conversion) and shown to Python as numpy
//! arrays, one `(population, rows, cols)` array per weight matrix.

use ene_evolve::{Chromosomes, Genome};
use ene_train::{MlpGenome, PlanGenome};
use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray3};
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

#[pymethods]
impl Population {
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
