//! Studies: the YAML definition and its validation, the designs and their expansion into runs,
//! the runs table's columns, and the parallel runner (sharded or whole, resumable).
//!
//! ```
//! use latdyn_study::{parse, Grid};
//! let yaml = "name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 7}\n    iz: {span_pct: 50, steps: 7}\n";
//! let study = parse(std::path::Path::new("t.yaml"), yaml).unwrap();
//! assert_eq!(Grid::new(&study).len(), 49);
//! ```

// Every module is private; what the other crates and the binary use is re-exported below.
mod designs;
mod folder;
mod grid;
mod outputs;
mod runner;
mod runs_table;
mod shards;
mod spec;
mod suite;
mod yaml;

pub use designs::{Built, Factor, FactorRange, Method, SampleTag, Sampled, SampledKind};
pub use folder::{study_of, study_of_runs_file};
pub use grid::{Grid, RunPoint};
pub use outputs::{check_owned, FolderLock};
pub use runner::{
    analyses_of, clear_folder, run, summary_line, NoProgress, Progress, RunOptions, DEFAULT_ROW_GROUP_ROWS,
    DEFAULT_RUNS_PER_FILE,
};
pub use shards::{merge_shards, sbatch_scripts, shard_from_env};
pub use spec::{
    choosable_formulation, load, parse, parse_response, AnalysisKind, AnalysisSpec, Axis, BootstrapSpec, Design,
    GridKind, Interactions, Levels, Study, VehicleDef, DEFAULT_MAX_RUNS, EVIDENCE_ONLY,
};
pub use suite::{Suite, SuiteReport, SUITE_FILE};

#[cfg(test)]
mod tests {
    use super::*;
    use latdyn_core::Named;
    use std::fmt::{Debug, Display};
    use std::str::FromStr;

    /// Every variant's name is its `Display`, parses back by `FromStr` and `from_name`.
    fn names_agree<T: Named + Display + FromStr + PartialEq + Debug>() {
        for &v in T::ALL {
            assert_eq!(v.to_string(), v.name());
            assert_eq!(T::from_str(v.name()).ok(), Some(v), "{}", v.name());
            assert_eq!(T::from_name(v.name()), Ok(v));
        }
    }

    /// And its serde name is the same.
    fn serde_names_agree<T: Named + Display + FromStr + PartialEq + Debug + serde::Serialize>() {
        names_agree::<T>();
        for &v in T::ALL {
            assert_eq!(serde_json::to_value(v).unwrap(), serde_json::Value::from(v.name()));
        }
    }

    #[test]
    fn each_enum_has_one_name_per_variant_for_display_parsing_and_serde() {
        serde_names_agree::<AnalysisKind>();
        serde_names_agree::<Interactions>();
        names_agree::<SampledKind>();
        names_agree::<GridKind>();
        assert_eq!(AnalysisKind::ALL.len(), 7);
        assert_eq!(AnalysisKind::FrequencyResponse.name(), "frequency_response");
        assert_eq!(Interactions::ALL, &[Interactions::None, Interactions::Pairwise]);
        assert_eq!(GridKind::OneAtATime.name(), "one_at_a_time");
        assert_eq!(SampledKind::LatinHypercube.name(), "latin_hypercube");
    }
}
