use super::*;

fn table(name: &str, columns: &[&str], rows: Vec<Vec<f64>>) -> Table {
    Table {
        name: name.into(),
        columns: columns.iter().map(|c| c.to_string()).collect(),
        rows: rows
            .into_iter()
            .map(|r| r.into_iter().map(TCell::Number).collect())
            .collect(),
    }
}

fn lines_chart(x: &'static str, series: &[(&str, &'static str)]) -> Chart {
    Chart {
        title: "T".into(),
        x,
        series: series.iter().map(|(n, c)| (n.to_string(), *c)).collect(),
        ..Chart::default()
    }
}

#[test]
fn a_phase_is_drawn_only_where_its_amplitude_is_at_least_one_percent_of_its_largest() {
    let t = table(
        "rao",
        &["omega_rad_s", "amp_m_m", "phase_deg"],
        vec![
            vec![0.1, 10.0, 5.0],
            vec![0.2, 0.05, 170.0],
            vec![0.3, 0.1, -20.0],
            vec![0.4, 0.0, 90.0],
        ],
    );
    let chart = Chart {
        masked_by: Some("amp_m_m"),
        ..lines_chart("omega_rad_s", &[("phase", "phase_deg")])
    };
    let (out, own) = chart.on(&t).expect("drawn");
    assert!(
        out.series.is_empty(),
        "the phase is not drawn from the table"
    );
    assert_eq!(own.len(), 1);
    assert_eq!(
        own[0].points,
        vec![
            (0.1, Some(5.0)),
            (0.2, None),
            (0.3, Some(-20.0)),
            (0.4, None)
        ]
    );
    // the written sheet: the masked point is a blank cell the chart's series reads
    let sheets = table_with_charts(&t, &[chart], "");
    let s = &sheets[0];
    let (name, col) = s.charts[0].series[0].clone();
    assert_eq!(name, "phase");
    let (r0, r1) = s.charts[0].series_rows[0];
    let at = |r: u32, c: u16| s.cells.iter().find(|(rr, cc, _)| *rr == r && *cc == c);
    assert!(at(r0, col).is_some() && at(r0 + 1, col).is_none() && at(r1, col).is_none());
    assert_eq!(s.charts[0].series_x[0], col - 1);
    assert_eq!(
        s.print_cols,
        Some(col - 2),
        "the chart's own data is not printed"
    );
}

#[test]
fn a_long_time_history_is_drawn_as_a_window_around_its_largest_value() {
    let rows: Vec<Vec<f64>> = (0..=1000)
        .map(|i| {
            let t = f64::from(i);
            vec![t, if i == 900 { -30.0 } else { (t / 10.0).sin() }]
        })
        .collect();
    let t = table("time_series", &["time_s", "roll_deg"], rows);
    let chart = Chart {
        window: Some(("roll_deg", 300.0)),
        x_title: "time (s)".into(),
        ..lines_chart("time_s", &[("roll", "roll_deg")])
    };
    let (out, _) = chart.on(&t).expect("drawn");
    // 900 s ± 150 s, moved inside the 1 000 s of the table: 700–1 000 s (sheet rows 701–1 001)
    assert_eq!(out.rows, (701, 1001));
    assert_eq!(
        out.x_title, "time (s), 700 to 1000 of 0 to 1000",
        "the axis says it is a window"
    );
    assert_eq!(
        out.x_range,
        (Some(700.0), Some(1000.0)),
        "and the window fills the plot"
    );
    // in the middle of the table the window is centred on the peak
    let rows: Vec<Vec<f64>> = (0..=1000)
        .map(|i| vec![f64::from(i), if i == 400 { 30.0 } else { 1.0 }])
        .collect();
    let t = table("time_series", &["time_s", "roll_deg"], rows);
    assert_eq!(chart.on(&t).expect("drawn").0.rows, (251, 551));
    // from a round number: a peak at 880 s starts the window at 700 s, not 730 s
    let rows: Vec<Vec<f64>> = (0..=2000)
        .map(|i| vec![f64::from(i), if i == 880 { 30.0 } else { 1.0 }])
        .collect();
    let t = table("time_series", &["time_s", "roll_deg"], rows);
    assert_eq!(chart.on(&t).expect("drawn").0.rows, (701, 1001));
    // a table within the span is drawn whole
    let short = table(
        "time_series",
        &["time_s", "roll_deg"],
        (0..=100).map(|i| vec![f64::from(i), 1.0]).collect(),
    );
    assert_eq!(chart.on(&short).expect("drawn").0.rows, (1, 101));
}

