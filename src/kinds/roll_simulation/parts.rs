//! The roll simulation's tables and charts: per condition, per realisation, the time series
//! shown, the GZ curves, the wave-maker train and the stability criteria's checks.

use super::types::{Input, Output};
use crate::engine::Scalar;
use crate::kinds::common::simulator::{Cond, SeawayKind};
use crate::kinds::driver::types::{Check, ResultEntry, TCell};
use crate::kinds::driver::Fmt;
use crate::kinds::driver::{entry, num, table, Chart, Col, Part};
use crate::models::roll_sim::RunResult;
use crate::models::roll_sim::Sample;
use crate::workbook::write::ChartKind;

/// A row of the time series: the sample, the wave at midship, at the probe, the measured roll.
pub(super) type Row4 = (Sample, f64, Option<f64>, Option<f64>);

/// The `condition_results` table: per condition its runs and the linearised RMS beside them.
pub(super) fn condition_part(o: &Output) -> Part {
    let condition_rows: Vec<CondRow<'_>> = o
        .conditions
        .iter()
        .enumerate()
        .map(|(c, k)| {
            (
                *k,
                o.runs.iter().filter(|r| r.0 == c).map(|r| &r.2).collect(),
                o.linear[c],
            )
        })
        .collect();
    let cond_cols: Vec<Col<CondRow<'_>>> = vec![
        Col::new("speed_kn", |r| num(r.0.speed_kn)),
        Col::new("heading_deg", |r| num(r.0.heading_deg)),
        Col::new("hs_m", |r| num(r.0.hs)),
        Col::new("tp_s", |r| num(r.0.tp)),
        Col::new("realisations", |r| num(r.1.len() as f64)),
        Col::new("capsizes", |r| {
            num(r.1.iter().filter(|x| x.capsized).count() as f64)
        }),
        Col::new("roll_max_mean_deg", |r| {
            num(r.1.iter().map(|x| x.max_rad.to_degrees()).sum::<f64>() / r.1.len().max(1) as f64)
        }),
        Col::new("roll_max_largest_deg", |r| {
            num(r
                .1
                .iter()
                .map(|x| x.max_rad.to_degrees())
                .fold(0.0, f64::max))
        }),
        Col::new("roll_rms_deg", |r| {
            num(
                (r.1.iter().map(|x| x.rms_rad * x.rms_rad).sum::<f64>() / r.1.len().max(1) as f64)
                    .sqrt()
                    .to_degrees(),
            )
        }),
        Col::new("roll_rms_linear_deg", |r| {
            r.2.map_or(TCell::Blank, |x| num(x.0.to_degrees()))
        }),
        Col::new("roll_rms_slope_deg", |r| {
            r.2.map_or(TCell::Blank, |x| num(x.1.to_degrees()))
        }),
    ];
    Part::Table(
        table("condition_results", &cond_cols, condition_rows.iter()),
        Vec::new(),
    )
}

/// The `maxima` table: one row per realisation.
pub(super) fn maxima_part(o: &Output) -> Part {
    let maxima_cols: Vec<Col<(usize, u64, RunResult)>> = vec![
        Col::new("condition", |r| num((r.0 + 1) as f64)),
        Col::new("realisation", |r| num((r.1 + 1) as f64)),
        Col::new("roll_max_deg", |r| num(r.2.max_rad.to_degrees())),
        Col::new("capsized", |r| TCell::Bool(r.2.capsized)),
        Col::new("capsize_time_s", |r| {
            r.2.capsize_time_s.map_or(TCell::Blank, num)
        }),
        Col::new("roll_rms_deg", |r| num(r.2.rms_rad.to_degrees())),
        Col::new("roll_cycles", |r| num(r.2.cycles as f64)),
    ];
    Part::Table(table("maxima", &maxima_cols, o.runs.iter()), Vec::new())
}

