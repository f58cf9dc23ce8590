"""Type stubs of the compiled extension (crates/py); use the functions of
:mod:`aec`, which convert arguments and results."""

from typing import Any, Callable, Dict, List, Optional, Tuple, TypedDict

__version__: str

class ConfigArg(TypedDict):
    path: Optional[str]
    text: Optional[str]
    name: str
    preset: str

def train_run(
    config: ConfigArg,
    overrides: List[str],
    out: Optional[str],
    callback: Optional[Callable[[int, Dict[str, float]], Any]],
    quiet: bool,
) -> Tuple[str, str]: ...
def resume_run(
    run_dir: str,
    overrides: List[str],
    callback: Optional[Callable[[int, Dict[str, float]], Any]],
    quiet: bool,
) -> Tuple[str, str]: ...
def evaluate_run(run_dir: str, episodes: Optional[int], checkpoint: Optional[int], stochastic: bool) -> str: ...
def plugin_listing() -> str: ...
def theory_report(n: int, m: int, tau: float, gamma: float, mode: str, samples: int, seed: int) -> str: ...
def resolve_config(config: ConfigArg, overrides: List[str]) -> str: ...
def default_config() -> str: ...
