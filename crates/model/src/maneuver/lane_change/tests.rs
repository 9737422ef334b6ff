use super::*;
use crate::maneuver::run::{max_passing_speed, simulate_maneuver, simulate_maneuver_traced};
use crate::maneuver::steer::{ManeuverKind, SpeedBracket};
use crate::params::{Param, Preset};
use crate::path::CourseKind;
use crate::simulate::ModelConfig;
use crate::{Formulation, Integrator, MetricsDef, TireModel};

const CORRECTED_RK4: ModelConfig = ModelConfig {
    formulation: Formulation::Corrected,
    tire: TireModel::Piecewise,
    integrator: Integrator::Rk4,
    metrics: MetricsDef::Iso7401,
};

fn course_run(kind: ManeuverKind, p: &Params) -> (HandlingMetrics, Signals) {
    let maneuver = Maneuver { kind, ..Maneuver::default() };
    let mut q = *p;
    q.duration_s = maneuver.default_duration_s(&q).unwrap();
    let (out, sig) = simulate_maneuver_traced(&q, &CORRECTED_RK4, &maneuver).unwrap();
    assert_eq!(out.outcome.status, RunStatus::Ok, "{kind} at {} m/s", p.speed_mps);
    (out.metrics, sig)
}

#[test]
fn on_a_straight_path_the_driver_never_steers() {
    let path = PathTable::new(vec![0.0, 500.0], vec![0.0, 0.0]).unwrap();
    let maneuver = Maneuver { kind: ManeuverKind::PathFollowing, path: Some(Arc::new(path)), ..Maneuver::default() };
    let p = Params { duration_s: 5.0, ..Preset::Medium.params() };
    let (out, sig) = simulate_maneuver_traced(&p, &CORRECTED_RK4, &maneuver).unwrap();
    assert!(sig.steer_rad.iter().chain(&sig.lateral_position_m).chain(&sig.heading_rad).all(|&x| x == 0.0));
    assert_eq!(out.metrics.get(HandlingMetric::MaxPathDeviation), Some(0.0));
    // X advances at V
    assert!((sig.longitudinal_position_m[sig.len() - 1] - 100.0).abs() < 1e-9);
}

/// Y by trapezoids over the recorded Vy and Ω (how latdyn summed it before the pose was a state).
fn trapezoid_y(sig: &Signals) -> Vec<f64> {
    let h = sig.h;
    let mut psi = vec![0.0; sig.len()];
    let mut y = vec![0.0; sig.len()];
    let rate = |i: usize, psi: f64| {
        let vx = (sig.speed_mps * sig.speed_mps - sig.vy_mps[i] * sig.vy_mps[i]).sqrt();
        vx * psi.sin() + sig.vy_mps[i] * psi.cos()
    };
    for i in 1..sig.len() {
        psi[i] = psi[i - 1] + 0.5 * h * (sig.yaw_rate_radps[i - 1] + sig.yaw_rate_radps[i]);
        y[i] = y[i - 1] + 0.5 * h * (rate(i - 1, psi[i - 1]) + rate(i, psi[i]));
    }
    y
}

#[test]
fn the_pose_as_states_moves_the_sine_with_dwell_displacement_by_micrometres() {
    let maneuver = Maneuver { kind: ManeuverKind::SineWithDwell, ..Maneuver::default() };
    for model in [CORRECTED_RK4, ModelConfig::THESIS] {
        for preset in [Preset::Small, Preset::Medium, Preset::Suv] {
            let mut p = Params { steer_deg: 5.0, ..preset.params() };
            p.duration_s = maneuver.default_duration_s(&p).unwrap();
            let (out, sig) = simulate_maneuver_traced(&p, &model, &maneuver).unwrap();
            let old = sig.at(&trapezoid_y(&sig), 1.07).unwrap();
            let new = out.metrics.get(HandlingMetric::LateralDisplacement).unwrap();
            eprintln!(
                "{} {preset}: displacement {new:.9} m, by trapezoids {old:.9} m, moved {:.2e} m",
                model.label(),
                new - old
            );
            assert!((new - old).abs() < 1e-5 && new.abs() > 0.5, "{new} {old}");
        }
    }
}

#[test]
fn a_body_held_off_centre_hits_exactly_the_cone_pairs_it_overlaps() {
    // straight at Y = 0.3 m through ISO 3888-1 (W = 1.8 m): the body's left side at 1.2 m is past the
    // first section's left cones (1.115 m) and its right side (−0.6 m) short of the second's right
    // cones (2.385 m); the last section (left cones at 1.475 m) it clears: 6 + 10 pairs
    let p = Preset::Medium.params();
    let course = Course::new(CourseKind::Iso3888_1, p.vehicle_width_m);
    let n = 1000;
    let sig = Signals {
        h: 0.01,
        speed_mps: 20.0,
        longitudinal_position_m: (0..=n).map(|i| -10.0 + 0.15 * i as f64).collect(),
        lateral_position_m: vec![0.3; n + 1],
        heading_rad: vec![0.0; n + 1],
        ..Signals::default()
    };
    assert_eq!(course.cone_pairs().len(), 6 + 10 + 6);
    assert_eq!(cones_hit(&course, &p, &sig), 16);
    let centred = Signals { lateral_position_m: vec![0.0; n + 1], ..sig.clone() };
    assert_eq!(cones_hit(&course, &p, &centred), 10, "only the second section's pairs");
}

