//! The study file: its YAML schema (see docs/studies.md), validation with positions, and the
//! resolved study (defaults filled in) whose canonical YAML is hashed and stored with the results.

use super::designs::{alpha_name, Factor, FactorRange, Method, Sampled};
use super::yaml::{OrderedMap, Pos, Source};
use latdyn_core::Named;
use latdyn_core::{Error, Result};
use latdyn_model::{Maneuver, ManeuverKind, ModelConfig, Param, Params, Preset, Response, RunStatus, RESPONSE_NAMES};
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use serde_saphyr::Spanned;
use std::fmt;
use std::path::Path;

/// Largest grid run without `max_runs` raised in the study.
pub const DEFAULT_MAX_RUNS: u64 = 10_000_000;

// ---------------------------------------------------------------- raw YAML layer

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStudy {
    name: Spanned<String>,
    #[serde(default)]
    description: Option<String>,
    vehicle: Spanned<RawVehicles>,
    #[serde(default)]
    model: Option<Spanned<ModelConfig>>,
    #[serde(default)]
    maneuver: Option<Spanned<OrderedMap<Spanned<String>, Spanned<Scalar>>>>,
    design: Spanned<RawDesign>,
    #[serde(default)]
    analysis: Vec<Spanned<RawAnalysis>>,
    #[serde(default)]
    max_runs: Option<Spanned<u64>>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum Scalar {
    Num(f64),
    Str(String),
}

#[derive(Debug)]
enum RawVehicle {
    Preset(Spanned<String>),
    Custom(Vec<(Spanned<String>, Spanned<Scalar>)>),
}

#[derive(Debug)]
struct RawVehicles(Vec<(Pos, RawVehicle)>);

impl<'de> Deserialize<'de> for RawVehicle {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_any(VehicleVisitor).and_then(|mut v| {
            v.0.pop().map(|(_, x)| x).ok_or_else(|| de::Error::custom("a vehicle preset name or map"))
        })
    }
}

struct VehicleVisitor;

impl<'de> Visitor<'de> for VehicleVisitor {
    type Value = RawVehicles;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a preset name (small, medium, suv), a list of them, or a map {preset: …, mass_kg: …}")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<RawVehicles, E> {
        let unknown = serde_saphyr::Location::UNKNOWN;
        Ok(RawVehicles(vec![(Pos::default(), RawVehicle::Preset(Spanned::new(v.to_string(), unknown, unknown)))]))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<RawVehicles, A::Error> {
        let mut out = Vec::new();
        while let Some(v) = seq.next_element::<Spanned<RawVehicle>>()? {
            let pos = Pos::of(&v);
            let inner = match v.value {
                RawVehicle::Preset(s) => RawVehicle::Preset(Spanned::new(s.value, v.referenced, v.defined)),
                other => other,
            };
            out.push((pos, inner));
        }
        Ok(RawVehicles(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> std::result::Result<RawVehicles, A::Error> {
        let mut entries = Vec::new();
        while let Some(k) = map.next_key::<Spanned<String>>()? {
            entries.push((k, map.next_value::<Spanned<Scalar>>()?));
        }
        Ok(RawVehicles(vec![(Pos::default(), RawVehicle::Custom(entries))]))
    }
}

impl<'de> Deserialize<'de> for RawVehicles {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_any(VehicleVisitor)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDesign {
    #[serde(default)]
    one_at_a_time: Option<Spanned<OrderedMap<Spanned<String>, Spanned<RawAxis>>>>,
    #[serde(default)]
    full_factorial: Option<Spanned<OrderedMap<Spanned<String>, Spanned<RawAxis>>>>,
    #[serde(default)]
    list: Option<Spanned<Vec<Spanned<OrderedMap<Spanned<String>, Spanned<f64>>>>>>,
    #[serde(default)]
    sobol: Option<Spanned<RawSampled>>,
    #[serde(default)]
    morris: Option<Spanned<RawSampled>>,
    #[serde(default)]
    latin_hypercube: Option<Spanned<RawSampled>>,
    #[serde(default)]
    central_composite: Option<Spanned<RawSampled>>,
    #[serde(default)]
    box_behnken: Option<Spanned<RawSampled>>,
}

/// The settings of every sampled design; each kind accepts its own subset.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSampled {
    #[serde(default)]
    factors: Option<Spanned<OrderedMap<Spanned<String>, Spanned<RawFactor>>>>,
    #[serde(default)]
    n: Option<Spanned<i64>>,
    #[serde(default)]
    second_order: Option<Spanned<bool>>,
    #[serde(default)]
    scramble: Option<Spanned<bool>>,
    #[serde(default)]
    seed: Option<Spanned<u64>>,
    #[serde(default)]
    trajectories: Option<Spanned<i64>>,
    #[serde(default)]
    levels: Option<Spanned<i64>>,
    #[serde(default)]
    optimised_from: Option<Spanned<i64>>,
    #[serde(default)]
    maximin: Option<Spanned<bool>>,
    #[serde(default)]
    alpha: Option<Spanned<String>>,
    #[serde(default)]
    center_points: Option<Spanned<RawCenter>>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RawCenter {
    One(i64),
    Two(Vec<i64>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFactor {
    #[serde(default)]
    span_pct: Option<Spanned<f64>>,
    #[serde(default)]
    min: Option<Spanned<f64>>,
    #[serde(default)]
    max: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAxis {
    #[serde(default)]
    span_pct: Option<Spanned<f64>>,
    #[serde(default)]
    steps: Option<Spanned<i64>>,
    #[serde(default)]
    levels: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    hold_track: Option<Spanned<bool>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAnalysis {
    kind: Spanned<String>,
    #[serde(default)]
    name: Option<Spanned<String>>,
    #[serde(default)]
    responses: Option<Spanned<Vec<String>>>,
    #[serde(default)]
    semi_log: Option<Spanned<Vec<String>>>,
    #[serde(default)]
    terms: Option<Spanned<Vec<String>>>,
    #[serde(default)]
    interactions: Option<Spanned<String>>,
    #[serde(default)]
    vehicles: Option<Spanned<Vec<String>>>,
    #[serde(default)]
    include_status: Option<Spanned<Vec<String>>>,
    #[serde(default)]
    at_nominal: Option<Spanned<Vec<String>>>,
    #[serde(default)]
    missing_as: Option<Spanned<f64>>,
    #[serde(default)]
    resamples: Option<Spanned<i64>>,
    #[serde(default)]
    confidence: Option<Spanned<f64>>,
    #[serde(default)]
    seed: Option<Spanned<u64>>,
    #[serde(default)]
    drop_incomplete: Option<Spanned<bool>>,
}

/// Canonical names of `params`, comma-separated, for messages.
fn names(params: &[Param]) -> String {
    params.iter().map(|p| p.name()).collect::<Vec<_>>().join(", ")
}

// ---------------------------------------------------------------- resolved study

/// One vehicle of the study: its nominal parameters (manoeuvre included).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleDef {
    /// The `vehicle` column: the preset's name or the map's `name`.
    pub name: String,
    pub preset: Preset,
    pub nominal: Params,
}

/// How an axis's values are given.
#[derive(Debug, Clone, PartialEq)]
pub enum Levels {
    /// `steps` values evenly spaced from −span % to +span % of nominal, nominal included when
    /// `steps` is odd (the dissertation's meaning).
    Span { span_pct: f64, steps: u32 },
    /// Absolute values.
    Values(Vec<f64>),
}

/// One varied parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub param: Param,
    pub levels: Levels,
    /// For `cg_height_m`: keep the track c = 2·S.F.·h, so S.F. = c/(2h) moves inversely with h
    /// (raising the mass centre of a given car). Otherwise S.F. is held and the track follows h.
    pub hold_track: bool,
}

impl Axis {
    /// Sets this axis's level `k` on `params`, around the vehicle's `nominal` parameters.
    pub fn apply(&self, params: &mut Params, k: usize, nominal: &Params) {
        let value = self.value(k, nominal.get(self.param));
        params.set(self.param, value);
        if self.hold_track {
            params.stability_factor = nominal.track_m() / (2.0 * value);
        }
    }

    pub fn count(&self) -> usize {
        match &self.levels {
            Levels::Span { steps, .. } => *steps as usize,
            Levels::Values(v) => v.len(),
        }
    }

    /// Value of level `k` around `nominal`, computed as the printed code does:
    /// `nom*(1-per/100)+(kk*(nom*(2*per/100)))/(var-1)`, the middle level exactly nominal.
    pub fn value(&self, k: usize, nominal: f64) -> f64 {
        match &self.levels {
            Levels::Span { span_pct, steps } => {
                let steps = *steps as usize;
                if steps == 1 || (steps % 2 == 1 && k == steps / 2) {
                    return nominal;
                }
                let per = *span_pct;
                nominal * (1.0 - per / 100.0) + (k as f64 * (nominal * (2.0 * per / 100.0))) / (steps - 1) as f64
            }
            Levels::Values(v) => v[k],
        }
    }

    /// Variation of level `k` in % of nominal.
    pub fn variation_pct(&self, k: usize, nominal: f64) -> f64 {
        match &self.levels {
            Levels::Span { span_pct, steps } => {
                let steps = *steps as usize;
                if steps == 1 || (steps % 2 == 1 && k == steps / 2) {
                    return 0.0;
                }
                -span_pct + (k as f64 * (2.0 * span_pct)) / (steps - 1) as f64
            }
            Levels::Values(v) => 100.0 * (v[k] - nominal) / nominal,
        }
    }

    /// The level that equals nominal, if any.
    pub fn nominal_level(&self, nominal: f64) -> Option<usize> {
        match &self.levels {
            Levels::Span { steps, .. } => (*steps % 2 == 1).then_some(*steps as usize / 2),
            Levels::Values(v) => v.iter().position(|&x| x == nominal),
        }
    }
}

/// The grid of a study.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// Each axis alone, the others nominal; the nominal run once per vehicle.
    OneAtATime(Vec<Axis>),
    /// Cartesian product, the last-named axis varying fastest.
    FullFactorial(Vec<Axis>),
    /// Explicit points; unnamed parameters stay nominal.
    List(Vec<Vec<(Param, f64)>>),
    /// Points drawn by a sampling or response-surface method over factor ranges.
    Sampled(Sampled),
}

impl Design {
    pub fn kind(&self) -> &'static str {
        match self {
            Design::OneAtATime(_) => "one_at_a_time",
            Design::FullFactorial(_) => "full_factorial",
            Design::List(_) => "list",
            Design::Sampled(s) => s.method.kind(),
        }
    }

    /// The sampled design, if this is one.
    pub fn sampled(&self) -> Option<&Sampled> {
        match self {
            Design::Sampled(s) => Some(s),
            _ => None,
        }
    }

    /// Every parameter the design varies: the axes, or the sampled factors.
    pub fn varied(&self) -> Vec<Param> {
        match self {
            Design::Sampled(s) => s.factors.iter().map(|f| f.param).collect(),
            _ => self.axes().iter().map(|a| a.param).collect(),
        }
    }

    /// The grid axes (none for a list).
    pub fn axes(&self) -> &[Axis] {
        match self {
            Design::OneAtATime(a) | Design::FullFactorial(a) => a,
            Design::List(_) | Design::Sampled(_) => &[],
        }
    }
}

/// Which regression an analysis block fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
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
}

impl AnalysisKind {
    pub const ALL: [AnalysisKind; 6] = [
        AnalysisKind::Simple,
        AnalysisKind::Multiple,
        AnalysisKind::Quadratic,
        AnalysisKind::Sobol,
        AnalysisKind::Morris,
        AnalysisKind::FrequencyResponse,
    ];

    /// The `kind:` of an analysis block.
    pub fn name(self) -> &'static str {
        match self {
            AnalysisKind::Simple => "simple",
            AnalysisKind::Multiple => "multiple",
            AnalysisKind::Quadratic => "quadratic",
            AnalysisKind::Sobol => "sobol",
            AnalysisKind::Morris => "morris",
            AnalysisKind::FrequencyResponse => "frequency_response",
        }
    }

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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Interactions {
    None,
    Pairwise,
}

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
}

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

/// Resolves a response name or its symbol (y1…y8), or a handling metric's name.
pub fn parse_response(name: &str) -> std::result::Result<Response, String> {
    Response::parse(name).ok_or_else(|| {
        let n = name.trim().to_ascii_lowercase();
        let metrics: Vec<&str> = latdyn_model::HandlingMetric::ALL.iter().map(|m| m.name()).collect();
        let near = latdyn_core::nearest(&n, RESPONSE_NAMES.iter().chain(&metrics).copied()).unwrap_or("");
        format!(
            "`{name}` is not a response datum: one of y1..y8 or {}, or a handling metric of the study's maneuver (did you mean `{near}`?)",
            RESPONSE_NAMES.join(", ")
        )
    })
}

// ---------------------------------------------------------------- resolution

/// Reads and validates a study file.
pub fn load(path: &Path) -> Result<Study> {
    // an unreadable study is bad input (exit 2), like an invalid one
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::Usage(format!("{}: cannot read the study: {e}", path.display())))?;
    parse(path, &text)
}

/// Validates study `text` read from `path`.
pub fn parse(path: &Path, text: &str) -> Result<Study> {
    let src = Source { path, text };
    let options =
        serde_saphyr::options! { budget: serde_saphyr::budget! { max_events: 1_000_000 }, with_snippet: false };
    let raw: RawStudy = serde_saphyr::from_str_with_options(text, options).map_err(|e| src.from_yaml(&e))?;
    Resolver { src }.study(raw)
}

struct Resolver<'a> {
    src: Source<'a>,
}

