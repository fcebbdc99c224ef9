"""boundlod.distributed on a Dask LocalCluster of worker processes (issue 24): the same bytes as the
local threaded run, also when a worker is killed mid-task; a failing task raises and leaves no
file at the output. python3-distributed comes from scripts/setup."""
import os
import signal
import threading
import time

import pytest

import boundlod
import boundlod.distributed
import meshes

# Forced small chunks and merges, so that there are several passes of several tasks.
TARGET = 2000
FORCE = {"chunk_triangles": 6000, "core_triangles": 9000}


@pytest.fixture(scope="module")
def torus_ply(tmp_path_factory):
    path = tmp_path_factory.mktemp("input") / "torus.ply"
    vertices, faces = meshes.torus(n=160)  # 51,200 triangles
    boundlod.write(path, vertices, faces)
    return path


@pytest.fixture(scope="module")
def local_run(torus_ply, tmp_path_factory):
    """The reference: the local threaded run (no client)."""
    out = tmp_path_factory.mktemp("local") / "lod.ply"
    report = boundlod.distributed.simplify(torus_ply, out, triangles=TARGET, threads=2, **FORCE)
    return report, out.read_bytes()


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed", reason="python3-distributed is not installed (scripts/setup)")
    # Loopback only, no dashboard; worker processes as on a real cluster.
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


def same_report(a, b):
    strip = lambda r: {k: v for k, v in r.items() if k != "output"}
    return strip(a) == strip(b)


def test_local_run_does_the_work(local_run):
    report, data = local_run
    assert report["input_triangles"] == 51200
    assert len(report["passes"]) > 1 and max(len(p["chunks"]) for p in report["passes"]) > 1
    assert 0 < report["triangles"] <= TARGET
    assert 0 < report["bound"] and data.startswith(b"ply")


def test_any_scheduler_as_a_callable(torus_ply, local_run, tmp_path):
    """run_task_files from Python: the task files run in reverse order give the same bytes; an
    exception it raises comes out of simplify, and nothing is written."""
    calls = []

    def reverse(files):
        calls.append(len(files))
        for f in reversed(files):
            boundlod.distributed.run_chunk_task_file(f)

    out = tmp_path / "lod.ply"
    report = boundlod.distributed.simplify(torus_ply, out, triangles=TARGET, run_task_files=reverse, **FORCE)
    assert len(calls) >= len(report["passes"]) > 1 and max(calls) > 1
    assert same_report(report, local_run[0]) and out.read_bytes() == local_run[1]

    def failing(files):
        raise RuntimeError("scheduler down")

    with pytest.raises(RuntimeError, match="scheduler down"):
        boundlod.distributed.simplify(torus_ply, tmp_path / "two.ply", triangles=TARGET, run_task_files=failing,
                                      **FORCE)
    assert sorted(os.listdir(tmp_path)) == ["lod.ply"]


def test_dask_run_equals_the_threaded_run(torus_ply, local_run, client, tmp_path):
    out = tmp_path / "lod.ply"
    report = boundlod.distributed.simplify(torus_ply, out, triangles=TARGET, client=client, **FORCE)
    assert same_report(report, local_run[0])
    assert report["triangles"] == local_run[0]["triangles"] and report["bound"] == local_run[0]["bound"]
    assert out.read_bytes() == local_run[1]
    assert os.listdir(tmp_path) == ["lod.ply"]  # the work folder beside it removed


def executing(dask_worker):
    """This worker process's pid and the keys it is executing right now."""
    return os.getpid(), [str(ts.key) for ts in dask_worker.state.executing]


def kill_one_mid_task(client, done, killed):
    """Polls the workers; SIGKILLs the first one seen executing a chunk task (its key recorded)."""
    while not done.is_set():
        try:
            states = client.run(executing)
        except Exception:  # a worker going away under the call
            continue
        for pid, keys in states.values():
            tasks = [k for k in keys if k.startswith("run_chunk_task_file-")]
            if tasks:
                os.kill(pid, signal.SIGKILL)
                killed.append(tasks[0])
                return
        time.sleep(0.005)


def transitions(dask_scheduler, key):
    return [t[2] for t in dask_scheduler.transition_log if t[0] == key]


def killed_run(client, torus_ply, out):
    """One run with a worker SIGKILLed while it executes a chunk task: (report, killed key)."""
    done, killed, result = threading.Event(), [], {}

    def run():
        try:
            result["report"] = boundlod.distributed.simplify(torus_ply, out, triangles=TARGET, client=client, **FORCE)
        finally:
            done.set()

    runner = threading.Thread(target=run)
    runner.start()
    kill_one_mid_task(client, done, killed)
    runner.join()
    return result.get("report"), killed[0] if killed else None


def test_killed_worker_mid_task_changes_nothing(torus_ply, local_run, client, tmp_path):
    # A kill can land just after the task finished (the poll and the signal race on a loaded
    # machine): such a run still has to give the same result, but does not count as mid-task; up
    # to three runs for one that does.
    mid_task = False
    for attempt in range(3):
        out = tmp_path / f"lod{attempt}.ply"
        report, key = killed_run(client, torus_ply, out)
        assert key, "no worker was seen executing a task"
        assert same_report(report, local_run[0])
        assert out.read_bytes() == local_run[1]
        # Executing there and never finished before the worker died, then run again elsewhere:
        # processing, then processing again with no result (memory) in between.
        story = client.run_on_scheduler(transitions, key=key)
        if story.count("processing") >= 2 and "memory" not in story[:story.index("processing", story.index("processing") + 1)]:
            mid_task = True
            break
    assert mid_task, "no kill landed while a task was executing"


def test_failing_task_raises_and_leaves_no_output(torus_ply, client, tmp_path, monkeypatch):
    real = boundlod.distributed.run_chunk_task_file

    def unreadable_task(path):  # shipped by value to the workers: the task file made unreadable JSON
        with open(path, "w") as f:
            f.write("{")
        return real(path)

    monkeypatch.setattr(boundlod.distributed, "run_chunk_task_file", unreadable_task)
    out = tmp_path / "lod.ply"
    with pytest.raises(ValueError, match="task_"):
        boundlod.distributed.simplify(torus_ply, out, triangles=TARGET, client=client, **FORCE)
    assert os.listdir(tmp_path) == []  # no output, no temporary, no work folder
    out.write_bytes(b"older")
    with pytest.raises(ValueError):
        boundlod.distributed.simplify(torus_ply, out, triangles=TARGET, client=client, **FORCE)
    assert out.read_bytes() == b"older" and os.listdir(tmp_path) == ["lod.ply"]


def test_bad_arguments_and_bad_files(tmp_path):
    with pytest.raises(ValueError, match="error= or triangles="):
        boundlod.distributed.simplify(tmp_path / "x.ply", tmp_path / "y.ply")
    with pytest.raises(ValueError, match="memory"):
        boundlod.distributed.simplify(tmp_path / "x.ply", tmp_path / "y.ply", triangles=10, memory="lots")
    with pytest.raises(boundlod.InputError, match="x.ply"):
        boundlod.distributed.simplify(tmp_path / "x.ply", tmp_path / "y.ply", triangles=10)
    assert os.listdir(tmp_path) == []
