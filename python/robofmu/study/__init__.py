"""Studies over robofmu's FMUs and SSP systems on Dask: parameter grids and lists, Monte Carlo
with seeded distributions; one Parquet row per run and a summary figure.

    python -m robofmu.study STUDY.toml [--workers N] [--scheduler ADDRESS] [--out DIR] [--resume]

The study file format is described in robofmu.study.spec.
"""
from .cluster import Interrupted, execute
from .spec import StudyError, load

__all__ = ["Interrupted", "StudyError", "execute", "load"]
