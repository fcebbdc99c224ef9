"""boundlod.distributed: simplify a mesh file larger than memory in chunks, the tasks on Dask.

The chunk pipeline of `boundlod simplify --memory` (docs/chunks.md): the file is cut into spatial
chunks, each simplified with its chunk borders locked, neighbours merged and simplified again,
pass after pass. Every task is a pure function of files (a task file in, a chunk file and a
record of its bound out, each written atomically), so any scheduler can run a pass's tasks:
here the local threads, or a Dask cluster (python3-distributed) given as `client`.

    from dask.distributed import Client, LocalCluster
    import boundlod.distributed
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        report = boundlod.distributed.simplify("scan.ply", "lod.ply", error="0.1%", client=client)
    report["bound"], report["triangles"]

A worker that dies mid-task is replaced and the task rerun by Dask; it writes the same bytes, so
the result is identical. The output is written atomically: a failed run leaves no file at `out`.
On a cluster of several hosts the work folder must be on a filesystem every worker sees.
"""

import json as _json
import os as _os
import re as _re
import shutil as _shutil
import tempfile as _tempfile

from . import _boundlod, _count, _error_limit

__all__ = ["simplify", "chunk_file", "run_chunk_task_file"]

_UNITS = {"": 1, "b": 1, "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40,
          "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12}


def _memory(value):
    """Bytes: an integer, or "4GiB" / "512MiB" / "1.5GB" as the CLI's --memory."""
    if isinstance(value, int) and not isinstance(value, bool) and value > 0:
        return value
    match = _re.fullmatch(r"\s*([0-9.]+(?:[eE][0-9]+)?)\s*([A-Za-z]*)\s*", value) if isinstance(value, str) else None
    if match and match.group(2).lower() in _UNITS:
        try:
            number = float(match.group(1)) * _UNITS[match.group(2).lower()]
        except ValueError:
            number = 0
        if 0 < number < 2**63:
            return int(number)
    raise ValueError(f"memory: expected a size in bytes or such as '4GiB', '512MiB', not {value!r}")


def chunk_file(path, folder, *, memory="1GiB", chunk_triangles=0):
    """Cuts the PLY or OBJ file `path` into spatial chunks in `folder` (chunk_N.bin and
    manifest.json, docs/chunks.md) in one streaming pass, sized by `memory` (284 bytes per
    triangle) or at most `chunk_triangles` each. Returns the chunker's figures as a dict."""
    return _boundlod._chunk_file(_os.fspath(path), _os.fspath(folder), memory_budget=_memory(memory),
                                 max_chunk_triangles=_count(chunk_triangles, "chunk_triangles"))


def run_chunk_task_file(path):
    """Runs one chunk task from its task file (task_N.json of a pass), the GIL released, on
    whatever process calls it (a Dask worker imports this module to find it). Writes the task's
    chunk file and record, each atomically; returns the record as JSON text."""
    return _boundlod._run_chunk_task_file(_os.fspath(path))


def _dask_runner(client):
    """A pass's task files submitted to `client`, returning once all have run. pure=False: each
    submission its own key, so a rerun pass (a retry of the whole call) is never answered from a
    result Dask still holds for files since deleted; a worker lost mid-task is Dask's to rerun
    (distributed.scheduler.allowed-failures). The first task that raises is raised here, once
    every task of the pass has ended: none still writes when the caller removes the work folder."""
    def run(files):
        from distributed import wait
        futures = client.map(run_chunk_task_file, list(files), pure=False)
        try:
            client.gather(futures)
        except Exception:
            wait(futures)
            raise
        finally:
            client.cancel(futures)  # released: the record files are the results
    return run


def simplify(path, out, *, error=None, triangles=None, memory="1GiB", client=None, work_dir=None,
             chunk_triangles=0, core_triangles=0, certify=True, keep_components=False, threads=0,
             order="bound", run_task_files=None):
    """Simplify the PLY or OBJ file `path` in chunks and write the LOD to `out` (.ply / .obj).

    Arguments:
      error: the bound of the LOD as written never exceeds this: model units (0.01) or a
        percentage of the input's bbox diagonal ("0.5%").
      triangles: stop once the LOD has at most this many. At least one of the two.
      memory: what one task may use (bytes, or "4GiB"): the chunks are sized by it (284 bytes
        per triangle in core) and the final certification is done only when the whole input fits.
        The local threads start a task only while the running ones' inputs fit it together.
      client: a dask.distributed Client whose workers run every pass's tasks (they need this
        boundlod importable and `work_dir` on a filesystem they share). None: local threads.
      work_dir: the folder for the chunks and every pass's files (kept). None: a fresh folder
        beside `out`, removed at the end.
      chunk_triangles, core_triangles: force chunks of at most this many triangles and passes
        that keep at most this many per merge (tests; 0: from `memory`).
      certify: each task's bound is the smaller of its mapping bound and its certified distance.
      keep_components: keep every connected component in the last pass.
      threads: local threads without a client (0: every core).
      order: which edge every task tries next, "bound", "estimate" or "quadric" (as `simplify
        --order`, docs/speed.md); the task files carry it, so every worker runs the same.
      run_task_files: instead of a client, any scheduler: a callable given each pass's task
        files (a list of str), returning once run_chunk_task_file has run every one of them.

    Returns the report as a dict (docs/chunks.md): "bound", a proven upper bound of the two-sided
    Hausdorff distance between `out` as written and the input, and "bound_source"; "triangles";
    "passes", each with its bound and per chunk where it comes from; "chunked", the chunker's
    figures. Infinite figures (no certification done, no threshold) are None. Raises
    boundlod.InputError for a bad file, ValueError for bad arguments, and a task's exception as
    Dask, the scheduler or the thread raised it; `out` is then left as it was.
    """
    limit = _error_limit(error)
    target = _count(triangles, "triangles")
    if limit is None and target < 0:
        raise ValueError("give error= or triangles= (or both)")
    if client is not None and run_task_files is not None:
        raise ValueError("give client= or run_task_files=, not both")
    if client is not None:
        run_task_files = _dask_runner(client)
    budget = _memory(memory)
    source, target_path = _os.path.abspath(_os.fspath(path)), _os.path.abspath(_os.fspath(out))
    own = work_dir is None
    work = (_tempfile.mkdtemp(prefix=_os.path.basename(target_path) + ".boundlod-", dir=_os.path.dirname(target_path))
            if own else _os.path.abspath(_os.fspath(work_dir)))
    try:
        chunks = chunk_file(source, _os.path.join(work, "chunks"), memory=budget, chunk_triangles=chunk_triangles)
        text = _boundlod._simplify_chunked(
            _os.path.join(work, "chunks"), _os.path.join(work, "work"), target_path,
            triangles=target, error=limit, certify=bool(certify), keep_components=bool(keep_components),
            threads=_count(threads, "threads"), memory_budget=budget,
            core_triangles=_count(core_triangles, "core_triangles"), order=str(order),
            run_task_files=run_task_files)
    finally:
        if own:
            _shutil.rmtree(work, ignore_errors=True)
    report = _json.loads(text)
    report["chunked"] = chunks
    report["output"] = target_path
    return report
