//! `ene train`'s flags: what they make of a run.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use clap::Parser;
use ene_classic::CartPole;
use ene_cli::{SearchKind, TEST_START, TrainArgs, Verbosity};
use ene_control::{ControlError, RunLog};
use ene_env::Environment;
use ene_evolve::Deviations;

#[derive(Parser)]
struct Flags {
    #[command(flatten)]
    train: TrainArgs,
}

fn args(extra: &[&str]) -> TrainArgs {
    let base = "train --population 10 --generations 3 --held-out 3".split(' ');
    Flags::parse_from(base.chain(extra.iter().copied())).train
}

/// The evolver parameters a run of these flags uses.
fn evolver(extra: &[&str]) -> ene_evolve::EvolverParams {
    args(extra)
        .params(0, Default::default())
        .unwrap()
        .evolver()
        .clone()
}

#[test]
fn the_test_return_is_the_best_controllers_mean_on_fresh_seeds() {
    let env = CartPole::new();
    let args = args(&["--test", "4"]);
    let trained = args
        .train_all(&env, Default::default(), Verbosity::Quiet)
        .unwrap();
    let seeds: Vec<u64> = args.test_seeds().collect();
    assert_eq!(seeds, (TEST_START..TEST_START + 4).collect::<Vec<_>>());
    assert!(seeds.iter().all(|s| !args.held_out_seeds().contains(s)));
    let ene_control::SavedPolicy::Plan(best) = &trained[0].policy else {
        panic!("a PLAN run")
    };
    let each: f64 = seeds
        .iter()
        .map(|&s| best.evaluate(&env, &[s]).unwrap())
        .sum();
    assert_eq!(trained[0].log.test_return, Some(each / 4.0));
    let log = args.log("CartPole-v1", env.name(), vec![trained[0].log.clone()]);
    assert_eq!(log.test, 4);
}

#[test]
fn without_a_test_the_log_has_no_test_return_and_reads_as_before() {
    let env = CartPole::new();
    let trained = args(&[])
        .train_all(&env, Default::default(), Verbosity::Quiet)
        .unwrap();
    let log = &trained[0].log;
    assert_eq!(log.test_return, None);
    let json = serde_json::to_string(log).unwrap();
    assert!(!json.contains("test_return"), "{json}");
    // A log written before the field existed still reads.
    let read: RunLog = serde_json::from_str(&json).unwrap();
    assert_eq!(&read, log);
}

#[test]
fn without_switches_off_the_numbered_deviations_of_the_strategy() {
    let deviations = |extra: &[&str]| {
        let p = args(extra).params(0, Default::default())?;
        Ok::<_, ControlError>(p.evolver().deviations())
    };
    assert_eq!(deviations(&[]).unwrap(), Deviations::OURS);
    let ablated = Deviations {
        scaled_blocks: false,
        full_range_cuts: false,
        ..Deviations::OURS
    };
    assert_eq!(deviations(&["--without", "7,15"]).unwrap(), ablated);
    let reference = deviations(&["--strategy", "ene-reference"]).unwrap();
    assert_eq!(reference, Deviations::REFERENCE);
    let plus_10 = deviations(&["--strategy", "ene-reference", "--with", "10"]).unwrap();
    let expected = Deviations {
        mutate_copies: true,
        ..Deviations::REFERENCE
    };
    assert_eq!(plus_10, expected);
    let err = deviations(&["--without", "9"]).unwrap_err().to_string();
    assert!(err.contains("#9 is not a switchable deviation"), "{err}");
}

#[test]
fn minutes_are_sixty_seconds_and_a_negative_budget_is_an_error() {
    let p = args(&["--minutes", "0.5"])
        .params(0, Default::default())
        .unwrap();
    assert_eq!(p.time_limit(), Some(std::time::Duration::from_secs(30)));
    let err = args(&["--seconds=-1"])
        .params(0, Default::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("invalid parameter seconds"), "{err}");
}

#[test]
fn a_time_or_step_budget_lifts_the_default_generation_budget() {
    let generations = |flags: &str| {
        let mut argv = vec!["train"];
        argv.extend(flags.split_whitespace());
        let args = Flags::parse_from(argv).train;
        args.params(0, Default::default()).unwrap().generations()
    };
    assert_eq!(generations(""), ene_cli::DEFAULT_GENERATIONS);
    assert_eq!(generations("--target 400"), ene_cli::DEFAULT_GENERATIONS);
    assert_eq!(generations("--minutes 5"), usize::MAX);
    assert_eq!(generations("--steps 1000"), usize::MAX);
    assert_eq!(generations("--seconds 9 --generations 7"), 7);
}

