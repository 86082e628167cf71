//! `ene play`: the episode of a saved policy as an animated GIF that
//! decodes to its frames, and as a filmstrip; LunarLander and HalfCheetah
//! too where this build has their engines.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{ene, temp};

use std::path::Path;

/// The frames of the GIF at `path`, each checked to be `width` wide.
fn frames(path: &Path, width: u16) -> usize {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    assert_eq!(decoder.width(), width);
    let mut n = 0;
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        assert_eq!(frame.width, width);
        n += 1;
    }
    n
}

/// Trains `env` briefly into a run directory, plays its policy, and
/// checks the GIF decodes to one frame every `every` steps (and the last).
fn trains_and_plays(env: &str, train: &[&str]) {
    let dir = temp(env);
    let out = dir.to_str().unwrap();
    let mut args = vec!["train", "--env", env, "--out", out, "--quiet"];
    args.extend(train);
    let o = ene(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let policy = dir.join("policy.enepolicy");
    let (gif, png) = (dir.join("play.gif"), dir.join("strip.png"));
    let o = ene(&[
        "play",
        policy.to_str().unwrap(),
        "--gif",
        gif.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--every",
        "5",
        "--width",
        "240",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    // "ENV from seed S: return R in N steps, F frames drawn"
    let steps: usize = err
        .split(" steps")
        .next()
        .and_then(|s| s.rsplit(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{err}"));
    let expected = 1 + steps / 5 + usize::from(!steps.is_multiple_of(5));
    assert_eq!(frames(&gif, 240), expected, "{err}");
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_cartpole_episode_is_a_gif_of_its_frames() {
    trains_and_plays(
        "CartPole-v1",
        &[
            "--population",
            "10",
            "--generations",
            "3",
            "--held-out",
            "2",
        ],
    );
}

#[test]
fn play_needs_something_to_draw_and_a_policy() {
    let o = ene(&["play", "missing.ene"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("--gif"), "{err}");
    let o = ene(&["play", "missing.ene", "--gif", "x.gif"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("missing.ene"), "{err}");
    assert!(!Path::new("x.gif").exists());
}

#[cfg(feature = "box2d")]
#[test]
fn a_lunarlander_episode_is_a_gif_of_its_frames() {
    trains_and_plays(
        "LunarLanderContinuous-v3",
        &[
            "--population",
            "10",
            "--generations",
            "2",
            "--held-out",
            "1",
        ],
    );
}

#[cfg(feature = "mujoco")]
#[test]
fn a_halfcheetah_episode_is_a_gif_of_its_frames() {
    trains_and_plays(
        "HalfCheetah-v5",
        &["--population", "4", "--generations", "1", "--held-out", "1"],
    );
}
