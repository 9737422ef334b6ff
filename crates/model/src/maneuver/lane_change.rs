//! The closed-loop maneuvers: each run's path (the maneuver's table, or the ISO 3888 course of
//! the run's body width), its integration with the driver, and its metrics: the path deviation,
//! the cones hit and the verdict.

use super::handling::HandlingMetrics;
use super::signals::{Record, Signals};
use super::steer::Maneuver;
use crate::closed_loop::{integrate_closed_loop, PurePursuit, Target};
use crate::dynamics::Vehicle;
use crate::integrator::Flags;
use crate::lanes::Real;
use crate::params::Params;
use crate::path::{body_corners, extent_at, Course, CourseCurve, PathTable};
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

    fn course(&self) -> Option<&Course> {
        match self {
            RunPath::Table(_) => None,
            RunPath::Course(c) => Some(c),
        }
    }

    fn table(&self) -> Option<&PathTable> {
        match self {
            RunPath::Table(t) => Some(t),
            RunPath::Course(_) => None,
        }
    }

    /// What the driver of lane k follows: `paths[k]`, whose lanes share the maneuver's kind.
    fn target<R: Real>(paths: &[RunPath]) -> Target<'_, R> {
        match paths.iter().map(RunPath::course).collect::<Option<Vec<_>>>() {
            Some(courses) => Target::Courses(CourseCurve::new(&courses)),
            None => {
                Target::tables(paths.iter().map(|p| p.table().expect("a maneuver's lanes share its kind")).collect())
            }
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
    let driver = PurePursuit::new(&params, RunPath::target(&paths));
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
    // the driver's path, walked along the samples as the driver walks its preview points
    let path = RunPath::target::<f64>(std::slice::from_ref(&run));
    // one fold: the path's y at each sample, not the maximum's chain, bounds it (through
    // `largest_abs`, the compiler left the closure out of line, a call per sample)
    let samples = sig.longitudinal_position_m.iter().zip(&sig.lateral_position_m);
    let deviation = samples.fold(0.0f64, |a, (&x, &y)| a.max((y - path.y_at(x)).abs()));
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
/// Only the pairs within the body's reach of the mass centre, and only where the body may reach
/// past a cone, are cut at each sample.
pub(super) fn cones_hit(course: &Course, p: &Params, sig: &Signals) -> usize {
    let pairs = course.cone_pairs();
    let mut hit = vec![false; pairs.len()];
    let centre = 0.5 * (p.wheelbase_m - 2.0 * p.cg_to_rear_axle_m);
    // the farthest corner from the mass centre along the body and across it, m
    let (along, across) = (centre.abs() + 0.5 * p.vehicle_length_m, 0.5 * p.vehicle_width_m);
    // a bound widened past the rounding of the corners' coordinates
    let widened = |bound: f64| bound * (1.0 + 1e-9) + 1e-9;
    // every corner lies within this distance of the mass centre
    let reach = widened(along.hypot(across));
    // the pairs within reach, pairs[first..end], moved with the mass centre (which moves on slowly)
    let (mut first, mut end) = (0, 0);
    for i in 0..sig.longitudinal_position_m.len() {
        let pose = (sig.longitudinal_position_m[i], sig.lateral_position_m[i], sig.heading_rad[i]);
        let (from, to) = (pose.0 - reach, pose.0 + reach);
        while first < pairs.len() && pairs[first].0 < from {
            first += 1;
        }
        while first > 0 && pairs[first - 1].0 >= from {
            first -= 1;
        }
        end = end.max(first);
        while end < pairs.len() && pairs[end].0 <= to {
            end += 1;
        }
        while end > first && pairs[end - 1].0 > to {
            end -= 1;
        }
        let near = first..end;
        // |y − Y| ≤ |ψ|·(|c| + L/2) + W/2 over the body (|sin ψ| ≤ |ψ|): a body inside every
        // near lane by that much is cut no further
        let spread = widened(pose.2.abs() * along + across);
        let inside = |&(_, right, left): &(f64, f64, f64)| pose.1 - spread >= right && pose.1 + spread <= left;
        if near.clone().all(|k| hit[k] || inside(&pairs[k])) {
            continue;
        }
        let corners = body_corners(pose, p.vehicle_width_m, p.vehicle_length_m, centre);
        let (lo, hi) =
            corners.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| (lo.min(c.0), hi.max(c.0)));
        for k in near {
            let (xc, right, left) = pairs[k];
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
