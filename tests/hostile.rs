//! The hostile-input corpus: one runner over every case.
//!
//! Each case builds its inputs in a fresh folder (large ones are generated here, so the
//! corpus needs no committed binaries), runs the binary and then checks, whatever the case:
//!
//! - the exit code (0 accepted, 1 output or internal error, 2 invalid input);
//! - that stderr names the place (`Sheet!Cell`, the CSV and its cell, the formula row, the
//!   path) — the case's `location`;
//! - that every file that was in the folder before the run is byte-identical afterwards;
//! - that no temporary file (`.seakeep-*`) is left anywhere in the folder;
//! - on a non-zero exit: that nothing but the requested error JSON was written, and that the
//!   JSON, when it was written, is an error document (`ok: false`, located errors);
//! - on exit 0: that the result workbook exists.
//!
//! The runner reports every failing case at once. Other test files keep the detailed
//! assertions of single behaviours; this one is the breadth (see docs/RELIABILITY.md §6).

mod common;

use common::*;
use seakeep::workbook::write::{Out, SheetOut};
use std::collections::BTreeMap;
use std::hash::{Hash, Hasher};
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};

/// What a case's builder returns: the command line and the place its message must name.
struct Setup {
    args: Vec<String>,
    location: String,
}

/// One hostile input.
struct Hostile {
    name: &'static str,
    /// Expected exit code.
    exit: i32,
    build: fn(&Path) -> Setup,
}

// ---------------------------------------------------------------------------------------
// Builders' helpers

fn p(path: &Path) -> String {
    path.to_str().expect("utf8 path").to_string()
}

/// The standard command line: `run INPUT -o DIR/out/ --json DIR/errors.json EXTRA…`.
fn std_args(dir: &Path, input: &Path, extra: &[String]) -> Vec<String> {
    let mut a = vec![
        "run".to_string(),
        p(input),
        "-o".into(),
        format!("{}/", dir.join("out").display()),
        "--json".into(),
        p(&dir.join("errors.json")),
    ];
    a.extend_from_slice(extra);
    a
}

/// Saves sheets as `input.xlsx` and returns the standard setup.
fn book(dir: &Path, sheets: &[SheetOut], location: String) -> Setup {
    let input = dir.join("input.xlsx");
    save(sheets, &input);
    Setup {
        args: std_args(dir, &input, &[]),
        location,
    }
}

/// A template with one parameter set; the location is that parameter's value cell.
fn param(dir: &Path, kind: &str, sheet: &str, key: &str, value: Out) -> Setup {
    let mut s = template(kind);
    set_param(&mut s, sheet, key, value);
    let row = key_row(&s, sheet, key) + 1;
    book(dir, &s, format!("{sheet}!C{row}"))
}

fn st(dir: &Path, key: &str, value: Out) -> Setup {
    param(dir, "short-term", "Short_term_stat", key, value)
}

fn text(s: &str) -> Out {
    Out::Text(s.into())
}

/// A template with one cell of a list table's `record`-th record (0-based) at column `col`
/// replaced; the location is that cell.
fn list_cell(
    dir: &Path,
    kind: &str,
    sheet: &str,
    header_key: &str,
    record: usize,
    col: u16,
    value: Out,
) -> Setup {
    let mut s = template(kind);
    let row = list_rows(&s, sheet, header_key)[record];
    put(&mut s, sheet, row, col, value);
    book(dir, &s, format!("{sheet}!{}{}", column(col), row + 1))
}

fn column(col: u16) -> char {
    char::from(b'A' + col as u8)
}

/// A template with one plugin formula; the location is its row on `Formulas`.
fn formula(dir: &Path, name: &str, expression: &str) -> Setup {
    let mut s = template("short-term");
    add_formulas(&mut s, &[(name, expression)]);
    let row = key_row(&s, "Formulas", "Name") + 2;
    book(dir, &s, format!("Formulas!B{row}"))
}

/// A template with variant rows; the location is the first variant row on `Variants`.
fn variants(dir: &Path, kind: &str, rows: &[(&str, &str, Out)], location_col: char) -> Setup {
    let mut s = template(kind);
    let header = key_row(&s, "Variants", "variant");
    for (i, (v, k, x)) in rows.iter().enumerate() {
        let r = header + 1 + i as u32;
        put(&mut s, "Variants", r, 0, text(v));
        put(&mut s, "Variants", r, 1, text(k));
        put(&mut s, "Variants", r, 2, x.clone());
    }
    book(dir, &s, format!("Variants!{location_col}{}", header + 2))
}

/// A template with one cell of its scatter diagram replaced, `r` rows and `c` columns from
/// the corner.
fn scatter_cell(dir: &Path, kind: &str, r: u32, c: u16, value: Out) -> Setup {
    let mut s = template(kind);
    let corner = corner_row(&s, "Scatter diag.");
    put(&mut s, "Scatter diag.", corner + r, c, value);
    book(
        dir,
        &s,
        format!("Scatter diag.!{}{}", column(c), corner + r + 1),
    )
}

/// A template with its scatter diagram replaced by an `n` × `n` one.
fn big_scatter(dir: &Path, kind: &str, n: u32) -> Setup {
    let mut s = template(kind);
    let corner = corner_row(&s, "Scatter diag.");
    let sheet = s
        .iter_mut()
        .find(|x| x.name == "Scatter diag.")
        .expect("scatter");
    sheet.cells.retain(|(r, _, _)| *r < corner);
    for i in 0..=n {
        for j in 0..=n {
            let v = match (i, j) {
                (0, 0) => text("Hs \\ Tz"),
                (0, j) => Out::Number(2.0 + 0.25 * f64::from(j)),
                (i, 0) => Out::Number(0.05 * f64::from(i)),
                _ => Out::Number(1.0),
            };
            put(&mut s, "Scatter diag.", corner + i, j as u16, v);
        }
    }
    book(dir, &s, "Scatter diag.".into())
}

/// Writes a side file and returns its path.
fn side(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let f = dir.join(name);
    std::fs::write(&f, bytes).expect("write side file");
    f
}

/// The operability template run with `--rao FILE`.
fn with_rao(dir: &Path, rao: &Path, location: &str) -> Setup {
    let input = dir.join("input.xlsx");
    save(&template("operability"), &input);
    Setup {
        args: std_args(dir, &input, &["--rao".into(), p(rao)]),
        location: location.into(),
    }
}

/// The capsize-risk template run with `--samples FILE`.
fn with_samples(dir: &Path, samples: &Path, location: &str) -> Setup {
    let input = dir.join("input.xlsx");
    save(&template("capsize-risk"), &input);
    Setup {
        args: std_args(dir, &input, &["--samples".into(), p(samples)]),
        location: location.into(),
    }
}

const RAO_HEADER: &str = "speed_kn,heading_deg,omega_rad_s,heave_amp_m_m,heave_phase_deg,roll_amp_deg_m,roll_phase_deg,pitch_amp_deg_m,pitch_phase_deg";

/// A small, valid external RAO table (one speed, one heading, a few frequencies).
fn rao_rows() -> Vec<String> {
    let mut rows = Vec::new();
    for speed in [10, 17, 24] {
        for heading in (0..=180).step_by(15) {
            for i in 1..=12 {
                let w = 0.2 * f64::from(i);
                rows.push(format!(
                    "{speed},{heading},{w},{},0,{},90,{},-90",
                    1.0 / (1.0 + w * w),
                    2.0 / (1.0 + w),
                    0.5 / (1.0 + w * w)
                ));
            }
        }
    }
    rows
}

fn rao_csv(line_end: &str) -> String {
    let mut s = String::from(RAO_HEADER);
    s.push_str(line_end);
    for r in rao_rows() {
        s.push_str(&r);
        s.push_str(line_end);
    }
    s
}

/// The parts of the .xlsx `bytes` with `edit` applied to each part by name and `extra` parts
/// added, written with `method`: a hand-made file beyond what Excel writes.
fn rezip(
    bytes: Vec<u8>,
    method: zip::CompressionMethod,
    edit: impl Fn(&str, Vec<u8>) -> Vec<u8>,
    extra: &[(&str, &[u8])],
) -> Vec<u8> {
    use std::io::{Read, Write};
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default().compression_method(method);
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).expect("entry");
        let name = entry.name().expect("entry name").to_string();
        let mut content = Vec::new();
        entry.read_to_end(&mut content).expect("read entry");
        out.start_file(name.as_str(), opts).expect("start");
        out.write_all(&edit(&name, content)).expect("write entry");
    }
    for (name, content) in extra {
        out.start_file(*name, opts).expect("start");
        out.write_all(content).expect("write entry");
    }
    out.finish().expect("finish").into_inner()
}

/// The short-term template with one plugin formula whose expression is `expression`, written
/// as a hand-made .xlsx: beyond Excel's 32 767 characters, which no Excel-compatible writer
/// produces but a file can hold. The expression goes in as a shared string.
fn oversized_formula(dir: &Path, expression: &str) -> Setup {
    let mut s = template("short-term");
    add_formulas(&mut s, &[("big_x", "PLACEHOLDER_EXPRESSION")]);
    let row = key_row(&s, "Formulas", "Name") + 2;
    let bytes = seakeep::workbook::write::to_bytes(&s).expect("bytes");
    let bytes = rezip(
        bytes,
        zip::CompressionMethod::Stored,
        |name, content| {
            if name != "xl/sharedStrings.xml" {
                return content;
            }
            let text = String::from_utf8(content).expect("utf8");
            assert!(text.contains("PLACEHOLDER_EXPRESSION"));
            text.replace("PLACEHOLDER_EXPRESSION", expression)
                .into_bytes()
        },
        &[],
    );
    let input = dir.join("input.xlsx");
    std::fs::write(&input, bytes).expect("write");
    Setup {
        args: std_args(dir, &input, &[]),
        location: format!("Formulas!B{row}"),
    }
}

/// The short-term template as `name`, its parts edited by `edit`, `extra` parts added,
/// deflated: a small file that may inflate to far more.
fn rezipped_template(
    dir: &Path,
    name: &str,
    edit: impl Fn(&str, Vec<u8>) -> Vec<u8>,
    extra: &[(&str, &[u8])],
    location: &str,
) -> Setup {
    let bytes = seakeep::workbook::write::to_bytes(&template("short-term")).expect("bytes");
    let bytes = rezip(bytes, zip::CompressionMethod::Deflated, edit, extra);
    let input = dir.join(name);
    std::fs::write(&input, bytes).expect("write");
    Setup {
        args: std_args(dir, &input, &[]),
        location: location.into(),
    }
}

/// The first sheet's part with `pad` inserted before the end of its cells.
fn pad_sheet(name: &str, content: Vec<u8>, pad: &[u8]) -> Vec<u8> {
    if name != "xl/worksheets/sheet1.xml" {
        return content;
    }
    let text = String::from_utf8(content).expect("utf8");
    let (head, tail) = text.split_once("</sheetData>").expect("sheet data");
    [head.as_bytes(), pad, b"</sheetData>", tail.as_bytes()].concat()
}

/// The standard command line of the short-term template with extra arguments.
fn st_template(dir: &Path) -> PathBuf {
    let input = dir.join("input.xlsx");
    save(&template("short-term"), &input);
    input
}

// ---------------------------------------------------------------------------------------
// The corpus

// ---------------------------------------------------------------------------------------
// JSON twins: the same defects in a JSON input document, located by JSON pointer

/// The kind's example input as a JSON document with `edit` applied, saved as `input.json`;
/// the standard command line on it.
fn json_doc(dir: &Path, kind: &str, edit: impl FnOnce(&mut serde_json::Value)) -> Vec<String> {
    let mut doc = seakeep::api::template(kind).expect("template");
    edit(&mut doc);
    let input = dir.join("input.json");
    std::fs::write(&input, doc.to_string()).expect("write input.json");
    std_args(dir, &input, &[])
}

/// A JSON template with the value at `pointer` set (created when its parent exists); the
/// location is that pointer.
fn jset(dir: &Path, kind: &str, pointer: &str, value: serde_json::Value) -> Setup {
    let (parent, key) = pointer.rsplit_once('/').expect("a pointer");
    let args = json_doc(dir, kind, |d| {
        let at = d.pointer_mut(parent).expect("the parent exists");
        match at {
            serde_json::Value::Array(a) => a[key.parse::<usize>().expect("index")] = value,
            serde_json::Value::Object(o) => {
                o.insert(key.to_string(), value);
            }
            _ => panic!("{parent} is not a container"),
        }
    });
    Setup {
        args,
        location: format!("{pointer}: "),
    }
}

