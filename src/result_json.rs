//! The result document of a run as JSON (docs/CONTRACT.md §3): the tree
//! ([`tree`], what [`crate::api::Document::json`] returns) and its indented text ([`text`],
//! the same bytes as `serde_json::to_vec_pretty` of the tree), the text written straight from
//! the results for the bulk of a large document (its tables and input echo), in parallel
//! chunks joined in order so that it does not depend on the number of threads.

use crate::engine::Scalar;
use crate::kinds::{self, AnyKind, Fmt, RunOutput, TCell, VERSION};
use serde_json::{json, Map, Value as J};
use std::path::Path;

fn scalar_json(v: Option<Scalar>) -> J {
    match v {
        Some(Scalar::Number(x)) if x.is_finite() => json!(x),
        Some(Scalar::Bool(b)) => json!(b),
        _ => J::Null,
    }
}

/// The version of the result document (docs/CONTRACT.md §3 lists what each version added).
pub const SCHEMA_VERSION: u32 = 3;

/// The JSON document of a successful run (docs/CONTRACT.md §3).
pub fn tree(kind: &dyn AnyKind, input: &Path, sha256: J, r: &RunOutput) -> J {
    let mut doc = success_head(kind, input, sha256, r, true);
    let mut tables = Map::new();
    for t in &r.tables {
        let rows: Vec<J> = t
            .rows
            .iter()
            .map(|row| J::Array(row.iter().map(crate::input_json::cell).collect()))
            .collect();
        let (units, descriptions) = column_meta(t, &r.variants);
        tables.insert(
            t.name.to_string(),
            json!({ "columns": t.columns, "units": units, "descriptions": descriptions, "rows": rows }),
        );
    }
    // the key is in place already (insertion order is kept): only its value changes
    doc["tables"] = J::Object(tables);
    doc
}

/// [`tree`] serialised as indented JSON text, the same bytes as
/// `serde_json::to_vec_pretty(&tree(…))`, with the tables (most of a large document) written
/// straight from the results instead of through a JSON tree.
///
/// # Errors
/// The document cannot be serialised.
pub fn text(
    kind: &dyn AnyKind,
    input: &Path,
    sha256: J,
    r: &RunOutput,
) -> Result<Vec<u8>, serde_json::Error> {
    let tables = &r.tables;
    let unique = tables
        .iter()
        .enumerate()
        .all(|(i, t)| tables[..i].iter().all(|u| u.name != t.name));
    if !unique {
        // the tree keeps the last table of a name where the first stood
        return serde_json::to_vec_pretty(&tree(kind, input, sha256, r));
    }
    // the input echo written straight from the document where its tree would hold the
    // same members (it is the bulk of the document for an external RAO table)
    let inputs = Some(&r.inputs).filter(|d| inputs_writable(d));
    let head = success_head(kind, input, sha256, r, inputs.is_none());
    pretty_document(&head, &r.tables, &r.variants, inputs)
}

/// The `units` and `descriptions` of table `t`: column name → unit, column name → meaning
/// ([`kinds::driver::columns::of_table`]).
fn column_meta(t: &kinds::Table, variants: &[(String, Vec<(String, TCell)>)]) -> (J, J) {
    let meta = kinds::driver::columns::of_table(t, variants);
    let (mut units, mut descriptions) = (Map::new(), Map::new());
    for (c, (unit, what)) in t.columns.iter().zip(meta) {
        units.insert(c.clone(), J::from(unit));
        descriptions.insert(c.clone(), J::from(what));
    }
    (J::Object(units), J::Object(descriptions))
}

/// The indent level of a table's `rows` member in the document (document → `tables` →
/// table → `rows`): its rows stand one level deeper, their cells two.
const ROWS_LEVEL: usize = 3;
/// A table of at least this many rows is written in parallel, [`ROWS_CHUNK`] rows a task.
const PARALLEL_ROWS: usize = 512;
/// Rows per task of a table written in parallel.
const ROWS_CHUNK: usize = 256;

