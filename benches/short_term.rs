//! Benchmarks of the short-term analysis: one RAO sweep (heave, pitch, roll, VBM and every
//! point response at 400 frequencies), the converged moments of the worked example, and the
//! whole run from workbook to workbook (library and binary). Results: docs/PERFORMANCE.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use seakeep::kinds::by_name;
use seakeep::models::cfe::{Condition, Rao, Ship};
use seakeep::models::responses::{
    point_rao, point_rao_with_wave, wave_at_point_sweep, Operator, Point, PointRao,
};
use seakeep::models::short_term::{ShortTermCase, Spreading};
use seakeep::models::waves::{SeaState, SpectrumShape};
use seakeep::workbook::{write::to_bytes, Book};
use std::path::Path;
use std::process::Command;

fn ship() -> Ship {
    // The fast ferry of the short-term template.
    seakeep::kinds::short_term::template_ship().expect("template ship")
}

fn benches(c: &mut Criterion) {
    let ship = ship();
    let cond = Condition::new(38.0, 150.0).expect("condition");
    let point = Point::new(75.0, 3.0, 7.5, 88.0, 6.0, 2.0, 4.8).expect("point");
    let op = Operator::new(0.25, 1.0).expect("operator");
    let omegas: Vec<f64> = (0..400).map(|i| 0.2 + 3.8 * i as f64 / 399.0).collect();
    let h = 3.8 / 399.0;
    // Every response of one frequency, summed so that nothing is optimised away.
    let all = |r: &Rao, p: &PointRao| {
        r.heave.norm_sqr()
            + r.pitch.norm_sqr()
            + r.roll.norm_sqr()
            + r.vbm * r.vbm
            + p.vertical.norm_sqr()
            + p.relative.norm_sqr()
            + p.lfe.norm_sqr()
            + p.x1.norm_sqr()
            + p.x2.norm_sqr()
    };
    c.bench_function("rao_sweep_400_all_responses", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            let mut wave = wave_at_point_sweep(&cond, &point, 0.2, h);
            for r in ship.rao_sweep(&cond, 0.2, h, 400) {
                let p = point_rao_with_wave(&r, &point, false, &op, wave.next_value());
                acc += all(&r, &p);
            }
            black_box(acc)
        })
    });
    c.bench_function("rao_pointwise_400_all_responses", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for w in &omegas {
                let r = ship.rao(&cond, *w);
                let p = point_rao(&r, &cond, &point, false, &op);
                acc += all(&r, &p);
            }
            black_box(acc)
        })
    });
    let case = ShortTermCase {
        ship: ship.clone(),
        condition: cond,
        sea: SeaState::from_tz(2.5, 6.5, SpectrumShape::new(1.0).expect("shape")).expect("sea"),
        spreading: Spreading::LongCrested,
        include_gravity: false,
        operator: op,
        points: vec![point; 5],
    };
    c.bench_function("short_term_moments_example_5_points", |b| {
        b.iter(|| black_box(case.moments().expect("moments")))
    });
    c.bench_function("spectrum_shape_gamma_3_3", |b| {
        b.iter(|| black_box(SpectrumShape::new(black_box(3.3))))
    });

    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("workbooks/short_term_fast_ferry.xlsx");
    let kind = by_name("short-term").expect("kind");
    c.bench_function("short_term_workbook_to_workbook_bytes", |b| {
        b.iter(|| {
            let book = Book::open(&example).expect("open");
            let out = kind.run(&book).expect("run");
            black_box(to_bytes(&out.workbook).expect("bytes"))
        })
    });
    let exe = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/release/seakeep");
    if exe.is_file() {
        let dir = tempfile::tempdir().expect("tmp");
        let out = format!("{}/", dir.path().display());
        let json = dir.path().join("r.json");
        let mut g = c.benchmark_group("cli");
        g.sample_size(20);
        g.bench_function("cli_run_example_with_json", |b| {
            b.iter(|| {
                let s = Command::new(&exe)
                    .args([
                        "run",
                        example.to_str().expect("utf8"),
                        "-o",
                        &out,
                        "--json",
                        json.to_str().expect("utf8"),
                        "--quiet",
                    ])
                    .status()
                    .expect("binary");
                assert!(s.success());
            })
        });
        g.finish();
    } else {
        eprintln!("cli bench skipped: build target/release/seakeep first (cargo build --release)");
    }
}

criterion_group!(short_term, benches);
criterion_main!(short_term);
