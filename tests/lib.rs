//! The end-to-end tests live in `end_to_end/` (`cargo test -p aec-tests`);
//! this crate has no library of its own.
