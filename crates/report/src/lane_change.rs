//! The closed-loop part of the handling report: the presets' paths through the ISO 3888 cones at
//! their highest passing speeds, their speed sweeps, and the one-at-a-time variations of the
//! medium car's passing speed with the dissertation's regressions.

use crate::figures::{write_chart, Chart, Curve, Marker, RGBColor};
use crate::tables::{cell, columns};
use latdyn_analysis::read_fits;
use latdyn_core::{Error, Result};
use latdyn_model::{bicycle, modes, simulate_maneuver_traced, Course, Maneuver, Named, Param, Params};
use latdyn_study::study_of;
use std::fmt::Write;
use std::path::Path;

/// The presets through each course: a speed sweep and the bisected passing speed.
pub(crate) const COURSE_STUDIES: [&str; 2] = ["lane-change-iso3888-1", "lane-change-iso3888-2"];
/// The medium car's passing speed, one parameter at a time.
pub(crate) const PASSING_OAT_STUDY: &str = "lane-change-oat";

const CONE: RGBColor = RGBColor(230, 110, 0);

pub(crate) fn build(root: &Path, out: &Path, md: &mut String) -> Result<()> {
    md.push_str("## Closed loop: the ISO 3888 double lane changes\n\n");
    md.push_str(
        "A pure-pursuit driver (Coulter 1992: preview T_p, look-ahead V·T_p, a first-order lag τ) follows the courses' \
centrelines, joined by quintic transitions whose slope and curvature vanish at the sections. Cones hit are counted per cone \
pair against the body's rectangle; a run passes with no cone hit and no two-wheel lift. The speed is held constant: \
ISO 3888-2 releases the throttle at the entry and a real car slows down through the course; here it does not, and \
there is no braking. A driver on the centreline needs more lateral acceleration than one who uses the lanes' width, so \
these passing speeds are those of this driver, lower than a test driver's.\n\n",
    );
    for name in COURSE_STUDIES {
        course(root, out, name, md)?;
    }
    passing_variations(root, md)
}

/// One course: the paths at each vehicle's passing speed, and the table of the sweep.
fn course(root: &Path, out: &Path, name: &str, md: &mut String) -> Result<()> {
    let dir = root.join(name);
    let study = study_of(&dir)?;
    let kind = study.maneuver.kind;
    let _ = writeln!(md, "### {}\n", kind.name());
    let single = Maneuver { passing_speed: None, ..study.maneuver.clone() };
    let (mut curves, mut rows) = (Vec::new(), Vec::new());
    let mut cones = None;
    for (i, veh) in study.vehicles.iter().enumerate() {
        let c = columns(
            &dir,
            &veh.name,
            &["speed_mps", "cones_hit", "max_path_deviation_m", "max_lateral_accel_mps2", "max_passing_speed_mps"],
        )?;
        let passing = c[4].iter().flatten().next().copied();
        for (k, speed) in c[0].iter().enumerate() {
            let hit = c[1][k].map_or_else(|| "–".to_string(), |n| format!("{n:.0}"));
            let row = [cell(*speed), hit, cell(c[2][k]), cell(c[3][k])].join(" | ");
            rows.push(format!("| {} | {row} |", veh.name));
        }
        let zeta = modes(&bicycle(&Params { speed_mps: 15.0, ..veh.nominal }, 1.0).a).damping_ratio;
        let _ = writeln!(
            md,
            "- {}: highest passing speed {} m/s ({} km/h); the bicycle model's yaw damping ratio at 15 m/s {}",
            veh.name,
            cell(passing),
            cell(passing.map(|v| 3.6 * v)),
            cell(zeta)
        );
        let Some(v) = passing else { continue };
        let mut p = Params { speed_mps: v, ..veh.nominal };
        p.duration_s = single.default_duration_s(&p).unwrap_or(p.duration_s);
        let (_, sig) =
            simulate_maneuver_traced(&p, &study.model, &single).map_err(|e| Error::data(&dir, e.to_string()))?;
        let pts: Vec<(f64, f64)> =
            sig.longitudinal_position_m.iter().copied().zip(sig.lateral_position_m.iter().copied()).collect();
        curves.push(Curve::line(&format!("{} at {:.1} km/h", veh.name, 3.6 * v), pts, i));
        cones.get_or_insert_with(|| Course::new(kind.course().expect("a course study"), veh.nominal.vehicle_width_m));
    }
    if let Some(course) = cones {
        let cones = course.cone_pairs().iter().flat_map(|&(x, right, left)| [(x, right), (x, left)]).collect();
        let reference = course.reference_path();
        let drawn = reference.x_m.into_iter().zip(reference.y_m).filter(|p| p.0 <= course.end_m() + 10.0);
        curves.push(Curve::guide(drawn.collect()).dashed());
        curves.push(Curve::scatter("cones", cones, Marker::Triangle, CONE));
        let chart =
            Chart::new(&format!("{}: mass-centre paths at the highest passing speed", kind.name()), "X (m)", "Y (m)")
                .with_subtitle(format!("cones for a body {} m wide; dashed: the reference path", course.body_width_m))
                .with_x_range(-5.0, course.end_m() + 10.0)
                .with_curves(curves);
        let stem = format!("paths-{}", kind.name());
        write_chart(&out.join(&stem), &chart)?;
        let _ = writeln!(md, "\n![{} paths]({stem}.png)\n", kind.name());
    }
    md.push_str("| vehicle | V (m/s) | cones hit | max path deviation (m) | max a_y (m/s²) |\n|---|---|---|---|---|\n");
    for r in rows {
        md.push_str(&r);
        md.push('\n');
    }
    md.push('\n');
    Ok(())
}

