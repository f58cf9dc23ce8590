//! `my-aec`: the toolkit's command line with this crate's plugins linked in.
//!
//! `cargo run -p my-aec-plugins --bin my-aec -- plugins`

// ANCHOR: main
fn main() -> std::process::ExitCode {
    // Without a reference to the crate, the linker would drop it and its
    // plugins would vanish from the registry.
    my_aec_plugins::link();
    aec_cli::run(std::env::args_os())
}
// ANCHOR_END: main
