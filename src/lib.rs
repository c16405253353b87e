//! seakeep: closed-form seakeeping, operability and risk models evaluated from colour-coded
//! Excel workbooks, with colour-coded result workbooks and JSON for design tools.
//!
//! Layers: [`workbook`] (cells, sheets, colours), [`engine`] (quantities, plugin formulas,
//! registries), [`models`] (pure physics), [`kinds`] (one module per workbook kind), [`cli`].
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
#![cfg_attr(test, allow(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod api;
pub mod batch;
pub mod cli;
pub mod engine;
pub mod input_json;
pub mod kinds;
pub mod models;
pub mod schema;
pub mod workbook;
