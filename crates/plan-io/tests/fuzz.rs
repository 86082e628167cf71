//! A fuzz harness on stable Rust: the model-file decoder, the `.npy`
//! reader and the CSV reader fed arbitrary bytes and mutations of valid
//! files (for model files, also behind a recomputed, valid checksum, which
//! reaches the body's decoder and checks). None may panic, hang, or make an
//! allocation larger than [`LARGEST_ALLOCATION`].
//!
//! `PLAN_FUZZ_CASES` sets the cases per target (default 10,000, what the
//! test command runs); `cargo xtask fuzz --cases N` runs more, in release.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]
// The one unsafe of this file: an allocator that measures the largest
// request and hands every call to the system's.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use plan_io::{CsvOptions, ModelFile, npy_from_bytes, read_csv};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};

/// No input of these tests (at most a few kilobytes) may make a single
/// allocation beyond this, whatever lengths its header claims.
const LARGEST_ALLOCATION: usize = 64 << 20;

struct Measuring;

static LARGEST: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded unchanged to the system allocator, which
// upholds GlobalAlloc's contract; the only addition is an atomic maximum.
unsafe impl GlobalAlloc for Measuring {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LARGEST.fetch_max(layout.size(), Ordering::Relaxed);
        // SAFETY: the caller's layout, as GlobalAlloc::alloc requires.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LARGEST.fetch_max(new_size, Ordering::Relaxed);
        // SAFETY: as for `dealloc`, and `new_size` is the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Measuring = Measuring;

fn cases() -> u32 {
    std::env::var("PLAN_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/model-files")
}

/// The valid inputs mutations start from.
fn seeds(ext: &str) -> Vec<Vec<u8>> {
    let mut out: Vec<Vec<u8>> = std::fs::read_dir(fixtures())
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    out.sort();
    out
}

/// `input` changed by a few random edits: bytes flipped or set (often to
/// 0x00 or 0xff, which make lengths huge), cut, duplicated or inserted.
fn mutate(input: &[u8], seed: u64) -> Vec<u8> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut b = input.to_vec();
    for _ in 0..rng.random_range(1..6) {
        let len = b.len().max(1);
        let at = rng.random_range(0..len).min(b.len());
        match rng.random_range(0..6) {
            0 if !b.is_empty() && at < b.len() => b[at] ^= 1 << rng.random_range(0..8),
            1 if at < b.len() => b[at] = [0x00, 0xff, 0x7f, 0x80][rng.random_range(0..4)],
            2 => b.truncate(at),
            3 => {
                let end = (at + rng.random_range(1..32)).min(b.len());
                let chunk = b[at..end].to_vec();
                b.splice(at..at, chunk);
            }
            4 => {
                let junk: Vec<u8> = (0..rng.random_range(1..16)).map(|_| rng.random()).collect();
                b.splice(at..at, junk);
            }
            _ if at < b.len() => b[at] = rng.random(),
            _ => {}
        }
    }
    b
}

/// A model-file `body` behind a valid header and checksum (as
/// docs/MODEL_FILES.md defines them), so that the decoder reads it.
fn framed(header: &[u8], body: &[u8]) -> Vec<u8> {
    let mut out = header[..20].to_vec();
    out[12..20].copy_from_slice(&(body.len() as u64).to_le_bytes());
    let mut h = crc32fast::Hasher::new();
    h.update(&out);
    h.update(body);
    out.extend_from_slice(&h.finalize().to_le_bytes());
    out.extend_from_slice(body);
    out
}

fn check_allocations() {
    let largest = LARGEST.load(Ordering::Relaxed);
    assert!(
        largest <= LARGEST_ALLOCATION,
        "an allocation of {largest} bytes"
    );
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn model_files_of_any_bytes_are_refused_or_loaded_never_a_panic(
        seed in any::<u64>(), which in any::<prop::sample::Index>(), raw in prop::collection::vec(any::<u8>(), 0..64),
    ) {
        let seeds = seeds("plan");
        let valid = &seeds[which.index(seeds.len())];
        let path = Path::new("fuzz.plan");
        let _ = ModelFile::from_bytes(&raw, path);
        let _ = ModelFile::from_bytes(&mutate(valid, seed), path);
        // Behind a valid checksum, the body's decoder and checks are hit.
        let body = mutate(&valid[24..], seed ^ 1);
        if let Ok(file) = ModelFile::from_bytes(&framed(valid, &body), path) {
            // What loads must save and load again to the same model.
            let again = ModelFile::from_bytes(&file.to_bytes().unwrap(), path).unwrap();
            prop_assert_eq!(again, file);
        }
        check_allocations();
    }

    #[test]
    fn npy_files_of_any_bytes_are_refused_or_read(
        seed in any::<u64>(), rows in 0usize..4, cols in 0usize..4, raw in prop::collection::vec(any::<u8>(), 0..64),
    ) {
        let m = plan_core::Matrix::new(rows, cols, vec![0.5; rows * cols]).unwrap();
        let valid = plan_io::npy_bytes(&m);
        let path = Path::new("fuzz.npy");
        let _ = npy_from_bytes(&raw, path);
        if let Ok(read) = npy_from_bytes(&mutate(&valid, seed), path) {
            prop_assert!(read.len() <= valid.len());
        }
        check_allocations();
    }

    #[test]
    fn csv_files_of_any_bytes_are_refused_or_read(seed in any::<u64>()) {
        let valid = std::fs::read(fixtures().join("rows.csv")).unwrap();
        // Mutations of a short head of the file: the reader's paths, fast.
        let head: Vec<u8> = valid.iter().copied().take(400).collect();
        let dir = std::env::temp_dir().join(format!("plan-io-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{seed}.csv"));
        std::fs::write(&path, mutate(&head, seed)).unwrap();
        let result = read_csv(&path, &CsvOptions::target_name("kind").build().unwrap());
        std::fs::remove_file(&path).unwrap();
        if let Ok((data, prep)) = result {
            prop_assert_eq!(data.n_features(), prep.n_features());
        }
        check_allocations();
    }
}
