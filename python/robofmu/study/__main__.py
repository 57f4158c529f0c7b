"""`python -m robofmu.study`: the command line of a study (what `robofmu study` runs)."""
import argparse
import os
import sys

from . import spec

EPILOG = """\
Writes OUT/<study name>.parquet (one row per run: run index, the varied parameters, the kept
quantities, status ok/discard/error/fatal, the FMU's log messages for a run that did not
finish, the time it reached, wall time) and OUT/<study name>.png (summary figure). While it
runs, finished rows are in OUT/<study name>.parts/; after Ctrl-C, --resume continues from
them. A study file that names an unknown variable, a value outside a variable's min/max or a
malformed list, grid or distribution is refused before any run starts. The study file format
is documented in the module robofmu.study.spec (python -m pydoc robofmu.study.spec) and in the
examples of studies/. Exit status: 0 done, 1 failed, 2 bad arguments or study file, 130
interrupted."""


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="python -m robofmu.study",
        description="Run a study (parameter grid, list or Monte Carlo) over an FMU or an SSP "
                    "system on Dask's distributed scheduler.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", help="the study file (TOML)")
    ap.add_argument("--workers", type=int, metavar="N",
                    help="worker processes of the LocalCluster (default: one per core)")
    ap.add_argument("--scheduler", metavar="ADDRESS",
                    help="address of a running dask.distributed scheduler (e.g. "
                         "tcp://127.0.0.1:8786) to run on instead of a LocalCluster; its workers "
                         "need this package and its dependencies installed")
    ap.add_argument("--out", default="out", metavar="DIR", help="output folder (default: out)")
    ap.add_argument("--resume", action="store_true",
                    help="continue an interrupted study from the rows already written")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    if a.workers is not None and a.workers < 1:
        ap.error(f"--workers must be at least 1, not {a.workers}")
    if a.workers is not None and a.scheduler:
        ap.error("--workers is for the LocalCluster; with --scheduler the cluster has its own workers")
    try:
        study = spec.load(a.study)
    except spec.StudyError as e:
        print(f"robofmu.study: error: {e}", file=sys.stderr)
        return 2
    from .cluster import Interrupted, execute

    try:
        table = execute(study, a.out, workers=a.workers, scheduler=a.scheduler,
                        resume=a.resume, progress=not a.quiet)
    except spec.StudyError as e:
        print(f"robofmu.study: error: {e}", file=sys.stderr)
        return 2
    except Interrupted as e:
        print(f"robofmu.study: {e}", file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001 - the cluster unreachable or gone, a full disk...
        print(f"robofmu.study: error: {type(e).__name__}: {e} (rows finished so far are kept "
              "for --resume)", file=sys.stderr)
        return 1
    status = table.column("status").to_pylist()
    bad = len(status) - status.count("ok")
    print(f"{study.name}: {len(status)} runs, {bad} did not finish; wrote "
          f"{os.path.join(a.out, study.name)}.parquet and .png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
