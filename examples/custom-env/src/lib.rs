//! An example environment crate: one native CMDP, `cart_wall`, registered
//! with the toolkit's registry from outside it.
//!
//! A binary that should know the environment calls [`link`] once, so the
//! linker keeps this crate and its registration (see `src/main.rs`).

pub mod cart_wall;

pub use cart_wall::{CartWall, CartWallConfig};

/// Keeps this crate's registrations in the binary that calls it.
pub fn link() {}
