"""The client side: submit the pending jobs of a sweep folder to Dask and write the results.

    python -m pelvic_sweep --dir DIR --binary target/release/pelvic-assist \
        [--address tcp://127.0.0.1:8786 | --workers 2] [--pending DIR/pending.txt]

Without --address it starts a LocalCluster of --workers single-threaded worker processes bound
to 127.0.0.1 with no dashboard. Each job is a task keyed by its hash, retried on failure
(--retries) and rescheduled by the scheduler when its worker dies. A result is written as
DIR/results/<hash>.json (a private temporary file, then renamed: whole or absent; a jobs/ or
results/ that is a symlink is refused) only when it is a
complete result of that very job. Progress goes to stdout, one line per job: `done <hash>` or
`failed <hash> <why>`. Ctrl-C, SIGTERM or, with --stop-on-stdin-eof, the end of stdin cancel
every task (the workers kill their children) and stop with status 130.
"""

import argparse
import json
import os
import signal
import stat
import sys
import tempfile
import threading
import zipfile
from pathlib import Path

import dask
from distributed import Client, LocalCluster, as_completed

from . import task

EXIT_INTERRUPTED = 130
_stopping = False


def _on_interrupt(signum, frame):
    """Ctrl-C or SIGTERM: stop once (a second signal during the clean-up is ignored)."""
    global _stopping
    if not _stopping:
        _stopping = True
        raise KeyboardInterrupt


def result_is_complete(text: str, job: dict) -> bool:
    """Whether `text` is a complete, uninterrupted result of `job`."""
    try:
        r = json.loads(text)
    except ValueError:
        return False
    return isinstance(r, dict) and r.get("interrupted") is False and r.get("job") == job


