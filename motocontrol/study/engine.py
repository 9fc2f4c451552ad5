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

:class:`Engine` is the same choice as an object: checked when made (a
worker count within the machine's cores and memory, an address of the TCP
protocol), connected on entering its ``with`` block (a scheduler must send
Dask's handshake within a timeout: a server that accepts and stays silent,
or speaks another protocol, is named at once instead of hanging) and closed
quietly on leaving it; a run of several studies connects once, first.

A script that starts local workers keeps its work under
``if __name__ == "__main__":`` (the workers are new processes that import
the main module). The chunks carry everything they need (their draws come from the study's
seed beforehand), so the results are the same whatever runs them.
Dask (``dask[distributed]``) is an optional dependency:
``pip install "motocontrol[dask]"``.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import socket
import struct
import sys
import time
from collections.abc import Callable, Sequence
from urllib.parse import urlsplit

from .._validate import available_memory, count

__all__ = ["run_chunks", "Engine", "progress_function", "BLAS_ONE_THREAD", "MIN_WORKER_MEMORY", "usable_cores",
           "max_local_workers", "check_scheduler_address"]

#: Environment of the worker processes a study starts: one BLAS thread each.
BLAS_ONE_THREAD = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}

#: Memory one local worker process is given room for [bytes] (512 MiB): a worker
#: with numpy, scipy and python-control loaded holds about 200 MB, and a chunk of
#: 4096 samples at 30 speeds about as much again.
MIN_WORKER_MEMORY = 512 * 2**20

#: Largest handshake a Dask scheduler sends on a new connection [bytes]: it is a
#: small dictionary (about 100 bytes); a longer first frame is not Dask's.
_MAX_HANDSHAKE = 1 << 16


