//! The study file: its YAML schema (see docs/studies.md), validation with positions, and the
//! resolved study (defaults filled in) whose canonical YAML is hashed and stored with the results.
//!
//! The layers: `raw` (serde types with positions), then one resolver per concern (`vehicle`,
//! `maneuver`, `design` and `sampled`, `analysis`), then `canonical` (the study written back).

mod analysis;
mod canonical;
mod design;
mod maneuver;
mod raw;
mod sampled;
mod tires;
mod vehicle;

pub use analysis::{parse_response, AnalysisKind, AnalysisSpec, BootstrapSpec, Interactions};
pub use design::{Axis, Design, Levels};
pub use raw::GridKind;
pub use vehicle::VehicleDef;

use crate::yaml::{Pos, Source};
use analysis::AnalysisResolver;
use design::DesignResolver;
use latdyn_core::Named;
use latdyn_core::{Error, Result};
use latdyn_model::{Formulation, Maneuver, ModelConfig, Param};
use maneuver::ManeuverResolver;
use raw::RawStudy;
use serde_saphyr::Spanned;
use std::path::Path;
use vehicle::{VehicleResolver, Written};

/// Largest grid run without `max_runs` raised in the study.
pub const DEFAULT_MAX_RUNS: u64 = 10_000_000;

/// A study with every default filled in and every name resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    pub name: String,
    pub description: Option<String>,
    pub vehicles: Vec<VehicleDef>,
    pub model: ModelConfig,
    pub design: Design,
    pub analysis: Vec<AnalysisSpec>,
    pub max_runs: u64,
    /// The steer input of every run (step steer unless the `maneuver:` block names a `kind`).
    pub maneuver: Maneuver,
    /// The `table:` of a `steer_table` maneuver, as written (relative to the study file).
    pub table_path: Option<String>,
    /// Each run's duration is the maneuver's default for its parameters (no `duration_s` given).
    pub auto_duration: bool,
    /// The study names a maneuver kind or uses a §6.4/maneuver parameter: its runs table carries
    /// those parameters, the `maneuver` column and the kind's metrics (a study that does neither
    /// keeps the step-steer layout byte for byte).
    pub extended: bool,
}

impl Study {
    /// The parameters its runs table and canonical YAML carry: the step-steer ones, and for an
    /// [`extended`](Study::extended) study all, those of [`OPT_IN`] only where given or varied
    /// (the GVWR also where it matters, a sine with dwell's verdict), so that other studies keep
    /// their layout byte for byte.
    pub fn param_columns(&self) -> Vec<Param> {
        if !self.extended {
            return Param::CORE.to_vec();
        }
        let used = |p: Param| {
            (p == Param::GrossVehicleWeightRatingKg && self.maneuver.kind == latdyn_model::ManeuverKind::SineWithDwell)
                || (self.maneuver.kind.is_closed_loop() && CLOSED_LOOP.contains(&p))
                || self.design.varied().contains(&p)
                || self.vehicles.iter().any(|v| v.nominal.get(p) != v.preset.params().get(p))
        };
        // the file-tire parameters only where some vehicle has a property-file tire
        let file_tires = self.vehicles.iter().any(|v| v.nominal.tires.any());
        Param::ALL
            .iter()
            .copied()
            .filter(|&p| {
                (!(OPT_IN.contains(&p) || CLOSED_LOOP.contains(&p)) || used(p)) && (!p.is_file_tire() || file_tires)
            })
            .collect()
    }
}

/// Parameters an extended study's runs table carries only where it gives or varies them (or,
/// for the GVWR, where the maneuver needs it): those added after the maneuver studies, whose
/// outputs stay byte for byte.
const OPT_IN: [Param; 7] = [
    Param::GrossVehicleWeightRatingKg,
    Param::FrontCorneringStiffnessNPerRad,
    Param::RearCorneringStiffnessNPerRad,
    Param::SteeringComplianceDegPerKn,
    Param::RadiusM,
    Param::LateralAccelMps2,
    Param::RelaxationLengthM,
];

/// The body's and the driver's parameters: opt-in as [`OPT_IN`]'s, and columns of every closed-loop study.
const CLOSED_LOOP: [Param; 6] = [
    Param::VehicleWidthM,
    Param::VehicleLengthM,
    Param::DriverPreviewS,
    Param::DriverLagS,
    Param::DriverGain,
    Param::SteerRateLimitDegps,
];

/// The formulations that exist only as evidence in the grau2002 reproduction report, not as
/// models to choose: a study runs one only with `evidence: true`, `simulate` not at all.
pub const EVIDENCE_ONLY: [Formulation; 1] = [Formulation::ThesisBRearSignFlipped];

