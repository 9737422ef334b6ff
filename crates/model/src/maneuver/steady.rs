//! The `steady_state` maneuver: one trim per run ([`crate::trim`]), its steady responses and the
//! linearization there as the run's step-response data and handling metrics.

use super::handling::HandlingMetrics;
use super::steer::{Maneuver, SteadyFixed};
use crate::params::{Params, GRAVITY_MPS2};
use crate::response::{HandlingMetric, ResponseData};
use crate::simulate::{ModelConfig, RunOutcome, RunStatus};
use crate::trim::{steady_state, TrimStatus, TrimTarget};

/// The trim target of `p` under `fixed`.
fn target(fixed: SteadyFixed, p: &Params) -> TrimTarget {
    match fixed {
        SteadyFixed::RoadWheelAngle => TrimTarget::SteerDeg(p.steer_deg),
        SteadyFixed::SteeringWheelAngle => TrimTarget::SteeringWheelDeg(p.steer_deg),
        SteadyFixed::Radius => TrimTarget::RadiusM(p.radius_m),
        SteadyFixed::LateralAccel => TrimTarget::LateralAccelMps2(p.lateral_accel_mps2),
    }
}

/// The run status of a trim's status: no steady state is `beyond_limit` or `not_converged`.
fn status_of(s: TrimStatus) -> RunStatus {
    match s {
        TrimStatus::Ok => RunStatus::Ok,
        TrimStatus::WheelLift => RunStatus::WheelLift,
        TrimStatus::TwoWheelLift => RunStatus::TwoWheelLift,
        TrimStatus::BeyondLimit => RunStatus::BeyondLimit,
        TrimStatus::NotConverged => RunStatus::NotConverged,
    }
}

