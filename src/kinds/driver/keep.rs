//! What the user wrote on an input sheet, kept in its echo in the result workbook: their
//! Parameter and Note text of each key, their section titles and notes (every cell the kind
//! does not read, as written), the cells to the right of the tables, and their cell comments
//! — verbatim, with the generated comment (default, unit, range) after a blank line where the
//! echo has one.

use super::sheet_spec::{self, Content, Origin, Params, Row, SheetSpec};
use crate::workbook::read::Sheet;
use crate::workbook::write::{CellOut, Fill, Out, SheetOut};

/// Keeps what the user wrote in `echo`, the echo of their sheet `user` (see the module).
///
/// The echo is laid out as the template is; the user's cells are placed where they stand.
/// A cell the kind reads (a key's row, a list or matrix table) is the echo's, never the
/// user's; a cell of theirs elsewhere replaces the template's text there (a retitled section)
/// or fills a blank (a note of their own).
pub fn keep_user_text(echo: &mut SheetOut, user: &Sheet, spec: &SheetSpec, params: &Params) {
    let key_rows = key_rows(echo, user, spec, params);
    for &(at, echo_row) in &key_rows {
        for col in [1u16, 4] {
            let theirs = user.get(at, u32::from(col));
            if theirs.is_none() && col == 1 {
                continue; // no label of their own: the schema's stays
            }
            echo.cells
                .retain(|(rr, cc, _)| !(*rr == echo_row && *cc == col));
            if let Some(v) = theirs {
                echo.put(echo_row, col, CellOut::new(v.to_out(), Fill::Plain));
            }
        }
    }
    // the echo's cells by position, so that what follows costs one look-up a cell of the
    // user's (a large sheet has a large echo)
    let mut at = index(echo);
    for ((r, c), text) in user.comments() {
        let Ok(c) = u16::try_from(*c) else { continue };
        if let Some((_, echo_row)) = key_rows.iter().find(|(u, _)| u == r) {
            attach_comment(echo, &mut at, *echo_row, c, text);
        }
    }
    let right = echo.cells.iter().map(|(_, c, _)| *c).max().unwrap_or(0);
    // the rows the kind reads a table from, in the echo and on the user's sheet: the user's
    // cells there are values read, so only the cells right of the tables are theirs
    let echo_start = table_start(spec);
    let user_start = user_table_start(user, spec);
    let in_user_table = |r: u32| user_start.is_some_and(|u| r >= u);
    let anchors = anchors(echo, user, spec);
    let structural = structural_rows(echo, spec);
    // where a row of the user's outside the tables stands in the echo: as far from the
    // nearest key row below it (above it, for rows after the last) as on their sheet, so that
    // a section title stays with its section when the template's rows have moved
    let target = |r: u32| -> Option<u32> {
        let (u, e) = anchors
            .iter()
            .filter(|(u, _)| *u > r)
            .min_by_key(|(u, _)| *u)
            .or_else(|| {
                anchors
                    .iter()
                    .filter(|(u, _)| *u < r)
                    .max_by_key(|(u, _)| *u)
            })?;
        let t = i64::from(*e) + i64::from(r) - i64::from(*u);
        let t = u32::try_from(t).ok()?;
        let free = !structural.contains(&t) && echo_start.is_none_or(|s| t < s);
        free.then_some(t)
    };
    let is_anchor = |r: u32| anchors.iter().any(|(u, _)| *u == r);
    for ((r, c), v) in user.cells() {
        let Ok(c) = u16::try_from(*c) else { continue };
        if c > right {
            put(echo, &mut at, *r, c, CellOut::new(v.to_out(), Fill::Plain));
            continue;
        }
        if is_anchor(*r) || in_user_table(*r) {
            continue;
        }
        let Some(t) = target(*r) else { continue };
        // a title or note of theirs: in place of the template's text there, in its style
        match at.get(&(t, c)) {
            Some(&i) => echo.cells[i].2.value = v.to_out(),
            None => put(echo, &mut at, t, c, CellOut::new(v.to_out(), Fill::Plain)),
        }
    }
    // comments elsewhere: beside the cells they stand on; in a table only on its header, when
    // the user's column is the echo's there
    for ((r, c), text) in user.comments() {
        let Ok(c) = u16::try_from(*c) else { continue };
        if key_rows.iter().any(|(at, _)| at == r) {
            continue;
        }
        let to = if c > right {
            Some(*r)
        } else if in_user_table(*r) {
            let header = Some(*r) == user_start && echo_start == user_start;
            let same = user.get(*r, u32::from(c)).and_then(|v| v.text()).is_some_and(|k| {
                at.get(&(*r, c)).is_some_and(|&i| {
                    matches!(&echo.cells[i].2.value, Out::Text(t) if t.eq_ignore_ascii_case(k.trim()))
                })
            });
            (header && same).then_some(*r)
        } else if is_anchor(*r) {
            None
        } else {
            target(*r)
        };
        if let Some(t) = to {
            attach_comment(echo, &mut at, t, c, text);
        }
    }
}

