//! The command line end to end: every test of the built `handsynth` binary, one module a
//! subject, in one test binary (one link, and `common`'s answers of the slow pure commands
//! shared between modules). Run one subject with `cargo test -p handsynth-cli --test cli
//! <module>::`, e.g. `readme::`.

mod common;

mod actuation;
mod atlas;
mod bad_input;
mod chart;
mod commands;
mod formats;
mod hands;
mod limits;
mod optimize;
mod orientation_command;
mod output_files;
mod readme;
mod report;
mod screw_commands;
mod serve;
mod snapshots;
mod total_orientation_command;
mod workspace_commands;