#[test]
fn enes_default_is_the_recombine_preset_and_flags_override_it() {
    let ours = evolver(&[]);
    let spelled = evolver(&[
        "--strategy",
        "ene-paper",
        "--ranks",
        "--sigma",
        "0.5",
        "--fixed-sigma",
        "--bad-mutation-prob",
        "0",
        "--recombine",
        "0.5",
        "--mirrored",
        "--min-step",
        "0.1",
        "--max-activations",
        "25",
    ]);
    assert_eq!(ours, spelled);
    // Its name from before it was the default still runs it.
    assert_eq!(evolver(&["--strategy", "ene-recombine"]), ours);
    // The paper's ENE is one switch away.
    let paper = evolver(&["--strategy", "ene-paper"]);
    assert_ne!(paper, ours);
    assert_eq!(paper.recombination(), ene_evolve::Recombination::Pairs);
    assert_eq!(paper.weight_mutation(), ene_evolve::WeightMutation::Redraw);
    let smaller = evolver(&["--recombine", "0.2"]);
    assert_eq!(
        smaller.recombination(),
        ene_evolve::Recombination::Weighted { sigma: 0.2 }
    );
    assert_eq!(smaller.fitness_shaping(), ours.fitness_shaping());
    // Mirrored steps: part of the default, a switch on any weighted
    // recombination, refused where there is none to mirror.
    assert!(ours.mirrored_steps());
    assert!(evolver(&["--mirrored"]).mirrored_steps());
    let unmirrored = evolver(&["--mirrored", "false"]);
    assert!(!unmirrored.mirrored_steps());
    assert_eq!(
        unmirrored,
        ours.to_builder().mirrored_steps(false).build().unwrap()
    );
    let paper = |extra: &[&str]| {
        let mut a = vec!["--strategy", "ene-paper", "--mirrored"];
        a.extend_from_slice(extra);
        args(&a)
            .params(0, Default::default())
            .map(|p| p.evolver().mirrored_steps())
    };
    assert!(paper(&["--recombine", "0.5"]).unwrap());
    // Pairwise selection (#20): off in the default, on with the flag,
    // refused without mirrored pairs, and off when they are turned off.
    assert!(!ours.pairwise_selection());
    assert!(evolver(&["--pairwise"]).pairwise_selection());
    assert!(!evolver(&["--mirrored", "false"]).pairwise_selection());
    let unpaired = args(&["--mirrored", "false", "--pairwise"])
        .params(0, Default::default())
        .unwrap_err()
        .to_string();
    assert!(unpaired.contains("pairwise_selection"), "{unpaired}");
    let refused = paper(&[]).unwrap_err().to_string();
    assert!(refused.contains("mirrored_steps"), "{refused}");
}

#[test]
fn a_run_directory_of_an_earlier_build_names_its_strategy_as_it_meant_it() {
    let kind = |name: &str| serde_json::from_str::<SearchKind>(&format!("\"{name}\"")).unwrap();
    assert_eq!(kind("Ene"), SearchKind::EnePaper);
    assert_eq!(kind("EneRecombine"), SearchKind::Ene);
    assert_eq!(kind("EneReference"), SearchKind::EneReference);
    assert_eq!(kind("ene"), SearchKind::Ene);
    assert_eq!(
        serde_json::to_string(&SearchKind::EnePaper).unwrap(),
        "\"ene-paper\""
    );
}

#[test]
fn a_run_directory_of_an_earlier_build_resumes_unmirrored_as_it_ran() {
    let written = serde_json::to_value(args(&[])).unwrap();
    let mirrored = |edit: &dyn Fn(&mut serde_json::Map<String, serde_json::Value>)| {
        let mut json = written.clone();
        edit(json.as_object_mut().unwrap());
        let read: TrainArgs = serde_json::from_value(json).unwrap();
        read.params(0, Default::default())
            .unwrap()
            .evolver()
            .mirrored_steps()
    };
    // Written by this build: the default's mirrored steps.
    assert!(mirrored(&|_| {}));
    // Written before the flag existed, or before mirrored steps were
    // the default: the runs had none.
    assert!(!mirrored(&|m| {
        m.remove("mirrored");
    }));
    assert!(!mirrored(&|m| {
        m.insert("mirrored".into(), false.into());
    }));
    assert!(mirrored(&|m| {
        m.insert("mirrored".into(), true.into());
    }));
}

#[test]
fn the_step_floor_and_the_potentiation_bound_are_flags_and_older_runs_resume_without_them() {
    // As the flags' help says: the default's floor and bound, and the
    // paper's ENE's none.
    let ours = evolver(&[]);
    assert_eq!(
        (ours.min_step_scale(), ours.max_activations()),
        (0.1, Some(25))
    );
    let paper = evolver(&["--strategy", "ene-paper"]);
    assert_eq!(
        (paper.min_step_scale(), paper.max_activations()),
        (1e-3, None)
    );
    assert_eq!(evolver(&["--min-step", "0.2"]).min_step_scale(), 0.2);
    assert_eq!(
        evolver(&["--max-activations", "9"]).max_activations(),
        Some(9)
    );
    assert_eq!(evolver(&["--max-activations", "0"]).max_activations(), None);
    let refused = args(&["--min-step", "0"])
        .params(0, Default::default())
        .unwrap_err()
        .to_string();
    assert!(refused.contains("min_step_scale"), "{refused}");
    // A command.json from before the flags: the floor and the unbounded
    // potentiations those builds ran with, whatever the default now is.
    let mut json = serde_json::to_value(args(&[])).unwrap();
    let fields = json.as_object_mut().unwrap();
    fields.remove("min_step");
    fields.remove("max_activations");
    let read: TrainArgs = serde_json::from_value(json).unwrap();
    let older = read.params(0, Default::default()).unwrap();
    assert_eq!(older.evolver().min_step_scale(), 1e-3);
    assert_eq!(older.evolver().max_activations(), None);
}
