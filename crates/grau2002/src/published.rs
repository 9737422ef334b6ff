//! The dissertation's published numbers, typed in under `data/published/grau2002/`.

use crate::vocabulary::Source;
use latdyn_core::{Error, Result};
use latdyn_model::{Param, Response};
use serde::{Deserialize, Deserializer};
use std::path::Path;

/// A response column given by its canonical name.
fn response<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Response, D::Error> {
    let name = String::deserialize(d)?;
    Response::parse(&name).ok_or_else(|| serde::de::Error::custom(format!("unknown response {name:?}")))
}

/// A parameter column given by its name.
fn param<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Param, D::Error> {
    let name = String::deserialize(d)?;
    Param::parse(&name).ok_or_else(|| serde::de::Error::custom(format!("unknown parameter {name:?}")))
}

/// Table 5.1: slope and r² of each one-at-a-time parameter and response (p. 63).
#[derive(Debug, Clone, Deserialize)]
pub struct Table51Row {
    pub source: Source,
    pub page: u32,
    #[serde(deserialize_with = "response")]
    pub response: Response,
    #[serde(deserialize_with = "param")]
    pub parameter: Param,
    pub slope: f64,
    pub r_squared: f64,
    pub note: String,
}

/// Eqs. 5.1–5.8: y = A·e^{k·x} for the b variation (p. 60).
#[derive(Debug, Clone, Deserialize)]
pub struct SemiLogRow {
    pub source: Source,
    pub page: u32,
    #[serde(deserialize_with = "response")]
    pub response: Response,
    #[serde(rename = "A")]
    pub a: f64,
    pub k: f64,
    pub note: String,
}

/// Tables 5.2–5.4: one coefficient of one multiple regression, with the model's F and R².
#[derive(Debug, Clone, Deserialize)]
pub struct CoefficientRow {
    pub source: Source,
    pub page: u32,
    #[serde(deserialize_with = "response")]
    pub response: Response,
    /// As the fits tables write it: `intercept`, `mass_kg`, `mass_kg:stability_factor`.
    pub term: String,
    pub coefficient: f64,
    pub f_statistic: f64,
    pub r_squared: f64,
    pub printed: String,
    pub interpretation: String,
}

/// How sure the typist is of a suspected misprint: the `confidence` column.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display
)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum Confidence {
    High,
    Medium,
    Low,
}
latdyn_core::named_by_strum!(Confidence);

/// A value the typist believes the dissertation misprinted.
#[derive(Debug, Clone, Deserialize)]
pub struct Erratum {
    /// A table or equation (see [`Erratum::table`]), or a page of the text.
    pub source: String,
    pub page: u32,
    #[serde(deserialize_with = "response")]
    pub response: Response,
    /// The coefficient's term as the fits tables write it, or what else was misprinted.
    pub item: String,
    pub printed_value: String,
    pub suspected_value: String,
    pub confidence: Confidence,
    pub evidence: String,
}

impl Erratum {
    /// The table or equation the misprint is in; `None` for one in the text.
    pub fn table(&self) -> Option<Source> {
        Source::parse(&self.source)
    }
}

/// Everything published, by table.
#[derive(Debug, Clone, Default)]
pub struct Published {
    pub table_5_1: Vec<Table51Row>,
    pub semi_log: Vec<SemiLogRow>,
    /// Rows of Tables 5.2, 5.3 and 5.4 (`source` tells which), main effects before cross products.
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
}

impl Published {
    /// The number of observations a multiple-regression table's published F and R² imply, for each
    /// of its responses: F = (R²/p)/((1 − R²)/(n − p − 1)) with p its terms besides the intercept.
    pub fn implied_observations(&self, table: Source) -> Vec<(Response, usize)> {
        let mut out: Vec<(Response, usize)> = Vec::new();
        for row in self.coefficients.iter().filter(|r| r.source == table) {
            if out.iter().any(|(r, _)| *r == row.response) {
                continue;
            }
            let terms = self.coefficients.iter().filter(|r| r.source == table && r.response == row.response);
            let p = terms.filter(|r| r.term != "intercept").count() as f64;
            let n = p + 1.0 + row.f_statistic * p * (1.0 - row.r_squared) / row.r_squared;
            out.push((row.response, n.round() as usize));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_confidence_reads_from_its_name() {
        use latdyn_core::Named;
        use serde::de::IntoDeserializer;
        for &c in Confidence::ALL {
            let de: serde::de::value::StrDeserializer<'_, serde::de::value::Error> = c.name().into_deserializer();
            assert_eq!(Confidence::deserialize(de), Ok(c), "{}", c.name());
            assert_eq!(c.name().parse::<Confidence>(), Ok(c));
            assert_eq!(c.to_string(), c.name());
        }
    }

    #[test]
    fn the_published_csvs_load_typed() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/published/grau2002");
        let p = Published::load(&dir).unwrap();
        assert_eq!(p.table_5_1.len(), 40);
        assert_eq!(
            p.semi_log.iter().map(|r| r.source).collect::<Vec<_>>(),
            (1..=8).map(Source::Eq).collect::<Vec<_>>()
        );
        assert!(p.coefficients.iter().any(|r| r.source == Source::Table5_3));
        assert!(p.errata.iter().any(|e| e.table().is_none()));
        let n = |t| p.implied_observations(t).into_iter().map(|(_, n)| n).collect::<Vec<_>>();
        assert_eq!(n(Source::Table5_3), [49; 3], "Table 5.3 was fitted on the 7 × 7 sub-grid");
        // Table 5.2's y5 is the suspected misprint of F or R² (suspected_errata.csv: n = 2499)
        assert_eq!(n(Source::Table5_2)[4], 2499);
    }
}