impl Resolver<'_> {
    fn err<T>(&self, pos: Pos, key: &str, msg: impl Into<String>) -> Result<T> {
        Err(self.src.error(pos, key, msg))
    }

    fn param(&self, key: &Spanned<String>, context: &str) -> Result<Param> {
        Param::parse(&key.value).ok_or_else(|| {
            self.src.error(
                Pos::of(key),
                key.value.clone(),
                format!(
                    "`{}` is not a parameter {context}(did you mean `{}`?)",
                    key.value,
                    Param::nearest(&key.value).name()
                ),
            )
        })
    }

    fn study(&self, raw: RawStudy) -> Result<Study> {
        let name = raw.name.value.trim().to_string();
        let name_ok = !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c));
        if !name_ok || name.starts_with('.') {
            return self.err(
                Pos::of(&raw.name),
                "name",
                format!("`{name}` must be a non-empty name of letters, digits, '-', '_' or '.' (it names the output folder)"),
            );
        }
        let mut maneuver: Vec<(Param, f64, Pos)> = Vec::new();
        let mut kind: Option<(ManeuverKind, Pos)> = None;
        let mut table: Option<(String, Pos)> = None;
        let mut auto_duration_key = false;
        let mut amplitude_from_sis_key = false;
        let maneuver_pos = raw.maneuver.as_ref().map(Pos::of);
        for (k, v) in raw.maneuver.map(|m| m.value.0).unwrap_or_default() {
            match (k.value.as_str(), &v.value) {
                ("kind", Scalar::Str(name)) => {
                    let kk =
                        <ManeuverKind as Named>::from_name(name).map_err(|m| self.src.error(Pos::of(&v), "kind", m))?;
                    kind = Some((kk, Pos::of(&v)));
                    continue;
                }
                ("table", Scalar::Str(path)) => {
                    table = Some((path.clone(), Pos::of(&v)));
                    continue;
                }
                ("kind" | "table", Scalar::Num(n)) => {
                    return self.err(Pos::of(&v), &k.value, format!("expected a name, found {n}"));
                }
                _ => {}
            }
            let p = self.param(&k, "")?;
            if p.is_vehicle() {
                return self.err(
                    Pos::of(&k),
                    &k.value,
                    format!("`{}` describes the vehicle: set it under `vehicle`, not `maneuver`", p.name()),
                );
            }
            match &v.value {
                Scalar::Num(x) => maneuver.push((p, *x, Pos::of(&v))),
                Scalar::Str(word) if p == Param::DurationS && word == "auto" => auto_duration_key = true,
                Scalar::Str(word) if p == Param::SteerDeg && word == "sis" => amplitude_from_sis_key = true,
                Scalar::Str(word) => {
                    return self.err(Pos::of(&v), &k.value, format!("expected a number, found `{word}`"));
                }
            }
        }
        let kind_given = kind.is_some();
        let (kind, kind_pos) = kind.unwrap_or((ManeuverKind::StepSteer, maneuver_pos.unwrap_or_default()));
        let steer_table = match (kind, &table) {
            (ManeuverKind::SteerTable, Some((path, pos))) => Some(self.steer_table(path, *pos)?),
            (ManeuverKind::SteerTable, None) => {
                return self.err(
                    kind_pos,
                    "table",
                    "a steer_table maneuver needs `table: FILE.csv` (columns t_s, steer_deg)",
                );
            }
            (_, Some((_, pos))) => {
                return self.err(*pos, "table", format!("`table` belongs to kind steer_table, not {}", kind.name()));
            }
            (_, None) => None,
        };
        let mut vehicles = self.vehicles(&raw.vehicle, &maneuver)?;
        let model = raw.model.map(|m| m.value).unwrap_or_default();
        let max_runs = raw.max_runs.as_ref().map_or(DEFAULT_MAX_RUNS, |m| m.value);
        // which parameters the study gives anywhere: the maneuver block, a vehicle map or the design
        let design_params = self.design_mentions(&raw.design);
        let vehicle_params = self.vehicle_mentions(&raw.vehicle);
        let given =
            |p: Param| maneuver.iter().any(|m| m.0 == p) || design_params.contains(&p) || vehicle_params.contains(&p);
        let auto_duration = auto_duration_key || (kind != ManeuverKind::StepSteer && !given(Param::DurationS));
        let amplitude_from_sis =
            kind == ManeuverKind::SineWithDwell && (amplitude_from_sis_key || !given(Param::SteerDeg));
        let the_maneuver = Maneuver { kind, table: steer_table.map(std::sync::Arc::new), amplitude_from_sis };
        if kind == ManeuverKind::RampSteer && !given(Param::SteerRateDegps) {
            for v in &mut vehicles {
                v.nominal.steer_rate_degps = latdyn_model::DEFAULT_RAMP_RATE_DEGPS;
            }
        }
        for v in &mut vehicles {
            if auto_duration {
                if let Some(d) = the_maneuver.default_duration_s(&v.nominal) {
                    v.nominal.duration_s = d;
                }
            }
            if let Some((p, msg)) = the_maneuver.problems(&v.nominal).into_iter().next() {
                let at = maneuver.iter().find(|m| m.0 == p).map(|m| m.2).unwrap_or(kind_pos);
                return self.err(at, p.name(), format!("vehicle `{}`: {msg}", v.name));
            }
        }
        let extended = kind_given
            || Param::EXTENDED.iter().any(|p| given(*p))
            || vehicles.iter().any(|v| Param::EXTENDED.iter().any(|p| v.nominal.get(*p) != v.preset.params().get(*p)));
        let design = self.design(&raw.design, &vehicles)?;
        self.check_maneuver_levels(&the_maneuver, auto_duration, &design, &vehicles, &raw.design)?;
        let analysis = raw
            .analysis
            .iter()
            .enumerate()
            .map(|(i, a)| self.analysis(i, a, &design, &vehicles, kind, extended))
            .collect::<Result<Vec<_>>>()?;
        let mut names: Vec<&str> = analysis.iter().map(|a| a.name.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return self.err(Pos::default(), "analysis", format!("two analysis blocks are named `{}`", w[0]));
        }
        let study = Study {
            name,
            description: raw.description,
            vehicles,
            model,
            design,
            analysis,
            max_runs,
            maneuver: the_maneuver,
            table_path: table.map(|t| t.0),
            auto_duration,
            extended,
        };
        let runs = super::grid::Grid::new(&study).len();
        if runs > max_runs {
            let pos = raw.max_runs.as_ref().map(Pos::of).unwrap_or_else(|| Pos::of(&raw.design));
            return self.err(
                pos,
                "max_runs",
                format!("the design has {runs} runs, more than max_runs = {max_runs}; raise `max_runs` to run it"),
            );
        }
        if runs == 0 {
            return self.err(Pos::of(&raw.design), "design", "the design has no runs");
        }
        Ok(study)
    }

    /// Reads and checks a steer table (CSV with a header row: t_s, steer_deg), relative to the study.
    fn steer_table(&self, path: &str, pos: Pos) -> Result<latdyn_model::SteerTable> {
        let full = self.src.path.parent().unwrap_or(Path::new(".")).join(path);
        let text = std::fs::read_to_string(&full).map_err(|e| {
            self.src.error(pos, "table", format!("cannot read the steer table {}: {e}", full.display()))
        })?;
        let (mut t, mut d) = (Vec::new(), Vec::new());
        for (i, line) in text.lines().enumerate().skip(1) {
            if line.trim().is_empty() {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let num = |c: Option<&&str>| c.and_then(|x| x.parse::<f64>().ok());
            match (cells.len(), num(cells.first()), num(cells.get(1))) {
                (2, Some(a), Some(b)) => {
                    t.push(a);
                    d.push(b);
                }
                _ => {
                    return self.err(
                        pos,
                        "table",
                        format!(
                            "{} line {}: expected two numbers `t_s, steer_deg`, found `{line}`",
                            full.display(),
                            i + 1
                        ),
                    )
                }
            }
        }
        latdyn_model::SteerTable::new(t, d)
            .map_err(|m| self.src.error(pos, "table", format!("steer table {}: {m}", full.display())))
    }

    /// The parameters a design names (axes, list points, sampled factors).
    fn design_mentions(&self, raw: &Spanned<RawDesign>) -> Vec<Param> {
        let d = &raw.value;
        let mut out = Vec::new();
        for m in [&d.one_at_a_time, &d.full_factorial].into_iter().flatten() {
            out.extend(m.value.0.iter().filter_map(|(k, _)| Param::parse(&k.value)));
        }
        if let Some(l) = &d.list {
            for pt in &l.value {
                out.extend(pt.value.0.iter().filter_map(|(k, _)| Param::parse(&k.value)));
            }
        }
        for s in [&d.sobol, &d.morris, &d.latin_hypercube, &d.central_composite, &d.box_behnken].into_iter().flatten() {
            if let Some(f) = &s.value.factors {
                out.extend(f.value.0.iter().filter_map(|(k, _)| Param::parse(&k.value)));
            }
        }
        out
    }

    /// The parameters vehicle maps set.
    fn vehicle_mentions(&self, raw: &Spanned<RawVehicles>) -> Vec<Param> {
        raw.value
            .0
            .iter()
            .flat_map(|(_, v)| match v {
                RawVehicle::Custom(entries) => entries.iter().filter_map(|(k, _)| Param::parse(&k.value)).collect(),
                RawVehicle::Preset(_) => Vec::new(),
            })
            .collect()
    }

    /// The maneuver's own checks (frequency, dwell against the run, …) at every level of every
    /// axis and every list point, each vehicle around its nominal.
    fn check_maneuver_levels(
        &self,
        maneuver: &Maneuver,
        auto_duration: bool,
        design: &Design,
        vehicles: &[VehicleDef],
        raw: &Spanned<RawDesign>,
    ) -> Result<()> {
        let key_pos = |p: Param| {
            let d = &raw.value;
            [&d.one_at_a_time, &d.full_factorial]
                .into_iter()
                .flatten()
                .flat_map(|m| m.value.0.iter())
                .find(|(k, _)| Param::parse(&k.value) == Some(p))
                .map(|(k, _)| Pos::of(k))
                .unwrap_or_else(|| Pos::of(raw))
        };
        let check = |mut params: Params, what: String, p: Param| -> Result<()> {
            if auto_duration {
                if let Some(d) = maneuver.default_duration_s(&params) {
                    params.duration_s = d;
                }
            }
            if let Some((_, msg)) = maneuver.problems(&params).into_iter().next() {
                return self.err(key_pos(p), p.name(), format!("{what}: {msg}"));
            }
            Ok(())
        };
        for veh in vehicles {
            for axis in design.axes() {
                for k in 0..axis.count() {
                    let mut params = veh.nominal;
                    axis.apply(&mut params, k, &veh.nominal);
                    check(params, format!("vehicle `{}`, level {}", veh.name, k + 1), axis.param)?;
                }
            }
            if let Design::List(points) = design {
                for (i, pt) in points.iter().enumerate() {
                    let mut params = veh.nominal;
                    for (p, x) in pt {
                        params.set(*p, *x);
                    }
                    let p = pt.first().map_or(Param::DurationS, |x| x.0);
                    check(params, format!("vehicle `{}`, point {}", veh.name, i + 1), p)?;
                }
            }
        }
        Ok(())
    }

    fn vehicles(&self, raw: &Spanned<RawVehicles>, maneuver: &[(Param, f64, Pos)]) -> Result<Vec<VehicleDef>> {
        let outer = Pos::of(raw);
        let mut out: Vec<VehicleDef> = Vec::new();
        if raw.value.0.is_empty() {
            return self.err(outer, "vehicle", "at least one vehicle is needed");
        }
        for (pos, v) in &raw.value.0 {
            let pos = if *pos == Pos::default() { outer } else { *pos };
            let def = match v {
                RawVehicle::Preset(s) => {
                    let preset = Preset::from_name(&s.value).map_err(|m| self.src.error(pos, "vehicle", m))?;
                    VehicleDef { name: preset.name().to_string(), preset, nominal: preset.params() }
                }
                RawVehicle::Custom(entries) => self.custom_vehicle(pos, entries)?,
            };
            let mut def = def;
            for (p, value, _) in maneuver {
                def.nominal.set(*p, *value);
            }
            if let Some((p, msg)) = def.nominal.problems().into_iter().next() {
                let entry = match v {
                    RawVehicle::Custom(entries) => {
                        entries.iter().find(|(k, _)| Param::parse(&k.value) == Some(p)).map(|(_, v)| Pos::of(v))
                    }
                    RawVehicle::Preset(_) => None,
                };
                let at = maneuver.iter().find(|m| m.0 == p).map(|m| m.2).or(entry).unwrap_or(pos);
                return self.err(at, p.name(), format!("vehicle `{}`: {msg}", def.name));
            }
            if out.iter().any(|o| o.name == def.name) {
                return self.err(pos, "vehicle", format!("vehicle `{}` is listed twice; give one a `name`", def.name));
            }
            out.push(def);
        }
        Ok(out)
    }

    fn custom_vehicle(&self, pos: Pos, entries: &[(Spanned<String>, Spanned<Scalar>)]) -> Result<VehicleDef> {
        let text = |key: &str| {
            entries.iter().find(|(k, _)| k.value == key).map(|(k, v)| match &v.value {
                Scalar::Str(s) => Ok(s.clone()),
                Scalar::Num(n) => Err(self.src.error(Pos::of(k), key, format!("expected a name, found {n}"))),
            })
        };
        let preset_name = text("preset")
            .transpose()?
            .ok_or_else(|| self.src.error(pos, "preset", "a vehicle map needs `preset: small|medium|suv`"))?;
        let preset_pos = entries.iter().find(|(k, _)| k.value == "preset").map_or(pos, |(_, v)| Pos::of(v));
        let preset = Preset::from_name(&preset_name).map_err(|m| self.src.error(preset_pos, "preset", m))?;
        let name = text("name").transpose()?.unwrap_or_else(|| preset.name().to_string());
        let mut nominal = preset.params();
        for (k, v) in entries {
            if k.value == "preset" || k.value == "name" {
                continue;
            }
            let p = self.param(k, "")?;
            match v.value {
                Scalar::Num(x) => nominal.set(p, x),
                Scalar::Str(ref s) => {
                    return self.err(Pos::of(v), &k.value, format!("expected a number, found `{s}`"));
                }
            }
        }
        Ok(VehicleDef { name, preset, nominal })
    }

    fn axes(&self, map: &OrderedMap<Spanned<String>, Spanned<RawAxis>>, vehicles: &[VehicleDef]) -> Result<Vec<Axis>> {
        let mut axes: Vec<Axis> = Vec::new();
        for (k, v) in &map.0 {
            let param = self.param(k, "")?;
            if axes.iter().any(|a| a.param == param) {
                return self.err(Pos::of(k), &k.value, format!("`{}` is varied twice", param.name()));
            }
            let pos = Pos::of(v);
            let levels = match (&v.value.span_pct, &v.value.steps, &v.value.levels) {
                (None, None, Some(levels)) => {
                    if levels.value.is_empty() || levels.value.iter().any(|x| !x.is_finite()) {
                        return self.err(
                            Pos::of(levels),
                            &k.value,
                            "`levels` must be a non-empty list of finite numbers",
                        );
                    }
                    Levels::Values(levels.value.clone())
                }
                (Some(span), Some(steps), None) => {
                    if !(span.value.is_finite() && span.value >= 0.0 && span.value < 100.0) {
                        return self.err(
                            Pos::of(span),
                            "span_pct",
                            format!("span_pct = {} must be at least 0 and below 100 (%)", span.value),
                        );
                    }
                    if !(1..=1_000_000).contains(&steps.value) {
                        return self.err(
                            Pos::of(steps),
                            "steps",
                            format!("steps = {} must be between 1 and 1000000", steps.value),
                        );
                    }
                    Levels::Span { span_pct: span.value, steps: steps.value as u32 }
                }
                _ => {
                    return self.err(
                        pos,
                        &k.value,
                        "give either `span_pct` and `steps`, or `levels` (a list of absolute values)",
                    )
                }
            };
            let hold_track = v.value.hold_track.as_ref().is_some_and(|h| h.value);
            if hold_track && param != Param::CgHeightM {
                let at = v.value.hold_track.as_ref().map_or(pos, Pos::of);
                return self.err(
                    at,
                    "hold_track",
                    format!("`hold_track` applies to cg_height_m only, not {}", param.name()),
                );
            }
            if hold_track && axes.iter().any(|a| a.param == Param::StabilityFactor)
                || param == Param::StabilityFactor && axes.iter().any(|a| a.hold_track)
            {
                return self.err(
                    pos,
                    &k.value,
                    "cg_height_m with `hold_track` already sets stability_factor: vary one of them",
                );
            }
            let axis = Axis { param, levels, hold_track };
            for veh in vehicles {
                for i in 0..axis.count() {
                    let mut p = veh.nominal;
                    axis.apply(&mut p, i, &veh.nominal);
                    if let Some((_, msg)) = p
                        .problems()
                        .into_iter()
                        .find(|(q, _)| *q == param || (param == Param::WheelbaseM && *q == Param::CgToRearAxleM))
                    {
                        return self.err(pos, &k.value, format!("vehicle `{}`, level {}: {msg}", veh.name, i + 1));
                    }
                }
            }
            axes.push(axis);
        }
        if axes.is_empty() {
            return self.err(Pos::default(), "design", "name at least one parameter to vary");
        }
        Ok(axes)
    }

    fn design(&self, raw: &Spanned<RawDesign>, vehicles: &[VehicleDef]) -> Result<Design> {
        let d = &raw.value;
        let sampled = [
            ("sobol", &d.sobol),
            ("morris", &d.morris),
            ("latin_hypercube", &d.latin_hypercube),
            ("central_composite", &d.central_composite),
            ("box_behnken", &d.box_behnken),
        ];
        let given = [d.one_at_a_time.is_some(), d.full_factorial.is_some(), d.list.is_some()];
        let count = given.iter().filter(|g| **g).count() + sampled.iter().filter(|(_, s)| s.is_some()).count();
        if count != 1 {
            return self.err(
                Pos::of(raw),
                "design",
                "give exactly one of `one_at_a_time`, `full_factorial`, `list`, `sobol`, `morris`, `latin_hypercube`, `central_composite` or `box_behnken`",
            );
        }
        if let Some((kind, Some(s))) = sampled.iter().find(|(_, s)| s.is_some()) {
            return Ok(Design::Sampled(self.sampled(kind, s, vehicles)?));
        }
        if let Some(m) = &d.one_at_a_time {
            return Ok(Design::OneAtATime(self.axes(&m.value, vehicles)?));
        }
        if let Some(m) = &d.full_factorial {
            let axes = self.axes(&m.value, vehicles)?;
            self.check_b_within_wheelbase(Pos::of(m), &axes, vehicles)?;
            return Ok(Design::FullFactorial(axes));
        }
        let list = d.list.as_ref().expect("one design is given");
        if list.value.is_empty() {
            return self.err(Pos::of(list), "list", "the list has no points");
        }
        let mut points = Vec::new();
        for point in &list.value {
            let mut values: Vec<(Param, f64)> = Vec::new();
            for (k, v) in &point.value.0 {
                let p = self.param(k, "")?;
                if values.iter().any(|(q, _)| *q == p) {
                    return self.err(Pos::of(k), &k.value, format!("`{}` is given twice in this point", p.name()));
                }
                values.push((p, v.value));
            }
            for veh in vehicles {
                let mut params = veh.nominal;
                for (p, x) in &values {
                    params.set(*p, *x);
                }
                if let Some((q, msg)) = params.problems().into_iter().next() {
                    let pos = point
                        .value
                        .0
                        .iter()
                        .find(|(k, _)| Param::parse(&k.value) == Some(q))
                        .map_or(Pos::of(point), |(_, v)| Pos::of(v));
                    return self.err(pos, q.name(), format!("vehicle `{}`: {msg}", veh.name));
                }
            }
            points.push(values);
        }
        Ok(Design::List(points))
    }

    fn sampled(&self, kind: &str, raw: &Spanned<RawSampled>, vehicles: &[VehicleDef]) -> Result<Sampled> {
        let r = &raw.value;
        let outer = Pos::of(raw);
        // each kind's own settings; any other is refused by name
        let allowed: &[&str] = match kind {
            "sobol" => &["n", "second_order", "scramble", "seed"],
            "morris" => &["trajectories", "levels", "optimised_from", "seed"],
            "latin_hypercube" => &["n", "maximin", "seed"],
            "central_composite" => &["alpha", "center_points"],
            _ => &["center_points"],
        };
        let present: [(&str, Option<Pos>); 10] = [
            ("n", r.n.as_ref().map(Pos::of)),
            ("second_order", r.second_order.as_ref().map(Pos::of)),
            ("scramble", r.scramble.as_ref().map(Pos::of)),
            ("seed", r.seed.as_ref().map(Pos::of)),
            ("trajectories", r.trajectories.as_ref().map(Pos::of)),
            ("levels", r.levels.as_ref().map(Pos::of)),
            ("optimised_from", r.optimised_from.as_ref().map(Pos::of)),
            ("maximin", r.maximin.as_ref().map(Pos::of)),
            ("alpha", r.alpha.as_ref().map(Pos::of)),
            ("center_points", r.center_points.as_ref().map(Pos::of)),
        ];
        if let Some((key, Some(pos))) = present.iter().find(|(k, p)| p.is_some() && !allowed.contains(k)) {
            return self.err(
                *pos,
                key,
                format!(
                    "`{key}` is not a setting of a `{kind}` design (its settings: factors, {})",
                    allowed.join(", ")
                ),
            );
        }
        let factors = self.factors(kind, outer, r.factors.as_ref())?;
        let count = |v: &Option<Spanned<i64>>, key: &str, min: i64, default: Option<i64>| -> Result<usize> {
            match (v, default) {
                (Some(x), _) if x.value < min || x.value > 100_000_000 => {
                    self.err(Pos::of(x), key, format!("{key} = {} must be between {min} and 100000000", x.value))
                }
                (Some(x), _) => Ok(x.value as usize),
                (None, Some(d)) => Ok(d as usize),
                (None, None) => self.err(outer, key, format!("a `{kind}` design needs `{key}`")),
            }
        };
        let seed = r.seed.as_ref().map_or(0, |s| s.value);
        let method = match kind {
            "sobol" => {
                let n = count(&r.n, "n", 1, None)? as u64;
                if !n.is_power_of_two() {
                    let below = 1u64 << (63 - n.leading_zeros());
                    return self.err(
                        Pos::of(r.n.as_ref().expect("n is given")),
                        "n",
                        format!(
                            "n = {n} is not a power of two: Sobol' points are balanced only in blocks of 2^k (try {below} or {})",
                            below * 2
                        ),
                    );
                }
                Method::Sobol {
                    n,
                    second_order: r.second_order.as_ref().is_some_and(|b| b.value),
                    scramble: r.scramble.as_ref().is_none_or(|b| b.value),
                    seed,
                }
            }
            "morris" => {
                let trajectories = count(&r.trajectories, "trajectories", 2, None)?;
                let levels = count(&r.levels, "levels", 2, Some(4))?;
                if levels % 2 == 1 {
                    return self.err(
                        Pos::of(r.levels.as_ref().expect("an odd count is given")),
                        "levels",
                        format!("levels = {levels} must be even: with an odd p the step p/(2(p−1)) does not sample the levels equally"),
                    );
                }
                let optimised_from = match &r.optimised_from {
                    Some(c) if c.value <= trajectories as i64 => {
                        return self.err(
                            Pos::of(c),
                            "optimised_from",
                            format!("optimised_from = {} must exceed trajectories = {trajectories} (it is the number of candidates the most spread are chosen from)", c.value),
                        )
                    }
                    Some(_) => Some(count(&r.optimised_from, "optimised_from", 3, None)?),
                    None => None,
                };
                Method::Morris { trajectories, levels, optimised_from, seed }
            }
            "latin_hypercube" => Method::LatinHypercube {
                n: count(&r.n, "n", 2, None)?,
                maximin: r.maximin.as_ref().is_some_and(|b| b.value),
                seed,
            },
            "central_composite" => {
                let alpha = match r.alpha.as_ref().map(|a| a.value.as_str()) {
                    None | Some("rotatable") => latdyn_sensitivity::rsm::Alpha::Rotatable,
                    Some("face_centered") => latdyn_sensitivity::rsm::Alpha::FaceCentered,
                    Some("orthogonal") => latdyn_sensitivity::rsm::Alpha::Orthogonal,
                    Some(other) => {
                        return self.err(
                            Pos::of(r.alpha.as_ref().expect("given")),
                            "alpha",
                            format!("`{other}` is not one of rotatable, face_centered, orthogonal"),
                        )
                    }
                };
                let center_points = match r.center_points.as_ref().map(|c| (&c.value, Pos::of(c))) {
                    None => (4, 4),
                    Some((RawCenter::One(n), _)) if *n >= 0 => (*n as usize, *n as usize),
                    Some((RawCenter::Two(v), _)) if v.len() == 2 && v.iter().all(|n| *n >= 0) => {
                        (v[0] as usize, v[1] as usize)
                    }
                    Some((_, pos)) => {
                        return self.err(
                            pos,
                            "center_points",
                            "give a count (for both blocks) or [factorial, axial], counts ≥ 0",
                        )
                    }
                };
                Method::CentralComposite { alpha, center_points }
            }
            _ => {
                let center_points = match r.center_points.as_ref().map(|c| (&c.value, Pos::of(c))) {
                    None => None,
                    Some((RawCenter::One(n), _)) if *n >= 0 => Some(*n as usize),
                    Some((_, pos)) => return self.err(pos, "center_points", "give a count ≥ 0"),
                };
                Method::BoxBehnken { center_points }
            }
        };
        let design = Sampled { method, factors };
        let built = design.build().map_err(|e| {
            let pos = r.factors.as_ref().map_or(outer, Pos::of);
            self.src.error(pos, "factors", format!("a `{kind}` design {e}"))
        })?;
        let (lo, hi) = built.extremes(&design);
        let reach = |veh: &VehicleDef, f: &Factor, max: bool| {
            let nominal = veh.nominal.get(f.param);
            let c = if max { hi } else { lo };
            if design.method.is_coded() {
                f.from_coded(c, nominal)
            } else {
                f.from_unit(c, nominal)
            }
        };
        for veh in vehicles {
            for (f, (k, _)) in design.factors.iter().zip(&r.factors.as_ref().expect("factors are given").value.0) {
                for max in [false, true] {
                    let mut p = veh.nominal;
                    p.set(f.param, reach(veh, f, max));
                    if let Some((_, msg)) = p
                        .problems()
                        .into_iter()
                        .find(|(q, _)| *q == f.param || (f.param == Param::WheelbaseM && *q == Param::CgToRearAxleM))
                    {
                        let end = if max { "upper" } else { "lower" };
                        return self.err(
                            Pos::of(k),
                            &k.value,
                            format!("vehicle `{}`, {end} end of the range: {msg}", veh.name),
                        );
                    }
                }
            }
            let extreme = |param: Param, max: bool| {
                design.factors.iter().find(|f| f.param == param).map_or(veh.nominal.get(param), |f| reach(veh, f, max))
            };
            let (b, l) = (extreme(Param::CgToRearAxleM, true), extreme(Param::WheelbaseM, false));
            if b >= l {
                return self.err(
                    outer,
                    "factors",
                    format!("vehicle `{}`: the largest cg_to_rear_axle_m ({b}) must stay below the smallest wheelbase_m ({l})", veh.name),
                );
            }
        }
        Ok(design)
    }

    fn factors(
        &self,
        kind: &str,
        outer: Pos,
        raw: Option<&Spanned<OrderedMap<Spanned<String>, Spanned<RawFactor>>>>,
    ) -> Result<Vec<Factor>> {
        let Some(map) = raw else {
            return self.err(outer, "factors", format!("a `{kind}` design needs `factors:` with a range for each"));
        };
        let min_factors = match kind {
            "box_behnken" => 3,
            _ => 2,
        };
        let mut out: Vec<Factor> = Vec::new();
        for (k, v) in &map.value.0 {
            let param = self.param(k, "")?;
            if out.iter().any(|f| f.param == param) {
                return self.err(Pos::of(k), &k.value, format!("`{}` is sampled twice", param.name()));
            }
            let range = match (&v.value.span_pct, &v.value.min, &v.value.max) {
                (Some(s), None, None) => {
                    if !(s.value.is_finite() && s.value > 0.0 && s.value < 100.0) {
                        return self.err(
                            Pos::of(s),
                            "span_pct",
                            format!("span_pct = {} must be above 0 and below 100 (%)", s.value),
                        );
                    }
                    FactorRange::SpanPct(s.value)
                }
                (None, Some(lo), Some(hi)) => {
                    if !(lo.value.is_finite() && hi.value.is_finite() && lo.value < hi.value) {
                        return self.err(
                            Pos::of(lo),
                            &k.value,
                            format!("min = {} must be finite and below max = {}", lo.value, hi.value),
                        );
                    }
                    FactorRange::MinMax { min: lo.value, max: hi.value }
                }
                _ => {
                    return self.err(
                        Pos::of(v),
                        &k.value,
                        format!("`{}` needs a range: either `span_pct`, or `min` and `max`", param.name()),
                    )
                }
            };
            out.push(Factor { param, range });
        }
        if out.len() < min_factors {
            let why = match kind {
                "box_behnken" => " (Box–Behnken's mid-edge points need three)",
                "sobol" | "morris" => " (with one factor there is nothing to apportion: run it one at a time)",
                _ => "",
            };
            return self.err(
                Pos::of(map),
                "factors",
                format!("a `{kind}` design needs at least {min_factors} factors, got {}{why}", out.len()),
            );
        }
        Ok(out)
    }

    /// In a factorial, b and l vary together: the largest b must stay below the smallest l.
    fn check_b_within_wheelbase(&self, pos: Pos, axes: &[Axis], vehicles: &[VehicleDef]) -> Result<()> {
        let extreme = |veh: &VehicleDef, param: Param, max: bool| {
            let nominal = veh.nominal.get(param);
            match axes.iter().find(|a| a.param == param) {
                Some(a) => (0..a.count())
                    .map(|i| a.value(i, nominal))
                    .fold(if max { f64::MIN } else { f64::MAX }, |acc, x| if max { acc.max(x) } else { acc.min(x) }),
                None => nominal,
            }
        };
        for veh in vehicles {
            let (b, l) = (extreme(veh, Param::CgToRearAxleM, true), extreme(veh, Param::WheelbaseM, false));
            if b >= l {
                return self.err(
                    pos,
                    "full_factorial",
                    format!("vehicle `{}`: the largest cg_to_rear_axle_m ({b}) must stay below the smallest wheelbase_m ({l})", veh.name),
                );
            }
        }
        Ok(())
    }

    fn analysis(
        &self,
        index: usize,
        raw: &Spanned<RawAnalysis>,
        design: &Design,
        vehicles: &[VehicleDef],
        maneuver: ManeuverKind,
        extended: bool,
    ) -> Result<AnalysisSpec> {
        let a = &raw.value;
        let other = a.kind.value.as_str();
        let Some(kind) = AnalysisKind::ALL.into_iter().find(|k| k.name() == other) else {
            let all = AnalysisKind::ALL.map(AnalysisKind::name);
            let near = latdyn_core::nearest(other, all).unwrap_or("simple");
            return self.err(
                Pos::of(&a.kind),
                "kind",
                format!("`{other}` is not one of {} (did you mean `{near}`?)", all.join(", ")),
            );
        };
        let name = a.name.as_ref().map_or_else(|| format!("{}-{}", a.kind.value, index + 1), |n| n.value.clone());
        // a handling metric is a response where the study writes its column
        let handling_problem = |n: &str, m: latdyn_model::HandlingMetric| {
            let kinds: Vec<&str> = m.kinds().iter().map(|k| k.name()).collect();
            if !m.kinds().contains(&maneuver) {
                Some(format!(
                    "`{n}` is a metric of {}, not of this study's maneuver {}",
                    kinds.join(", "),
                    maneuver.name()
                ))
            } else if !extended {
                Some(format!(
                    "`{n}` is written only by a study with a maneuver block: add `maneuver: {{kind: {}}}`",
                    maneuver.name()
                ))
            } else {
                None
            }
        };
        let responses = match &a.responses {
            Some(r) => r
                .value
                .iter()
                .map(|n| {
                    let response = parse_response(n).map_err(|m| self.src.error(Pos::of(r), "responses", m))?;
                    match response {
                        Response::Handling(m) => match handling_problem(n, m) {
                            Some(msg) => Err(self.src.error(Pos::of(r), "responses", msg)),
                            None => Ok(response),
                        },
                        _ => Ok(response),
                    }
                })
                .collect::<Result<Vec<_>>>()?,
            // a maneuver other than the step has no step-response data: its own metrics instead
            None if extended && maneuver != ManeuverKind::StepSteer => {
                maneuver.metrics().iter().map(|m| Response::Handling(*m)).collect()
            }
            None => Response::ALL.to_vec(),
        };
        let params = |field: &Option<Spanned<Vec<String>>>, key: &str| -> Result<Vec<Param>> {
            let Some(list) = field else { return Ok(Vec::new()) };
            list.value
                .iter()
                .map(|n| {
                    Param::parse(n).ok_or_else(|| {
                        self.src.error(
                            Pos::of(list),
                            key,
                            format!("`{n}` is not a parameter (did you mean `{}`?)", Param::nearest(n).name()),
                        )
                    })
                })
                .collect()
        };
        let semi_log = params(&a.semi_log, "semi_log")?;
        let mut terms = params(&a.terms, "terms")?;
        let pos = Pos::of(raw);
        let varied: Vec<Param> = design.varied();
        let sensitivity_keys = [
            ("resamples", a.resamples.as_ref().map(Pos::of)),
            ("confidence", a.confidence.as_ref().map(Pos::of)),
            ("seed", a.seed.as_ref().map(Pos::of)),
            ("drop_incomplete", a.drop_incomplete.as_ref().map(Pos::of)),
        ];
        if !kind.is_sensitivity() {
            if let Some((key, Some(at))) = sensitivity_keys.iter().find(|(_, p)| p.is_some()) {
                return self.err(*at, key, format!("`{key}` belongs to `sobol` and `morris` analyses"));
            }
        }
        match kind {
            AnalysisKind::Simple => {
                if !matches!(design, Design::OneAtATime(_)) {
                    return self.err(pos, "kind", "a `simple` analysis needs a one_at_a_time design");
                }
                if a.terms.is_some() || a.interactions.is_some() {
                    return self.err(pos, "terms", "`terms` and `interactions` belong to `multiple` analyses");
                }
                if let Some(p) = semi_log.iter().find(|p| !varied.contains(p)) {
                    return self.err(
                        Pos::of(a.semi_log.as_ref().unwrap()),
                        "semi_log",
                        format!("`{}` is not varied in this design (varied: {})", p.name(), names(&varied)),
                    );
                }
            }
            AnalysisKind::Multiple => {
                if terms.is_empty() {
                    return self.err(pos, "terms", "a `multiple` analysis needs `terms: [...]`");
                }
                if a.semi_log.is_some() {
                    return self.err(pos, "semi_log", "`semi_log` belongs to `simple` analyses");
                }
                let mut sorted = terms.clone();
                sorted.sort();
                sorted.dedup();
                if sorted.len() != terms.len() {
                    return self.err(Pos::of(a.terms.as_ref().unwrap()), "terms", "a term is named twice");
                }
            }
            AnalysisKind::Quadratic => {
                if a.semi_log.is_some() || a.interactions.is_some() {
                    return self.err(
                        pos,
                        "interactions",
                        "a `quadratic` analysis always has every pairwise product and square; `semi_log` and `interactions` do not apply",
                    );
                }
                if terms.is_empty() {
                    terms = varied.clone();
                }
                if terms.len() < 2 {
                    return self.err(
                        pos,
                        "terms",
                        "a `quadratic` analysis needs at least 2 parameters (`terms`, or a design that varies them)",
                    );
                }
                let mut sorted = terms.clone();
                sorted.sort();
                sorted.dedup();
                if sorted.len() != terms.len() {
                    return self.err(Pos::of(a.terms.as_ref().unwrap()), "terms", "a term is named twice");
                }
            }
            AnalysisKind::Sobol | AnalysisKind::Morris => {
                let wanted = if kind == AnalysisKind::Sobol { "sobol" } else { "morris" };
                if design.kind() != wanted {
                    return self.err(
                        Pos::of(&a.kind),
                        "kind",
                        format!("a `{wanted}` analysis needs a `{wanted}` design (this one is `{}`): its estimators rely on the design's layout", design.kind()),
                    );
                }
                let extra = [
                    ("terms", a.terms.as_ref().map(Pos::of)),
                    ("semi_log", a.semi_log.as_ref().map(Pos::of)),
                    ("interactions", a.interactions.as_ref().map(Pos::of)),
                    ("at_nominal", a.at_nominal.as_ref().map(Pos::of)),
                ];
                if let Some((key, Some(at))) = extra.iter().find(|(_, p)| p.is_some()) {
                    return self.err(
                        *at,
                        key,
                        format!("`{key}` does not apply to a `{wanted}` analysis (it uses every factor of the design)"),
                    );
                }
                terms = varied.clone();
            }
            AnalysisKind::FrequencyResponse => {
                if maneuver != ManeuverKind::SineSteer {
                    return self.err(
                        Pos::of(&a.kind),
                        "kind",
                        format!("`yaw_rate_gain` is a metric of sine_steer, not of this study's maneuver {}: a `frequency_response` analysis needs `maneuver: {{kind: sine_steer}}`", maneuver.name()),
                    );
                }
                if !varied.contains(&Param::FrequencyHz) {
                    return self.err(
                        Pos::of(&a.kind),
                        "kind",
                        "a `frequency_response` analysis needs a design that varies frequency_hz",
                    );
                }
                terms = varied.iter().copied().filter(|p| *p != Param::FrequencyHz).collect();
            }
        }
        let interactions = match a.interactions.as_ref().map(|s| s.value.as_str()) {
            None | Some("none") => Interactions::None,
            Some("pairwise") => Interactions::Pairwise,
            Some(other) => {
                return self.err(
                    Pos::of(a.interactions.as_ref().unwrap()),
                    "interactions",
                    format!("`{other}` is not one of none, pairwise"),
                );
            }
        };
        let vehicle_names: Vec<String> = match &a.vehicles {
            Some(v) => {
                for n in &v.value {
                    if !vehicles.iter().any(|x| &x.name == n) {
                        let near = latdyn_core::nearest(n, vehicles.iter().map(|x| x.name.as_str())).unwrap_or("");
                        return self.err(
                            Pos::of(v),
                            "vehicles",
                            format!("`{n}` is not a vehicle of this study (did you mean `{near}`?)"),
                        );
                    }
                }
                v.value.clone()
            }
            None => vehicles.iter().map(|v| v.name.clone()).collect(),
        };
        let include_status = match &a.include_status {
            Some(s) => s
                .value
                .iter()
                .map(|n| RunStatus::from_name(n).map_err(|m| self.src.error(Pos::of(s), "include_status", m)))
                .collect::<Result<Vec<_>>>()?,
            None => vec![RunStatus::Ok],
        };
        let at_nominal = params(&a.at_nominal, "at_nominal")?;
        if let Some(p) = at_nominal.iter().find(|p| !varied.contains(p)) {
            return self.err(
                Pos::of(a.at_nominal.as_ref().unwrap()),
                "at_nominal",
                format!("`{}` is not varied in this design (varied: {})", p.name(), names(&varied)),
            );
        }
        let missing_as = match &a.missing_as {
            Some(m) if !m.value.is_finite() => {
                return self.err(Pos::of(m), "missing_as", "`missing_as` must be a finite number")
            }
            Some(m) => Some(m.value),
            None => None,
        };
        let mut bootstrap = BootstrapSpec::default();
        if let Some(r) = &a.resamples {
            if !(2..=1_000_000).contains(&r.value) {
                return self.err(
                    Pos::of(r),
                    "resamples",
                    format!("resamples = {} must be between 2 and 1000000", r.value),
                );
            }
            bootstrap.resamples = r.value as usize;
        }
        if let Some(c) = &a.confidence {
            if !(c.value > 0.0 && c.value < 1.0) {
                return self.err(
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
        Ok(AnalysisSpec {
            bootstrap,
            drop_incomplete: a.drop_incomplete.as_ref().is_some_and(|d| d.value),
            name,
            kind,
            responses,
            semi_log,
            terms,
            interactions,
            vehicles: vehicle_names,
            include_status,
            at_nominal,
            missing_as,
        })
    }
}

// ---------------------------------------------------------------- canonical form

/// Serializes a slice of pairs as a YAML mapping, in order.
struct MapOf<'a, K, V>(&'a [(K, V)]);

impl<K: Serialize, V: Serialize> Serialize for MapOf<'_, K, V> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

#[derive(Serialize)]
struct CanonicalAxis {
    #[serde(skip_serializing_if = "Option::is_none")]
    span_pct: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    steps: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    levels: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    hold_track: bool,
}

#[derive(Serialize)]
struct CanonicalAnalysis<'a> {
    kind: AnalysisKind,
    name: &'a str,
    responses: Vec<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    semi_log: Option<&'a [Param]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    terms: Option<&'a [Param]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    interactions: Option<Interactions>,
    vehicles: &'a [String],
    include_status: &'a [RunStatus],
    #[serde(skip_serializing_if = "<[Param]>::is_empty")]
    at_nominal: &'a [Param],
    #[serde(skip_serializing_if = "Option::is_none")]
    missing_as: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    resamples: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    confidence: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    seed: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    drop_incomplete: Option<bool>,
}

/// A sampled design in its study-file form, every default filled in.
fn canonical_sampled(d: &Sampled) -> serde_json::Value {
    use serde_json::json;
    let mut factors = serde_json::Map::new();
    for f in &d.factors {
        let range = match f.range {
            FactorRange::SpanPct(s) => json!({ "span_pct": s }),
            FactorRange::MinMax { min, max } => json!({ "min": min, "max": max }),
        };
        factors.insert(f.param.name().to_string(), range);
    }
    let mut m = match d.method {
        Method::Sobol { n, second_order, scramble, seed } => {
            json!({ "n": n, "second_order": second_order, "scramble": scramble, "seed": seed })
        }
        Method::Morris { trajectories, levels, optimised_from, seed } => {
            let mut m = json!({ "trajectories": trajectories, "levels": levels, "seed": seed });
            if let Some(c) = optimised_from {
                m["optimised_from"] = json!(c);
            }
            m
        }
        Method::LatinHypercube { n, maximin, seed } => json!({ "n": n, "maximin": maximin, "seed": seed }),
        Method::CentralComposite { alpha, center_points } => {
            json!({ "alpha": alpha_name(alpha), "center_points": [center_points.0, center_points.1] })
        }
        Method::BoxBehnken { center_points } => match center_points {
            Some(c) => json!({ "center_points": c }),
            None => json!({}),
        },
    };
    m["factors"] = serde_json::Value::Object(factors);
    m
}

impl Study {
    /// The resolved study as a study file: every default filled in, every name canonical.
    /// Parsing it gives this study back.
    pub fn canonical_yaml(&self) -> String {
        #[derive(Serialize)]
        struct Doc<'a> {
            name: &'a str,
            #[serde(skip_serializing_if = "Option::is_none")]
            description: &'a Option<String>,
            vehicle: Vec<MapOf<'a, &'static str, serde_json::Value>>,
            model: &'a ModelConfig,
            #[serde(skip_serializing_if = "Option::is_none")]
            maneuver: Option<MapOf<'a, &'static str, serde_json::Value>>,
            design: MapOf<'a, &'static str, serde_json::Value>,
            analysis: Vec<CanonicalAnalysis<'a>>,
            max_runs: u64,
        }
        let vehicles: Vec<Vec<(&'static str, serde_json::Value)>> = self
            .vehicles
            .iter()
            .map(|v| {
                let mut e = vec![("preset", v.preset.name().into()), ("name", v.name.clone().into())];
                let params: &[Param] = if self.extended { &Param::ALL } else { &Param::CORE };
                e.extend(params.iter().map(|p| (p.name(), serde_json::json!(v.nominal.get(*p)))));
                e
            })
            .collect();
        let mut maneuver: Vec<(&'static str, serde_json::Value)> = Vec::new();
        if self.extended {
            maneuver.push(("kind", self.maneuver.kind.name().into()));
            if let Some(t) = &self.table_path {
                maneuver.push(("table", t.clone().into()));
            }
            if self.auto_duration {
                maneuver.push(("duration_s", "auto".into()));
            }
            if self.maneuver.amplitude_from_sis {
                maneuver.push(("steer_deg", "sis".into()));
            }
        }
        let axes = |a: &[Axis]| {
            let mut m = serde_json::Map::new();
            for x in a {
                let axis = match &x.levels {
                    Levels::Span { span_pct, steps } => CanonicalAxis {
                        span_pct: Some(*span_pct),
                        steps: Some(*steps),
                        levels: None,
                        hold_track: x.hold_track,
                    },
                    Levels::Values(v) => {
                        CanonicalAxis { span_pct: None, steps: None, levels: Some(v.clone()), hold_track: x.hold_track }
                    }
                };
                m.insert(x.param.name().to_string(), serde_json::to_value(axis).expect("an axis serializes"));
            }
            serde_json::Value::Object(m)
        };
        let design = match &self.design {
            Design::OneAtATime(a) => vec![("one_at_a_time", axes(a))],
            Design::FullFactorial(a) => vec![("full_factorial", axes(a))],
            Design::List(points) => vec![(
                "list",
                serde_json::Value::Array(
                    points
                        .iter()
                        .map(|pt| {
                            serde_json::Value::Object(
                                pt.iter().map(|(p, x)| (p.name().to_string(), serde_json::json!(x))).collect(),
                            )
                        })
                        .collect(),
                ),
            )],
            Design::Sampled(d) => vec![(d.method.kind(), canonical_sampled(d))],
        };
        let analysis = self
            .analysis
            .iter()
            .map(|a| CanonicalAnalysis {
                kind: a.kind,
                name: &a.name,
                responses: a.responses.iter().map(|r| r.name()).collect(),
                semi_log: (a.kind == AnalysisKind::Simple).then_some(&a.semi_log[..]),
                terms: matches!(a.kind, AnalysisKind::Multiple | AnalysisKind::Quadratic).then_some(&a.terms[..]),
                interactions: (a.kind == AnalysisKind::Multiple).then_some(a.interactions),
                vehicles: &a.vehicles,
                include_status: &a.include_status,
                at_nominal: &a.at_nominal,
                missing_as: a.missing_as,
                resamples: a.kind.is_sensitivity().then_some(a.bootstrap.resamples),
                confidence: a.kind.is_sensitivity().then_some(a.bootstrap.confidence),
                seed: a.kind.is_sensitivity().then_some(a.bootstrap.seed),
                drop_incomplete: a.kind.is_sensitivity().then_some(a.drop_incomplete),
            })
            .collect();
        let doc = Doc {
            name: &self.name,
            description: &self.description,
            vehicle: vehicles.iter().map(|v| MapOf(v)).collect(),
            model: &self.model,
            maneuver: self.extended.then_some(MapOf(&maneuver)),
            design: MapOf(&design),
            analysis,
            max_runs: self.max_runs,
        };
        serde_saphyr::to_string(&doc).expect("a resolved study serializes")
    }

    /// SHA-256 of the canonical YAML, hex.
    pub fn sha256(&self) -> String {
        use sha2::{Digest, Sha256};
        let digest = Sha256::digest(self.canonical_yaml().as_bytes());
        digest.iter().map(|b| format!("{b:02x}")).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn a_grid_above_max_runs_is_refused_unless_raised() {
        let big = "name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 1000}\n    iz: {span_pct: 50, steps: 1000}\n    sf: {span_pct: 50, steps: 1000}\n";
        let e = parse(Path::new("t.yaml"), big).unwrap_err().to_string();
        assert!(e.contains("1000000000 runs, more than max_runs = 10000000"), "{e}");
        let raised = format!("{big}max_runs: 1000000000\n");
        assert!(parse(Path::new("t.yaml"), &raised).is_ok());
    }
}
