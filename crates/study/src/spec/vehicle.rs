//! The study's vehicles: presets or maps over a preset, and the checks on a vehicle's parameters
//! that every design makes.

use super::raw::{first_given, param, RawTireFiles, RawVehicle, RawVehicles, Scalar};
use crate::yaml::{Pos, Source};
use latdyn_core::{Named, Result};
use latdyn_model::{AxleTires, ManeuverKind, Param, Params, Preset, TireFile};
use serde_saphyr::Spanned;

/// One vehicle of the study: its nominal parameters (manoeuvre included).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleDef {
    /// The `vehicle` column: the preset's name or the map's `name`.
    pub name: String,
    pub preset: Preset,
    pub nominal: Params,
}

/// Resolves the `vehicle:` value, the maneuver block's parameters set on each.
pub(super) struct VehicleResolver<'a> {
    pub src: &'a Source<'a>,
    /// The maneuver block's parameters, with their positions.
    pub maneuver: &'a [(Param, f64, Pos)],
}

impl VehicleResolver<'_> {
    pub(super) fn vehicles(&self, raw: &Spanned<RawVehicles>) -> Result<Vec<VehicleDef>> {
        let outer = Pos::of(raw);
        let mut out: Vec<VehicleDef> = Vec::new();
        if raw.value.0.is_empty() {
            return self.src.fail(outer, "vehicle", "at least one vehicle is needed");
        }
        for (pos, v) in &raw.value.0 {
            let pos = if *pos == Pos::default() { outer } else { *pos };
            let mut def = match v {
                RawVehicle::Preset(s) => {
                    let preset = Preset::from_name(&s.value).map_err(|m| self.src.error(pos, "vehicle", m))?;
                    VehicleDef { name: preset.name().to_string(), preset, nominal: preset.params() }
                }
                RawVehicle::Custom(entries) => self.custom(pos, entries)?,
            };
            for (p, value, _) in self.maneuver {
                def.nominal.set(*p, *value);
            }
            if let Some((p, msg)) = def.nominal.problems().into_iter().next() {
                let written = Written { maneuver: self.maneuver, vehicles: &raw.value };
                let (key, at) = written.culprit(out.len(), &blame(&def.nominal, p, None)).unwrap_or((p, pos));
                return self.src.fail(at, key.name(), format!("vehicle `{}`: {msg}", def.name));
            }
            if out.iter().any(|o| o.name == def.name) {
                return self.src.fail(
                    pos,
                    "vehicle",
                    format!("vehicle `{}` is listed twice; give one a `name`", def.name),
                );
            }
            out.push(def);
        }
        Ok(out)
    }

    /// A map `{preset: …, name: …, PARAM: value, …}`.
    fn custom(&self, pos: Pos, entries: &[(Spanned<String>, Spanned<Scalar>)]) -> Result<VehicleDef> {
        let text = |key: &str| {
            entries.iter().find(|(k, _)| k.value == key).map(|(k, v)| match &v.value {
                Scalar::Str(s) => Ok(s.clone()),
                Scalar::Num(n) => self.src.fail(Pos::of(k), key, format!("expected a name, found {n}")),
                Scalar::Files(_) => self.src.fail(Pos::of(k), key, "expected a name, found a map"),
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
            if k.value == "tire" {
                match &v.value {
                    Scalar::Files(files) => nominal.tires = self.tire_files(files)?,
                    _ => {
                        return self.src.fail(Pos::of(v), "tire", "expected property files {front: x.tir, rear: y.tir}")
                    }
                }
                continue;
            }
            let p = param(self.src, k)?;
            match v.value {
                Scalar::Num(x) => nominal.set(p, x),
                Scalar::Str(ref s) => {
                    return self.src.fail(Pos::of(v), &k.value, format!("expected a number, found `{s}`"));
                }
                Scalar::Files(_) => return self.src.fail(Pos::of(v), &k.value, "expected a number, found a map"),
            }
        }
        Ok(VehicleDef { name, preset, nominal })
    }
}

impl VehicleResolver<'_> {
    /// Reads the property files of `{front: …, rear: …}`, paths relative to the study file.
    pub(super) fn tire_files(&self, files: &RawTireFiles) -> Result<AxleTires> {
        let dir = self.src.path.parent().unwrap_or(std::path::Path::new(""));
        let load = |f: &Option<Spanned<String>>, axle: &str| -> Result<Option<&'static TireFile>> {
            let Some(f) = f else { return Ok(None) };
            let path = dir.join(&f.value);
            if !path.is_file() {
                let msg = format!("cannot read the tire property file `{}` ({})", f.value, path.display());
                return self.src.fail(Pos::of(f), axle, msg);
            }
            TireFile::load(&path).map(Some)
        };
        Ok(AxleTires { front: load(&files.front, "front")?, rear: load(&files.rear, "rear")? })
    }
}

