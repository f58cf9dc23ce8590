//! The error type of the library crates.

use std::path::PathBuf;

/// Everything that can go wrong in the toolkit's library code.
///
/// Config errors always carry the full key path (`agent.actor.hidden`), so a
/// user can find the line to fix without reading a backtrace.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The config file does not exist.
    #[error("config file `{}` not found", path.display())]
    ConfigNotFound {
        /// The path as given.
        path: PathBuf,
    },

    /// The YAML could not be parsed; `message` carries the line and column.
    #[error("{source_name}: malformed YAML: {message}")]
    MalformedYaml {
        /// The file, or the name of the text.
        source_name: String,
        /// The parser's message, with line and column.
        message: String,
    },

    /// A key that no config type knows.
    #[error("unknown key `{key}`: {expected}")]
    UnknownKey {
        /// The full key path.
        key: String,
        /// The keys valid there.
        expected: String,
    },

    /// A `type` that no plugin of this role registered.
    #[error("`{key}`: unknown type `{value}`; registered: {registered}")]
    UnknownType {
        /// The `type` key's full path.
        key: String,
        /// The type given.
        value: String,
        /// The types registered for the role.
        registered: String,
    },

    /// A value of the wrong type, or missing.
    #[error("`{key}`: {message}")]
    InvalidValue {
        /// The full key path.
        key: String,
        /// What is wrong, and what would be right.
        message: String,
    },

    /// A value of the right type outside its valid range.
    #[error("`{key}` = {value} is out of range: expected {expected}")]
    OutOfRange {
        /// The full key path.
        key: String,
        /// The value given.
        value: String,
        /// The valid range.
        expected: String,
    },

    /// A `--set` argument that is not `key=value`.
    #[error("override `{given}` is not of the form key.path=value")]
    BadOverride {
        /// The argument as given.
        given: String,
    },

    /// A plugin name looked up in the registry that nobody registered.
    #[error("no {role} plugin named `{name}` is registered; registered: {registered}")]
    NotRegistered {
        /// The role looked in.
        role: String,
        /// The name looked up.
        name: String,
        /// The names the role has.
        registered: String,
    },

    /// Two plugins registered the same name for one role.
    #[error("{role} `{name}` is registered twice")]
    DuplicatePlugin {
        /// The role.
        role: String,
        /// The name registered twice.
        name: String,
    },

    /// An environment failed to reset or step, or returned malformed data.
    #[error("environment: {0}")]
    Env(String),

    /// The episode in progress was lost: the environment's worker process
    /// failed and was replaced (`env.restart_on_crash`). The env is ready
    /// for a reset; the message says what happened. A trainer ends the
    /// episode as truncated and goes on; anything else treats it as an error.
    #[error("environment: {0}")]
    EpisodeInterrupted(String),

    /// A video frame could not be drawn or encoded, or its encoder is
    /// missing.
    #[error("video: {0}")]
    Video(String),

    /// Saved state that does not fit the object it is loaded into.
    #[error("state: {0}")]
    State(String),

    /// Saved state that lacks a value, a part or a tensor.
    #[error("state: the saved state lacks `{key}`")]
    MissingState {
        /// The key, part or tensor name.
        key: String,
    },

    /// A saved value that does not deserialise as the type that reads it.
    #[error("state: saved `{key}`: {message}")]
    MalformedState {
        /// The key.
        key: String,
        /// The deserialiser's message.
        message: String,
    },

    /// A plugin slot left out of a config whose default plugin is not linked
    /// into this binary.
    #[error(
        "`{key}`: no plugin given, and the default for slot `{slot}` is not linked into this \
         binary; give the block a `type`, or call `aec_plugins::link_all()` (or link the crate \
         that declares the default)"
    )]
    UnlinkedDefault {
        /// The block's full key path.
        key: String,
        /// The slot whose default is missing.
        slot: String,
    },

    /// A run that stopped early (interrupt or pause) where a finished one was
    /// expected.
    #[error("the run stopped at step {step}; its checkpoint {} continues it", checkpoint.display())]
    Stopped {
        /// The step the run stopped at.
        step: u64,
        /// The checkpoint written then.
        checkpoint: PathBuf,
    },

    /// A resumed run whose config differs from its checkpoint's at keys the
    /// saved state depends on.
    #[error(
        "cannot resume: the config differs from the checkpoint's at {}. The saved state \
         depends on these keys; a resumed run may change only {}. Start a new run with \
         `aec train` instead",
        changed.join(", "),
        resumable.join(", ")
    )]
    ConfigChanged {
        /// `` `key` (was → is) `` for each changed key.
        changed: Vec<String>,
        /// The keys a resumed run may change.
        resumable: Vec<String>,
    },

    /// A metric name that would corrupt `metrics.csv`.
    #[error("metric name {name:?}: {reason}")]
    BadMetricName {
        /// The name.
        name: String,
        /// What in it is not allowed.
        reason: &'static str,
    },

    /// A loss, coefficient or controller output that is NaN or infinite.
    #[error("`{quantity}` is {value} at step {step}; the run stopped. {kept}")]
    NonFinite {
        /// The metric name of the quantity.
        quantity: String,
        /// Its value, NaN or ±∞.
        value: f64,
        /// The step it was computed at.
        step: u64,
        /// What of the run is kept, and how to continue.
        kept: String,
    },

    /// An override into a block that the config does not have.
    #[error(
        "`{key}`: the config has no `{block}` block to change (a block left out, such as \
         `agent.cost_critic` of an unconstrained agent, is absent, not default); add the whole \
         block in the file, or set it first with `--set '{block}={{}}'` for its defaults"
    )]
    NoSuchBlock {
        /// The override's key.
        key: String,
        /// The block it needs.
        block: String,
    },

    /// A path given as a run directory that is none.
    #[error("{} is not a run directory: {reason}", path.display())]
    NotARunDirectory {
        /// The path given.
        path: PathBuf,
        /// What it lacks.
        reason: &'static str,
    },

    /// A path given as a config file that is a folder.
    #[error(
        "`{}` is a folder, not a config file; give a YAML file{hint}",
        path.display()
    )]
    ConfigIsFolder {
        /// The folder given.
        path: PathBuf,
        /// A config file inside it to try, if any.
        hint: String,
    },

    /// A checkpoint asked for by step that the run does not hold.
    #[error("{} holds no checkpoint of step {step}; it holds {available}", folder.display())]
    NoSuchCheckpoint {
        /// The run folder.
        folder: PathBuf,
        /// The step asked for.
        step: u64,
        /// The steps it holds.
        available: String,
    },

    /// A run folder with no checkpoint that verifies.
    #[error("no usable checkpoint in {}: {reason}", folder.display())]
    NoCheckpoint {
        /// The run folder.
        folder: PathBuf,
        /// Why none is usable.
        reason: String,
    },

    /// A resumed run whose config no longer fits its checkpoint.
    #[error("cannot resume: {0}")]
    Resume(String),

    /// libtorch reported an error. Its message is part of this one, not a
    /// separate `source`, so that an error chain does not print it twice.
    #[error("libtorch: {0}")]
    Torch(tch::TchError),

    /// A file could not be read or written. The cause is part of the
    /// message rather than a separate `source`, so that printing the error
    /// chain does not repeat it.
    #[error("{}: {cause}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The operating system's error.
        cause: std::io::Error,
    },
}

/// Result alias of the library crates.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl From<tch::TchError> for Error {
    fn from(e: tch::TchError) -> Self {
        Error::Torch(e)
    }
}

impl Error {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            cause: source,
        }
    }
}
