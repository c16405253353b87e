//! The one presentation step of a run: the result workbook put together from what the
//! evaluation of the base case (and of its design variants) returned.
//!
//! The evaluation ([`super::evaluate_with`]) returns an [`Evaluation`]: the run's output
//! (results, tables, warnings, Log lines: everything the JSON document is written from) and,
//! when a workbook is wanted, the sheets only the evaluation can build (the result tables
//! with their charts, the input as used, the user's other sheets) with the Summary's facts.
//! The design variants add their comparison to it ([`super::variants`]). [`present`] then
//! builds the Summary, `Results`, the variants' sheets and the Log, fits the whole to Excel's
//! limits and writes the Summary's guide, in that order and once: no sheet is looked up by
//! name or rewritten after it is placed.

use super::sheets::{self, SummaryParts};
use super::types::{Evaluation, KindInfo, RunOutput};
use super::variants::{self, VARIANTS_SHEET};
use crate::workbook::write::fit_excel_limits;

/// The run's output with its result workbook: Summary (the sheet the workbook opens on),
/// `Results`, `Variants results`, the result tables, the input as used, the user's other
/// sheets, the `Variants` echo, the Log. The workbook is made to fit Excel's limits (long
/// texts cut, cells beyond the grid left out; every change a warning, on the Log too), then
/// the Summary gets the run's warnings and its guide to the sheets as they finally are.
///
/// An evaluation without workbook parts (a JSON-only run, a variant) is returned as it is.
pub fn present(ev: Evaluation, info: &KindInfo) -> RunOutput {
    let Evaluation { mut output, book } = ev;
    let Some(b) = book else {
        return output;
    };
    let mut summary = sheets::summary_sheet(&SummaryParts {
        kind: info,
        input: &b.input_name,
        ship: b.ship,
        condition: &b.condition,
        headline: b
            .headline
            .iter()
            .filter_map(|&i| output.results.get(i))
            .collect(),
        checks: &output.checks,
    });
    let mut body = vec![sheets::results_sheet(
        info,
        &b.input_name,
        &b.condition,
        &output.results,
    )];
    if let Some(v) = &b.variants {
        body.push(variants::results_sheet(
            &v.listed,
            &v.comparison,
            &output.results,
        ));
    }
    body.extend(b.tables);
    body.extend(b.echoes);
    body.extend(b.others);
    if let Some(v) = &b.variants {
        body.push(variants::echo_sheet(&v.listed));
    }
    // Only user text (echoed expressions, notes) grows that long: the input keeps it; Log
    // lines are in the JSON in full.
    let full = "the input workbook keeps the full text";
    let mut changes = fit_excel_limits(std::slice::from_mut(&mut summary), full);
    for s in &mut body {
        changes.extend(fit_excel_limits(std::slice::from_mut(s), full));
    }
    let fitted = !changes.is_empty();
    output.warnings.extend(changes);
    let mut log = sheets::log_sheet(&output.warnings, &output.log);
    if fitted {
        fit_excel_limits(
            std::slice::from_mut(&mut log),
            "the JSON document (--json) keeps the full text",
        );
    }
    body.push(log);
    let inputs: Vec<&str> = info
        .sheets
        .iter()
        .map(|s| s.name)
        .chain([VARIANTS_SHEET.name])
        .collect();
    sheets::append_guide(&mut summary, &body, &inputs, &output.warnings);
    body.insert(0, summary);
    output.workbook = body;
    output
}

#[cfg(test)]
#[path = "tests/present.rs"]
mod tests;
