//! The `maneuver:` block: the steer input's kind, its steer table, the parameters it sets on every
//! vehicle, and its checks at every level of the design.

use super::design::Design;
use super::raw::{first_given, param, Entries, RawDesign, Scalar};
use super::vehicle::{blame, VehicleDef, Written};
use crate::designs::Built;
use crate::yaml::{Pos, Source};
use latdyn_core::{Named, Result};
use latdyn_model::{Maneuver, ManeuverKind, Param, Params, PathTable, SpeedBracket, SteadyFixed, SteerTable};
use serde_saphyr::Spanned;
use std::path::Path;
use std::sync::Arc;

/// The `maneuver:` block as written, its names resolved.
#[derive(Debug, Default)]
pub(super) struct ManeuverBlock {
    /// The parameters it sets on every vehicle, with the positions of their values.
    pub params: Vec<(Param, f64, Pos)>,
    /// The `kind` given, if any, with its position.
    pub kind: Option<(ManeuverKind, Pos)>,
    /// Where the block starts, if given.
    pub pos: Option<Pos>,
    /// The `table:` as written, with its position.
    pub table: Option<(String, Pos)>,
    pub steer_table: Option<Arc<SteerTable>>,
    /// A `path_following` maneuver's path, read from its `table:`.
    pub path: Option<Arc<PathTable>>,
    /// `passing_speed_from_mps`, `_to_mps`, `_resolution_mps` as written, with their positions.
    pub passing_speed: [Option<(f64, Pos)>; 3],
    /// `duration_s: auto` is given.
    pub auto_duration: bool,
    /// `steer_deg: sis` is given.
    pub amplitude_from_sis: bool,
    /// The `fixed:` of a steady state as written, with its position.
    pub fixed: Option<(SteadyFixed, Pos)>,
}

impl ManeuverBlock {
    /// The maneuver kind (step steer unless named) and where messages about it point.
    pub(super) fn kind(&self) -> (ManeuverKind, Pos) {
        self.kind.unwrap_or((ManeuverKind::StepSteer, self.pos.unwrap_or_default()))
    }

    /// The passing-speed bracket, where from and to are given (resolution 0.1 m/s unless given).
    fn bracket(&self) -> Option<SpeedBracket> {
        let [from, to, resolution] = self.passing_speed.map(|v| v.map(|(x, _)| x));
        Some(SpeedBracket {
            from_mps: from?,
            to_mps: to?,
            resolution_mps: resolution.unwrap_or(DEFAULT_PASSING_SPEED_RESOLUTION_MPS),
        })
    }
}

/// The maneuver keys of the passing-speed bisection, in [`ManeuverBlock::passing_speed`]'s order.
const PASSING_SPEED_KEYS: [&str; 3] =
    ["passing_speed_from_mps", "passing_speed_to_mps", "passing_speed_resolution_mps"];
/// The bisection's resolution where the study gives none, m/s.
const DEFAULT_PASSING_SPEED_RESOLUTION_MPS: f64 = 0.1;

/// The maneuver of a study with its vehicles: the steer input of every run.
#[derive(Debug)]
pub(super) struct Settled {
    pub maneuver: Maneuver,
    /// Each run's duration is the maneuver's default for its parameters.
    pub auto_duration: bool,
}

/// Resolves the `maneuver:` block and checks the maneuver on the vehicles and the design.
pub(super) struct ManeuverResolver<'a> {
    pub src: &'a Source<'a>,
}

