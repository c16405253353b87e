//! seakeep: closed-form seakeeping, operability and risk models evaluated from colour-coded
//! Excel workbooks, with colour-coded result workbooks and JSON for design tools.
//!
//! Layers, each importing only those below it (docs/ARCHITECTURE.md):
//! - [`models`] (pure physics and statistics, SI), [`workbook`] (cells, sheets, colours, CSV,
//!   the atomic commit of outputs) and [`engine`] (quantities, plugin formulas, the model
//!   registry): each imports nothing else of the crate;
//! - [`kinds`]: the workbook kinds (one module each) on one driver ([`kinds::driver`]), with
//!   what several kinds share in [`kinds::common`];
//! - [`input_json`] (an input document as JSON, both ways), [`result_json`] (the result
//!   document as JSON) and [`json_schema`] (the JSON Schemas of both documents);
//! - [`api`]: the one entry point (an input in, a result document out), used by [`batch`]
//!   (many inputs, shards, summaries), [`cli`] and the Python package.
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
#![cfg_attr(test, allow(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod api;
pub mod batch;
pub mod cli;
pub mod engine;
pub mod input_json;
pub mod json_schema;
pub mod kinds;
pub mod models;
pub mod result_json;
pub mod testing;
pub mod workbook;
