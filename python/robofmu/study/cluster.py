"""Runs a study on Dask's distributed scheduler: a LocalCluster of one single-threaded worker
process per core by default, or any running `dask scheduler` given by its address.

One task per run, keyed by the study's digest and the run index: a worker that dies takes
its running tasks with it and the scheduler gives them to another worker (Dask's own
bookkeeping, nothing is retried here); each finished row is written once, in part files
that --resume reads back.
"""
import os
import signal
import threading
import time
import warnings
from contextlib import contextmanager

from dask.distributed import Client, LocalCluster, as_completed
from tqdm import tqdm

from . import plot, simulate
from .results import Store

FLUSH_SECONDS = 1.0


class Interrupted(Exception):
    """Ctrl-C during a study: the rows so far are written, --resume continues."""


@contextmanager
def _sigint_ignored():
    """SIGINT ignored in this block (main thread only; elsewhere Python cannot set handlers)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def local_cluster(workers):
    """Worker processes that ignore SIGINT: a terminal's Ctrl-C goes to the whole process group,
    and it is this process that stops the study; a worker killed by it mid-run would turn its
    run into an error row. Ignored signals stay ignored across the nanny's exec of the worker."""
    with _sigint_ignored():
        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                            dashboard_address=":0", silence_logs=40)


def _archive(client, study):
    """The .fmu/.ssp bytes as a Dask task of their own: every worker fetches them once, and the
    scheduler can recompute them if the workers holding them die."""
    with open(study.system, "rb") as f:
        data = f.read()
    with warnings.catch_warnings():
        # "Sending large graph": the archive is meant to travel once with the graph.
        warnings.filterwarnings("ignore", message="Sending large graph")
        return client.submit(lambda d: d, data, key=f"archive-{study.digest}", pure=False)


def execute(study, out, workers=None, scheduler=None, client=None, resume=False,
            progress=True, on_row=None):
    """Runs every run of `study` not yet in `out` and returns the Parquet table of all rows.

    `client`: an existing dask.distributed Client (else one is made from `scheduler`, or a
    LocalCluster of `workers` processes); `on_row(row, client)` is called after each row."""
    store = Store(out, study)
    done = store.open(resume)
    cases = [c for c in study.cases() if c[0] not in done]
    values_of = dict(cases)
    own_cluster = own_client = None
    if client is None and cases:
        if scheduler:
            own_client = client = Client(scheduler, timeout="20s")
        else:
            own_cluster = local_cluster(workers or os.cpu_count())
            own_client = client = Client(own_cluster)
    bar = tqdm(total=len(cases) + len(done), initial=len(done), desc=study.name, unit="run",
               disable=not progress, dynamic_ncols=True)
    buffer, flushed = [], time.monotonic()
    try:
        if cases:
            archive = _archive(client, study)
            futures = [client.submit(simulate.run, archive, study, i, values, pure=False,
                                     key=f"run-{study.digest[:16]}-{i}")
                       for i, values in cases]
            for future in as_completed(futures):
                try:
                    row = future.result()
                except Exception as e:  # noqa: BLE001 - e.g. KilledWorker after repeated deaths
                    i = int(future.key.rsplit("-", 1)[1])
                    row = {"run": i, **values_of[i]}
                    row.update({q.column: None if q.stat == "series" else float("nan") for q in study.keep})
                    row.update(status="error", message=f"{type(e).__name__}: {e}",
                               time_reached=float("nan"), wall_time=float("nan"))
                future.release()
                buffer.append(row)
                bar.update(1)
                if on_row:
                    on_row(row, client)
                if time.monotonic() - flushed > FLUSH_SECONDS:
                    store.append(buffer)
                    buffer, flushed = [], time.monotonic()
            store.append(buffer)
            buffer = []
    except BaseException as e:
        # Ctrl-C, or the cluster gone: the rows received so far are kept for --resume.
        store.append(buffer)
        bar.close()
        if isinstance(e, KeyboardInterrupt):
            raise Interrupted(f"interrupted: the finished runs are in {store.parts}/; "
                              "continue with --resume") from None
        raise
    finally:
        bar.close()
        # A second Ctrl-C must not break the shutdown half-way (workers left running).
        with _sigint_ignored():
            if own_client is not None:
                own_client.close()
            if own_cluster is not None:
                own_cluster.close()
    table = store.finish()
    plot.summary(study, table, os.path.join(out, f"{study.name}.png"))
    return table
