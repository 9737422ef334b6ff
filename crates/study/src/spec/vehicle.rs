//! The study's vehicles: presets or maps over a preset, and the checks on a vehicle's parameters
//! that every design makes.

use super::raw::{param, RawVehicle, RawVehicles, Scalar};
use crate::yaml::{Pos, Source};
use latdyn_core::{Named, Result};
use latdyn_model::{Param, Params, Preset};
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
                let entry = match v {
                    RawVehicle::Custom(entries) => {
                        entries.iter().find(|(k, _)| Param::parse(&k.value) == Some(p)).map(|(_, v)| Pos::of(v))
                    }
                    RawVehicle::Preset(_) => None,
                };
                let at = self.maneuver.iter().find(|m| m.0 == p).map(|m| m.2).or(entry).unwrap_or(pos);
                return self.src.fail(at, p.name(), format!("vehicle `{}`: {msg}", def.name));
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
            let p = param(self.src, k)?;
            match v.value {
                Scalar::Num(x) => nominal.set(p, x),
                Scalar::Str(ref s) => {
                    return self.src.fail(Pos::of(v), &k.value, format!("expected a number, found `{s}`"));
                }
            }
        }
        Ok(VehicleDef { name, preset, nominal })
    }
}

/// The first problem of `params` that varying `param` makes: its own range, or for the wheelbase
/// the mass centre's place between the axles.
pub(super) fn problem_of(params: &Params, param: Param) -> Option<String> {
    params
        .problems()
        .into_iter()
        .find(|(q, _)| *q == param || (param == Param::WheelbaseM && *q == Param::CgToRearAxleM))
        .map(|(_, msg)| msg)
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
