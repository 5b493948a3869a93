"""Rides on Dask workers through fmpy's low-level FMU2Slave API.

Each worker process extracts the FMU once (it receives the archive's bytes, scattered by the
client; this package is uploaded with Client.upload_file, so workers on other machines need no
copy of the project: only fmpy, numpy and dask), makes one FMU2Slave instance per thread and
reuses it for every ride with fmi2Reset:

    set parameters (Instantiated) -> setupExperiment(0, T) -> enter/exit initialization
    -> doStep(0, T) (or a few long steps) -> read every output -> reset

The FMU computes the ISO 2631-1 results internally on its own internal grid (solver.step), so one step per ride
gives the same values as any finer communication step.
"""

from __future__ import annotations

import hashlib
import os
import socket
import sys
import tempfile
import threading
import time
import types
from pathlib import Path
from typing import Dict, List, Sequence, Tuple

_CACHE = "_escooter_study_worker_cache"  # a process-wide home for the cache (see _cache)


# --------------------------------------------------------------------------- worker side

def _cache() -> types.ModuleType:
    """Per-process cache kept in sys.modules: it survives this module being re-imported (an
    upload_file of a new copy reloads it)."""
    mod = sys.modules.get(_CACHE)
    if mod is None:
        mod = types.ModuleType(_CACHE)
        mod.dirs, mod.slaves, mod.lock = {}, {}, threading.Lock()
        sys.modules[_CACHE] = mod
    return mod


def _unzipdir(sha: str, blob: bytes) -> str:
    """The FMU extracted once per process (and per archive content)."""
    from fmpy import extract
    cache = _cache()
    with cache.lock:
        if sha not in cache.dirs:
            tmp = tempfile.mkdtemp(prefix="escooter-study-")
            archive = os.path.join(tmp, "escooter.fmu")
            with open(archive, "wb") as f:
                f.write(blob)
            cache.dirs[sha] = extract(archive, unzipdir=os.path.join(tmp, "fmu"))
        return cache.dirs[sha]


