//! `ene`: train, evaluate and inspect ENE control policies. A thin layer
//! over the `ene_cli` library: parse, run one command, print its result
//! or one error line.

use std::process::ExitCode;

use clap::Parser;
use ene_cli::CliError;
use ene_cli::cli::{Cli, Command};
use ene_cli::commands::{self, pretty};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ene: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<(), CliError> {
    let threads = cli.threads.unwrap_or_else(rayon::current_num_threads);
    if let Some(n) = cli.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| CliError::Invalid {
                name: "--threads",
                reason: e.to_string(),
            })?;
    }
    match &cli.command {
        Command::Train(cmd) => {
            let outcome = commands::train(cmd)?;
            if !cmd.quiet {
                let kept = cmd
                    .out
                    .as_ref()
                    .map(|d| format!(", kept in {}", d.join("policy.enepolicy").display()));
                eprintln!(
                    "best: seed {}, held-out return {:.1}{}",
                    outcome.best_seed,
                    outcome.best_held_out,
                    kept.unwrap_or_default()
                );
            }
        }
        Command::Resume(cmd) => {
            let outcome = commands::resume(&cmd.dir, cmd.quiet)?;
            if !cmd.quiet {
                eprintln!(
                    "best: seed {}, held-out return {:.1}, kept in {}",
                    outcome.best_seed,
                    outcome.best_held_out,
                    cmd.dir.join("policy.enepolicy").display()
                );
            }
        }
        Command::Play(cmd) => {
            let p = commands::play(cmd)?;
            eprintln!(
                "{} from seed {}: return {:.1} in {} steps, {} frames drawn",
                p.env, p.seed, p.total_return, p.steps, p.frames
            );
        }
        Command::Evaluate(cmd) => {
            let e = commands::evaluate(cmd)?;
            if cmd.json {
                print_json(&e)?;
            } else {
                let r = &e.returns;
                println!(
                    "{}: mean return {:.2} ± {:.2} (95 % interval) over {} episodes from seed {}",
                    e.env, r.mean, r.half_width, e.episodes, e.first_seed
                );
                println!(
                    "std {:.2}, min {:.2}, max {:.2}, mean length {:.1} steps",
                    r.std, e.min, e.max, e.mean_length
                );
            }
        }
        Command::Envs(cmd) => {
            let envs = commands::envs();
            if cmd.json {
                print_json(&envs)?;
            } else {
                println!("| task | engine | observation | actions | here |");
                println!("|---|---|---|---|---|");
                for e in &envs {
                    println!(
                        "| {} | {} | {} | {} | {} |",
                        e.id,
                        e.engine,
                        e.observation_dim.map_or("—".into(), |d| d.to_string()),
                        e.actions.as_deref().unwrap_or("—"),
                        e.unavailable
                            .as_deref()
                            .map_or("yes".into(), |w| format!("no: {w}")),
                    );
                }
            }
        }
        Command::Inspect(cmd) => {
            let i = commands::inspect(&cmd.policy)?;
            if cmd.json {
                print_json(&i)?;
            } else {
                println!(
                    "{}: a {} policy for {}",
                    cmd.policy.display(),
                    i.policy.to_uppercase(),
                    i.env
                );
                println!(
                    "observation: {} values; actions: {}",
                    i.observation_dim, i.actions
                );
                let layers: Vec<String> =
                    i.layers.iter().map(|(r, c)| format!("{r}×{c}")).collect();
                println!(
                    "layers: {}; activations: {}",
                    layers.join(", "),
                    i.activations.join(" + ")
                );
                println!(
                    "observations {}; actions by {}",
                    if i.normalizes {
                        "normalised with the statistics it keeps"
                    } else {
                        "raw"
                    },
                    i.action_map
                );
                let t = &i.training;
                println!(
                    "trained with {} (seed {}): {} generations, {} steps, best training return {:.1}{}",
                    t.strategy,
                    t.seed,
                    t.generations,
                    t.env_steps,
                    t.best_return,
                    t.held_out_return
                        .map(|h| format!(", held-out return {h:.1}"))
                        .unwrap_or_default()
                );
            }
        }
        Command::Bench(cmd) => println!("{}", commands::bench(cmd, threads)?),
        Command::StartStates(cmd) => commands::start_states(cmd)?,
    }
    Ok(())
}

fn print_json(value: &impl serde::Serialize) -> Result<(), CliError> {
    println!("{}", String::from_utf8_lossy(&pretty(value)?));
    Ok(())
}
