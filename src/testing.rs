//! A test case over [`api::run`], in the manner of rust_xlsxwriter's test runner: what goes in
//! (a workbook or JSON file, or sheets written to a temporary workbook), its side files and
//! the detail asked for, then the run's document, its JSON or its problems. The tests of the
//! crate run their inputs through it, so that they exercise the library as a design tool
//! calls it.
//!
//! ```
//! use seakeep::kinds::{AnyKind, KINDS};
//! use seakeep::testing::Case;
//! let sheets = KINDS[0].template();
//! let doc = Case::sheets(sheets).run()?;
//! assert!(!doc.output().results.is_empty());
//! # Ok::<(), seakeep::api::Problems>(())
//! ```

use crate::api::{self, Document, Input, Problems};
use crate::kinds::Detail;
use crate::workbook::write::SheetOut;
use serde_json::Value as J;
use std::path::PathBuf;

/// One input to run and how.
#[derive(Debug, Clone)]
pub struct Case {
    source: Source,
    side_files: Vec<(String, PathBuf)>,
    detail: Detail,
}

#[derive(Debug, Clone)]
enum Source {
    File(PathBuf),
    Sheets(Vec<SheetOut>),
}

impl Case {
    /// A workbook (`.xlsx`, `.xlsm`, `.xls`, `.ods`) or a JSON input document on disk.
    pub fn file(path: impl Into<PathBuf>) -> Self {
        Self {
            source: Source::File(path.into()),
            side_files: Vec::new(),
            detail: Detail::Full,
        }
    }

    /// Sheets (a template edited in memory), written to a temporary `case.xlsx` when run.
    pub fn sheets(sheets: Vec<SheetOut>) -> Self {
        Self {
            source: Source::Sheets(sheets),
            side_files: Vec::new(),
            detail: Detail::Full,
        }
    }

    /// A side file that replaces a sheet (`rao`, `samples`, `hull`, `waves`: the flag's name
    /// without `--`).
    pub fn side_file(mut self, name: impl Into<String>, path: impl Into<PathBuf>) -> Self {
        self.side_files.push((name.into(), path.into()));
        self
    }

    /// What the run builds ([`Detail::Full`] unless set).
    pub fn detail(mut self, detail: Detail) -> Self {
        self.detail = detail;
        self
    }

    /// Runs the case.
    ///
    /// # Errors
    /// The input's problems, as [`api::run`] gives them; [`Problems::Internal`] when the sheets
    /// cannot be written to a temporary workbook.
    pub fn run(&self) -> Result<Document, Problems> {
        match &self.source {
            Source::File(path) => api::run_with(&self.input(path.clone()), self.detail),
            Source::Sheets(sheets) => {
                let dir = tempfile::tempdir()
                    .map_err(|e| Problems::Internal(format!("no temporary folder: {e}")))?;
                let path = dir.path().join("case.xlsx");
                crate::workbook::write::save(&path, sheets)
                    .map_err(|e| Problems::Internal(format!("cannot write the case: {e}")))?;
                api::run_with(&self.input(path), self.detail)
            }
        }
    }

    /// The JSON document of the run.
    ///
    /// # Errors
    /// As [`Case::run`].
    pub fn json(&self) -> Result<J, Problems> {
        self.run().map(|d| d.json())
    }

    fn input(&self, path: PathBuf) -> Input {
        self.side_files
            .iter()
            .fold(Input::file(path), |input, (name, p)| {
                input.side_file(name.clone(), p.clone())
            })
    }
}
