//! Grau (2002) reproduced with latdyn, as one client of the general tool: the published tables
//! typed in, every published cell beside its reproduction with the evidence for each difference
//! (comparison.md), the same tables under the corrected physics (corrected.md), global
//! sensitivity beside Tables 5.1 and 5.2 (sensitivity.md), Table 5.1's slopes beside the local
//! elasticities by exact derivatives (elasticities.md), and the dissertation's figures.
//!
//! Its modules stack: `vocabulary` (what all share) under `published`, `scatter` and `sources`,
//! those under `consistency` and `explain`, those under the documents (`comparison`,
//! `corrected`, `elasticities`, `global`, `figures`), and `report` on top; no module imports one above it.
//!
//! ```
//! use latdyn_study::SuiteReport;
//! assert_eq!(grau2002::Grau2002Report.name(), "grau2002");
//! ```

mod appendix;
mod comparison;
mod consistency;
mod corrected;
mod elasticities;
mod explain;
mod figures;
mod global;
mod published;
mod report;
mod scatter;
mod sources;
mod vocabulary;

pub use appendix::appendix_figures;
pub use published::Published;
pub use report::{build, Grau2002Report};
pub use vocabulary::Source;
