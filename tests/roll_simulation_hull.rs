//! The roll simulation on a hull (`Hull offsets` or `--hull`): a box barge with
//! `gz_wave_variation = no` runs as with its typed calm curve; a flared hull whose crest GM is
//! negative rolls parametrically in head seas where the same hull in calm water does not; the
//! Log states the GZ table; typed curves, wave keys and inconsistent ship keys with a hull are
//! located errors.

mod common;

use common::*;
use seakeep::models::hull::{Hull, Station};
use seakeep::models::hull_forms::box_barge;
use seakeep::models::hydrostatics::{Afloat, Condition, Loading, LongWave, TrimMode};
use seakeep::workbook::write::{Out, SheetOut};
use serde_json::Value as J;

const SHEET: &str = "Roll simulation";

/// A table's rows as numbers by column name.
fn column(doc: &J, table: &str, col: &str) -> Vec<f64> {
    table_column(doc, table, col)
}

fn num(doc: &J, key: &str) -> f64 {
    doc["results"][key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key}: {}", doc["results"][key]))
}

fn log_has(doc: &J, fragment: &str) -> bool {
    doc["log"]
        .as_array()
        .expect("log")
        .iter()
        .any(|l| l["message"].as_str().is_some_and(|m| m.contains(fragment)))
}

/// Replaces the records of a list sheet (below the header whose column A is `key`).
fn list(s: &mut [SheetOut], sheet: &str, key: &str, rows: &[Vec<Out>]) {
    let header = key_row(s, sheet, key);
    let sh = s.iter_mut().find(|x| x.name == sheet).expect("sheet");
    sh.cells.retain(|(r, _, _)| *r <= header);
    for (i, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            put(s, sheet, header + 1 + i as u32, c as u16, v.clone());
        }
    }
}

fn n(v: f64) -> Out {
    Out::Number(v)
}

/// The offsets of stations as rows x, z, y.
fn offsets(stations: &[Station]) -> Vec<Vec<Out>> {
    stations
        .iter()
        .flat_map(|s| {
            s.offsets
                .iter()
                .map(move |p| vec![n(s.x), n(p[1]), n(p[0])])
        })
        .collect()
}

/// The template with one condition and the given ship and run keys.
fn case(keys: &[(&str, f64)], condition: [f64; 5], seaway: &str) -> Vec<SheetOut> {
    let mut s = template("roll-simulation");
    for (k, v) in keys {
        set_param(&mut s, SHEET, k, n(*v));
    }
    let mut row: Vec<Out> = condition.iter().map(|v| n(*v)).collect();
    row.push(Out::Text(seaway.into()));
    list(&mut s, "Conditions", "speed_kn", &[row]);
    s
}

/// On the hull: its offsets, no GZ curve, the keys the hull gives blank.
fn on_hull(s: &mut [SheetOut], stations: &[Station]) {
    list(s, "Hull offsets", "x_m", &offsets(stations));
    list(s, "GZ curve", "heel_deg", &[]);
    for k in [
        "draught_m",
        "breadth_m",
        "waterplane_coefficient",
        "gm_m",
        "gz_wave_amplitude_m",
    ] {
        set_param(s, SHEET, k, Out::Blank);
    }
}

// --- the box barge 60 × 12 × 12 m at T = 3 m, KG 4 m: GM 1.5 m, BM 4 m ---

const BARGE_DISPLACEMENT: f64 = 1.025 * 60.0 * 12.0 * 3.0;

/// The wall-sided GZ of the barge, exact until the deck edge (tan φ = 1.5) or the bilge
/// (tan φ = 0.5 at the keel: the bilge emerges at tan φ = T/(B/2) = 0.5).
fn barge_gz(heel_deg: f64) -> f64 {
    let r = heel_deg.to_radians();
    r.sin() * (1.5 + 2.0 * r.tan().powi(2))
}

fn barge(keys: &[(&str, f64)]) -> Vec<SheetOut> {
    let mut all = vec![
        ("lpp_m", 60.0),
        ("displacement_t", BARGE_DISPLACEMENT),
        ("kg_m", 4.0),
        ("roll_period_s", 8.0),
        ("capsize_angle_deg", 24.0),
        ("stop_angle_deg", 25.0),
        ("duration_s", 300.0),
        ("initial_roll_deg", 0.0),
    ];
    all.extend_from_slice(keys);
    // beam seas, Hs 1.5 m, Tp 8 s, two realisations
    case(&all, [0.0, 90.0, 1.5, 8.0, 2.0], "irregular")
}