/// The short-term JSON template with one parameter set.
fn jst(dir: &Path, key: &str, value: serde_json::Value) -> Setup {
    jset(
        dir,
        "short-term",
        &format!("/sheets/Short_term_stat/{key}"),
        value,
    )
}

/// The short-term JSON template with one plugin formula; the location is its expression.
fn jformula(dir: &Path, name: &str, expression: &str) -> Setup {
    let (name, expression) = (name.to_string(), expression.to_string());
    Setup {
        args: json_doc(dir, "short-term", |doc| {
            doc["sheets"]["Formulas"] = serde_json::json!({"formulas": [
                {"name": name, "expression": expression, "unit": "", "description": ""}]});
        }),
        location: "/sheets/Formulas/formulas/0/expression".into(),
    }
}

/// A JSON template of `kind` naming the side file `file` (written with `text`) under `name`.
fn jside(dir: &Path, kind: &str, name: &str, file: &str, text: &str, location: &str) -> Setup {
    side(dir, file, text.as_bytes());
    let (name, file) = (name.to_string(), file.to_string());
    Setup {
        args: json_doc(dir, kind, |doc| {
            doc["side_files"] = serde_json::json!({ name: file });
        }),
        location: location.into(),
    }
}

/// A JSON input document written as given (for defects of the document itself).
fn raw_json(dir: &Path, text: &str, location: &str) -> Setup {
    let input = side(dir, "input.json", text.as_bytes());
    Setup {
        args: std_args(dir, &input, &[]),
        location: location.into(),
    }
}

/// A wave train of 200 samples at 0.5 s whose 51st sample is 0.2 s late.
fn uneven_train() -> Vec<(f64, f64)> {
    (0..200)
        .map(|i| {
            let t = f64::from(i) * 0.5 + if i == 50 { 0.2 } else { 0.0 };
            (t, (t / 2.0).cos())
        })
        .collect()
}

