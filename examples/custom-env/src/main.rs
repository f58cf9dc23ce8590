//! `my-aec-env`: the toolkit's command line with this crate's environment
//! linked in.
//!
//! `cargo run -p my-aec-envs --bin my-aec-env -- train examples/custom-env/configs/sac_cart_wall.yaml`

fn main() -> std::process::ExitCode {
    // Without a reference to the crate, the linker would drop it and
    // `cart_wall` would vanish from the registry.
    my_aec_envs::link();
    aec_cli::run(std::env::args_os())
}