impl ManeuverResolver<'_> {
    /// Reads the block: its kind, steer table, parameters and the words `auto` and `sis`.
    pub(super) fn block(&self, raw: Option<&Spanned<Entries<Scalar>>>) -> Result<ManeuverBlock> {
        let mut block = ManeuverBlock { pos: raw.map(Pos::of), ..ManeuverBlock::default() };
        for (k, v) in raw.map(|m| &m.value.0[..]).unwrap_or_default() {
            match (k.value.as_str(), &v.value) {
                ("kind", Scalar::Str(name)) => {
                    let kind =
                        <ManeuverKind as Named>::from_name(name).map_err(|m| self.src.error(Pos::of(v), "kind", m))?;
                    block.kind = Some((kind, Pos::of(v)));
                    continue;
                }
                ("table", Scalar::Str(path)) => {
                    block.table = Some((path.clone(), Pos::of(v)));
                    continue;
                }
                ("fixed", Scalar::Str(name)) => {
                    let fixed =
                        <SteadyFixed as Named>::from_name(name).map_err(|m| self.src.error(Pos::of(v), "fixed", m))?;
                    block.fixed = Some((fixed, Pos::of(v)));
                    continue;
                }
                (key @ ("passing_speed_from_mps" | "passing_speed_to_mps" | "passing_speed_resolution_mps"), value) => {
                    let Scalar::Num(x) = value else {
                        return self.src.fail(Pos::of(v), key, "expected a speed in m/s");
                    };
                    let slot = PASSING_SPEED_KEYS.iter().position(|k| k == &key).expect("one of the three");
                    block.passing_speed[slot] = Some((*x, Pos::of(v)));
                    continue;
                }
                ("kind" | "table" | "fixed", Scalar::Num(n)) => {
                    return self.src.fail(Pos::of(v), &k.value, format!("expected a name, found {n}"));
                }
                _ => {}
            }
            let p = param(self.src, k)?;
            if p.is_vehicle() {
                return self.src.fail(
                    Pos::of(k),
                    &k.value,
                    format!("`{}` describes the vehicle: set it under `vehicle`, not `maneuver`", p.name()),
                );
            }
            match &v.value {
                Scalar::Num(x) => block.params.push((p, *x, Pos::of(v))),
                Scalar::Str(word) if p == Param::DurationS && word == "auto" => block.auto_duration = true,
                Scalar::Str(word) if p == Param::SteerDeg && word == "sis" => block.amplitude_from_sis = true,
                Scalar::Str(word) => {
                    return self.src.fail(Pos::of(v), &k.value, format!("expected a number, found `{word}`"));
                }
                Scalar::Files(_) => return self.src.fail(Pos::of(v), &k.value, "expected a number, found a map"),
            }
        }
        let (kind, kind_pos) = block.kind();
        match (kind, &block.table) {
            (ManeuverKind::SteerTable, Some((path, pos))) => {
                let (t, d) = self.table(path, *pos, "steer table", "t_s, steer_deg")?;
                let table = SteerTable::new(t, d).map_err(|m| self.table_error(path, *pos, "steer table", m))?;
                block.steer_table = Some(Arc::new(table));
            }
            (ManeuverKind::PathFollowing, Some((path, pos))) => {
                let (x, y) = self.table(path, *pos, "path table", "x_m, y_m")?;
                let table = PathTable::new(x, y).map_err(|m| self.table_error(path, *pos, "path table", m))?;
                block.path = Some(Arc::new(table));
            }
            (ManeuverKind::SteerTable | ManeuverKind::PathFollowing, None) => {
                let columns = if kind == ManeuverKind::SteerTable { "t_s, steer_deg" } else { "x_m, y_m" };
                return self.src.fail(
                    kind_pos,
                    "table",
                    format!("a {} maneuver needs `table: FILE.csv` (columns {columns})", kind.name()),
                );
            }
            (_, Some((_, pos))) => {
                return self.src.fail(
                    *pos,
                    "table",
                    format!("`table` belongs to kinds steer_table and path_following, not {}", kind.name()),
                );
            }
            (_, None) => {}
        }
        self.passing_speed(&block, kind)?;
        if let (Some((_, pos)), false) = (block.fixed, kind == ManeuverKind::SteadyState) {
            return self.src.fail(pos, "fixed", format!("`fixed` belongs to kind steady_state, not {}", kind.name()));
        }
        Ok(block)
    }

    /// What a steady state holds: `fixed:` as written, else `radius_m` or `lateral_accel_mps2`
    /// where the study gives one, else `steer_deg`. Exactly one of the three may be given
    /// (`steer_deg` counts where the maneuver block or the design gives it: every vehicle has one).
    fn steady_fixed(
        &self,
        block: &ManeuverBlock,
        given: &impl Fn(Param) -> bool,
        explicit: &impl Fn(Param) -> bool,
    ) -> Result<SteadyFixed> {
        let (_, kind_pos) = block.kind();
        let in_block = |p: Param| block.params.iter().find(|m| m.0 == p).map(|m| m.2);
        let candidates = [Param::SteerDeg, Param::RadiusM, Param::LateralAccelMps2];
        let is_given = |p: Param| if p == Param::SteerDeg { explicit(p) } else { given(p) };
        let named: Vec<Param> = candidates.into_iter().filter(|&p| is_given(p)).collect();
        let fixed = match block.fixed {
            Some((f, _)) => f,
            None if named.contains(&Param::RadiusM) => SteadyFixed::Radius,
            None if named.contains(&Param::LateralAccelMps2) => SteadyFixed::LateralAccel,
            None => SteadyFixed::RoadWheelAngle,
        };
        if let Some(&other) = named.iter().find(|&&p| p != fixed.param()) {
            let (what, pos) = match block.fixed {
                Some((f, pos)) => (format!("`fixed: {}` holds {}", f.name(), fixed.param().name()), pos),
                None => (format!("it holds {}", fixed.param().name()), kind_pos),
            };
            return self.src.fail(
                in_block(other).unwrap_or(pos),
                other.name(),
                format!(
                    "a steady_state holds exactly one of steer_deg, radius_m and lateral_accel_mps2 besides the speed: {what}, so `{}` cannot be given too",
                    other.name()
                ),
            );
        }
        Ok(fixed)
    }

    /// Reads a two-column table (CSV with a header row, `columns` its names) relative to the study.
    fn table(&self, path: &str, pos: Pos, what: &str, columns: &str) -> Result<(Vec<f64>, Vec<f64>)> {
        let full = self.src.path.parent().unwrap_or(Path::new(".")).join(path);
        let text = std::fs::read_to_string(&full)
            .map_err(|e| self.src.error(pos, "table", format!("cannot read the {what} {}: {e}", full.display())))?;
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for (i, line) in text.lines().enumerate().skip(1) {
            if line.trim().is_empty() {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let num = |c: Option<&&str>| c.and_then(|x| x.parse::<f64>().ok());
            match (cells.len(), num(cells.first()), num(cells.get(1))) {
                (2, Some(x), Some(y)) => {
                    a.push(x);
                    b.push(y);
                }
                _ => {
                    return self.src.fail(
                        pos,
                        "table",
                        format!("{} line {}: expected two numbers `{columns}`, found `{line}`", full.display(), i + 1),
                    )
                }
            }
        }
        Ok((a, b))
    }

    /// A table's own check, failed, at the study's `table:`.
    fn table_error(&self, path: &str, pos: Pos, what: &str, message: String) -> latdyn_core::Error {
        let full = self.src.path.parent().unwrap_or(Path::new(".")).join(path);
        self.src.error(pos, "table", format!("{what} {}: {message}", full.display()))
    }

    /// The passing-speed bisection's keys: only on an ISO 3888 kind, from and to together, a
    /// bracket [`SpeedBracket::problem`] accepts.
    fn passing_speed(&self, block: &ManeuverBlock, kind: ManeuverKind) -> Result<()> {
        let given: Vec<_> =
            block.passing_speed.iter().zip(PASSING_SPEED_KEYS).filter_map(|(v, k)| Some((k, v.as_ref()?))).collect();
        let Some(&(key, &(_, pos))) = given.first() else { return Ok(()) };
        if kind.course().is_none() {
            return self.src.fail(
                pos,
                key,
                format!("`{key}` belongs to kinds iso3888_1 and iso3888_2, not {}", kind.name()),
            );
        }
        let (Some(_), Some(_)) = (block.passing_speed[0], block.passing_speed[1]) else {
            return self.src.fail(
                pos,
                key,
                "the passing-speed bisection needs both passing_speed_from_mps and passing_speed_to_mps",
            );
        };
        match block.bracket().and_then(|b| b.problem()) {
            Some(why) => self.src.fail(pos, key, why),
            None => Ok(()),
        }
    }

    /// The maneuver of every run: its defaults (duration, ramp rate) set on the vehicles where the
    /// study gives none (`given` says which parameters it gives anywhere), checked on each vehicle
    /// (`written` says where the study writes their parameters).
    pub(super) fn settle(
        &self,
        block: &ManeuverBlock,
        given: impl Fn(Param) -> bool,
        explicit: impl Fn(Param) -> bool,
        vehicles: &mut [VehicleDef],
        written: &Written,
    ) -> Result<Settled> {
        let (kind, kind_pos) = block.kind();
        let auto_duration = block.auto_duration || (kind != ManeuverKind::StepSteer && !given(Param::DurationS));
        let amplitude_from_sis =
            kind == ManeuverKind::SineWithDwell && (block.amplitude_from_sis || !given(Param::SteerDeg));
        let fixed = match kind {
            ManeuverKind::SteadyState => self.steady_fixed(block, &given, &explicit)?,
            _ => SteadyFixed::default(),
        };
        let maneuver = Maneuver {
            kind,
            table: block.steer_table.clone(),
            amplitude_from_sis,
            fixed,
            path: block.path.clone(),
            passing_speed: block.bracket(),
        };
        if kind == ManeuverKind::RampSteer && !given(Param::SteerRateDegps) {
            for v in vehicles.iter_mut() {
                v.nominal.steer_rate_degps = latdyn_model::DEFAULT_RAMP_RATE_DEGPS;
            }
        }
        let settled = Settled { maneuver, auto_duration };
        for (i, v) in vehicles.iter_mut().enumerate() {
            if let Some((p, msg)) = settled.first_problem(&mut v.nominal) {
                let (key, at) = written.culprit(i, &settled.blame(&v.nominal, p)).unwrap_or((p, kind_pos));
                return self.src.fail(at, key.name(), format!("vehicle `{}`: {msg}", v.name));
            }
        }
        Ok(settled)
    }

    /// The maneuver's own checks (frequency, dwell against the run, …) at every level of every
    /// axis, every list point and both ends of every sampled factor's range, each vehicle around
    /// its nominal.
    pub(super) fn check_levels(
        &self,
        settled: &Settled,
        design: &Design,
        built: Option<&Built>,
        vehicles: &[VehicleDef],
        raw: &Spanned<RawDesign>,
    ) -> Result<()> {
        let key_pos = |p: Param| {
            raw.value
                .axes()
                .find(|(k, _)| Param::parse(&k.value) == Some(p))
                .map_or_else(|| Pos::of(raw), |(k, _)| Pos::of(k))
        };
        let check = |mut params: Params, what: String, p: Param| -> Result<()> {
            match settled.first_problem(&mut params) {
                Some((_, msg)) => self.src.fail(key_pos(p), p.name(), format!("{what}: {msg}")),
                None => Ok(()),
            }
        };
        for veh in vehicles {
            for axis in design.axes() {
                for k in 0..axis.count() {
                    let mut params = veh.nominal;
                    axis.apply(&mut params, k, &veh.nominal);
                    check(params, format!("vehicle `{}`, level {}", veh.name, k + 1), axis.param)?;
                }
            }
            if let (Design::List(points), Some(raw_points)) = (design, &raw.value.list) {
                for (i, (pt, raw_pt)) in points.iter().zip(&raw_points.value).enumerate() {
                    let mut params = veh.nominal;
                    for (p, x) in pt {
                        params.set(*p, *x);
                    }
                    if let Some((q, msg)) = settled.first_problem(&mut params) {
                        // the point's own value that takes part, else the point
                        let blamed = settled.blame(&params, q);
                        let (key, at) = first_given(&raw_pt.value.0, &blamed).unwrap_or((q, Pos::of(raw_pt)));
                        return self.src.fail(
                            at,
                            key.name(),
                            format!("vehicle `{}`, point {}: {msg}", veh.name, i + 1),
                        );
                    }
                }
            }
            if let (Design::Sampled(sampled), Some(built)) = (design, built) {
                let keys = raw.value.sampled(sampled.method.kind()).and_then(|s| s.value.factors.as_ref());
                for (j, f) in sampled.factors.iter().enumerate() {
                    for (end, value) in ["lower", "upper"].into_iter().zip(built.reach(sampled, f, &veh.nominal)) {
                        let mut params = veh.nominal;
                        params.set(f.param, value);
                        if let Some((_, msg)) = settled.first_problem(&mut params) {
                            let at =
                                keys.and_then(|k| k.value.0.get(j)).map_or_else(|| Pos::of(raw), |(k, _)| Pos::of(k));
                            return self.src.fail(
                                at,
                                f.param.name(),
                                format!("vehicle `{}`, {end} end of the range: {msg}", veh.name),
                            );
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

impl Settled {
    /// Sets the maneuver's default duration on `params` where the study gives none, then says
    /// the run's first problem under the maneuver, or with that duration.
    fn first_problem(&self, params: &mut Params) -> Option<(Param, String)> {
        let mut derived = Vec::new();
        if self.auto_duration {
            if let Some(d) = self.maneuver.default_duration_s(params) {
                params.duration_s = d;
                // the default is whole steps, but of at most so many
                derived = params
                    .problems()
                    .into_iter()
                    .filter(|(p, _)| *p == Param::StepS)
                    .map(|(p, msg)| (p, format!("the maneuver's default duration: {msg}")))
                    .collect();
            }
        }
        self.maneuver.problems(params).into_iter().chain(derived).next()
    }

    /// The parameters a problem under `p` depends on (see [`blame`]), with this maneuver's
    /// default duration where the run takes it.
    fn blame(&self, params: &Params, p: Param) -> Vec<Param> {
        blame(params, p, self.auto_duration.then_some(self.maneuver.kind))
    }
}
