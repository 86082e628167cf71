//! `cargo xtask compare-strategies`: the comparison of ene-compare, with
//! the native tasks run by the `ene` this xtask builds with every engine
//! it can set up (docs/ENE.md reads the result).

use std::path::PathBuf;

use ene_compare::{Cells, CompareError, CompareOptions, NativeTrainer, compare};
use ene_control::TrainLog;

use plan_setup::{EneBinary, Engine};

/// Options of `compare-strategies`.
#[derive(clap::Args)]
pub(crate) struct CompareArgs {
    /// Three seeds, a quarter of each budget and no ablations (the main
    /// strategies).
    #[arg(long)]
    quick: bool,
    /// Seeds per task and strategy (default 10, or 3 with --quick);
    /// HalfCheetah runs 5 of them at most.
    #[arg(long)]
    seeds: Option<u64>,
    /// The first seed: a comparison from a seed no earlier one reached is
    /// a fresh sample (runs are deterministic, so the same seeds give the
    /// same runs again).
    #[arg(long, default_value_t = 0)]
    first_seed: u64,
    /// Where report.md, report.json and the figures go.
    #[arg(long, default_value = "target/compare-strategies")]
    out: PathBuf,
    /// Only the tasks whose id contains this text (e.g. `pendulum`).
    #[arg(long)]
    only: Option<String>,
    /// Leave out the native tasks (MuJoCo, Box2D), as --quick does.
    #[arg(long)]
    no_native: bool,
    /// Only these strategies (ids as report.json spells them,
    /// comma-separated); ENE's default always runs, first, as the one the
    /// others are tested against.
    #[arg(long, value_delimiter = ',')]
    strategies: Vec<String>,
    /// The Python whose pip fetches MuJoCo and cmake for the native tasks
    /// (Pusher, LunarLander, HalfCheetah; not run with --quick unless
    /// --only names them).
    #[arg(long, default_value = "python3")]
    python: String,
}

pub(crate) fn compare_strategies(args: &CompareArgs) -> Result<(), String> {
    // Finished cells are kept under OUT/cells, stamped with the code they
    // came from, so a stopped comparison started again goes on from there.
    let workspace = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let cells = match plan_setup::code_fingerprint(workspace) {
        Ok(code) => Some(Cells::new(args.out.join("cells"), code)),
        Err(why) => {
            eprintln!("[compare-strategies] not resumable, every cell runs afresh: {why}");
            None
        }
    };
    let options = CompareOptions {
        quick: args.quick,
        seeds: args.seeds,
        first_seed: args.first_seed,
        only: args.only.clone(),
        no_native: args.no_native,
        strategies: args.strategies.clone(),
        cells,
    };
    let mut natives = Natives {
        python: args.python.clone(),
        built: None,
        json: args.out.join("native-run.json"),
    };
    let report = compare(&options, &mut natives, &args.out, &mut |line| {
        eprintln!("[compare-strategies] {line}");
    })
    .map_err(|e| e.to_string())?;
    for path in report.write(&args.out).map_err(|e| e.to_string())? {
        eprintln!("[compare-strategies] wrote {}", path.display());
    }
    println!("{}", report.markdown());
    Ok(())
}

/// `ene` with the native engines, built on first use.
struct Natives {
    python: String,
    built: Option<EneBinary>,
    /// Where a run's log goes before it is read back.
    json: PathBuf,
}

impl NativeTrainer for Natives {
    fn train(
        &mut self,
        engine: Engine,
        args: &[String],
    ) -> Result<Result<TrainLog, String>, CompareError> {
        if engine == Engine::Classic {
            return Err(CompareError::Run {
                what: "a native task".into(),
                reason: "a classic task runs in-process".into(),
            });
        }
        let python = &self.python;
        let mut cmd = match self
            .built
            .get_or_insert_with(|| EneBinary::build(python))
            .command(engine)
        {
            Ok(cmd) => cmd,
            Err(why) => return Ok(Err(why)),
        };
        cmd.args(args).arg("--json").arg(&self.json);
        if let Err(why) = plan_setup::succeed(&mut cmd, &args.join(" ")) {
            return Ok(Err(why));
        }
        let log =
            plan_reproduce::native::read_train_log(&self.json).map_err(|e| CompareError::Run {
                what: "a native run's log".into(),
                reason: e.to_string(),
            })?;
        let _ = std::fs::remove_file(&self.json);
        Ok(Ok(log))
    }
}