/// The JSON twins of the workbook corpus and the defects only a JSON document can have.
fn json_corpus() -> Vec<Hostile> {
    use serde_json::json;
    macro_rules! case {
        ($name:literal, $exit:expr, $build:expr) => {
            Hostile {
                name: $name,
                exit: $exit,
                build: $build,
            }
        };
    }
    vec![
        // --- parameter values ---
        case!("json: text in a number cell", 2, |d| jst(
            d,
            "lpp_m",
            json!("abc")
        )),
        case!("json: number as text with a unit", 2, |d| jst(
            d,
            "lpp_m",
            json!("88 m")
        )),
        case!("json: boolean in a number cell", 2, |d| jst(
            d,
            "lpp_m",
            json!(true)
        )),
        case!("json: zero length", 2, |d| jst(d, "lpp_m", json!(0.0))),
        case!("json: negative Hs", 2, |d| jst(d, "hs_m", json!(-1.0))),
        case!("json: NaN typed as text", 2, |d| jst(
            d,
            "speed_kn",
            json!("NaN")
        )),
        case!("json: inf typed as text", 2, |d| jst(
            d,
            "hs_m",
            json!("inf")
        )),
        case!("json: speed 1e308 kn", 2, |d| jst(
            d,
            "speed_kn",
            json!(1e308)
        )),
        case!("json: speed 1e6 kn", 2, |d| jst(d, "speed_kn", json!(1e6))),
        case!("json: Hs 1e200 m", 2, |d| jst(d, "hs_m", json!(1e200))),
        case!("json: Tz 1e-300 s", 2, |d| jst(d, "tz_s", json!(1e-300))),
        case!("json: Lpp 1e308 m", 2, |d| jst(d, "lpp_m", json!(1e308))),
        case!("json: heading as a word", 2, |d| jst(
            d,
            "heading_deg",
            json!("head")
        )),
        case!("json: enumeration word misspelt", 2, |d| jst(
            d,
            "smith_factor",
            json!("fuller")
        )),
        case!("json: yes/no word unknown", 2, |d| jst(
            d,
            "active_stabilisation",
            json!("maybe")
        )),
        case!(
            "json: roll split above the water-plane coefficient",
            2,
            |d| jst(d, "roll_split", json!(0.9))
        ),
        // beyond the plausible ±1 000 m (a point far outside the hull within it is a warning)
        case!("json: point 1000 km aft", 2, |d| jst(
            d,
            "point_x_m",
            json!(-1e6)
        )),
        case!("json: gamma of zero", 2, |d| jst(d, "gamma", json!(0.0))),
        case!("json: missing required key", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Short_term_stat"]
                    .as_object_mut()
                    .expect("sheet")
                    .remove("lpp_m");
            }),
            location: "/sheets/Short_term_stat: the required key 'lpp_m'".into(),
        }),
        case!("json: unknown key", 2, |d| jst(d, "hs_mm", json!(1.0))),
        case!(
            "json: displacement contradicts the block coefficient",
            2,
            |d| {
                // the message's reference to the other key is a pointer too
                let mut s = jst(d, "displacement_t", json!(9000.0));
                s.location = "displacement_t 9000 at /sheets/Short_term_stat/displacement_t".into();
                s
            }
        ),
        case!("json: a parameter as an array", 2, |d| jst(
            d,
            "lpp_m",
            json!([88.0])
        )),
        case!("json: a parameter as an object", 2, |d| jst(
            d,
            "lpp_m",
            json!({"value": 88.0})
        )),
        // --- lists ---
        case!("json: location with text coordinates", 2, |d| jset(
            d,
            "short-term",
            "/sheets/Locations/rows/0/x_m",
            json!("forward")
        )),
        // beyond the plausible ±1 000 m of a coordinate: at its cell
        case!("json: location 1000 km aft", 2, |d| jset(
            d,
            "short-term",
            "/sheets/Locations/rows/1/x_m",
            json!(-1e6)
        )),
        case!("json: a list that is not an array", 2, |d| jset(
            d,
            "short-term",
            "/sheets/Locations/rows",
            json!({"name": "bridge"})
        )),
        case!("json: a list row that is not an object", 2, |d| jset(
            d,
            "short-term",
            "/sheets/Locations/rows/0",
            json!([70.0, 0.0, 11.0])
        )),
        case!("json: an unknown location kind", 2, |d| jset(
            d,
            "availability",
            "/sheets/Locations/rows/0/kind",
            json!("diagonal")
        )),
        case!("json: an unknown response in a criterion", 2, |d| jset(
            d,
            "operability",
            "/sheets/Criteria/rows/0/response",
            json!("yaw_rate")
        )),
        case!("json: a negative criterion limit", 2, |d| jset(
            d,
            "operability",
            "/sheets/Criteria/rows/1/limit",
            json!(-1.0)
        )),
        case!("json: a negative speed", 2, |d| jset(
            d,
            "operability",
            "/sheets/Speeds/rows/0/speed_kn",
            json!(-10.0)
        )),
        case!("json: exposure of 1e308 h", 2, |d| jset(
            d,
            "capsize-risk",
            "/sheets/Capsize risk/exposure_duration_h",
            json!(1e308)
        )),
        case!("json: fit_min_points not an integer", 2, |d| jset(
            d,
            "capsize-risk",
            "/sheets/Capsize risk/fit_min_points",
            json!(2.5)
        )),
        case!("json: a negative maximum roll sample", 2, |d| jset(
            d,
            "capsize-risk",
            "/sheets/Samples/rows/4/max_roll_deg",
            json!(-2.0)
        )),
        // --- the roll simulation and the simulated capsize study ---
        case!("json: GZ heels not ascending", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/GZ curve/rows/3/heel_deg",
            json!(5.0)
        )),
        case!("json: GZ curve not starting at 0", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/GZ curve/rows/0/heel_deg",
            json!(1.0)
        )),
        case!("json: GZ curve not reaching the stop angle", 2, |d| Setup {
            args: json_doc(d, "roll-simulation", |doc| {
                doc["sheets"]["Roll simulation"]["stop_angle_deg"] = json!(120.0);
            }),
            location: "/sheets/GZ curve/rows/10/heel_deg: ".into(),
        }),
        case!("json: GZ heel as text", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/GZ curve/rows/2/heel_deg",
            json!("twenty")
        )),
        case!("json: GZ initial slope far from GM (warning)", 0, |d| {
            let mut s = jset(
                d,
                "roll-simulation",
                "/sheets/GZ curve/rows/1/gz_calm_m",
                json!(0.4),
            );
            s.args.push("--quiet".into());
            s.args.pop();
            s
        }),
        case!("json: negative quadratic roll damping", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/Roll simulation/roll_damping_quadratic",
            json!(-0.1)
        )),
        case!("json: time step above T_N/20", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/Roll simulation/time_step_s",
            json!(1.0)
        )),
        case!("json: zero realisations", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/Roll simulation/realisations",
            json!(0)
        )),
        case!("json: zero realisations on a condition", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/Conditions/rows/0/realisations",
            json!(0)
        )),
        case!(
            "json: a regular wave above the breaking limit (warning)",
            0,
            |d| jset(
                d,
                "roll-simulation",
                "/sheets/Conditions/rows/3/hs_m",
                json!(20.0)
            )
        ),
        case!("json: an unknown seaway word", 2, |d| jset(
            d,
            "roll-simulation",
            "/sheets/Conditions/rows/0/seaway",
            json!("confused")
        )),
        case!(
            "json: simulated study with realisations_high below realisations",
            2,
            |d| Setup {
                args: json_doc(d, "capsize-risk", |doc| {
                    doc["sheets"]["Capsize risk"]["samples_source"] = json!("simulate");
                    doc["sheets"]["Capsize risk"]["realisations_high"] = json!(5);
                }),
                location: "/sheets/Capsize risk/realisations_high: ".into(),
            }
        ),
        case!("json: simulated study without its GZ curve", 2, |d| Setup {
            args: json_doc(d, "capsize-risk", |doc| {
                doc["sheets"]["Capsize risk"]["samples_source"] = json!("simulate");
                if let Some(o) = doc["sheets"].as_object_mut() {
                    o.remove("GZ curve");
                }
            }),
            location: "/sheets/Capsize risk/samples_source: ".into(),
        }),
        case!(
            "json: simulated study with a time step above T_N/20",
            2,
            |d| Setup {
                args: json_doc(d, "capsize-risk", |doc| {
                    doc["sheets"]["Capsize risk"]["samples_source"] = json!("simulate");
                    doc["sheets"]["Roll model"]["time_step_s"] = json!(1.0);
                }),
                location: "/sheets/Roll model/time_step_s: ".into(),
            }
        ),
        case!("json: wave train with a step that is not uniform", 2, |d| {
            Setup {
                args: json_doc(d, "roll-simulation", |doc| {
                    let rows: Vec<serde_json::Value> = uneven_train()
                        .into_iter()
                        .map(|(t, e)| json!({"time_s": t, "eta_m": e}))
                        .collect();
                    doc["sheets"]["Waves"] = json!({ "rows": rows });
                }),
                location: "/sheets/Waves/rows/50/time_s: ".into(),
            }
        }),
        case!("json: a design crest inside the ramp", 2, |d| Setup {
            args: json_doc(d, "roll-simulation", |doc| {
                doc["sheets"]["Conditions"]["rows"][0]["design_crest_m"] = json!(4.0);
                doc["sheets"]["Conditions"]["rows"][0]["design_time_s"] = json!(10.0);
            }),
            location:
                "/sheets/Conditions/rows/0/design_time_s: the design crest's time 10 s lies outside"
                    .into(),
        }),
        case!("json: measured roll without a wave train", 2, |d| Setup {
            args: json_doc(d, "roll-simulation", |doc| {
                doc["sheets"]["Measured roll"] = json!({ "rows": [{"time_s": 0.0, "roll_deg": 1.0}, {"time_s": 0.5, "roll_deg": 1.2}] });
            }),
            location: "/sheets/Measured roll: a measured roll series needs the wave train".into(),
        }),
        // --- scatter diagrams ---
        case!("json: negative scatter probability", 2, |d| jset(
            d,
            "availability",
            "/sheets/Scatter diag./matrix/p/0/3",
            json!(-3.0)
        )),
        case!("json: text in the scatter diagram", 2, |d| jset(
            d,
            "long-term-vbm",
            "/sheets/Scatter diag./matrix/p/1/4",
            json!("lots")
        )),
        case!("json: scatter periods not increasing", 2, |d| jset(
            d,
            "availability",
            "/sheets/Scatter diag./matrix/tz_s/1",
            json!(1.0)
        )),
        case!("json: a ragged scatter diagram", 2, |d| jset(
            d,
            "availability",
            "/sheets/Scatter diag./matrix/p/0",
            json!([1.0])
        )),
        // --- plugin formulas and variants ---
        case!("json: formula with an unknown variable", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Formulas"] = json!({"formulas": [
                    {"name": "f_x", "expression": "lpp_m + no_such_key", "unit": "m", "description": ""}]});
            }),
            location: "/sheets/Formulas/formulas/0".into(),
        }),
        case!("json: formula syntax error", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Formulas"] = json!({"formulas": [
                    {"name": "syn_x", "expression": "1 +* 2", "unit": "", "description": ""}]});
            }),
            location: "/sheets/Formulas/formulas/0".into(),
        }),
        case!("json: formula cycle", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Formulas"] = json!({"formulas": [
                    {"name": "a_x", "expression": "b_x + 1", "unit": "", "description": ""},
                    {"name": "b_x", "expression": "a_x * 2", "unit": "", "description": ""}]});
            }),
            location: "/sheets/Formulas".into(),
        }),
        case!("json: variant of an unknown key", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Variants"] =
                    json!({"rows": [{"variant": "v1", "key": "lpp_mm", "value": 90.0}]});
            }),
            location: "/sheets/Variants/rows/0/key".into(),
        }),
        case!("json: variant with a negative length", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Variants"] =
                    json!({"rows": [{"variant": "v1", "key": "lpp_m", "value": -5.0}]});
            }),
            location: "/sheets/Variants/rows/0/value".into(),
        }),
        // --- side files named in the document ---
        case!("json: RAO CSV with text in a number column", 2, |d| {
            side(
                d,
                "rao.csv",
                format!("{RAO_HEADER}\n10,0,abc,1,0,1,0,1,0\n").as_bytes(),
            );
            Setup {
                args: json_doc(d, "operability", |doc| {
                    doc["side_files"] = json!({"rao": "rao.csv"})
                }),
                location: "rao.csv".into(),
            }
        }),
        case!("json: samples CSV with a negative maximum", 2, |d| {
            side(
                d,
                "s.csv",
                b"speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n10,90,4.5,8.5,-1\n",
            );
            Setup {
                args: json_doc(d, "capsize-risk", |doc| {
                    doc["side_files"] = json!({"samples": "s.csv"})
                }),
                location: "s.csv!E2:".into(),
            }
        }),
        case!("json: a side file of another kind", 2, |d| {
            side(
                d,
                "s.csv",
                b"speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n10,90,4.5,8.5,1\n",
            );
            Setup {
                args: json_doc(d, "short-term", |doc| {
                    doc["side_files"] = json!({"samples": "s.csv"})
                }),
                location: "/side_files/samples".into(),
            }
        }),
        case!("json: a missing side file", 2, |d| Setup {
            args: json_doc(d, "operability", |doc| doc["side_files"] =
                json!({"rao": "nowhere.csv"})),
            location: "nowhere.csv".into(),
        }),
        case!(
            "json: formula of 32 767 characters (Excel's limit)",
            0,
            |d| {
                let mut s = jformula(d, "long_x", &vec!["1"; 16_384].join("+"));
                s.location = String::new();
                s
            }
        ),
        case!("json: formula nested 101 deep", 2, |d| jformula(
            d,
            "deep_x",
            &format!("{}1{}", "(".repeat(101), ")".repeat(101))
        )),
        case!("json: formula with 30 000 open parentheses", 2, |d| {
            jformula(d, "deep_y", &"(".repeat(30_000))
        }),
        case!("json: formula of 100 kB", 2, |d| jformula(
            d,
            "big_x",
            &vec!["1"; 50_000].join("+")
        )),
        case!("json: formula with 17 prefix minus signs", 2, |d| jformula(
            d,
            "neg_x",
            &format!("{}1", "-".repeat(17))
        )),
        case!("json: formula function with too many arguments", 2, |d| {
            jformula(d, "pi_x", "pi(1, 2, 3)")
        }),
        case!("json: formula of sqrt(-1)", 2, |d| jformula(
            d, "nan_x", "sqrt(-1)"
        )),
        case!("json: formula dividing by zero", 2, |d| jformula(
            d, "inf_x", "1 / 0"
        )),
        case!("json: formula with an unknown function", 2, |d| jformula(
            d,
            "fn_x",
            "frobnicate(1)"
        )),
        case!("json: formula mixing a boolean and a number", 2, |d| {
            jformula(d, "type_x", "true + 1")
        }),
        case!("json: formula with an unbalanced parenthesis", 2, |d| {
            jformula(d, "par_x", "(lpp_m + 1")
        }),
        case!("json: formula named like an input key", 2, |d| {
            let mut s = jformula(d, "lpp_m", "1 + 1");
            s.location = "/sheets/Formulas/formulas/0/name".into();
            s
        }),
        case!("json: variant value as text", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                doc["sheets"]["Variants"] =
                    json!({"rows": [{"variant": "v1", "key": "lpp_m", "value": "long"}]});
            }),
            location: "/sheets/Variants/rows/0/value".into(),
        }),
        case!("json: 201 variants", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                let rows: Vec<serde_json::Value> = (0..201)
                    .map(|i| json!({"variant": format!("v{i}"), "key": "lpp_m", "value": 80.0 + f64::from(i) * 0.01}))
                    .collect();
                doc["sheets"]["Variants"] = json!({ "rows": rows });
            }),
            location: "/sheets/Variants".into(),
        }),
        case!("json: a 101 by 101 scatter", 2, |d| Setup {
            args: json_doc(d, "availability", |doc| {
                let n = 101;
                let hs: Vec<f64> = (0..n).map(|i| 0.5 + f64::from(i)).collect();
                let tz: Vec<f64> = (0..n).map(|i| 2.0 + 0.1 * f64::from(i)).collect();
                let p = vec![vec![1.0; n as usize]; n as usize];
                doc["sheets"]["Scatter diag."]["matrix"] = json!({"hs_m": hs, "tz_s": tz, "p": p});
            }),
            location: "/sheets/Scatter diag.".into(),
        }),
        case!("json: an unknown criteria set", 2, |d| jset(
            d,
            "availability",
            "/sheets/Main/class_criteria",
            json!("no such set")
        )),
        case!("json: negative incidence probability", 2, |d| jset(
            d,
            "availability",
            "/sheets/Incidence distrib./rows/2/probability",
            json!(-0.1)
        )),
        case!("json: cost as text", 2, |d| jset(
            d,
            "availability",
            "/sheets/Cost Data/equipment_cost_eur",
            json!("a lot")
        )),
        case!("json: negative profile probability", 2, |d| jset(
            d,
            "long-term-vbm",
            "/sheets/Operational profile/rows/3/probability",
            json!(-0.5)
        )),
        case!("json: zero operational years", 2, |d| jset(
            d,
            "long-term-vbm",
            "/sheets/Long term VBM/operational_years",
            json!(0.0)
        )),
        case!("json: an unknown location in a criterion", 2, |d| jset(
            d,
            "operability",
            "/sheets/Criteria/rows/2/location",
            json!("crow's nest")
        )),
        case!("json: --json over a side file the document names", 2, |d| {
            let mut s = jside(
                d,
                "capsize-risk",
                "samples",
                "s.csv",
                "speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n10,90,4.5,8.5,1\n",
                "the same file as the input",
            );
            s.args = vec![
                "check".into(),
                p(&d.join("input.json")),
                "--json".into(),
                p(&d.join("s.csv")),
            ];
            s
        }),
        case!("json: RAO CSV with a header only", 2, |d| jside(
            d,
            "operability",
            "rao",
            "rao.csv",
            &format!("{RAO_HEADER}\n"),
            "rao.csv"
        )),
        case!("json: RAO CSV with frequencies not increasing", 2, |d| {
            jside(
                d,
                "operability",
                "rao",
                "rao.csv",
                &format!("{RAO_HEADER}\n10,0,0.8,1,0,1,0,1,0\n10,0,0.4,1,0,1,0,1,0\n"),
                "rao.csv!C3",
            )
        }),
        case!("json: RAO CSV with a NaN amplitude", 2, |d| jside(
            d,
            "operability",
            "rao",
            "rao.csv",
            &format!("{RAO_HEADER}\n10,0,0.4,NaN,0,1,0,1,0\n"),
            "rao.csv!D2"
        )),
        case!("json: RAO CSV that is a directory", 2, |d| {
            std::fs::create_dir(d.join("rao.csv")).expect("mkdir");
            Setup {
                args: json_doc(d, "operability", |doc| {
                    doc["side_files"] = json!({"rao": "rao.csv"})
                }),
                location: "rao.csv".into(),
            }
        }),
        case!("json: samples CSV with a NaN maximum", 2, |d| jside(
            d,
            "capsize-risk",
            "samples",
            "s.csv",
            "speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n10,90,4.5,8.5,NaN\n",
            "s.csv!E2:"
        )),
        case!("json: samples CSV of endless zeros", 2, |d| Setup {
            args: json_doc(d, "capsize-risk", |doc| doc["side_files"] =
                json!({"samples": "/dev/zero"})),
            location: "zero".into(),
        }),
        // --- files and outputs ---
        case!("json: a directory as the document", 2, |d| {
            let f = d.join("folder.json");
            std::fs::create_dir(&f).expect("mkdir");
            Setup {
                args: vec![
                    "check".into(),
                    p(&f),
                    "--json".into(),
                    p(&d.join("errors.json")),
                ],
                location: "folder.json".into(),
            }
        }),
        case!("json: a missing document", 2, |d| Setup {
            args: std_args(d, &d.join("nowhere.json"), &[]),
            location: "nowhere.json".into(),
        }),
        case!("json: --json equal to the input document", 2, |d| {
            let mut s = jst(d, "hs_m", json!(2.0));
            let input = d.join("input.json");
            s.args = vec![
                "run".into(),
                p(&input),
                "-o".into(),
                format!("{}/", d.join("out").display()),
                "--json".into(),
                p(&input),
            ];
            s.location = "--json: the output".into();
            s
        }),
        case!(
            "json: --json another spelling of the input document",
            2,
            |d| {
                let mut s = jst(d, "hs_m", json!(2.0));
                s.args = vec![
                    "check".into(),
                    p(&d.join("input.json")),
                    "--json".into(),
                    format!("{}/./input.json", d.display()),
                ];
                s.location = "--json: the output".into();
                s
            }
        ),
        case!("json: -o a hard link to a side file", 2, |d| {
            // a valid table, so that only the output check can stop the run
            let rows = rao_rows().join("\n");
            side(d, "rao.csv", format!("{RAO_HEADER}\n{rows}\n").as_bytes());
            std::fs::hard_link(d.join("rao.csv"), d.join("link.xlsx")).expect("link");
            Setup {
                args: {
                    let mut a = json_doc(d, "operability", |doc| {
                        doc["side_files"] = json!({"rao": "rao.csv"})
                    });
                    a[3] = p(&d.join("link.xlsx"));
                    a
                },
                location: "link.xlsx".into(),
            }
        }),
        // --- the second round (#31): the document's size, its names ---
        case!("json: five million empty arrays", 2, |d| {
            let body = "[],".repeat(5_000_000);
            let text = format!(r#"{{"kind": "short-term", "junk": [{body} []]}}"#);
            raw_json(
                d,
                &text,
                "more than 4000000 values; at most that many are read",
            )
        }),
        case!("json: a 40 MB array of numbers", 2, |d| {
            let body = "1.5,".repeat(10_000_000);
            let text =
                format!(r#"{{"kind": "short-term", "sheets": {{"Junk": {{"x": [{body} 0]}}}}}}"#);
            raw_json(d, &text, "at line 1 column")
        }),
        case!("json: a UTF-8 byte-order mark", 0, |d| {
            let doc = seakeep::api::template("short-term").expect("template");
            raw_json(d, &format!("\u{feff}{doc}"), "")
        }),
        case!("json: two sheets differing only in case", 2, |d| {
            let args = json_doc(d, "short-term", |doc| {
                let copy = doc["sheets"]["Locations"].clone();
                doc["sheets"]["locations"] = copy;
            });
            Setup {
                args,
                location: "the sheet 'locations' differs only in case from the sheet 'Locations'"
                    .into(),
            }
        }),
        case!("json: a key given twice in two cases", 2, |d| jst(
            d,
            "LPP_M",
            json!(100.0)
        )),
        case!("json: a misspelt column in a list row", 2, |d| jset(
            d,
            "short-term",
            "/sheets/Locations/rows/0/freebord_m",
            json!(5.0)
        )),
        case!("json: 50 001 plugin formulas", 2, |d| Setup {
            args: json_doc(d, "short-term", |doc| {
                let fs: Vec<serde_json::Value> = (0..50_001)
                    .map(|i| json!({"name": format!("f{i}"), "expression": "1", "unit": "", "description": ""}))
                    .collect();
                doc["sheets"]["Formulas"] = json!({ "formulas": fs });
            }),
            location: "/sheets/Formulas/formulas/50000/name: 50001 plugin formulas; at most 50000"
                .into(),
        }),
        case!("json: 62 formulas at Excel's cell limit", 2, |d| {
            Setup {
            args: json_doc(d, "short-term", |doc| {
                let long = format!("1{}", "+1".repeat(16_383));
                let fs: Vec<serde_json::Value> = (0..62)
                    .map(|i| json!({"name": format!("g{i}"), "expression": long, "unit": "", "description": ""}))
                    .collect();
                doc["sheets"]["Formulas"] = json!({ "formulas": fs });
            }),
            location: "/sheets/Formulas/formulas/61/expression: formula 'g61': the expressions up to this one hold"
                .into(),
        }
        }),
        case!("json: arrays nested 10 000 deep", 2, |d| {
            let text = format!(
                r#"{{"kind": "short-term", "sheets": {{"Junk": {{"x": {}{}}}}}}}"#,
                "[".repeat(10_000),
                "]".repeat(10_000)
            );
            raw_json(d, &text, "recursion limit exceeded at line 1 column")
        }),
        case!("json: a 300 MiB (sparse) document", 2, |d| {
            let input = d.join("input.json");
            let f = std::fs::File::create(&input).expect("create");
            f.set_len(300 << 20).expect("sparse");
            Setup {
                args: std_args(d, &input, &[]),
                location: "input.json is 300 MiB; a JSON input document of at most 256 MiB is read"
                    .into(),
            }
        }),
        case!("json: a named pipe as the input", 2, |d| {
            let input = d.join("input.json");
            let made = std::process::Command::new("mkfifo")
                .arg(&input)
                .status()
                .expect("mkfifo");
            assert!(made.success());
            Setup {
                args: std_args(d, &input, &[]),
                location: "is not a regular file (a pipe, a socket or a device)".into(),
            }
        }),
        case!("json: the signature sheet removed", 2, |d| Setup {
            // found by the JSON fuzz target: the document names its kind, so this is that
            // kind's missing sheet at /sheets/Main, not an unknown workbook
            args: json_doc(d, "availability", |doc| {
                doc["sheets"]
                    .as_object_mut()
                    .expect("sheets")
                    .remove("Main");
            }),
            location: "/sheets/Main: the required sheet 'Main' is missing".into(),
        }),
        case!("json: duplicate key", 2, |d| raw_json(
            d,
            r#"{"kind": "short-term", "sheets": {"Short_term_stat": {"lpp_m": 88.0, "lpp_m": 90.0}}}"#,
            "the key 'lpp_m' is given twice"
        )),
        case!("json: --json into a missing folder", 1, |d| {
            let mut s = jst(d, "hs_m", json!(2.0));
            let missing = d.join("missing").join("x.json");
            s.args[5] = p(&missing);
            s.location = "x.json".into();
            s
        }),
        case!("json: --json a directory", 1, |d| {
            let mut s = jst(d, "hs_m", json!(2.0));
            let j = d.join("j");
            std::fs::create_dir(&j).expect("mkdir");
            s.args[5] = p(&j);
            s.location = "j".into();
            s
        }),
        case!("json: -o an existing file with a slash", 1, |d| {
            let mut s = jst(d, "hs_m", json!(2.0));
            let f = side(d, "plain", b"x");
            s.args[3] = format!("{}/", p(&f));
            s.location = "plain".into();
            s
        }),
        // --- the document itself ---
        case!("json: not JSON", 2, |d| raw_json(
            d,
            "{\"kind\": \"short-term\",",
            "input.json is not a JSON document"
        )),
        case!("json: an empty file", 2, |d| raw_json(
            d,
            "",
            "input.json is not a JSON document"
        )),
        case!("json: an array, not an object", 2, |d| raw_json(
            d,
            "[1, 2]",
            "must be an object"
        )),
        case!("json: no kind", 2, |d| raw_json(
            d,
            r#"{"sheets": {}}"#,
            "/kind"
        )),
        case!("json: an unknown kind", 2, |d| raw_json(
            d,
            r#"{"kind": "long-range", "sheets": {}}"#,
            "/kind: 'long-range' is not a kind"
        )),
        case!("json: sheets not an object", 2, |d| raw_json(
            d,
            r#"{"kind": "short-term", "sheets": [1]}"#,
            "/sheets"
        )),
        case!("json: a number beyond f64", 2, |d| raw_json(
            d,
            r#"{"kind": "short-term", "sheets": {"Short_term_stat": {"lpp_m": 1e400}}}"#,
            "input.json is not a JSON document"
        )),
        case!("json: an unknown sheet", 2, |d| jset(
            d,
            "short-term",
            "/sheets/Short_term_stats",
            json!({"lpp_m": 88.0})
        )),
    ]
}

