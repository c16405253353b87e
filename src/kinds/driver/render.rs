//! The template and the input echo of a sheet: every sheet of a kind rendered from its
//! declaration ([`SheetSpec`]) — guidance, the parameter table with its comments and
//! drop-downs, lists, the matrix, the formula table — filled with the examples or with the
//! values a run used.

use super::sheet_spec::*;
use crate::workbook::tables::{self, FORMULA_HEADER};
use crate::workbook::write::{CellOut, Fill, Out, SheetOut};

/// The comment on an input cell: default, unit and range.
pub fn comment(p: &Param) -> String {
    let d = match p.default {
        Default::Required => "required (no default)".to_string(),
        Default::Num(x) => format!("default {x}"),
        Default::Word(w) => format!("default {w}"),
        Default::Switch(b) => format!("default {}", if b { "yes" } else { "no" }),
        Default::Key(k) => format!("default: the value of {}", k.key),
        Default::Computed(c) => format!("default: {c}"),
    };
    let unit = if p.unit.is_empty() { "—" } else { p.unit };
    format!(
        "{}: {d}. Unit: {unit}. Valid: {}.",
        p.key,
        expectation(&p.ty, p.unit)
    )
}

fn example_out(e: &Example) -> Out {
    match e {
        Example::Num(x) => Out::Number(*x),
        Example::Text(t) => Out::Text((*t).into()),
        Example::Switch(b) => Out::Text(if *b { "yes".into() } else { "no".into() }),
        Example::Empty => Out::Blank,
    }
}

/// What to write into a sheet: the template's examples or the values read.
#[derive(Debug, Clone, Copy)]
pub enum Fillin<'a> {
    /// The template (example values).
    Template,
    /// The values actually used, for the echo in a result workbook: parameters, the sheet's
    /// list records, the formula rows and the sheet's matrix.
    Echo(
        &'a Params,
        &'a [Record],
        &'a [tables::FormulaRow],
        Option<&'a tables::Matrix>,
    ),
}

/// Renders one sheet of a kind in the colour code: guidance, parameter table, list table or
/// formula table.
pub fn render(spec: &SheetSpec, fill: Fillin<'_>) -> SheetOut {
    let mut s = SheetOut::new(spec.name);
    let mut row = 0u32;
    for g in spec.guidance {
        s.put(row, 0, CellOut::new(*g, Fill::Guidance));
        row += 1;
    }
    row += 1;
    s.widths = vec![(0, 28.0), (1, 50.0), (2, 14.0), (3, 16.0), (4, 60.0)];
    let mut list_header_row = row;
    if let Content::Params(rows, _) | Content::ParamsMatrix(rows, _) = spec.content {
        row = render_params(&mut s, row, rows, fill);
        list_header_row = row;
    }
    if let Content::ParamsMatrix(_, m) | Content::Matrix(m) = spec.content {
        render_matrix(&mut s, list_header_row, m, fill);
        // the matrix shares the parameter table's columns: the period columns narrow (a
        // parameter's label may be cut by its value; the Note column says the rest)
        let last = s.cells.iter().map(|(_, c, _)| *c).max().unwrap_or(4);
        // column B also holds the parameter labels when the sheet has a parameter table
        let b = if matches!(spec.content, Content::ParamsMatrix(..)) {
            30.0
        } else {
            10.0
        };
        s.widths = std::iter::once((0, 28.0))
            .chain([(1, b)])
            .chain((2..=last).map(|c| (c, 10.0)))
            .collect();
    }
    if let Some(list) = list_of(spec) {
        render_list(&mut s, list_header_row, list, fill);
        if matches!(spec.content, Content::List(_)) {
            s.freeze = Some((list_header_row + 1, 0));
            fit_list_widths(&mut s, list_header_row);
        }
    }
    if let Content::Formulas = spec.content {
        render_formulas(&mut s, row, fill);
    }
    s.show_inputs_as_typed();
    s
}

/// The value, fill and note of a parameter cell: the template's example, or the value used
/// (input green when read, grey when a default was applied).
fn param_cell(p: &Param, fill: Fillin<'_>) -> (Out, Fill, String) {
    match fill {
        Fillin::Template => (example_out(&p.example), Fill::Input, p.note.to_string()),
        Fillin::Echo(params, _, _, _) => match (params.get(p), params.origin(p)) {
            (Some(v), Some(Origin::Cell(..))) => (v.out(), Fill::Input, p.note.to_string()),
            (Some(v), Some(Origin::Derived(from))) => {
                (v.out(), Fill::Intermediate, from.to_string())
            }
            (Some(v), _) => (v.out(), Fill::Intermediate, "default applied".to_string()),
            (None, _) => (Out::Blank, Fill::Intermediate, "not used".to_string()),
        },
    }
}