/// A formulation a user may choose by name (`simulate --formulation`): any but the evidence-only.
pub fn choosable_formulation(name: &str) -> std::result::Result<Formulation, String> {
    let choosable: Vec<&str> =
        Formulation::ALL.iter().filter(|f| !EVIDENCE_ONLY.contains(*f)).map(|f| f.name()).collect();
    match Formulation::from_name(name) {
        Ok(f) if EVIDENCE_ONLY.contains(&f) => Err(format!("{}; choose {}", evidence_only(f), choosable.join(" or "))),
        Ok(f) => Ok(f),
        Err(_) => {
            let near = latdyn_core::nearest(&name.trim().to_ascii_lowercase(), choosable.iter().copied()).unwrap_or("");
            Err(format!("`{name}` is not one of {} (did you mean `{near}`?)", choosable.join(", ")))
        }
    }
}

/// Why evidence-only formulation `f` is not offered.
fn evidence_only(f: Formulation) -> String {
    format!(
        "`{}` is not a model to choose: it is the printed listing read without B's outer parentheses, kept as evidence for the grau2002 report (studies/grau2002/flipped-b-*.yaml)",
        f.name()
    )
}

/// Reads and validates a study file.
pub fn load(path: &Path) -> Result<Study> {
    // an unreadable study is bad input (exit 2), like an invalid one
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::Usage(format!("{}: cannot read the study: {e}", path.display())))?;
    parse(path, &text)
}

/// Validates study `text` read from `path`.
pub fn parse(path: &Path, text: &str) -> Result<Study> {
    parse_as(path, text, false)
}

/// Validates the canonical study that latdyn stored with its outputs. It was validated when
/// written, its `evidence: true` included, which (changing no result) the canonical form omits.
pub(crate) fn parse_stored(path: &Path, text: &str) -> Result<Study> {
    parse_as(path, text, true)
}

/// Validates study `text`; `stored`: it is a canonical study read back from outputs.
fn parse_as(path: &Path, text: &str, stored: bool) -> Result<Study> {
    let src = Source { path, text };
    let options =
        serde_saphyr::options! { budget: serde_saphyr::budget! { max_events: 1_000_000 }, with_snippet: false };
    let hidden = EVIDENCE_ONLY.map(|f| f.name());
    let raw: RawStudy =
        serde_saphyr::from_str_with_options(text, options).map_err(|e| src.yaml_error_hiding(&e, &hidden))?;
    resolve(&src, raw, stored)
}

/// The study from its raw form, each concern by its resolver, in the order their messages take.
fn resolve(src: &Source, raw: RawStudy, stored: bool) -> Result<Study> {
    let name = study_name(src, &raw.name)?;
    check_evidence(src, &raw, stored)?;
    let model = raw.model.as_ref().map(|m| m.value.config(src)).transpose()?.unwrap_or_default();
    let maneuvers = ManeuverResolver { src };
    let block = maneuvers.block(raw.maneuver.as_ref())?;
    let resolver = VehicleResolver { src, maneuver: &block.params };
    let mut vehicles = resolver.vehicles(&raw.vehicle)?;
    let (design_pos, model_pos) = (Pos::of(&raw.design), raw.model.as_ref().map(Pos::of));
    tires::apply_model_files(src, &resolver, raw.model.as_ref(), &mut vehicles)?;
    let max_runs = raw.max_runs.as_ref().map_or(DEFAULT_MAX_RUNS, |m| m.value);
    // which parameters the study gives anywhere: the maneuver block, a vehicle map or the design
    let (design_params, vehicle_params) = (raw.design.value.mentions(), raw.vehicle.value.mentions());
    let given =
        |p: Param| block.params.iter().any(|m| m.0 == p) || design_params.contains(&p) || vehicle_params.contains(&p);
    let written = Written { maneuver: &block.params, vehicles: &raw.vehicle.value };
    let explicit = |p: Param| block.params.iter().any(|m| m.0 == p) || design_params.contains(&p);
    let settled = maneuvers.settle(&block, given, explicit, &mut vehicles, &written)?;
    let extended = block.kind.is_some()
        || Param::EXTENDED.iter().any(|p| given(*p))
        || vehicles.iter().any(|v| Param::EXTENDED.iter().any(|p| v.nominal.get(*p) != v.preset.params().get(*p)))
        || vehicles.iter().any(|v| v.nominal.steering_ratio_table.is_some());
    let (design, built) = DesignResolver { src, vehicles: &vehicles }.design(&raw.design)?;
    tires::check_relaxation(src, (design_pos, model_pos.unwrap_or(design_pos)), &model, &vehicles, &design, &written)?;
    check_steering(src, (design_pos, model_pos.unwrap_or(design_pos)), &model, &vehicles, &design, &written)?;
    if let Some(why) = settled.maneuver.refusal(&model) {
        return src.fail(model_pos.unwrap_or(block.kind().1), "integrator", why);
    }
    tires::check(src, &model, raw.model.as_ref(), &vehicles, &design, &raw.design)?;
    maneuvers.check_levels(&settled, &design, built.as_ref(), &vehicles, &raw.design)?;
    let analysis =
        AnalysisResolver { src, design: &design, vehicles: &vehicles, maneuver: settled.maneuver.kind, extended }
            .blocks(&raw.analysis)?;
    let runs = vehicles.iter().fold(0u64, |sum, v| sum.saturating_add(design.runs(&v.nominal, built.as_ref())));
    if runs > max_runs {
        return match &raw.max_runs {
            Some(m) => src.fail(
                Pos::of(m),
                "max_runs",
                format!("the design has {runs} runs, more than max_runs = {max_runs}; raise `max_runs` to run it"),
            ),
            None => src.fail(
                Pos::of(&raw.design),
                "design",
                format!("the design has {runs} runs, more than the default max_runs = {max_runs}; add `max_runs: {runs}` to run it"),
            ),
        };
    }
    if runs == 0 {
        return src.fail(Pos::of(&raw.design), "design", "the design has no runs");
    }
    Ok(Study {
        name,
        description: raw.description,
        vehicles,
        model,
        design,
        analysis,
        max_runs,
        maneuver: settled.maneuver,
        table_path: block.table.map(|t| t.0),
        auto_duration: settled.auto_duration,
        extended,
    })
}