def usable_cores() -> int:
    """Cores this process may run on (its CPU affinity, else ``os.cpu_count()``).

    Returns
    -------
    int
        At least 1.
    """
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def max_local_workers() -> tuple[int, str]:
    """The most local worker processes a study starts, and what sets it.

    One single-threaded worker per usable core (more only wait for each
    other: the chunks are CPU-bound), and no more than the available memory
    holds at :data:`MIN_WORKER_MEMORY` each.

    Returns
    -------
    limit : int
        At least 1.
    reason : str
        The bound in words, for messages.
    """
    cores = usable_cores()
    mem = available_memory()
    by_mem = cores if mem is None else max(1, mem // MIN_WORKER_MEMORY)
    if by_mem < cores:
        return int(by_mem), (f"{mem / 2**30:.1f} GiB of memory available holds {by_mem} "
                             f"worker(s) of {MIN_WORKER_MEMORY // 2**20} MiB")
    return cores, f"this machine has {cores} usable core(s), one single-threaded worker each"


def check_scheduler_address(address) -> tuple[str, int]:
    """``(host, port)`` of a Dask scheduler address, or a ValueError saying what is wrong.

    Accepted: ``tcp://host:port`` and ``host:port`` (Dask's default
    protocol is TCP); IPv6 hosts in brackets (``tcp://[::1]:8786``).

    Parameters
    ----------
    address : str
        The address.

    Returns
    -------
    host : str
    port : int

    Raises
    ------
    TypeError
        If ``address`` is not a string.
    ValueError
        For another protocol (``tls://`` needs certificates, ``inproc://``
        lives inside another process, ``ucx://`` and ``ws://`` need extra
        packages and setup), no port, or a port outside 1-65535.
    """
    if not isinstance(address, str):
        raise TypeError(f"scheduler must be an address string such as 'tcp://host:8786', got "
                        f"{type(address).__name__}")
    text = address.strip()
    expected = "expected tcp://HOST:PORT, e.g. tcp://127.0.0.1:8786"
    scheme = text.split("://", 1)[0].lower() if "://" in text else "tcp"
    if scheme != "tcp":
        why = {"inproc": "an in-process address names a scheduler inside another Python "
                         "process, which cannot be reached from here",
               "tls": "TLS needs certificates, which this option does not take",
               "ucx": "UCX needs the ucx-py package and a UCX network",
               "ws": "websocket schedulers are not supported here",
               "wss": "websocket schedulers are not supported here"}.get(
            scheme, f"{scheme!r} is not a Dask protocol")
        raise ValueError(f"scheduler address {address!r}: {why}; {expected}")
    rest = text.split("://", 1)[1] if "://" in text else text
    try:
        parts = urlsplit(f"tcp://{rest}")
        host, port = parts.hostname, parts.port
    except ValueError as err:
        raise ValueError(f"scheduler address {address!r}: {err}; {expected}") from None
    if not host or port is None or parts.path not in ("", "/") or parts.query:
        raise ValueError(f"scheduler address {address!r} has no host and port; {expected}")
    if not 1 <= port <= 65535:
        raise ValueError(f"scheduler address {address!r}: port {port} is outside 1-65535")
    return host, port


def _shown(data: bytes) -> str:
    text = data[:60].decode("latin-1")
    printable = "".join(c if c.isprintable() else "." for c in text)
    return f"{printable!r}{'...' if len(data) > 60 else ''}"


def _probe(address: str, timeout: float) -> None:
    """Connect to ``address`` and read the handshake a Dask scheduler sends first.

    A Dask comm sends, on every new connection, its handshake: an 8-byte
    little-endian length, then that many bytes of frames whose first is a
    msgpack dictionary with a ``"pickle-protocol"`` key
    (``distributed.comm.core``). Reading it with a socket timeout tells a
    scheduler from a server that accepts and stays silent (where
    :class:`distributed.Client` waits without end) or answers in another
    protocol (whose bytes Dask reads as a frame length of exabytes).

    Raises
    ------
    OSError
        Naming what answered (nothing, a refusal, other bytes) and what was
        expected.
    """
    host, port = check_scheduler_address(address)
    expect = ("a Dask scheduler's handshake (an 8-byte frame length, then a short msgpack "
              "message)")
    try:
        conn = socket.create_connection((host, port), timeout=timeout)
    except socket.timeout:
        raise OSError(f"could not reach the Dask scheduler at {address!r}: no answer to the "
                      f"connection within {timeout:g} s") from None
    except OSError as err:
        raise OSError(f"could not reach the Dask scheduler at {address!r}: "
                      f"{err.strerror or err}") from None
    deadline = time.monotonic() + timeout

    def recv(n: int) -> bytes:
        # one deadline for the whole handshake: a server that sends a byte now and
        # then does not keep the reader waiting longer than the timeout
        left = deadline - time.monotonic()
        if left <= 0:
            raise socket.timeout
        conn.settimeout(left)
        return conn.recv(n)

    with conn:
        data = b""
        try:
            while len(data) < 8:
                chunk = recv(8 - len(data))
                if not chunk:
                    break
                data += chunk
            if len(data) < 8:
                what = "closed the connection" if not data else f"sent only {_shown(data)}"
                raise OSError(f"{address!r} is not a Dask scheduler: it accepted the connection "
                              f"and {what}; expected {expect}")
            (size,) = struct.unpack("<Q", data)
            if size > _MAX_HANDSHAKE:  # not a length Dask sends: show more of what it is
                conn.settimeout(min(timeout, 0.2))
                with contextlib.suppress(OSError):
                    data += conn.recv(52)
                raise OSError(f"{address!r} is not a Dask scheduler: it answered {_shown(data)} "
                              f"(another protocol: an HTTP or other server?); expected {expect}")
            body = b""
            while len(body) < size:
                chunk = recv(size - len(body))
                if not chunk:
                    break
                body += chunk
        except ConnectionError as err:
            raise OSError(f"{address!r} is not a Dask scheduler: it accepted the connection, "
                          f"then {err.strerror or err} (the connection was reset); expected "
                          f"{expect}") from None
        except socket.timeout:
            what = "sent nothing" if not data else f"sent only {_shown(data)}"
            raise OSError(f"{address!r} is not a Dask scheduler, or is one too busy to answer: "
                          f"it accepted the connection and {what} within {timeout:g} s; "
                          f"expected {expect} (a busy scheduler: give it more time, "
                          f"connect_timeout_s or --connect-timeout)") from None
    try:
        from distributed.protocol import loads
        from distributed.protocol.utils import unpack_frames

        info = loads(unpack_frames(body))
        ok = isinstance(info, dict) and "pickle-protocol" in info
    except Exception:  # any decoding failure: the bytes are not Dask's
        ok = False
    if not ok:
        raise OSError(f"{address!r} is not a Dask scheduler: it answered "
                      f"{_shown(data + body)}; expected {expect}")


def progress_function(progress):
    """A progress callback ``(done, total, label)``, or None.

    Parameters
    ----------
    progress : bool, callable or None
        True: a bar on standard error; False or None: none; a callable as
        it is.

    Returns
    -------
    callable or None

    Raises
    ------
    TypeError
        For anything else.
    """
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


@contextlib.contextmanager
def _children_ignore_interrupt():
    """Start processes that ignore SIGINT: a terminal's Ctrl-C then reaches this process only.

    A terminal sends Ctrl-C to the whole foreground process group, the
    local workers included; each would print its own KeyboardInterrupt
    traceback while this process shuts the cluster down. An ignored SIGINT
    survives the start of a new interpreter (Python installs its handler
    only where SIGINT is not ignored), so the workers started here ignore
    it. A Ctrl-C during the start itself (about a second) is lost.
    """
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.getsignal(signal.SIGINT)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old if old is not None else signal.SIG_DFL)