/// The first problem of `params` that varying `param` makes: one that `param` takes part in
/// (its own range, b against l, the duration as a whole number of steps).
pub(super) fn problem_of(params: &Params, param: Param) -> Option<String> {
    params.problems().into_iter().find(|(q, _)| blame(params, *q, None).contains(&param)).map(|(_, msg)| msg)
}

/// The parameters a problem reported under `p` (by `Params::problems` or a maneuver's
/// `problems`) depends on, `p`'s own first: the keys a message may point at, for the one the
/// study wrote. With `auto` (the kind whose default duration the run takes), a duration problem
/// also depends on what that duration is computed from.
pub(super) fn blame(params: &Params, p: Param, auto: Option<ManeuverKind>) -> Vec<Param> {
    let mut out = vec![p];
    let in_range = |x: f64| x.is_finite() && x > 0.0;
    match p {
        // b >= l (b's own range is its own)
        Param::CgToRearAxleM if in_range(params.cg_to_rear_axle_m) => out.push(Param::WheelbaseM),
        // the duration as a whole number of steps (step_s's own range is its own)
        Param::StepS if in_range(params.step_s) => out.insert(0, Param::DurationS),
        // a sine's settling time and period, the sine with dwell's dwell and completion
        Param::DurationS | Param::DwellS => out.extend([Param::DurationS, Param::DwellS, Param::FrequencyHz]),
        _ => {}
    }
    if out.contains(&Param::DurationS) {
        out.extend(match auto {
            Some(ManeuverKind::RampSteer) => &[Param::SteerRateDegps, Param::SteerDeg][..],
            Some(ManeuverKind::SineSteer) => &[Param::FrequencyHz],
            Some(ManeuverKind::SineWithDwell) => &[Param::FrequencyHz, Param::DwellS],
            _ => &[],
        });
    }
    let mut seen = Vec::new();
    out.retain(|q| {
        !seen.contains(q) && {
            seen.push(*q);
            true
        }
    });
    out
}

/// Where a study writes a vehicle's parameters: its `maneuver:` block (which sets them on every
/// vehicle), else the vehicle's own map.
pub(super) struct Written<'a> {
    pub maneuver: &'a [(Param, f64, Pos)],
    pub vehicles: &'a RawVehicles,
}

impl Written<'_> {
    /// The position of the value of `p` the study writes for vehicle `i` (in study order).
    pub(super) fn at(&self, i: usize, p: Param) -> Option<Pos> {
        self.maneuver.iter().find(|m| m.0 == p).map(|m| m.2).or_else(|| match self.vehicles.0.get(i) {
            Some((_, RawVehicle::Custom(entries))) => first_given(entries, &[p]).map(|(_, at)| at),
            _ => None,
        })
    }

    /// The first of `blamed` the study writes for vehicle `i`, with its position.
    pub(super) fn culprit(&self, i: usize, blamed: &[Param]) -> Option<(Param, Pos)> {
        blamed.iter().find_map(|p| self.at(i, *p).map(|at| (*p, at)))
    }
}

/// Where a design varies b and l together, the largest b (`extreme(vehicle, param, true)`) must
/// stay below the smallest l (`extreme(vehicle, param, false)`) on every vehicle.
pub(super) fn check_b_below_wheelbase(
    src: &Source,
    pos: Pos,
    key: &str,
    vehicles: &[VehicleDef],
    extreme: impl Fn(&VehicleDef, Param, bool) -> f64,
) -> Result<()> {
    for veh in vehicles {
        let (b, l) = (extreme(veh, Param::CgToRearAxleM, true), extreme(veh, Param::WheelbaseM, false));
        if b >= l {
            return src.fail(
                pos,
                key,
                format!(
                    "vehicle `{}`: the largest cg_to_rear_axle_m ({b}) must stay below the smallest wheelbase_m ({l})",
                    veh.name
                ),
            );
        }
    }
    Ok(())
}
