//! Benchmark of the capsize-risk kind: 3 speeds × 13 headings × 150 sea states × 20 samples
//! (about 117 000 samples) read from CSV, fitted, aggregated and written as the result
//! workbook by the binary. Results: docs/PERFORMANCE.md.

use criterion::{criterion_group, criterion_main, Criterion};
use seakeep::kinds::capsize_risk::synthetic_samples_at;
use std::io::Write;
use std::path::Path;
use std::process::Command;

fn benches(c: &mut Criterion) {
    let exe = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/release/seakeep");
    let template = Path::new(env!("CARGO_MANIFEST_DIR")).join("templates/capsize-risk.xlsx");
    if !exe.is_file() {
        eprintln!(
            "capsize bench skipped: build target/release/seakeep first (cargo build --release)"
        );
        return;
    }
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("samples.csv");
    let rows = synthetic_samples_at(20, 7, true);
    {
        let mut f = std::io::BufWriter::new(std::fs::File::create(&csv).expect("csv"));
        writeln!(f, "speed_kn,heading_deg,hs_m,tp_s,max_roll_deg").expect("w");
        for r in &rows {
            writeln!(f, "{},{},{},{},{}", r[0], r[1], r[2], r[3], r[4]).expect("w");
        }
    }
    eprintln!("{} samples in {} conditions", rows.len(), rows.len() / 20);
    let out = format!("{}/", dir.path().display());
    let mut g = c.benchmark_group("cli");
    g.sample_size(10);
    g.bench_function("cli_capsize_117k_samples_csv_to_workbook", |b| {
        b.iter(|| {
            let s = Command::new(&exe)
                .args([
                    "run",
                    template.to_str().expect("utf8"),
                    "--samples",
                    csv.to_str().expect("utf8"),
                    "-o",
                    &out,
                    "--quiet",
                ])
                .status()
                .expect("binary");
            assert!(s.success());
        })
    });
    g.finish();
}

criterion_group!(capsize, benches);
criterion_main!(capsize);
