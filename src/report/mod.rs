//! Reports: tables (Markdown, CSV, text) and figures.

pub mod tables;
pub mod text;