/// The index of each cell of a sheet by its (row, column) (the last one written there).
pub type Index = std::collections::HashMap<(u32, u16), usize>;

/// The [`Index`] of `s`'s cells.
pub fn index(s: &SheetOut) -> Index {
    s.cells
        .iter()
        .enumerate()
        .map(|(i, (r, c, _))| ((*r, *c), i))
        .collect()
}

/// Writes `cell` at (`row`, `col`), keeping `at` up to date.
fn put(s: &mut SheetOut, at: &mut Index, row: u32, col: u16, cell: CellOut) {
    at.insert((row, col), s.cells.len());
    s.put(row, col, cell);
}

/// The user's comment `theirs` on the echo's cell (`row`, `col`): verbatim, the generated
/// comment the echo has there after a blank line (once: a comment that already holds it, as
/// one read back from a seakeep workbook does, is not given it twice).
/// `at` is the [`Index`] of `echo`'s cells, kept up to date.
pub fn attach_comment(echo: &mut SheetOut, at: &mut Index, row: u32, col: u16, theirs: &str) {
    match at.get(&(row, col)) {
        Some(&i) => {
            let cell = &mut echo.cells[i].2;
            cell.comment = Some(merged(cell.comment.as_deref(), theirs));
        }
        None => put(
            echo,
            at,
            row,
            col,
            CellOut::new(Out::Blank, Fill::Plain).comment(theirs),
        ),
    }
}

/// The user's comment with the generated one appended after a blank line.
///
/// ```
/// use seakeep::kinds::driver::keep::merged;
/// assert_eq!(merged(Some("Default 1.025 t/m³"), "from the GA"), "from the GA\n\nDefault 1.025 t/m³");
/// assert_eq!(merged(Some("Default 1"), "Default 1"), "Default 1");
/// assert_eq!(merged(Some("Default 1"), "mine\n\nDefault 1"), "mine\n\nDefault 1");
/// assert_eq!(merged(Some("Default 1"), "Default 1\nmine"), "mine\n\nDefault 1");
/// assert_eq!(merged(None, "mine"), "mine");
/// // an older seakeep's comment is not kept beside the current one
/// assert_eq!(merged(Some("gm_m: default 2. Unit: m."), "gm_m: default 1. Unit: m."), "gm_m: default 2. Unit: m.");
/// ```
pub fn merged(generated: Option<&str>, theirs: &str) -> String {
    let own = match generated {
        Some(g) if !g.trim().is_empty() => theirs.replace(g, ""),
        _ => theirs.to_string(),
    };
    // a comment an earlier seakeep wrote there (another default or range) is not the user's
    let own: Vec<&str> = own
        .split("\n\n")
        .map(str::trim)
        .filter(|p| !p.is_empty() && !looks_generated(p))
        .collect();
    let own = own.join("\n\n");
    match generated.filter(|g| !g.trim().is_empty()) {
        None => own,
        Some(g) if own.is_empty() => g.to_string(),
        Some(g) => format!("{own}\n\n{g}"),
    }
}

/// Whether a paragraph of a comment is one seakeep writes on an input cell or a list column
/// (`gm_m: default 1.5. Unit: m. …`, `note: optional, …`).
fn looks_generated(p: &str) -> bool {
    let Some((key, rest)) = p.split_once(": ") else {
        return false;
    };
    !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        && ["default", "required", "optional"]
            .iter()
            .any(|w| rest.starts_with(w))
}

