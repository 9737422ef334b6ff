//! Paths a driver follows: a centreline table (x, y), and the ISO 3888 double-lane-change
//! courses built from the vehicle's body width, with their cone lines and the body's check
//! against them.

// `!(x > prev)` is meant: it refuses NaN along with a non-increasing x
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::lanes::{Mask, Real};

/// A path's centreline in the road frame: x (along the initial heading, strictly increasing) and
/// y (to its left), m; linear between points, the end's y held beyond either end.
#[derive(Clone, Debug, PartialEq)]
pub struct PathTable {
    pub x_m: Vec<f64>,
    pub y_m: Vec<f64>,
}

impl PathTable {
    /// Checks the table: at least two rows, finite values, x strictly increasing. The error names
    /// the offending row (1-based, after the header).
    pub fn new(x_m: Vec<f64>, y_m: Vec<f64>) -> Result<Self, String> {
        if x_m.len() < 2 || x_m.len() != y_m.len() {
            return Err("a path table needs at least two rows of (x_m, y_m)".into());
        }
        for (i, (&x, &y)) in x_m.iter().zip(&y_m).enumerate() {
            if !x.is_finite() || !y.is_finite() {
                return Err(format!("row {}: x_m = {x}, y_m = {y} must both be finite", i + 1));
            }
            if i > 0 && !(x > x_m[i - 1]) {
                return Err(format!("row {}: x_m = {x} does not increase (previous row {})", i + 1, x_m[i - 1]));
            }
        }
        Ok(PathTable { x_m, y_m })
    }

    /// y at `x`, m.
    pub fn y_at(&self, x: f64) -> f64 {
        let n = self.x_m.len();
        if !(x > self.x_m[0]) {
            return self.y_m[0];
        }
        if x >= self.x_m[n - 1] {
            return self.y_m[n - 1];
        }
        let j = self.x_m.partition_point(|&v| v <= x);
        let (x0, x1) = (self.x_m[j - 1], self.x_m[j]);
        let (y0, y1) = (self.y_m[j - 1], self.y_m[j]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    /// [`PathTable::y_at`] found from segment `from` on (a walk to either side, as short as the
    /// distance from the last lookup), with the segment it ended on for the next.
    pub fn y_from(&self, x: f64, from: usize) -> (f64, usize) {
        let n = self.x_m.len();
        if !(x > self.x_m[0]) || x >= self.x_m[n - 1] {
            return (self.y_at(x), from.min(n - 2));
        }
        // segment j spans x_m[j]..x_m[j + 1]
        let mut j = from.min(n - 2);
        while x < self.x_m[j] {
            j -= 1;
        }
        while x >= self.x_m[j + 1] {
            j += 1;
        }
        let (x0, x1, y0, y1) = (self.x_m[j], self.x_m[j + 1], self.y_m[j], self.y_m[j + 1]);
        (y0 + (y1 - y0) * (x - x0) / (x1 - x0), j)
    }

    /// The x of the last point, m.
    pub fn end_m(&self) -> f64 {
        self.x_m[self.x_m.len() - 1]
    }
}

/// Which ISO 3888 course.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CourseKind {
    /// ISO 3888-1, the severe double lane change.
    Iso3888_1,
    /// ISO 3888-2, the obstacle avoidance (moose test).
    Iso3888_2,
}

/// One coned section of a course: from `start_m` to `end_m` along x, between the cone lines
/// `right_m` and `left_m` (y, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gate {
    pub start_m: f64,
    pub end_m: f64,
    pub right_m: f64,
    pub left_m: f64,
}

impl Gate {
    pub fn width_m(&self) -> f64 {
        self.left_m - self.right_m
    }

    pub fn centre_m(&self) -> f64 {
        0.5 * (self.left_m + self.right_m)
    }
}

/// Largest spacing of the cone pairs along a section, m: the standards' figures place them evenly
/// from the section's start to its end without fixing a number.
pub const CONE_SPACING_M: f64 = 3.0;
/// How far past the last section [`Course::reference_path`] draws the straight, m.
const RUN_OUT_M: f64 = 100.0;
/// Spacing of [`Course::reference_path`]'s points through the transitions, m.
const PATH_STEP_M: f64 = 0.25;