#[test]
fn the_medium_car_passes_iso3888_1_at_45_kmh_and_hits_cones_at_100_kmh() {
    let p = Preset::Medium.params();
    let (slow, sig) = course_run(ManeuverKind::Iso3888_1, &Params { speed_mps: 45.0 / 3.6, ..p });
    assert_eq!(slow.get(HandlingMetric::ConesHit), Some(0.0), "{slow:?}");
    assert_eq!(slow.get(HandlingMetric::Passed), Some(1.0));
    // the car ends in the last section's lane, on the path
    let last = sig.len() - 1;
    assert!((sig.lateral_position_m[last] - Course::new(CourseKind::Iso3888_1, 1.8).gates[2].centre_m()).abs() < 0.2);
    let (fast, _) = course_run(ManeuverKind::Iso3888_1, &Params { speed_mps: 100.0 / 3.6, ..p });
    assert!(fast.get(HandlingMetric::ConesHit).unwrap() > 0.0, "{fast:?}");
    assert_eq!(fast.get(HandlingMetric::Passed), Some(0.0));
    assert!(fast.get(HandlingMetric::MaxPathDeviation) > slow.get(HandlingMetric::MaxPathDeviation));
}

#[test]
fn the_passing_speed_does_not_depend_on_the_bracket_beyond_its_resolution() {
    for kind in [ManeuverKind::Iso3888_1, ManeuverKind::Iso3888_2] {
        let maneuver = Maneuver { kind, ..Maneuver::default() };
        let p = Preset::Medium.params();
        let speeds: Vec<f64> = [(8.0, 45.0), (12.0, 38.0), (5.0, 60.0)]
            .into_iter()
            .map(|(from_mps, to_mps)| {
                let bracket = SpeedBracket { from_mps, to_mps, resolution_mps: 0.1 };
                max_passing_speed(&p, &CORRECTED_RK4, &maneuver, bracket).unwrap()
            })
            .collect();
        eprintln!("{kind}: passing speeds {speeds:?} m/s");
        assert!(speeds.iter().all(|v| (v - speeds[0]).abs() <= 0.1 && *v > 8.0 && *v < 38.0), "{speeds:?}");
        // it passes there and fails a resolution above
        let at = |v: f64| {
            let q = Params { speed_mps: v, ..p };
            course_run(kind, &q).0.get(HandlingMetric::Passed)
        };
        assert_eq!((at(speeds[0]), at(speeds[0] + 0.1)), (Some(1.0), Some(0.0)));
    }
}

#[test]
fn a_closed_loop_is_refused_under_the_printed_integrator_lagged_tires_and_a_body_wider_than_the_lane() {
    let maneuver = Maneuver { kind: ManeuverKind::Iso3888_2, ..Maneuver::default() };
    let tableless = Maneuver { kind: ManeuverKind::PathFollowing, ..Maneuver::default() };
    assert!(simulate_maneuver(&Preset::Medium.params(), &CORRECTED_RK4, &tableless).is_err());
    let why = maneuver.refusal(&ModelConfig::THESIS).unwrap();
    assert!(why.contains("needs integrator rk4"), "{why}");
    assert!(simulate_maneuver(&Preset::Medium.params(), &ModelConfig::THESIS, &maneuver).is_err());
    let wide = Params { vehicle_width_m: 3.1, ..Preset::Medium.params() };
    let problems = maneuver.problems(&wide);
    assert_eq!(problems[0].0, Param::VehicleWidthM, "{problems:?}");
    assert!(problems[0].1.contains("narrowest lane, 3.000 m"), "{problems:?}");
    let lagged = Params { relaxation_length_m: 0.5, ..Preset::Medium.params() };
    assert_eq!(maneuver.problems(&lagged)[0].0, Param::RelaxationLengthM);
    let negative = Params { driver_preview_s: 0.0, ..Preset::Medium.params() };
    assert!(negative.problems().iter().any(|(p, m)| *p == Param::DriverPreviewS && m.contains("> 0")));
}

#[test]
fn the_passing_speed_falls_as_the_yaw_damping_worsens() {
    // Iz raised from 0.7 to 1.3 times the medium car's: the bicycle model's yaw damping ratio ζ at
    // 15 m/s drops, and the highest ISO 3888-1 passing speed with it (softer rear tires, 1.3 to 1.15
    // times nominal, lower ζ by only 0.0007 and the passing speed rises: ζ is not the whole story)
    let maneuver = Maneuver { kind: ManeuverKind::Iso3888_1, ..Maneuver::default() };
    let bracket = SpeedBracket { from_mps: 5.0, to_mps: 45.0, resolution_mps: 0.05 };
    let mut last = (f64::INFINITY, f64::INFINITY);
    for f in [0.7, 0.85, 1.0, 1.15, 1.3] {
        let p = Params { yaw_inertia_kgm2: f * 2200.0, ..Preset::Medium.params() };
        let zeta = crate::linear::modes(&crate::linear::bicycle(&Params { speed_mps: 15.0, ..p }, 1.0).a)
            .damping_ratio
            .unwrap();
        let v = max_passing_speed(&p, &CORRECTED_RK4, &maneuver, bracket).unwrap();
        eprintln!("Iz × {f}: ζ(15 m/s) = {zeta:.4}, passing speed {v:.2} m/s ({:.1} km/h)", 3.6 * v);
        assert!(zeta < last.0 && v < last.1, "Iz × {f}: ζ {zeta} after {}, {v} m/s after {} m/s", last.0, last.1);
        last = (zeta, v);
    }
}