/// `level` indents of two spaces, as `serde_json`'s pretty printer writes them.
fn indent(out: &mut Vec<u8>, level: usize) {
    out.extend(std::iter::repeat_n(b' ', 2 * level));
}

/// The success document's text as `serde_json::to_vec_pretty` writes [`success_json`],
/// without building the tables' JSON tree: the head (every member but the tables) by
/// serde_json with `tables` null, then the tables written in its place, a long table's rows
/// in parallel (chunks joined in order, so the text does not depend on the number of
/// threads). Tables must have distinct names (the tree keeps one table of a name).
fn pretty_document(
    head: &J,
    tables: &[kinds::Table],
    variants: &[(String, Vec<(String, TCell)>)],
    inputs: Option<&crate::kinds::InputDoc>,
) -> Result<Vec<u8>, serde_json::Error> {
    let text = serde_json::to_vec_pretty(head)?;
    // A raw line break never stands inside a pretty-printed string (it is escaped there), so
    // these are the top-level members and nothing else.
    let find = |member: &[u8]| -> Result<usize, serde_json::Error> {
        text.windows(member.len())
            .position(|w| w == member)
            .map(|at| at + member.len() - b"null".len())
            .ok_or_else(|| serde::ser::Error::custom("the document head lacks a member"))
    };
    let mut holes = vec![(find(b"\n  \"tables\": null")?, true)];
    if inputs.is_some() {
        holes.push((find(b"\n  \"inputs\": null")?, false));
    }
    holes.sort_unstable();
    let rows: usize = tables.iter().map(|t| t.rows.len()).sum();
    let mut out = Vec::with_capacity(text.len() + rows * 96);
    let mut from = 0;
    for (at, is_tables) in holes {
        out.extend_from_slice(&text[from..at]);
        match (is_tables, inputs) {
            (true, _) => pretty_tables(&mut out, tables, variants)?,
            (false, Some(doc)) => pretty_inputs(&mut out, doc)?,
            (false, None) => out.extend_from_slice(b"null"),
        }
        from = at + b"null".len();
    }
    out.extend_from_slice(&text[from..]);
    Ok(out)
}

/// Whether the input echo can be written straight from the document as its JSON tree
/// ([`crate::input_json::to_json`]) writes it: distinct sheet names, distinct keys in each
/// sheet and each row, and no parameter named as a member the echo adds (a JSON object keeps
/// one member of a name).
fn inputs_writable(doc: &crate::kinds::InputDoc) -> bool {
    fn distinct<'a>(keys: impl Iterator<Item = &'a str>) -> bool {
        let mut seen = std::collections::HashSet::new();
        keys.into_iter().all(|k| seen.insert(k))
    }
    let side = doc.side_files.iter().map(|(k, _)| k.as_str());
    distinct(doc.sheets.iter().map(|s| s.name.as_str()))
        && distinct(side)
        && doc.sheets.iter().all(|s| {
            distinct(s.params.iter().map(|(k, _)| k.as_str()))
                && s.params
                    .iter()
                    .all(|(k, _)| !matches!(k.as_str(), "rows" | "matrix" | "formulas"))
                && s.rows
                    .iter()
                    .flatten()
                    .all(|r| distinct(r.iter().map(|(k, _)| k.as_str())))
        })
}

/// `value` pretty-printed with its members at `level` + 1 (its lines indented by `level`).
fn pretty_value_at(out: &mut Vec<u8>, value: &J, level: usize) -> Result<(), serde_json::Error> {
    for b in serde_json::to_vec_pretty(value)? {
        out.push(b);
        if b == b'\n' {
            indent(out, level);
        }
    }
    Ok(())
}

/// A member's separator: a line break after the object's opening brace or after a comma, then
/// the member's indent.
fn member(out: &mut Vec<u8>, first: bool, level: usize) {
    out.extend_from_slice(if first { b"\n" } else { b",\n" });
    indent(out, level);
}

