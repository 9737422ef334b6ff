//! Maneuvers: the steer input δ(t) of the standard open-loop tests (ISO 7401 step and sine,
//! ISO 4138 ramp, FMVSS 126 sine with dwell, a tabulated steer), integrated by the same physics
//! as the step steer, with the signals (a_y, ψ, lateral position, road-wheel and steering-wheel
//! angle) every run records for its handling metrics.
//!
//! `steer` holds the inputs and profiles, `signals` what a run records, `run` the run functions
//! (one run, W in lock-step, many through the engines' dispatcher), `handling` the metrics,
//! `steady` the `steady_state` kind's trim per run, `lane_change` the closed-loop kinds' paths,
//! courses and cones, `derivatives` the responses' exact derivatives through the same code in
//! dual numbers.

mod derivatives;
mod handling;
mod lane_change;
mod run;
mod signals;
mod steady;
mod steer;

pub use derivatives::{derivative_refusal, response_derivatives, DerivativeError, ResponseDerivatives, RunDerivatives};
pub use handling::{
    swd_commanded_amplitude_deg, swd_displacement_limit_m, swd_final_amplitude_deg, swd_run_passes, swd_series_scales,
    swd_series_verdict, HandlingMetrics, SWD_DISPLACEMENT_FROM_A, SWD_GVWR_THRESHOLD_KG,
};
pub use run::{
    maneuver_lagged_slips, max_passing_speed, simulate_maneuver, simulate_maneuver_traced, simulate_many_maneuvers,
    ManeuverOutcome,
};
pub use signals::Signals;
pub use steer::{Maneuver, ManeuverKind, SpeedBracket, SteadyFixed, SteerTable, DEFAULT_RAMP_RATE_DEGPS};
