//! Experiments: grids of runs on a local pool or Slurm (`aec grid`), their
//! learning curves (`aec plot`) and the paper's tables (`aec table`).
//!
//! A grid file expands into runs ([`plan`]); the grid's folder holds one
//! run folder per run and the manifest ([`manifest`]); a run folder says
//! whether its run is finished, resumable or failed ([`run_state`]); both
//! backends ([`local`], [`slurm`]) run each run as `aec grid exec`
//! ([`exec`]), which trains or resumes it; [`export`] copies the finished
//! runs' small files for committing.

pub mod curves;
pub mod exec;
pub mod export;
pub mod grid_file;
pub mod local;
pub mod lock;
pub mod manifest;
pub mod plan;
pub mod plot;
pub mod run_state;
pub mod slurm;
pub mod stats;
pub mod status;
pub mod table;