#[test]
fn a_series_zero_throughout_is_not_drawn_and_a_chart_of_such_series_is_none() {
    let t = table(
        "time_series",
        &["time_s", "zeta_eff_m", "roll_deg"],
        vec![vec![0.0, 0.0, 1.0], vec![1.0, 0.0, -1.0]],
    );
    let chart = lines_chart(
        "time_s",
        &[("effective wave", "zeta_eff_m"), ("roll", "roll_deg")],
    );
    let (out, _) = chart.on(&t).expect("drawn");
    assert_eq!(out.series, vec![("roll".to_string(), 2)]);
    let zeros = lines_chart("time_s", &[("effective wave", "zeta_eff_m")]);
    assert!(zeros.on(&t).is_none());
    assert_eq!(
        table_sheet_names(&t, std::slice::from_ref(&zeros)),
        vec!["time_series"]
    );
    assert!(table_with_charts(&t, &[zeros], "")[0].charts.is_empty());
}

#[test]
fn metres_go_to_the_secondary_axis_when_one_is_declared() {
    let t = table(
        "time_series",
        &["time_s", "eta_mid_m", "roll_deg"],
        vec![vec![0.0, 1.0, 1.0], vec![1.0, -1.0, -1.0]],
    );
    let chart = Chart {
        y2: Some(("m", "wave elevation (m)".into())),
        ..lines_chart("time_s", &[("wave", "eta_mid_m"), ("roll", "roll_deg")])
    };
    let (out, _) = chart.on(&t).expect("drawn");
    assert_eq!(out.styles, vec![SeriesStyle::Secondary, SeriesStyle::Plain]);
    assert_eq!(out.y2_title.as_deref(), Some("wave elevation (m)"));
}

#[test]
fn criteria_lines_span_what_is_drawn() {
    let t = table(
        "exceedance",
        &["roll_deg", "q_annual"],
        vec![vec![0.0, 1.0], vec![45.0, 3e-5], vec![90.0, 2e-9]],
    );
    let chart = Chart {
        log_y: true,
        lines: vec![
            Line::at_x("capsize angle 70°", 70.0),
            Line::at_y("10⁻⁶ a year", 1e-6),
        ],
        ..lines_chart("roll_deg", &[("annual", "q_annual")])
    };
    let (out, own) = chart.on(&t).expect("drawn");
    assert_eq!(out.y_range, (None, Some(1.0)), "a probability ends at 1");
    // up from the decade below the smallest probability drawn to the axis' end at 1
    assert_eq!(own[0].points, vec![(70.0, Some(1e-9)), (70.0, Some(1.0))]);
    assert_eq!(own[0].style, SeriesStyle::Criterion);
    // across the x range drawn
    assert_eq!(own[1].points, vec![(0.0, Some(1e-6)), (90.0, Some(1e-6))]);
    // in the sheet: two series after the table's own, each from the chart's own columns
    let s = &table_with_charts(&t, &[chart], "")[0];
    let ch = &s.charts[0];
    assert_eq!(ch.series.len(), 3);
    assert_eq!(
        ch.styles,
        vec![
            SeriesStyle::Plain,
            SeriesStyle::Criterion,
            SeriesStyle::Criterion
        ]
    );
    assert_eq!(ch.series_rows[0], ch.rows);
    assert_eq!(ch.series_rows[1], (1, 2));
    assert!(ch.series_x[1] > 2 + 8, "right of the table and its chart");
}

#[test]
fn an_empty_table_draws_no_chart_and_a_chart_without_series_no_line() {
    let empty = table("exceedance", &["roll_deg", "q_annual"], Vec::new());
    let chart = Chart {
        log_y: true,
        lines: vec![Line::at_x("capsize angle 70°", 70.0)],
        ..lines_chart("roll_deg", &[("annual", "q_annual")])
    };
    assert!(chart.on(&empty).is_none());
    let bare = Chart {
        lines: vec![Line::at_y("level", 1.0)],
        ..lines_chart("roll_deg", &[])
    };
    let (out, own) = bare.on(&empty).expect("a chart without series");
    assert!(out.series.is_empty() && own.is_empty());
    assert!(table_with_charts(&empty, &[chart, bare], "").len() == 1);
}
