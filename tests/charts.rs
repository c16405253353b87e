//! The charts as an engineer reads them, over every worked example: the criteria's lines
//! where the criteria are, no phase where its amplitude is negligible, the roll RAO against
//! the encounter frequency where the roll has energy, time histories as a window around the
//! largest roll with metres on their own axis, and no series that is zero throughout. Each
//! series is read back from the cells it points at.

mod common;

use seakeep::engine::Scalar;
use seakeep::kinds::{RunOutput, TCell, Table};
use seakeep::testing::Case;
use seakeep::workbook::write::{
    chart_titles, ChartKind, ChartOut, Out, SeriesStyle, SheetOut, MAX_CHART_TITLE,
};

fn run(stem: &str) -> RunOutput {
    Case::file(common::root().join(format!("workbooks/{stem}.xlsx")))
        .run()
        .expect("runs")
        .output()
        .clone()
}

/// Every worked example's stem and run.
fn every_example() -> Vec<(String, RunOutput)> {
    common::examples()
        .iter()
        .map(|path| {
            let stem = path
                .file_stem()
                .expect("stem")
                .to_string_lossy()
                .to_string();
            let out = run(&stem);
            (stem, out)
        })
        .collect()
}

/// Every chart of a run with the sheet it is on.
fn charts(out: &RunOutput) -> Vec<(&SheetOut, &ChartOut)> {
    out.workbook
        .iter()
        .flat_map(|s| s.charts.iter().map(move |c| (s, c)))
        .collect()
}

/// The (x, y) cells series `i` of a chart points at, blank cells as `None`.
fn points(
    out: &RunOutput,
    on: &SheetOut,
    ch: &ChartOut,
    i: usize,
) -> Vec<(Option<f64>, Option<f64>)> {
    let data = ch.data_sheet.as_deref().unwrap_or(&on.name);
    let sheet = out
        .workbook
        .iter()
        .find(|s| s.name == data)
        .expect("the data sheet");
    let num = |r: u32, c: u16| {
        sheet
            .cells
            .iter()
            .rev()
            .find_map(|(rr, cc, cell)| match &cell.value {
                Out::Number(x) if *rr == r && *cc == c => Some(*x),
                _ => None,
            })
    };
    let (r0, r1) = ch.series_rows.get(i).copied().unwrap_or(ch.rows);
    let x = ch.series_x.get(i).copied().unwrap_or(ch.x_col);
    let y = ch.series[i].1;
    (r0..=r1).map(|r| (num(r, x), num(r, y))).collect()
}

fn style(ch: &ChartOut, i: usize) -> SeriesStyle {
    ch.styles.get(i).copied().unwrap_or_default()
}

fn result(out: &RunOutput, key: &str) -> f64 {
    match out
        .results
        .iter()
        .find(|r| r.key == key)
        .and_then(|r| r.value)
    {
        Some(Scalar::Number(x)) => x,
        other => panic!("{key}: {other:?}"),
    }
}

fn table<'a>(out: &'a RunOutput, name: &str) -> &'a Table {
    out.tables.iter().find(|t| t.name == name).expect(name)
}

fn column(t: &Table, name: &str) -> Vec<f64> {
    let i = t.columns.iter().position(|c| c == name).expect(name);
    t.rows
        .iter()
        .map(|r| match r[i] {
            TCell::Number(x) => x,
            _ => f64::NAN,
        })
        .collect()
}

/// The criteria's lines of a chart: (name, points).
fn lines(out: &RunOutput, on: &SheetOut, ch: &ChartOut) -> Vec<(String, Vec<(f64, f64)>)> {
    (0..ch.series.len())
        .filter(|&i| style(ch, i) == SeriesStyle::Criterion)
        .map(|i| {
            let p = points(out, on, ch, i)
                .into_iter()
                .map(|(x, y)| (x.expect("x"), y.expect("y")))
                .collect();
            (ch.series[i].0.clone(), p)
        })
        .collect()
}

