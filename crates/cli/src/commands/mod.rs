//! One module per verb.

pub mod bench;
pub mod plugins;
pub mod train;