/// Closes an array or object (`bracket`) whose members were written one per line: a new line,
/// the indentation of `level`, the bracket.
fn close(out: &mut Vec<u8>, level: usize, bracket: u8) {
    out.push(b'\n');
    indent(out, level);
    out.push(bracket);
}

/// A scalar cell as [`crate::input_json::cell`] makes it (a non-finite number is null), written
/// by serde_json itself so that it reads as the tree writes it.
fn pretty_cell(out: &mut Vec<u8>, c: &TCell) -> Result<(), serde_json::Error> {
    match c {
        TCell::Number(x) if x.is_finite() => serde_json::to_writer(&mut *out, x),
        TCell::Number(_) | TCell::Blank => {
            out.extend_from_slice(b"null");
            Ok(())
        }
        TCell::Text(t) => serde_json::to_writer(&mut *out, t),
        TCell::Bool(b) => serde_json::to_writer(&mut *out, b),
    }
}

/// The document's `inputs` member at level 1, as the pretty printer writes
/// [`crate::input_json::to_json`]; a long list's rows in parallel, joined in order.
fn pretty_inputs(out: &mut Vec<u8>, doc: &crate::kinds::InputDoc) -> Result<(), serde_json::Error> {
    out.push(b'{');
    member(out, true, 2);
    out.extend_from_slice(b"\"kind\": ");
    serde_json::to_writer(&mut *out, &doc.kind)?;
    member(out, false, 2);
    out.extend_from_slice(b"\"sheets\": ");
    if doc.sheets.is_empty() {
        out.extend_from_slice(b"{}");
    } else {
        out.push(b'{');
        for (i, s) in doc.sheets.iter().enumerate() {
            member(out, i == 0, 3);
            serde_json::to_writer(&mut *out, &s.name)?;
            out.extend_from_slice(b": ");
            pretty_sheet(out, s)?;
        }
        close(out, 2, b'}');
    }
    member(out, false, 2);
    out.extend_from_slice(b"\"side_files\": ");
    let side: Map<String, J> = doc
        .side_files
        .iter()
        .map(|(k, p)| (k.clone(), json!(p.display().to_string())))
        .collect();
    pretty_value_at(out, &J::Object(side), 2)?;
    close(out, 1, b'}');
    Ok(())
}

/// One sheet of the input echo, its members at level 4.
fn pretty_sheet(out: &mut Vec<u8>, s: &crate::kinds::SheetDoc) -> Result<(), serde_json::Error> {
    let mut first = true;
    let mut next = |out: &mut Vec<u8>, key: &str| -> Result<(), serde_json::Error> {
        if first {
            out.push(b'{');
        }
        member(out, first, 4);
        first = false;
        serde_json::to_writer(&mut *out, key)?;
        out.extend_from_slice(b": ");
        Ok(())
    };
    for (k, v) in &s.params {
        next(out, k)?;
        pretty_cell(out, v)?;
    }
    if let Some(rows) = &s.rows {
        next(out, "rows")?;
        if rows.is_empty() {
            out.extend_from_slice(b"[]");
        } else {
            out.push(b'[');
            chunked(out, rows, 256, pretty_records)?;
            close(out, 4, b']');
        }
    }
    if let Some(m) = &s.matrix {
        next(out, "matrix")?;
        let period = if m.periods_are_tp { "tp_s" } else { "tz_s" };
        let value = json!({ "hs_m": m.hs, period: m.periods, "p": m.values });
        pretty_value_at(out, &value, 4)?;
    }
    if let Some(fs) = &s.formulas {
        next(out, "formulas")?;
        let value: Vec<J> = fs
            .iter()
            .map(|[n, e, u, d]| json!({ "name": n, "expression": e, "unit": u, "description": d }))
            .collect();
        pretty_value_at(out, &J::Array(value), 4)?;
    }
    if first {
        out.extend_from_slice(b"{}");
    } else {
        close(out, 3, b'}');
    }
    Ok(())
}