#[test]
fn a_box_barge_without_wave_variation_runs_as_its_typed_calm_curve() {
    // the hull: 13 stations, the table's calm level only
    let mut hull = barge(&[("gz_table_step_deg", 2.5)]);
    on_hull(&mut hull, &box_barge(60.0, 12.0, 12.0, 13));
    set_param(
        &mut hull,
        SHEET,
        "gz_wave_variation",
        Out::Text("no".into()),
    );
    let h = run_json(&hull);
    // the typed curve at the same nodes, 0 to 25° every 2.5° (wall-sided to 26.57°)
    let mut typed = barge(&[
        ("breadth_m", 12.0),
        ("draught_m", 3.0),
        ("waterplane_coefficient", 1.0),
        ("gm_m", 1.5),
    ]);
    let curve: Vec<Vec<Out>> = (0..=10)
        .map(|i| {
            let g = barge_gz(2.5 * i as f64);
            vec![n(2.5 * i as f64), n(g), n(g), n(g)]
        })
        .collect();
    list(&mut typed, "GZ curve", "heel_deg", &curve);
    let t = run_json(&typed);
    // the ship block from the hull is the typed one
    for (key, want) in [
        ("draught_m", 3.0),
        ("breadth_m", 12.0),
        ("waterplane_coefficient", 1.0),
        ("gm_m", 1.5),
    ] {
        let got = h["defaults_applied"][key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key}: {}", h["defaults_applied"]));
        assert!((got - want).abs() < 1e-9, "{key}: {got} vs {want}");
    }
    // the hull's GZ curve is the wall-sided formula at its nodes
    let heels = column(&h, "gz_curve", "heel_deg");
    let gz = column(&h, "gz_curve", "gz_m");
    assert_eq!(heels.len(), 11, "{heels:?}");
    for (a, g) in heels.iter().zip(&gz) {
        assert!((g - barge_gz(*a)).abs() < 1e-9, "GZ at {a}°: {g}");
    }
    // the same maxima, realisation by realisation (the nodes agree to 1e-9 m, so the runs
    // agree far inside the table's stated interpolation error)
    let (mh, mt) = (
        column(&h, "maxima", "roll_max_deg"),
        column(&t, "maxima", "roll_max_deg"),
    );
    assert_eq!(mh.len(), 2);
    for (a, b) in mh.iter().zip(&mt) {
        assert!((a - b).abs() <= 1e-6 * b.abs(), "{a} vs {b}");
        assert!(*b > 3.0, "the sea rolls the barge: {b}");
    }
    let (rh, rt) = (
        column(&h, "condition_results", "roll_rms_deg"),
        column(&t, "condition_results", "roll_rms_deg"),
    );
    assert!((rh[0] - rt[0]).abs() <= 1e-6 * rt[0], "{rh:?} vs {rt:?}");
    // the Log says GZ does not vary in waves
    assert!(log_has(&h, "gz_wave_variation = no"), "{}", h["log"]);
}

// --- a flared hull: wall-sided amidships, V-shaped ends ---

const L: f64 = 100.0;
const B: f64 = 16.0;
const D: f64 = 10.0;
const T: f64 = 5.0;

/// y = (B/2)(1 − 0.9 u² (1 − z/D)), u = 2(x − L/2)/L: the ends' waterline narrows on a crest
/// amidships (the ends in the troughs) and widens on a trough.
fn flared() -> Vec<Station> {
    (0..=20)
        .map(|i| {
            let x = 5.0 * i as f64;
            let u = 2.0 * (x - L / 2.0) / L;
            let mut offsets = vec![[0.0, 0.0]];
            offsets.extend((0..=10).map(|k| {
                let z = k as f64;
                [B / 2.0 * (1.0 - 0.9 * u * u * (1.0 - z / D)), z]
            }));
            Station { x, offsets }
        })
        .collect()
}

