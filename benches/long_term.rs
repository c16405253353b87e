//! Benchmarks of the long-term VBM: the whole computation for the 17 × 18 IACS scatter × 20
//! (speed, heading) pairs (sweeps, mixture, roots, Weibull fit, tables; the workbook already
//! read), and the CLI run of the worked example. Results: docs/PERFORMANCE.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use seakeep::kinds::by_name;
use seakeep::workbook::Book;
use std::path::Path;
use std::process::Command;

fn benches(c: &mut Criterion) {
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("workbooks/long_term_vbm_s175.xlsx");
    let book = Book::open(&example).expect("example");
    let kind = by_name("long-term-vbm").expect("kind");
    c.bench_function("long_term_17x18_scatter_20_pairs_evaluate", |b| {
        b.iter(|| black_box(kind.evaluate(&book, &[]).expect("run")))
    });
    let exe = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/release/seakeep");
    if exe.is_file() {
        let dir = tempfile::tempdir().expect("tmp");
        let out = format!("{}/", dir.path().display());
        let mut g = c.benchmark_group("cli");
        g.sample_size(20);
        g.bench_function("cli_run_long_term_example", |b| {
            b.iter(|| {
                let s = Command::new(&exe)
                    .args([
                        "run",
                        example.to_str().expect("utf8"),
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
}

criterion_group!(long_term, benches);
criterion_main!(long_term);