/// A steering system (compliance, a ratio table) only under a model that solves it (see `ModelConfig::refusal`),
/// and no design of Cα on a vehicle whose axles both have their own (it would change nothing).
fn check_steering(
    src: &Source,
    (design_pos, model_pos): (Pos, Pos),
    model: &ModelConfig,
    vehicles: &[VehicleDef],
    design: &Design,
    written: &Written,
) -> Result<()> {
    let compliance = Param::SteeringComplianceDegPerKn;
    for (i, v) in vehicles.iter().enumerate() {
        let mut p = v.nominal;
        if design.varied().contains(&compliance) {
            p.steering_compliance_deg_per_kn = 1.0;
        }
        if let Some(why) = model.refusal(&p) {
            // a compliance's refusal at its value, a steering-ratio table's at the model it needs
            let (key, at) = if p.steering_compliance_deg_per_kn == 0.0 {
                ("steering_ratio_table", model_pos)
            } else if design.varied().contains(&compliance) {
                (compliance.name(), design_pos)
            } else {
                (compliance.name(), written.at(i, compliance).unwrap_or(model_pos))
            };
            return src.fail(at, key, format!("vehicle `{}`: {why}", v.name));
        }
        let both =
            v.nominal.front_cornering_stiffness_n_per_rad > 0.0 && v.nominal.rear_cornering_stiffness_n_per_rad > 0.0;
        if both && design.varied().contains(&Param::CorneringStiffnessNPerRad) {
            return src.fail(
                design_pos,
                Param::CorneringStiffnessNPerRad.name(),
                format!(
                    "vehicle `{}` gives front_ and rear_cornering_stiffness_n_per_rad, so varying cornering_stiffness_n_per_rad changes nothing; vary those instead",
                    v.name
                ),
            );
        }
    }
    Ok(())
}

/// An evidence-only formulation runs only in a study that says `evidence: true` (or one read
/// back from its outputs), and `evidence: true` only with one.
fn check_evidence(src: &Source, raw: &RawStudy, stored: bool) -> Result<()> {
    let formulation = raw.model.as_ref().map_or_else(|| ModelConfig::default().formulation, |m| m.value.formulation);
    let evidence = raw.evidence.as_ref().filter(|e| e.value);
    match (raw.model.as_ref(), evidence) {
        (Some(m), None) if EVIDENCE_ONLY.contains(&formulation) && !stored => {
            // the formulation's own value, where the model block spells it on its lines
            let at = src.find_from(Pos::of(m), formulation.name()).unwrap_or(Pos::of(m));
            src.fail(
                at,
                "formulation",
                format!("{}; to run it as evidence, add `evidence: true` to the study", evidence_only(formulation)),
            )
        }
        (_, Some(e)) if !EVIDENCE_ONLY.contains(&formulation) => src.fail(
            Pos::of(e),
            "evidence",
            format!(
                "`evidence: true` is for a study of an evidence-only formulation ({}); this study's is {}",
                EVIDENCE_ONLY.map(|f| f.name()).join(", "),
                formulation.name()
            ),
        ),
        _ => Ok(()),
    }
}