/// Δ at T = 5 m and the KG that leaves GM = 0.07 m in calm water.
fn flared_loading() -> (f64, f64) {
    let afloat = Afloat::new(Hull::new(&flared()).expect("hull"), L, 1.025).expect("afloat");
    let p = afloat.particulars(T).expect("particulars");
    (p.displacement, p.km - 0.07)
}

fn flared_case(variation: bool) -> Vec<SheetOut> {
    let (displacement, kg) = flared_loading();
    // regular head seas H 3 m, T 8 s (λ = 99.9 m ≈ L) at 5 kn: ω_e = 0.947 rad/s = 2 ω_N
    let mut s = case(
        &[
            ("lpp_m", L),
            ("displacement_t", displacement),
            ("kg_m", kg),
            ("roll_period_s", 13.27),
            ("roll_added_damping_off", 0.01),
            ("initial_roll_deg", 2.0),
            ("duration_s", 600.0),
        ],
        [5.0, 180.0, 3.0, 8.0, 1.0],
        "regular",
    );
    on_hull(&mut s, &flared());
    if !variation {
        set_param(&mut s, SHEET, "gz_wave_variation", Out::Text("no".into()));
    }
    s
}

#[test]
fn the_flared_hull_loses_gm_on_the_crest() {
    // the premise of the parametric-roll test, from the hydrostatics model itself
    let (displacement, kg) = flared_loading();
    let afloat = Afloat::new(Hull::new(&flared()).expect("hull"), L, 1.025).expect("afloat");
    let c = Condition::new(
        afloat,
        Loading {
            displacement,
            kg,
            free_surface: 0.0,
            lcg: None,
            trim: TrimMode::Free,
        },
    )
    .expect("condition");
    let heel = 1f64.to_radians();
    let gm = |zeta: f64| {
        let wave = LongWave::grim(zeta, L, L / 2.0);
        let w = (zeta != 0.0).then_some(&wave);
        c.righting(heel, w, None).expect("balance").gz / heel.sin()
    };
    assert!((gm(0.0) - 0.07).abs() < 0.005, "calm GM {}", gm(0.0));
    assert!(gm(1.5) < 0.0, "crest GM {}", gm(1.5));
    assert!(gm(-1.5) > 0.3, "trough GM {}", gm(-1.5));
}

#[test]
fn a_hull_whose_crest_gm_is_negative_rolls_parametrically_in_head_seas() {
    let waves = run_json(&flared_case(true));
    let calm = run_json(&flared_case(false));
    let largest = |d: &J| column(d, "maxima", "roll_max_deg")[0];
    assert!(
        largest(&waves) > 6.0 || num(&waves, "n_capsizes") >= 1.0,
        "parametric roll from 2°: {} ({} capsizes)",
        largest(&waves),
        num(&waves, "n_capsizes")
    );
    // head seas give no roll moment: with calm GZ only the initial heel dies out
    assert!(largest(&calm) <= 2.0 + 1e-6, "{}", largest(&calm));
    assert_eq!(num(&calm, "n_capsizes"), 0.0);
    // the Log states the table: ζ_ref = H/2 = 1.5 m (λ = L: Grim's factor 1), ζ_max 2.25 m
    assert!(log_has(&waves, "ζ_ref = 1.5"), "{}", waves["log"]);
    assert!(log_has(
        &waves,
        "ζ_max = min(gz_wave_clip 1.5 × ζ_ref, L/14) = 2.2"
    ));
    assert!(log_has(
        &waves,
        "interpolation error at the mid-points of 20 cells"
    ));
    // the tables a stability engineer reads
    for table in ["hydrostatics", "gz_curve", "gz_table"] {
        assert!(
            !column(&waves, table, column_of(table)).is_empty(),
            "{table}"
        );
    }
    assert!(waves["tables"]["gz_curves"].is_null());
    let levels = column(&waves, "gz_table", "zeta_eff_m");
    let (lo, hi) = levels
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(*z), b.max(*z))
        });
    assert!(
        (hi - 2.25).abs() < 1e-3 && (lo + hi).abs() < 1e-12,
        "{lo} {hi}"
    );
}

fn column_of(table: &str) -> &'static str {
    match table {
        "hydrostatics" => "draught_m",
        "gz_curve" => "heel_deg",
        _ => "zeta_eff_m",
    }
}

