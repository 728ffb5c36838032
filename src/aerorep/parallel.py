"""Independent steps of a report build in forked worker processes.

A report build has steps that need only the vehicle (the drag-loss study, the optimum
thrust programme, the dispersed flights, WeasyPrint's import) and figures that are drawn
one after another. On a machine with more than one core, :func:`lanes` lets
:func:`in_background` run such a step in a forked child process while the parent goes on;
the child sends its result back pickled through a pipe. Forking (not spawning) means the
child starts with the parent's memory: nothing but the result is pickled, and the imports
are not repeated.

Outside :func:`lanes`, on platforms without a safe ``fork`` (Windows, macOS) and with
``AEROREP_JOBS=1``, every step runs in the calling process when it is submitted: the
results are the same either way (the tests build both ways).
"""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import sys
import threading
import traceback
from collections.abc import Callable, Iterator
from typing import Any

from aerorep.errors import AerorepError

_jobs = 1  # worker processes allowed now; set by :func:`lanes`
_inside = False  # inside a :func:`lanes` block


def available_jobs() -> int:
    """Processes a build may use: ``AEROREP_JOBS`` when set, else the usable cores, at most
    2 (a build has about two lanes of independent work); 1 where ``fork`` is unsafe: on
    Windows and macOS, and in a process running other Python threads (a notebook kernel, a
    web server), whose locks a forked child could inherit held."""
    if not hasattr(os, "fork") or sys.platform == "darwin":
        return 1
    text = os.environ.get("AEROREP_JOBS", "").strip()
    if text:
        if not text.isdigit() or int(text) < 1:
            raise AerorepError(f"AEROREP_JOBS must be a whole number of processes (1 or more), "
                               f"got {text[:40]!r}")
        return int(text)
    if threading.active_count() > 1:
        return 1
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return max(1, min(2, cores))


@contextlib.contextmanager
def lanes(jobs: int | None = None) -> Iterator[int]:
    """Allow :func:`in_background` to fork while inside when ``jobs`` > 1 (default: as an
    enclosing ``lanes`` says, else :func:`available_jobs`). Yields the number allowed."""
    global _jobs, _inside
    previous = _jobs, _inside
    if jobs is not None:
        _jobs = max(1, int(jobs))
    elif not _inside:
        _jobs = available_jobs()
    _inside = True
    try:
        yield _jobs
    finally:
        _jobs, _inside = previous


def parallel() -> bool:
    """True inside :func:`lanes` with more than one process allowed."""
    return _jobs > 1


class _Done:
    """A step run in this process: its value, or the exception it raised."""

    def __init__(self, fn: Callable[..., Any], args: tuple, kwargs: dict) -> None:
        self._value = self._error = None
        try:
            self._value = fn(*args, **kwargs)
        except Exception as exc:  # noqa: BLE001 - raised again, unchanged, by result()
            self._error = exc

    def result(self) -> Any:
        if self._error is not None:
            raise self._error
        return self._value


class _Forked:
    """A step running in a forked child; :meth:`result` waits for it."""

    def __init__(self, fn: Callable[..., Any], args: tuple, kwargs: dict) -> None:
        read_end, write_end = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: compute, send, and leave without running the parent's exit
            os.close(read_end)
            status = 0
            try:
                try:
                    payload = pickle.dumps(("value", fn(*args, **kwargs)), protocol=5)
                except Exception as exc:  # noqa: BLE001 - a worker hands back whatever it raised
                    try:
                        payload = pickle.dumps(("error", exc), protocol=5)
                        pickle.loads(payload)  # an exception that cannot come back whole
                    except Exception:  # noqa: BLE001 - a worker hands back whatever it raised
                        payload = pickle.dumps(("trace", traceback.format_exc()), protocol=5)
                with os.fdopen(write_end, "wb") as pipe:
                    pipe.write(payload)
            except BaseException:  # noqa: BLE001 - interrupted: exit without a result
                status = 1
            finally:
                os._exit(status)
        os.close(write_end)
        self.pid, self._read_end, self._name = pid, read_end, getattr(fn, "__name__", "step")
        self._outcome: tuple | None = None
        self.status: int | None = None  # the child's wait status, once reaped

    def result(self) -> Any:
        if self._outcome is None:
            with os.fdopen(self._read_end, "rb") as pipe:
                payload = pipe.read()  # read all before waiting: the child may fill the pipe
            _, status = os.waitpid(self.pid, 0)
            self.status = status
            if not payload:
                raise AerorepError(f"internal error: the worker process of {self._name} ended "
                                   f"without a result (exit status {status})")
            self._outcome = pickle.loads(payload)
        kind, value = self._outcome
        if kind == "value":
            return value
        if kind == "error":
            raise value
        raise AerorepError(f"internal error in the worker process of {self._name}:\n{value}")

    def __del__(self) -> None:  # never leave a zombie behind, even if result() was not asked
        if self._outcome is None:
            with contextlib.suppress(OSError):
                os.close(self._read_end)
            with contextlib.suppress(OSError, ChildProcessError):
                os.waitpid(self.pid, 0)


