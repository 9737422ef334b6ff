//! Regression: the least-squares core and the models of the dissertation (simple, semi-log,
//! multiple, cross products).

pub mod ols;