/// The condition of the time series, for chart titles.
pub(super) fn series_note(input: &Input, o: &Output) -> String {
    let (sc, sr) = (input.series.condition, input.series.realisation);
    let deterministic = o
        .conditions
        .first()
        .filter(|_| input.deterministic.is_some());
    match deterministic {
        Some(k) => format!(
            "the registered wave train ({} kn, μ {}°, Hs {:.2} m, Tp {:.2} s)",
            k.speed_kn, k.heading_deg, k.hs, k.tp
        ),
        None => input
            .conditions
            .get(sc.saturating_sub(1))
            .map_or(String::new(), |k| {
                format!(
                    "condition {sc} ({} kn, μ {}°, {} {} m, {} {} s), realisation {sr}",
                    k.speed_kn,
                    k.heading_deg,
                    if k.seaway == SeawayKind::Regular {
                        "H"
                    } else {
                        "Hs"
                    },
                    k.hs,
                    if k.seaway == SeawayKind::Regular {
                        "T"
                    } else {
                        "Tp"
                    },
                    k.tp
                ) + &k.design.map_or(String::new(), |(a, t0)| {
                    format!(", design crest {a} m at {t0} s")
                })
            }),
    }
}

/// The `time_series` table with its charts: wave, effective wave and roll; with a measured
/// series also the comparison of the two rolls with the wave at midship.
pub(super) fn series_part(o: &Output, series_note: &str, deterministic: bool) -> Part {
    let series: Vec<Row4> = o
        .series
        .iter()
        .copied()
        .zip(o.series_eta.iter().copied())
        .enumerate()
        .map(|(i, (s, e))| {
            (
                s,
                e,
                o.series_probe.get(i).copied(),
                o.series_measured.get(i).copied(),
            )
        })
        .collect();
    let mut series_cols: Vec<Col<Row4>> = vec![
        Col::new("time_s", |r| num(r.0.t)),
        Col::new("eta_mid_m", |r| num(r.1)),
        Col::new("zeta_eff_m", |r| num(r.0.zeta_eff)),
        Col::new("moment_mnm", |r| num(r.0.moment / 1e6)),
        Col::new("roll_deg", |r| num(r.0.phi.to_degrees())),
        Col::new("roll_rate_deg_s", |r| num(r.0.phi_dot.to_degrees())),
    ];
    if !o.series_probe.is_empty() {
        series_cols.insert(2, Col::new("eta_probe_m", |r| num(r.2)));
    }
    if !o.series_measured.is_empty() {
        series_cols.push(Col::new("roll_measured_deg", |r| num(r.3)));
    }
    let mut time_series = vec![
        ("wave at midship (m)".into(), "eta_mid_m"),
        ("effective wave (m)".into(), "zeta_eff_m"),
        ("roll (deg)".into(), "roll_deg"),
    ];
    if deterministic {
        time_series.insert(1, ("wave at the probe (m)".into(), "eta_probe_m"));
    }
    if !o.series_measured.is_empty() {
        time_series.push(("measured roll (deg)".into(), "roll_measured_deg"));
    }
    let time_chart = series_chart(
        format!("Wave, effective wave and roll — {series_note}"),
        "roll (deg)",
        time_series,
        1,
    );
    // with a measured series, the comparison on its own: the two rolls and the wave met
    let compare_chart = (!o.series_measured.is_empty()).then(|| {
        series_chart(
            format!("Simulated and measured roll with the wave at midship — {series_note}"),
            "roll (deg)",
            vec![
                // the measurement first, the simulation drawn over it
                ("measured roll (deg)".into(), "roll_measured_deg"),
                ("simulated roll (deg)".into(), "roll_deg"),
                ("wave at midship (m)".into(), "eta_mid_m"),
            ],
            22,
        )
    });
    Part::Table(
        table("time_series", &series_cols, series.iter()),
        std::iter::once(time_chart).chain(compare_chart).collect(),
    )
}

/// The span of a time-series chart, s: a window around the largest roll (the table keeps the
/// whole run).
pub(super) const SERIES_WINDOW_S: f64 = 300.0;

