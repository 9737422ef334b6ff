//! What every part of the report shares: the studies it reads, the dissertation's responses and
//! parameters, the published cell with its reproductions, the thresholds its judgements use and
//! the small formatting helpers. It imports no other module of the crate.

use latdyn_model::{Param, Response};
use latdyn_report::{sig, term_label};
use serde::Deserialize;

/// A difference larger than this (in %) needs an explanation.
pub(crate) const THRESHOLD_PCT: f64 = 10.0;

/// The studies of `studies/grau2002` the report reads, by role.
pub(crate) mod studies {
    pub(crate) const FLIPPED_OAT: &str = "flipped-b-oat";
    pub(crate) const FLIPPED_FACTORIAL: &str = "flipped-b-factorial";
    pub(crate) const THESIS_OAT: &str = "oat";
    pub(crate) const THESIS_FACTORIAL: &str = "factorial";
    pub(crate) const CORRECTED_OAT: &str = "corrected-oat";
    pub(crate) const CORRECTED_FACTORIAL: &str = "corrected-factorial";
    pub(crate) const SF_HEIGHT_FLIPPED_OAT: &str = "exp-sf-via-height-flipped-b-oat";
    pub(crate) const SF_HEIGHT_OAT: &str = "exp-sf-via-height-oat";
    pub(crate) const B_WITHOUT_EDGE: &str = "exp-b-without-edge";
    pub(crate) const B_WHOLE_RUN: &str = "exp-b-whole-run-peaks";
    pub(crate) const THESIS_SOBOL: &str = "sobol";
    pub(crate) const CORRECTED_SOBOL: &str = "corrected-sobol";
}

/// The analysis blocks of the factorial studies the report reads, beyond Tables 5.2–5.4.
pub(crate) mod analyses {
    /// Table 5.2 with the printed code's sentinel kept for a missing time.
    pub(crate) const SENTINEL: &str = "exp-table-5.2-sentinel-100";
    /// Table 5.2 with a missing time read as 0.
    pub(crate) const MISSING_ZERO: &str = "exp-table-5.2-missing-zero";
    /// Table 5.3 on every run instead of the sub-grid at nominal S.F. and krs.
    pub(crate) const TABLE_5_3_ALL_RUNS: &str = "exp-table-5.3-all-runs";
    /// b's straight-line fit beside Table 5.1's semi-log one.
    pub(crate) const B_LINEAR: &str = "b-linear";
    /// The Sobol' block of the sobol studies.
    pub(crate) const SOBOL: &str = "sobol";
}

/// The printed code's sentinel for a time it never reaches (the `missing_as` of
/// [`analyses::SENTINEL`]), and the other treatment tried ([`analyses::MISSING_ZERO`]).
pub(crate) const SENTINEL: f64 = 100.0;
pub(crate) const MISSING_ZERO: f64 = 0.0;

/// A study pair of one numerical variant of the listing as printed.
pub(crate) struct Variant {
    pub label: &'static str,
    pub oat: &'static str,
    pub factorial: &'static str,
}

/// The variants of `studies/grau2002/exp-variant-*`; the two readings of B are the others.
pub(crate) const VARIANTS: [Variant; 4] = [
    Variant {
        label: "step 0.625 ms",
        oat: "exp-variant-step-0.625ms-oat",
        factorial: "exp-variant-step-0.625ms-factorial",
    },
    Variant { label: "step 5 ms", oat: "exp-variant-step-5ms-oat", factorial: "exp-variant-step-5ms-factorial" },
    Variant {
        label: "Magic Formula tire",
        oat: "exp-variant-magic-formula-oat",
        factorial: "exp-variant-magic-formula-factorial",
    },
    Variant { label: "classic RK4", oat: "exp-variant-rk4-oat", factorial: "exp-variant-rk4-factorial" },
];

/// The dissertation's responses y1…y8, in the order of its tables: the first eight of the model's.
pub(crate) const RESPONSES: [Response; 8] = {
    let a = Response::ALL;
    [a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]]
};

/// The overshoots y7 and y8, which §6.3's statement about b leaves out.
pub(crate) const OVERSHOOTS: [Response; 2] = [Response::PeakToSteadyVy, Response::PeakToSteadyYawRate];

/// The time responses whose published regressions (Tables 5.2 and 5.4) no reproduction gives.
pub(crate) const UNEXPLAINED_TIME_RESPONSES: [Response; 3] =
    [Response::RiseTimeVy, Response::PeakTimeVy, Response::PeakTimeYawRate];