/// List rows (from index `first` of their list) as objects at level 5 of the input echo.
fn pretty_records(
    out: &mut Vec<u8>,
    rows: &[Vec<(String, TCell)>],
    first: usize,
) -> Result<(), serde_json::Error> {
    pretty_items(out, rows, first, 5, *b"{}", |out, (k, v)| {
        serde_json::to_writer(&mut *out, k)?;
        out.extend_from_slice(b": ");
        pretty_cell(out, v)
    })
}

/// Items `items` (from index `first` of their array) at `level`, each an array or an object
/// (`brackets`) with its members one per line at `level` + 1, each written by `write`: as
/// the pretty printer writes them, each item on a new line after a comma (none before the
/// array's first item), an empty item as `[]` or `{}`.
fn pretty_items<T>(
    out: &mut Vec<u8>,
    items: &[Vec<T>],
    first: usize,
    level: usize,
    brackets: [u8; 2],
    write: impl Fn(&mut Vec<u8>, &T) -> Result<(), serde_json::Error>,
) -> Result<(), serde_json::Error> {
    for (i, item) in items.iter().enumerate() {
        member(out, first + i == 0, level);
        if item.is_empty() {
            out.extend_from_slice(&brackets);
            continue;
        }
        out.push(brackets[0]);
        for (j, x) in item.iter().enumerate() {
            member(out, j == 0, level + 1);
            write(out, x)?;
        }
        close(out, level, brackets[1]);
    }
    Ok(())
}

/// The `tables` object at level 1: name → { columns, rows }.
fn pretty_tables(
    out: &mut Vec<u8>,
    tables: &[kinds::Table],
    variants: &[(String, Vec<(String, TCell)>)],
) -> Result<(), serde_json::Error> {
    if tables.is_empty() {
        out.extend_from_slice(b"{}");
        return Ok(());
    }
    out.push(b'{');
    for (i, t) in tables.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"\n" } else { b",\n" });
        indent(out, ROWS_LEVEL - 1);
        serde_json::to_writer(&mut *out, &t.name)?;
        out.extend_from_slice(b": {\n");
        indent(out, ROWS_LEVEL);
        out.extend_from_slice(b"\"columns\": ");
        pretty_strings(out, &t.columns, ROWS_LEVEL)?;
        let (units, descriptions) = column_meta(t, variants);
        for (name, value) in [("units", units), ("descriptions", descriptions)] {
            out.extend_from_slice(b",\n");
            indent(out, ROWS_LEVEL);
            serde_json::to_writer(&mut *out, name)?;
            out.extend_from_slice(b": ");
            pretty_value_at(out, &value, ROWS_LEVEL)?;
        }
        out.extend_from_slice(b",\n");
        indent(out, ROWS_LEVEL);
        out.extend_from_slice(b"\"rows\": ");
        if t.rows.is_empty() {
            out.extend_from_slice(b"[]");
        } else {
            out.push(b'[');
            chunked(out, &t.rows, 96, pretty_rows)?;
            close(out, ROWS_LEVEL, b']');
        }
        close(out, ROWS_LEVEL - 1, b'}');
    }
    close(out, ROWS_LEVEL - 2, b'}');
    Ok(())
}

/// An array of strings whose member stands at `level`.
fn pretty_strings(
    out: &mut Vec<u8>,
    items: &[String],
    level: usize,
) -> Result<(), serde_json::Error> {
    if items.is_empty() {
        out.extend_from_slice(b"[]");
        return Ok(());
    }
    out.push(b'[');
    for (i, c) in items.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"\n" } else { b",\n" });
        indent(out, level + 1);
        serde_json::to_writer(&mut *out, c)?;
    }
    close(out, level, b']');
    Ok(())
}

