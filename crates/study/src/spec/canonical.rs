//! The canonical form: the resolved study written back as a study file, every default filled in
//! and every name canonical. It is hashed into every manifest and Parquet footer, so its bytes
//! must not change.

use super::analysis::{AnalysisKind, Interactions};
use super::design::{Axis, Design, Levels};
use super::vehicle::{RELAXATION_FROM_FILES, RELAXATION_LENGTH};
use super::Study;
use crate::designs::{alpha_name, FactorRange, Method, Sampled};
use latdyn_core::Named;
use latdyn_model::{ModelConfig, Param, RunStatus};
use serde::Serialize;
use serde_json::{json, Value};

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
    #[serde(skip_serializing_if = "Option::is_none")]
    parameters: Option<&'a [Param]>,
}

/// Grid axes in their study-file form.
fn canonical_axes(a: &[Axis]) -> Value {
    let mut m = serde_json::Map::new();
    for x in a {
        let axis = match &x.levels {
            Levels::Span { span_pct, steps } => {
                CanonicalAxis { span_pct: Some(*span_pct), steps: Some(*steps), levels: None, hold_track: x.hold_track }
            }
            Levels::Values(v) => {
                CanonicalAxis { span_pct: None, steps: None, levels: Some(v.clone()), hold_track: x.hold_track }
            }
        };
        m.insert(x.param.name().to_string(), serde_json::to_value(axis).expect("an axis serializes"));
    }
    Value::Object(m)
}

/// A sampled design in its study-file form, every default filled in.
fn canonical_sampled(d: &Sampled) -> Value {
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
    m["factors"] = Value::Object(factors);
    m
}

/// The design in its study-file form: its key and value.
fn canonical_design(design: &Design) -> Vec<(&'static str, Value)> {
    let value = match design {
        Design::OneAtATime(a) | Design::FullFactorial(a) => canonical_axes(a),
        Design::List(points) => Value::Array(
            points
                .iter()
                .map(|pt| Value::Object(pt.iter().map(|(p, x)| (p.name().to_string(), json!(x))).collect()))
                .collect(),
        ),
        Design::Sampled(d) => canonical_sampled(d),
    };
    vec![(design.kind(), value)]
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
            vehicle: Vec<MapOf<'a, &'static str, Value>>,
            model: &'a ModelConfig,
            #[serde(skip_serializing_if = "Option::is_none")]
            maneuver: Option<MapOf<'a, &'static str, Value>>,
            design: MapOf<'a, &'static str, Value>,
            analysis: Vec<CanonicalAnalysis<'a>>,
            max_runs: u64,
        }
        let vehicles: Vec<Vec<(&'static str, Value)>> = self
            .vehicles
            .iter()
            .map(|v| {
                let mut e = vec![("preset", v.preset.name().into()), ("name", v.name.clone().into())];
                e.extend(self.param_columns().iter().map(|p| (p.name(), json!(v.nominal.get(*p)))));
                // property files by absolute path: the canonical study is read back from its outputs
                let t = v.nominal.tires;
                if t.any() {
                    let mut files = serde_json::Map::new();
                    for (axle, f) in [("front", t.front), ("rear", t.rear)] {
                        if let Some(f) = f {
                            files.insert(axle.into(), f.path.display().to_string().into());
                        }
                    }
                    if v.nominal.relaxation_from_file {
                        files.insert(RELAXATION_LENGTH.into(), RELAXATION_FROM_FILES.into());
                    }
                    e.push(("tire", Value::Object(files)));
                }
                if let Some(t) = v.nominal.steering_ratio_table {
                    e.push(("steering_ratio_table", t.path.display().to_string().into()));
                }
                e
            })
            .collect();
        let mut maneuver: Vec<(&'static str, Value)> = Vec::new();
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
            if self.maneuver.kind == latdyn_model::ManeuverKind::SteadyState {
                maneuver.push(("fixed", self.maneuver.fixed.name().into()));
            }
            if let Some(b) = self.maneuver.passing_speed {
                maneuver.push(("passing_speed_from_mps", b.from_mps.into()));
                maneuver.push(("passing_speed_to_mps", b.to_mps.into()));
                maneuver.push(("passing_speed_resolution_mps", b.resolution_mps.into()));
            }
        }
        let design = canonical_design(&self.design);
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
                parameters: (a.kind == AnalysisKind::Derivatives).then_some(&a.parameters[..]),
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
    use crate::parse;
    use std::path::Path;

    #[test]
    fn every_sampled_kind_writes_its_canonical_block_under_its_key_and_reads_back() {
        let factors = "    factors: {m: {span_pct: 20}, iz: {span_pct: 20}, sf: {min: 1.2, max: 1.6}}\n";
        let settings = [
            ("sobol", "    n: 8\n"),
            ("morris", "    trajectories: 4\n"),
            ("latin_hypercube", "    n: 10\n"),
            ("central_composite", "    alpha: face_centered\n"),
            ("box_behnken", ""),
        ];
        assert_eq!(settings.len(), <crate::designs::SampledKind as latdyn_core::Named>::ALL.len());
        for (key, setting) in settings {
            let yaml = format!("name: t\nvehicle: medium\ndesign:\n  {key}:\n{setting}{factors}");
            let s = parse(Path::new("t.yaml"), &yaml).unwrap();
            assert_eq!(s.design.kind(), key);
            assert!(s.canonical_yaml().contains(&format!("design:\n  {key}:\n")), "{}", s.canonical_yaml());
            assert_eq!(parse(Path::new("c.yaml"), &s.canonical_yaml()).unwrap(), s);
        }
    }
}
