//! The study's property-file tires: the `model:` block's `tire:` files set on its vehicles (a
//! vehicle's own `tire:` wins, axle by axle), and what file tires refuse.

use super::design::Design;
use super::raw::{RawDesign, RawModel, RawTire};
use super::vehicle::{VehicleDef, VehicleResolver};
use crate::yaml::{Pos, Source};
use latdyn_core::{Named, Result};
use latdyn_model::{Formulation, ModelConfig, Param};
use serde_saphyr::Spanned;

/// Sets the files of `model: {tire: {front: …, rear: …}}` on every vehicle axle without its own.
pub(super) fn apply_model_files(
    src: &Source,
    resolver: &VehicleResolver,
    model: Option<&Spanned<RawModel>>,
    vehicles: &mut [VehicleDef],
) -> Result<()> {
    let Some(tire) = model.and_then(|m| m.value.tire.as_ref()) else { return Ok(()) };
    let RawTire::Files(files) = &tire.value else { return Ok(()) };
    if files.front.is_none() && files.rear.is_none() {
        return src.fail(Pos::of(tire), "tire", "name a property file for `front`, `rear` or both");
    }
    let tires = resolver.tire_files(files)?;
    for v in vehicles {
        v.nominal.tires.front = v.nominal.tires.front.or(tires.front);
        v.nominal.tires.rear = v.nominal.tires.rear.or(tires.rear);
    }
    Ok(())
}

/// File tires serve `corrected`; Grau's friction law is no factor of a car on file tires; a
/// file tire's scaling factor is no factor of a car without that file.
pub(super) fn check(
    src: &Source,
    model: &ModelConfig,
    raw_model: Option<&Spanned<RawModel>>,
    vehicles: &[VehicleDef],
    design: &Design,
    raw_design: &Spanned<RawDesign>,
) -> Result<()> {
    if let Some(v) = vehicles.iter().find(|v| v.nominal.tires.any()) {
        if model.formulation != Formulation::Corrected {
            let at = raw_model
                .map_or(Pos::default(), |m| src.find_from(Pos::of(m), model.formulation.name()).unwrap_or(Pos::of(m)));
            return src.fail(
                at,
                "formulation",
                format!(
                    "vehicle `{}` runs on property-file tires, which serve the `corrected` formulation: `{}` is the printed code, whose lateral equation folds Grau's friction law into its coefficients and keeps the printed tires",
                    v.name,
                    model.formulation.name()
                ),
            );
        }
    }
    let design_pos = Pos::of(raw_design);
    let at = |p: Param| {
        src.find_from(design_pos, p.name()).or_else(|| src.find_from(design_pos, p.alias())).unwrap_or(design_pos)
    };
    for p in design.varied() {
        if matches!(p, Param::FrictionMu0 | Param::FrictionLoadSlope) {
            if let Some(v) = vehicles.iter().find(|v| v.nominal.tires.front.is_some() && v.nominal.tires.rear.is_some())
            {
                return src.fail(
                    at(p),
                    p.name(),
                    format!(
                        "vehicle `{}` runs on property-file tires, whose friction is their own µy(Fz) (PDY1, PDY2, LMUY): µ0 and su, Grau's friction law, do not apply to them; vary front_tire_lmuy or rear_tire_lmuy instead",
                        v.name
                    ),
                );
            }
        }
        if p.is_file_tire() && p != Param::TirePressurePa {
            let front = p.name().starts_with("front_");
            let without = vehicles.iter().find(|v| {
                if front {
                    v.nominal.tires.front.is_none()
                } else {
                    v.nominal.tires.rear.is_none()
                }
            });
            if let Some(v) = without {
                let axle = if front { "front" } else { "rear" };
                return src.fail(
                    at(p),
                    p.name(),
                    format!("vehicle `{}` has no {axle} property-file tire, so `{}` would change nothing; give it `tire: {{{axle}: FILE.tir}}`", v.name, p.name()),
                );
            }
        }
    }
    Ok(())
}