#[test]
fn no_chart_draws_a_series_that_is_zero_throughout() {
    let mut checked = 0;
    for (stem, out) in every_example() {
        for (s, ch) in charts(&out) {
            // a line per heading keeps its zero line (pitch in beam seas is zero: the heading
            // is there, its motion is not)
            for i in (0..ch.series.len()).filter(|&i| !ch.series[i].0.starts_with("μ ")) {
                let ys: Vec<f64> = points(&out, s, ch, i)
                    .into_iter()
                    .filter_map(|p| p.1)
                    .collect();
                assert!(
                    ys.iter().any(|y| *y != 0.0),
                    "{stem}: '{}' on {}: series '{}' is zero throughout",
                    ch.title,
                    s.name,
                    ch.series[i].0
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked} series");
}

#[test]
fn the_criteria_are_drawn_as_lines_where_they_are() {
    // capsize: the capsize angle up the plot, the FSA levels of annual risk across it
    for stem in ["capsize_risk_frigate", "capsize_risk_frigate_simulated"] {
        let out = run(stem);
        let (s, ch) = charts(&out)
            .into_iter()
            .find(|(_, c)| {
                c.title
                    .starts_with("Probability that the roll angle is exceeded")
            })
            .expect("the exceedance chart");
        let l = lines(&out, s, ch);
        assert_eq!(l.len(), 3, "{stem}: {l:?}");
        assert_eq!(l[0].0, "capsize angle 70°");
        assert!(l[0].1.iter().all(|p| p.0 == 70.0), "{l:?}");
        // from the decade below the smallest probability drawn up to the axis' end at 1
        assert_eq!(l[0].1[1].1, 1.0);
        assert!(l[0].1[0].1 < 1e-6, "{l:?}");
        for (line, level) in l[1..].iter().zip([1e-3, 1e-6]) {
            assert!(line.1.iter().all(|p| p.1 == level), "{line:?}");
            assert_eq!(
                (line.1[0].0, line.1[1].0),
                (0.0, 90.0),
                "across the roll angles"
            );
        }
    }
    // long-term VBM: the rule moments and the 10⁻⁸ level
    let out = run("long_term_vbm_s175");
    let (s, ch) = charts(&out)
        .into_iter()
        .find(|(_, c)| {
            c.title
                .starts_with("Long-term exceedance of the midship VBM")
        })
        .expect("the exceedance chart");
    let l = lines(&out, s, ch);
    let at_x: Vec<f64> = l
        .iter()
        .filter(|x| x.1[0].0 == x.1[1].0)
        .map(|x| x.1[0].0)
        .collect();
    assert_eq!(at_x.len(), 2, "{l:?}");
    for key in ["rule_hog_mnm", "rule_sag_mnm"] {
        let v = result(&out, key);
        assert!(
            at_x.iter().any(|x| (x - v).abs() < 1e-9),
            "{key} {v}: {l:?}"
        );
    }
    assert!(l.iter().any(|x| x.1.iter().all(|p| p.1 == 1e-8)), "{l:?}");
    // stability: the criteria's angles (30°, 40°, …) up to the curve, and the weather
    // criterion's levers across it
    for stem in ["stability_frigate", "stability_box_barge"] {
        let out = run(stem);
        let (s, ch) = charts(&out)
            .into_iter()
            .find(|(_, c)| c.title.starts_with("GZ and the IS Code criteria"))
            .expect("the GZ chart");
        let l = lines(&out, s, ch);
        for angle in [30.0, 40.0] {
            assert!(
                l.iter().any(|x| x.1.iter().all(|p| p.0 == angle)),
                "{stem}: {angle}°: {l:?}"
            );
        }
        assert!(
            l.iter()
                .all(|x| !x.0.starts_with("GZ") && !x.0.starts_with("area")),
            "{stem}: the curve and the areas are not criteria's lines: {l:?}"
        );
    }
    // operability: the required level (90 % by default) as a circle on every radar chart
    for stem in ["operability_frigate", "operability_frigate_external_rao"] {
        let out = run(stem);
        let radars: Vec<_> = charts(&out)
            .into_iter()
            .filter(|(_, c)| c.kind == ChartKind::Radar)
            .collect();
        assert!(!radars.is_empty());
        for (s, ch) in radars {
            let i = (0..ch.series.len())
                .find(|&i| style(ch, i) == SeriesStyle::Criterion)
                .unwrap_or_else(|| panic!("{stem}: '{}' has no required level", ch.title));
            assert_eq!(ch.series[i].0, "required 90 %");
            assert!(points(&out, s, ch, i).iter().all(|p| p.1 == Some(90.0)));
        }
    }
}

#[test]
fn a_phase_is_not_drawn_where_its_amplitude_is_below_one_percent_of_its_largest() {
    let out = run("short_term_fast_ferry");
    let rao = table(&out, "rao");
    let mut checked = 0;
    for (s, ch) in charts(&out)
        .into_iter()
        .filter(|(_, c)| c.title.contains("phase"))
    {
        let motion = ch.series[0].0.clone();
        let amp = column(
            rao,
            &format!(
                "{motion}_amp_{}",
                if motion == "heave" { "m_m" } else { "deg_m" }
            ),
        );
        let phase = column(rao, &format!("{motion}_phase_deg"));
        let largest = amp.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
        let drawn = points(&out, s, ch, 0);
        assert_eq!(drawn.len(), amp.len(), "{}", ch.title);
        let mut hidden = 0;
        for ((a, p), (_, y)) in amp.iter().zip(&phase).zip(&drawn) {
            if a.abs() < 0.01 * largest {
                assert_eq!(*y, None, "{}: a phase drawn at amplitude {a}", ch.title);
                hidden += 1;
            } else {
                assert_eq!(*y, Some(*p), "{}", ch.title);
            }
        }
        assert!(hidden > 0, "{}: something is masked", ch.title);
        checked += 1;
    }
    assert_eq!(checked, 2, "heave and roll phase");
}

#[test]
fn the_roll_rao_against_the_encounter_frequency_spans_where_the_roll_has_energy() {
    let out = run("short_term_fast_ferry");
    let (_, ch) = charts(&out)
        .into_iter()
        .find(|(_, c)| {
            c.title
                .starts_with("Roll RAO against the encounter frequency")
        })
        .expect("the chart");
    let (lo, hi) = (ch.x_range.0.expect("min"), ch.x_range.1.expect("max"));
    let rao = table(&out, "rao");
    let spectrum = column(table(&out, "spectrum"), "s_m2_s");
    let roll = column(rao, "roll_amp_deg_m");
    let we = column(rao, "omega_e_rad_s");
    let response: Vec<f64> = roll.iter().zip(&spectrum).map(|(r, s)| r * r * s).collect();
    let peak = response.iter().copied().fold(0.0, f64::max);
    let energetic: Vec<f64> = we
        .iter()
        .zip(&response)
        .filter(|(_, r)| **r >= 0.01 * peak)
        .map(|(w, _)| *w)
        .collect();
    let (e_lo, e_hi) = energetic
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), w| {
            (a.min(*w), b.max(*w))
        });
    assert!(lo <= e_lo && e_hi <= hi, "{lo}–{hi} covers {e_lo}–{e_hi}");
    assert!(
        e_lo - lo <= 0.5 && hi - e_hi <= 0.5,
        "{lo}–{hi} about {e_lo}–{e_hi}"
    );
    let all_hi = we.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        hi < all_hi / 2.0,
        "narrower than the table's ω_e up to {all_hi}"
    );
}