/// Rows `rows` (from index `first` of their table) as the pretty printer writes them inside
/// the table's `rows` array: each on a new line after a comma (none before the table's first
/// row), its cells one per line, each cell as [`crate::input_json::cell`] makes it.
fn pretty_rows(
    out: &mut Vec<u8>,
    rows: &[Vec<TCell>],
    first: usize,
) -> Result<(), serde_json::Error> {
    pretty_items(out, rows, first, ROWS_LEVEL + 1, *b"[]", pretty_cell)
}

/// `items` written by `write(out, part, index of its first item)`: at least [`PARALLEL_ROWS`]
/// of them in parallel chunks of [`ROWS_CHUNK`] (about `bytes` bytes an item) joined in order,
/// so that the text does not depend on the number of threads; fewer in one go.
fn chunked<T: Sync>(
    out: &mut Vec<u8>,
    items: &[T],
    bytes: usize,
    write: impl Fn(&mut Vec<u8>, &[T], usize) -> Result<(), serde_json::Error> + Sync,
) -> Result<(), serde_json::Error> {
    use rayon::prelude::*;
    if items.len() < PARALLEL_ROWS {
        return write(out, items, 0);
    }
    let chunks: Vec<Vec<u8>> = items
        .par_chunks(ROWS_CHUNK)
        .enumerate()
        .map(|(k, c)| {
            let mut o = Vec::with_capacity(c.len() * bytes);
            write(&mut o, c, k * ROWS_CHUNK).map(|()| o)
        })
        .collect::<Result<_, _>>()?;
    for c in &chunks {
        out.extend_from_slice(c);
    }
    Ok(())
}

/// The results as JSON: values (a count as an integer), their unit, description and
/// format, and the expected largest values beside the most probable peaks.
fn result_maps(r: &RunOutput) -> (Map<String, J>, Map<String, J>, Map<String, J>) {
    let mut results = Map::new();
    for e in &r.results {
        let v = match (e.format == Fmt::Count, e.value) {
            (true, Some(Scalar::Number(x))) if x.fract() == 0.0 => json!(x as i64),
            _ => scalar_json(e.value),
        };
        results.insert(e.key.clone(), v);
    }
    let mut result_info = Map::new();
    let mut expected = Map::new();
    for e in &r.results {
        result_info.insert(
            e.key.clone(),
            json!({ "unit": e.unit, "description": e.quantity, "format": e.format.name() }),
        );
        if let Some(x) = e.expected {
            expected.insert(e.key.clone(), json!(x));
        }
    }
    (results, result_info, expected)
}

/// One criterion of the Summary as JSON: what, limit, share, verdict, governing; against a
/// required share of the time (operability) the level and whether it holds everywhere; a
/// design criterion's value and margin (the stability criteria).
fn criterion_json(c: &kinds::driver::types::Check) -> J {
    let mut j = json!({
        "criterion": c.what,
        "limit": c.limit,
        "share": c.share,
        "pass": c.pass,
        "governing": c.governing,
    });
    if let Some(q) = c.required {
        j["required"] = json!(q);
        j["holds_everywhere"] = json!(c.holds_everywhere());
    }
    if let Some(v) = c.value.filter(|v| v.is_finite()) {
        j["value"] = json!(v);
    }
    if let Some(m) = c.margin.filter(|m| m.is_finite()) {
        j["margin"] = json!(m);
    }
    j
}

