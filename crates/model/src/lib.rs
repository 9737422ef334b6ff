//! The vehicle model: parameters, tire curves, equations of motion, integrators, response data,
//! the lock-step batch engines and the linear (bicycle) model. No I/O, no tables.
//!
//! ```
//! use latdyn_model::{simulate, ModelConfig, Preset};
//! let out = simulate(&Preset::Medium.params(), &ModelConfig::default()).unwrap();
//! assert!(out.response.steady_yaw_rate_radps.unwrap() > 0.0);
//! ```

pub mod batch;
pub mod dynamics;
pub mod integrator;
pub mod lanes;
pub mod linear;
pub mod maneuver;
pub mod metrics;
pub mod params;
pub mod simulate;
pub mod tire;

pub use batch::Engine;
pub use dynamics::Formulation;
pub use integrator::Integrator;
pub use maneuver::{HandlingMetric, HandlingMetrics, Maneuver, ManeuverKind, ManeuverOutcome, SteerTable};
pub use metrics::{MetricsDef, Response, ResponseData, RESPONSE_NAMES};
pub use params::{Param, Params, Preset};
pub use simulate::{simulate, simulate_traced, ModelConfig, RunOutcome, RunStatus};
pub use tire::TireModel;

use latdyn_core::Named;

macro_rules! named {
    ($($t:ty),*) => {$(
        impl Named for $t {
            const ALL: &'static [Self] = &<$t>::ALL;
            fn name(self) -> &'static str { <$t>::name(self) }
        }
    )*};
}
named!(ManeuverKind, Engine, Formulation, Integrator, MetricsDef, Preset, RunStatus, TireModel);
