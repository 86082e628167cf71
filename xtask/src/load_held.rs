//! `cargo xtask load-held [--rows N]`: the out-of-core fit on a generated
//! CSV of `N` rows × 64 features (10⁷ by default, about 4.5 GB, written
//! into `target/load-held/` and removed after), with the peak resident
//! memory of the process that fits (goal: under 256 MB), compared with the
//! in-memory fit of the same rows. Not run by CI; docs/MODEL_FILES.md
//! records the runs.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use plan_core::{Dataset, Matrix, PlanModel};
use plan_io::{CsvOptions, ModelFile, SavedModel, fit_csv_chunked};

const FEATURES: usize = 64;
const CLASSES: u64 = 10;
/// Rows per chunk of the streaming fit.
const CHUNK_ROWS: usize = 8192;

/// Row `i`'s values as thousandths in [−4, 4), and its class: the same
/// numbers for the file and for the in-memory fit.
fn row(i: u64, out: &mut [i32; FEATURES]) -> u64 {
    let mut s = i.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    for v in out.iter_mut() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        *v = (s % 8000) as i32 - 4000;
    }
    let class = (out[0] + out[1] + 8000).unsigned_abs() as u64 * CLASSES / 16000;
    class.min(CLASSES - 1)
}

/// `k / 1000` as the CSV reader reads `format!("{:.3}", k / 1000)`: the
/// decimal parsed as `f64` (correctly rounded, as `k as f64 / 1000.0` is),
/// then rounded to `f32`.
fn value(k: i32) -> f32 {
    (f64::from(k) / 1000.0) as f32
}

fn write_csv(path: &Path, rows: u64) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::with_capacity(1 << 20, file);
    let header: Vec<String> = (0..FEATURES).map(|j| format!("f{j}")).collect();
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    writeln!(w, "{},label", header.join(",")).map_err(io)?;
    let mut values = [0i32; FEATURES];
    let mut line = String::with_capacity(FEATURES * 8);
    for i in 0..rows {
        let class = row(i, &mut values);
        line.clear();
        for &k in &values {
            let (sign, a) = (if k < 0 { "-" } else { "" }, k.unsigned_abs());
            line.push_str(sign);
            line.push_str(&(a / 1000).to_string());
            line.push('.');
            line.push_str(&format!("{:03}", a % 1000));
            line.push(',');
        }
        line.push('c');
        line.push_str(&class.to_string());
        line.push('\n');
        w.write_all(line.as_bytes()).map_err(io)?;
    }
    w.flush().map_err(io)
}

/// The child's side: the streaming fit, saved, and the peak memory.
pub(crate) fn child(data: &Path, out: &Path) -> Result<(), String> {
    let (model, prep) = fit_csv_chunked(
        data,
        &CsvOptions::target_name("label")
            .build()
            .map_err(|e| e.to_string())?,
        &"tanh+linear".parse().map_err(|e| format!("{e}"))?,
        CHUNK_ROWS,
    )
    .map_err(|e| e.to_string())?;
    let mut file = ModelFile::new(SavedModel::Plan(model));
    file.preprocessing = Some(prep);
    file.save(out).map_err(|e| e.to_string())?;
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let peak = status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .unwrap_or("VmHWM: unknown");
    println!("{peak}");
    Ok(())
}

pub(crate) fn run(rows: u64) -> Result<(), String> {
    let dir = PathBuf::from("target/load-held");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let (csv, model_path) = (dir.join("data.csv"), dir.join("chunked.plan"));
    let t = Instant::now();
    write_csv(&csv, rows)?;
    let bytes = std::fs::metadata(&csv).map_or(0, |m| m.len());
    println!(
        "[load-held] wrote {rows} rows × {FEATURES} features, {:.2} GB, in {:.0} s",
        bytes as f64 / 1e9,
        t.elapsed().as_secs_f64()
    );
    let t = Instant::now();
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let out = plan_setup::stdout_of(
        Command::new(exe)
            .args(["load-held", "--child-data"])
            .arg(&csv)
            .arg("--child-out")
            .arg(&model_path),
        "the streaming fit",
    );
    // The data file goes whether the fit succeeded or not.
    let _ = std::fs::remove_file(&csv);
    let peak = String::from_utf8_lossy(&out?).trim().to_owned();
    println!(
        "[load-held] streaming fit (chunks of {CHUNK_ROWS} rows) in {:.0} s, peak resident memory {peak}",
        t.elapsed().as_secs_f64()
    );
    let chunked = match ModelFile::load(&model_path)
        .map_err(|e| e.to_string())?
        .model
    {
        SavedModel::Plan(m) => m,
        SavedModel::Mlp(_) => return Err("the child saved an MLP".into()),
    };
    // The same rows, in memory.
    let t = Instant::now();
    let n = usize::try_from(rows).map_err(|e| e.to_string())?;
    let mut x = Vec::with_capacity(n * FEATURES);
    let mut labels = Vec::with_capacity(n);
    let mut values = [0i32; FEATURES];
    for i in 0..rows {
        let class = row(i, &mut values);
        x.extend(values.iter().map(|&k| value(k)));
        labels.push(format!("c{class}"));
    }
    let data = Dataset::new(
        Matrix::new(n, FEATURES, x).map_err(|e| e.to_string())?,
        labels,
    )
    .map_err(|e| e.to_string())?;
    let memory = PlanModel::params()
        .potentiation("tanh+linear".parse().map_err(|e| format!("{e}"))?)
        .fit(&data)
        .map_err(|e| e.to_string())?;
    drop(data);
    println!(
        "[load-held] in-memory fit of the same rows in {:.0} s",
        t.elapsed().as_secs_f64()
    );
    let compare = |what: &str, a: &[f32], b: &[f32]| {
        let differ = a
            .iter()
            .zip(b)
            .filter(|(x, y)| x.to_bits() != y.to_bits())
            .count();
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs() / y.abs().max(1e-30))
            .fold(0.0f32, f32::max);
        println!(
            "[load-held] {what}: {differ} of {} values differ in their bits; largest relative difference {worst:.2e}",
            a.len()
        );
    };
    let scaler = |m: &PlanModel| {
        m.input()
            .scaler()
            .map(|s| (s.mean().to_vec(), s.std().to_vec()))
    };
    if let (Some((ma, sa)), Some((mb, sb))) = (scaler(&chunked), scaler(&memory)) {
        compare("scaler means", &ma, &mb);
        compare("scaler deviations", &sa, &sb);
    }
    compare(
        "weights",
        chunked.weights().as_slice(),
        memory.weights().as_slice(),
    );
    if let (Some(a), Some(b)) = (chunked.raw_weights(), memory.raw_weights()) {
        compare("raw class sums", a.as_slice(), b.as_slice());
    }
    let _ = std::fs::remove_file(&model_path);
    Ok(())
}