/// The widths of a sheet that holds a list alone: each column as wide as its header and
/// values from `header` down (at least 10), so that a sixth or later column's header is not
/// cut; the guidance above overflows.
pub fn fit_list_widths(s: &mut SheetOut, header: u32) {
    let (head, list): (Vec<_>, Vec<_>) = std::mem::take(&mut s.cells)
        .into_iter()
        .partition(|(r, _, _)| *r < header);
    s.cells = list;
    s.fit_widths();
    let list = std::mem::replace(&mut s.cells, head);
    s.cells.extend(list);
    for w in &mut s.widths {
        w.1 = w.1.max(10.0);
    }
}

/// The parameter table from `row`; returns the row after it and its blank spacer.
fn render_params(s: &mut SheetOut, mut row: u32, rows: &[Row], fill: Fillin<'_>) -> u32 {
    for (c, h) in ["Key", "Parameter", "Value", "Unit", "Note"]
        .iter()
        .enumerate()
    {
        s.put(row, c as u16, CellOut::new(*h, Fill::Guidance).bold());
    }
    s.freeze = Some((row + 1, 0));
    row += 1;
    for r in rows {
        match r {
            Row::Section(t) => {
                s.put(row, 1, CellOut::new(*t, Fill::Plain).bold());
            }
            Row::Param(p) => {
                s.put(row, 0, CellOut::new(p.key, Fill::Plain));
                s.put(row, 1, CellOut::new(p.label, Fill::Plain));
                s.put(row, 3, CellOut::new(p.unit, Fill::Plain));
                let (value, cell_fill, note) = param_cell(p, fill);
                s.put(row, 2, CellOut::new(value, cell_fill).comment(comment(p)));
                if let Some(words) = choices(&p.ty) {
                    s.validations.push((row, 2, words));
                }
                if !note.is_empty() {
                    s.put(row, 4, CellOut::new(note, Fill::Plain));
                }
            }
        }
        row += 1;
    }
    row + 1
}

/// The matrix table with its corner at `r0`: the echoed matrix, or the template's CSV.
fn render_matrix(s: &mut SheetOut, r0: u32, m: MatrixSpec, fill: Fillin<'_>) {
    let (periods, hs, values, corner) = match fill {
        Fillin::Echo(_, _, _, Some(mx)) => (
            mx.periods.clone(),
            mx.hs.clone(),
            mx.values.clone(),
            match mx.period_kind {
                tables::PeriodKind::Tz => "Hs \\ Tz",
                tables::PeriodKind::Tp => "Hs \\ Tp",
            },
        ),
        _ => {
            let (p, h, v) = parse_csv_matrix(m.template_csv);
            (p, h, v, m.corner)
        }
    };
    s.put(r0, 0, CellOut::new(corner, Fill::Guidance).bold().comment("Hs (m) down, period (s) across; blank = 0; probabilities or counts (normalised when the sum differs from 1)"));
    if matches!(fill, Fillin::Echo(..)) && !hs.is_empty() && !periods.is_empty() {
        // the sea states as used, as a heat map: white = rare, orange = most frequent
        s.heat_maps
            .push((r0 + 1, 1, r0 + hs.len() as u32, periods.len() as u16));
    }
    s.freeze = Some((r0 + 1, 1));
    s.print_header = Some(r0);
    for (j, p) in periods.iter().enumerate() {
        s.put(r0, 1 + j as u16, CellOut::new(*p, Fill::Guidance).bold());
    }
    for (i, h) in hs.iter().enumerate() {
        s.put(
            r0 + 1 + i as u32,
            0,
            CellOut::new(*h, Fill::Guidance).bold(),
        );
        for (j, v) in values.get(i).into_iter().flatten().enumerate() {
            if *v != 0.0 {
                s.put(
                    r0 + 1 + i as u32,
                    1 + j as u16,
                    CellOut::new(*v, Fill::Input),
                );
            } else {
                s.put(
                    r0 + 1 + i as u32,
                    1 + j as u16,
                    CellOut::new(Out::Blank, Fill::Input),
                );
            }
        }
    }
}