/// An ISO 3888 course for a vehicle of body width `vehicle_width_m`: its three coned sections
/// (the first starting at x = 0, centred on y = 0; lane changes to the left), whose centrelines
/// the reference path ([`Course::reference_y`]) joins.
#[derive(Clone, Debug, PartialEq)]
pub struct Course {
    pub kind: CourseKind,
    /// W, m: the body the lanes are sized for.
    pub body_width_m: f64,
    pub gates: [Gate; 3],
}

impl Course {
    /// Section lengths and lane widths from the standards' tables, for body width W:
    ///
    /// - ISO 3888-1: 15 m at 1.1W + 0.25, 30 m, 25 m at 1.2W + 0.25, 25 m, 15 m at 1.3W + 0.25;
    ///   the third section's right cone line 3.5 m left of the first's, the fifth's in line with
    ///   the first's.
    /// - ISO 3888-2: 12 m at 1.1W + 0.25, 13.5 m, 11 m at W + 1, 12.5 m, 12 m at 1.3W + 0.25 but
    ///   at most 3 m (as Project Chrono's course takes it); the third section's right cone line 1 m left of the first's left one, the
    ///   fifth's right line in line with the first's.
    pub fn new(kind: CourseKind, vehicle_width_m: f64) -> Course {
        let w = vehicle_width_m;
        let (lengths, widths) = match kind {
            CourseKind::Iso3888_1 => ([15.0, 30.0, 25.0, 25.0, 15.0], [1.1 * w + 0.25, 1.2 * w + 0.25, 1.3 * w + 0.25]),
            CourseKind::Iso3888_2 => {
                ([12.0, 13.5, 11.0, 12.5, 12.0], [1.1 * w + 0.25, w + 1.0, (1.3 * w + 0.25).min(3.0)])
            }
        };
        let first_right = -0.5 * widths[0];
        let second_right = match kind {
            CourseKind::Iso3888_1 => first_right + 3.5,
            CourseKind::Iso3888_2 => first_right + widths[0] + 1.0,
        };
        let rights = [first_right, second_right, first_right];
        let mut start = 0.0;
        let gates = std::array::from_fn(|g| {
            if g > 0 {
                start += lengths[2 * g - 1];
            }
            let gate = Gate {
                start_m: start,
                end_m: start + lengths[2 * g],
                right_m: rights[g],
                left_m: rights[g] + widths[g],
            };
            start = gate.end_m;
            gate
        });
        Course { kind, body_width_m: w, gates }
    }

    /// y of the reference path at `x`, m: the quintic transitions between the lanes' centrelines.
    pub fn reference_y(&self, x: f64) -> f64 {
        CourseCurve::<f64>::new(&[self]).y_at(x)
    }

    /// The reference path as points for drawing: the sections' ends, every `PATH_STEP_M`
    /// through the transitions, the last section's end and 100 m past it.
    pub fn reference_path(&self) -> PathTable {
        let curve = CourseCurve::<f64>::new(&[self]);
        let mut x = vec![self.gates[0].start_m];
        for pair in self.gates.windows(2) {
            let (x0, x1) = (pair[0].end_m, pair[1].start_m);
            let n = ((x1 - x0) / PATH_STEP_M).ceil() as usize;
            x.extend((0..=n).map(|i| x0 + (x1 - x0) * i as f64 / n as f64));
        }
        x.extend([self.end_m(), self.end_m() + RUN_OUT_M]);
        let y = x.iter().map(|&x| curve.y_at(x)).collect();
        PathTable::new(x, y).expect("the sections follow each other")
    }

    /// The lane width of the narrowest section, m (a body wider than it cannot pass).
    pub fn narrowest_m(&self) -> f64 {
        self.gates.iter().map(Gate::width_m).fold(f64::INFINITY, f64::min)
    }

    /// The cone pairs: per section, evenly spaced from start to end at most [`CONE_SPACING_M`]
    /// apart, as (x, right y, left y).
    pub fn cone_pairs(&self) -> Vec<(f64, f64, f64)> {
        let mut out = Vec::new();
        for g in &self.gates {
            let n = ((g.end_m - g.start_m) / CONE_SPACING_M).ceil().max(1.0) as usize;
            for i in 0..=n {
                let x = g.start_m + (g.end_m - g.start_m) * i as f64 / n as f64;
                out.push((x, g.right_m, g.left_m));
            }
        }
        out
    }

