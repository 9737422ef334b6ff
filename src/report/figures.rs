//! Figures (PNG and SVG) with plotters. Being written.