fn corpus() -> Vec<Hostile> {
    macro_rules! case {
        ($name:literal, $exit:expr, $build:expr) => {
            Hostile {
                name: $name,
                exit: $exit,
                build: $build,
            }
        };
    }
    vec![
        // --- parameter values (short-term) ---
        // --- batches (#31) ---
        case!("batch: --jobs 100000", 2, |d| {
            let input = d.join("in");
            std::fs::create_dir_all(&input).expect("mkdir");
            save(&template("short-term"), &input.join("x.xlsx"));
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "--jobs".into(),
                    "100000".into(),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                ],
                location: "--jobs 100000: give 1 to".into(),
            }
        }),
        case!(
            "batch: a shard's output onto another shard's input",
            2,
            |d| {
                let input = d.join("in");
                std::fs::create_dir_all(&input).expect("mkdir");
                save(&template("short-term"), &input.join("a.xlsx"));
                save(&template("availability"), &input.join("a.results.xlsx"));
                Setup {
                    args: vec![
                        "run".into(),
                        p(&input.join("a.xlsx")),
                        p(&input.join("a.results.xlsx")),
                        "--shard".into(),
                        "1/2".into(),
                        "-o".into(),
                        format!("{}/", input.display()),
                    ],
                    location: "a.results.xlsx".into(),
                }
            }
        ),
        case!("batch: --recursive through two link loops", 0, |d| {
            let input = d.join("in");
            std::fs::create_dir_all(input.join("sub")).expect("mkdir");
            save(&template("short-term"), &input.join("x.xlsx"));
            std::os::unix::fs::symlink(&input, input.join("loop1")).expect("link");
            std::os::unix::fs::symlink(&input, input.join("sub/loop2")).expect("link");
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "--recursive".into(),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                ],
                location: String::new(),
            }
        }),
        case!("batch: an input named like a result", 0, |d| {
            let input = d.join("in");
            std::fs::create_dir_all(&input).expect("mkdir");
            for name in ["a.xlsx", "hull.results.v2.xlsx", "a.results.xlsx"] {
                save(&template("short-term"), &input.join(name));
            }
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                ],
                location: "a.results.xlsx is not run: it is named like a seakeep result".into(),
            }
        }),
        case!(
            "merge-summaries: one shard twice with different rows",
            2,
            |d| {
                // shard 1/2 of two different batches, each in its own folder
                let mut dirs = Vec::new();
                for (i, names) in [["a.xlsx", "b.xlsx"], ["c.xlsx", "e.xlsx"]]
                    .iter()
                    .enumerate()
                {
                    let input = d.join(format!("in{i}"));
                    std::fs::create_dir_all(&input).expect("mkdir");
                    for n in names {
                        save(&template("short-term"), &input.join(n));
                    }
                    let out = d.join(format!("shard{i}"));
                    let (code, _, err) = run(&[
                        "run",
                        &p(&input),
                        "--shard",
                        "1/2",
                        "-o",
                        &p(&out),
                        "--quiet",
                    ]);
                    assert_eq!(code, 0, "{err}");
                    dirs.push(p(&out));
                }
                Setup {
                    args: vec![
                        "merge-summaries".into(),
                        dirs[0].clone(),
                        dirs[1].clone(),
                        "-o".into(),
                        p(&d.join("merged")),
                    ],
                    location: "shard 1 of 2 is given twice with different content".into(),
                }
            }
        ),
        case!("a workbook of 10 001 parts", 2, |d| {
            let names: Vec<String> = (0..10_001).map(|i| format!("xl/media/p{i}.bin")).collect();
            let parts: Vec<(&str, &[u8])> = names.iter().map(|n| (n.as_str(), &b"x"[..])).collect();
            rezipped_template(
                d,
                "input.xlsx",
                |_, c| c,
                &parts,
                "parts (zip entries); a workbook of at most 10000 is read",
            )
        }),
        // --- the file's parts (#31) ---
        case!("a sheet part inflating to 300 MiB of white space", 2, |d| {
            let pad = vec![b' '; 300 << 20];
            rezipped_template(
                d,
                "input.xlsx",
                |n, c| pad_sheet(n, c, &pad),
                &[],
                "'xl/worksheets/sheet1.xml' inflates to more than 256 MiB",
            )
        }),
        case!("parts inflating to more than 1 GiB together", 2, |d| {
            let pad = vec![b' '; 200 << 20];
            let parts: Vec<(String, &[u8])> = (0..6)
                .map(|i| (format!("xl/media/pad{i}.bin"), pad.as_slice()))
                .collect();
            let parts: Vec<(&str, &[u8])> = parts.iter().map(|(n, c)| (n.as_str(), *c)).collect();
            rezipped_template(
                d,
                "input.xlsx",
                |_, c| c,
                &parts,
                "more than 1024 MiB together",
            )
        }),
        case!("an .xlsm with macros", 0, |d| rezipped_template(
            d,
            "input.xlsm",
            |_, c| c,
            &[(
                "xl/vbaProject.bin",
                b"\xd0\xcf\x11\xe0 macros that are never run"
            )],
            "input.xlsm carries macros (VBA); they were not run"
        )),
        case!(
            "Lpp 1e-300 m (a NaN result before its lower bound)",
            2,
            |d| st(d, "lpp_m", Out::Number(1e-300))
        ),
        case!("operator CG 1e-300 m above the deck", 2, |d| st(
            d,
            "operator_cg_height_m",
            Out::Number(1e-300)
        )),
        case!("a point far outside the hull (short-term)", 0, |d| {
            let mut s = st(d, "point_y_m", Out::Number(-40.0));
            s.location = "location 'point' (x 75 m, y -40 m, z 7.5 m) lies outside the hull".into();
            s
        }),
        case!("text in a number cell", 2, |d| st(d, "lpp_m", text("abc"))),
        case!("number as text with a unit", 2, |d| st(
            d,
            "lpp_m",
            text("88 m")
        )),
        case!("boolean in a number cell", 2, |d| st(
            d,
            "lpp_m",
            Out::Bool(true)
        )),
        case!("zero length", 2, |d| st(d, "lpp_m", Out::Number(0.0))),
        case!("negative Hs", 2, |d| st(d, "hs_m", Out::Number(-1.0))),
        case!("NaN typed as text", 2, |d| st(d, "speed_kn", text("NaN"))),
        case!("inf typed as text", 2, |d| st(d, "hs_m", text("inf"))),
        case!("speed 1e308 kn", 2, |d| st(
            d,
            "speed_kn",
            Out::Number(1e308)
        )),
        case!("speed 1e6 kn", 2, |d| st(d, "speed_kn", Out::Number(1e6))),
        case!("Hs 1e200 m", 2, |d| st(d, "hs_m", Out::Number(1e200))),
        case!("Tz 1e-300 s", 2, |d| st(d, "tz_s", Out::Number(1e-300))),
        case!("Lpp 1e308 m", 2, |d| st(d, "lpp_m", Out::Number(1e308))),
        case!("heading as a word", 2, |d| st(
            d,
            "heading_deg",
            text("head")
        )),
        case!("enumeration word misspelt", 2, |d| st(
            d,
            "smith_factor",
            text("fuller")
        )),
        case!("yes/no word unknown", 2, |d| st(
            d,
            "active_stabilisation",
            text("maybe")
        )),
        case!("roll split above the water-plane coefficient", 2, |d| st(
            d,
            "roll_split",
            Out::Number(0.9)
        )),
        // beyond the plausible ±1 000 m (a point far outside the hull within it is a warning)
        case!("point 1000 km aft", 2, |d| st(
            d,
            "point_x_m",
            Out::Number(-1e6)
        )),
        case!("gamma of zero", 2, |d| st(d, "gamma", Out::Number(0.0))),
        case!("missing required key", 2, |d| {
            let mut s = template("short-term");
            remove_param(&mut s, "Short_term_stat", "lpp_m");
            book(d, &s, "lpp_m".into())
        }),
        case!("duplicate key", 2, |d| {
            let mut s = template("short-term");
            let first = key_row(&s, "Short_term_stat", "tz_s") + 1;
            let row = key_row(&s, "Short_term_stat", "operator_cg_height_m") + 1;
            put(&mut s, "Short_term_stat", row, 0, text("tz_s"));
            put(&mut s, "Short_term_stat", row, 2, Out::Number(7.0));
            book(d, &s, format!("Short_term_stat!A{first}"))
        }),
        case!("unknown key", 2, |d| {
            let mut s = template("short-term");
            let row = key_row(&s, "Short_term_stat", "operator_cg_height_m") + 1;
            put(&mut s, "Short_term_stat", row, 0, text("hs_mm"));
            put(&mut s, "Short_term_stat", row, 2, Out::Number(1.0));
            book(d, &s, format!("Short_term_stat!A{}", row + 1))
        }),
        case!("displacement contradicts the block coefficient", 2, |d| {
            let mut s = template("short-term");
            set_param(
                &mut s,
                "Short_term_stat",
                "displacement_t",
                Out::Number(9000.0),
            );
            let row = key_row(&s, "Short_term_stat", "displacement_t") + 1;
            book(d, &s, format!("Short_term_stat!C{row}"))
        }),
        case!("formula cell without a cached value", 2, |d| {
            let s = template("short-term");
            let row = key_row(&s, "Short_term_stat", "lpp_m");
            let input = d.join("input.xlsx");
            save_with_uncached_formula(&s, &input, ("Short_term_stat", row, 2), "40+48");
            Setup {
                args: std_args(d, &input, &[]),
                location: format!("Short_term_stat!C{}", row + 1),
            }
        }),
        case!("location with text coordinates", 2, |d| list_cell(
            d,
            "short-term",
            "Locations",
            "name",
            0,
            1,
            text("forward")
        )),
        // beyond the plausible ±1 000 m of a coordinate: at its cell
        case!("location 1000 km aft", 2, |d| list_cell(
            d,
            "short-term",
            "Locations",
            "name",
            1,
            1,
            Out::Number(-1e6),
        )),
        // --- plugin formulas ---
        case!("formula cycle", 2, |d| {
            let mut s = template("short-term");
            add_formulas(&mut s, &[("a_x", "b_x + 1"), ("b_x", "a_x * 2")]);
            book(d, &s, "Formulas!".into())
        }),
        case!("formula with an unknown variable", 2, |d| formula(
            d,
            "f_x",
            "lpp_m + no_such_key"
        )),
        case!("formula of 32 767 characters (Excel's limit)", 0, |d| {
            let e = vec!["1"; 16_384].join("+");
            assert_eq!(e.len(), 32_767);
            let mut s = formula(d, "long_x", &e);
            s.location = String::new();
            s
        }),
        case!("formula nested 101 deep", 2, |d| {
            let e = format!("{}1{}", "(".repeat(101), ")".repeat(101));
            formula(d, "deep_x", &e)
        }),
        case!("formula with 30 000 open parentheses", 2, |d| {
            formula(d, "deep_y", &"(".repeat(30_000))
        }),
        case!("formula of 100 kB (a hand-made file)", 2, |d| {
            oversized_formula(d, &vec!["1"; 50_000].join("+"))
        }),
        case!(
            "formula with 100 000 open parentheses (a hand-made file)",
            2,
            |d| { oversized_formula(d, &"(".repeat(100_000)) }
        ),
        case!("formula with 17 prefix minus signs", 2, |d| {
            formula(d, "neg_x", &format!("{}1", "-".repeat(17)))
        }),
        case!("formula function with too many arguments", 2, |d| formula(
            d,
            "pi_x",
            "pi(1, 2, 3)"
        )),
        case!("formula of sqrt(-1)", 2, |d| formula(
            d, "nan_x", "sqrt(-1)"
        )),
        case!("formula dividing by zero", 2, |d| formula(
            d, "inf_x", "1 / 0"
        )),
        case!("formula with an unknown function", 2, |d| formula(
            d,
            "fn_x",
            "frobnicate(1)"
        )),
        case!("formula mixing a boolean and a number", 2, |d| formula(
            d, "type_x", "true + 1"
        )),
        case!("formula syntax error", 2, |d| formula(d, "syn_x", "1 +* 2")),
        case!("formula with an unbalanced parenthesis", 2, |d| formula(
            d,
            "par_x",
            "(lpp_m + 1"
        )),
        case!("formula named like an input key", 2, |d| {
            let mut s = formula(d, "lpp_m", "1 + 1");
            s.location = s.location.replace("Formulas!B", "Formulas!A");
            s
        }),
        case!("formula as a criterion", 2, |d| {
            let mut s = template("operability");
            let e = format!("{}1{}", "(".repeat(200), ")".repeat(200));
            add_formulas(&mut s, &[("deep_c", &e)]);
            let row = key_row(&s, "Formulas", "Name") + 2;
            book(d, &s, format!("Formulas!B{row}"))
        }),
        // --- variants ---
        case!("variant of an unknown key", 2, |d| variants(
            d,
            "short-term",
            &[("v1", "lpp_mm", Out::Number(90.0))],
            'B'
        )),
        case!("variant value as text", 2, |d| variants(
            d,
            "short-term",
            &[("v1", "lpp_m", text("long"))],
            'C'
        )),
        case!("variant with a negative length", 2, |d| variants(
            d,
            "short-term",
            &[("v1", "lpp_m", Out::Number(-5.0))],
            'C'
        )),
        case!("variant with a deeply nested formula", 2, |d| {
            let mut s = template("short-term");
            let e = format!("{}1{}", "(".repeat(500), ")".repeat(500));
            add_formulas(&mut s, &[("deep_v", &e)]);
            let header = key_row(&s, "Variants", "variant");
            put(&mut s, "Variants", header + 1, 0, text("v1"));
            put(&mut s, "Variants", header + 1, 1, text("lpp_m"));
            put(&mut s, "Variants", header + 1, 2, Out::Number(90.0));
            book(d, &s, "Formulas!B".into())
        }),
        case!("201 variants", 2, |d| {
            let mut s = template("short-term");
            let header = key_row(&s, "Variants", "variant");
            for i in 0..201u32 {
                put(
                    &mut s,
                    "Variants",
                    header + 1 + i,
                    0,
                    text(&format!("v{i}")),
                );
                put(&mut s, "Variants", header + 1 + i, 1, text("lpp_m"));
                put(
                    &mut s,
                    "Variants",
                    header + 1 + i,
                    2,
                    Out::Number(80.0 + f64::from(i) * 0.01),
                );
            }
            book(d, &s, "Variants".into())
        }),
        // --- files ---
        case!("empty file", 2, |d| {
            let f = side(d, "input.xlsx", b"");
            Setup {
                args: std_args(d, &f, &[]),
                location: "input.xlsx".into(),
            }
        }),
        case!("random bytes named .xlsx", 2, |d| {
            let bytes: Vec<u8> = (0..4096u32)
                .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
                .collect();
            let f = side(d, "input.xlsx", &bytes);
            Setup {
                args: std_args(d, &f, &[]),
                location: "input.xlsx".into(),
            }
        }),
        case!("truncated workbook", 2, |d| {
            let full = d.join("full.tmpbook");
            save(&template("short-term"), &full);
            let bytes = std::fs::read(&full).expect("read");
            std::fs::remove_file(&full).expect("remove");
            let f = side(d, "input.xlsx", &bytes[..bytes.len() / 2]);
            Setup {
                args: std_args(d, &f, &[]),
                location: "input.xlsx".into(),
            }
        }),
        case!("random bytes named .ods", 2, |d| {
            let f = side(d, "input.ods", b"PK\x03\x04 not really a zip");
            Setup {
                args: std_args(d, &f, &[]),
                location: "input.ods".into(),
            }
        }),
        case!("random bytes named .xls", 2, |d| {
            let f = side(d, "input.xls", &[0xD0, 0xCF, 0x11, 0xE0, 1, 2, 3]);
            Setup {
                args: std_args(d, &f, &[]),
                location: "input.xls".into(),
            }
        }),
        case!("a CSV given as the workbook", 2, |d| {
            let f = side(d, "input.csv", b"lpp_m,88\n");
            Setup {
                args: std_args(d, &f, &[]),
                location: "input.csv".into(),
            }
        }),
        case!("a directory as the workbook", 2, |d| {
            let f = d.join("folder.xlsx");
            std::fs::create_dir(&f).expect("mkdir");
            Setup {
                args: std_args(d, &f, &[]),
                location: "folder.xlsx".into(),
            }
        }),
        case!("a missing workbook", 2, |d| Setup {
            args: std_args(d, &d.join("nowhere.xlsx"), &[]),
            location: "nowhere.xlsx".into(),
        }),
        case!("no signature sheet", 2, |d| {
            let mut s = SheetOut::new("Notes");
            s.put(
                0,
                0,
                seakeep::workbook::write::CellOut::new(
                    "hello",
                    seakeep::workbook::write::Fill::Input,
                ),
            );
            book(d, &[s], "Short_term_stat".into())
        }),
        case!("a stray cell at the corner of the grid", 0, |d| {
            let mut s = template("short-term");
            put(&mut s, "Short_term_stat", 1_048_575, 16_383, text("note"));
            book(d, &s, String::new())
        }),
        case!("a misspelt optional sheet", 0, |d| {
            let mut s = template("short-term");
            add_formulas(&mut s, &[("margin_deg", "25 - roll_max_deg")]);
            for sheet in s.iter_mut().filter(|x| x.name == "Formulas") {
                sheet.name = "Formulás".into();
            }
            book(d, &s, "'Formulás'".into())
        }),
        case!("a workbook holding the sheets of two kinds", 2, |d| {
            let mut s = template("short-term");
            s.extend(
                template("capsize-risk")
                    .into_iter()
                    .filter(|x| x.name == "Capsize risk"),
            );
            book(d, &s, "Capsize risk".into())
        }),
        // --- scatter diagrams and lists (availability, long-term, capsize) ---
        case!("negative scatter probability", 2, |d| scatter_cell(
            d,
            "availability",
            1,
            4,
            Out::Number(-3.0)
        )),
        case!("text in the scatter diagram", 2, |d| scatter_cell(
            d,
            "long-term-vbm",
            2,
            5,
            text("lots")
        )),
        case!("scatter periods not increasing", 2, |d| scatter_cell(
            d,
            "availability",
            0,
            3,
            Out::Number(1.0)
        )),
        case!("a 101 by 101 scatter", 2, |d| big_scatter(
            d,
            "availability",
            101
        )),
        case!("a 101 by 101 scatter (long-term)", 2, |d| big_scatter(
            d,
            "long-term-vbm",
            101
        )),
        case!("an unknown criteria set", 2, |d| param(
            d,
            "availability",
            "Main",
            "class_criteria",
            text("no such set")
        )),
        case!("an unknown location kind", 2, |d| list_cell(
            d,
            "availability",
            "Locations",
            "name",
            0,
            1,
            text("diagonal")
        )),
        case!("negative incidence probability", 2, |d| list_cell(
            d,
            "availability",
            "Incidence distrib.",
            "heading_deg",
            2,
            1,
            Out::Number(-0.1)
        )),
        case!("cost as text", 2, |d| param(
            d,
            "availability",
            "Cost Data",
            "equipment_cost_eur",
            text("a lot")
        )),
        case!("negative profile probability", 2, |d| list_cell(
            d,
            "long-term-vbm",
            "Operational profile",
            "hs_from_m",
            3,
            4,
            Out::Number(-0.5)
        )),
        case!("zero operational years", 2, |d| param(
            d,
            "long-term-vbm",
            "Long term VBM",
            "operational_years",
            Out::Number(0.0)
        )),
        case!("an unknown response in a criterion", 2, |d| list_cell(
            d,
            "operability",
            "Criteria",
            "mission",
            0,
            1,
            text("yaw_rate")
        )),
        case!("an unknown location in a criterion", 2, |d| list_cell(
            d,
            "operability",
            "Criteria",
            "mission",
            2,
            2,
            text("crow's nest")
        )),
        case!("a negative criterion limit", 2, |d| list_cell(
            d,
            "operability",
            "Criteria",
            "mission",
            1,
            4,
            Out::Number(-1.0)
        )),
        case!("a negative speed", 2, |d| list_cell(
            d,
            "operability",
            "Speeds",
            "speed_kn",
            0,
            0,
            Out::Number(-10.0)
        )),
        case!("exposure of 1e308 h", 2, |d| param(
            d,
            "capsize-risk",
            "Capsize risk",
            "exposure_duration_h",
            Out::Number(1e308)
        )),
        case!("fit_min_points not an integer", 2, |d| param(
            d,
            "capsize-risk",
            "Capsize risk",
            "fit_min_points",
            Out::Number(2.5)
        )),
        case!("a negative maximum roll sample", 2, |d| list_cell(
            d,
            "capsize-risk",
            "Samples",
            "speed_kn",
            4,
            4,
            Out::Number(-2.0)
        )),
        // --- the roll simulation and the simulated capsize study ---
        case!("GZ heels not ascending", 2, |d| list_cell(
            d,
            "roll-simulation",
            "GZ curve",
            "heel_deg",
            3,
            0,
            Out::Number(5.0)
        )),
        case!("GZ curve not starting at 0", 2, |d| list_cell(
            d,
            "roll-simulation",
            "GZ curve",
            "heel_deg",
            0,
            0,
            Out::Number(1.0)
        )),
        case!("GZ curve not reaching the stop angle", 2, |d| {
            let mut s = template("roll-simulation");
            set_param(
                &mut s,
                "Roll simulation",
                "stop_angle_deg",
                Out::Number(120.0),
            );
            let last = *list_rows(&s, "GZ curve", "heel_deg").last().expect("rows");
            book(d, &s, format!("GZ curve!A{}", last + 1))
        }),
        case!("GZ heel as text", 2, |d| list_cell(
            d,
            "roll-simulation",
            "GZ curve",
            "heel_deg",
            2,
            0,
            text("twenty")
        )),
        case!("GZ initial slope far from GM (warning)", 0, |d| {
            let mut s = template("roll-simulation");
            let r = list_rows(&s, "GZ curve", "heel_deg");
            put(&mut s, "GZ curve", r[1], 1, Out::Number(0.4));
            book(d, &s, format!("GZ curve!B{}", r[1] + 1))
        }),
        case!("negative quadratic roll damping", 2, |d| param(
            d,
            "roll-simulation",
            "Roll simulation",
            "roll_damping_quadratic",
            Out::Number(-0.1)
        )),
        case!("time step above T_N/20", 2, |d| param(
            d,
            "roll-simulation",
            "Roll simulation",
            "time_step_s",
            Out::Number(1.0)
        )),
        case!("zero realisations", 2, |d| param(
            d,
            "roll-simulation",
            "Roll simulation",
            "realisations",
            Out::Number(0.0)
        )),
        case!("zero realisations on a condition", 2, |d| list_cell(
            d,
            "roll-simulation",
            "Conditions",
            "speed_kn",
            0,
            4,
            Out::Number(0.0)
        )),
        case!(
            "a regular wave above the breaking limit (warning)",
            0,
            |d| list_cell(
                d,
                "roll-simulation",
                "Conditions",
                "speed_kn",
                3,
                2,
                Out::Number(20.0)
            )
        ),
        case!("an unknown seaway word", 2, |d| list_cell(
            d,
            "roll-simulation",
            "Conditions",
            "speed_kn",
            0,
            5,
            text("confused")
        )),
        case!(
            "simulated study: realisations_high below realisations",
            2,
            |d| {
                let mut s = template("capsize-risk");
                set_param(&mut s, "Capsize risk", "samples_source", text("simulate"));
                set_param(
                    &mut s,
                    "Capsize risk",
                    "realisations_high",
                    Out::Number(5.0),
                );
                let row = key_row(&s, "Capsize risk", "realisations_high") + 1;
                book(d, &s, format!("Capsize risk!C{row}"))
            }
        ),
        case!("simulated study without its GZ curve", 2, |d| {
            let mut s = template("capsize-risk");
            set_param(&mut s, "Capsize risk", "samples_source", text("simulate"));
            s.retain(|x| x.name != "GZ curve");
            let row = key_row(&s, "Capsize risk", "samples_source") + 1;
            book(d, &s, format!("Capsize risk!C{row}"))
        }),
        case!("simulated study with a time step above T_N/20", 2, |d| {
            let mut s = template("capsize-risk");
            set_param(&mut s, "Capsize risk", "samples_source", text("simulate"));
            set_param(&mut s, "Roll model", "time_step_s", Out::Number(1.0));
            let row = key_row(&s, "Roll model", "time_step_s") + 1;
            book(d, &s, format!("Roll model!C{row}"))
        }),
        case!("simulated study with --samples", 2, |d| {
            let mut s = template("capsize-risk");
            set_param(&mut s, "Capsize risk", "samples_source", text("simulate"));
            let row = key_row(&s, "Capsize risk", "samples_source") + 1;
            let input = d.join("input.xlsx");
            save(&s, &input);
            let csv = side(
                d,
                "samples.csv",
                b"speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n",
            );
            Setup {
                args: std_args(d, &input, &["--samples".into(), p(&csv)]),
                location: format!("Capsize risk!C{row}"),
            }
        }),
        case!("--samples-out onto the input", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("capsize-risk"), &input);
            Setup {
                args: std_args(d, &input, &["--samples-out".into(), p(&input)]),
                location: "--samples-out".into(),
            }
        }),
        case!("--samples-out of a study from samples", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("capsize-risk"), &input);
            Setup {
                args: std_args(d, &input, &["--samples-out".into(), p(&d.join("s.csv"))]),
                location: "simulated no samples".into(),
            }
        }),
        case!("--waves-out onto the input", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("roll-simulation"), &input);
            Setup {
                args: std_args(d, &input, &["--waves-out".into(), p(&input)]),
                location: "--waves-out".into(),
            }
        }),
        case!("--waves-out of a run without a design crest", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("roll-simulation"), &input);
            Setup {
                args: std_args(d, &input, &["--waves-out".into(), p(&d.join("w.csv"))]),
                location: "made no tailored sequence".into(),
            }
        }),
        case!("wave train with a step that is not uniform", 2, |d| {
            let mut s = template("roll-simulation");
            let header = key_row(&s, "Waves", "time_s");
            for (i, (t, e)) in (0u32..).zip(uneven_train()) {
                put(&mut s, "Waves", header + 1 + i, 0, Out::Number(t));
                put(&mut s, "Waves", header + 1 + i, 1, Out::Number(e));
            }
            book(d, &s, format!("Waves!A{}", header + 1 + 50 + 1))
        }),
        case!("--waves CSV with a step that is not uniform", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("roll-simulation"), &input);
            let mut text = String::from("time_s,eta_m\n");
            for (t, e) in uneven_train() {
                text.push_str(&format!("{t},{e}\n"));
            }
            let csv = side(d, "waves.csv", text.as_bytes());
            Setup {
                args: std_args(d, &input, &["--waves".into(), p(&csv)]),
                location: "waves.csv!A52".into(),
            }
        }),
        case!("--waves CSV with a text elevation", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("roll-simulation"), &input);
            let csv = side(
                d,
                "waves.csv",
                b"time_s,eta_m\n0,0.1\n0.5,0.2\n1,high\n1.5,0.1\n",
            );
            Setup {
                args: std_args(d, &input, &["--waves".into(), p(&csv)]),
                location: "waves.csv!B4".into(),
            }
        }),
        case!("wave train shorter than two peak periods", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("roll-simulation"), &input);
            let mut text = String::from("time_s,eta_m\n");
            for i in 0..30 {
                let t = f64::from(i) * 0.5;
                text.push_str(&format!(
                    "{t},{}\n",
                    (2.0 * std::f64::consts::PI * t / 15.0).cos()
                ));
            }
            let csv = side(d, "waves.csv", text.as_bytes());
            Setup {
                args: std_args(d, &input, &["--waves".into(), p(&csv)]),
                location: "waves.csv: the wave train lasts 15.0 s, less than two peak periods"
                    .into(),
            }
        }),
        case!("--measured CSV with time going back", 2, |d| {
            let mut s = template("roll-simulation");
            let header = key_row(&s, "Waves", "time_s");
            for i in 0..200u32 {
                let t = f64::from(i) * 0.5;
                put(&mut s, "Waves", header + 1 + i, 0, Out::Number(t));
                put(
                    &mut s,
                    "Waves",
                    header + 1 + i,
                    1,
                    Out::Number((t / 2.0).cos()),
                );
            }
            let input = d.join("input.xlsx");
            save(&s, &input);
            let csv = side(
                d,
                "roll.csv",
                b"time_s,roll_deg\n0,1\n0.5,1.2\n0.4,1.1\n1,0.9\n",
            );
            Setup {
                args: std_args(d, &input, &["--measured".into(), p(&csv)]),
                location: "roll.csv!A4".into(),
            }
        }),
        case!("--measured without a wave train", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("roll-simulation"), &input);
            let csv = side(d, "roll.csv", b"time_s,roll_deg\n0,1\n0.5,1.2\n");
            Setup {
                args: std_args(d, &input, &["--measured".into(), p(&csv)]),
                location: "roll.csv: a measured roll series needs the wave train".into(),
            }
        }),
        // --- side CSV files ---
        case!("RAO CSV with a header only", 2, |d| {
            let f = side(d, "rao.csv", format!("{RAO_HEADER}\n").as_bytes());
            with_rao(d, &f, "rao.csv")
        }),
        case!("RAO CSV with text in a number column", 2, |d| {
            let f = side(
                d,
                "rao.csv",
                format!("{RAO_HEADER}\n10,0,abc,1,0,1,0,1,0\n").as_bytes(),
            );
            with_rao(d, &f, "rao.csv!C2")
        }),
        case!("RAO CSV without the frequency column", 2, |d| {
            let f = side(
                d,
                "rao.csv",
                b"speed_kn,heading_deg,heave_amp_m_m\n10,0,1\n",
            );
            with_rao(d, &f, "rao.csv")
        }),
        case!("RAO CSV with frequencies not increasing", 2, |d| {
            let f = side(
                d,
                "rao.csv",
                format!("{RAO_HEADER}\n10,0,0.8,1,0,1,0,1,0\n10,0,0.4,1,0,1,0,1,0\n").as_bytes(),
            );
            with_rao(d, &f, "rao.csv!C3")
        }),
        case!("RAO CSV with a NaN amplitude", 2, |d| {
            let f = side(
                d,
                "rao.csv",
                format!("{RAO_HEADER}\n10,0,0.4,NaN,0,1,0,1,0\n").as_bytes(),
            );
            with_rao(d, &f, "rao.csv!D2")
        }),
        case!("RAO CSV that is a directory", 2, |d| {
            let f = d.join("rao.csv");
            std::fs::create_dir(&f).expect("mkdir");
            with_rao(d, &f, "rao.csv")
        }),
        case!("RAO CSV that is missing", 2, |d| with_rao(
            d,
            &d.join("missing.csv"),
            "missing.csv"
        )),
        case!("RAO CSV of endless zeros", 2, |d| with_rao(
            d,
            Path::new("/dev/zero"),
            "zero"
        )),
        case!("RAO CSV with a line over 1 MiB", 2, |d| {
            let mut s = format!("{RAO_HEADER}\n10,0,0.4,1,0,1,0,1,0,");
            s.push_str(&"9".repeat(1 << 21));
            s.push('\n');
            let f = side(d, "rao.csv", s.as_bytes());
            with_rao(d, &f, "rao.csv")
        }),
        case!("RAO CSV of 500 001 rows", 2, |d| {
            let mut s = format!("{RAO_HEADER}\n");
            for i in 0..500_001u32 {
                s.push_str(&format!("10,0,{},1,0,1,0,1,0\n", 0.1 + f64::from(i) * 1e-5));
            }
            let f = side(d, "rao.csv", s.as_bytes());
            with_rao(d, &f, "rao.csv")
        }),
        case!("RAO CSV from Excel: BOM, quotes, CRLF", 0, |d| {
            let quoted: String = rao_csv("\r\n")
                .lines()
                .map(|l| {
                    l.split(',')
                        .map(|x| format!("\"{x}\""))
                        .collect::<Vec<_>>()
                        .join(",")
                })
                .collect::<Vec<_>>()
                .join("\r\n");
            let mut bytes = b"\xEF\xBB\xBF".to_vec();
            bytes.extend_from_slice(quoted.as_bytes());
            let f = side(d, "rao.csv", &bytes);
            with_rao(d, &f, "")
        }),
        case!("RAO CSV with ';' and decimal commas", 0, |d| {
            let s = rao_csv("\n")
                .lines()
                .map(|l| l.replace(',', ";").replace('.', ","))
                .collect::<Vec<_>>()
                .join("\n");
            let f = side(d, "rao.csv", s.as_bytes());
            with_rao(d, &f, "")
        }),
        case!("RAO CSV on a kind that takes none", 2, |d| {
            let input = st_template(d);
            let f = side(d, "rao.csv", rao_csv("\n").as_bytes());
            Setup {
                args: std_args(d, &input, &["--rao".into(), p(&f)]),
                location: "--rao".into(),
            }
        }),
        case!("samples CSV with a negative maximum", 2, |d| {
            let f = side(
                d,
                "s.csv",
                b"speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n10,90,4.5,8.5,-1\n",
            );
            with_samples(d, &f, "s.csv!E2:")
        }),
        case!("samples CSV with a NaN maximum", 2, |d| {
            let f = side(
                d,
                "s.csv",
                b"speed_kn,heading_deg,hs_m,tp_s,max_roll_deg\n10,90,4.5,8.5,NaN\n",
            );
            with_samples(d, &f, "s.csv!E2:")
        }),
        case!("samples CSV of endless zeros", 2, |d| with_samples(
            d,
            Path::new("/dev/zero"),
            "zero"
        )),
        case!("samples CSV that is a directory", 2, |d| {
            let f = d.join("s.csv");
            std::fs::create_dir(&f).expect("mkdir");
            with_samples(d, &f, "directory")
        }),
        // --- output paths ---
        case!("-o equal to the input", 2, |d| {
            let input = st_template(d);
            Setup {
                args: vec!["run".into(), p(&input), "-o".into(), p(&input)],
                location: "the same file as the input".into(),
            }
        }),
        case!("-o another spelling of the input", 2, |d| {
            let input = st_template(d);
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/./input.xlsx", d.display()),
                ],
                location: "the same file as the input".into(),
            }
        }),
        case!("-o a hard link to the input", 2, |d| {
            let input = st_template(d);
            let link = d.join("link.xlsx");
            std::fs::hard_link(&input, &link).expect("link");
            Setup {
                args: vec!["run".into(), p(&input), "-o".into(), p(&link)],
                location: "link.xlsx".into(),
            }
        }),
        case!("--json equal to the input", 2, |d| {
            let input = st_template(d);
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                    "--json".into(),
                    p(&input),
                ],
                location: "--json: the output".into(),
            }
        }),
        case!("--json equal to the input of check", 2, |d| {
            let input = st_template(d);
            Setup {
                args: vec!["check".into(), p(&input), "--json".into(), p(&input)],
                location: "--json: the output".into(),
            }
        }),
        case!("--json equal to -o", 2, |d| {
            let input = st_template(d);
            let out = d.join("r.xlsx");
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    p(&out),
                    "--json".into(),
                    p(&out),
                ],
                location: "--json: the output".into(),
            }
        }),
        case!("--json equal to the RAO CSV", 2, |d| {
            let input = d.join("input.xlsx");
            save(&template("operability"), &input);
            let rao = side(d, "rao.csv", rao_csv("\n").as_bytes());
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                    "--rao".into(),
                    p(&rao),
                    "--json".into(),
                    p(&rao),
                ],
                location: "--json: the output".into(),
            }
        }),
        case!("--json equal to an invalid input", 2, |d| {
            let mut s = template("short-term");
            set_param(&mut s, "Short_term_stat", "lpp_m", text("abc"));
            let input = d.join("input.xlsx");
            save(&s, &input);
            Setup {
                args: vec!["run".into(), p(&input), "--json".into(), p(&input)],
                location: "--json: the output".into(),
            }
        }),
        case!("--json into a missing folder", 1, |d| {
            let input = st_template(d);
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                    "--json".into(),
                    p(&d.join("missing").join("x.json")),
                ],
                location: "x.json".into(),
            }
        }),
        case!("-o an existing file with a slash", 1, |d| {
            let input = st_template(d);
            let f = side(d, "plain", b"x");
            Setup {
                args: vec!["run".into(), p(&input), "-o".into(), format!("{}/", p(&f))],
                location: "plain".into(),
            }
        }),
        case!("-o a folder under a file", 1, |d| {
            let input = st_template(d);
            let f = side(d, "plain", b"x");
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/sub/r.xlsx", p(&f)),
                ],
                location: "plain".into(),
            }
        }),
        case!("--json a directory", 1, |d| {
            let input = st_template(d);
            let j = d.join("j");
            std::fs::create_dir(&j).expect("mkdir");
            Setup {
                args: vec![
                    "run".into(),
                    p(&input),
                    "-o".into(),
                    format!("{}/", d.join("out").display()),
                    "--json".into(),
                    p(&j),
                ],
                location: "j".into(),
            }
        }),
        case!("template over an existing file", 2, |d| {
            let f = side(d, "mine.xlsx", b"my own work");
            Setup {
                args: vec!["template".into(), "short-term".into(), "-o".into(), p(&f)],
                location: "mine.xlsx".into(),
            }
        }),
        case!("template with a wrong extension", 2, |d| Setup {
            args: vec![
                "template".into(),
                "short-term".into(),
                "-o".into(),
                p(&d.join("t.csv")),
            ],
            location: "t.csv".into(),
        }),
        // --- the hull of the stability kind (sheet Hull offsets, --hull) ---
        case!("hull: a negative half-breadth", 2, |d| hull_cell(
            d,
            1,
            2,
            Out::Number(-0.5)
        )),
        case!("hull: z decreasing within a station", 2, |d| hull_cell(
            d,
            3,
            1,
            Out::Number(-1.0)
        )),
        case!("hull: stations out of order", 2, |d| hull_station_x(
            d, 2, 0, 3.0
        )),
        case!("hull: a station split in two", 2, |d| hull_station_x(
            d, 2, 0, 0.0
        )),
        case!("hull: a station of one point", 2, |d| hull_station_x(
            d, 1, 16, 9.0
        )),
        case!("hull: text in an offset", 2, |d| hull_cell(
            d,
            5,
            2,
            text("wide")
        )),
        case!("hull: no offsets", 2, |d| {
            let mut s = template("stability");
            let rows = list_rows(&s, "Hull offsets", "x_m");
            if let Some(h) = s.iter_mut().find(|x| x.name == "Hull offsets") {
                h.cells.retain(|(r, _, _)| !rows.contains(r));
            }
            book(d, &s, "Hull offsets".into())
        }),
        case!("hull: a displacement it cannot float", 2, |d| param(
            d,
            "stability",
            "Stability",
            "displacement_t",
            Out::Number(1e6)
        )),
        case!(
            "hull: a deck edge under water upright is a warning",
            0,
            |d| {
                // three stations, the middle one's deck below the waterline
                let csv = side(
                d,
                "hull.csv",
                b"x_m,z_m,y_m\n0,0,0\n0,0,5\n0,6,5\n30,0,0\n30,0,5\n30,2.5,5\n60,0,0\n60,0,5\n60,6,5\n",
            );
                let mut s = template("stability");
                set_param(&mut s, "Stability", "lpp_m", Out::Number(60.0));
                set_param(
                    &mut s,
                    "Stability",
                    "displacement_t",
                    Out::Number(1.025 * 60.0 * 10.0 * 3.0),
                );
                set_param(&mut s, "Stability", "kg_m", Out::Number(3.0));
                let input = d.join("input.xlsx");
                save(&s, &input);
                Setup {
                    args: std_args(d, &input, &["--hull".into(), p(&csv)]),
                    location: "station x 30 m (hull.csv, row 5)".into(),
                }
            }
        ),
        case!("hull: a negative half-breadth in --hull", 2, |d| {
            let csv = side(
                d,
                "hull.csv",
                b"x_m,z_m,y_m\n0,0,0\n0,0,5\n0,6,5\n30,0,0\n30,0,-5\n30,6,5\n60,0,0\n60,0,5\n60,6,5\n",
            );
            let s = template("stability");
            let input = d.join("input.xlsx");
            save(&s, &input);
            Setup {
                args: std_args(d, &input, &["--hull".into(), p(&csv)]),
                location: "hull.csv!C6".into(),
            }
        }),
        // --- the hull in the roll simulation and the simulated capsize study ---
        case!(
            "roll simulation: a negative half-breadth in --hull",
            2,
            |d| {
                let csv = side(d, "hull.csv", BAD_HULL);
                roll_on_hull(d, &csv, &[], "hull.csv!C6")
            }
        ),
        case!("roll simulation: gz_table_levels beyond 201", 2, |d| {
            let csv = side(d, "hull.csv", BOX_HULL);
            roll_on_hull(d, &csv, &[("gz_table_levels", 1e9)], "gz_table_levels")
        }),
        case!("roll simulation: gz_table_step_deg below 0.5°", 2, |d| {
            let csv = side(d, "hull.csv", BOX_HULL);
            roll_on_hull(d, &csv, &[("gz_table_step_deg", 1e-6)], "gz_table_step_deg")
        }),
        case!(
            "roll simulation: a displacement the hull cannot float",
            2,
            |d| {
                let csv = side(d, "hull.csv", BOX_HULL);
                roll_on_hull(d, &csv, &[("displacement_t", 1e6)], "displacement_t")
            }
        ),
        case!(
            "roll simulation: the typed GZ curve beside --hull",
            2,
            |d| {
                // the box's loading, the template's GZ curve kept
                let csv = side(d, "hull.csv", BOX_HULL);
                let s = roll_box_sheets(false, &[]);
                let input = d.join("input.xlsx");
                save(&s, &input);
                Setup {
                    args: std_args(d, &input, &["--hull".into(), p(&csv)]),
                    location: "GZ curve!A".into(),
                }
            }
        ),
        // --- side CSVs read as tables: cells, fields and their length bounded ---
        case!("--hull: a field of 100 000 bytes", 2, |d| {
            let mut bytes = b"x_m,z_m,y_m\n".to_vec();
            bytes.extend(std::iter::repeat_n(b'7', 100_000));
            bytes.extend_from_slice(b",0,0\n");
            let csv = side(d, "hull.csv", &bytes);
            let input = d.join("input.xlsx");
            save(&template("stability"), &input);
            Setup {
                args: std_args(d, &input, &["--hull".into(), p(&csv)]),
                location: "hull.csv:2: field 1 is 100000 bytes".into(),
            }
        }),
        case!("--hull: 20 000 fields on a line", 2, |d| {
            let mut bytes = b"x_m,z_m,y_m\n".to_vec();
            bytes.extend(std::iter::repeat_n(&b"1,"[..], 20_000).flatten());
            bytes.extend_from_slice(b"1\n");
            let csv = side(d, "hull.csv", &bytes);
            let input = d.join("input.xlsx");
            save(&template("stability"), &input);
            Setup {
                args: std_args(d, &input, &["--hull".into(), p(&csv)]),
                location: "hull.csv:2: 20001 fields on one line".into(),
            }
        }),
        case!("--rao: more cells than a workbook may hold", 2, |d| {
            // 130 lines of 16 000 short fields: 2.08 million cells in 4 MB
            let mut bytes = Vec::new();
            for _ in 0..130 {
                bytes.extend(std::iter::repeat_n(&b"1,"[..], 15_999).flatten());
                bytes.extend_from_slice(b"1\n");
            }
            let csv = side(d, "rao.csv", &bytes);
            with_rao(d, &csv, "more than 2000000 non-empty cells")
        }),
        case!("--rao: 64 lines of one MiB each", 2, |d| {
            // the issue's case: 64 one-field lines just under the line limit (2.4 GB before
            // the field limit)
            let mut bytes = Vec::from(RAO_HEADER.as_bytes());
            bytes.push(b'\n');
            for _ in 0..64 {
                bytes.extend(std::iter::repeat_n(b'7', (1 << 20) - 2));
                bytes.push(b'\n');
            }
            let csv = side(d, "rao.csv", &bytes);
            with_rao(d, &csv, "field 1 is 1048574 bytes long")
        }),
        // --- the work of a simulation, bounded before it starts ---
        case!("roll simulation: a time step of 1e-12 s", 2, |d| param(
            d,
            "roll-simulation",
            "Roll simulation",
            "time_step_s",
            Out::Number(1e-12)
        )),
        case!("roll simulation: work above 2e12 component-steps", 2, |d| {
            let sheet = "Roll simulation";
            let mut s = template("roll-simulation");
            set_param(&mut s, sheet, "wave_components", Out::Number(5000.0));
            set_param(&mut s, sheet, "duration_s", Out::Number(36000.0));
            set_param(&mut s, sheet, "time_step_s", Out::Number(0.0012));
            let row = key_row(&s, sheet, "time_step_s") + 1;
            book(d, &s, format!("{sheet}!C{row}"))
        }),
        case!(
            "capsize risk: a simulated study of a year a condition",
            2,
            |d| {
                let mut s = template("capsize-risk");
                set_param(&mut s, "Capsize risk", "samples_source", text("simulate"));
                set_param(
                    &mut s,
                    "Capsize risk",
                    "simulation_duration_h",
                    Out::Number(8766.0),
                );
                book(d, &s, "component-steps".into())
            }
        ),
        case!("capsize risk: a negative half-breadth in --hull", 2, |d| {
            let csv = side(d, "hull.csv", BAD_HULL);
            let mut s = template("capsize-risk");
            set_param(&mut s, "Capsize risk", "samples_source", text("simulate"));
            let input = d.join("input.xlsx");
            save(&s, &input);
            Setup {
                args: std_args(d, &input, &["--hull".into(), p(&csv)]),
                location: "hull.csv!C6".into(),
            }
        }),
    ]
}

