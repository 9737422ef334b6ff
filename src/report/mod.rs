//! Reports: tables (Markdown, CSV, text) and figures.

pub mod figures;
pub mod tables;
pub mod text;
