"""Throughput of a study on Dask, against the same runs in a plain loop, in one session.

    .venv/bin/python benches/studies.py [--runs 1000] [--loop-runs N] [--study studies/zoro1_pid_monte_carlo.toml]

Prints runs per second for:
- a plain Python loop calling the study's run function (fmpy's FMU2Slave, unzipped once)
  in this process: the peer, no Dask;
- fmpy.ssp.simulate_ssp in a loop (fmpy's own SSP master, which unzips the system every run)
  on a few runs, for scale;
- a LocalCluster of 1 and of 2 worker processes (cluster start-up timed apart);
- a `dask scheduler` and a `dask worker --nworkers 2 --nthreads 1` started here as separate
  processes on 127.0.0.1, used through --scheduler's code path, as on a real cluster;
and the per-run overhead of Dask: (1-worker time - loop time) / runs, and, robust to a
changing machine load, each configuration's time per run beyond the run's own in-task time.
"""
import argparse
import dataclasses
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

from dask.distributed import Client

from robofmu.study import cluster, simulate, spec

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed_study(study, client, out, workers):
    """Wall time of the study, and the Dask overhead per run: the time each worker spent per
    run beyond the run itself (elapsed x workers / runs - the mean in-task time of the rows,
    both measured over the same seconds, so a changing machine load moves both)."""
    t = time.perf_counter()
    table = cluster.execute(study, out, client=client, progress=False)
    dt = time.perf_counter() - t
    status = table.column("status").to_pylist()
    assert table.num_rows == study.runs and status.count("ok") == len(status), "every run finished"
    in_task = sum(table.column("wall_time").to_pylist()) / table.num_rows
    return dt, dt * workers / table.num_rows - in_task, in_task


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--study", default=os.path.join(ROOT, "studies", "zoro1_pid_monte_carlo.toml"))
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--loop-runs", type=int, help="runs of the plain loop (default: --runs)")
    ap.add_argument("--fmpy-ssp-runs", type=int, default=10)
    a = ap.parse_args()
    os.chdir(ROOT)
    base = spec.load(a.study)
    study = dataclasses.replace(base, runs=a.runs, digest=f"{base.digest}-{a.runs}")
    cases = study.cases()
    print(f"{study.name}: {a.runs} runs of {study.stop_time} s at {study.step} s steps, "
          f"{os.cpu_count()} cores")
    tmp = tempfile.mkdtemp(prefix="robofmu-bench-")
    try:
        with open(study.system, "rb") as f:
            data = f.read()
        n_loop = a.loop_runs or a.runs
        simulate.run(data, study, 0, cases[0][1])  # unzip outside the timing, as a worker does
        t = time.perf_counter()
        for i, values in cases[:n_loop]:
            simulate.run(data, study, i, values)
        loop = (time.perf_counter() - t) / n_loop
        print(f"plain loop (fmpy FMU2Slave, this process): {1 / loop:7.2f} runs/s ({loop * 1e3:.1f} ms/run, {n_loop} runs)")

        sys.path.insert(0, os.path.join(ROOT, "packaging"))
        import cosim_masters  # the SSD's parameter bindings, passed to fmpy.ssp

        t = time.perf_counter()
        for _ in range(a.fmpy_ssp_runs):
            cosim_masters.run_fmpy(study.system, ["robot.q[2]"], study.stop_time, study.step)
        per = (time.perf_counter() - t) / a.fmpy_ssp_runs
        print(f"fmpy.ssp.simulate_ssp loop (unzips per run): {1 / per:7.2f} runs/s ({per * 1e3:.1f} ms/run, {a.fmpy_ssp_runs} runs)")

        one = None
        for workers in (1, 2):
            t = time.perf_counter()
            c = cluster.local_cluster(workers)
            client = Client(c)
            start = time.perf_counter() - t
            dt, over, in_task = timed_study(study, client, os.path.join(tmp, f"local{workers}"), workers)
            client.close()
            c.close()
            one = one or dt
            print(f"LocalCluster, {workers} worker(s): {a.runs / dt:7.2f} runs/s ({dt:.1f} s; cluster start {start:.1f} s); "
                  f"x{one / dt:.2f} of 1 worker, x{loop * a.runs / dt:.2f} of the plain loop; "
                  f"overhead {over * 1e3:.1f} ms/run beyond {in_task * 1e3:.1f} ms in the task")
        print(f"Dask overhead per run against the plain loop (1 worker): {(one / a.runs - loop) * 1e3:.1f} ms "
              f"({(one / a.runs - loop) / loop:.1%} of a loop run)")

        port = free_port()
        address = f"tcp://127.0.0.1:{port}"
        dask = os.path.join(os.path.dirname(sys.executable), "dask")
        log = open(os.path.join(tmp, "dask.log"), "w")
        sched = subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                  "--dashboard-address", ":0"], stdout=log, stderr=log)
        worker = None
        try:
            worker = subprocess.Popen([dask, "worker", address, "--nworkers", "2", "--nthreads", "1",
                                       "--dashboard-address", ":0"], stdout=log, stderr=log)
            client = Client(address, timeout="30s")
            client.wait_for_workers(2, timeout=60)
            dt, over, in_task = timed_study(study, client, os.path.join(tmp, "remote"), 2)
            client.close()
            print(f"dask scheduler + dask worker --nworkers 2 (separate processes, {address}): "
                  f"{a.runs / dt:7.2f} runs/s ({dt:.1f} s); x{one / dt:.2f} of 1 local worker; "
                  f"overhead {over * 1e3:.1f} ms/run beyond {in_task * 1e3:.1f} ms in the task")
        finally:
            for p in (worker, sched):
                if p is not None:
                    p.terminate()
                    p.wait(timeout=30)
            log.close()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
