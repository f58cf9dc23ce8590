//! `aec plugins [--json]`.

use aec_core::registry::Role;

/// `aec plugins`.
#[derive(Debug, clap::Args)]
pub struct PluginsArgs {
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Prints every registered plugin, grouped by role.
pub fn run(args: PluginsArgs) -> anyhow::Result<()> {
    let listed = aec_lab::plugins::listing();
    if args.json {
        out!("{}", serde_json::to_string_pretty(&listed)?);
        return Ok(());
    }
    // Names from a user's crate may be longer than the built-in ones.
    let width = listed.iter().map(|p| p.name.len()).max().unwrap_or(0);
    for role in Role::ALL {
        out!("{role}");
        for p in listed.iter().filter(|p| p.role == role) {
            out!("  {:<width$} {}", p.name, p.summary);
            for line in p.default_yaml.lines() {
                out!("  {:<width$}   {line}", "");
            }
        }
        out!();
    }
    Ok(())
}
