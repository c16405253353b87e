//! Benchmark of planning a batch: N small input files in one folder listed, planned (their
//! output paths, the stems shared) and every output checked against every input of the
//! batch — what `seakeep run FOLDER -o out/` does before the first input runs — at N = 1 000,
//! 10 000 and 100 000. Linear means the time per path stays flat. Results:
//! docs/PERFORMANCE.md ("Planning a batch").

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use seakeep::batch;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("batch plan");
    g.sample_size(10);
    for n in [1_000usize, 10_000, 100_000] {
        let dir = tempfile::tempdir().expect("tmp");
        let input = dir.path().join("in");
        std::fs::create_dir(&input).expect("mkdir");
        for i in 0..n {
            std::fs::write(input.join(format!("case_{i:06}.json")), b"{}").expect("write");
        }
        let out = dir.path().join("out");
        g.bench_with_input(BenchmarkId::new("plan and check", n), &n, |b, &n| {
            b.iter(|| {
                let (all, _) =
                    batch::plan_noting(std::slice::from_ref(&input), &out, false).expect("plans");
                assert_eq!(all.len(), n);
                black_box(batch::checked_shard(all, None).expect("no clash").len())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