    /// The x where the last section ends, m.
    pub fn end_m(&self) -> f64 {
        self.gates[2].end_m
    }
}

/// The reference paths of `R::LANES` courses (lane k: course k) in closed form: straight along
/// each section, and between sections the quintic y = y0 + (y1 − y0)(10u³ − 15u⁴ + 6u⁵), u the
/// share of the gap covered, whose slope and curvature vanish at both ends (so the path's
/// curvature is continuous); the last section's centreline held beyond it.
pub(crate) struct CourseCurve<R> {
    first_centre_m: R,
    /// Per transition: where it starts (m), 1/its length (1/m) and the rise of y over it (m).
    transitions: [(R, R, R); 2],
}

impl<R: Real> CourseCurve<R> {
    /// The curves of `courses` (one per lane).
    pub(crate) fn new(courses: &[&Course]) -> Self {
        let lanes = |f: &dyn Fn(&Course) -> f64| R::from_fn(|k| f(courses[k]));
        let transition = |j: usize| {
            (
                lanes(&|c| c.gates[j].end_m),
                lanes(&|c| 1.0 / (c.gates[j + 1].start_m - c.gates[j].end_m)),
                lanes(&|c| c.gates[j + 1].centre_m() - c.gates[j].centre_m()),
            )
        };
        CourseCurve { first_centre_m: lanes(&|c| c.gates[0].centre_m()), transitions: [transition(0), transition(1)] }
    }

    /// y at `x`, m.
    #[inline(always)]
    pub(crate) fn y_at(&self, x: R) -> R {
        let (zero, one) = (R::splat(0.0), R::splat(1.0));
        let mut y = self.first_centre_m;
        for &(start, inverse_length, rise) in &self.transitions {
            let u = (x - start) * inverse_length;
            let (before, after) = (u.lt(zero), u.gt(one));
            // along a section every lane's quintic is 0 or 1 exactly: its rise, or none, is added
            if before.all() {
                continue;
            }
            if after.all() {
                y = y + rise;
                continue;
            }
            let u = R::select(before, zero, R::select(after, one, u));
            y = y + rise * (u * u * u * (R::splat(10.0) - R::splat(15.0) * u + R::splat(6.0) * u * u));
        }
        y
    }
}

/// The body as a rectangle of `width_m` by `length_m`, centred halfway between the axles (the
/// mass centre `cg_to_centre_m` behind that point), as its four corners in the road frame at pose
/// (x, y, ψ): front left, front right, rear right, rear left.
pub(crate) fn body_corners(
    (x, y, psi): (f64, f64, f64),
    width_m: f64,
    length_m: f64,
    cg_to_centre_m: f64,
) -> [(f64, f64); 4] {
    let (s, c) = psi.sin_cos();
    let (front, rear) = (cg_to_centre_m + 0.5 * length_m, cg_to_centre_m - 0.5 * length_m);
    let half = 0.5 * width_m;
    [(front, half), (front, -half), (rear, -half), (rear, half)].map(|(u, v)| (x + u * c - v * s, y + u * s + v * c))
}

/// The lateral extent (lowest y, highest y) of the quadrilateral `corners` along the line x = `at`
/// (None where it does not reach that line).
pub(crate) fn extent_at(corners: &[(f64, f64); 4], at: f64) -> Option<(f64, f64)> {
    let mut range: Option<(f64, f64)> = None;
    let mut take = |y: f64| range = Some(range.map_or((y, y), |(lo, hi)| (lo.min(y), hi.max(y))));
    for k in 0..4 {
        let (p, q) = (corners[k], corners[(k + 1) % 4]);
        if p.0 == at {
            take(p.1);
        }
        if (p.0 - at) * (q.0 - at) < 0.0 {
            take(p.1 + (at - p.0) * (q.1 - p.1) / (q.0 - p.0));
        }
    }
    range
}

#[cfg(test)]
mod tests;
