//! `.npy` export and import, and the JSON summary.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_core::{Classifier, PlanModel};
use plan_io::{ModelFileError, export_npy, import_npy, npy_bytes, read_npy, summary, summary_json};

#[test]
fn weights_round_trip_through_npy_and_predict_the_same() {
    let data = plan_fixtures::Fixture::Wine.load().unwrap();
    let model = PlanModel::params()
        .potentiation("sin_plus+linear".parse().unwrap())
        .fit(&data)
        .unwrap();
    let dir = std::env::temp_dir().join(format!("plan-io-npy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("w.npy");
    export_npy(&model, &path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    // NumPy 1.0 layout: magic, version, header padded to 64 bytes, '\n'.
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let header_len = usize::from(u16::from_le_bytes([bytes[8], bytes[9]]));
    assert_eq!((10 + header_len) % 64, 0);
    assert!(
        std::str::from_utf8(&bytes[10..10 + header_len])
            .unwrap()
            .contains("'shape': (3, 13)")
    );
    assert_eq!(read_npy(&path).unwrap(), *model.weights());
    let imported = import_npy(
        &path,
        model.potentiation().clone(),
        model.input().scaler().cloned(),
        model.classes().clone(),
    )
    .unwrap();
    assert_eq!(
        imported.predict_proba(data.x()).unwrap(),
        model.predict_proba(data.x()).unwrap()
    );
    std::fs::write(&path, &npy_bytes(model.weights())[..50]).unwrap();
    assert!(matches!(read_npy(&path), Err(ModelFileError::Npy { .. })));
    std::fs::write(&path, b"not numpy").unwrap();
    assert!(
        read_npy(&path)
            .unwrap_err()
            .to_string()
            .contains("no .npy magic")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_summary_names_each_class_top_features() {
    let data = plan_fixtures::Fixture::Iris.load().unwrap();
    let model = PlanModel::params().fit(&data).unwrap();
    let s = summary(&model, 2);
    assert_eq!((s.n_classes, s.n_features), (3, 4));
    assert_eq!(s.labels, ["setosa", "versicolor", "virginica"]);
    assert_eq!(s.top_features.len(), 3);
    for (c, top) in s.top_features.iter().enumerate() {
        assert_eq!(top.len(), 2);
        let row = model.weights().row(c).unwrap();
        let max = row.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        assert_eq!(top[0].weight.abs(), max, "largest |weight| first");
    }
    let json: serde_json::Value = serde_json::from_str(&summary_json(&model, 3)).unwrap();
    assert_eq!(json["potentiation"], "linear");
    assert_eq!(json["features"][2], "petal length (cm)");
}