/// A box 60 × 10 × 6 m on three stations, as CSV.
const BOX_HULL: &[u8] =
    b"x_m,z_m,y_m\n0,0,0\n0,0,5\n0,6,5\n30,0,0\n30,0,5\n30,6,5\n60,0,0\n60,0,5\n60,6,5\n";
/// The same box with a negative half-breadth at hull.csv!C6.
const BAD_HULL: &[u8] =
    b"x_m,z_m,y_m\n0,0,0\n0,0,5\n0,6,5\n30,0,0\n30,0,-5\n30,6,5\n60,0,0\n60,0,5\n60,6,5\n";

/// The roll-simulation template loaded as the box of `BOX_HULL`: the keys the hull gives
/// blank, `keys` set, and its GZ curve removed when `remove_gz`.
fn roll_box_sheets(remove_gz: bool, keys: &[(&str, f64)]) -> Vec<SheetOut> {
    let sheet = "Roll simulation";
    let mut s = template("roll-simulation");
    if remove_gz {
        let gz = list_rows(&s, "GZ curve", "heel_deg");
        if let Some(g) = s.iter_mut().find(|x| x.name == "GZ curve") {
            g.cells.retain(|(r, _, _)| !gz.contains(r));
        }
    }
    for k in [
        "draught_m",
        "breadth_m",
        "waterplane_coefficient",
        "gm_m",
        "gz_wave_amplitude_m",
    ] {
        set_param(&mut s, sheet, k, Out::Blank);
    }
    set_param(&mut s, sheet, "lpp_m", Out::Number(60.0));
    set_param(
        &mut s,
        sheet,
        "displacement_t",
        Out::Number(1.025 * 60.0 * 10.0 * 3.0),
    );
    set_param(&mut s, sheet, "kg_m", Out::Number(3.0));
    for (k, v) in keys {
        set_param(&mut s, sheet, k, Out::Number(*v));
    }
    s
}

