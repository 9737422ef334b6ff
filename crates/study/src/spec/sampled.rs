//! A sampled design's block (`sobol:`, `morris:`, …): its kind's settings, its factor ranges, and
//! the check that every vehicle stays valid at the ends of every range.

use super::raw::{param, Entries, RawCenter, RawFactor, RawSampled};
use super::vehicle::{check_b_below_wheelbase, problem_of, VehicleDef};
use crate::designs::{alpha_from_name, alpha_names, Built, Factor, FactorRange, Method, Sampled, SampledKind};
use crate::yaml::{Pos, Source};
use latdyn_core::Named;
use latdyn_core::Result;
use latdyn_model::Param;
use serde_saphyr::Spanned;

/// Resolves the block of one sampled design kind for the study's vehicles.
pub(super) struct SampledResolver<'a> {
    pub src: &'a Source<'a>,
    pub vehicles: &'a [VehicleDef],
    pub kind: SampledKind,
}

impl SampledResolver<'_> {
    /// The design and its points.
    pub(super) fn sampled(&self, raw: &Spanned<RawSampled>) -> Result<(Sampled, Built)> {
        let (r, kind) = (&raw.value, self.kind);
        let outer = Pos::of(raw);
        let allowed = kind.settings();
        let present = r.settings();
        if let Some((key, Some(pos))) = present.iter().find(|(k, p)| p.is_some() && !allowed.contains(k)) {
            return self.src.fail(
                *pos,
                *key,
                format!(
                    "`{key}` is not a setting of a `{kind}` design (its settings: factors, {})",
                    allowed.join(", ")
                ),
            );
        }
        let factors = self.factors(outer, r.factors.as_ref())?;
        let design = Sampled { method: self.method(outer, r)?, factors };
        let built = design.build().map_err(|e| {
            let pos = r.factors.as_ref().map_or(outer, Pos::of);
            self.src.error(pos, "factors", format!("a `{kind}` design {e}"))
        })?;
        self.check_ranges(r, &design, &built)?;
        Ok((design, built))
    }

    /// A whole-number setting `key` of at least `min`, or its `default`.
    fn count(&self, outer: Pos, v: &Option<Spanned<i64>>, key: &str, min: i64, default: Option<i64>) -> Result<usize> {
        match (v, default) {
            (Some(x), _) if x.value < min || x.value > 100_000_000 => {
                self.src.fail(Pos::of(x), key, format!("{key} = {} must be between {min} and 100000000", x.value))
            }
            (Some(x), _) => Ok(x.value as usize),
            (None, Some(d)) => Ok(d as usize),
            (None, None) => self.src.fail(outer, key, format!("a `{}` design needs `{key}`", self.kind)),
        }
    }

    /// The kind's method with its settings, defaults filled in.
    fn method(&self, outer: Pos, r: &RawSampled) -> Result<Method> {
        let seed = r.seed.as_ref().map_or(0, |s| s.value);
        Ok(match self.kind {
            SampledKind::Sobol => {
                let n = self.count(outer, &r.n, "n", 1, None)? as u64;
                if !n.is_power_of_two() {
                    let below = 1u64 << (63 - n.leading_zeros());
                    return self.src.fail(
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
            SampledKind::Morris => {
                let trajectories = self.count(outer, &r.trajectories, "trajectories", 2, None)?;
                let levels = self.count(outer, &r.levels, "levels", 2, Some(4))?;
                if levels % 2 == 1 {
                    return self.src.fail(
                        Pos::of(r.levels.as_ref().expect("an odd count is given")),
                        "levels",
                        format!("levels = {levels} must be even: with an odd p the step p/(2(p−1)) does not sample the levels equally"),
                    );
                }
                let optimised_from = match &r.optimised_from {
                    Some(c) if c.value <= trajectories as i64 => {
                        return self.src.fail(
                            Pos::of(c),
                            "optimised_from",
                            format!("optimised_from = {} must exceed trajectories = {trajectories} (it is the number of candidates the most spread are chosen from)", c.value),
                        )
                    }
                    Some(_) => Some(self.count(outer, &r.optimised_from, "optimised_from", 3, None)?),
                    None => None,
                };
                Method::Morris { trajectories, levels, optimised_from, seed }
            }
            SampledKind::LatinHypercube => Method::LatinHypercube {
                n: self.count(outer, &r.n, "n", 2, None)?,
                maximin: r.maximin.as_ref().is_some_and(|b| b.value),
                seed,
            },
            SampledKind::CentralComposite => {
                let alpha = match &r.alpha {
                    None => latdyn_sensitivity::rsm::Alpha::Rotatable,
                    Some(a) => alpha_from_name(&a.value).ok_or_else(|| {
                        let names = alpha_names().collect::<Vec<_>>().join(", ");
                        self.src.error(Pos::of(a), "alpha", format!("`{}` is not one of {names}", a.value))
                    })?,
                };
                let center_points = match r.center_points.as_ref().map(|c| (&c.value, Pos::of(c))) {
                    None => (4, 4),
                    Some((RawCenter::One(n), _)) if *n >= 0 => (*n as usize, *n as usize),
                    Some((RawCenter::Two(v), _)) if v.len() == 2 && v.iter().all(|n| *n >= 0) => {
                        (v[0] as usize, v[1] as usize)
                    }
                    Some((_, pos)) => {
                        return self.src.fail(
                            pos,
                            "center_points",
                            "give a count (for both blocks) or [factorial, axial], counts ≥ 0",
                        )
                    }
                };
                Method::CentralComposite { alpha, center_points }
            }
            SampledKind::BoxBehnken => {
                let center_points = match r.center_points.as_ref().map(|c| (&c.value, Pos::of(c))) {
                    None => None,
                    Some((RawCenter::One(n), _)) if *n >= 0 => Some(*n as usize),
                    Some((_, pos)) => return self.src.fail(pos, "center_points", "give a count ≥ 0"),
                };
                Method::BoxBehnken { center_points }
            }
        })
    }

    /// The factors and their ranges, at least as many as the kind needs.
    fn factors(&self, outer: Pos, raw: Option<&Spanned<Entries<RawFactor>>>) -> Result<Vec<Factor>> {
        let kind = self.kind;
        let Some(map) = raw else {
            return self.src.fail(
                outer,
                "factors",
                format!("a `{kind}` design needs `factors:` with a range for each"),
            );
        };
        let mut out: Vec<Factor> = Vec::new();
        for (k, v) in &map.value.0 {
            let param = param(self.src, k)?;
            if out.iter().any(|f| f.param == param) {
                return self.src.fail(Pos::of(k), &k.value, format!("`{}` is sampled twice", param.name()));
            }
            let range = match (&v.value.span_pct, &v.value.min, &v.value.max) {
                (Some(s), None, None) => {
                    if !(s.value.is_finite() && s.value > 0.0 && s.value < 100.0) {
                        return self.src.fail(
                            Pos::of(s),
                            "span_pct",
                            format!("span_pct = {} must be above 0 and below 100 (%)", s.value),
                        );
                    }
                    FactorRange::SpanPct(s.value)
                }
                (None, Some(lo), Some(hi)) => {
                    if !(lo.value.is_finite() && hi.value.is_finite() && lo.value < hi.value) {
                        return self.src.fail(
                            Pos::of(lo),
                            &k.value,
                            format!("min = {} must be finite and below max = {}", lo.value, hi.value),
                        );
                    }
                    FactorRange::MinMax { min: lo.value, max: hi.value }
                }
                _ => {
                    return self.src.fail(
                        Pos::of(v),
                        &k.value,
                        format!("`{}` needs a range: either `span_pct`, or `min` and `max`", param.name()),
                    )
                }
            };
            out.push(Factor { param, range });
        }
        let (min, why) = kind.min_factors();
        if out.len() < min {
            return self.src.fail(
                Pos::of(map),
                "factors",
                format!("a `{kind}` design needs at least {min} factors, got {}{why}", out.len()),
            );
        }
        Ok(out)
    }

    /// Every vehicle stays valid at both ends of every factor's reach, and b below l throughout;
    /// a sampled duration or step must give whole steps at every point.
    fn check_ranges(&self, r: &RawSampled, design: &Sampled, built: &Built) -> Result<()> {
        let keys = &r.factors.as_ref().expect("factors are given").value.0;
        let key_of = |p: Param| keys.iter().find(|(k, _)| Param::parse(&k.value) == Some(p)).map(|(k, _)| k);
        for veh in self.vehicles {
            for (f, (k, _)) in design.factors.iter().zip(keys) {
                for (end, value) in ["lower", "upper"].into_iter().zip(built.reach(design, f, &veh.nominal)) {
                    let mut p = veh.nominal;
                    p.set(f.param, value);
                    if let Some(msg) = problem_of(&p, f.param) {
                        return self.src.fail(
                            Pos::of(k),
                            &k.value,
                            format!("vehicle `{}`, {end} end of the range: {msg}", veh.name),
                        );
                    }
                }
            }
            if let Some(k) = key_of(Param::DurationS).or_else(|| key_of(Param::StepS)) {
                for run in 0..built.len() {
                    let mut p = veh.nominal;
                    built.apply(design, run, &mut p, &veh.nominal);
                    if let Some(msg) = problem_of(&p, Param::StepS) {
                        return self.src.fail(
                            Pos::of(k),
                            &k.value,
                            format!("vehicle `{}`, run {}: {msg}", veh.name, run + 1),
                        );
                    }
                }
            }
            let extreme = |veh: &VehicleDef, param, max: bool| {
                design
                    .factors
                    .iter()
                    .find(|f| f.param == param)
                    .map_or(veh.nominal.get(param), |f| built.reach(design, f, &veh.nominal)[usize::from(max)])
            };
            let at = key_of(Param::CgToRearAxleM).or_else(|| key_of(Param::WheelbaseM));
            let (pos, key) = at.map_or((Pos::of(r.factors.as_ref().expect("factors are given")), "factors"), |k| {
                (Pos::of(k), k.value.as_str())
            });
            check_b_below_wheelbase(self.src, pos, key, std::slice::from_ref(veh), extreme)?;
        }
        Ok(())
    }
}
