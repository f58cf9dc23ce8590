//! The `aec` binary.

fn main() -> std::process::ExitCode {
    aec_cli::run(std::env::args_os())
}
