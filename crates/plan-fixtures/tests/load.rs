//! The shipped fixtures load with the shapes and classes scikit-learn reports.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_fixtures::{Fixture, FixtureError, load_sklearn_csv};

#[test]
fn every_fixture_loads_with_its_known_shape() {
    let expect = [
        (Fixture::Iris, 150, 4, vec![50, 50, 50]),
        (Fixture::Wine, 178, 13, vec![59, 71, 48]),
        (Fixture::BreastCancer, 569, 30, vec![357, 212]),
        (
            Fixture::Digits,
            1797,
            64,
            vec![178, 182, 177, 183, 181, 182, 181, 179, 174, 180],
        ),
    ];
    for (fixture, n, f, counts) in expect {
        let d = fixture.load().unwrap();
        assert_eq!(
            (d.n_samples(), d.n_features()),
            (n, f),
            "{}",
            fixture.name()
        );
        let mut got = d.class_counts();
        let mut want = counts.clone();
        got.sort_unstable();
        want.sort_unstable();
        assert_eq!(got, want, "{}", fixture.name());
        assert_eq!(d.feature_names().unwrap().len(), f);
    }
}

#[test]
fn class_names_come_from_the_header() {
    let bc = Fixture::BreastCancer.load().unwrap();
    let names: Vec<String> = bc
        .classes()
        .labels()
        .iter()
        .map(ToString::to_string)
        .collect();
    assert_eq!(names, ["benign", "malignant"]);
    // 212 malignant samples in the file (index 0 there).
    assert_eq!(bc.class_counts(), vec![357, 212]);
    assert_eq!(bc.x().row(0).unwrap()[0], 17.99);
}

#[test]
fn malformed_files_name_the_line() {
    let dir = std::env::temp_dir().join(format!("plan-fixtures-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.csv");
    std::fs::write(&path, "3,2,a,b\n1.0,2.0,0\n1.0,x,1\n").unwrap();
    let err = load_sklearn_csv(&path, true, vec!["f0".into(), "f1".into()]).unwrap_err();
    assert!(matches!(err, FixtureError::Parse { line: 3, .. }), "{err}");
    assert!(err.to_string().contains("`x` is not a number"));
    std::fs::write(&path, "3,2,a,b\n1.0,2.0\n").unwrap();
    let err = load_sklearn_csv(&path, true, vec!["f0".into(), "f1".into()]).unwrap_err();
    assert!(err.to_string().contains("expected 3 columns"), "{err}");
    let missing = load_sklearn_csv(&dir.join("none.csv"), true, vec![]).unwrap_err();
    assert!(matches!(missing, FixtureError::Io { .. }));
    std::fs::remove_dir_all(&dir).unwrap();
}