/// The success document in the document's key order, with `tables` a placeholder (null), and
/// `inputs` too unless `with_inputs`.
fn success_head(
    kind: &dyn AnyKind,
    input: &Path,
    sha256: J,
    r: &RunOutput,
    with_inputs: bool,
) -> J {
    let (results, result_info, expected) = result_maps(r);
    let log: Vec<J> = r
        .warnings
        .iter()
        .map(|w| json!({ "level": "warning", "message": w }))
        .chain(
            r.log
                .iter()
                .map(|l| json!({ "level": "info", "message": l })),
        )
        .collect();
    // The members moved into place: `json!` would copy each value it is given (through
    // `to_value`), the input echo of an external RAO table among them (7.6 MB of JSON).
    let members: [(&str, J); 19] = [
        ("seakeep", J::from(VERSION)),
        ("schema_version", J::from(SCHEMA_VERSION)),
        ("kind", J::from(kind.name())),
        ("input", J::from(input.display().to_string())),
        ("input_sha256", sha256),
        ("generated_at", J::from(generated_at())),
        ("ok", J::from(true)),
        ("results", J::Object(results)),
        ("result_info", J::Object(result_info)),
        ("expected_largest", J::Object(expected)),
        ("tables", J::Null),
        ("warnings", J::from(r.warnings.clone())),
        ("log", J::Array(log)),
        ("defaults_applied", out_map(&r.defaults)),
        (
            "inputs",
            if with_inputs {
                crate::input_json::to_json(&r.inputs)
            } else {
                J::Null
            },
        ),
        ("criteria", r.checks.iter().map(criterion_json).collect()),
        (
            "variants",
            r.variants
                .iter()
                .map(|(name, o)| json!({ "name": name, "overrides": out_map(o) }))
                .collect(),
        ),
        (
            "variants_list",
            r.variants
                .iter()
                .map(|(name, o)| {
                    json!({
                        "name": name,
                        "column": kinds::driver::variants::column_name(name),
                        "overrides": out_map(o),
                    })
                })
                .collect(),
        ),
        ("errors", J::Array(Vec::new())),
    ];
    J::Object(
        members
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect(),
    )
}

/// Keys and written values as a JSON object.
fn out_map(pairs: &[(String, TCell)]) -> J {
    J::Object(
        pairs
            .iter()
            .map(|(k, v)| (k.clone(), crate::input_json::cell(v)))
            .collect(),
    )
}

/// The SHA-256 of the input file, hex (`null` when it cannot be read, as for a document
/// in memory).
pub fn input_sha256(input: &Path) -> J {
    use sha2::Digest;
    match std::fs::read(input) {
        Ok(bytes) => {
            let digest = sha2::Sha256::digest(&bytes);
            json!(digest
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect::<String>())
        }
        Err(_) => J::Null,
    }
}

