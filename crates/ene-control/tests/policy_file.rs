//! Policy files: a trained controller saves, loads and replays to the same
//! returns; the golden files of every format version load; a damaged,
//! foreign or newer file is a typed error and never a policy; a policy
//! refuses a task it does not fit.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};

use ene_classic::{Acrobot, CartPole, Pendulum};
use ene_control::{
    ActionMap, ControlError, ControlParams, Controller, ObsFeatures, ObsNormalizer,
    POLICY_FORMAT_VERSION, PolicyFile, PolicyFileError, PolicyTraining, SavedPolicy, train_control,
    train_control_mlp,
};
use ene_train::{MlpGenome, PlanGenome, Silent};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use proptest::prelude::*;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("ene-policy-files-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn held_out() -> Vec<u64> {
    (1000..1010).collect()
}

/// A policy file of a short CartPole run.
fn cartpole_file() -> PolicyFile {
    let params = ControlParams::builder()
        .population(10)
        .generations(4)
        .seed(5)
        .held_out(held_out())
        .build()
        .unwrap();
    let r = train_control(&CartPole::new(), &params, &mut Silent).unwrap();
    let training = PolicyTraining {
        strategy: "ene".into(),
        seed: 5,
        generations: r.history.len(),
        env_steps: r.env_steps.last().copied().unwrap_or(0),
        best_return: r.best_return,
        held_out_return: r.best_held_out(),
    };
    PolicyFile::new(SavedPolicy::Plan(r.best), &CartPole::new(), training).unwrap()
}

#[test]
fn a_trained_controller_saves_loads_and_replays_to_the_same_returns() {
    let file = cartpole_file();
    let path = dir().join("cartpole.enepolicy");
    file.save(&path).unwrap();
    let loaded = PolicyFile::load(&path).unwrap();
    assert_eq!(loaded, file);
    let judged = file.training.held_out_return.unwrap();
    assert_eq!(
        loaded.evaluate(&CartPole::new(), &held_out()).unwrap(),
        judged
    );

    // An MLP with its observation normaliser, on a continuous task.
    let params = ControlParams::builder()
        .population(10)
        .generations(3)
        .seed(2)
        .held_out(held_out())
        .build()
        .unwrap();
    let env = Pendulum::new();
    let r = train_control_mlp(&env, &[8], Some(Activation::Tanh), &params, &mut Silent).unwrap();
    // With a normaliser whatever generation won (the first has none).
    let best = Controller {
        normalizer: Some(ObsNormalizer::new(vec![0.1, -0.2, 0.5], vec![0.7, 0.8, 3.0]).unwrap()),
        ..r.best
    };
    let expected = best.evaluate(&env, &held_out()).unwrap();
    let file = PolicyFile::new(SavedPolicy::Mlp(best), &env, PolicyTraining::default()).unwrap();
    let path = dir().join("pendulum.enepolicy");
    file.save(&path).unwrap();
    let loaded = PolicyFile::load(&path).unwrap();
    assert_eq!(loaded, file);
    assert_eq!(loaded.evaluate(&env, &held_out()).unwrap(), expected);
}

