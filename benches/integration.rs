//! Benchmarks of the integration paths: the batch of every worked example with 1 and 2 jobs
//! (the release binary, file to file, with the summary), and the library API's run of the
//! short-term example with its JSON text (the Rust side of a Python `seakeep.run`; the Python
//! side is measured by `python/bench/overhead.py`). Results: docs/PERFORMANCE.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use seakeep::api::{self, Input};
use std::path::Path;
use std::process::Command;

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut g = c.benchmark_group("integration");
    g.sample_size(10);
    let exe = root.join("target/release/seakeep");
    if exe.is_file() {
        let workbooks = root.join("workbooks");
        for jobs in ["1", "2"] {
            let out = tempfile::tempdir().expect("tmp");
            let o = out.path().to_str().expect("utf8").to_string();
            g.bench_function(
                format!("batch of the worked examples, --jobs {jobs}"),
                |b| {
                    b.iter(|| {
                        let s = Command::new(&exe)
                            .args(["run", workbooks.to_str().expect("utf8"), "-o", &o])
                            .args(["--jobs", jobs, "--quiet"])
                            .status()
                            .expect("runs");
                        assert!(s.success());
                    })
                },
            );
        }
    }
    let input = Input::file(root.join("workbooks/short_term_fast_ferry.xlsx"));
    g.sample_size(30);
    g.bench_function("api::run short-term + JSON text", |b| {
        b.iter(|| {
            let doc = api::run(&input).expect("runs");
            black_box(doc.json().to_string())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