@contextlib.contextmanager
def _quiet_dask():
    """Keep Dask's own log lines (a worker lost at shutdown, a nanny's warning) off stderr."""
    names = ("distributed", "distributed.nanny", "distributed.worker", "distributed.scheduler",
             "distributed.core", "distributed.comm", "tornado", "asyncio")
    saved = {n: logging.getLogger(n).level for n in names}
    for n in names:
        logging.getLogger(n).setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for n, level in saved.items():
            logging.getLogger(n).setLevel(level)


class Engine:
    """Where a study's chunks run, checked when made and connected before any work.

    ``Engine()`` runs in this process; ``Engine(workers=N)`` on a local Dask
    cluster of N single-threaded processes (at most :func:`max_local_workers`);
    ``Engine(scheduler="tcp://host:8786")`` on a running cluster. The checks
    (the count, the address's form) happen on construction; the cluster
    starts, or the scheduler is reached (its handshake read within
    ``connect_timeout_s``), on entering the ``with`` block, and is closed on
    leaving it, quietly. Use one engine for all the studies of a run, so
    that a wrong address fails before the first computation.

    Parameters
    ----------
    workers : int, optional
        Local worker processes.
    scheduler : str, optional
        A running Dask scheduler's address.
    connect_timeout_s : float
        How long [s] to wait for the scheduler's answer (positive, finite).

    Raises
    ------
    ValueError
        If both are given, ``workers`` is below 1 or above the machine's
        bound, the address is malformed or of another protocol, or the
        timeout is not positive and finite.
    TypeError
        For a wrong type.
    """

    def __init__(self, workers: int | None = None, scheduler: str | None = None, *,
                 connect_timeout_s: float = 10.0):
        if workers is not None and scheduler is not None:
            raise ValueError("give workers (a local cluster) or scheduler (an existing one), "
                             "not both")
        if workers is not None:
            workers = count("workers", workers)
            limit, why = max_local_workers()
            if workers > limit:
                raise ValueError(f"workers = {workers} local Dask processes is too many: {why}, "
                                 f"so at most {limit}; for more, start a cluster across machines "
                                 f"and give its scheduler address instead")
        if scheduler is not None:
            check_scheduler_address(scheduler)
        if isinstance(connect_timeout_s, bool) or not isinstance(connect_timeout_s, (int, float)) \
                or not (math.isfinite(connect_timeout_s) and connect_timeout_s > 0):
            raise ValueError(f"connect_timeout_s [s] must be a positive finite number, got "
                             f"{connect_timeout_s!r}")
        self.workers, self.scheduler = workers, scheduler
        self.connect_timeout_s = float(connect_timeout_s)
        self._client = self._cluster = None
        self._quiet = None

    @property
    def in_process(self) -> bool:
        """Whether the tasks run in this process (neither workers nor a scheduler given)."""
        return self.workers is None and self.scheduler is None

    @property
    def description(self) -> str:
        """``"in-process"``, ``"dask: N local workers"`` or ``"dask: <address>"``."""
        if self.workers is not None:
            return f"dask: {self.workers} local workers"
        if self.scheduler is not None:
            return f"dask: {self.scheduler}"
        return "in-process"

    def __enter__(self) -> "Engine":
        if self.in_process:
            return self
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise ImportError("running a study on Dask workers needs dask.distributed: "
                              "pip install 'motocontrol[dask]'") from None
        self._quiet = _quiet_dask()
        self._quiet.__enter__()
        try:
            if self.workers is not None:
                try:
                    # its HTTP server on a free port: a cluster already on the default one
                    # would make distributed warn
                    with _children_ignore_interrupt():
                        self._cluster = LocalCluster(
                            n_workers=self.workers, threads_per_worker=1, processes=True,
                            dashboard_address=":0", env=dict(BLAS_ONE_THREAD),
                            silence_logs=logging.CRITICAL)
                except RuntimeError as err:
                    raise RuntimeError(
                        f"could not start {self.workers} local Dask worker processes ({err}); "
                        f"the workers are new processes that import the main module: a script "
                        f"that starts them must keep its work under 'if __name__ == "
                        f"\"__main__\":', and code read from standard input cannot start "
                        f"them") from None
                self._client = Client(self._cluster)
            else:
                _probe(self.scheduler, self.connect_timeout_s)
                try:
                    self._client = Client(self.scheduler,
                                          timeout=f"{self.connect_timeout_s}s")
                except (OSError, TimeoutError) as err:
                    raise OSError(f"could not reach the Dask scheduler at "
                                  f"{self.scheduler!r}: {err}") from None
                try:  # a scheduler without workers would keep the chunks waiting
                    self._client.wait_for_workers(1, timeout=self.connect_timeout_s)
                except (OSError, TimeoutError):
                    raise OSError(f"the Dask scheduler at {self.scheduler!r} has no workers "
                                  f"(none joined within {self.connect_timeout_s:g} s): start "
                                  f"workers for it (dask worker {self.scheduler})") from None
        except BaseException:
            self.__exit__(*sys.exc_info())
            raise
        return self

    def __exit__(self, *exc) -> bool:
        client, cluster, self._client, self._cluster = self._client, self._cluster, None, None
        try:
            if client is not None:
                with contextlib.suppress(Exception):
                    client.close()
            if cluster is not None:
                with contextlib.suppress(Exception):
                    cluster.close()
        finally:
            quiet, self._quiet = self._quiet, None
            if quiet is not None:
                quiet.__exit__(None, None, None)
        return False

    def run(self, fn: Callable, tasks: Sequence[tuple], *, progress=None,
            label: str = "study") -> list:
        """``fn(*task)`` for every task, in order (module notes).

        Parameters
        ----------
        fn : callable
            A module-level function.
        tasks : sequence of tuple
            The arguments of each call (picklable).
        progress : bool or callable, optional
            As in :func:`run_chunks`.
        label : str
            Name shown with the progress.

        Returns
        -------
        list
            ``fn(*task)`` per task.

        Raises
        ------
        RuntimeError
            If a Dask engine is used outside its ``with`` block.
        """
        show = progress_function(progress)
        tasks = list(tasks)
        total = len(tasks)
        if self.in_process:
            out = []
            for k, task in enumerate(tasks):
                out.append(fn(*task))
                if show:
                    show(k + 1, total, label)
            return out
        if self._client is None:
            raise RuntimeError(f"the engine {self.description!r} is not connected: use it in "
                               f"a 'with' block")
        from distributed import as_completed

        futures = [self._client.submit(fn, *task, pure=False) for task in tasks]
        index = {f.key: k for k, f in enumerate(futures)}
        out = [None] * total
        try:
            for done, fut in enumerate(as_completed(futures), start=1):
                out[index[fut.key]] = fut.result()
                if show:
                    show(done, total, label)
        except BaseException:
            with contextlib.suppress(Exception):
                self._client.cancel(futures)
            raise
        return out