def in_background(fn: Callable[..., Any], *args, **kwargs):
    """Start ``fn(*args, **kwargs)``; returns an object whose ``result()`` gives its value
    (or raises its exception). Forked when :func:`parallel`, else run here and now."""
    if parallel():
        return _Forked(fn, args, kwargs)
    return _Done(fn, args, kwargs)


class _Waiting:
    """A step that runs ``prepare()`` at once and ``fn(data)`` when :meth:`send` gives it
    ``data``, in this process."""

    def __init__(self, fn: Callable[[Any], Any], prepare: Callable[[], Any] | None) -> None:
        self._fn, self._done = fn, None
        self._prepared = _Done(prepare or (lambda: None), (), {})

    def send(self, data: Any) -> None:
        try:
            self._prepared.result()
        except Exception as exc:  # noqa: BLE001 - the preparation's error, for result()
            self._done = _Done(_raise, (exc,), {})
            return
        self._done = _Done(self._fn, (data,), {})

    def result(self) -> Any:
        if self._done is None:
            raise AerorepError("internal error: result() asked of a step that was sent nothing")
        return self._done.result()

    def close(self) -> None:
        pass


def _raise(exc: Exception):
    raise exc


class _WaitingForked:
    """:class:`_Waiting` in a forked child: ``prepare()`` runs there while the parent goes
    on; the data goes to the child through a second pipe."""

    def __init__(self, fn: Callable[[Any], Any], prepare: Callable[[], Any] | None) -> None:
        data_read, self._data_write = os.pipe()
        data_write = self._data_write

        def step():
            os.close(data_write)  # the child's copy; the parent's goes with send() or close()
            if prepare is not None:
                prepare()
            # a length, then the pickle: children forked after this one hold copies of the
            # write end, so the end of the data cannot be told by the pipe's end of file
            with os.fdopen(data_read, "rb") as pipe:
                header = pipe.read(8)
                if len(header) < 8:  # the parent gave up: nothing to do
                    return None
                payload = pipe.read(int.from_bytes(header, "little"))
            return fn(pickle.loads(payload))

        self._child = _Forked(step, (), {})
        os.close(data_read)
        self._sent = False

    def send(self, data: Any) -> None:
        payload = pickle.dumps(data, protocol=5)
        with os.fdopen(self._data_write, "wb") as pipe:
            pipe.write(len(payload).to_bytes(8, "little") + payload)
        self._sent = True

    def result(self) -> Any:
        if not self._sent:
            raise AerorepError("internal error: result() asked of a step that was sent nothing")
        return self._child.result()

    def close(self) -> None:
        """Stop a child that was sent nothing (the build failed first), and reap it."""
        if not self._sent:
            self._sent = True
            with contextlib.suppress(OSError):
                os.close(self._data_write)
            with contextlib.suppress(OSError):
                os.kill(self._child.pid, signal.SIGTERM)
        with contextlib.suppress(Exception):
            self._child.result()


@contextlib.contextmanager
def waiting_for_input(fn: Callable[[Any], Any], prepare: Callable[[], Any] | None = None):
    """A step ``fn(data)`` whose ``prepare()`` (say, a slow import) starts now and whose
    data comes later by ``send(data)``; ``result()`` then gives ``fn(data)``. Forked when
    :func:`parallel`; the child is stopped and reaped when the block ends."""
    step = _WaitingForked(fn, prepare) if parallel() else _Waiting(fn, prepare)
    try:
        yield step
    finally:
        step.close()
