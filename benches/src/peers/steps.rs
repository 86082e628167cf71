//! What the native-task parts of `bench-peers` share (MuJoCo's and
//! LunarLander's): steps per second of gymnasium's `env.step` against
//! ours on one thread and two, alternating, and the table of them.

use std::process::Command;

use serde::Serialize;

use plan_experiments::stats::median;

#[derive(Debug, Serialize)]
pub struct StepsRow {
    env: String,
    gymnasium: f64,
    ours_one_thread: f64,
    ours_two_threads: f64,
    /// Ours on one thread over gymnasium.
    ratio: f64,
    /// Ours on two threads over one.
    scaling: f64,
}

/// Measures steps per second of `env`: gymnasium's (the number
/// `gym()` prints) and ours on 1 and 2 threads (`ours(threads)`),
/// alternating, `rounds` times; medians.
pub fn steps_row(
    env: &str,
    rounds: usize,
    gym: impl Fn() -> Command,
    ours: impl Fn(usize) -> Command,
) -> Result<StepsRow, String> {
    let (mut g, mut one, mut two) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds {
        g.push(number(&mut gym())?);
        one.push(number(&mut ours(1))?);
        two.push(number(&mut ours(2))?);
    }
    let [g, one, two] = [g, one, two].map(|v| median(v).unwrap_or(f64::NAN));
    Ok(StepsRow {
        env: env.into(),
        gymnasium: g,
        ours_one_thread: one,
        ours_two_threads: two,
        ratio: one / g,
        scaling: two / one,
    })
}

/// Prints a steps-per-second table.
pub fn print_steps(steps: &[StepsRow]) {
    println!(
        "\n| task | gymnasium steps/s | ours, 1 thread | ours, 2 threads | 1 thread / gymnasium | 2 threads / 1 |\n|---|---|---|---|---|---|"
    );
    for r in steps {
        println!(
            "| {} | {:.0} | {:.0} | {:.0} | {:.2}× | {:.2}× |",
            r.env, r.gymnasium, r.ours_one_thread, r.ours_two_threads, r.ratio, r.scaling
        );
    }
}

/// Runs `cmd` and parses the number it prints.
pub fn number(cmd: &mut Command) -> Result<f64, String> {
    let out = cmd.output().map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout);
    text.trim()
        .parse()
        .map_err(|_| format!("{cmd:?} printed {text:?} ({})", out.status))
}
