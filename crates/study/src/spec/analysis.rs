//! The `analysis:` list: which regression or sensitivity analysis each block fits, on which
//! responses, vehicles and runs; resolved against the study's design and maneuver.

use super::design::Design;
use super::raw::{names, param_named, RawAnalysis};
use super::vehicle::VehicleDef;
use crate::designs::SampledKind;
use crate::yaml::{Pos, Source};
use latdyn_core::{Named, Result};
use latdyn_model::{HandlingMetric, ManeuverKind, Param, Response, RunStatus, RESPONSE_NAMES};
use serde::Serialize;
use serde_saphyr::Spanned;

/// Which regression an analysis block fits.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Serialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display
)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum AnalysisKind {
    /// Per one-at-a-time parameter and response: y = 100·response/nominal response on x = variation %.
    Simple,
    /// y = β0 + Σ βi·xi on raw parameter values.
    Multiple,
    /// The full second-order response surface: linear terms, pairwise products and pure squares.
    Quadratic,
    /// Sobol' first-order, total and second-order indices of a `sobol` design.
    Sobol,
    /// Morris μ, μ* and σ of a `morris` design.
    Morris,
    /// ISO 7401 frequency-response characteristic values of a `sine_steer` study, per group of
    /// runs equal in every factor but `frequency_hz`, with their regressions on the varied factors.
    FrequencyResponse,
    /// Exact ∂y/∂p and elasticities ∂y/∂p·p/y of each run's responses with respect to
    /// `parameters`, by dual numbers through the same simulation.
    Derivatives,
}
latdyn_core::named_by_strum!(AnalysisKind);

impl AnalysisKind {
    /// Variance-based or screening indices rather than a regression.
    pub fn is_sensitivity(self) -> bool {
        matches!(self, AnalysisKind::Sobol | AnalysisKind::Morris)
    }
}

/// The bootstrap of a sensitivity analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BootstrapSpec {
    pub resamples: usize,
    /// Confidence level of the intervals, e.g. 0.95.
    pub confidence: f64,
    pub seed: u64,
}

impl Default for BootstrapSpec {
    fn default() -> Self {
        BootstrapSpec { resamples: 1000, confidence: 0.95, seed: 0 }
    }
}

/// Cross products added to a multiple regression.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Serialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display
)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum Interactions {
    None,
    Pairwise,
}
latdyn_core::named_by_strum!(Interactions);

/// One block of the study's `analysis:` list, names resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisSpec {
    pub name: String,
    pub kind: AnalysisKind,
    pub responses: Vec<Response>,
    pub semi_log: Vec<Param>,
    pub terms: Vec<Param>,
    pub interactions: Interactions,
    pub vehicles: Vec<String>,
    pub include_status: Vec<RunStatus>,
    /// Only runs where these parameters sit at the vehicle's nominal value (a sub-grid).
    pub at_nominal: Vec<Param>,
    /// A missing response enters as this value instead of leaving the run out (e.g. the
    /// printed code's sentinel 100).
    pub missing_as: Option<f64>,
    /// Sobol' and Morris: the bootstrap of the intervals.
    pub bootstrap: BootstrapSpec,
    /// Sobol' and Morris: leave out whole base samples or trajectories with a run lacking the
    /// response (reported; it may bias the indices) instead of refusing to estimate.
    pub drop_incomplete: bool,
    /// `derivatives`: the parameters differentiated with respect to.
    pub parameters: Vec<Param>,
}

/// Resolves a response name or its symbol (y1…y8), or a handling metric's name.
pub fn parse_response(name: &str) -> std::result::Result<Response, String> {
    Response::parse(name).ok_or_else(|| {
        let n = name.trim().to_ascii_lowercase();
        let metrics: Vec<&str> = HandlingMetric::ALL.iter().map(|m| m.name()).collect();
        // nearest by edit distance over the name's length, so a short metric name (`stable`…)
        // is not every short typo's suggestion
        let relative = |c: &str| latdyn_core::edit_distance(&n, c) as f64 / c.len().max(1) as f64;
        let near =
            RESPONSE_NAMES.iter().chain(&metrics).copied().min_by(|a, b| relative(a).total_cmp(&relative(b))).unwrap_or("");
        format!(
            "`{name}` is not a response datum: one of y1..y8 or {}, or a handling metric of the study's maneuver (did you mean `{near}`?)",
            RESPONSE_NAMES.join(", ")
        )
    })
}