/// The one-at-a-time study of the passing speed and its regressions.
fn passing_variations(root: &Path, md: &mut String) -> Result<()> {
    let dir = root.join(PASSING_OAT_STUDY);
    let study = study_of(&dir)?;
    let fits = read_fits(&dir)?;
    let _ = writeln!(
        md,
        "### The medium car's ISO 3888-1 passing speed, one at a time ±20 %\n\nThe dissertation's regressions (Table 5.1's form: \
100·speed/nominal on the % variation; semi-log: its logarithm), from `{PASSING_OAT_STUDY}`'s `fits/models.parquet`; a \
slope is % of the nominal passing speed per %. Bisection to {} m/s.\n",
        study.maneuver.passing_speed.map_or(f64::NAN, |b| b.resolution_mps)
    );
    damping(&dir, &study, md)?;
    md.push_str("| parameter | model | nominal (m/s) | slope (% per %) | R² | F |\n|---|---|---|---|---|---|\n");
    for m in &fits.models {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            m.parameter.map_or("–", |p| p.name()),
            m.kind,
            cell(m.nominal_response),
            cell(m.slope),
            cell(m.r_squared),
            cell(m.f_statistic)
        );
    }
    md.push('\n');
    Ok(())
}

/// The passing speed along the Iz line of the one-at-a-time study beside the bicycle model's yaw
/// damping ratio at 15 m/s: the car passes slower as its yaw damping worsens.
fn damping(dir: &Path, study: &latdyn_study::Study, md: &mut String) -> Result<()> {
    let Some(veh) = study.vehicles.first() else { return Ok(()) };
    let others = [
        Param::CgToRearAxleM,
        Param::MassKg,
        Param::RearRollStiffnessCoeff,
        Param::FrontRollStiffnessCoeff,
        Param::DriverPreviewS,
        Param::DriverLagS,
    ];
    let mut names: Vec<&str> = vec![Param::YawInertiaKgm2.name(), "max_passing_speed_mps"];
    names.extend(others.iter().map(|p| p.name()));
    let c = columns(dir, &veh.name, &names)?;
    md.push_str("Along the Iz line (the other parameters nominal), with the bicycle model's yaw damping ratio ζ at 15 m/s:\n\n| Iz (kg·m²) | ζ | passing speed (m/s) |\n|---|---|---|\n");
    let mut rows: Vec<(f64, f64, Option<f64>)> = (0..c[0].len())
        .filter(|&k| others.iter().enumerate().all(|(j, p)| c[2 + j][k] == Some(veh.nominal.get(*p))))
        .filter_map(|k| {
            let iz = c[0][k]?;
            let p = Params { yaw_inertia_kgm2: iz, speed_mps: 15.0, ..veh.nominal };
            Some((iz, modes(&bicycle(&p, 1.0).a).damping_ratio?, c[1][k]))
        })
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    rows.dedup_by(|a, b| a.0 == b.0);
    for (iz, zeta, v) in rows {
        let _ = writeln!(md, "| {} | {} | {} |", cell(Some(iz)), cell(Some(zeta)), cell(v));
    }
    md.push('\n');
    Ok(())
}
