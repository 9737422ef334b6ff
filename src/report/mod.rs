//! Reports: tables (Markdown, CSV, text) and figures.

pub mod text;