#[test]
fn a_policy_refuses_a_task_it_does_not_fit() {
    let file = cartpole_file();
    let err = file.check_task(&Acrobot::new()).unwrap_err();
    assert_eq!(
        (err.trained.as_str(), err.task.as_str()),
        ("CartPole-v1", "Acrobot-v1")
    );
    assert_eq!(
        err.to_string(),
        "the policy was trained for CartPole-v1 and does not fit Acrobot-v1: another task"
    );
    assert_eq!(
        file.evaluate(&Acrobot::new(), &[0]),
        Err(ControlError::WrongTask(err))
    );
    // A controller saved for a task it does not fit.
    let SavedPolicy::Plan(c) = file.policy else {
        panic!("a PLAN policy")
    };
    let err = PolicyFile::new(
        SavedPolicy::Plan(c),
        &Pendulum::new(),
        PolicyTraining::default(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("Pendulum-v1"), "{err}");
}

#[test]
fn a_damaged_file_is_an_error_never_a_policy() {
    let bytes = cartpole_file().to_bytes().unwrap();
    let path = Path::new("p.enepolicy");
    for i in 0..bytes.len() {
        let mut flipped = bytes.clone();
        flipped[i] ^= 1 << (i % 8);
        assert!(
            PolicyFile::from_bytes(&flipped, path).is_err(),
            "a flipped bit at byte {i} gave a policy"
        );
    }
    for n in [0, 1, 8, 23, 24, bytes.len() - 1] {
        assert!(
            PolicyFile::from_bytes(&bytes[..n], path).is_err(),
            "{n} bytes"
        );
    }
    let mut padded = bytes.clone();
    padded.push(0);
    assert!(matches!(
        PolicyFile::from_bytes(&padded, path),
        Err(PolicyFileError::Damaged { .. })
    ));
    // A model file is not a policy file.
    let mut model = b"PLANMODL".to_vec();
    model.extend_from_slice(&bytes[8..]);
    assert!(matches!(
        PolicyFile::from_bytes(&model, path),
        Err(PolicyFileError::NotAPolicy(_))
    ));
}

#[test]
fn a_newer_version_is_refused_with_a_clear_message() {
    let bytes = cartpole_file().to_bytes().unwrap();
    let newer = plan_io::frame::frame(
        ene_control::POLICY_MAGIC,
        POLICY_FORMAT_VERSION + 1,
        0,
        &bytes[plan_io::frame::HEADER_LEN..],
    );
    let err = PolicyFile::from_bytes(&newer, Path::new("new.enepolicy")).unwrap_err();
    assert!(
        matches!(err, PolicyFileError::NewerVersion { found, supported: POLICY_FORMAT_VERSION, .. } if found == POLICY_FORMAT_VERSION + 1),
        "{err}"
    );
    assert!(
        err.to_string().contains("written by a newer version"),
        "{err}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PLAN_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(512),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Random bytes, and valid frames around random bodies, decode to an
    /// error without a panic and never to a policy (a frame's checksum is
    /// right, so the body's decoding and checks are what is fuzzed).
    #[test]
    fn fuzzed_files_give_no_panic_and_no_policy(
        body in proptest::collection::vec(any::<u8>(), 0..600),
        kind in 0u8..3,
    ) {
        let path = Path::new("fuzz.enepolicy");
        prop_assert!(PolicyFile::from_bytes(&body, path).is_err());
        let framed = plan_io::frame::frame(ene_control::POLICY_MAGIC, 1, kind, &body);
        prop_assert!(PolicyFile::from_bytes(&framed, path).is_err());
    }

    /// A golden file's body with bytes overwritten, framed with a right
    /// checksum, goes through every check of the decoder: it gives no
    /// panic, and whatever loads is a policy that saves and loads back to
    /// itself (a changed weight is still a policy).
    #[test]
    fn mutated_bodies_give_no_panic_and_only_whole_policies(
        which in 0usize..2,
        edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..6),
    ) {
        let (_, golden) = &golden_policies()[which];
        let bytes = golden.to_bytes().unwrap();
        let frame = plan_io::frame::unframe(&bytes, ene_control::POLICY_MAGIC, POLICY_FORMAT_VERSION).unwrap();
        let mut body = frame.body.to_vec();
        for (at, value) in edits {
            let i = at.index(body.len());
            body[i] = value;
        }
        let framed = plan_io::frame::frame(ene_control::POLICY_MAGIC, frame.version, frame.kind, &body);
        let path = Path::new("fuzz.enepolicy");
        if let Ok(policy) = PolicyFile::from_bytes(&framed, path) {
            let again = PolicyFile::from_bytes(&policy.to_bytes().unwrap(), path).unwrap();
            prop_assert_eq!(again, policy);
        }
    }
}

/// Each byte of a golden body flipped in turn, behind a right checksum:
/// some flips give another whole policy (a weight's low bits), others a
/// typed error (a length, a tag, a shape), and every policy that loads
/// saves and loads back to itself; no flip panics.
#[test]
fn a_flipped_body_byte_gives_a_whole_policy_or_an_error() {
    for (name, golden) in golden_policies() {
        let bytes = golden.to_bytes().unwrap();
        let frame =
            plan_io::frame::unframe(&bytes, ene_control::POLICY_MAGIC, POLICY_FORMAT_VERSION)
                .unwrap();
        let (mut loaded, mut refused) = (0, 0);
        for i in 0..frame.body.len() {
            let mut body = frame.body.to_vec();
            body[i] ^= 0x01;
            let framed =
                plan_io::frame::frame(ene_control::POLICY_MAGIC, frame.version, frame.kind, &body);
            match PolicyFile::from_bytes(&framed, Path::new("flip.enepolicy")) {
                Ok(policy) => {
                    let again =
                        PolicyFile::from_bytes(&policy.to_bytes().unwrap(), Path::new("again"))
                            .unwrap();
                    assert_eq!(again, policy, "{name}, byte {i}");
                    loaded += 1;
                }
                Err(_) => refused += 1,
            }
        }
        assert!(
            loaded > 0 && refused > 0,
            "{name}: {loaded} loaded, {refused} refused"
        );
    }
}

/// The policies of the golden files: fixed weights, every field set.
fn golden_policies() -> Vec<(&'static str, PolicyFile)> {
    let plan = Controller {
        genome: PlanGenome::new(
            Matrix::new(2, 4, vec![0.5, -1.0, 2.0, 0.25, -0.5, 1.0, -2.0, 0.75]).unwrap(),
            &"linear+tanh".parse::<Potentiation>().unwrap(),
        ),
        normalizer: None,
        features: ObsFeatures::Raw,
        action_map: ActionMap::Tanh,
    };
    let mlp = Controller {
        genome: MlpGenome::new(
            vec![
                Matrix::new(2, 3, vec![0.1, -0.2, 0.3, 0.4, -0.5, 0.6]).unwrap(),
                Matrix::new(1, 2, vec![1.5, -1.5]).unwrap(),
            ],
            vec![Activation::Tanh],
        )
        .unwrap(),
        normalizer: Some(ObsNormalizer::new(vec![0.0, 0.5, -1.0], vec![1.0, 0.5, 2.0]).unwrap()),
        features: ObsFeatures::Raw,
        action_map: ActionMap::MaxAbs,
    };
    let training = |strategy: &str| PolicyTraining {
        strategy: strategy.into(),
        seed: 7,
        generations: 12,
        env_steps: 34_567,
        best_return: 123.5,
        held_out_return: Some(98.25),
    };
    vec![
        (
            "v1-cartpole-plan.enepolicy",
            PolicyFile::new(SavedPolicy::Plan(plan), &CartPole::new(), training("ene")).unwrap(),
        ),
        (
            "v1-pendulum-mlp.enepolicy",
            PolicyFile::new(SavedPolicy::Mlp(mlp), &Pendulum::new(), training("cmaes")).unwrap(),
        ),
    ]
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/policy-files")
}

#[test]
fn golden_files_of_every_version_load() {
    for (name, expected) in golden_policies() {
        let loaded = PolicyFile::load(&golden_dir().join(name)).unwrap();
        assert_eq!(loaded, expected, "{name}");
    }
}

/// Writes the golden files of the current version: run once per new
/// format version (`cargo test -p ene-control --test policy_file --
/// --ignored write_golden`), then never again for that version.
#[test]
#[ignore = "writes fixtures/policy-files/: run once when a format version is added"]
fn write_golden_policy_files() {
    std::fs::create_dir_all(golden_dir()).unwrap();
    for (name, file) in golden_policies() {
        file.save(&golden_dir().join(name)).unwrap();
    }
}
