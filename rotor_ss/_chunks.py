"""Chunked runs of a batched worker, locally or on any ``concurrent.futures.Executor`` (private).

Shared by the mistuning sweeps (``rotor_ss.mistuning``) and the flutter maps (``rotor_ss.flutter_map``).
The chunks' results are joined in chunk order whatever order they complete in, so a result never
depends on the executor or on the chunk size.
"""

from __future__ import annotations

import concurrent.futures as cf

import numpy as np

from ._progress import ProgressTracker
from ._validate import integer


def run_chunks(worker, items, args, chunk_size, executor, progress, desc, unit="rotor"):
    """worker(items[s:e], *args) for every chunk, locally or on an Executor; the dict results joined in order."""
    n = items.shape[0]
    size = integer("chunk_size", chunk_size, minimum=1)
    bounds = [(s, min(s + size, n)) for s in range(0, n, size)]
    results = [None] * len(bounds)
    bar = ProgressTracker(progress, n, desc, unit=unit)
    try:
        if executor is None:
            for i, (s, e) in enumerate(bounds):
                results[i] = worker(items[s:e], *args)
                bar.update(e - s)
        else:
            if not isinstance(executor, cf.Executor) and not hasattr(executor, "submit"):
                raise TypeError("executor must be a concurrent.futures.Executor (e.g. ProcessPoolExecutor, or "
                                f"dask.distributed's Client.get_executor()); got {type(executor).__name__}")
            futures = {executor.submit(worker, items[s:e], *args): i for i, (s, e) in enumerate(bounds)}
            for fut in cf.as_completed(futures):
                i = futures[fut]
                results[i] = fut.result()
                bar.update(bounds[i][1] - bounds[i][0])
    finally:
        bar.close()
    return {key: np.concatenate([r[key] for r in results]) for key in results[0]}
