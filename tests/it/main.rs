//! The integration tests, one binary: it links the workspace once.

mod batch;
mod closed_loop;
#[allow(dead_code)]
mod common;
mod derivatives;
mod division;
mod engine;
mod figures;
mod fmvss126;
mod fuzz_spec;
mod handling_diagram;
mod maneuvers;
mod nist_longley;
mod oracle;
mod outputs;
mod regression;
mod relaxation;
mod reliability;
mod reproduction;
mod response_signs;
mod sensitivity;
mod slurm;
mod snapshots;
mod steady_state;
mod studies;
mod tires;