/// One `steady_state` run: Vy and Ω as the step's `steady_vy_mps` and `steady_yaw_rate_radps`,
/// the rest of the trim point as metrics; every value null where the trim finds no steady state.
pub(super) fn steady_outcome(p: &Params, model: &ModelConfig, maneuver: &Maneuver) -> (RunOutcome, HandlingMetrics) {
    use HandlingMetric::*;
    let ss = steady_state(p, model, target(maneuver.fixed, p));
    let mut response = ResponseData::missing();
    let mut m = HandlingMetrics::default();
    if let Some(t) = ss.point {
        response.steady_vy_mps = Some(t.vy_mps);
        response.steady_yaw_rate_radps = Some(t.yaw_rate_radps);
        let l = p.wheelbase_m;
        let k = t.understeer_gradient_rad_per_mps2;
        let values = [
            (SteadySteer, Some(t.steer_rad.to_degrees())),
            (SteadyLateralAccel, Some(t.lateral_accel_mps2)),
            (Sideslip, Some(t.sideslip_rad.to_degrees())),
            (SteadyRadius, Some(t.radius_m)),
            (SteadyYawRateGain, Some(t.yaw_rate_radps / t.steer_rad)),
            (SteadyLateralAccelGain, Some(t.lateral_accel_mps2 / t.steer_rad)),
            (UndersteerGradientRadPerMps2, Some(k)),
            (UndersteerGradientDegPerG, Some(k.to_degrees() * GRAVITY_MPS2)),
            (CharacteristicSpeed, t.characteristic_speed_mps(l)),
            (CriticalSpeed, t.critical_speed_mps(l)),
            (NaturalFrequency, t.modes.natural_frequency_radps),
            (DampingRatio, t.modes.damping_ratio),
            (Stable, Some(if t.stable() { 1.0 } else { 0.0 })),
        ];
        for (metric, v) in values {
            m.set(metric, v);
        }
        let wheels = [
            (SlipAngleFl, NormalLoadFl, LateralForceFl),
            (SlipAngleFr, NormalLoadFr, LateralForceFr),
            (SlipAngleRr, NormalLoadRr, LateralForceRr),
            (SlipAngleRl, NormalLoadRl, LateralForceRl),
        ];
        for (k, (slip, load, force)) in wheels.into_iter().enumerate() {
            m.set(slip, Some(t.slip_angle_rad[k].to_degrees()));
            m.set(load, Some(t.normal_load_n[k]));
            m.set(force, Some(t.lateral_force_n[k]));
        }
    }
    (RunOutcome { status: status_of(ss.status), status_time_s: None, response }, m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maneuver::run::{simulate_maneuver, simulate_many_maneuvers};
    use crate::maneuver::steer::ManeuverKind;
    use crate::params::Preset;
    use crate::tire::TireModel;
    use crate::Engine;
    use latdyn_core::Named;

    fn steady(fixed: SteadyFixed) -> Maneuver {
        Maneuver { kind: ManeuverKind::SteadyState, fixed, ..Maneuver::default() }
    }

    /// Each fixed quantity lands on its value, the columns are the trim point's, and a steering-wheel
    /// angle is the road-wheel angle times the steering ratio.
    #[test]
    fn a_steady_state_run_holds_its_fixed_value_and_writes_the_trim_point() {
        for tire in [TireModel::Piecewise, TireModel::MagicFormula] {
            let model = ModelConfig { tire, ..ModelConfig::default() };
            for &preset in Preset::ALL {
                let p = Params { steer_deg: 1.5, radius_m: -80.0, lateral_accel_mps2: 4.0, ..preset.params() };
                let get = |f: SteadyFixed, q: &Params| simulate_maneuver(q, &model, &steady(f)).unwrap();
                let road = get(SteadyFixed::RoadWheelAngle, &p);
                let m = |o: &crate::maneuver::ManeuverOutcome, x: HandlingMetric| o.metrics.get(x).unwrap();
                assert_eq!(road.outcome.status, RunStatus::Ok, "{preset} {tire}");
                // deg → rad → deg: the input back within the round trip's rounding
                assert!((m(&road, HandlingMetric::SteadySteer) - 1.5).abs() <= 2.0 * f64::EPSILON * 1.5);
                let point = steady_state(&p, &model, TrimTarget::SteerDeg(1.5)).point.unwrap();
                assert_eq!(road.outcome.response.steady_vy_mps, Some(point.vy_mps));
                assert_eq!(road.outcome.response.steady_yaw_rate_radps, Some(point.yaw_rate_radps));
                assert_eq!(m(&road, HandlingMetric::NormalLoadRl), point.normal_load_n[3]);
                assert_eq!(m(&road, HandlingMetric::LateralForceFl), point.lateral_force_n[0]);
                assert_eq!(
                    m(&road, HandlingMetric::UndersteerGradientRadPerMps2),
                    point.understeer_gradient_rad_per_mps2
                );
                assert_eq!(m(&road, HandlingMetric::Stable), 1.0);
                // the loads carry the weight
                let loads: f64 = point.normal_load_n.iter().sum();
                assert!((loads - p.mass_kg * GRAVITY_MPS2).abs() < 1e-6 * loads, "{loads}");
                let sw = Params { steer_deg: 1.5 * p.steering_ratio, ..p };
                let wheel = get(SteadyFixed::SteeringWheelAngle, &sw);
                let rel = |a: f64, b: f64| ((a - b) / b).abs();
                assert!(rel(m(&wheel, HandlingMetric::SteadySteer), 1.5) < 1e-14);
                let radius = get(SteadyFixed::Radius, &p);
                assert!(rel(m(&radius, HandlingMetric::SteadyRadius), -80.0) < 1e-12, "{preset} {tire}");
                assert!(radius.outcome.response.steady_yaw_rate_radps.unwrap() < 0.0);
                let accel = get(SteadyFixed::LateralAccel, &p);
                assert!(rel(m(&accel, HandlingMetric::SteadyLateralAccel), 4.0) < 1e-12, "{preset} {tire}");
            }
        }
    }

    /// Past the limit a steady state says so and gives no number; the runs through the engines'
    /// entry point are the one-run results bit for bit.
    #[test]
    fn beyond_the_limit_a_steady_state_run_is_beyond_limit_with_every_value_null() {
        let model = ModelConfig { tire: TireModel::MagicFormula, ..ModelConfig::default() };
        let m = steady(SteadyFixed::LateralAccel);
        let points: Vec<Params> = [2.0, 6.0, 12.0, 30.0]
            .iter()
            .map(|&a| Params { lateral_accel_mps2: a, ..Preset::Medium.params() })
            .collect();
        let one: Vec<_> = points.iter().map(|p| simulate_maneuver(p, &model, &m).unwrap()).collect();
        for &engine in Engine::ALL.iter().filter(|e| e.available()) {
            assert_eq!(simulate_many_maneuvers(&points, &model, &m, engine), one, "{engine}");
        }
        for o in &one[2..] {
            assert_eq!(o.outcome.status, RunStatus::BeyondLimit);
            assert_eq!(o.outcome.response, ResponseData::missing());
            assert!(o.metrics.0.iter().all(Option::is_none), "{:?}", o.metrics);
        }
        assert_eq!(one[0].outcome.status, RunStatus::Ok);
    }
}
