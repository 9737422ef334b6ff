//! Grid expansion: run_id → parameter point, by arithmetic, so a 10^7-run grid is never held in
//! memory and any block of run_ids (a shard, a resumed part) is computed directly.

use crate::designs::{Built, SampleTag};
use crate::spec::{Design, Study};
use latdyn_model::{Param, Params};

/// One run of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct RunPoint {
    pub run_id: u64,
    pub vehicle: usize,
    /// The one-at-a-time parameter varied in this run (None for the nominal run and other designs).
    pub varied: Option<Param>,
    /// Its variation in % of nominal (0 for the nominal run; None outside one-at-a-time).
    pub variation_pct: Option<f64>,
    /// Level index per design axis (None where the axis sits at a nominal that is not a level).
    pub levels: Vec<Option<i32>>,
    /// Where the run sits in a sampled design.
    pub sample: Option<SampleTag>,
    pub params: Params,
}

/// The expansion order of a study: vehicles outermost, then the design.
#[derive(Debug, Clone)]
pub struct Grid<'a> {
    study: &'a Study,
    /// First run_id of each vehicle, and the total at the end.
    offsets: Vec<u64>,
    /// A sampled design's points (the same unit or coded points for every vehicle).
    built: Option<std::sync::Arc<Built>>,
}

impl<'a> Grid<'a> {
    pub fn new(study: &'a Study) -> Self {
        // a study file's validation has built the same design once already
        let built =
            study.design.sampled().map(|d| std::sync::Arc::new(d.build().expect("a validated sampled design builds")));
        let mut offsets = vec![0u64];
        for veh in &study.vehicles {
            let n = study.design.runs(&veh.nominal, built.as_deref());
            offsets.push(offsets.last().unwrap().saturating_add(n));
        }
        Grid { study, offsets, built }
    }

    /// A sampled design's points (None for the other designs).
    pub fn built(&self) -> Option<&Built> {
        self.built.as_deref()
    }

