//! What the examples share: the preset paths, their two command-line flags
//! (`--steps N`, `--out DIR`), and how a run that was interrupted ends.

use std::path::{Path, PathBuf};

use aec_train::Outcome;

/// `examples/configs/<task>/<algorithm>.yaml`.
pub fn preset(task: &str, algorithm: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("configs")
        .join(task)
        .join(format!("{algorithm}.yaml"))
}

/// An example's flags: `--steps N` (the budget) and `--out DIR` (the run
/// folder; by default the first free one of `runs/<name>`, `runs/<name>-2`,
/// …, so running an example twice never collides).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExampleArgs {
    pub steps: Option<usize>,
    pub out: PathBuf,
}

impl ExampleArgs {
    /// Parses `args` (without the program name) for the example `name`.
    pub fn parse(name: &str, args: impl IntoIterator<Item = String>) -> anyhow::Result<Self> {
        let (mut steps, mut out) = (None, None);
        let mut args = args.into_iter();
        while let Some(flag) = args.next() {
            let mut value = || {
                args.next()
                    .ok_or_else(|| anyhow::anyhow!("`{flag}` needs a value"))
            };
            match flag.as_str() {
                "--steps" => {
                    let given = value()?;
                    steps = Some(given.parse().map_err(|_| {
                        anyhow::anyhow!("`--steps {given}`: expected a whole number of steps")
                    })?);
                }
                "--out" => out = Some(PathBuf::from(value()?)),
                other => anyhow::bail!(
                    "unknown argument `{other}`; the flags are --steps N and --out DIR"
                ),
            }
        }
        let out = match out {
            Some(out) => out,
            None => first_free(&Path::new("runs").join(name))?,
        };
        Ok(ExampleArgs { steps, out })
    }
}

/// The first of `base`, `base-2`, `base-3`, … that does not exist. Unlike
/// `aec train`'s [`aec_train::run_dir::claim`] it creates nothing, so that
/// parsing the flags has no side effect; an example runs one at a time.
fn first_free(base: &Path) -> anyhow::Result<PathBuf> {
    (1u32..)
        .map(|n| match n {
            1 => base.to_path_buf(),
            n => PathBuf::from(format!("{}-{n}", base.display())),
        })
        .find(|candidate| !candidate.exists())
        .ok_or_else(|| anyhow::anyhow!("no free folder name beside {}", base.display()))
}

/// Says how a run ended: its summary, or, after Ctrl-C, where its
/// checkpoint is and how to continue it.
pub fn report(outcome: Outcome, run_dir: &Path) -> Option<aec_train::Summary> {
    if let Some(message) = outcome.how_to_continue(run_dir) {
        eprintln!("{message}");
    }
    outcome.into_summary().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> anyhow::Result<ExampleArgs> {
        ExampleArgs::parse("quickstart", args.iter().map(|s| s.to_string()))
    }

    #[test]
    fn flags_are_parsed_and_bad_ones_named() {
        let a = parse(&["--steps", "500", "--out", "/tmp/x"]).unwrap();
        assert_eq!(a.steps, Some(500));
        assert_eq!(a.out, PathBuf::from("/tmp/x"));
        assert!(parse(&[]).unwrap().out.starts_with("runs"));
        let err = parse(&["--steps", "many"]).unwrap_err().to_string();
        assert!(err.contains("--steps many"), "{err}");
        let err = parse(&["--fast"]).unwrap_err().to_string();
        assert!(err.contains("unknown argument `--fast`"), "{err}");
    }
}