/// The roll-simulation template on the box of `BOX_HULL` (`--hull csv`), without a GZ curve;
/// the location is `location`, or the cell of the key named.
fn roll_on_hull(dir: &Path, csv: &Path, keys: &[(&str, f64)], location: &str) -> Setup {
    let sheet = "Roll simulation";
    let s = roll_box_sheets(true, keys);
    let location = match keys.iter().find(|(k, _)| *k == location) {
        Some((k, _)) => format!("{sheet}!C{}", key_row(&s, sheet, k) + 1),
        None => location.to_string(),
    };
    let input = dir.join("input.xlsx");
    save(&s, &input);
    Setup {
        args: std_args(dir, &input, &["--hull".into(), p(csv)]),
        location,
    }
}

/// The stability template with one cell of its `Hull offsets` (record `record`, column `col`)
/// replaced; the location is that cell.
fn hull_cell(dir: &Path, record: usize, col: u16, value: Out) -> Setup {
    list_cell(dir, "stability", "Hull offsets", "x_m", record, col, value)
}

/// The stability template with the x of point `point` of station `station` (0-based, of the
/// template's 17 points a station) replaced; the location is that cell.
fn hull_station_x(dir: &Path, station: usize, point: usize, x: f64) -> Setup {
    hull_cell(dir, station * 17 + point, 0, Out::Number(x))
}

