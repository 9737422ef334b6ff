//! The vehicle model: parameters, tire curves, equations of motion, integrators, response data,
//! the lock-step batch engines and the linear (bicycle) model. No I/O, no tables.
//!
//! ```
//! use latdyn_model::{simulate, ModelConfig, Preset};
//! let out = simulate(&Preset::Medium.params(), &ModelConfig::default()).unwrap();
//! assert!(out.response.steady_yaw_rate_radps.unwrap() > 0.0);
//! ```
//!
//! Every closed set of names (`Engine`, `Formulation`, `Param`, `RunStatus`, ...) is declared
//! once, on its enum (strum's derives): its variants are [`Named::ALL`] in declaration order,
//! its names [`Named::name`], `Display` and `FromStr`, and serde's where it derives serde.

mod batch;
mod closed_loop;
mod dual;
mod dynamics;
#[cfg(test)]
mod file_tire_checks;
mod integrator;
mod lanes;
mod linear;
mod maneuver;
mod metrics;
mod params;
mod path;
mod pose;
mod relaxation;
mod response;
mod simulate;
mod steering;
mod sweep;
mod tire;
mod trim;

pub use batch::{simulate_many, Engine, Workspace};
pub use dynamics::{friction_coefficient, tire_lateral_force, Formulation};
pub use integrator::Integrator;
pub use latdyn_core::Named;
pub use linear::{
    bicycle, characteristic_speed, linearize, modes, relaxed_frequency_response, understeer_gradient,
    FrequencyResponse, LinearModel, Modes, TransferFunction,
};
pub use maneuver::{derivative_refusal, response_derivatives, DerivativeError, ResponseDerivatives, RunDerivatives};
pub use maneuver::{
    maneuver_lagged_slips, max_passing_speed, simulate_maneuver, simulate_maneuver_traced, simulate_many_maneuvers,
    HandlingMetrics, Maneuver, ManeuverKind, ManeuverOutcome, Signals, SpeedBracket, SteadyFixed, SteerTable,
    DEFAULT_RAMP_RATE_DEGPS,
};
pub use maneuver::{
    swd_commanded_amplitude_deg, swd_displacement_limit_m, swd_final_amplitude_deg, swd_run_passes, swd_series_scales,
    swd_series_verdict, SWD_DISPLACEMENT_FROM_A, SWD_GVWR_THRESHOLD_KG,
};
pub use metrics::{MetricsDef, THESIS_WINDOW_S};
pub use params::{AxleTires, Param, Params, Preset, GRAVITY_MPS2};
pub use path::{Course, CourseKind, Gate, PathTable, CONE_SPACING_M};
pub use response::{HandlingMetric, Response, ResponseData, RESPONSE_NAMES};
pub use simulate::{
    simulate, simulate_traced, trace_columns, ModelConfig, RunOutcome, RunStatus, SimulateError, TraceEval, TraceSample,
};
pub use steering::SteeringRatioTable;
pub use sweep::{handling_sweep, HandlingSweep, Sweep};
pub use tire::{magic_formula, piecewise, LateralCoefficients, MfVersion, TireFile, TireModel, TireScaling, TireSide};
pub use trim::{
    critical_speed_mps, steady_state, steady_state_derivatives, SteadyResponse, SteadyState, TrimPoint, TrimStatus,
    TrimTarget,
};

/// Forward-mode dual numbers implementing [`Real`]: the physics' exact derivatives.
pub use dual::Dual;

/// The lane arithmetic the engines compute with: W runs as one value, and the division by a
/// shared divisor (Markstein's correction); public for the property tests of its exactness.
pub use lanes::{markstein_div, Divisor, Lanes, Real, SHARED_DIVIDEND_RANGE, SHARED_DIVISOR_RANGE};

#[cfg(test)]
mod tests {
    use super::*;

    /// Every variant's name is its `Display`, parses back through `FromStr` and `Named`, and (for
    /// the enums serde reads and writes) is serde's name too.
    macro_rules! names_agree {
        ($($t:ty),*) => {$(
            for &v in <$t as Named>::ALL {
                assert_eq!(v.to_string(), v.name(), "{v:?}");
                assert_eq!(v.name().parse::<$t>().ok(), Some(v), "{v:?}");
                assert_eq!(<$t>::from_name(&v.name().to_uppercase()), Ok(v), "{v:?}");
            }
        )*};
    }
    macro_rules! serde_names_agree {
        ($($t:ty),*) => {$(
            for &v in <$t as Named>::ALL {
                assert_eq!(serde_json::to_value(v).unwrap(), serde_json::json!(v.name()), "{v:?}");
                assert_eq!(serde_json::from_value::<$t>(serde_json::json!(v.name())).unwrap(), v, "{v:?}");
            }
        )*};
    }

    #[test]
    fn every_enum_has_one_name_per_variant_for_display_parsing_and_serde() {
        names_agree!(Engine, Formulation, HandlingMetric, Integrator, ManeuverKind, MetricsDef, Param, Preset);
        names_agree!(RunStatus, SteadyFixed, TireModel);
        serde_names_agree!(Engine, Formulation, Integrator, MetricsDef, RunStatus, TireModel);
        for &p in Param::ALL {
            assert_eq!(serde_json::to_value(p).unwrap(), serde_json::json!(p.name()), "{p:?}");
        }
    }

    #[test]
    fn run_statuses_are_listed_mildest_first_as_the_manifest_counts_them() {
        use RunStatus::*;
        assert_eq!(RunStatus::ALL, [Ok, WheelLift, TwoWheelLift, BeyondLimit, NotConverged, NonFinite]);
        assert_eq!(
            RunStatus::ALL.iter().map(|s| s.name()).collect::<Vec<_>>().join(","),
            "ok,wheel_lift,two_wheel_lift,beyond_limit,not_converged,non_finite"
        );
    }
}
