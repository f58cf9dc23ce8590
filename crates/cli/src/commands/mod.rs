//! One module per verb.

pub mod bench;
pub mod plugins;
pub mod summarize;
pub mod theory;
pub mod train;
