//! Benchmarks of the long-term VBM: the whole computation for the 17 × 18 IACS scatter × 20
//! (speed, heading) pairs (sweeps, mixture, roots, Weibull fit, tables; the workbook already
//! read), the Weibull fit alone on a mixture of the same size, and the CLI run of the worked
//! example. Results: docs/PERFORMANCE.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use seakeep::kinds::by_name;
use seakeep::models::long_term::{Component, Mixture, Weibull};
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
    // A mixture of the example's size: 17 × 18 cells × 10 (speed, heading) pairs, σ from
    // 0.2 to 2.4 GN·m, probabilities and crossing rates varying from cell to cell.
    let components: Vec<Component> = (0..17 * 18 * 10)
        .map(|i| {
            let (hs, tz, pair) = (i % 17, (i / 17) % 18, i / (17 * 18));
            Component {
                p: (1.0 + (i % 7) as f64) / 12_240.0,
                sigma: 2e8 * (1.0 + hs as f64 * 0.6) * (1.0 + pair as f64 * 0.1),
                nu: 1.0 / (3.0 + 0.5 * tz as f64),
                cell: (hs, tz),
            }
        })
        .collect();
    let mix = Mixture::new(components).expect("mixture");
    c.bench_function("long_term_weibull_fit_3060_components", |b| {
        b.iter(|| black_box(Weibull::fit(|m| mix.q_slope(m), mix.sigma_max()).expect("fit")))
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
