//! The suite's outputs the report reads: the fits of every study it uses, the runs its tests
//! refit, the Sobol' indices, and the few facts of the runs its prose states.

use crate::published::Published;
use crate::vocabulary::{studies, thousands, Source, FACTORIAL_TERMS, RESPONSES, VARIANTS};
use latdyn_analysis::{load_runs, read_fits, read_sensitivity, Fits, IndexEntry, Runs};
use latdyn_core::{Named, Result};
use latdyn_model::{Param, Response, RunStatus};
use latdyn_store::manifest::{Manifest, MANIFEST};
use std::path::Path;

/// The run at the low edge of Table 5.1's b range, searched over the whole run
/// (exp-b-whole-run-peaks): the printed code's window misses its Vy peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct EdgeRun {
    /// Its variation of b, in %.
    pub variation_pct: f64,
    /// The time of its Vy peak over the whole run, s.
    pub peak_time_vy_s: Option<f64>,
}

/// The fits of every study the report uses.
#[derive(Default)]
pub(crate) struct Sources {
    pub flipped_oat: Fits,
    pub flipped_factorial: Fits,
    pub thesis_oat: Fits,
    pub thesis_factorial: Fits,
    pub corrected_oat: Fits,
    pub corrected_factorial: Fits,
    pub sf_height_flipped_oat: Fits,
    pub sf_height_oat: Fits,
    pub b_without_edge: Fits,
    pub b_whole_run: Fits,
    /// The numerical variants of the listing as printed: label, one-at-a-time and factorial fits.
    pub variants: Vec<(&'static str, Fits, Fits)>,
    /// The medium car's runs of oat and factorial (the listing as printed), for the scatter test.
    pub thesis_oat_runs: Runs,
    pub thesis_factorial_runs: Runs,
    /// Sobol' indices over the dissertation's ranges, printed and corrected physics.
    pub thesis_sobol: Vec<IndexEntry>,
    pub corrected_sobol: Vec<IndexEntry>,
    /// The b = −15 % run of exp-b-whole-run-peaks.
    pub b_edge: Option<EdgeRun>,
    /// Runs of both printed factorials that lift a wheel (one or two), by their manifests.
    pub factorial_lifts: u64,
    /// Of each corrected study, the runs whose steady Vy is positive (against the printed
    /// code's assumption) and all its runs.
    pub corrected_positive_vy: Vec<(&'static str, usize, usize)>,
}

/// The runs of a study, every vehicle, whose steady Vy is positive, and all its runs.
fn positive_steady_vy(root: &Path, study: &'static str) -> Result<(&'static str, usize, usize)> {
    let (mut positive, mut all) = (0, 0);
    for &preset in latdyn_model::Preset::ALL {
        let runs = load_runs(&root.join(study), preset.name(), &[], &[Response::SteadyVy])?;
        positive += runs.response(Response::SteadyVy).iter().filter(|v| v.is_some_and(|x| x > 0.0)).count();
        all += runs.len();
    }
    Ok((study, positive, all))
}

impl Sources {
    pub(crate) fn read(root: &Path) -> Result<Sources> {
        let r = |s: &str| read_fits(&root.join(s));
        let lifts = |s: &str| -> Result<u64> {
            let m = Manifest::read(&root.join(s).join(MANIFEST))?;
            let lifted = [RunStatus::WheelLift, RunStatus::TwoWheelLift].map(Named::name);
            Ok(m.runs_by_status.iter().filter(|(k, _)| lifted.contains(&k.as_str())).map(|(_, v)| v).sum())
        };
        Ok(Sources {
            flipped_oat: r(studies::FLIPPED_OAT)?,
            flipped_factorial: r(studies::FLIPPED_FACTORIAL)?,
            thesis_oat: r(studies::THESIS_OAT)?,
            thesis_factorial: r(studies::THESIS_FACTORIAL)?,
            corrected_oat: r(studies::CORRECTED_OAT)?,
            corrected_factorial: r(studies::CORRECTED_FACTORIAL)?,
            sf_height_flipped_oat: r(studies::SF_HEIGHT_FLIPPED_OAT)?,
            sf_height_oat: r(studies::SF_HEIGHT_OAT)?,
            b_without_edge: r(studies::B_WITHOUT_EDGE)?,
            b_whole_run: r(studies::B_WHOLE_RUN)?,
            variants: VARIANTS.iter().map(|v| Ok((v.label, r(v.oat)?, r(v.factorial)?))).collect::<Result<_>>()?,
            thesis_oat_runs: load_runs(&root.join(studies::THESIS_OAT), "medium", &[], &RESPONSES)?,
            thesis_factorial_runs: load_runs(
                &root.join(studies::THESIS_FACTORIAL),
                "medium",
                &FACTORIAL_TERMS,
                &RESPONSES,
            )?,
            thesis_sobol: read_sensitivity(&root.join(studies::THESIS_SOBOL))?,
            corrected_sobol: read_sensitivity(&root.join(studies::CORRECTED_SOBOL))?,
            b_edge: edge_run(&load_runs(&root.join(studies::B_WHOLE_RUN), "medium", &[], &[Response::PeakTimeVy])?),
            factorial_lifts: lifts(studies::THESIS_FACTORIAL)? + lifts(studies::FLIPPED_FACTORIAL)?,
            corrected_positive_vy: [studies::CORRECTED_OAT, studies::CORRECTED_FACTORIAL, studies::CORRECTED_SOBOL]
                .into_iter()
                .map(|study| positive_steady_vy(root, study))
                .collect::<Result<_>>()?,
        })
    }

    /// The number of levels of each of Table 5.2's terms in the printed factorial's runs.
    pub(crate) fn factorial_levels(&self) -> Vec<usize> {
        let runs = &self.thesis_factorial_runs;
        if runs.is_empty() {
            return vec![0; FACTORIAL_TERMS.len()];
        }
        FACTORIAL_TERMS
            .iter()
            .map(|p| {
                let mut values = runs.param(*p).to_vec();
                values.sort_by(f64::total_cmp);
                values.dedup();
                values.len()
            })
            .collect()
    }
}

/// Table 5.3's runs: those its fits use, the factorial's, the number its published F and R²
/// imply, and the levels of m and Iz, as "49 runs, not 2,401", "n = 49" and "7 × 7" say them.
pub(crate) struct Table53Runs {
    pub fitted: String,
    pub all: String,
    pub implied: String,
    pub grid: String,
}

impl Table53Runs {
    pub(crate) fn new(published: &Published, src: &Sources) -> Self {
        let fitted = src.thesis_factorial.models.iter().filter(|m| m.analysis == Source::Table5_3.analysis());
        let fitted = fitted.filter_map(|m| m.n_obs).max().and_then(|n| usize::try_from(n).ok());
        let implied: Vec<usize> = published.implied_observations(Source::Table5_3).iter().map(|(_, n)| *n).collect();
        let (lo, hi) = (implied.iter().min(), implied.iter().max());
        let levels = src.factorial_levels();
        Table53Runs {
            fitted: fitted.map_or_else(|| "–".into(), thousands),
            all: thousands(src.thesis_factorial_runs.len()),
            implied: match (lo, hi) {
                (Some(lo), Some(hi)) if lo == hi => lo.to_string(),
                (Some(lo), Some(hi)) => format!("{lo}–{hi}"),
                _ => "–".into(),
            },
            // m and Iz, the first two of Table 5.2's terms
            grid: levels[..2].iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" × "),
        }
    }
}

/// The b run of one-at-a-time runs with the lowest variation.
fn edge_run(runs: &Runs) -> Option<EdgeRun> {
    let peak = runs.response(Response::PeakTimeVy);
    (0..runs.len())
        .filter(|&i| runs.varied_parameter[i] == Some(Param::CgToRearAxleM))
        .filter_map(|i| Some((runs.variation_pct[i]?, peak[i])))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(variation_pct, peak_time_vy_s)| EdgeRun { variation_pct, peak_time_vy_s })
}
