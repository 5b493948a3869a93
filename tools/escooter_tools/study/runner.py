"""Rides on Dask workers through the project's fmpy wrapper (escooter_tools.fmu).

The FMU travels to the workers inside a worker plugin (`FmuPlugin`, registered once per
client with Client.register_plugin, so workers that join later get it too): each worker
extracts the archive once, makes one instance per thread and reuses it for every ride with
fmi2Reset:

    set parameters (Instantiated) -> setupExperiment(0, T) -> enter/exit initialization
    -> doStep(0, T) (or a few long steps) -> read every output -> reset

The FMU evaluates ISO 2631-1 internally on its own grid (solver.step,
docs/model.md#numerics), so one step per ride gives the same values as any finer
communication step.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import socket
import sys
import tempfile
import threading
import time
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any, cast

from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker

from ..fmu import Instance, Model, Value

Ride = dict[str, Any]
Row = dict[str, Any]

PLUGIN_PREFIX = "escooter-fmu-"


# --------------------------------------------------------------------------- worker side


class FmuPlugin(WorkerPlugin):
    """Per-worker state of the study: the FMU extracted once, one instance per thread."""

    def __init__(self, blob: bytes, sha: str) -> None:
        self.blob = blob
        self.sha = sha
        self.name = PLUGIN_PREFIX + sha[:16]
        self.model: Model | None = None
        self.instances: dict[int, Instance] = {}
        self.lock = threading.Lock()
        self.tmp: str | None = None

    def __getstate__(self) -> dict[str, Any]:
        return {"blob": self.blob, "sha": self.sha, "name": self.name}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(state["blob"], state["sha"])  # type: ignore[misc]

    def setup(self, worker: Any) -> None:
        self.tmp = tempfile.mkdtemp(prefix="escooter-study-")
        archive = Path(self.tmp) / "escooter.fmu"
        archive.write_bytes(self.blob)
        self.model = Model(archive, unzipdir=Path(self.tmp) / "fmu")

    def teardown(self, worker: Any) -> None:
        with self.lock:
            for inst in self.instances.values():
                try:
                    inst.free()
                except Exception:
                    pass
            self.instances.clear()
        if self.tmp is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)

    def instance(self) -> Instance:
        """This thread's instance, instantiated on first use."""
        key = threading.get_ident()
        with self.lock:
            inst = self.instances.get(key)
            if inst is None:
                if self.model is None:
                    raise RuntimeError("FmuPlugin used before its setup")
                inst = self.model.instantiate(f"escooter-study-{os.getpid()}")
                self.instances[key] = inst
            return inst

    def drop(self) -> None:
        """Forget this thread's instance (after a failed ride): the next ride makes a new one."""
        with self.lock:
            inst = self.instances.pop(threading.get_ident(), None)
        if inst is not None:
            try:
                inst.free()
            except Exception:
                pass


def readable(model: Model) -> list[str]:
    """What a ride reports: every parameter, calculated parameter and output."""
    return model.names("parameter", "calculatedParameter", "output")


def ride_on_worker(plugin_name: str, params: dict[str, Value], stop_time: float,
                   steps: int = 1) -> Row:
    """One ride: start values `params`, stop time `stop_time`, `steps` equal doSteps; returns
    every parameter, calculated parameter and output at the end, plus timing and the worker."""
    t0 = time.perf_counter()
    worker = f"{socket.gethostname()}:{os.getpid()}"
    plugin = cast(FmuPlugin, get_worker().plugins[plugin_name])
    try:
        inst = plugin.instance()
        inst.initialize(stop_time=stop_time, start_values=params)
        t_init = time.perf_counter()
        h = stop_time / steps
        for i in range(steps):
            t = i * h
            # the last step lands exactly on stop_time
            inst.do_step(t, (stop_time - t) if i == steps - 1 else h)
        t_step = time.perf_counter()
        out: Row = dict(inst.get_values(readable(inst.model)))
        inst.reset()
    except Exception as exc:
        plugin.drop()
        return {"error": f"{type(exc).__name__}: {exc}",
                "ride_seconds": time.perf_counter() - t0, "worker": worker}
    out.update({
        "error": "",
        "setup_seconds": t_init - t0,
        "step_seconds": t_step - t_init,
        "ride_seconds": time.perf_counter() - t0,
        "worker": worker,
    })
    return out


# --------------------------------------------------------------------------- client side


def connect(workers: int | None = None,
            scheduler: str | None = None) -> tuple[Client, LocalCluster | None]:
    """(client, cluster): a Dask client on `scheduler` (any address, e.g. tcp://host:8786), or
    on a new local cluster of `workers` single-threaded worker processes (all cores by default)
    listening on the loopback interface only. cluster is None for an external scheduler."""
    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None)
    return Client(cluster), cluster


def ship_code(client: Client) -> None:
    """Upload this package (as a zip) to the scheduler and every worker, present and future,
    so machines without a copy of the project can run the rides (they need fmpy, numpy and
    dask). A scheduler in this process (a local cluster) needs nothing: its workers import the
    installed package, and an upload would put a temporary zip first on this sys.path."""
    from distributed import Scheduler

    address = getattr(client.scheduler, "address", None)
    if any(getattr(s, "address", None) == address for s in list(Scheduler._instances)):
        return
    package = Path(__file__).resolve().parents[1]
    tmp = Path(tempfile.mkdtemp(prefix="escooter-study-code-"))
    archive = tmp / f"{package.name}.zip"
    with zipfile.ZipFile(archive, "w") as z:
        for py in sorted(package.rglob("*.py")):
            z.write(py, str(Path(package.name) / py.relative_to(package)))
    try:
        client.upload_file(str(archive), load=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


class Runner:
    """Submits rides to a Dask client; the FMU goes to every worker once, in its plugin."""

    def __init__(self, client: Client, fmu: Path, steps: int = 1, progress: bool = True) -> None:
        ship_code(client)
        self.client = client
        self.steps = int(steps)
        self.progress = progress
        blob = Path(fmu).read_bytes()
        self.sha = hashlib.sha256(blob).hexdigest()
        plugin = FmuPlugin(blob, self.sha)
        self.plugin = plugin.name
        client.register_plugin(plugin, name=plugin.name)

    def run(self, rides: Sequence[Ride], desc: str = "rides") -> tuple[list[Row], float]:
        """Run the rides (longest first); returns (rows in the rides' order, wall seconds).
        A row is the ride's bookkeeping, its start values and every output."""
        from tqdm import tqdm

        t0 = time.perf_counter()
        futures = {}
        for i, r in enumerate(rides):
            f = self.client.submit(ride_on_worker, self.plugin, r["params"], r["stop_time"],
                                   self.steps, pure=False, priority=int(1000 * r["stop_time"]),
                                   key=f"ride-{desc}-{i}-{os.urandom(4).hex()}")
            futures[f] = i
        results: list[Row | None] = [None] * len(rides)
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
