//! Training drivers: PLAN + ENE in every mode of the paper, and ENE + MLP.

mod class_sums;
mod history;
mod memo;
mod mlp;
mod params;
mod plan;
mod plan_scoring;
mod prepared;
mod run;
mod transforms;

pub use history::{GenerationRecord, Observer, Silent, StopReason, Trained};
pub use mlp::{MlpShape, train_mlp};
pub use params::{FIT_START_POPULATION, Mode, TrainParams, TrainParamsBuilder};
pub use plan::train_plan;