def write_atomic(path: Path, text: str):
    """Write `text` to `path` whole or not at all, as the Rust side's one writer does
    (crates/atomic-file): a private temporary file in the target's folder with an unpredictable
    name, created with O_CREAT|O_EXCL (tempfile.mkstemp: a symlink planted at that name is never
    followed), fsynced, renamed over `path` (a symlink at `path` is replaced, not followed), then
    the folder fsynced. A failed write leaves `path` as it was and no temporary file."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            # The temporary is private (0600) while it is written; the file it becomes keeps
            # the mode of the regular file it replaces, else 0644, as the Rust writer does.
            try:
                st = os.lstat(path)
                mode = stat.S_IMODE(st.st_mode) if stat.S_ISREG(st.st_mode) else 0o644
            except FileNotFoundError:
                mode = 0o644
            os.fchmod(f.fileno(), mode)
            os.fsync(f.fileno())
        os.replace(tmp, path)
        tmp = None
        dir_fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dir_fd)
        finally:
            os.close(dir_fd)
    finally:
        if tmp is not None and os.path.lexists(tmp):
            os.unlink(tmp)


class SweepDirError(Exception):
    """A sweep folder that is not safe to write into."""


def check_sweep_dir(sweep_dir: Path):
    """Refuse a sweep folder whose jobs/ or results/ is a symlink (or not a folder): the driver
    writes results only inside the sweep folder itself, never through a link to another."""
    for sub in ("jobs", "results"):
        d = sweep_dir / sub
        if d.is_symlink():
            raise SweepDirError(f"{d} is a symlink (to {os.readlink(d)}); refused: a sweep writes only into its own folder")
        if d.exists() and not d.is_dir():
            raise SweepDirError(f"{d} is not a folder")


def pending_hashes(sweep_dir: Path) -> list:
    """Every job of the folder without a complete result (for runs without --pending)."""
    out = []
    for job_file in sorted((sweep_dir / "jobs").glob("*.json")):
        h = job_file.stem
        res = sweep_dir / "results" / f"{h}.json"
        job = json.loads(job_file.read_text(encoding="utf-8"))
        if not (res.is_file() and result_is_complete(res.read_text(encoding="utf-8"), job)):
            out.append(h)
    return out


def say(line: str):
    print(line, flush=True)


def _interrupt_on_stdin_eof():
    """The parent closed our stdin (its Ctrl-C, or it is gone): stop as on Ctrl-C."""
    for _ in sys.stdin:
        pass
    os.kill(os.getpid(), signal.SIGINT)


def ship_task_module(client: Client):
    """Upload this package (but its __main__) to the scheduler and every worker, present and future
    (Dask's upload_file plugin), so that they need neither the repository nor a shared file
    system: only `distributed` and the pelvic-assist executable."""
    here = Path(__file__).resolve().parent
    with tempfile.TemporaryDirectory(prefix="pelvic-sweep-driver-") as tmp:
        z = Path(tmp) / "pelvic_sweep.zip"
        with zipfile.ZipFile(z, "w") as f:
            for name in ("__init__.py", "task.py", "driver.py"):
                f.write(here / name, f"pelvic_sweep/{name}")
        client.upload_file(str(z))


def start_cluster(workers: int) -> LocalCluster:
    """A LocalCluster on loopback only: processes, one thread each, no dashboard."""
    return LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        scheduler_port=0,
        dashboard_address=None,
        worker_dashboard_address=None,
        # The scheduler's HTTP server (health, metrics) on loopback, any free port.
        scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
    )


def run(sweep_dir: Path, hashes: list, binary: str, client: Client, retries: int) -> int:
    """Run `hashes` on `client`; the number of jobs without a result afterwards."""
    check_sweep_dir(sweep_dir)
    results = sweep_dir / "results"
    results.mkdir(exist_ok=True)
    jobs = {}
    futures = []
    for h in hashes:
        text = (sweep_dir / "jobs" / f"{h}.json").read_text(encoding="utf-8")
        jobs[h] = json.loads(text)
        futures.append(client.submit(task.run_job, text, binary, key=f"pelvic-{h}", retries=retries))
    by_key = {f.key: h for f, h in zip(futures, hashes)}
    missing = 0
    try:
        for fut in as_completed(futures):
            h = by_key[fut.key]
            try:
                text = fut.result()
            except Exception as e:  # the job failed on every try, or its workers kept dying
                missing += 1
                say(f"failed {h} {type(e).__name__}: {e}".replace("\n", " "))
                continue
            finally:
                fut.release()
            if result_is_complete(text, jobs[h]):
                write_atomic(results / f"{h}.json", text)
                say(f"done {h}")
            else:
                missing += 1
                say(f"failed {h} the worker returned no complete result of this job")
    except KeyboardInterrupt:
        client.cancel(futures, force=True)
        raise
    return missing


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m pelvic_sweep", description=__doc__.split("\n")[0])
    p.add_argument("--dir", required=True, type=Path, help="the sweep folder (jobs/, results/)")
    p.add_argument("--binary", required=True, help="the pelvic-assist executable the workers run")
    p.add_argument("--pending", type=Path, help="file of job hashes to run (default: all without a result)")
    p.add_argument("--address", help="a Dask scheduler (tcp://host:port); default a LocalCluster")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster workers")
    p.add_argument("--retries", type=int, default=2, help="retries of a failed task")
    p.add_argument("--stop-on-stdin-eof", action="store_true", help="stop when stdin closes")
    a = p.parse_args(argv)
    if a.workers < 1:
        p.error(f"--workers {a.workers}: at least 1")
    try:
        check_sweep_dir(a.dir)
    except SweepDirError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

    signal.signal(signal.SIGINT, _on_interrupt)
    signal.signal(signal.SIGTERM, _on_interrupt)
    if a.stop_on_stdin_eof:
        threading.Thread(target=_interrupt_on_stdin_eof, daemon=True).start()
    if a.pending:
        hashes = [h.strip() for h in a.pending.read_text(encoding="utf-8").split() if h.strip()]
    else:
        hashes = pending_hashes(a.dir)
    cluster = None
    client = None
    try:
        with dask.config.set({"distributed.scheduler.allowed-failures": 3}):
            if a.address:
                client = Client(a.address)
            else:
                cluster = start_cluster(a.workers)
                client = Client(cluster)
            ship_task_module(client)
            say(f"dask: {len(hashes)} jobs on {client.scheduler.address}")
            missing = run(a.dir, hashes, a.binary, client, a.retries)
        return 1 if missing else 0
    except KeyboardInterrupt:
        say("dask: interrupted, tasks cancelled")
        return EXIT_INTERRUPTED
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
