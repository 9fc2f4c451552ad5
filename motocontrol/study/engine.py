"""Where a study's chunks run: in this process, on local worker processes, or on a cluster.

:func:`run_chunks` evaluates a list of independent chunks of a study with a
top-level function, and returns the results in the chunks' order:

* in this process (``workers=None, scheduler=None``, the default: nothing to
  start);
* on a :class:`distributed.LocalCluster` of ``workers`` processes that it
  starts and closes, one thread each and one BLAS thread each
  (``OMP_NUM_THREADS``, ``OPENBLAS_NUM_THREADS``, ``MKL_NUM_THREADS`` set to
  1 in the workers' environment, so that the processes do not oversubscribe
  the cores);
* on an existing Dask cluster (``scheduler="tcp://host:8786"``), whose
  workers should be started with those variables set to 1.

A script that starts local workers keeps its work under
``if __name__ == "__main__":`` (the workers are new processes that import
the main module). The chunks carry everything they need (their draws come from the study's
seed beforehand), so the results are the same whatever runs them.
Dask (``dask[distributed]``) is an optional dependency:
``pip install "motocontrol[dask]"``.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

from .._validate import count

__all__ = ["run_chunks", "BLAS_ONE_THREAD"]

#: Environment of the worker processes a study starts: one BLAS thread each.
BLAS_ONE_THREAD = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def _progress_function(progress):
    if progress is None or progress is False:
        return None
    if progress is True:
        def show(done: int, total: int, label: str) -> None:
            width = 30
            filled = round(width * done / total)
            end = "\n" if done == total else ""
            print(f"\r{label} [{'#' * filled}{'.' * (width - filled)}] {done}/{total} chunks",
                  end=end, file=sys.stderr, flush=True)
        return show
    if callable(progress):
        return progress
    raise TypeError(f"progress must be True, False, None or a callable (done, total, label), "
                    f"got {type(progress).__name__}")


def run_chunks(fn: Callable, tasks: Sequence[tuple], *, workers: int | None = None,
               scheduler: str | None = None, progress=None, label: str = "study",
               connect_timeout_s: float = 10.0) -> list:
    """Evaluate ``fn(*task)`` for every task, in order, here or on Dask workers.

    Parameters
    ----------
    fn : callable
        A module-level function (it is sent to the workers by reference).
    tasks : sequence of tuple
        The arguments of each call (picklable).
    workers : int, optional
        Start a local Dask cluster of this many worker processes.
    scheduler : str, optional
        The address of a running Dask scheduler (``"tcp://host:8786"``).
    progress : bool or callable, optional
        True: a progress bar on standard error; a callable gets
        ``(done, total, label)`` after each chunk.
    label : str
        Name shown with the progress.
    connect_timeout_s : float
        How long [s] to try to reach ``scheduler``.

    Returns
    -------
    list
        ``fn(*task)`` per task, in the order of ``tasks``.

    Raises
    ------
    ValueError
        If both ``workers`` and ``scheduler`` are given, or ``workers < 1``.
    ImportError
        If Dask is needed and not installed.
    OSError
        If the scheduler cannot be reached.
    RuntimeError
        If the local workers cannot start (a script without the
        ``if __name__ == "__main__":`` guard).
    """
    show = _progress_function(progress)
    tasks = list(tasks)
    total = len(tasks)
    if workers is not None and scheduler is not None:
        raise ValueError("give workers (a local cluster) or scheduler (an existing one), not both")
    if workers is None and scheduler is None:
        out = []
        for k, task in enumerate(tasks):
            out.append(fn(*task))
            if show:
                show(k + 1, total, label)
        return out
    if workers is not None:
        workers = count("workers", workers)
    if scheduler is not None and not isinstance(scheduler, str):
        raise TypeError(f"scheduler must be an address string such as 'tcp://host:8786', got "
                        f"{type(scheduler).__name__}")
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ImportError("running a study on Dask workers needs dask.distributed: "
                          "pip install 'motocontrol[dask]'") from None
    cluster = None
    try:
        if workers is not None:
            # its HTTP server on a free port: a cluster already on the default one
            # would make distributed warn
            try:
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                       dashboard_address=":0", env=dict(BLAS_ONE_THREAD))
            except RuntimeError as err:
                raise RuntimeError(
                    f"could not start {workers} local Dask worker processes ({err}); the "
                    f"workers are new processes that import the main module: a script that "
                    f"starts them must keep its work under 'if __name__ == \"__main__\":', "
                    f"and code read from standard input cannot start them") from None
            client = Client(cluster)
        else:
            try:
                client = Client(scheduler, timeout=f"{float(connect_timeout_s)}s")
            except (OSError, TimeoutError) as err:
                raise OSError(f"could not reach the Dask scheduler at {scheduler!r}: "
                              f"{err}") from None
        try:
            futures = [client.submit(fn, *task, pure=False) for task in tasks]
            index = {f.key: k for k, f in enumerate(futures)}
            out = [None] * total
            for done, fut in enumerate(as_completed(futures), start=1):
                out[index[fut.key]] = fut.result()
                if show:
                    show(done, total, label)
            return out
        finally:
            client.close()
    finally:
        if cluster is not None:
            cluster.close()
