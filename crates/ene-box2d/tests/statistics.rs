//! A fixed policy's mean return over 200 seeds is gymnasium's, within the
//! 95 % confidence interval of gymnasium's mean (fixtures/golden/
//! lunarlander/returns.json: the golden files' linear controller, closed
//! loop, seeds 1000–1199).
#![cfg(feature = "box2d")]
#![allow(clippy::panic, clippy::unwrap_used)]

mod common;

use ene_box2d::LunarLander;
use ene_env::{Action, Environment};

#[test]
fn the_controllers_mean_return_is_gymnasiums() {
    let g = common::golden("returns");
    let controller = common::Controller::from_golden(&g);
    let seeds: Vec<u64> = g["seeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_u64().unwrap())
        .collect();
    let theirs = common::floats(&g["returns"]);
    assert_eq!(seeds.len(), 200);
    let mut env = LunarLander::new();
    let mut obs = [0.0f32; 8];
    let ours: Vec<f64> = seeds
        .iter()
        .map(|&seed| {
            env.reset(seed, &mut obs).unwrap();
            let mut total = 0.0;
            loop {
                let a = controller.act(&obs);
                let step = env.step(Action::Continuous(&a), &mut obs).unwrap();
                total += step.reward;
                if step.terminated || step.truncated {
                    return total;
                }
            }
        })
        .collect();
    let n = theirs.len() as f64;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (m_ours, m_theirs) = (mean(&ours), mean(&theirs));
    let var = theirs.iter().map(|r| (r - m_theirs).powi(2)).sum::<f64>() / (n - 1.0);
    let half_width = 1.96 * (var / n).sqrt();
    eprintln!("mean return: ours {m_ours:.3}, gymnasium's {m_theirs:.3} ± {half_width:.3}");
    assert!(
        (m_ours - m_theirs).abs() <= half_width,
        "mean return {m_ours}, gymnasium's {m_theirs} ± {half_width}"
    );
    // The same seeds are the same episodes: most returns agree closely.
    let agree = ours
        .iter()
        .zip(&theirs)
        .filter(|(o, t)| (*o - *t).abs() <= 0.01 * t.abs().max(1.0))
        .count();
    assert!(
        agree >= 180,
        "{agree} of 200 returns within 1 % of gymnasium's"
    );
}
