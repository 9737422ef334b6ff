//! Maneuvers: the steer input δ(t) of the standard open-loop tests (ISO 7401 step and sine,
//! ISO 4138 ramp, FMVSS 126 sine with dwell, a tabulated steer), integrated by the same physics
//! as the step steer, with the signals (a_y, ψ, lateral position, road-wheel and steering-wheel
//! angle) every run records for its handling metrics.
//!
//! `steer` holds the inputs and profiles, `signals` what a run records, `run` the run functions
//! (one run, W in lock-step, many through the engines' dispatcher), `handling` the metrics.

mod handling;
mod run;
mod signals;
mod steer;

pub use crate::response::HandlingMetric;
pub use handling::{first_harmonics, sine_window, swd_displacement_limit_m, wrap_deg, HandlingMetrics, SWD_LIMITS};
pub use run::{
    run_signals, simulate_maneuver, simulate_maneuver_lanes, simulate_maneuver_traced, simulate_many_maneuvers,
    slowly_increasing_steer_deg, ManeuverOutcome,
};
pub use signals::Signals;
pub use steer::{
    sine_settle_s, swd_completion_s, time_constant_s, Maneuver, ManeuverKind, SteerProfile, SteerTable,
    DEFAULT_RAMP_RATE_DEGPS, RAMP_LINEAR_LIMIT_G, RAMP_SETTLE_S, SINE_FIT_PERIODS, SINE_SETTLE_TIME_CONSTANTS,
    SIS_DURATION_S, SIS_FIT_RANGE_G, SIS_STEERING_WHEEL_RATE_DEGPS, SWD_AFTER_COMPLETION_S, SWD_CHECK_TIMES_S,
    SWD_DISPLACEMENT_TIME_S,
};
