//! The dissertation's published numbers, typed in under `data/published/grau2002/`.

use latdyn_core::{Error, Result};
use serde::Deserialize;
use std::path::Path;

/// Table 5.1: slope and r² of each one-at-a-time parameter and response (p. 63).
#[derive(Debug, Clone, Deserialize)]
pub struct Table51Row {
    pub source: String,
    pub page: u32,
    pub response: String,
    pub parameter: String,
    pub slope: f64,
    pub r_squared: f64,
    pub note: String,
}

/// Eqs. 5.1–5.8: y = A·e^{k·x} for the b variation (p. 60).
#[derive(Debug, Clone, Deserialize)]
pub struct SemiLogRow {
    pub source: String,
    pub page: u32,
    pub response: String,
    #[serde(rename = "A")]
    pub a: f64,
    pub k: f64,
    pub note: String,
}

/// Tables 5.2–5.4: one coefficient of one multiple regression, with the model's F and R².
#[derive(Debug, Clone, Deserialize)]
pub struct CoefficientRow {
    pub source: String,
    pub page: u32,
    pub response: String,
    pub term: String,
    pub coefficient: f64,
    pub f_statistic: f64,
    pub r_squared: f64,
    pub printed: String,
    pub interpretation: String,
}

/// A value the typist believes the dissertation misprinted.
#[derive(Debug, Clone, Deserialize)]
pub struct Erratum {
    pub source: String,
    pub page: u32,
    pub response: String,
    pub item: String,
    pub printed_value: String,
    pub suspected_value: String,
    pub confidence: String,
    pub evidence: String,
}

/// Everything published, by table.
#[derive(Debug, Clone)]
pub struct Published {
    pub table_5_1: Vec<Table51Row>,
    pub semi_log: Vec<SemiLogRow>,
    /// Rows of Tables 5.2, 5.3 and 5.4 (`source` tells which).
    pub coefficients: Vec<CoefficientRow>,
    pub errata: Vec<Erratum>,
}

fn read<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<Vec<T>> {
    let mut r = csv::Reader::from_path(path).map_err(|e| Error::data(path, e))?;
    r.deserialize().map(|row| row.map_err(|e| Error::data(path, e))).collect()
}

impl Published {
    pub fn load(dir: &Path) -> Result<Published> {
        let mut coefficients = Vec::new();
        for t in ["table_5_2.csv", "table_5_3.csv", "table_5_4.csv"] {
            coefficients.extend(read::<CoefficientRow>(&dir.join(t))?);
        }
        Ok(Published {
            table_5_1: read(&dir.join("table_5_1.csv"))?,
            semi_log: read(&dir.join("eqs_5_1_to_5_8.csv"))?,
            coefficients,
            errata: read(&dir.join("suspected_errata.csv"))?,
        })
    }

    /// The tables' names in order, with the analysis block of `studies/grau2002` that fits them.
    pub fn multiple_tables() -> [(&'static str, &'static str); 3] {
        [("Table 5.2", "table-5.2"), ("Table 5.3", "table-5.3"), ("Table 5.4", "table-5.4")]
    }
}
