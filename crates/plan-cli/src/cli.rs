//! The command line: subcommands and their options.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// PLAN: a classifier with no hidden layer and no gradient, trained by a
/// sum of activations (and optionally evolved with ENE). Models read CSV
/// files with a header row.
#[derive(Parser)]
#[command(name = "plan", version, propagate_version = true)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Subcommand)]
pub(crate) enum Command {
    /// Train a model on a CSV file and save it.
    Fit(FitArgs),
    /// Predict the class of every row of a CSV file.
    Predict(PredictArgs),
    /// Accuracy, per-class precision/recall/F1 and the confusion matrix on a labelled CSV file.
    Evaluate(EvaluateArgs),
    /// Show what a model learned: each class's strongest features, as text and pictures.
    Explain(ExplainArgs),
    /// The estimated input of a class, in the data's own units.
    Reverse(ReverseArgs),
    /// What a model file holds: kind, shape, potentiation, labels, features, training.
    Inspect(InspectArgs),
}

/// Training modes (see docs/TRAINING.md).
#[derive(Clone, Copy, ValueEnum)]
pub(crate) enum ModeArg {
    /// The plain cumulative fit with --activations (no evolution).
    Cumulative,
    /// ENE evolves the activations; the weights are each genome's cumulative fit.
    Activations,
    /// ENE evolves weights and activations from a random start.
    Weights,
    /// ENE evolves weights and activations from the cumulative fit of every activation.
    WeightsFitStart,
}

#[derive(Args)]
pub(crate) struct FitArgs {
    /// Training data (CSV with a header row).
    #[arg(long, value_name = "TRAIN.csv")]
    pub(crate) data: PathBuf,
    /// The column holding the class labels.
    #[arg(long, value_name = "COLUMN")]
    pub(crate) target: String,
    /// Where to write the model.
    #[arg(long, value_name = "MODEL.plan")]
    pub(crate) out: PathBuf,
    /// How PLAN and ENE are combined.
    #[arg(long, value_enum, default_value = "weights-fit-start")]
    pub(crate) mode: ModeArg,
    /// Genomes per generation (even; at least 26 with a fit start).
    #[arg(long, default_value_t = ene_evolve::FIT_START_POPULATION)]
    pub(crate) population: usize,
    /// Generations to run.
    #[arg(long, default_value_t = 100)]
    pub(crate) generations: usize,
    /// Score each generation on this stratified fraction (0, 1] of the training data.
    #[arg(long, value_name = "FRACTION")]
    pub(crate) batch_size: Option<f64>,
    /// Random seed.
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Potentiation of the cumulative mode, e.g. `tanh,linear`.
    #[arg(long, value_name = "a,b,c", default_value = "linear")]
    pub(crate) activations: String,
    /// Down-sample every class of the training data to the smallest class.
    #[arg(long)]
    pub(crate) balance: bool,
    /// Hold out this fraction of the training data to score fitness on (guards against overfitting).
    #[arg(long, value_name = "FRACTION")]
    pub(crate) validation: Option<f64>,
    /// Test data to report metrics on after training.
    #[arg(long, value_name = "TEST.csv", conflicts_with = "test_fraction")]
    pub(crate) test: Option<PathBuf>,
    /// Hold out this stratified fraction of --data as test data.
    #[arg(long, value_name = "F")]
    pub(crate) test_fraction: Option<f64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub(crate) threads: Option<usize>,
    /// Print nothing but errors.
    #[arg(long)]
    pub(crate) quiet: bool,
}

#[derive(Args)]
pub(crate) struct PredictArgs {
    /// The model.
    #[arg(long, value_name = "MODEL.plan")]
    pub(crate) model: PathBuf,
    /// Rows to predict (CSV with a header; a target column is ignored).
    #[arg(long, value_name = "X.csv")]
    pub(crate) data: PathBuf,
    /// Write predictions here instead of stdout.
    #[arg(long, value_name = "PRED.csv")]
    pub(crate) out: Option<PathBuf>,
}

#[derive(Args)]
pub(crate) struct EvaluateArgs {
    /// The model.
    #[arg(long, value_name = "MODEL.plan")]
    pub(crate) model: PathBuf,
    /// Labelled test data (CSV with a header).
    #[arg(long, value_name = "TEST.csv")]
    pub(crate) data: PathBuf,
    /// The column holding the class labels (default: the one the model was trained with).
    #[arg(long, value_name = "COLUMN")]
    pub(crate) target: Option<String>,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args)]
pub(crate) struct ExplainArgs {
    /// The model.
    #[arg(long, value_name = "MODEL.plan")]
    pub(crate) model: PathBuf,
    /// Features to list per class.
    #[arg(long, default_value_t = 5)]
    pub(crate) top: usize,
    /// Draw the weights as a heatmap (classes × features) into this PNG.
    #[arg(long, value_name = "FILE.png")]
    pub(crate) png: Option<PathBuf>,
    /// With --png: draw each class's weights as a W×H image instead (e.g. 8x8 for digits).
    #[arg(long, value_name = "WxH", requires = "png")]
    pub(crate) image: Option<String>,
}

#[derive(Args)]
pub(crate) struct ReverseArgs {
    /// The model.
    #[arg(long, value_name = "MODEL.plan")]
    pub(crate) model: PathBuf,
    /// The class label, as in the training data.
    #[arg(long, value_name = "LABEL")]
    pub(crate) class: String,
}

#[derive(Args)]
pub(crate) struct InspectArgs {
    /// The model file.
    pub(crate) model: PathBuf,
    /// Print JSON.
    #[arg(long)]
    pub(crate) json: bool,
}