/// (user row, echo row) of every key read from a cell of the user's sheet.
fn key_rows(echo: &SheetOut, user: &Sheet, spec: &SheetSpec, params: &Params) -> Vec<(u32, u32)> {
    let rows = param_rows(spec);
    let mut out = Vec::new();
    for r in rows {
        let Row::Param(p) = r else { continue };
        let Some(Origin::Cell(sheet, at)) = params.origin(p) else {
            continue;
        };
        if !sheet.eq_ignore_ascii_case(&user.name) {
            continue;
        }
        if let Some(echo_row) = echo
            .cells
            .iter()
            .find(|(_, c, cell)| *c == 0 && cell.value == Out::Text(p.key.into()))
            .map(|(row, _, _)| *row)
        {
            out.push((*at, echo_row));
        }
    }
    out
}

/// (user row, echo row) of every row both have that holds a key of the sheet in column A
/// (read or left to its default), and of the parameter table's header.
fn anchors(echo: &SheetOut, user: &Sheet, spec: &SheetSpec) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    // the rows with a text in column A (not every row up to the last: a stray cell far
    // down the sheet costs nothing)
    let rows: Vec<u32> = user
        .cells()
        .filter(|((_, c), _)| *c == 0)
        .map(|((r, _), _)| *r)
        .collect();
    for r in rows {
        if !is_key_row(user, r, spec) {
            continue;
        }
        let Some(k) = user.key_at(r, 0) else { continue };
        let e = echo.cells.iter().find(|(_, c, cell)| {
            *c == 0 && matches!(&cell.value, Out::Text(t) if t.eq_ignore_ascii_case(&k))
        });
        if let Some((er, _, _)) = e {
            out.push((r, *er));
        }
    }
    out
}

/// The parameter rows of a sheet.
fn param_rows(spec: &SheetSpec) -> &'static [Row] {
    match &spec.content {
        Content::Params(rows, _) | Content::ParamsMatrix(rows, _) => rows,
        _ => &[],
    }
}

/// Whether row `r` of the user's sheet holds a key of the sheet, or the parameter table's
/// header, in column A (read, or left to its default: the echo's row is the schema's).
fn is_key_row(user: &Sheet, r: u32, spec: &SheetSpec) -> bool {
    let Some(k) = user.key_at(r, 0) else {
        return false;
    };
    k == "key"
        || param_rows(spec)
            .iter()
            .any(|row| matches!(row, Row::Param(p) if p.key == k))
}

/// The echo's rows that are its own structure: the parameter table's header and each key's
/// row (column A). Every other row holds guidance or a section title, which the user's text
/// may replace.
fn structural_rows(echo: &SheetOut, spec: &SheetSpec) -> Vec<u32> {
    echo.cells
        .iter()
        .filter(|(_, c, cell)| {
            *c == 0
                && match &cell.value {
                    Out::Text(t) => {
                        t == "Key"
                            || param_rows(spec)
                                .iter()
                                .any(|row| matches!(row, Row::Param(p) if p.key == t))
                    }
                    _ => false,
                }
        })
        .map(|(r, _, _)| *r)
        .collect()
}

/// The echo's first row of a list, matrix or formula table (the template's layout); `None`
/// for a sheet of parameters only.
fn table_start(spec: &SheetSpec) -> Option<u32> {
    let top = spec.guidance.len() as u32 + 1;
    match &spec.content {
        Content::Params(_, None) => None,
        Content::Params(rows, Some(_)) | Content::ParamsMatrix(rows, _) => {
            Some(top + rows.len() as u32 + 2)
        }
        Content::Matrix(_) | Content::List(_) | Content::Formulas => Some(top),
    }
}

/// The first row of the user's sheet that starts a table the kind reads: a header naming a
/// list column, a matrix corner (`Hs \ Tz`) or the formula table's `Name`.
fn user_table_start(user: &Sheet, spec: &SheetSpec) -> Option<u32> {
    let list: Vec<&str> = sheet_spec::list_of(spec)
        .map(|l| l.columns.iter().map(|c| c.key).collect())
        .unwrap_or_default();
    let matrix = matches!(spec.content, Content::ParamsMatrix(..) | Content::Matrix(_));
    let formulas = matches!(spec.content, Content::Formulas);
    let mut rows = user
        .cells()
        .filter(|((_, c), _)| *c == 0)
        .map(|((r, _), _)| *r);
    rows.find(|r| {
        user.key_at(*r, 0).is_some_and(|k| {
            list.contains(&k.as_str()) || (matrix && k.contains('\\')) || (formulas && k == "name")
        })
    })
}
