"""What runs on a Dask worker: one `pelvic-assist optimize --job` in a temporary folder.

The task's input is the job's JSON text and its output the result's JSON text, so a worker
needs no access to the sweep folder, only the `pelvic-assist` executable (the driver's path,
or `$PELVIC_ASSIST_BIN` on the worker). The child runs its evaluations on one thread
(`RAYON_NUM_THREADS=1`: the worker runs one job per thread), dies with the worker thread that
started it (`PR_SET_PDEATHSIG` = SIGKILL: a worker killed mid-job leaves no orphan), and is
killed when its task is cancelled.
"""

import ctypes
import os
import signal
import subprocess
import tempfile
import time
from pathlib import Path

PR_SET_PDEATHSIG = 1  # <linux/prctl.h>
POLL_S = 0.1

try:
    _LIBC = ctypes.CDLL(None, use_errno=True)
except OSError:  # not Linux: no parent-death signal
    _LIBC = None


class JobFailed(RuntimeError):
    """`pelvic-assist optimize` ended with an error; the message is its stderr."""


def _die_with_parent(parent_pid: int):
    """preexec_fn of the child: SIGKILL when the thread that started it ends (the worker dies)."""

    def preexec():
        if _LIBC is not None:
            _LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() != parent_pid:  # the parent died before prctl took effect
            os._exit(1)

    return preexec


def _cancelled() -> bool:
    """Whether the Dask task running this thread was cancelled (False outside a worker)."""
    try:
        from distributed import get_worker
        from distributed.worker import thread_state

        key = getattr(thread_state, "key", None)
        if key is None:
            return False
        ts = get_worker().state.tasks.get(key)
        return ts is None or ts.state == "cancelled"
    except (ImportError, ValueError, AttributeError):
        return False


def run_job(job_text: str, binary: str) -> str:
    """Run the job `job_text` (an OptimizeJob as JSON) and return its result JSON text."""
    exe = os.environ.get("PELVIC_ASSIST_BIN") or binary
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    with tempfile.TemporaryDirectory(prefix="pelvic-sweep-") as tmp:
        job = Path(tmp) / "job.json"
        out = Path(tmp) / "result.json"
        job.write_text(job_text, encoding="utf-8")
        cmd = [exe, "optimize", "--job", str(job), "--out", str(out), "--quiet"]
        child = subprocess.Popen(
            cmd,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            env=env,
            preexec_fn=_die_with_parent(os.getpid()),
        )
        try:
            while True:
                try:
                    _, err = child.communicate(timeout=POLL_S)
                    break
                except subprocess.TimeoutExpired:
                    if _cancelled():
                        raise JobFailed("cancelled")
        finally:
            if child.poll() is None:
                child.kill()
                child.wait()
        if child.returncode != 0:
            msg = err.decode("utf-8", "replace").strip()
            raise JobFailed(f"exit status {child.returncode}: {msg}")
        return out.read_text(encoding="utf-8")
