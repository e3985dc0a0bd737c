"""gwsweep from Python: grasp quality (force closure, Q_eps, Q_w), markers, results, studies.

The numbers come from the same engine as the ``gwsweep`` program, so they are the ones
``gwsweep eval`` prints, to the last bit; errors in input files raise :class:`InputError` with
the message the program prints. docs/python.md is the guide.

    >>> import numpy as np, gwsweep
    >>> s = np.sqrt(3) / 2
    >>> points = np.array([[40, 0, 0], [-20, 40 * s, 0], [-20, -40 * s, 0]])
    >>> r = gwsweep.evaluate(points, -points / 40, mu=0.5, torque_scale=40,
    ...                      disturbances=[[0, 0, -1.962, 0, 0, 0]])
    >>> r["force_closure"], round(r["q_w"][0], 3)
    (True, 3.924)
"""

import sys as _sys

from ._gwsweep import (
    InputError,
    __version__,
    evaluate,
    evaluate_batch,
    load_object,
    project_markers,
)
from . import _gwsweep

__all__ = [
    "InputError",
    "evaluate",
    "evaluate_batch",
    "load_object",
    "project_markers",
    "read_results",
    "run_study",
    "__version__",
]


def read_results(path, as_frame=False):
    """Every column of a Parquet result file, read by gwsweep's own Parquet reader.

    Reads what ``gwsweep run`` and ``summarize --out`` write, and what DuckDB, pandas and polars
    write for the same column types (docs/summarize.md); no pyarrow needed.

    Returns a dict of column name -> numpy array, in file order (bool, int32, int64, float64;
    text columns as dtype object), or with ``as_frame=True`` a pandas DataFrame of the same
    columns (ImportError if pandas is not installed: ``apt install python3-pandas``).
    Raises RuntimeError naming the file when it is not a Parquet file gwsweep can read.
    """
    names, arrays, _units, _metadata = _gwsweep._read_columns(_fspath(path))
    columns = dict(zip(names, arrays))
    if not as_frame:
        return columns
    try:
        import pandas
    except ImportError as e:
        raise ImportError(
            "read_results(as_frame=True) needs pandas (Debian: python3-pandas); "
            "without it, read_results(path) gives a dict of numpy arrays") from e
    return pandas.DataFrame(columns)


def run_study(study, out, progress=False, threads=0, resume=False, row_group_rows=16384):
    """Runs a study file (TOML, docs/studies.md) into a Parquet file, as ``gwsweep run`` does.

    The file is byte for byte the one ``gwsweep run STUDY --out OUT`` writes with the same
    ``row_group_rows``, on any number of ``threads`` (0: all cores). It is written as
    ``OUT.partial`` and renamed when complete; ``resume=True`` continues an interrupted run from
    its last checkpoint.

    progress: False (nothing), True (a text bar on sys.stderr), or a callable taking
    ``(done, total)`` samples, called from the writing thread after each chunk of rows (an
    exception it raises stops the run and is raised here).

    Returns a dict: out, samples_written, total_samples, resumed_from, already_complete.
    Raises InputError for a bad study file (the CLI's message), KeyboardInterrupt on Ctrl-C
    (the run stops at its next checkpoint and can be resumed), RuntimeError for I/O errors.
    """
    if progress is True:
        callback = _TextProgress(_sys.stderr)
    elif progress is False or progress is None:
        callback = None
    elif callable(progress):
        callback = progress
    else:
        raise TypeError("progress: expected True, False or a callable (done, total)")
    try:
        return _gwsweep._run_study(_fspath(study), _fspath(out), threads, resume, row_group_rows,
                                   callback)
    finally:
        if isinstance(callback, _TextProgress):
            callback.finish()  # the bar's line ends, whatever ended the run


class _TextProgress:
    """A one-line bar, redrawn in place: ``[#######.............]  35%  5600/16000 samples``."""

    width = 30

    def __init__(self, stream):
        self.stream = stream
        self.drawn = False

    def __call__(self, done, total):
        filled = self.width * done // total if total else self.width
        percent = 100 * done // total if total else 100
        self.stream.write("\r[%s%s] %3d%%  %d/%d samples" %
                          ("#" * filled, "." * (self.width - filled), percent, done, total))
        self.stream.flush()
        self.drawn = True

    def finish(self):
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()


def _fspath(path):
    import os
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("expected a path (str or os.PathLike), got %s" % type(path).__name__)
    return os.fsdecode(path)
