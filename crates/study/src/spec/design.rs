//! The design: grid axes (one at a time, full factorial), explicit points, or a sampled design;
//! its runs per vehicle; and its resolution from the `design:` block.

use super::raw::{first_given, param, Entries, GridKind, RawAxis, RawDesign};
use super::sampled::SampledResolver;
use super::vehicle::{blame, check_b_below_wheelbase, problem_of, VehicleDef};
use crate::designs::{Built, Sampled, SampledKind};
use crate::yaml::{Pos, Source};
use latdyn_core::{Named, Result};
use latdyn_model::{Param, Params};
use serde_saphyr::Spanned;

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
    /// The design's key in a study file.
    pub fn kind(&self) -> &'static str {
        match self {
            Design::OneAtATime(_) => GridKind::OneAtATime.name(),
            Design::FullFactorial(_) => GridKind::FullFactorial.name(),
            Design::List(_) => GridKind::List.name(),
            Design::Sampled(s) => s.method.kind().name(),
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

    /// Runs of a vehicle with parameters `nominal` (saturating at u64::MAX); a sampled design's
    /// are the points `built` from it.
    pub fn runs(&self, nominal: &Params, built: Option<&Built>) -> u64 {
        match self {
            // the nominal run, then each axis's levels other than its nominal one
            Design::OneAtATime(axes) => {
                1 + axes
                    .iter()
                    .map(|a| a.count() as u64 - u64::from(a.nominal_level(nominal.get(a.param)).is_some()))
                    .sum::<u64>()
            }
            Design::FullFactorial(axes) => {
                axes.iter().map(|a| a.count() as u64).try_fold(1u64, |acc, n| acc.checked_mul(n)).unwrap_or(u64::MAX)
            }
            Design::List(points) => points.len() as u64,
            Design::Sampled(_) => built.map_or(0, Built::len),
        }
    }
}

/// Resolves the `design:` block for the study's vehicles.
pub(super) struct DesignResolver<'a> {
    pub src: &'a Source<'a>,
    pub vehicles: &'a [VehicleDef],
}

