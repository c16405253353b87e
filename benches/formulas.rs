//! Benchmark of plugin formulas at scale: the short-term example with N formulas (half of
//! them a chain, each using the one before; half independent), run through the library API
//! with its result workbook, at N = 2 000, 8 000 and 32 000. Linear means the time per
//! formula stays flat. Results: docs/PERFORMANCE.md ("Plugin formulas at scale").

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use seakeep::api::{self, Input};
use serde_json::json;

/// The short-term template as a JSON document with `n` formulas.
fn document(n: usize) -> serde_json::Value {
    let mut doc = api::template("short-term").expect("template");
    let formulas: Vec<serde_json::Value> = (0..n)
        .map(|i| {
            let expression = match i {
                0 => "lpp_m * 2".to_string(),
                _ if i % 2 == 1 => format!("f{} + 1", i - 1),
                _ => format!("lpp_m + {i}"),
            };
            json!({"name": format!("f{i}"), "expression": expression, "unit": "m", "description": ""})
        })
        .collect();
    doc["sheets"]["Formulas"] = json!({ "formulas": formulas });
    doc
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("formulas");
    g.sample_size(10);
    for n in [2_000, 8_000, 32_000] {
        let input = Input::json_named(document(n), "formulas.json");
        g.bench_with_input(
            BenchmarkId::new("run with workbook", n),
            &input,
            |b, input| {
                b.iter(|| {
                    let doc = api::run(input).expect("runs");
                    black_box(doc.workbook().expect("workbook").len())
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