/// The one-at-a-time parameters in Table 5.1's order.
pub(crate) const OAT_PARAMS: [Param; 5] =
    [Param::CgToRearAxleM, Param::MassKg, Param::YawInertiaKgm2, Param::StabilityFactor, Param::RearRollStiffnessCoeff];

/// Table 5.2's terms, in its order.
pub(crate) const FACTORIAL_TERMS: [Param; 4] =
    [Param::MassKg, Param::YawInertiaKgm2, Param::StabilityFactor, Param::RearRollStiffnessCoeff];

/// Noisy copies of the factorial behind each scatter test.
pub(crate) const SCATTER_DRAWS: usize = 400;

/// A scatter test rules scatter out when Table 5.2's R² would land as close to its published
/// value as the listing's own with a smaller chance than this.
pub(crate) const RULED_OUT_BELOW: f64 = 0.01;

/// How an explanation begins when a test rules out both readings and every variant of the
/// listing; comparison.md's findings list those cells.
pub(crate) const NOT_REPRODUCIBLE: &str = "not reproducible from the listing";

/// How an explanation begins when the cell is a suspected misprint a reading reproduces.
pub(crate) const SUSPECTED_MISPRINT: &str = "suspected misprint";

/// Figure number of RESPONSES[r] against OAT_PARAMS[p] (both 0-based): 5.1 … 5.40.
pub(crate) fn figure_number(r: usize, p: usize) -> usize {
    1 + OAT_PARAMS.len() * r + p
}

/// A response's dissertation symbol (y1…y8), or its name.
pub(crate) fn symbol(r: Response) -> &'static str {
    r.symbol().unwrap_or(r.name())
}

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

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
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

/// What a published cell is, within its source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Item {
    /// Table 5.1: the slope β1 of one parameter's one-at-a-time fit.
    Slope(Param),
    /// Table 5.1: r² of that fit.
    RSquared(Param),
    /// Eqs. 5.1–5.8: A of y = A·e^{k·b}.
    A,
    /// Eqs. 5.1–5.8: the exponent k.
    K,
    /// Tables 5.2–5.4: the regression's F.
    F,
    /// Tables 5.2–5.4: the regression's R².
    R2,
    /// Tables 5.2–5.4: the coefficient of one term, written as in the fits tables
    /// (`intercept`, `mass_kg`, `mass_kg:yaw_inertia_kgm2`).
    Coefficient(String),
}

impl Item {
    /// The parameter of a Table 5.1 cell.
    pub(crate) fn param(&self) -> Option<Param> {
        match self {
            Item::Slope(p) | Item::RSquared(p) => Some(*p),
            _ => None,
        }
    }
}

/// The `item` column: `slope b`, `r² S.F.`, `A`, `k`, `F`, `R²`, `coefficient m·Iz`.
impl std::fmt::Display for Item {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Item::Slope(p) => write!(f, "slope {}", p.label()),
            Item::RSquared(p) => write!(f, "r² {}", p.label()),
            Item::A => f.write_str("A"),
            Item::K => f.write_str("k"),
            Item::F => f.write_str("F"),
            Item::R2 => f.write_str("R²"),
            Item::Coefficient(term) => write!(f, "coefficient {}", term_label(term)),
        }
    }
}

/// One published cell beside the listing as printed and the listing with B's rear sign flipped.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Cell {
    pub source: Source,
    pub page: u32,
    pub response: Response,
    pub item: Item,
    pub published: f64,
    /// `thesis_b_rear_sign_flipped`: B's rear term with its sign flipped.
    pub flipped: Option<f64>,
    /// `thesis`: the listing as printed, its own parentheses included.
    pub thesis: Option<f64>,
    pub explanation: String,
}

impl Cell {
    pub(crate) fn flipped_diff(&self) -> Option<f64> {
        diff_pct(self.published, self.flipped)
    }
    pub(crate) fn thesis_diff(&self) -> Option<f64> {
        diff_pct(self.published, self.thesis)
    }
    /// The vehicle the cell's reproductions are of: Table 5.1's for the one-at-a-time fits, the
    /// medium car for the factorial's.
    pub(crate) fn vehicle<'a>(&self, table_5_1_vehicle: &'a str) -> &'a str {
        if self.source.is_one_at_a_time() {
            table_5_1_vehicle
        } else {
            "medium"
        }
    }
}

/// (value − published)/|published| in %.
pub(crate) fn diff_pct(published: f64, value: Option<f64>) -> Option<f64> {
    let v = value?;
    (published != 0.0 && v.is_finite()).then(|| 100.0 * (v - published) / published.abs())
}