// ---------------------------------------------------------------------------------------
// The runner

/// Every file under `dir` (recursively) with a hash of its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, u64> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.filter_map(Result::ok) {
            let path = e.path();
            // a link is not followed (a case may build links in a loop)
            let Ok(t) = e.file_type() else { continue };
            // nor a named pipe read (it would block)
            if t.is_symlink() || t.is_fifo() {
                continue;
            }
            if t.is_dir() {
                stack.push(path);
            } else {
                let mut h = std::collections::hash_map::DefaultHasher::new();
                std::fs::read(&path).unwrap_or_default().hash(&mut h);
                out.insert(path, h.finish());
            }
        }
    }
    out
}

/// Runs one case; returns what went wrong, if anything.
fn check(case: &Hostile) -> Result<(), String> {
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let setup = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| (case.build)(dir.path())))
        .map_err(|_| format!("{}: the builder panicked", case.name))?;
    let before = snapshot(dir.path());
    let args: Vec<&str> = setup.args.iter().map(String::as_str).collect();
    let (code, _stdout, stderr) = run(&args);
    let after = snapshot(dir.path());
    let mut faults = Vec::new();
    if code != case.exit {
        faults.push(format!("exit {code}, expected {}", case.exit));
    }
    if !stderr.contains(&setup.location) {
        faults.push(format!("stderr does not name {:?}", setup.location));
    }
    for (path, hash) in &before {
        if after.get(path) != Some(hash) {
            faults.push(format!("input {} changed or vanished", path.display()));
        }
    }
    let new: Vec<&PathBuf> = after.keys().filter(|k| !before.contains_key(*k)).collect();
    for path in &new {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.starts_with(".seakeep-") {
            faults.push(format!("temporary file left: {}", path.display()));
        }
    }
    let error_json = dir.path().join("errors.json");
    if case.exit == 0 {
        if !new
            .iter()
            .any(|p| p.extension().is_some_and(|e| e == "xlsx"))
        {
            faults.push("no result workbook written".into());
        }
    } else {
        for path in new.iter().filter(|p| **p != &error_json) {
            faults.push(format!("output written on failure: {}", path.display()));
        }
        if let Ok(text) = std::fs::read_to_string(&error_json) {
            match serde_json::from_str::<serde_json::Value>(&text) {
                Ok(doc) => {
                    if doc["ok"] != false {
                        faults.push("the JSON is not an error document".into());
                    }
                    if doc["errors"].as_array().is_none_or(Vec::is_empty) {
                        faults.push("the JSON lists no error".into());
                    }
                }
                Err(e) => faults.push(format!("the error JSON does not parse: {e}")),
            }
        }
    }
    if faults.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{}: {}\n    stderr: {}",
            case.name,
            faults.join("; "),
            stderr.trim().replace('\n', "\n            ")
        ))
    }
}