/// The study's name: it names the output folder.
fn study_name(src: &Source, raw: &Spanned<String>) -> Result<String> {
    let name = raw.value.trim().to_string();
    let name_ok = !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c));
    if !name_ok || name.starts_with('.') {
        return src.fail(
            Pos::of(raw),
            "name",
            format!(
                "`{name}` must be a non-empty name of letters, digits, '-', '_' or '.' (it names the output folder)"
            ),
        );
    }
    Ok(name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use latdyn_model::{Response, RunStatus};

    const STUDY: &str = "name: t\ndescription: d\nvehicle: [small, {preset: medium, name: heavy, mass_kg: 1800}]\nmodel: {formulation: corrected, tire: magic_formula}\nmaneuver: {v: 25, delta: 1.5}\ndesign:\n  one_at_a_time:\n    b: {span_pct: 15, steps: 11}\n    sf: {levels: [1.0, 1.41, 1.8]}\nanalysis:\n  - kind: simple\n    semi_log: [b]\n    responses: [y1, steady_yaw_rate_radps]\n  - kind: simple\n    name: second\n";

    #[test]
    fn the_canonical_yaml_is_a_study_file_that_parses_back_to_the_same_study() {
        let s = parse(Path::new("t.yaml"), STUDY).unwrap();
        let again = parse(Path::new("canonical.yaml"), &s.canonical_yaml()).unwrap();
        assert_eq!(s, again, "{}", s.canonical_yaml());
        assert_eq!(s.sha256(), again.sha256());
    }

    #[test]
    fn defaults_are_filled_in_and_names_resolved() {
        let s = parse(Path::new("t.yaml"), STUDY).unwrap();
        assert_eq!(s.vehicles[1].name, "heavy");
        assert_eq!(s.vehicles[1].nominal.mass_kg, 1800.0);
        assert_eq!(s.vehicles[0].nominal.speed_mps, 25.0);
        assert_eq!(s.model.integrator, latdyn_model::Integrator::Rk4);
        assert_eq!(s.analysis[0].responses, vec![Response::SteadyVy, Response::SteadyYawRate]);
        assert_eq!(s.analysis[0].name, "simple-1");
        assert_eq!(s.analysis[0].include_status, vec![RunStatus::Ok]);
        assert_eq!(s.max_runs, DEFAULT_MAX_RUNS);
    }

    #[test]
    fn an_evidence_only_formulation_needs_evidence_true_which_the_stored_study_omits() {
        let flipped = "name: t\nvehicle: medium\nmodel: {formulation: thesis_b_rear_sign_flipped}\ndesign:\n  one_at_a_time:\n    m: {span_pct: 10, steps: 3}\n";
        let e = parse(Path::new("t.yaml"), flipped).unwrap_err().to_string();
        assert!(
            e.starts_with("t.yaml:3:22: formulation: `thesis_b_rear_sign_flipped` is not a model to choose"),
            "{e}"
        );
        let with = flipped.replace("design:", "evidence: true\ndesign:");
        let s = parse(Path::new("t.yaml"), &with).unwrap();
        assert!(!s.canonical_yaml().contains("evidence"), "{}", s.canonical_yaml());
        assert!(parse(Path::new("c.yaml"), &s.canonical_yaml()).is_err(), "a user's copy of it needs the opt-in");
        assert_eq!(parse_stored(Path::new("c.yaml"), &s.canonical_yaml()).unwrap(), s);
        assert!(choosable_formulation("thesis_b_rear_sign_flipped").is_err());
        assert_eq!(choosable_formulation("Thesis"), Ok(Formulation::Thesis));
    }

    #[test]
    fn a_grid_above_max_runs_is_refused_unless_raised() {
        let big = "name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 1000}\n    iz: {span_pct: 50, steps: 1000}\n    sf: {span_pct: 50, steps: 1000}\n";
        let e = parse(Path::new("t.yaml"), big).unwrap_err().to_string();
        assert!(e.contains("1000000000 runs, more than the default max_runs = 10000000"), "{e}");
        let raised = format!("{big}max_runs: 1000000000\n");
        assert!(parse(Path::new("t.yaml"), &raised).is_ok());
    }
}