#[test]
fn a_hull_given_as_csv_is_the_hull_of_the_sheet() {
    let sheet = run_json(&flared_case(true));
    let mut s = flared_case(true);
    list(&mut s, "Hull offsets", "x_m", &[]);
    let dir = tempfile::tempdir().expect("tmp");
    let input = dir.path().join("case.xlsx");
    save(&s, &input);
    let mut csv = String::from("x_m,z_m,y_m\n");
    for st in flared() {
        for p in &st.offsets {
            csv.push_str(&format!("{},{},{}\n", st.x, p[1], p[0]));
        }
    }
    let hull = dir.path().join("hull.csv");
    std::fs::write(&hull, csv).expect("csv");
    let side = document_of(&input, &["--hull", hull.to_str().expect("utf8")]);
    assert_eq!(side["results"], sheet["results"]);
    assert_eq!(side["tables"]["maxima"], sheet["tables"]["maxima"]);
    assert_eq!(side["tables"]["gz_table"], sheet["tables"]["gz_table"]);
}

#[test]
fn typed_righting_arms_and_inconsistent_ship_keys_with_a_hull_are_located_errors() {
    let hull = box_barge(60.0, 12.0, 12.0, 13);
    let base = || {
        let mut s = barge(&[]);
        on_hull(&mut s, &hull);
        s
    };
    let at = |s: &[SheetOut], key: &str| format!("{SHEET}!C{}", key_row(s, SHEET, key) + 1);
    // a GZ curve row with a hull
    let mut s = base();
    list(
        &mut s,
        "GZ curve",
        "heel_deg",
        &[
            vec![n(0.0), n(0.0), n(0.0), n(0.0)],
            vec![n(30.0), n(1.0), n(1.0), n(1.0)],
        ],
    );
    run_bad(&s, &["GZ curve!A", "Hull offsets"]);
    // the wave keys of typed curves
    let mut s = base();
    set_param(&mut s, SHEET, "gz_wave_amplitude_m", n(2.0));
    run_bad(&s, &[&at(&s, "gz_wave_amplitude_m"), "gz_wave_amplitude_m"]);
    // a typed draught 5 % off the hull's: both numbers named
    let mut s = base();
    set_param(&mut s, SHEET, "draught_m", n(3.15));
    run_bad(&s, &[&at(&s, "draught_m"), "3.15", "3.000"]);
    // a typed draught within 2 % is accepted
    let mut s = base();
    set_param(&mut s, SHEET, "draught_m", n(3.03));
    run_json(&s);
    // GM_eff ≤ 0: named at kg_m
    let mut s = base();
    set_param(&mut s, SHEET, "kg_m", n(6.0));
    run_bad(&s, &[&at(&s, "kg_m"), "GM"]);
    // block_coefficient follows from the hull
    let mut s = base();
    set_param(&mut s, SHEET, "block_coefficient", n(0.9));
    run_bad(&s, &["block_coefficient", "leave block_coefficient blank"]);
    // the displacement is required with a hull
    let mut s = base();
    set_param(&mut s, SHEET, "displacement_t", Out::Blank);
    run_bad(&s, &[&at(&s, "displacement_t"), "displacement_t"]);
    // an even number of table levels
    let mut s = base();
    set_param(&mut s, SHEET, "gz_table_levels", n(20.0));
    run_bad(&s, &[&at(&s, "gz_table_levels"), "odd"]);
    // without a hull: a hull-only key typed is an error naming the hull; the keys the hull
    // gives are required
    let mut s = barge(&[("breadth_m", 12.0), ("draught_m", 3.0), ("gm_m", 1.5)]);
    set_param(&mut s, SHEET, "trim_mode", Out::Text("fixed".into()));
    run_bad(
        &s,
        &[&at(&s, "trim_mode"), "with a hull only", "Hull offsets"],
    );
    // (each key declared required unless a hull is given)
    let given = [("breadth_m", 12.0), ("draught_m", 3.0), ("gm_m", 1.5)];
    for (blank, _) in given {
        let others: Vec<(&str, f64)> = given.into_iter().filter(|(k, _)| *k != blank).collect();
        let mut s = barge(&others);
        set_param(&mut s, SHEET, blank, Out::Blank);
        run_bad(
            &s,
            &[&at(&s, blank), "has no value", "give the hull's offsets"],
        );
    }
}
