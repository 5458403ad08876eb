"""`pelvic-assist sweep --engine dask` on a loopback Dask cluster of 2 workers (started and
stopped here): the results are bit-identical to the local engine's, a worker killed mid-sweep
loses no job and leaves no child running, an interrupted sweep resumed runs only the missing
jobs, a cancelled task kills its child, and nothing listens or connects off the loopback.

Every result is compared without its `wall_time_s` (the one field that differs between runs of
the same job); `threads` is compared too (1: both engines run a job on one thread).
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import dask
import psutil
import pytest
from distributed import Client, LocalCluster

# The driver's own modules, from the repository (imported before any cluster: a scheduler in
# this process adds the package it is sent to this process's path).
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))
from pelvic_sweep import driver, task  # noqa: E402

SPEC = {
    "name": "tiny",
    "abilities": [0.2, 0.5, 0.8],
    "subjects": [{"label": "p1"}, {"label": "p2", "mass_kg": 60, "height_m": 1.65}],
    "seeds": [1, 2],
    "budget": 3000,
    "stability_cycles": 3,
}
JOBS = 3 * 2 * 2
TIMEOUT_S = 120


def write_spec(d: Path) -> Path:
    p = d / "spec.json"
    p.write_text(json.dumps(SPEC))
    return p


def results(out: Path) -> dict:
    """hash → result without its wall time."""
    r = {}
    for f in sorted((out / "results").iterdir()):
        assert f.suffix == ".json" and not f.name.startswith("."), f"stray file {f.name}"
        v = json.loads(f.read_text())
        del v["wall_time_s"]
        r[f.stem] = v
    return r


# Every process these tests start carries this mark in its environment (the sweeps, the
# cluster's workers and the jobs they run inherit it), so a pelvic-assist process that has it
# is ours, whoever its parent now is (an orphaned job too); a user's own run on the same
# machine, e.g. a study beside the tests, is not.
_MARK = ("PELVIC_TEST_SWEEP_SESSION", f"{os.getpid()}-{time.time_ns()}")


@pytest.fixture(scope="module", autouse=True)
def _mark_our_processes():
    os.environ[_MARK[0]] = _MARK[1]
    yield
    os.environ.pop(_MARK[0], None)


def ours(cli: str, what: str = "") -> list:
    """Running processes of this pelvic-assist executable started by these tests (their
    environment carries `_MARK`; `what`: a word of their command)."""
    exe = os.path.realpath(cli)
    found = []
    for p in psutil.process_iter(["exe", "cmdline", "status"]):
        try:
            if p.info["exe"] == exe and p.info["status"] != psutil.STATUS_ZOMBIE:
                args = p.info["cmdline"] or []
                if p.environ().get(_MARK[0]) == _MARK[1] and (not what or what in args):
                    found.append(p)
        except psutil.Error:
            pass
    return found


def wait_until(cond, timeout_s: float, every_s: float = 0.005):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        v = cond()
        if v:
            return v
        time.sleep(every_s)
    return cond()


def dask_sweep(cli: str, spec: Path, out: Path, address: str, **kw):
    return subprocess.Popen(
        [cli, "sweep", str(spec), "--out", str(out), "--engine", "dask", "--address", address,
         "--python", sys.executable, "--quiet"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


@pytest.fixture(scope="module")
def reference(cli_path, tmp_path_factory):
    """The local engine's results of SPEC."""
    d = tmp_path_factory.mktemp("local")
    r = subprocess.run([cli_path, "sweep", str(write_spec(d)), "--out", str(d / "out"),
                        "--workers", "2", "--quiet"],
                       capture_output=True, text=True, timeout=TIMEOUT_S)
    assert r.returncode == 0, r.stderr
    assert f"{JOBS} jobs (0 already done, {JOBS} run)" in r.stdout, r.stdout
    res = results(d / "out")
    assert len(res) == JOBS and all(v["threads"] == 1 for v in res.values())
    return res


@pytest.fixture
def cluster(cli_path):
    """A LocalCluster of 2 single-threaded worker processes on loopback, no dashboard."""
    with dask.config.set({"distributed.scheduler.allowed-failures": 5}):
        c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                         scheduler_port=0, dashboard_address=None,
                         scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
    try:
        yield c
    finally:
        c.close()
    # Nothing of ours is left running once the cluster is down.
    assert wait_until(lambda: not ours(cli_path), 10.0), ours(cli_path)


def loopback_only():
    """Every socket of this process and its children is on the loopback."""
    me = psutil.Process()
    for p in [me] + me.children(recursive=True):
        try:
            conns = p.net_connections(kind="inet")
        except psutil.Error:
            continue
        for c in conns:
            for addr in (c.laddr, c.raddr):
                if addr:
                    assert addr.ip in ("127.0.0.1", "::1", "::ffff:127.0.0.1"), (p.pid, c)


def test_dask_results_are_bit_identical_to_the_local_engines(cli_path, reference, cluster, tmp_path):
    out = tmp_path / "out"
    proc = dask_sweep(cli_path, write_spec(tmp_path), out, cluster.scheduler_address)
    loopback_only()
    stdout, stderr = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 0, stderr
    assert f"{JOBS} jobs (0 already done, {JOBS} run)" in stdout, stdout
    loopback_only()
    assert results(out) == reference
    # Each job file's bytes hash to its name, as its result file is named.
    import hashlib
    for f in (out / "jobs").iterdir():
        assert hashlib.sha256(f.read_bytes()).hexdigest() == f.stem
    assert (out / "summary.csv").read_text().count("\n") == JOBS + 1
    assert "support_vs_ability.png" in (out / "report.md").read_text()


