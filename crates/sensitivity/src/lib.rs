//! Designs of experiments and global sensitivity estimators, as plain numerics on the unit cube
//! (designs) and on response vectors in run order (estimators): latdyn's counterpart of SALib's
//! `sample` and `analyze` and of pyDOE3. Nothing here knows a vehicle or a file.

pub mod lhs;
pub mod morris;
pub mod morris_indices;
pub mod rsm;
pub mod saltelli;
pub mod sobol_indices;
pub mod sobol_seq;

/// A design that cannot be built as asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("needs at least {min} factors, got {got}")]
    TooFewFactors { min: usize, got: usize },
    #[error("{factors} factors need a Sobol' sequence of dimension {dimension}, above the {max} this build carries")]
    DimensionTooHigh { factors: usize, dimension: usize, max: usize },
    #[error("n = {n} must be a power of two (Sobol' points are balanced only in blocks of 2^k)")]
    NotPowerOfTwo { n: u64 },
    #[error("{what} = {value} is out of range: {reason}")]
    OutOfRange { what: &'static str, value: f64, reason: &'static str },
}