/// Whether `value` is within [`THRESHOLD_PCT`] of `published`.
pub(crate) fn within(published: f64, value: Option<f64>) -> bool {
    diff_pct(published, value).is_some_and(|d| d.abs() <= THRESHOLD_PCT)
}

/// A difference in %, `–` when there is none.
pub(crate) fn pct(d: Option<f64>) -> String {
    match d {
        None => "–".to_string(),
        Some(d) if d.abs() >= 1e4 => format!("{}{} %", if d > 0.0 { "+" } else { "" }, sig(d, 2)),
        Some(d) => format!("{d:+.1} %"),
    }
}

/// A value to four significant digits, `–` when there is none.
pub(crate) fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 4))
}

/// A probability in %, two significant digits.
pub(crate) fn percent(p: f64) -> String {
    if p < 1e-6 {
        "below 0.0001 %".to_string()
    } else {
        format!("{} %", sig(100.0 * p, 2))
    }
}

/// Half a unit in the last printed digit of a published number (its shortest decimal form).
pub(crate) fn half_unit(x: f64) -> f64 {
    let e = format!("{x:e}");
    let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    0.5 * 10f64.powi(exp.parse::<i32>().unwrap_or(0) - decimals)
}

/// A signed number as prose prints it, with a true minus sign: `−15`.
pub(crate) fn signed(x: f64) -> String {
    if x < 0.0 {
        format!("−{}", -x)
    } else {
        x.to_string()
    }
}

/// A whole number with thousands separated by commas: `2,401`.
pub(crate) fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// A count as a word (`six`), as prose writes small counts; digits from thirteen on.
pub(crate) fn count_word(n: usize) -> String {
    const WORDS: [&str; 13] =
        ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve"];
    WORDS.get(n).map_or_else(|| n.to_string(), |w| w.to_string())
}

/// The same with a capital, to begin a sentence.
pub(crate) fn count_word_capitalized(n: usize) -> String {
    let w = count_word(n);
    let mut chars = w.chars();
    chars.next().map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
}

/// Labels joined as prose does: `m, Iz, S.F. and krs`.
pub(crate) fn and_list(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => one.to_string(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_responses_are_y1_to_y8_in_order_and_the_figures_5_1_to_5_40() {
        let symbols: Vec<&str> = RESPONSES.iter().map(|r| symbol(*r)).collect();
        assert_eq!(symbols, ["y1", "y2", "y3", "y4", "y5", "y6", "y7", "y8"]);
        assert_eq!(figure_number(0, 0), 1);
        assert_eq!(figure_number(6, 1), 32);
        assert_eq!(figure_number(RESPONSES.len() - 1, OAT_PARAMS.len() - 1), 40);
    }

    #[test]
    fn prose_numbers() {
        assert_eq!(signed(-15.0), "−15");
        assert_eq!(signed(2.5), "2.5");
        assert_eq!(
            (thousands(2401), thousands(49), thousands(1_048_576)),
            ("2,401".into(), "49".into(), "1,048,576".into())
        );
        assert_eq!(
            (count_word(6), count_word(13), count_word_capitalized(4)),
            ("six".into(), "13".into(), "Four".into())
        );
        assert_eq!(and_list(&["m", "Iz", "S.F.", "krs"]), "m, Iz, S.F. and krs");
        assert_eq!(and_list(&["b"]), "b");
    }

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
    fn items_print_as_the_report_has_always_written_them() {
        let printed = [
            (Item::Slope(Param::CgToRearAxleM), "slope b"),
            (Item::RSquared(Param::StabilityFactor), "r² S.F."),
            (Item::Slope(Param::RearRollStiffnessCoeff), "slope krs"),
            (Item::A, "A"),
            (Item::K, "k"),
            (Item::F, "F"),
            (Item::R2, "R²"),
            (Item::Coefficient("intercept".into()), "coefficient intercept"),
            (Item::Coefficient("mass_kg".into()), "coefficient m"),
            (Item::Coefficient("mass_kg:yaw_inertia_kgm2".into()), "coefficient m·Iz"),
            (Item::Coefficient("stability_factor:rear_roll_stiffness_coeff".into()), "coefficient S.F.·krs"),
        ];
        for (item, text) in printed {
            assert_eq!(item.to_string(), text);
        }
    }

    #[test]
    fn half_unit_of_the_last_printed_digit() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(half_unit(1.54e-5), 0.005e-5));
        assert!(close(half_unit(0.4503), 0.00005));
        assert!(close(half_unit(1755.0), 0.5));
        assert!(close(half_unit(-0.0995), 0.00005));
    }
}
