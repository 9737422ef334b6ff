//! The dissertation's published numbers, typed in under `data/published/grau2002/`.

use latdyn_core::{Error, Result};
use latdyn_model::{Param, Response};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::path::Path;

/// The published table (or equation) a number comes from, as the CSVs' `source` column names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(try_from = "String")]
pub enum Source {
    /// Table 5.1: slope and r² of each one-at-a-time fit (p. 63).
    Table5_1,
    /// Eq. 5.n, n = 1…8: the semi-log fit y = A·e^{k·b} of response yn (p. 60).
    Eq(u8),
    /// Table 5.2: multiple regression on the four factorial parameters (p. 64).
    Table5_2,
    /// Table 5.3: multiple regression of the time responses on m and Iz (p. 65).
    Table5_3,
    /// Table 5.4: multiple regression with the pairwise cross products (p. 66).
    Table5_4,
}

impl Source {
    /// The multiple-regression tables, in the dissertation's order.
    pub const MULTIPLE_REGRESSIONS: [Source; 3] = [Source::Table5_2, Source::Table5_3, Source::Table5_4];

    /// The sections of comparison.md in order, each named by one of its sources.
    pub const SECTIONS: [Source; 5] =
        [Source::Table5_1, Source::Eq(1), Source::Table5_2, Source::Table5_3, Source::Table5_4];

    /// The source of a CSV's `source` text (`Table 5.1`, `Eq. 5.3`, …).
    pub fn parse(text: &str) -> Option<Source> {
        match text {
            "Table 5.1" => Some(Source::Table5_1),
            "Table 5.2" => Some(Source::Table5_2),
            "Table 5.3" => Some(Source::Table5_3),
            "Table 5.4" => Some(Source::Table5_4),
            _ => {
                let n: u8 = text.strip_prefix("Eq. 5.")?.parse().ok()?;
                (1..=8).contains(&n).then_some(Source::Eq(n))
            }
        }
    }

    /// The analysis block of `studies/grau2002` that fits this source's numbers.
    pub fn analysis(self) -> &'static str {
        match self {
            Source::Table5_1 | Source::Eq(_) => "table-5.1",
            Source::Table5_2 => "table-5.2",
            Source::Table5_3 => "table-5.3",
            Source::Table5_4 => "table-5.4",
        }
    }

    /// Whether the source is fitted from the one-at-a-time runs (Table 5.1 and the semi-log
    /// equations) rather than from the factorial.
    pub fn is_one_at_a_time(self) -> bool {
        matches!(self, Source::Table5_1 | Source::Eq(_))
    }

    /// Whether two sources fall in one section of comparison.md: Eqs. 5.1–5.8 are one.
    pub fn same_section(self, other: Source) -> bool {
        std::mem::discriminant(&self) == std::mem::discriminant(&other)
    }

    /// The name of the source's section in comparison.md.
    pub fn section_name(self) -> &'static str {
        match self {
            Source::Table5_1 => "Table 5.1",
            Source::Eq(_) => "Eqs. 5.1–5.8",
            Source::Table5_2 => "Table 5.2",
            Source::Table5_3 => "Table 5.3",
            Source::Table5_4 => "Table 5.4",
        }
    }
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Source::Eq(n) => write!(f, "Eq. 5.{n}"),
            other => f.write_str(other.section_name()),
        }
    }
}

impl TryFrom<String> for Source {
    type Error = String;
    fn try_from(text: String) -> std::result::Result<Source, String> {
        Source::parse(&text).ok_or_else(|| format!("unknown source {text:?} (expected Table 5.1–5.4 or Eq. 5.1–5.8)"))
    }
}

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
    pub confidence: String,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_print_as_the_csvs_write_them() {
        for text in ["Table 5.1", "Eq. 5.1", "Eq. 5.8", "Table 5.2", "Table 5.3", "Table 5.4"] {
            assert_eq!(Source::parse(text).map(|s| s.to_string()).as_deref(), Some(text));
        }
        assert_eq!(Source::parse("Eq. 5.9"), None);
        assert_eq!(Source::parse("text p.72"), None);
        assert!(Source::Eq(3).same_section(Source::Eq(7)) && !Source::Eq(3).same_section(Source::Table5_1));
        assert_eq!(Source::Eq(3).section_name(), "Eqs. 5.1–5.8");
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
    }
}
