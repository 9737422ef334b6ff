//! The vehicle model: parameters, tire curves, equations of motion, integrators, response data.

pub mod batch;
pub mod dynamics;
pub mod integrator;
pub mod lanes;
pub mod linear;
pub mod metrics;
pub mod params;
pub mod simulate;
pub mod tire;

pub use batch::Engine;
pub use dynamics::Formulation;
pub use integrator::Integrator;
pub use metrics::{MetricsDef, ResponseData, RESPONSE_NAMES};
pub use params::{Param, Params, Preset};
pub use simulate::{simulate, simulate_traced, ModelConfig, RunOutcome, RunStatus};
pub use tire::TireModel;