#[test]
fn a_time_history_is_a_window_around_the_largest_roll_with_metres_on_their_own_axis() {
    let mut checked = 0;
    for stem in [
        "roll_simulation_frigate",
        "roll_simulation_deterministic",
        "roll_simulation_tailored",
    ] {
        let out = run(stem);
        let ts = table(&out, "time_series");
        let time = column(ts, "time_s");
        let roll = column(ts, "roll_deg");
        let t_peak =
            time[roll
                .iter()
                .enumerate()
                .fold(0, |b, (i, r)| if r.abs() > roll[b].abs() { i } else { b })];
        for (s, ch) in charts(&out)
            .into_iter()
            .filter(|(s, c)| c.data_sheet.as_deref().unwrap_or(&s.name) == "time_series")
        {
            let drawn: Vec<f64> = points(&out, s, ch, 0)
                .into_iter()
                .filter_map(|p| p.0)
                .collect();
            let (a, b) = (drawn[0], drawn[drawn.len() - 1]);
            assert!(b - a <= 300.0 + 1e-9, "{stem}: {a}–{b} s");
            assert!(b - a >= 290.0, "{stem}: a few hundred seconds, {a}–{b} s");
            assert!(
                a <= t_peak && t_peak <= b,
                "{stem}: {a}–{b} s holds the largest roll at {t_peak} s"
            );
            assert_eq!(
                ch.x_range,
                (Some(a), Some(b)),
                "{stem}: the window fills the plot"
            );
            assert!(ch.x_title.contains(" of 0 to "), "{stem}: {}", ch.x_title);
            assert_eq!(ch.y2_title.as_deref(), Some("wave elevation (m)"));
            for (i, (name, col)) in ch.series.iter().enumerate() {
                let unit = ts.columns[*col as usize].rsplit('_').next().unwrap_or("");
                let want = if unit == "m" {
                    SeriesStyle::Secondary
                } else {
                    SeriesStyle::Plain
                };
                assert_eq!(style(ch, i), want, "{stem}: {name}");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 4, "one chart each, two with the measured roll");
}

#[test]
fn every_chart_title_is_one_line_with_the_condition_under_the_plot() {
    let mut checked = 0;
    for (stem, out) in every_example() {
        for (s, ch) in charts(&out) {
            let (title, x_title) = chart_titles(ch);
            assert!(
                title.chars().count() <= MAX_CHART_TITLE,
                "{stem}: on {}: '{title}' is {} characters",
                s.name,
                title.chars().count()
            );
            assert!(x_title.starts_with(&ch.x_title), "{stem}: {x_title}");
            checked += 1;
        }
    }
    assert!(checked > 50, "{checked} charts");
}
