//! `reproduce-paper`: plan-reproduce's sections (the text rows, which run
//! scikit-learn in a venv, from here), the native rows through the `ene`
//! this xtask builds with every engine it can set up.

use std::path::PathBuf;

use plan_reproduce::{box2d, classification, control, mujoco, native, report};

use plan_setup::{EneBinary, Engine};

/// Options of `reproduce-paper`.
#[derive(clap::Args)]
pub(crate) struct ReproduceArgs {
    /// Fewer seeds, for CI (3 instead of the default).
    #[arg(long)]
    pub(crate) quick: bool,
    /// Where report.md and report.json go.
    #[arg(long, default_value = "target/reproduce-paper")]
    pub(crate) out: PathBuf,
    /// Seeds per experiment (default 10, or 3 with --quick).
    #[arg(long)]
    pub(crate) seeds: Option<u64>,
    /// Directory holding heart-splits/ (default: $PLAN_DATA_DIR, else the
    /// shipped fixtures/datasets/).
    #[arg(long)]
    pub(crate) data_dir: Option<PathBuf>,
    /// The Python whose pip fetches MuJoCo for the MuJoCo rows (without
    /// it they are reported as skipped).
    #[arg(long, default_value = "python3")]
    pub(crate) python: String,
    /// Skip the MuJoCo and LunarLander rows (most of a full run's time:
    /// about 47 of its 50 minutes here); they are reported as skipped.
    #[arg(long)]
    pub(crate) no_native: bool,
    /// Run only these sections (default: all), to reproduce one claim:
    /// `--only lunarlander` is its two rows and figures.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub(crate) only: Vec<Section>,
}

/// A section of `reproduce-paper`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Section {
    /// Heart disease, the fixtures, the 2-D sets and their figures.
    Classification,
    /// The classic control tasks.
    Control,
    /// HalfCheetah, Pusher and Humanoid (MuJoCo).
    Mujoco,
    /// LunarLanderContinuous (Box2D).
    Lunarlander,
    /// PLAN on text beside scikit-learn (20 Newsgroups, Reuters R8, the
    /// IMDB sentences).
    Text,
}

/// Runs the experiments (every section, or those `--only` names), prints
/// a progress line for each and the table, and writes the report files.
pub(crate) fn reproduce_paper(args: &ReproduceArgs) -> Result<(), String> {
    let seeds = args.seeds.unwrap_or(if args.quick { 3 } else { 10 });
    if seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let runs = |s: Section| args.only.is_empty() || args.only.contains(&s);
    let mut entries = if runs(Section::Classification) {
        let data_dir = plan_fixtures::data_dir(args.data_dir.as_deref());
        classification::section(&data_dir, seeds, args.quick, &args.out)?
    } else {
        Vec::new()
    };
    if runs(Section::Text) {
        entries.extend(crate::text::rows(seeds, args.quick, &args.python)?);
    }
    // The control section runs 5 seeds (3 with --quick) unless told.
    let control_seeds = args.seeds.unwrap_or(if args.quick { 3 } else { 5 });
    let mut control = if runs(Section::Control) {
        control::experiments(control_seeds, args.quick, &args.out)?
    } else {
        Vec::new()
    };
    let natives = [
        (Section::Mujoco, &mujoco::EXPERIMENTS[..], Engine::Mujoco),
        (Section::Lunarlander, &box2d::EXPERIMENTS[..], Engine::Box2d),
    ];
    let any_native = natives.iter().any(|(s, ..)| runs(*s));
    let ene = (any_native && !args.no_native).then(|| EneBinary::build(&args.python));
    for (section, experiments, engine) in natives {
        if runs(section) {
            let budget = (control_seeds, args.quick);
            let binary = ene
                .as_ref()
                .ok_or_else(|| "--no-native was given".to_owned())
                .and_then(|b| b.with(engine));
            let rows = native::run_or_skip(experiments, binary, budget, &args.out)?;
            control.extend(rows);
        }
    }
    print!("{}", report::markdown(&entries));
    print!("\n{}", report::control_markdown(&control));
    report::write(&args.out, &entries, &control)?;
    eprintln!(
        "[reproduce-paper] wrote {}/report.md and report.json",
        args.out.display()
    );
    Ok(())
}
