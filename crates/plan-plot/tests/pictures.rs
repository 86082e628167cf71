//! Every picture is written as a PNG, and a bad path is an error.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_fitness::GenerationRecord;
use plan_core::{Dataset, Matrix, PlanModel};
use plan_plot::{
    Bar, Cells, LinePanel, Panel, Series, class_images, decision_boundaries, heatmap, history,
    line_panels, ratio_bars,
};

fn is_png(path: &std::path::Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

#[test]
fn every_picture_is_a_png() {
    let dir = std::env::temp_dir().join(format!("plan-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let x: Vec<f32> = (0..80)
        .map(|i| ((i * 37) % 17) as f32 / 4.0 - 2.0)
        .collect();
    let labels: Vec<i64> = (0..40)
        .map(|i| i64::from(x[2 * i] + x[2 * i + 1] > 0.0))
        .collect();
    let data = Dataset::new(Matrix::new(40, 2, x).unwrap(), labels).unwrap();
    let model = PlanModel::params().fit(&data).unwrap();
    let names = ["negative".to_owned(), "positive".to_owned()];
    let features = ["x".to_owned(), "y".to_owned()];

    heatmap(&model, &names, &features, Cells::Plain, &dir.join("h.png")).unwrap();
    heatmap(
        &model,
        &names,
        &features,
        Cells::Values,
        &dir.join("hv.png"),
    )
    .unwrap();
    class_images(&model, &names, 2, 1, &dir.join("c.png")).unwrap();
    let panel = Panel {
        title: "linear".into(),
        model: &model,
        data: &data,
    };
    decision_boundaries(&[panel], 1, "test", &dir.join("d.png")).unwrap();
    let records: Vec<GenerationRecord> = (0..4)
        .map(|g| GenerationRecord {
            generation: g,
            best_fitness: 0.5 + 0.1 * g as f64,
            mean_fitness: 0.4 + 0.05 * g as f64,
            accuracy: 0.6 + 0.1 * g as f64,
            loss: 1.0 / (1.0 + g as f64),
            potentiation_len: 1 + g,
            elapsed_seconds: 0.01 * g as f64,
        })
        .collect();
    history(&records, "test run", &dir.join("r.png")).unwrap();
    // Three line charts in two columns; a one-point line and an empty
    // panel must draw too.
    let line = |name: &str, points: Vec<(f64, f64)>| Series {
        name: name.into(),
        points,
        colour: 0,
    };
    let panels = [
        LinePanel {
            caption: "returns".into(),
            x_label: "seconds".into(),
            series: vec![
                line("a", vec![(0.0, -3.0), (1.5, 2.0)]),
                line("a", vec![(0.2, 1.0)]),
            ],
            reference: Some(("threshold".into(), 1.0)),
            bands: vec![plan_plot::Band {
                colour: 0,
                points: vec![(0.0, -4.0, -2.0), (1.5, 1.0, 3.0)],
            }],
        },
        LinePanel {
            series: vec![line("one point", vec![(2.0, 2.0)])],
            ..LinePanel::default()
        },
        LinePanel::default(),
    ];
    line_panels("lines", &panels, 2, &dir.join("l.png")).unwrap();
    let png = std::fs::read(dir.join("l.png")).unwrap();
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
    assert_eq!(
        (be(16), be(20)),
        (1000, 2 * 420 + 30),
        "IHDR width × height"
    );
    // Bars above, below and without their goal, and one that cannot be
    // drawn (NaN): one row each.
    let bar = |label: &str, value: f64, goal: Option<f64>| Bar {
        label: label.into(),
        value,
        goal,
    };
    let bars = [
        bar("met", 38.6, Some(30.0)),
        bar("missed", 0.5, Some(2.0)),
        bar("no goal", 190.0, None),
        bar("failed", f64::NAN, Some(10.0)),
    ];
    ratio_bars("ratios", "times faster", &bars, &dir.join("b.png")).unwrap();
    let png = std::fs::read(dir.join("b.png")).unwrap();
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
    assert_eq!(
        (be(16), be(20)),
        (900, 60 + 26 * 4 + 50),
        "IHDR width × height"
    );
    for f in [
        "h.png", "hv.png", "c.png", "d.png", "r.png", "l.png", "b.png",
    ] {
        assert!(is_png(&dir.join(f)), "{f}");
    }
    let err = heatmap(
        &model,
        &names,
        &features,
        Cells::Plain,
        &dir.join("no/such/dir/h.png"),
    )
    .unwrap_err();
    assert!(err.to_string().contains("cannot draw"), "{err}");
    // Pictures are drawn into a temporary file renamed over the path: none
    // is left behind, and a picture that cannot be drawn replaces nothing.
    let before = std::fs::read(dir.join("h.png")).unwrap();
    assert!(
        heatmap(
            &model,
            &names,
            &features,
            Cells::Plain,
            &dir.join("h.png/x.png")
        )
        .is_err()
    );
    assert_eq!(std::fs::read(dir.join("h.png")).unwrap(), before);
    let names_in_dir: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        !names_in_dir.iter().any(|n| n.contains(".tmp")),
        "{names_in_dir:?}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