/// The list table with its header at `header`: the template's examples or the records read.
fn render_list(s: &mut SheetOut, header: u32, list: List, fill: Fillin<'_>) {
    let records: Vec<Vec<Out>> = match fill {
        Fillin::Template => list
            .examples
            .iter()
            .map(|r| r.iter().map(example_out).collect())
            .collect(),
        Fillin::Echo(_, recs, _, _) => recs
            .iter()
            .map(|r| {
                list.columns
                    .iter()
                    .map(|c| {
                        r.values
                            .get(c.key)
                            .and_then(|v| v.as_ref())
                            .map_or(Out::Blank, Val::out)
                    })
                    .collect()
            })
            .collect(),
    };
    for (c, col) in list.columns.iter().enumerate() {
        let note = format!(
            "{}: {}{}. Valid: {}.",
            col.key,
            if col.required { "required" } else { "optional" },
            if col.unit.is_empty() {
                String::new()
            } else {
                format!(", {}", col.unit)
            },
            expectation(&col.ty, "")
        );
        s.put(
            header,
            c as u16,
            CellOut::new(col.key, Fill::Guidance).bold().comment(note),
        );
    }
    for (i, r) in records.iter().enumerate() {
        for (c, v) in r.iter().enumerate() {
            s.put(
                header + 1 + i as u32,
                c as u16,
                CellOut::new(v.clone(), Fill::Input),
            );
        }
    }
    // An empty list in the template (Variants): green rows to type into.
    let rows = if records.is_empty() && matches!(fill, Fillin::Template) {
        for i in 0..TYPING_ROWS {
            for c in 0..list.columns.len() {
                s.put(
                    header + 1 + i,
                    c as u16,
                    CellOut::new(Out::Blank, Fill::Input),
                );
            }
        }
        TYPING_ROWS
    } else {
        records.len() as u32 + TYPING_ROWS
    };
    for (c, col) in list.columns.iter().enumerate() {
        if let Some(words) = choices(&col.ty) {
            for i in 0..rows {
                s.validations
                    .push((header + 1 + i, c as u16, words.clone()));
            }
        }
    }
    s.print_header = Some(header);
}

/// Empty input rows offered below a template's list and formula tables.
const TYPING_ROWS: u32 = 20;

/// The words a drop-down offers for a key of type `ty` (none for numbers and names).
fn choices(ty: &Ty) -> Option<Vec<String>> {
    match ty {
        Ty::Switch => Some(vec!["yes".into(), "no".into()]),
        Ty::Word(words) => Some(words.iter().map(|w| (*w).to_string()).collect()),
        _ => None,
    }
}

/// The formula table from `row`, its Expression column text-formatted for new rows too.
fn render_formulas(s: &mut SheetOut, row: u32, fill: Fillin<'_>) {
    for (c, h) in FORMULA_HEADER.iter().enumerate() {
        let title = ["Name", "Expression", "Unit", "Description"][c];
        let _ = h;
        s.put(row, c as u16, CellOut::new(title, Fill::Guidance).bold());
    }
    s.widths = vec![(0, 28.0), (1, 60.0), (2, 10.0), (3, 60.0)];
    s.freeze = Some((row + 1, 0));
    if let Fillin::Echo(_, _, formulas, _) = fill {
        for (i, f) in formulas.iter().enumerate() {
            let r = row + 1 + i as u32;
            s.put(r, 0, CellOut::new(f.name.as_str(), Fill::Input));
            s.put(
                r,
                1,
                CellOut::new(f.expression.as_str(), Fill::Input).as_text(),
            );
            s.put(r, 2, CellOut::new(f.unit.as_str(), Fill::Input));
            s.put(r, 3, CellOut::new(f.description.as_str(), Fill::Input));
        }
    }
    // keep the Expression column text-formatted for new rows too; the template's first
    // rows are green to type into
    for i in 0..50u32 {
        let r = row + 1 + i;
        let fill = if matches!(fill, Fillin::Template) && i < TYPING_ROWS {
            Fill::Input
        } else {
            Fill::Plain
        };
        for c in 0..4u16 {
            if !s.cells.iter().any(|(rr, cc, _)| *rr == r && *cc == c)
                && (c == 1 || fill == Fill::Input)
            {
                let cell = CellOut::new(Out::Blank, fill);
                s.put(r, c, if c == 1 { cell.as_text() } else { cell });
            }
        }
    }
    s.print_header = Some(row);
}