/// The current UTC time as ISO 8601 (`2026-12-16T05:22:17Z`).
pub fn generated_at() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let (y, m, d) = crate::kinds::civil_from_days(days);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_input_echo_is_written_as_the_json_tree_writes_it() {
        use crate::kinds::{InputDoc, MatrixDoc, SheetDoc};
        let cells = vec![
            ("a \"quoted\" key".to_string(), TCell::Number(0.1)),
            ("nan".into(), TCell::Number(f64::NAN)),
            ("blank".into(), TCell::Blank),
            ("yes".into(), TCell::Bool(true)),
            ("text".into(), TCell::Text("≤ 20\nper hour".into())),
        ];
        // a list long enough to be written in parallel, an empty row inside it
        let mut long: Vec<Vec<(String, TCell)>> = (0..PARALLEL_ROWS + 7)
            .map(|i| {
                vec![
                    ("x_m".into(), TCell::Number(i as f64 / 3.0)),
                    ("n".into(), TCell::Text(format!("p{i}"))),
                ]
            })
            .collect();
        long[3] = Vec::new();
        let doc = InputDoc {
            kind: "operability".into(),
            sheets: vec![
                SheetDoc {
                    name: "Main".into(),
                    params: cells.clone(),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "Empty".into(),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "List".into(),
                    params: vec![("gamma".into(), TCell::Number(3.3))],
                    rows: Some(long),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "No rows".into(),
                    rows: Some(Vec::new()),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "Scatter diag.".into(),
                    matrix: Some(MatrixDoc {
                        periods_are_tp: true,
                        hs: vec![0.5, 1.5],
                        periods: vec![6.0],
                        values: vec![vec![0.25], vec![0.75]],
                    }),
                    ..SheetDoc::default()
                },
                SheetDoc {
                    name: "Formulas".into(),
                    formulas: Some(vec![[
                        "a".into(),
                        "2 * lpp_m".into(),
                        "m".into(),
                        String::new(),
                    ]]),
                    ..SheetDoc::default()
                },
            ],
            side_files: vec![("rao".into(), std::path::PathBuf::from("raos.csv"))],
        };
        let head = |inputs: J| json!({ "ok": true, "tables": null, "inputs": inputs, "after": [] });
        assert!(inputs_writable(&doc));
        let text = pretty_document(&head(J::Null), &[], &[], Some(&doc)).expect("text");
        let mut tree = head(crate::input_json::to_json(&doc));
        tree["tables"] = json!({});
        assert_eq!(
            String::from_utf8(text).expect("utf8"),
            serde_json::to_string_pretty(&tree).expect("tree")
        );
        // a key twice in a row, a parameter named as a member the echo adds, a sheet twice:
        // the tree keeps one member of a name, so those documents go through the tree
        let mut twice = doc.clone();
        twice.sheets[0]
            .params
            .push(("yes".into(), TCell::Bool(false)));
        let mut named = doc.clone();
        named.sheets[0]
            .params
            .push(("rows".into(), TCell::Number(1.0)));
        let mut sheets = doc.clone();
        sheets.sheets.push(SheetDoc {
            name: "Main".into(),
            ..SheetDoc::default()
        });
        for d in [twice, named, sheets] {
            assert!(!inputs_writable(&d));
        }
    }

    #[test]
    fn the_tables_are_written_as_the_json_tree_writes_them() {
        use kinds::Table;
        // every kind of cell, the numbers JSON cannot hold among them (null in both)
        let row = vec![
            TCell::Number(0.1),
            TCell::Number(-0.0),
            TCell::Number(1e-300),
            TCell::Number(3.0),
            TCell::Number(f64::NAN),
            TCell::Number(f64::INFINITY),
            TCell::Blank,
            TCell::Bool(true),
            TCell::Text("a \"quoted\" ≤ 20 per hour\n".into()),
        ];
        // a table long enough to be written in parallel, its length not a whole number of
        // chunks, an empty row inside it
        let mut long: Vec<Vec<TCell>> = (0..PARALLEL_ROWS + ROWS_CHUNK + 3)
            .map(|i| vec![TCell::Number(i as f64 / 7.0), TCell::Text(format!("r{i}"))])
            .collect();
        long[ROWS_CHUNK] = Vec::new();
        let tables = vec![
            Table {
                name: "cells".into(),
                columns: (0..row.len()).map(|i| format!("c{i}")).collect(),
                rows: vec![row.clone(), Vec::new()],
            },
            Table {
                name: "a \"long\" one".into(),
                columns: Vec::new(),
                rows: long,
            },
            Table {
                name: "empty".into(),
                columns: vec!["x".into()],
                rows: Vec::new(),
            },
        ];
        let head = json!({ "ok": true, "tables": null, "after": [1, { "k": "tables" }] });
        let text = pretty_document(&head, &tables, &[], None).expect("text");
        let mut tree = head.clone();
        tree["tables"] = J::Object(
            tables
                .iter()
                .map(|t| {
                    let rows: Vec<J> = t
                        .rows
                        .iter()
                        .map(|r| J::Array(r.iter().map(crate::input_json::cell).collect()))
                        .collect();
                    let (units, descriptions) = column_meta(t, &[]);
                    (
                        t.name.clone(),
                        json!({ "columns": t.columns, "units": units, "descriptions": descriptions, "rows": rows }),
                    )
                })
                .collect(),
        );
        assert_eq!(
            String::from_utf8(text).expect("utf8"),
            serde_json::to_string_pretty(&tree).expect("tree")
        );
        // no tables: an empty object
        let none = pretty_document(&head, &[], &[], None).expect("text");
        tree["tables"] = json!({});
        assert_eq!(none, serde_json::to_vec_pretty(&tree).expect("tree"));
    }
}
