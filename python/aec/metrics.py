"""Reading a run's ``metrics.csv``."""

from __future__ import annotations

import csv
import os
from typing import Any, Dict, List, Optional, Union

from aec.errors import RunError

Columns = Dict[str, List[Optional[float]]]


def read_metrics(run_dir: Union[str, os.PathLike], *, as_pandas: Optional[bool] = None) -> Any:
    """The metrics of a run, one entry per logged row.

    ``step`` comes first, then every metric by its name in ``metrics.csv``
    (``eval/return``, ``constraint/beta``, ...). A metric that a row did not
    log (evaluations come every ``train.eval_every`` steps) is ``None``, or
    ``NaN`` in a DataFrame.

    Args:
        run_dir: the run folder (``aec.train(...)["run_dir"]``).
        as_pandas: ``True`` for a ``pandas.DataFrame``, ``False`` for a dict
            of columns; by default a DataFrame when pandas is installed.

    Raises:
        RunError: the folder holds no ``metrics.csv``.
    """
    path = os.path.join(os.fspath(run_dir), "metrics.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except FileNotFoundError:
        raise RunError(f"{path} does not exist: {os.fspath(run_dir)} is not a run folder") from None
    if not rows:
        raise RunError(f"{path} is empty")
    header, body = rows[0], rows[1:]
    columns: Columns = {name: [] for name in header}
    for row in body:
        for name, cell in zip(header, row + [""] * (len(header) - len(row))):
            columns[name].append(float(cell) if cell != "" else None)
    columns["step"] = [int(v) if v is not None else None for v in columns["step"]]  # type: ignore[misc]

    if as_pandas is None or as_pandas:
        try:
            import pandas
        except ImportError:
            if as_pandas:
                raise
            return columns
        nan = float("nan")
        return pandas.DataFrame(
            {
                name: values if name == "step" else [nan if v is None else v for v in values]
                for name, values in columns.items()
            }
        )
    return columns