/// Resolves the analysis blocks against the study's design, vehicles and maneuver.
pub(super) struct AnalysisResolver<'a> {
    pub src: &'a Source<'a>,
    pub design: &'a Design,
    pub vehicles: &'a [VehicleDef],
    pub maneuver: ManeuverKind,
    /// The study writes the maneuver's columns and metrics (see `Study::extended`).
    pub extended: bool,
}

impl AnalysisResolver<'_> {
    /// Every block, in order, their names distinct.
    pub(super) fn blocks(&self, raw: &[Spanned<RawAnalysis>]) -> Result<Vec<AnalysisSpec>> {
        let analysis = raw.iter().enumerate().map(|(i, a)| self.block(i, a)).collect::<Result<Vec<AnalysisSpec>>>()?;
        for (i, (a, r)) in analysis.iter().zip(raw).enumerate() {
            if let Some(first) = analysis[..i].iter().position(|b| b.name == a.name) {
                // the second block's `name`, or the block where its name is the default
                let (at, key) = r.value.name.as_ref().map_or((Pos::of(r), "analysis"), |n| (Pos::of(n), "name"));
                return self.src.fail(
                    at,
                    key,
                    format!("analysis block {} is named `{}`, as block {} is", i + 1, a.name, first + 1),
                );
            }
        }
        Ok(analysis)
    }

    fn block(&self, index: usize, raw: &Spanned<RawAnalysis>) -> Result<AnalysisSpec> {
        let a = &raw.value;
        let kind = self.kind(&a.kind)?;
        let name = a.name.as_ref().map_or_else(|| format!("{}-{}", a.kind.value, index + 1), |n| n.value.clone());
        let responses = self.responses(a)?;
        let semi_log = self.params(&a.semi_log, "semi_log")?;
        let terms = self.params(&a.terms, "terms")?;
        let sensitivity_keys = [
            ("resamples", a.resamples.as_ref().map(Pos::of)),
            ("confidence", a.confidence.as_ref().map(Pos::of)),
            ("seed", a.seed.as_ref().map(Pos::of)),
            ("drop_incomplete", a.drop_incomplete.as_ref().map(Pos::of)),
        ];
        if !kind.is_sensitivity() {
            if let Some((key, Some(at))) = sensitivity_keys.iter().find(|(_, p)| p.is_some()) {
                return self.src.fail(*at, *key, format!("`{key}` belongs to `sobol` and `morris` analyses"));
            }
        }
        let terms = self.terms(kind, raw, &semi_log, terms)?;
        let parameters = self.derivative_parameters(kind, raw)?;
        let interactions = match &a.interactions {
            None => Interactions::None,
            Some(s) => s.value.parse::<Interactions>().map_err(|_| {
                let all: Vec<&str> = Interactions::ALL.iter().map(|i| i.name()).collect();
                self.src.error(Pos::of(s), "interactions", format!("`{}` is not one of {}", s.value, all.join(", ")))
            })?,
        };
        let vehicles = self.vehicles(a)?;
        let include_status = match &a.include_status {
            Some(s) => s
                .value
                .iter()
                .map(|n| RunStatus::from_name(n).map_err(|m| self.src.error(Pos::of(s), "include_status", m)))
                .collect::<Result<Vec<_>>>()?,
            None => vec![RunStatus::Ok],
        };
        let at_nominal = self.params(&a.at_nominal, "at_nominal")?;
        self.all_varied(&at_nominal, a.at_nominal.as_ref(), "at_nominal")?;
        let missing_as = match &a.missing_as {
            Some(m) if !m.value.is_finite() => {
                return self.src.fail(Pos::of(m), "missing_as", "`missing_as` must be a finite number")
            }
            Some(m) => Some(m.value),
            None => None,
        };
        Ok(AnalysisSpec {
            bootstrap: self.bootstrap(a)?,
            drop_incomplete: a.drop_incomplete.as_ref().is_some_and(|d| d.value),
            name,
            kind,
            responses,
            semi_log,
            terms,
            interactions,
            vehicles,
            include_status,
            at_nominal,
            missing_as,
            parameters,
        })
    }

    /// The `parameters` of a `derivatives` block: given, distinct, each one the study's runs
    /// can be differentiated with respect to (refused elsewhere).
    fn derivative_parameters(&self, kind: AnalysisKind, raw: &Spanned<RawAnalysis>) -> Result<Vec<Param>> {
        let a = &raw.value;
        let parameters = self.params(&a.parameters, "parameters")?;
        let at = a.parameters.as_ref().map_or(Pos::of(raw), Pos::of);
        if kind != AnalysisKind::Derivatives {
            return match a.parameters {
                Some(_) => self.src.fail(at, "parameters", "`parameters` belongs to `derivatives` analyses"),
                None => Ok(parameters),
            };
        }
        if parameters.is_empty() {
            return self.src.fail(at, "parameters", "a `derivatives` analysis needs `parameters: [...]`");
        }
        let mut sorted = parameters.clone();
        sorted.sort();
        sorted.dedup();
        if sorted.len() != parameters.len() {
            return self.src.fail(at, "parameters", "a parameter is named twice");
        }
        let maneuver = self.extended.then_some(self.maneuver);
        for &p in &parameters {
            if let Some(why) = latdyn_model::derivative_refusal(p, maneuver) {
                return self.src.fail(at, "parameters", format!("no derivative with respect to `{}`: {why}", p.name()));
            }
        }
        Ok(parameters)
    }

    fn kind(&self, raw: &Spanned<String>) -> Result<AnalysisKind> {
        let other = raw.value.as_str();
        other.parse::<AnalysisKind>().or_else(|_| {
            let all: Vec<&str> = AnalysisKind::ALL.iter().map(|k| k.name()).collect();
            let near = latdyn_core::nearest(other, all.iter().copied()).unwrap_or("simple");
            self.src.fail(
                Pos::of(raw),
                "kind",
                format!("`{other}` is not one of {} (did you mean `{near}`?)", all.join(", ")),
            )
        })
    }

    /// The responses named, or by default the maneuver's own (a maneuver other than the step
    /// has no step-response data).
    fn responses(&self, a: &RawAnalysis) -> Result<Vec<Response>> {
        let Some(r) = &a.responses else {
            if self.extended && self.maneuver != ManeuverKind::StepSteer {
                let steady = self.maneuver.step_responses().iter().copied();
                return Ok(steady.chain(self.maneuver.metrics().iter().map(|m| Response::Handling(*m))).collect());
            }
            return Ok(Response::ALL.to_vec());
        };
        r.value
            .iter()
            .map(|n| {
                let response = parse_response(n).map_err(|m| self.src.error(Pos::of(r), "responses", m))?;
                let problem = match response {
                    Response::Handling(m) => self.handling_problem(n, m),
                    _ => self.step_response_problem(n, response),
                };
                match problem {
                    Some(msg) => self.src.fail(Pos::of(r), "responses", msg),
                    None => Ok(response),
                }
            })
            .collect()
    }

    /// Why handling metric `m` (named `n`) is no response of this study: the study writes its
    /// column only for its maneuver, and only with a maneuver block.
    fn handling_problem(&self, n: &str, m: HandlingMetric) -> Option<String> {
        let maneuver = self.maneuver;
        let kinds: Vec<&str> = m.kinds().iter().map(|k| k.name()).collect();
        if !m.kinds().contains(&maneuver) {
            Some(format!("`{n}` is a metric of {}, not of this study's maneuver {}", kinds.join(", "), maneuver.name()))
        } else if !self.extended {
            Some(format!(
                "`{n}` is written only by a study with a maneuver block: add `maneuver: {{kind: {}}}`",
                maneuver.name()
            ))
        } else {
            None
        }
    }

    /// Why step-response datum `r` (named `n`) is no response of this study: only a step steer
    /// writes the ten response data (every other maneuver's rows hold null there).
    fn step_response_problem(&self, n: &str, r: Response) -> Option<String> {
        let maneuver = self.maneuver;
        (!maneuver.step_responses().contains(&r)).then(|| {
            let own: Vec<&str> = maneuver.step_responses().iter().map(|r| r.name()).chain(maneuver.metrics().iter().map(|m| m.name())).collect();
            let alias = if n == r.name() { String::new() } else { format!(" ({})", r.name()) };
            format!(
                "`{n}`{alias} is a step-response datum, written only by a step_steer study, not by this study's maneuver {}: its responses are {}",
                maneuver.name(),
                own.join(", ")
            )
        })
    }

    /// A list of parameter names under `key`.
    fn params(&self, field: &Option<Spanned<Vec<String>>>, key: &str) -> Result<Vec<Param>> {
        let Some(list) = field else { return Ok(Vec::new()) };
        list.value.iter().map(|n| param_named(self.src, n, Pos::of(list), key)).collect()
    }

    /// Every parameter of `params` (the list `raw` under `key`) is varied by the design.
    fn all_varied(&self, params: &[Param], raw: Option<&Spanned<Vec<String>>>, key: &str) -> Result<()> {
        let varied = self.design.varied();
        match (params.iter().find(|p| !varied.contains(p)), raw) {
            (Some(p), Some(list)) => self.src.fail(
                Pos::of(list),
                key,
                format!("`{}` is not varied in this design (varied: {})", p.name(), names(&varied)),
            ),
            _ => Ok(()),
        }
    }

    /// The keys a kind takes, and its regression terms: as given, or the design's factors.
    fn terms(
        &self,
        kind: AnalysisKind,
        raw: &Spanned<RawAnalysis>,
        semi_log: &[Param],
        terms: Vec<Param>,
    ) -> Result<Vec<Param>> {
        let (a, pos) = (&raw.value, Pos::of(raw));
        let varied = self.design.varied();
        // the first of `keys` the block gives, with its position
        let given = |keys: [(&'static str, Option<Pos>); 2]| keys.into_iter().find_map(|(k, p)| p.map(|p| (k, p)));
        let terms_pos = a.terms.as_ref().map(Pos::of);
        let (semi_log_pos, interactions_pos) = (a.semi_log.as_ref().map(Pos::of), a.interactions.as_ref().map(Pos::of));
        match kind {
            AnalysisKind::Simple => {
                if !matches!(self.design, Design::OneAtATime(_)) {
                    return self.src.fail(
                        Pos::of(&a.kind),
                        "kind",
                        format!(
                            "a `simple` analysis needs a one_at_a_time design (this one is `{}`)",
                            self.design.kind()
                        ),
                    );
                }
                if let Some((key, at)) = given([("terms", terms_pos), ("interactions", interactions_pos)]) {
                    return self.src.fail(at, key, "`terms` and `interactions` belong to `multiple` analyses");
                }
                self.all_varied(semi_log, a.semi_log.as_ref(), "semi_log")?;
                Ok(terms)
            }
            AnalysisKind::Multiple => {
                if terms.is_empty() {
                    return self.src.fail(
                        terms_pos.unwrap_or(pos),
                        "terms",
                        "a `multiple` analysis needs `terms: [...]`",
                    );
                }
                if let Some(at) = semi_log_pos {
                    return self.src.fail(at, "semi_log", "`semi_log` belongs to `simple` analyses");
                }
                self.distinct(a, terms)
            }
            AnalysisKind::Quadratic => {
                if let Some((key, at)) = given([("semi_log", semi_log_pos), ("interactions", interactions_pos)]) {
                    return self.src.fail(
                        at,
                        key,
                        "a `quadratic` analysis always has every pairwise product and square; `semi_log` and `interactions` do not apply",
                    );
                }
                let terms = if terms.is_empty() { varied } else { terms };
                if terms.len() < 2 {
                    return self.src.fail(
                        terms_pos.unwrap_or(pos),
                        "terms",
                        "a `quadratic` analysis needs at least 2 parameters (`terms`, or a design that varies them)",
                    );
                }
                self.distinct(a, terms)
            }
            AnalysisKind::Sobol | AnalysisKind::Morris => {
                let wanted = if kind == AnalysisKind::Sobol { SampledKind::Sobol } else { SampledKind::Morris };
                if self.design.sampled().map(|s| s.method.kind()) != Some(wanted) {
                    return self.src.fail(
                        Pos::of(&a.kind),
                        "kind",
                        format!("a `{wanted}` analysis needs a `{wanted}` design (this one is `{}`): its estimators rely on the design's layout", self.design.kind()),
                    );
                }
                let extra = [
                    ("terms", a.terms.as_ref().map(Pos::of)),
                    ("semi_log", a.semi_log.as_ref().map(Pos::of)),
                    ("interactions", a.interactions.as_ref().map(Pos::of)),
                    ("at_nominal", a.at_nominal.as_ref().map(Pos::of)),
                ];
                if let Some((key, Some(at))) = extra.iter().find(|(_, p)| p.is_some()) {
                    return self.src.fail(
                        *at,
                        *key,
                        format!("`{key}` does not apply to a `{wanted}` analysis (it uses every factor of the design)"),
                    );
                }
                Ok(varied)
            }
            AnalysisKind::FrequencyResponse => {
                if self.maneuver != ManeuverKind::SineSteer {
                    return self.src.fail(
                        Pos::of(&a.kind),
                        "kind",
                        format!("`yaw_rate_gain` is a metric of sine_steer, not of this study's maneuver {}: a `frequency_response` analysis needs `maneuver: {{kind: sine_steer}}`", self.maneuver.name()),
                    );
                }
                if !varied.contains(&Param::FrequencyHz) {
                    return self.src.fail(
                        Pos::of(&a.kind),
                        "kind",
                        "a `frequency_response` analysis needs a design that varies frequency_hz",
                    );
                }
                let why = "it groups the runs by every varied factor but frequency_hz and fits the characteristic values on each";
                self.refuse_regression_keys(a, "frequency_response", why)?;
                Ok(varied.into_iter().filter(|p| *p != Param::FrequencyHz).collect())
            }
            AnalysisKind::Derivatives => {
                self.refuse_regression_keys(
                    a,
                    "derivatives",
                    "it differentiates every run with respect to `parameters`",
                )?;
                Ok(Vec::new())
            }
        }
    }

    /// Refuses the regression keys (`terms`, `semi_log`, `interactions`, `at_nominal`,
    /// `missing_as`) in a block of `kind`, which does not use them because of `why`.
    fn refuse_regression_keys(&self, a: &RawAnalysis, kind: &str, why: &str) -> Result<()> {
        let extra = [
            ("terms", a.terms.as_ref().map(Pos::of)),
            ("semi_log", a.semi_log.as_ref().map(Pos::of)),
            ("interactions", a.interactions.as_ref().map(Pos::of)),
            ("at_nominal", a.at_nominal.as_ref().map(Pos::of)),
            ("missing_as", a.missing_as.as_ref().map(Pos::of)),
        ];
        match extra.iter().find(|(_, p)| p.is_some()) {
            Some((key, Some(at))) => {
                self.src.fail(*at, *key, format!("`{key}` does not apply to a `{kind}` analysis ({why})"))
            }
            _ => Ok(()),
        }
    }

    /// `terms` with no term named twice.
    fn distinct(&self, a: &RawAnalysis, terms: Vec<Param>) -> Result<Vec<Param>> {
        let mut sorted = terms.clone();
        sorted.sort();
        sorted.dedup();
        if sorted.len() != terms.len() {
            return self.src.fail(
                Pos::of(a.terms.as_ref().expect("a repeat is given")),
                "terms",
                "a term is named twice",
            );
        }
        Ok(terms)
    }

    /// The vehicles named, each one of the study's, or all of them.
    fn vehicles(&self, a: &RawAnalysis) -> Result<Vec<String>> {
        let Some(v) = &a.vehicles else {
            return Ok(self.vehicles.iter().map(|v| v.name.clone()).collect());
        };
        for n in &v.value {
            if !self.vehicles.iter().any(|x| &x.name == n) {
                let near = latdyn_core::nearest(n, self.vehicles.iter().map(|x| x.name.as_str())).unwrap_or("");
                return self.src.fail(
                    Pos::of(v),
                    "vehicles",
                    format!("`{n}` is not a vehicle of this study (did you mean `{near}`?)"),
                );
            }
        }
        Ok(v.value.clone())
    }

    /// The bootstrap settings of a sensitivity analysis, defaults filled in.
    fn bootstrap(&self, a: &RawAnalysis) -> Result<BootstrapSpec> {
        let mut bootstrap = BootstrapSpec::default();
        if let Some(r) = &a.resamples {
            if !(2..=1_000_000).contains(&r.value) {
                return self.src.fail(
                    Pos::of(r),
                    "resamples",
                    format!("resamples = {} must be between 2 and 1000000", r.value),
                );
            }
            bootstrap.resamples = r.value as usize;
        }
        if let Some(c) = &a.confidence {
            if !(c.value > 0.0 && c.value < 1.0) {
                return self.src.fail(
                    Pos::of(c),
                    "confidence",
                    format!("confidence = {} must be between 0 and 1 (e.g. 0.95)", c.value),
                );
            }
            bootstrap.confidence = c.value;
        }
        if let Some(seed) = &a.seed {
            bootstrap.seed = seed.value;
        }
        Ok(bootstrap)
    }
}