impl DesignResolver<'_> {
    /// The design, and a sampled design's points.
    pub(super) fn design(&self, raw: &Spanned<RawDesign>) -> Result<(Design, Option<Built>)> {
        let d = &raw.value;
        let (grids, kinds) = (<GridKind as Named>::ALL, <SampledKind as Named>::ALL);
        let count = grids.iter().filter(|g| d.has_grid(**g)).count()
            + kinds.iter().filter(|k| d.sampled(**k).is_some()).count();
        if count != 1 {
            let keys: Vec<String> = grids
                .iter()
                .map(|g| g.name())
                .chain(kinds.iter().map(|k| k.name()))
                .map(|k| format!("`{k}`"))
                .collect();
            let (last, first) = keys.split_last().expect("there are design kinds");
            return self.src.fail(
                Pos::of(raw),
                "design",
                format!("give exactly one of {} or {last}", first.join(", ")),
            );
        }
        if let Some((kind, s)) = kinds.iter().find_map(|k| d.sampled(*k).map(|s| (*k, s))) {
            let (sampled, built) = SampledResolver { src: self.src, vehicles: self.vehicles, kind }.sampled(s)?;
            return Ok((Design::Sampled(sampled), Some(built)));
        }
        if let Some(m) = &d.one_at_a_time {
            return Ok((Design::OneAtATime(self.axes(m)?), None));
        }
        if let Some(m) = &d.full_factorial {
            let axes = self.axes(m)?;
            // b and l vary together: compare the extremes of their levels
            let extreme = |veh: &VehicleDef, param: Param, max: bool| {
                let nominal = veh.nominal.get(param);
                match axes.iter().find(|a| a.param == param) {
                    Some(a) => (0..a.count()).map(|i| a.value(i, nominal)).fold(
                        if max { f64::MIN } else { f64::MAX },
                        |acc, x| if max { acc.max(x) } else { acc.min(x) },
                    ),
                    None => nominal,
                }
            };
            // the message points at the first of the two axes
            let first = m
                .value
                .0
                .iter()
                .find(|(k, _)| matches!(Param::parse(&k.value), Some(Param::CgToRearAxleM | Param::WheelbaseM)));
            let (pos, key) =
                first.map_or((Pos::of(m), GridKind::FullFactorial.name()), |(k, _)| (Pos::of(k), k.value.as_str()));
            check_b_below_wheelbase(self.src, pos, key, self.vehicles, extreme)?;
            return Ok((Design::FullFactorial(axes), None));
        }
        let list = d.list.as_ref().expect("one design is given");
        Ok((Design::List(self.list(list)?), None))
    }

    fn axes(&self, map: &Spanned<Entries<RawAxis>>) -> Result<Vec<Axis>> {
        let mut axes: Vec<Axis> = Vec::new();
        for (k, v) in &map.value.0 {
            let param = param(self.src, k)?;
            if axes.iter().any(|a| a.param == param) {
                return self.src.fail(Pos::of(k), &k.value, format!("`{}` is varied twice", param.name()));
            }
            let pos = Pos::of(v);
            let levels = self.levels(&k.value, v)?;
            let hold_track = v.value.hold_track.as_ref().is_some_and(|h| h.value);
            if hold_track && param != Param::CgHeightM {
                let at = v.value.hold_track.as_ref().map_or(pos, Pos::of);
                return self.src.fail(
                    at,
                    "hold_track",
                    format!("`hold_track` applies to cg_height_m only, not {}", param.name()),
                );
            }
            if hold_track && axes.iter().any(|a| a.param == Param::StabilityFactor)
                || param == Param::StabilityFactor && axes.iter().any(|a| a.hold_track)
            {
                return self.src.fail(
                    pos,
                    &k.value,
                    "cg_height_m with `hold_track` already sets stability_factor: vary one of them",
                );
            }
            let axis = Axis { param, levels, hold_track };
            for veh in self.vehicles {
                for i in 0..axis.count() {
                    let mut p = veh.nominal;
                    axis.apply(&mut p, i, &veh.nominal);
                    if let Some(msg) = problem_of(&p, param) {
                        return self.src.fail(pos, &k.value, format!("vehicle `{}`, level {}: {msg}", veh.name, i + 1));
                    }
                }
            }
            axes.push(axis);
        }
        if axes.is_empty() {
            return self.src.fail(Pos::of(map), "design", "name at least one parameter to vary");
        }
        Ok(axes)
    }

    /// An axis's levels: `span_pct` and `steps`, or a list of values.
    fn levels(&self, key: &str, v: &Spanned<RawAxis>) -> Result<Levels> {
        match (&v.value.span_pct, &v.value.steps, &v.value.levels) {
            (None, None, Some(levels)) => {
                if levels.value.is_empty() || levels.value.iter().any(|x| !x.is_finite()) {
                    return self.src.fail(Pos::of(levels), key, "`levels` must be a non-empty list of finite numbers");
                }
                Ok(Levels::Values(levels.value.clone()))
            }
            (Some(span), Some(steps), None) => {
                if !(span.value.is_finite() && span.value >= 0.0 && span.value < 100.0) {
                    return self.src.fail(
                        Pos::of(span),
                        "span_pct",
                        format!("span_pct = {} must be at least 0 and below 100 (%)", span.value),
                    );
                }
                if !(1..=1_000_000).contains(&steps.value) {
                    return self.src.fail(
                        Pos::of(steps),
                        "steps",
                        format!("steps = {} must be between 1 and 1000000", steps.value),
                    );
                }
                Ok(Levels::Span { span_pct: span.value, steps: steps.value as u32 })
            }
            _ => self.src.fail(
                Pos::of(v),
                key,
                "give either `span_pct` and `steps`, or `levels` (a list of absolute values)",
            ),
        }
    }

    /// Explicit points, each checked on every vehicle.
    fn list(&self, list: &Spanned<Vec<Spanned<Entries<f64>>>>) -> Result<Vec<Vec<(Param, f64)>>> {
        if list.value.is_empty() {
            return self.src.fail(Pos::of(list), "list", "the list has no points");
        }
        let mut points = Vec::new();
        for point in &list.value {
            let mut values: Vec<(Param, f64)> = Vec::new();
            for (k, v) in &point.value.0 {
                let p = param(self.src, k)?;
                if values.iter().any(|(q, _)| *q == p) {
                    return self.src.fail(Pos::of(k), &k.value, format!("`{}` is given twice in this point", p.name()));
                }
                values.push((p, v.value));
            }
            for veh in self.vehicles {
                let mut params = veh.nominal;
                for (p, x) in &values {
                    params.set(*p, *x);
                }
                if let Some((q, msg)) = params.problems().into_iter().next() {
                    // the point's own value that takes part, else the point
                    let (key, pos) =
                        first_given(&point.value.0, &blame(&params, q, None)).unwrap_or((q, Pos::of(point)));
                    return self.src.fail(pos, key.name(), format!("vehicle `{}`: {msg}", veh.name));
                }
            }
            points.push(values);
        }
        Ok(points)
    }
}
