//! Designs of experiments and global sensitivity estimators, as plain numerics on the unit cube
//! (designs) and on response vectors in run order (estimators): latdyn's counterpart of SALib's
//! `sample` and `analyze` and of pyDOE3. Nothing here knows a vehicle or a file.
//!
//! ```
//! use latdyn_sensitivity::saltelli::SaltelliDesign;
//! use latdyn_sensitivity::sobol_indices::{sobol, Bootstrap};
//! // y = 4·x0 + x1 on the unit square: S1 = ST = (16/17, 1/17), no interaction
//! let design = SaltelliDesign::new(2, 1024, false, Some(1)).unwrap();
//! let mut x = [0.0; 2];
//! let y: Vec<f64> = (0..design.len()).map(|r| { design.run(r, &mut x); 4.0 * x[0] + x[1] }).collect();
//! let s = sobol(&y, 2, false, &Bootstrap::default()).unwrap();
//! assert!((s.first[0].estimate - 16.0 / 17.0).abs() < 0.01 && (s.total[1].estimate - 1.0 / 17.0).abs() < 0.01);
//! ```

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
