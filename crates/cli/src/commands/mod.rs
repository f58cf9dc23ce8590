//! One module per verb.

/// `println!` to stdout that returns the write's error instead of
/// panicking: `aec plugins | head` closes the pipe early, and the CLI then
/// stops quietly (see [`crate::run`]).
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*)?
    }};
}

pub mod bench;
pub mod grid;
pub mod plot;
pub mod plugins;
pub mod summarize;
pub mod table;
pub mod theory;
pub mod train;
