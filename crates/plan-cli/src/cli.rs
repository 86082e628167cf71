//! The command line: subcommands and their options.

use std::path::PathBuf;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand, ValueEnum};
use ene_train::Mode;
use plan_activations::Activation;

/// PLAN: a classifier with no hidden layer and no gradient, trained by a
/// sum of activations (and optionally evolved with ENE). Models read CSV
/// files with a header row, or documents (a text column, or a folder of one
/// sub-folder of files per class).
#[derive(Parser)]
#[command(name = "plan", version, propagate_version = true)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Subcommand)]
pub(crate) enum Command {
    /// Train a model on a CSV file and save it.
    Fit(Box<FitArgs>),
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

/// What `plan fit` trains.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum GenomeArg {
    /// A PLAN model (no hidden layer), in the chosen --mode.
    Plan,
    /// An MLP evolved by ENE, with --hidden layers.
    Mlp,
}

/// The modes by their names (`cumulative`, …), parsed into [`Mode`].
fn mode_parser() -> impl TypedValueParser<Value = Mode> {
    PossibleValuesParser::new(Mode::ALL.map(Mode::name)).try_map(|s| s.parse::<Mode>())
}

/// The pool's activations by their names, parsed into [`Activation`].
fn activation_parser() -> impl TypedValueParser<Value = Activation> {
    PossibleValuesParser::new(Activation::ALL.map(Activation::name))
        .try_map(|s| s.parse::<Activation>())
}

#[derive(Args)]
pub(crate) struct FitArgs {
    /// Training data: a CSV file with a header row, or a folder of documents
    /// with one sub-folder of files per class (named by it).
    #[arg(long, value_name = "TRAIN.csv|DIR")]
    pub(crate) data: PathBuf,
    /// The column holding the class labels (of a CSV file).
    #[arg(long, value_name = "COLUMN")]
    pub(crate) target: Option<String>,
    /// Fit on documents: the column holding their text. Each becomes its
    /// TF-IDF features (scikit-learn's TfidfVectorizer), fitted by PLAN's
    /// cumulative rule; a --data folder is read as documents without it.
    #[arg(long, value_name = "COLUMN")]
    pub(crate) text: Option<String>,
    /// Documents: keep only the K features of the largest chi-squared statistic.
    #[arg(long, value_name = "K")]
    pub(crate) select: Option<usize>,
    /// Documents: drop terms found in fewer than N documents (default 1).
    #[arg(long, value_name = "N")]
    pub(crate) min_df: Option<usize>,
    /// Documents: count runs of up to N words as terms (default 1: words only).
    #[arg(long, value_name = "N")]
    pub(crate) ngrams: Option<usize>,
    /// Documents: use 1 + ln(count) instead of each term's count.
    #[arg(long)]
    pub(crate) sublinear_tf: bool,
    /// Where to write the model.
    #[arg(long, value_name = "MODEL.plan")]
    pub(crate) out: PathBuf,
    /// What to train: a PLAN model, or an MLP evolved by ENE.
    #[arg(long, value_enum, default_value = "plan")]
    pub(crate) genome: GenomeArg,
    /// How PLAN and ENE are combined (PLAN only; see docs/TRAINING.md):
    /// cumulative (the plain fit with --activations), activations (ENE
    /// evolves the activations, weights are each genome's cumulative fit),
    /// weights (ENE evolves weights and activations from a random start),
    /// weights-fit-start (the same from the cumulative fit of every activation).
    /// Default weights-fit-start; on documents, cumulative.
    #[arg(long, value_parser = mode_parser())]
    pub(crate) mode: Option<Mode>,
    /// With --genome mlp: units of each hidden layer, e.g. `--hidden 16` or `--hidden 32,16`.
    #[arg(long, value_name = "UNITS", value_delimiter = ',')]
    pub(crate) hidden: Vec<usize>,
    /// With --genome mlp: the starting activation of every hidden layer (default: random, evolved).
    #[arg(long, value_name = "ACTIVATION", value_parser = activation_parser())]
    pub(crate) hidden_activation: Option<Activation>,
    /// Genomes per generation (even; at least 26 with a fit start).
    #[arg(long, default_value_t = ene_train::FIT_START_POPULATION)]
    pub(crate) population: usize,
    /// Generations to run.
    #[arg(long, default_value_t = 100)]
    pub(crate) generations: usize,
    /// Score each generation on this stratified fraction (0, 1] of the training data.
    #[arg(long, value_name = "FRACTION")]
    pub(crate) batch_fraction: Option<f64>,
    /// The old name of --batch-fraction (it always took a fraction).
    #[arg(
        long,
        value_name = "FRACTION",
        hide = true,
        conflicts_with = "batch_fraction"
    )]
    pub(crate) batch_size: Option<f64>,
    /// Random seed.
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Potentiation of the cumulative mode, e.g. `tanh,linear` (PLAN only; default linear).
    #[arg(long, value_name = "a,b,c")]
    pub(crate) activations: Option<String>,
    /// Down-sample every class of the training data to the smallest class.
    #[arg(long)]
    pub(crate) balance: bool,
    /// Hold out this fraction of the training data to score fitness on (guards against overfitting).
    #[arg(long, value_name = "FRACTION")]
    pub(crate) validation: Option<f64>,
    /// Test data to report metrics on after training (a CSV, or a folder for documents).
    #[arg(long, value_name = "TEST.csv|DIR", conflicts_with = "test_fraction")]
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
    /// Rows to predict (CSV with a header; a target column is ignored);
    /// for a text model, a CSV with its text column or a folder of files.
    #[arg(long, value_name = "X.csv|DIR")]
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
    /// Labelled test data (CSV with a header; for a text model, a folder
    /// of one sub-folder of files per class also).
    #[arg(long, value_name = "TEST.csv|DIR")]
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
    /// With --png: write each weight's value in its cell of the heatmap.
    #[arg(long, requires = "png", conflicts_with = "image")]
    pub(crate) annotate: bool,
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
