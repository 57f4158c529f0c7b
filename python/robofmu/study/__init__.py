"""Studies over robofmu's FMUs and SSP systems on Dask: parameter grids and lists, Monte Carlo
with seeded distributions; one Parquet row per run and a summary figure.

    python -m robofmu.study STUDY.toml [--workers N] [--scheduler ADDRESS] [--out DIR] [--resume]

The study file format is described in robofmu.study.spec; robofmu.study.cluster.execute runs a
loaded study (from Python: `execute(load("s.toml"), "out")`).
"""
from .spec import StudyError, load


def __getattr__(name):
    # Dask is imported with the first study run, not to read or refuse a study file.
    if name in ("execute", "Interrupted"):
        from . import cluster

        return getattr(cluster, name)
    raise AttributeError(name)


__all__ = ["Interrupted", "StudyError", "execute", "load"]