def test_a_worker_killed_mid_sweep_loses_no_job(cli_path, reference, cluster, tmp_path):
    out = tmp_path / "out"
    proc = dask_sweep(cli_path, write_spec(tmp_path), out, cluster.scheduler_address)

    def running_job():
        for child in ours(cli_path, "optimize"):
            try:
                worker = child.parent()
            except psutil.Error:
                continue
            if worker is not None and worker.pid != os.getpid():
                return child, worker
        return None

    victim = wait_until(running_job, 60.0)
    assert victim, "no job was seen running on a worker"
    child, worker = victim
    age_s = time.time() - child.create_time()
    worker.kill()  # SIGKILL: no clean-up of its own
    # The job's child dies with its worker (PR_SET_PDEATHSIG) at once, not when its job ends:
    # a job here runs for at least half a second, and it was caught as it started.
    gone = lambda: not child.is_running() or child.status() == psutil.STATUS_ZOMBIE
    assert wait_until(gone, 0.25), f"the child outlived its worker (it had run {age_s:.2f} s)"
    stdout, stderr = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 0, stderr
    assert results(out) == reference, "the killed worker's job was rerun elsewhere, identically"


def test_an_interrupted_sweep_resumed_runs_only_the_missing_jobs(cli_path, reference, cluster, tmp_path):
    spec = write_spec(tmp_path)
    out = tmp_path / "out"
    proc = dask_sweep(cli_path, spec, out, cluster.scheduler_address, start_new_session=True)
    done = lambda: len(list((out / "results").glob("*.json"))) if (out / "results").is_dir() else 0
    assert wait_until(lambda: done() >= 2, 60.0)
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C in its terminal
    stdout, stderr = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 130, (stdout, stderr)
    assert "rerun the same command" in stderr, stderr
    # The cancelled tasks' children are killed by their workers.
    assert wait_until(lambda: not ours(cli_path, "optimize"), 10.0)
    partial = results(out)
    k = len(partial)
    assert 2 <= k < JOBS, f"{k} of {JOBS} results: the sweep ended before it was interrupted"
    assert all(partial[h] == reference[h] for h in partial)
    proc = dask_sweep(cli_path, spec, out, cluster.scheduler_address)
    stdout, stderr = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 0, stderr
    assert f"{JOBS} jobs ({k} already done, {JOBS - k} run)" in stdout, stdout
    assert results(out) == reference


def test_a_cancelled_task_kills_its_child(cli_path, cluster, tmp_path):
    """The driver's task on a worker: cancelling it (as Ctrl-C does) kills its running child
    at once, though its job would run for tens of seconds."""
    job = json.dumps({"name": "long", "ability": 0.3, "cmaes": {"max_evals": 1_000_000}})
    with Client(cluster) as client:
        driver.ship_task_module(client)
        fut = client.submit(task.run_job, job, cli_path, key="pelvic-long", retries=0)
        child = wait_until(lambda: (ours(cli_path, "optimize") or [None])[0], 60.0)
        assert child is not None, "the job never started"
        fut.cancel()
        gone = lambda: not child.is_running() or child.status() == psutil.STATUS_ZOMBIE
        assert wait_until(gone, 3.0, 0.02), "the cancelled task's child still runs"


def test_the_drivers_writer_never_follows_a_planted_symlink(tmp_path):
    """The old writer's `.<name>.tmp-<pid>` (and the target itself) planted as symlinks to a
    file outside: the write replaces the target and leaves the outside file as it was."""
    out = tmp_path / "results"
    out.mkdir()
    victim = tmp_path / "victim.txt"
    victim.write_text("ORIGINAL")
    target = out / "abc.json"
    os.symlink(victim, out / f".abc.json.tmp-{os.getpid()}")
    os.symlink(victim, target)
    driver.write_atomic(target, '{"x": 1}')
    assert victim.read_text() == "ORIGINAL"
    assert not target.is_symlink() and target.read_text() == '{"x": 1}'
    names = sorted(p.name for p in out.iterdir())
    assert names == [f".abc.json.tmp-{os.getpid()}", "abc.json"], names


def test_the_drivers_writer_leaves_a_plain_files_mode_not_the_temporarys(tmp_path):
    """0644 for a new file (what a plain create gives), the replaced file's own mode otherwise;
    never the private 0600 of the temporary."""
    new = tmp_path / "new.json"
    driver.write_atomic(new, "{}")
    assert new.stat().st_mode & 0o7777 == 0o644
    kept = tmp_path / "kept.json"
    kept.write_text("old")
    kept.chmod(0o640)
    driver.write_atomic(kept, "{}")
    assert kept.stat().st_mode & 0o7777 == 0o640 and kept.read_text() == "{}"


@pytest.mark.parametrize("sub", ["jobs", "results"])
def test_the_driver_refuses_a_symlinked_jobs_or_results_folder(tmp_path, sub):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    if sub == "results":
        (sweep / "jobs").mkdir()
    os.symlink(elsewhere, sweep / sub)
    p = subprocess.run(
        [sys.executable, "-m", "pelvic_sweep", "--dir", str(sweep), "--binary", "x", "--workers", "1"],
        cwd=Path(__file__).resolve().parent.parent / "python",
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert p.returncode == 2, p.stderr
    assert f"{sweep / sub} is a symlink" in p.stderr, p.stderr
    assert list(elsewhere.iterdir()) == []


def test_the_driver_refuses_zero_workers(tmp_path):
    p = subprocess.run(
        [sys.executable, "-m", "pelvic_sweep", "--dir", str(tmp_path), "--binary", "x", "--workers", "0"],
        cwd=Path(__file__).resolve().parent.parent / "python",
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert p.returncode == 2 and "--workers 0: at least 1" in p.stderr, p.stderr
