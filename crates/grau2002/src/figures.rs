//! Figures 5.1–5.40 (normalized response against variation, the three cars in one figure) from
//! the one-at-a-time studies, and the appendix figures A.1–A.8 and 4.2.

use crate::appendix::appendix_figures;
use crate::vocabulary::{figure_number, studies, OAT_PARAMS, RESPONSES};
use latdyn_analysis::{load_runs, Runs};
use latdyn_core::Result;
use latdyn_model::{Param, Response};
use latdyn_report::{variation_figure, Series};
use std::path::Path;

/// The dissertation's name of each response in figure titles, y1…y8.
const TITLES: [&str; 8] = [
    "Steady State Lateral Velocity",
    "Steady State Angular Velocity",
    "Lateral Velocity Rise Time",
    "Angular Velocity Rise Time",
    "Lateral Velocity Peak Response Time",
    "Angular Velocity Peak Response Time",
    "Lateral Velocity Overshoot",
    "Angular Velocity Overshoot",
];

/// Legend order and labels of the dissertation's variation plots.
const VEHICLES: [(&str, &str); 3] = [("small", "Small car"), ("suv", "SUV"), ("medium", "Medium car")];

/// One car's normalized points for a parameter and response: (variation %, response/nominal).
fn points(runs: &Runs, param: Param, response: Response) -> Vec<(f64, f64)> {
    let values = runs.response(response);
    let nominal = (0..runs.len()).find(|&i| runs.varied_parameter[i].is_none()).and_then(|i| values[i]);
    let Some(nominal) = nominal.filter(|n| *n != 0.0) else { return Vec::new() };
    (0..runs.len())
        .filter(|&i| runs.varied_parameter[i].is_none() || runs.varied_parameter[i] == Some(param))
        .filter_map(|i| Some((runs.variation_pct[i]?, values[i]? / nominal)))
        .collect()
}

/// Figures 5.1–5.40 of one one-at-a-time study into `dir`.
pub(crate) fn variation_figures(study_dir: &Path, dir: &Path) -> Result<()> {
    let mut runs = Vec::new();
    for (vehicle, label) in VEHICLES {
        runs.push((label, load_runs(study_dir, vehicle, &OAT_PARAMS, &RESPONSES)?));
    }
    for (r, response) in RESPONSES.iter().enumerate() {
        for (p, param) in OAT_PARAMS.iter().enumerate() {
            let series: Vec<Series> = runs
                .iter()
                .map(|(label, runs)| Series { label: label.to_string(), points: points(runs, *param, *response) })
                .collect();
            variation_figure(
                &dir.join(format!("fig_5_{:02}", figure_number(r, p))),
                &format!("Variation of {}", TITLES[r]),
                &format!("Variation of {}, %", param.label()),
                &format!("Normalized {}", TITLES[r]),
                &series,
            )?;
        }
    }
    Ok(())
}

/// Every figure: 5.1–5.40 as printed (and with B's rear sign flipped and the corrected physics,
/// in subfolders), A.1–A.8 and 4.2.
pub(crate) fn write_all(root: &Path, dir: &Path) -> Result<()> {
    variation_figures(&root.join(studies::THESIS_OAT), dir)?;
    variation_figures(&root.join(studies::FLIPPED_OAT), &dir.join("flipped-b"))?;
    variation_figures(&root.join(studies::CORRECTED_OAT), &dir.join("corrected"))?;
    appendix_figures(dir)?;
    Ok(())
}
