"""The exceptions of the ``aec`` package.

Every error the ``aec`` command reports is raised as one of these, with the
same text the command prints after ``error:``. Each also derives from the
built-in exception a caller would catch for that kind of fault.
"""


class AecError(Exception):
    """The base of every error the toolkit raises."""


class ConfigError(AecError, ValueError):
    """A config, an override or an argument that cannot be used: an unknown
    key or plugin type, a value out of range, a missing file, a resumed run
    whose config changed where its saved state depends on it."""


class EnvError(AecError, RuntimeError):
    """An environment that failed to build, reset or step, or returned
    malformed data (the gymnasium bridge's Python errors among them)."""


class NumericalFault(AecError, ArithmeticError):
    """A loss, coefficient or controller output that became NaN or infinite.
    What was logged before the fault stays in the run folder."""


class RunError(AecError, RuntimeError):
    """Run folders, checkpoints, files and libtorch: a folder that is no
    run, a checkpoint that does not verify, a file that cannot be written."""


__all__ = ["AecError", "ConfigError", "EnvError", "NumericalFault", "RunError"]