#[test]
fn the_hostile_corpus() {
    run_corpus(corpus(), 60);
}

#[test]
fn the_hostile_corpus_as_json_documents() {
    run_corpus(json_corpus(), 50);
}

fn run_corpus(cases: Vec<Hostile>, at_least: usize) {
    assert!(
        cases.len() >= at_least,
        "the corpus has {} cases",
        cases.len()
    );
    let mut names: Vec<&str> = cases.iter().map(|c| c.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), cases.len(), "case names must be unique");
    let failures = in_two_halves(&cases, |c| check(c).err().into_iter().collect());
    assert!(
        failures.is_empty(),
        "{} of {} hostile cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// Every numeric input of every kind's template (its parameters and the first row of each
/// list) set, one at a time, to a finite extreme: 1e-300, 1e300 and -1e300. Each is either
/// accepted or refused as an input error (exit 2 at its cell); none reaches the final check
/// of the results as a NaN or an infinity (an internal error, exit 1: "please report it").
/// The plausible ranges declared with the keys are what closes these (docs/RELIABILITY.md §3).
#[test]
fn a_finite_extreme_input_is_an_input_error_or_a_result_never_an_internal_error() {
    use seakeep::api::{self, Input, Problems};
    let mut cases = Vec::new();
    for kind in seakeep::kinds::KINDS.iter().map(|k| k.name()) {
        let doc = api::template(kind).expect("template");
        let Some(sheets) = doc["sheets"].as_object() else {
            continue;
        };
        for (sheet, body) in sheets {
            let Some(body) = body.as_object() else {
                continue;
            };
            for (key, v) in body {
                if v.is_number() {
                    cases.push((kind, format!("/sheets/{sheet}/{key}")));
                }
            }
            if let Some(row) = body
                .get("rows")
                .and_then(|r| r.get(0))
                .and_then(|r| r.as_object())
            {
                for (key, v) in row {
                    if v.is_number() {
                        cases.push((kind, format!("/sheets/{sheet}/rows/0/{key}")));
                    }
                }
            }
        }
    }
    assert!(cases.len() > 150, "{} numeric inputs", cases.len());
    let run = |(kind, pointer): &(&str, String), x: f64| -> Option<String> {
        let mut doc = api::template(kind).expect("template");
        *doc.pointer_mut(pointer).expect("the pointer") = serde_json::json!(x);
        match api::check(&Input::json_named(doc, "extreme.json")) {
            Err(Problems::Internal(m)) => Some(format!("{kind} {pointer} = {x:e}: {m}")),
            _ => None,
        }
    };
    let faults = in_two_halves(&cases, |c| {
        [1e-300, 1e300, -1e300]
            .into_iter()
            .filter_map(|x| run(c, x))
            .collect()
    });
    assert!(
        faults.is_empty(),
        "{} internal errors:\n{}",
        faults.len(),
        faults.join("\n")
    );
}

/// `f` over `items` on two threads (the machine's two cores), the outputs in order.
fn in_two_halves<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> Vec<R> + Sync) -> Vec<R> {
    let f = &f;
    std::thread::scope(|scope| {
        let halves: Vec<_> = items
            .chunks(items.len().div_ceil(2).max(1))
            .map(|chunk| scope.spawn(move || chunk.iter().flat_map(f).collect::<Vec<R>>()))
            .collect();
        halves
            .into_iter()
            .flat_map(|h| h.join().expect("runner thread"))
            .collect()
    })
}
