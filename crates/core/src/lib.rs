//! What every stage of latdyn shares: the error type (with its exit code) and name lookup.
//!
//! ```
//! use latdyn_core::{nearest, Error};
//! assert_eq!(nearest("thesys", ["thesis", "corrected"]), Some("thesis"));
//! assert_eq!(Error::Usage("bad".into()).exit_code(), 2);
//! ```

pub mod error;
pub mod names;

pub use error::{Error, Result};
pub use names::{edit_distance, nearest, Named};
/// For [`named_by_strum!`]: the derives' traits, under the path the macro names.
pub use strum;
