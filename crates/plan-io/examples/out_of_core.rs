//! Peak memory of the chunked fit as the file grows, against reading the
//! file into memory first.
//!
//!     cargo run --release -p plan-io --example out_of_core [ROWS ...]
//!
//! Writes CSV files of 20 numeric features and a text label (default 10⁵
//! and 10⁶ rows) to a temporary folder, then fits each in a fresh child
//! process, chunked (4096 rows a chunk) and in memory, and prints the
//! child's peak resident memory (Linux `VmHWM`).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use plan_core::PlanModel;
use plan_io::{CsvOptions, fit_csv_chunked, read_csv};

const FEATURES: usize = 20;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [mode, path] = &args[..]
        && (mode == "--chunked" || mode == "--in-memory")
    {
        return child(mode == "--chunked", Path::new(path));
    }
    let sizes: Vec<usize> = if args.is_empty() {
        vec![100_000, 1_000_000]
    } else {
        args.iter().map(|a| a.parse()).collect::<Result<_, _>>()?
    };
    let dir = std::env::temp_dir().join(format!("plan-io-out-of-core-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    println!("| rows | file MB | chunked fit peak RSS MB | in-memory fit peak RSS MB |");
    println!("|---|---|---|---|");
    for n in sizes {
        let path = write_csv(&dir, n)?;
        let mb = std::fs::metadata(&path)?.len() as f64 / 1e6;
        let chunked = peak_of("--chunked", &path)?;
        let memory = peak_of("--in-memory", &path)?;
        println!("| {n} | {mb:.0} | {chunked:.1} | {memory:.1} |");
    }
    std::fs::remove_dir_all(&dir)?;
    Ok(())
}

fn write_csv(dir: &Path, n: usize) -> std::io::Result<PathBuf> {
    let path = dir.join(format!("rows-{n}.csv"));
    let mut w = std::io::BufWriter::new(std::fs::File::create(&path)?);
    let names: Vec<String> = (0..FEATURES).map(|j| format!("f{j}")).collect();
    writeln!(w, "{},label", names.join(","))?;
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    for _ in 0..n {
        let mut sum = 0.0f32;
        for j in 0..FEATURES {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let v = (state >> 40) as f32 / (1u64 << 24) as f32 * 4.0 - 2.0;
            sum += v;
            write!(w, "{v:.4}{}", if j + 1 < FEATURES { "," } else { "" })?;
        }
        writeln!(w, ",{}", if sum > 0.0 { "up" } else { "down" })?;
    }
    w.flush()?;
    Ok(path)
}

/// Runs one fit in a child process and returns its peak RSS in MB.
fn peak_of(mode: &str, path: &Path) -> Result<f64, Box<dyn std::error::Error>> {
    let out = Command::new(std::env::current_exe()?)
        .arg(mode)
        .arg(path)
        .output()?;
    let text = String::from_utf8(out.stdout)?;
    Ok(text.trim().parse::<f64>().map_err(|_| {
        format!(
            "child said: {text} {}",
            String::from_utf8_lossy(&out.stderr)
        )
    })?)
}

fn child(chunked: bool, path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let opts = CsvOptions::target_name("label").build()?;
    if chunked {
        fit_csv_chunked(path, &opts, &"tanh+linear".parse()?, 4096)?;
    } else {
        let (data, _) = read_csv(path, &opts)?;
        PlanModel::params()
            .potentiation("tanh+linear".parse()?)
            .fit(&data)?;
    }
    let status = std::fs::read_to_string("/proc/self/status")?;
    let kb: f64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .ok_or("no VmHWM in /proc/self/status")?;
    println!("{}", kb / 1024.0);
    Ok(())
}
