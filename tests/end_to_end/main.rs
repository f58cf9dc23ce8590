//! The toolkit's end-to-end tests, as one test binary (one link instead of
//! one per file): the `aec` binary of this build on the native tasks and
//! the gymnasium bridge, the behaviour fixtures, learning tests, messages,
//! grids on the local pool and Slurm, the book's commands, the Results
//! chapter's tables and figures.
//!
//! Run them with `cargo nextest run -p aec-tests` (a process per test, two
//! at a time on two cores) after `cargo build -p aec-cli`, or with the
//! rest of the workspace (`scripts/test`).

mod architecture;
mod behaviour;
mod book_commands;
mod common;
mod config_fuzz;
mod constraints_hold;
mod grid_local;
mod grid_slurm;
mod gym;
mod gym_presets;
mod interrupts;
mod messages;
mod on_policy;
mod precision;
mod results;
mod table_plot;
mod videos;
