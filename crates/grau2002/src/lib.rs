//! Grau (2002) reproduced with latdyn, as one client of the general tool: the published tables
//! typed in, every published cell beside its reproduction with the evidence for each difference
//! (comparison.md), the same tables under the corrected physics (corrected.md), and the
//! dissertation's figures.
//!
//! ```
//! assert_eq!(grau2002::REPORT, "grau2002");
//! assert_eq!(grau2002::response_label("steady_vy_mps").1, Some("y1"));
//! ```

pub mod appendix;
pub mod consistency;
pub mod corrected;
pub mod explain;
pub mod figures;
pub mod global;
pub mod grau2002;
pub mod published;
pub mod scatter;

pub use grau2002::build;

/// The name a suite's `report:` gives to build this report.
pub const REPORT: &str = "grau2002";

/// The title and dissertation symbol of a response named in a fits table.
pub fn response_label(name: &str) -> (&'static str, Option<&'static str>) {
    match latdyn_model::Response::parse(name) {
        Some(r) => latdyn_report::tables::response_label(r),
        None => ("RESPONSE", None),
    }
}

/// The response of one of the report's response names (they are all canonical names).
pub(crate) fn response(name: &str) -> latdyn_model::Response {
    latdyn_model::Response::parse(name).expect("the report names canonical responses")
}