def run_chunks(fn: Callable, tasks: Sequence[tuple], *, workers: int | None = None,
               scheduler: str | None = None, progress=None, label: str = "study",
               connect_timeout_s: float = 10.0, engine: Engine | None = None) -> list:
    """Evaluate ``fn(*task)`` for every task, in order, here or on Dask workers.

    Parameters
    ----------
    fn : callable
        A module-level function (it is sent to the workers by reference).
    tasks : sequence of tuple
        The arguments of each call (picklable).
    workers : int, optional
        Start a local Dask cluster of this many worker processes (at most
        :func:`max_local_workers`).
    scheduler : str, optional
        The address of a running Dask scheduler (``"tcp://host:8786"``).
    progress : bool or callable, optional
        True: a progress bar on standard error; a callable gets
        ``(done, total, label)`` after each chunk.
    label : str
        Name shown with the progress.
    connect_timeout_s : float
        How long [s] to wait for ``scheduler``'s answer.
    engine : Engine, optional
        An engine already entered (its ``with`` block): used instead of
        ``workers`` and ``scheduler``, which must then be None.

    Returns
    -------
    list
        ``fn(*task)`` per task, in the order of ``tasks``.

    Raises
    ------
    ValueError
        If both ``workers`` and ``scheduler`` are given, ``workers`` is out
        of bounds, or the address is malformed.
    ImportError
        If Dask is needed and not installed.
    OSError
        If the scheduler cannot be reached or is not a Dask scheduler
        (naming what answered).
    RuntimeError
        If the local workers cannot start (a script without the
        ``if __name__ == "__main__":`` guard).
    """
    if engine is not None:
        if workers is not None or scheduler is not None:
            raise ValueError("give an engine, or workers / scheduler, not both")
        return engine.run(fn, tasks, progress=progress, label=label)
    progress_function(progress)  # a bad progress fails before any cluster starts
    with Engine(workers, scheduler, connect_timeout_s=connect_timeout_s) as own:
        return own.run(fn, tasks, progress=progress, label=label)