def _slave(sha: str, blob: bytes) -> Dict[str, object]:
    """This thread's FMU2Slave instance of the FMU, instantiated once."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave
    cache = _cache()
    key = (sha, threading.get_ident())
    entry = cache.slaves.get(key)
    if entry is None:
        unzipdir = _unzipdir(sha, blob)
        md = read_model_description(unzipdir)
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                          modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName=f"escooter-study-{os.getpid()}")
        slave.instantiate(loggingOn=False)
        variables = {v.name: v for v in md.modelVariables}
        read = [v for v in md.modelVariables
                if v.causality in ("parameter", "calculatedParameter", "output")]
        entry = {
            "slave": slave,
            "vars": variables,
            "reals": [v for v in read if v.type == "Real"],
            "ints": [v for v in read if v.type in ("Integer", "Enumeration")],
            "bools": [v for v in read if v.type == "Boolean"],
            "rides": 0,
        }
        cache.slaves[key] = entry
    return entry


def _drop(sha: str) -> None:
    entry = _cache().slaves.pop((sha, threading.get_ident()), None)
    if entry is not None:
        try:
            entry["slave"].freeInstance()
        except Exception:  # noqa: BLE001 - the instance is being discarded anyway
            pass


def ride_on_worker(blob: bytes, sha: str, params: Dict[str, object], stop_time: float,
                   steps: int = 1) -> Dict[str, object]:
    """One ride: start values `params`, stop time `stop_time`, `steps` equal doSteps; returns
    every parameter, calculated parameter and output at the end, plus timing and the worker."""
    t0 = time.perf_counter()
    entry = _slave(sha, blob)
    slave, variables = entry["slave"], entry["vars"]
    try:
        for name, value in params.items():
            var = variables[name]
            vr = [var.valueReference]
            if var.type == "Real":
                slave.setReal(vr, [float(value)])
            elif var.type in ("Integer", "Enumeration"):
                slave.setInteger(vr, [int(value)])
            elif var.type == "Boolean":
                slave.setBoolean(vr, [bool(value)])
            else:
                raise TypeError(f"{name}: unsupported type {var.type}")
        slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        t_init = time.perf_counter()
        h = stop_time / steps
        for i in range(steps):
            # the last step lands exactly on stop_time
            t = i * h
            slave.doStep(currentCommunicationPoint=t,
                         communicationStepSize=(stop_time - t) if i == steps - 1 else h)
        t_step = time.perf_counter()
        out: Dict[str, object] = {}
        for group, getter, cast in (("reals", slave.getReal, float),
                                    ("ints", slave.getInteger, int),
                                    ("bools", slave.getBoolean, bool)):
            vs = entry[group]
            if vs:
                for v, x in zip(vs, getter([v.valueReference for v in vs])):
                    out[v.name] = cast(x)
        slave.reset()
    except Exception as exc:  # noqa: BLE001 - reported per ride, the instance is rebuilt
        _drop(sha)
        return {"error": f"{type(exc).__name__}: {exc}", "ride_seconds": time.perf_counter() - t0,
                "worker": f"{socket.gethostname()}:{os.getpid()}"}
    entry["rides"] += 1
    out.update({
        "error": "",
        "setup_seconds": t_init - t0,
        "step_seconds": t_step - t_init,
        "ride_seconds": time.perf_counter() - t0,
        "worker": f"{socket.gethostname()}:{os.getpid()}",
    })
    return out


# --------------------------------------------------------------------------- client side

def connect(workers: int | None = None, scheduler: str | None = None):
    """(client, cluster): a Dask client on `scheduler` (any address, e.g. tcp://host:8786), or
    on a new local cluster of `workers` single-threaded worker processes (all cores by default)
    listening on the loopback interface only. cluster is None for an external scheduler."""
    from dask.distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None)
    return Client(cluster), cluster


def fmu_payload(fmu: Path) -> Tuple[bytes, str]:
    blob = Path(fmu).read_bytes()
    return blob, hashlib.sha256(blob).hexdigest()


def ship_code(client) -> None:
    """Upload this package (as a zip) to the scheduler and every worker, present and future:
    the scheduler unpickles the task graph, which names study_lib.runner.ride_on_worker, so
    machines without a copy of the project can run the rides (they need fmpy and numpy)."""
    import zipfile
    from distributed import Scheduler
    address = client.scheduler.address
    if any(getattr(s, "address", None) == address for s in list(Scheduler._instances)):
        return  # the scheduler runs in this process (a local cluster): nothing to ship, and
        # its upload would put a temporary zip first on this process's sys.path
    package = Path(__file__).resolve().parent
    tmp = Path(tempfile.mkdtemp(prefix="escooter-study-code-"))
    archive = tmp / f"{package.name}.zip"
    with zipfile.ZipFile(archive, "w") as z:
        for py in sorted(package.glob("*.py")):
            z.write(py, f"{package.name}/{py.name}")
    try:
        client.upload_file(str(archive), load=True)
    finally:
        import shutil
        shutil.rmtree(tmp, ignore_errors=True)


class Runner:
    """Submits rides to a Dask client; the FMU is scattered to every worker once."""

    def __init__(self, client, fmu: Path, steps: int = 1, progress: bool = True):
        ship_code(client)
        self.client = client
        self.steps = int(steps)
        self.progress = progress
        blob, self.sha = fmu_payload(fmu)
        self.blob = client.scatter(blob, broadcast=True, hash=False)

    def run(self, rides: Sequence[Dict[str, object]], desc: str = "rides") -> Tuple[List[Dict[str, object]], float]:
        """Run the rides (longest first); returns (rows in the rides' order, wall seconds).
        A row is the ride's bookkeeping, its start values and every output."""
        from dask.distributed import as_completed
        from tqdm import tqdm
        t0 = time.perf_counter()
        futures = {}
        for i, r in enumerate(rides):
            f = self.client.submit(ride_on_worker, self.blob, self.sha, r["params"],
                                   r["stop_time"], self.steps, pure=False,
                                   priority=int(1000 * r["stop_time"]), key=f"ride-{desc}-{i}-{os.urandom(4).hex()}")
            futures[f] = i
        results: List[Dict[str, object] | None] = [None] * len(rides)
        bar = tqdm(total=len(rides), desc=desc, unit="ride", disable=not self.progress,
                   mininterval=0.5, file=sys.stderr)
        for f in as_completed(futures):
            results[futures[f]] = f.result()
            bar.update(1)
        bar.close()
        wall = time.perf_counter() - t0
        rows = []
        for r, out in zip(rides, results):
            row = {k: v for k, v in r.items() if k != "params"}
            row.update(r["params"])  # FMI names: start values never clash with outputs
            row.update(out or {})
            rows.append(row)
        return rows, wall
