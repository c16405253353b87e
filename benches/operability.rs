//! Benchmarks of the operability kind on the frigate worked example: 3 speeds × 13 headings ×
//! the full IACS scatter (17 Hs × 18 Tp columns) × 2 missions × 10 criteria, from the workbook
//! in memory to the result sheets (no file I/O); the same with the external RAO table
//! (31 286 rows); and the CLI run of the example with its lengthened variant, file to file.
//! Results: docs/PERFORMANCE.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use seakeep::kinds::by_name;
use seakeep::workbook::Book;
use std::path::Path;
use std::process::Command;

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let kind = by_name("operability").expect("kind");
    let mut g = c.benchmark_group("operability");
    g.sample_size(20);
    for name in ["operability_frigate", "operability_frigate_external_rao"] {
        let book = Book::open(&root.join(format!("workbooks/{name}.xlsx"))).expect("workbook");
        g.bench_function(format!("evaluate {name}"), |b| {
            b.iter(|| black_box(kind.evaluate(&book, &[]).expect("runs")))
        });
    }
    // The binary, and side by side the previous build's when SEAKEEP_BASELINE_EXE names it
    // (docs/PERFORMANCE.md).
    let mut exes = vec![("", root.join("target/release/seakeep"))];
    if let Some(b) = std::env::var_os("SEAKEEP_BASELINE_EXE") {
        exes.push((" [baseline]", std::path::PathBuf::from(b)));
    }
    for (label, exe) in exes.into_iter().filter(|(_, e)| e.is_file()) {
        let out = tempfile::tempdir().expect("tmp");
        let o = format!("{}/", out.path().display());
        for name in ["operability_frigate", "operability_frigate_external_rao"] {
            let input = root.join(format!("workbooks/{name}.xlsx"));
            g.bench_function(format!("cli run {name}.xlsx{label}"), |b| {
                b.iter(|| {
                    let s = Command::new(&exe)
                        .args(["run", input.to_str().expect("utf8"), "-o", &o, "--quiet"])
                        .status()
                        .expect("runs");
                    assert!(s.success());
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
