//! Workbook I/O: reading cells with calamine and writing colour-coded sheets with
//! rust_xlsxwriter. Knows cells, sheets, tables and colours — nothing of ships.

pub mod coerce;
pub mod comments;
pub mod commit;
pub mod csv;
pub mod format;
pub mod problem;
pub mod read;
pub mod tables;
pub mod write;

pub use problem::{address, Problem};
pub use read::{Book, Sheet, Value};
