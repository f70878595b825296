# SPDX-License-Identifier: BSD-3-Clause
"""nrtrack from Python: the runs, models and plugins of the `nrtrack` command (docs/python.md).

    import nrtrack
    run = nrtrack.simulate(vehicle="blimp", controller="nr", trajectory="circle_horz", duration=20)
    run.metrics["rmse_position_m"], run.log["x"]

Options are `nrtrack simulate`'s, with underscores for dashes (plant_step=2, vehicle_set={...});
the plugins, configs and defaults are the command's, and a bad value raises ValueError with the
command's own error message.
"""

from . import _nrtrack

try:
    import pandas as _pandas
except ImportError:  # optional: without it a log is a dict of NumPy arrays
    _pandas = None

__all__ = ["Model", "Result", "model", "plugins", "simulate"]


def _dirs(plugin_dir):
    if plugin_dir is None:
        return []
    return [plugin_dir] if isinstance(plugin_dir, str) else list(plugin_dir)


def _table(columns):
    """The log's columns as a pandas DataFrame when pandas is importable, else as they are."""
    return _pandas.DataFrame(columns, copy=False) if _pandas is not None else columns


class Result:
    """One run.

    metrics, compute, events: the blocks of `nrtrack simulate --json` (its numbers, its keys);
    summary: that whole object; log: the CSV log's columns (a DataFrame with pandas, else a dict
    of NumPy arrays); metadata: the log's header (every option, the files' fingerprints).
    """

    def __init__(self, summary, columns, metadata):
        self.summary = summary
        self.metrics = summary["metrics"]
        self.compute = summary["compute"]
        self.events = summary["events"]
        self.log = _table(columns)
        self.metadata = metadata

    def __repr__(self):
        s = self.summary
        return (f"<nrtrack.Result {s['controller']} on {s['vehicle']}, {s['trajectory']}: "
                f"{s['duration_s']} s, position RMSE {self.metrics['rmse_position_m']} m>")


def simulate(*, plugin_dir=None, **options):
    """Flies one run, as `nrtrack simulate` with the same options, and returns a Result.

    The GIL is released while it flies; Ctrl-C stops it (KeyboardInterrupt). A run that
    diverges warns (RuntimeWarning) and returns its partial log, its figures None with the reason.
    """
    return Result(*_nrtrack.simulate(options, _dirs(plugin_dir)))


Model = _nrtrack.Model


def model(vehicle="blimp", vehicle_set=None, plugin_dir=None):
    """A vehicle's model: .f(x, u) and .jacobians(x, u) -> (df/dx, df/du), as `nrtrack model eval`.

    vehicle_set: overrides, a dict ({"mass": 1.6}) or a list of "key=value".
    """
    sets = vehicle_set or []
    if isinstance(sets, dict):
        sets = [f"{k}={','.join(map(repr, v)) if isinstance(v, (list, tuple)) else v}"
                for k, v in sets.items()]
    return _nrtrack.Model(vehicle, list(sets), _dirs(plugin_dir))


def plugins(plugin_dir=None):
    """The plugins on the search path (name, kind, version, path, description), as `nrtrack plugins`."""
    return _nrtrack.plugins(_dirs(plugin_dir))