/// A line chart of `time_series` columns against time, anchored at `row` beside the table:
/// [`SERIES_WINDOW_S`] around the largest roll, the roll in degrees on the left axis and the
/// waves in metres on the right.
pub(super) fn series_chart(
    title: String,
    y_title: &str,
    series: Vec<(String, &'static str)>,
    row: u32,
) -> Chart {
    Chart {
        kind: ChartKind::Lines,
        title,
        x_title: "time (s)".into(),
        y_title: y_title.into(),
        x: "time_s",
        series,
        log_y: false,
        anchor: (row, 8),
        window: Some(("roll_deg", SERIES_WINDOW_S)),
        y2: Some(("m", "wave elevation (m)".into())),
        ..Chart::default()
    }
}

/// The `gz_curves` table with its chart (without crest and trough columns the three curves
/// are the calm-water one).
pub(super) fn gz_part(input: &Input) -> Part {
    let gz_cols: Vec<Col<[f64; 4]>> = vec![
        Col::new("heel_deg", |r| num(r[0])),
        Col::new("gz_calm_m", |r| num(r[1])),
        Col::new("gz_crest_m", |r| num(r[2])),
        Col::new("gz_trough_m", |r| num(r[3])),
    ];
    let gz_chart = Chart {
        kind: ChartKind::Lines,
        title: "Righting arm GZ in calm water, on a crest and in a trough".into(),
        x_title: "heel (deg)".into(),
        y_title: "GZ (m)".into(),
        x: "heel_deg",
        series: vec![
            ("calm water".into(), "gz_calm_m"),
            ("crest amidships".into(), "gz_crest_m"),
            ("trough amidships".into(), "gz_trough_m"),
        ],
        log_y: false,
        anchor: (1, 6),
        ..Chart::default()
    };
    // without crest and trough columns the three curves are the calm-water one
    let gz_rows: Vec<[f64; 4]> = if input.sim.curves {
        input.sim.gz_table.clone()
    } else {
        input
            .sim
            .gz_table
            .iter()
            .map(|r| [r[0], r[1], r[1], r[1]])
            .collect()
    };
    Part::Table(table("gz_curves", &gz_cols, gz_rows.iter()), vec![gz_chart])
}

/// The `wave_maker_train` table of a tailored series condition: the train at the probe, one
/// sample per time step `dt`.
pub(super) fn wave_maker_part(o: &Output, dt: f64) -> Part {
    let cols: Vec<Col<(f64, f64)>> = vec![
        Col::new("time_s", |r| num(r.0)),
        Col::new("eta_m", |r| num(r.1)),
    ];
    let rows: Vec<(f64, f64)> = (0..o.wave_maker.len())
        .map(|i| (i as f64 * dt, o.wave_maker[i]))
        .collect();
    Part::Table(table("wave_maker_train", &cols, rows.iter()), Vec::new())
}

/// The yes/no results and the Summary's criteria of the calm-water GZ curve.
pub(super) fn gz_checks(o: &Output) -> (Vec<ResultEntry>, Vec<Check>) {
    let leading = vec![
        bool_entry(
            "gz_positive_to_90",
            "GZ positive up to at least 90°",
            o.gz.positive_to_90,
        ),
        bool_entry(
            "gz_area_ok",
            "area under the positive GZ at least A_req",
            o.gz.area_ok(),
        ),
    ];
    let mut checks = Vec::new();
    if let Some(p) = o.gz.positive_to_90 {
        checks.push(Check {
            what: "GZ positive to 90°".into(),
            limit: "vanishing angle ≥ 90°".into(),
            share: None,
            pass: p,
            required: None,
            governing: false,
            value: None,
            margin: None,
        });
    }
    if let Some(pass) = o.gz.area_ok() {
        checks.push(Check {
            what: "area under the positive GZ".into(),
            limit: format!("≥ {:.2} m·rad", o.gz.area_required),
            share: None,
            pass,
            required: None,
            governing: false,
            value: None,
            margin: None,
        });
    }
    (leading, checks)
}

/// A condition with its runs and its linearised and slope-model RMS (rad).
pub(super) type CondRow<'a> = (Cond, Vec<&'a RunResult>, Option<(f64, f64)>);

/// A yes/no result outside the declared rows (`None` = not available).
pub(super) fn bool_entry(key: &str, quantity: &str, value: Option<bool>) -> ResultEntry {
    let mut e = entry(
        key.into(),
        quantity.into(),
        "—",
        Fmt::Real,
        None,
        String::new(),
    );
    match value {
        Some(b) => e.value = Some(Scalar::Bool(b)),
        None => e.note = "the GZ curve ends before it is known".into(),
    }
    e
}