    /// Number of runs.
    pub fn len(&self) -> u64 {
        *self.offsets.last().unwrap()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The run at position `run_id` (< len()), its duration the maneuver's default for its
    /// parameters when the study gives none.
    pub fn point(&self, run_id: u64) -> RunPoint {
        let mut p = self.design_point(run_id);
        if self.study.auto_duration {
            if let Some(d) = self.study.maneuver.default_duration_s(&p.params) {
                p.params.duration_s = d;
            }
        }
        p
    }

    /// The run at position `run_id` as the design places it.
    fn design_point(&self, run_id: u64) -> RunPoint {
        let vehicle = self.offsets.partition_point(|&o| o <= run_id) - 1;
        let r = run_id - self.offsets[vehicle];
        let veh = &self.study.vehicles[vehicle];
        let mut params = veh.nominal;
        match &self.study.design {
            Design::OneAtATime(axes) => {
                let nominal_levels: Vec<Option<i32>> =
                    axes.iter().map(|a| a.nominal_level(veh.nominal.get(a.param)).map(|k| k as i32)).collect();
                if r == 0 {
                    return RunPoint {
                        run_id,
                        vehicle,
                        varied: None,
                        variation_pct: Some(0.0),
                        levels: nominal_levels,
                        sample: None,
                        params,
                    };
                }
                let mut rest = r - 1;
                for (i, a) in axes.iter().enumerate() {
                    let nominal = veh.nominal.get(a.param);
                    let skip = a.nominal_level(nominal);
                    let n = a.count() as u64 - u64::from(skip.is_some());
                    if rest < n {
                        let mut k = rest as usize;
                        if skip.is_some_and(|s| k >= s) {
                            k += 1;
                        }
                        a.apply(&mut params, k, &veh.nominal);
                        let mut levels = nominal_levels;
                        levels[i] = Some(k as i32);
                        return RunPoint {
                            run_id,
                            vehicle,
                            varied: Some(a.param),
                            variation_pct: Some(a.variation_pct(k, nominal)),
                            levels,
                            sample: None,
                            params,
                        };
                    }
                    rest -= n;
                }
                unreachable!("run_id {run_id} is inside the grid")
            }
            Design::FullFactorial(axes) => {
                let mut levels = vec![None; axes.len()];
                let mut rest = r;
                for (i, a) in axes.iter().enumerate().rev() {
                    let n = a.count() as u64;
                    let k = (rest % n) as usize;
                    rest /= n;
                    a.apply(&mut params, k, &veh.nominal);
                    levels[i] = Some(k as i32);
                }
                RunPoint { run_id, vehicle, varied: None, variation_pct: None, levels, sample: None, params }
            }
            Design::List(points) => {
                for (p, x) in &points[r as usize] {
                    params.set(*p, *x);
                }
                RunPoint {
                    run_id,
                    vehicle,
                    varied: None,
                    variation_pct: None,
                    levels: Vec::new(),
                    sample: None,
                    params,
                }
            }
            Design::Sampled(d) => {
                let built = self.built.as_ref().expect("a sampled design is built");
                let tag = built.apply(d, r, &mut params, &veh.nominal);
                RunPoint {
                    run_id,
                    vehicle,
                    varied: None,
                    variation_pct: None,
                    levels: Vec::new(),
                    sample: Some(tag),
                    params,
                }
            }
        }
    }

    /// The points with run_id in `range`, in order.
    pub fn points(&self, range: std::ops::Range<u64>) -> impl Iterator<Item = RunPoint> + '_ {
        range.map(move |id| self.point(id))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::parse;
    use std::path::Path;

    fn study(yaml: &str) -> Study {
        parse(Path::new("t.yaml"), yaml).unwrap()
    }

    #[test]
    fn one_at_a_time_holds_the_nominal_run_once_per_vehicle() {
        let s = study("name: t\nvehicle: [small, medium]\ndesign:\n  one_at_a_time:\n    b: {span_pct: 15, steps: 11}\n    m: {span_pct: 50, steps: 11}\n");
        let g = Grid::new(&s);
        assert_eq!(g.len(), 2 * 21);
        let nominal = g.point(0);
        assert_eq!(
            (nominal.varied, nominal.variation_pct, nominal.levels.clone()),
            (None, Some(0.0), vec![Some(5), Some(5)])
        );
        let first_b = g.point(1);
        assert_eq!(first_b.varied, Some(Param::CgToRearAxleM));
        assert_eq!(first_b.variation_pct, Some(-15.0));
        // the printed code's formula: 1.6*(1-15/100) + (0*(1.6*(2*15/100)))/10
        assert_eq!(first_b.params.cg_to_rear_axle_m, 1.6 * (1.0 - 15.0 / 100.0));
        // level 5 is nominal and skipped: the sixth b run is level 6
        assert_eq!(g.point(6).levels, vec![Some(6), Some(5)]);
        assert_eq!(g.point(6).variation_pct, Some(3.0));
        assert_eq!(g.point(11).varied, Some(Param::MassKg));
        assert_eq!(g.point(11).params.mass_kg, 500.0);
        assert_eq!(g.point(21).vehicle, 1);
        assert_eq!(g.point(21).params.mass_kg, 1500.0);
    }

    #[test]
    fn full_factorial_varies_the_last_named_parameter_fastest() {
        let s = study("name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 7}\n    sf: {levels: [1.0, 1.41, 1.8]}\n");
        let g = Grid::new(&s);
        assert_eq!(g.len(), 21);
        assert_eq!(g.point(0).levels, vec![Some(0), Some(0)]);
        assert_eq!(g.point(1).levels, vec![Some(0), Some(1)]);
        assert_eq!(g.point(1).params.stability_factor, 1.41);
        assert_eq!(g.point(3).levels, vec![Some(1), Some(0)]);
        assert_eq!(g.point(20).params.mass_kg, 1500.0 * 1.5);
        assert_eq!(g.point(9).params.mass_kg, 1500.0);
    }

    #[test]
    fn the_dissertation_factorial_has_2401_runs() {
        let s = study("name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 7}\n    iz: {span_pct: 50, steps: 7}\n    sf: {span_pct: 50, steps: 7}\n    krs: {span_pct: 50, steps: 7}\n");
        assert_eq!(Grid::new(&s).len(), 2401);
    }

    #[test]
    fn list_points_override_only_the_named_parameters() {
        let s = study("name: t\nvehicle: medium\ndesign:\n  list:\n    - {b: 1.7, m: 1600}\n    - {v: 25}\n");
        let g = Grid::new(&s);
        assert_eq!(g.len(), 2);
        assert_eq!(g.point(0).params.cg_to_rear_axle_m, 1.7);
        assert_eq!(g.point(0).params.yaw_inertia_kgm2, 2200.0);
        assert_eq!(g.point(1).params.speed_mps, 25.0);
        assert_eq!(g.point(1).params.mass_kg, 1500.0);
    }

    #[test]
    fn a_cg_height_axis_holding_the_track_moves_the_stability_factor_inversely() {
        let s = study(
            "name: t\nvehicle: medium\ndesign:\n  one_at_a_time:\n    h: {span_pct: 50, steps: 3, hold_track: true}\n",
        );
        let g = Grid::new(&s);
        let up = g.point(2);
        assert_eq!(up.params.cg_height_m, 0.75);
        assert!((up.params.stability_factor - 1.41 / 1.5).abs() < 1e-15);
        assert!((up.params.track_m() - 1.41).abs() < 1e-15, "the track is held");
        let plain = study("name: t\nvehicle: medium\ndesign:\n  one_at_a_time:\n    h: {span_pct: 50, steps: 3}\n");
        assert_eq!(Grid::new(&plain).point(2).params.stability_factor, 1.41);
    }

    #[test]
    fn an_even_step_count_has_no_nominal_level_and_keeps_every_level() {
        let s = study("name: t\nvehicle: medium\ndesign:\n  one_at_a_time:\n    m: {span_pct: 50, steps: 4}\n");
        let g = Grid::new(&s);
        assert_eq!(g.len(), 5);
        assert_eq!(g.point(0).levels, vec![None]);
        assert_eq!(g.point(4).params.mass_kg, 1500.0 * 1.5);
    }
}
