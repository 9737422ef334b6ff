//! The closed-loop maneuvers: each run's path (the maneuver's table, or the ISO 3888 course of
//! the run's body width), its integration with the driver, and its metrics: the path deviation,
//! the cones hit and the verdict.

use super::handling::HandlingMetrics;
use super::signals::{Record, Signals};
use super::steer::Maneuver;
use crate::closed_loop::{integrate_closed_loop, PurePursuit};
use crate::dynamics::Vehicle;
use crate::integrator::Flags;
use crate::lanes::Real;
use crate::params::Params;
use crate::path::{body_corners, extent_at, Course, PathTable};
use crate::response::HandlingMetric;
use crate::simulate::{ModelConfig, RunStatus};
use std::sync::Arc;

/// The path one run follows.
pub(super) enum RunPath {
    Table(Arc<PathTable>),
    Course(Box<Course>),
}

impl RunPath {
    pub(super) fn of(maneuver: &Maneuver, p: &Params) -> RunPath {
        match (maneuver.kind.course(), &maneuver.path) {
            (Some(kind), _) => RunPath::Course(Box::new(Course::new(kind, p.vehicle_width_m))),
            (None, Some(table)) => RunPath::Table(table.clone()),
            (None, None) => unreachable!("`Maneuver::refusal` refuses a path_following without its table"),
        }
    }

    fn path(&self) -> &PathTable {
        match self {
            RunPath::Table(t) => t,
            RunPath::Course(c) => &c.path,
        }
    }

    fn course(&self) -> Option<&Course> {
        match self {
            RunPath::Table(_) => None,
            RunPath::Course(c) => Some(c),
        }
    }
}

/// Integrates the R::LANES runs `params(k)` of a closed-loop maneuver, recording their signals
/// (inlined into the engines' kernels, so it is compiled with their target features).
#[inline(always)]
pub(super) fn integrate_driven<R: Real>(
    vehicle: &Vehicle<R>,
    model: &ModelConfig,
    maneuver: &Maneuver,
    params: impl Fn(usize) -> Params,
    steps: usize,
    h: R,
    record: &mut Record<'_>,
) -> Flags<R> {
    let paths: Vec<RunPath> = (0..R::LANES).map(|k| RunPath::of(maneuver, &params(k))).collect();
    let driver = PurePursuit::new(&params, paths.iter().map(RunPath::path).collect());
    integrate_closed_loop(vehicle, model.physics(), steps, h, record, &driver)
}

/// The path deviation of a closed-loop run and, on a course, its cones and verdict.
pub(super) fn course_metrics(
    m: &mut HandlingMetrics,
    maneuver: &Maneuver,
    p: &Params,
    status: RunStatus,
    sig: &Signals,
) {
    use HandlingMetric::*;
    if status == RunStatus::NonFinite {
        return;
    }
    let run = RunPath::of(maneuver, p);
    let (x, y) = (&sig.longitudinal_position_m, &sig.lateral_position_m);
    let mut segment = 0;
    let deviation = x.iter().zip(y).fold(0.0f64, |a, (&x, &y)| {
        let (on_path, at) = run.path().y_from(x, segment);
        segment = at;
        a.max((y - on_path).abs())
    });
    m.set(MaxPathDeviation, Some(deviation));
    if let Some(course) = run.course() {
        let hit = cones_hit(course, p, sig);
        m.set(ConesHit, Some(hit as f64));
        let upright = matches!(status, RunStatus::Ok | RunStatus::WheelLift);
        m.set(Passed, Some(if hit == 0 && upright { 1.0 } else { 0.0 }));
    }
}

/// The cone pairs the body reached past: at some sample, the body's extent along the pair's line
/// x = x_c went beyond its right or its left cone (cones taken as points on the lane's edges).
pub(super) fn cones_hit(course: &Course, p: &Params, sig: &Signals) -> usize {
    let pairs = course.cone_pairs();
    let mut hit = vec![false; pairs.len()];
    let centre = 0.5 * (p.wheelbase_m - 2.0 * p.cg_to_rear_axle_m);
    for i in 0..sig.longitudinal_position_m.len() {
        let pose = (sig.longitudinal_position_m[i], sig.lateral_position_m[i], sig.heading_rad[i]);
        let corners = body_corners(pose, p.vehicle_width_m, p.vehicle_length_m, centre);
        let (lo, hi) =
            corners.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| (lo.min(c.0), hi.max(c.0)));
        for (k, &(xc, right, left)) in pairs.iter().enumerate() {
            if hit[k] || xc < lo || xc > hi {
                continue;
            }
            if let Some((bottom, top)) = extent_at(&corners, xc) {
                hit[k] = bottom < right || top > left;
            }
        }
    }
    hit.iter().filter(|&&h| h).count()
}

#[cfg(test)]
mod tests;
