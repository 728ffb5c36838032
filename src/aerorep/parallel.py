"""Independent steps of a report build in forked worker processes.

A report build has steps that need only the vehicle (the drag-loss study, the optimum
thrust programme, the dispersed flights, WeasyPrint's import) and figures that are drawn
one after another. On a machine with more than one core, :func:`lanes` lets
:func:`in_background` run such a step in a forked child process while the parent goes on;
the child sends its result back pickled through a pipe. Forking (not spawning) means the
child starts with the parent's memory: nothing but the result is pickled, and the imports
are not repeated.

Outside :func:`lanes`, on platforms without a safe ``fork`` (Windows, macOS), with other
Python threads running and with ``AEROREP_JOBS=1``, every step runs in the calling
process when its result is asked for, in the order of the one-process build: the results
are the same either way (the tests build both ways).

A worker that fails with an aerorep error (bad input) raises that error in the parent; any
other failure, or a worker that dies, is a :class:`WorkerError` (an internal error, exit
code 1) carrying the worker's traceback as a note. When the ``lanes`` block is left by an
exception, the workers still running are stopped.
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

_jobs = 1  # 1: everything in this process; more: steps may fork (set by :func:`lanes`)
_inside = False  # inside a :func:`lanes` block
_running: list[_Forked] = []  # workers not yet reaped, in the order they were started


class WorkerError(RuntimeError):
    """A worker process failed other than by an aerorep error, or died: an internal error."""


def fork_is_safe() -> bool:
    """True where a build may fork: POSIX but not macOS, and no other Python thread running
    (a notebook kernel, a web server), whose locks a forked child could inherit held."""
    return (hasattr(os, "fork") and sys.platform != "darwin"
            and threading.active_count() == 1)


def available_jobs() -> int:
    """Processes a build may use: ``AEROREP_JOBS`` when set, else 2 with two or more usable
    cores (a build has about two lanes of independent work); 1 where forking is not safe
    (:func:`fork_is_safe`)."""
    text = os.environ.get("AEROREP_JOBS", "").strip()
    if text:
        if not (text.isascii() and text.isdigit()) or int(text) < 1:
            raise AerorepError(f"AEROREP_JOBS must be a whole number of processes (1 or more), "
                               f"got {text[:40]!r}")
        jobs = int(text)
    else:
        try:
            jobs = min(2, len(os.sched_getaffinity(0)))
        except (AttributeError, OSError):
            jobs = min(2, os.cpu_count() or 1)
    return jobs if fork_is_safe() else 1


@contextlib.contextmanager
def lanes(jobs: int | None = None) -> Iterator[int]:
    """Let :func:`in_background` fork while inside, when ``jobs`` > 1 and forking is safe
    (default: as an enclosing ``lanes`` says, else :func:`available_jobs`). ``jobs`` is a
    switch, not a count: a build has at most four workers at once (WeasyPrint, the two
    drag-loss studies, the dispersed flights), most of them short. Yields the jobs allowed.
    Leaving the block by an exception stops the workers it started that still run."""
    global _jobs, _inside
    previous = _jobs, _inside
    if jobs is not None:
        _jobs = max(1, int(jobs)) if fork_is_safe() else 1
    elif not _inside:
        _jobs = available_jobs()
    _inside = True
    started = len(_running)
    try:
        yield _jobs
    except BaseException:
        for worker in list(_running[started:]):
            worker.stop()
        raise
    finally:
        _jobs, _inside = previous


def parallel() -> bool:
    """True inside :func:`lanes` with more than one process allowed."""
    return _jobs > 1


def _name(fn: Callable) -> str:
    return getattr(fn, "__qualname__", None) or getattr(fn, "__name__", None) or repr(fn)


class _Here:
    """A step run in this process when its result is first asked for."""

    def __init__(self, fn: Callable[..., Any], args: tuple, kwargs: dict) -> None:
        self._call: tuple | None = (fn, args, kwargs)
        self._value = self._error = None

    def result(self) -> Any:
        if self._call is not None:
            fn, args, kwargs = self._call
            self._call = None
            try:
                self._value = fn(*args, **kwargs)
            except Exception as exc:  # noqa: BLE001 - raised again, unchanged, below
                self._error = exc
        if self._error is not None:
            raise self._error
        return self._value


def _child_main(fn: Callable[..., Any], args: tuple, kwargs: dict, write_end: int) -> None:
    """In the forked child: compute, send the outcome, leave without the parent's exit."""
    status = 0
    try:
        try:
            payload = pickle.dumps(("value", fn(*args, **kwargs)), protocol=5)
        except AerorepError as exc:  # bad input, found in the worker: the user's error
            try:
                payload = pickle.dumps(("error", exc), protocol=5)
                pickle.loads(payload)
            except Exception:  # noqa: BLE001 - an error that cannot come back whole
                payload = pickle.dumps(("trace", traceback.format_exc()), protocol=5)
        except Exception:  # noqa: BLE001 - a bug: its traceback goes back
            payload = pickle.dumps(("trace", traceback.format_exc()), protocol=5)
        with os.fdopen(write_end, "wb") as pipe:
            pipe.write(payload)
    except BaseException:  # noqa: BLE001 - interrupted (Ctrl-C, SIGTERM): no result
        status = 1
    finally:
        os._exit(status)


class _Forked:
    """A step running in a forked child; :meth:`result` waits for it."""

    def __init__(self, fn: Callable[..., Any], args: tuple, kwargs: dict,
                 keep_in_child: tuple[int, ...] = ()) -> None:
        self.name = _name(fn)
        self._owner = os.getpid()
        self.pid: int | None = None
        self.status: int | None = None  # the child's wait status, once reaped
        self._read_end: int | None = None
        self._outcome: tuple | None = None
        read_end, write_end = os.pipe()
        try:
            pid = os.fork()
        except BaseException:
            os.close(read_end)
            os.close(write_end)
            raise
        if pid == 0:
            # the child holds no parent-side end of the other workers' pipes: a worker the
            # parent gives up on then gets EPIPE, not a pipe held open by its siblings
            for worker in _running:
                if worker._read_end is not None and worker._read_end not in keep_in_child:
                    with contextlib.suppress(OSError):
                        os.close(worker._read_end)
            for fd in _parent_fds:
                if fd not in keep_in_child:
                    with contextlib.suppress(OSError):
                        os.close(fd)
            _running.clear()  # the parent's workers are not this child's to stop or reap
            _parent_fds.clear()
            os.close(read_end)
            _child_main(fn, args, kwargs, write_end)
        os.close(write_end)
        self.pid, self._read_end = pid, read_end
        _running.append(self)

    def _reap(self) -> bytes:
        """Read the whole result (before waiting: the child may fill the pipe), close the
        pipe and reap the child; returns the bytes read."""
        payload = b""
        try:
            with os.fdopen(self._read_end, "rb") as pipe:
                self._read_end = None
                payload = pipe.read()
        except BaseException:  # interrupted while waiting: stop the child, then reap it
            with contextlib.suppress(OSError):
                os.kill(self.pid, signal.SIGKILL)  # it may ignore SIGTERM
            raise
        finally:
            self._read_end = None
            _, self.status = os.waitpid(self.pid, 0)
            if self in _running:
                _running.remove(self)
        return payload

    def result(self) -> Any:
        if self._outcome is None:
            try:
                payload = self._reap()
            except BaseException:
                self._outcome = ("died", None)
                raise
            try:
                self._outcome = pickle.loads(payload) if payload else ("died", None)
            except Exception:  # noqa: BLE001 - a truncated result: the worker died writing it
                self._outcome = ("died", None)
        kind, value = self._outcome
        if kind == "value":
            return value
        if kind == "error":
            raise value
        if kind == "trace":
            last = value.strip().splitlines()[-1] if value.strip() else "no traceback"
            error = WorkerError(f"in the worker process of {self.name}: {last}")
            error.add_note(f"the worker's traceback:\n{value}")
            raise error
        code = os.waitstatus_to_exitcode(self.status) if self.status is not None else None
        how = (f"killed by signal {-code}" if code is not None and code < 0
               else f"exit code {code}")
        raise WorkerError(f"the worker process of {self.name} ended without a result ({how})")

    def stop(self) -> None:
        """Stop the child if it still runs, and reap it (only in the process that forked
        it: a sibling worker that inherited this object leaves it alone)."""
        if self._outcome is None and self.pid is not None and os.getpid() == self._owner:
            with contextlib.suppress(OSError):
                os.kill(self.pid, signal.SIGKILL)  # it may ignore SIGTERM
            with contextlib.suppress(Exception):
                self.result()

    def __del__(self) -> None:  # never leave a zombie behind, even if result() was not asked
        self.stop()


_parent_fds: set[int] = set()  # the parent's write ends of the waiting steps' data pipes
_PIPE_BYTES = 1 << 20  # a waiting step's data pipe, where Linux allows it


def in_background(fn: Callable[..., Any], *args, **kwargs):
    """Start ``fn(*args, **kwargs)``; returns an object whose ``result()`` gives its value
    (or raises its exception). Forked when :func:`parallel`, else run in this process when
    ``result()`` is first asked for."""
    if parallel():
        return _Forked(fn, args, kwargs)
    return _Here(fn, args, kwargs)


class _MoreAskedThanSent(RuntimeError):
    """A waiting step asked for more data than its parent sent: an internal error."""


class _Waiting:
    """A step whose ``prepare()`` and then ``fn(receive)`` run in this process when its
    result is asked for (in the order of a one-process build); ``receive()`` gives the data
    sent, in order."""

    def __init__(self, fn: Callable[[Callable[[], Any]], Any],
                 prepare: Callable[[], Any] | None) -> None:
        self._fn, self._prepare = fn, prepare
        self._sent: list[Any] = []
        self._done: _Here | None = None

    def send(self, data: Any, *, block: bool = True) -> None:  # noqa: ARG002 - as forked
        if self._done is not None:
            raise RuntimeError("internal error: data sent to a waiting step after its result")
        self._sent.append(data)

    def result(self) -> Any:
        if self._done is None:
            sent = list(self._sent)

            def receive():
                if not sent:
                    raise _MoreAskedThanSent(
                        f"internal error: {_name(self._fn)} asked for more data than was sent")
                return sent.pop(0)

            def run():
                if self._prepare is not None:
                    self._prepare()
                return self._fn(receive)

            self._done = _Here(run, (), {})
        return self._done.result()

    def close(self) -> None:
        pass


class _WaitingForked:
    """:class:`_Waiting` in a forked child: ``prepare()`` runs there at once while the
    parent goes on; each ``send(data)`` goes to the child through a second pipe as a
    length and a pickle (several messages share the pipe), and the child's ``fn`` starts
    on the first while the parent makes the next. The pipe is enlarged where Linux allows
    (to 1 MiB), so that sends that do not block hand over a report's figures whole while
    the child is busy."""

    def __init__(self, fn: Callable[[Callable[[], Any]], Any],
                 prepare: Callable[[], Any] | None) -> None:
        data_read, data_write = os.pipe()
        with contextlib.suppress(ImportError, AttributeError, OSError):  # Linux, to its limit
            import fcntl

            fcntl.fcntl(data_write, fcntl.F_SETPIPE_SZ, _PIPE_BYTES)

        def step():
            os.close(data_write)  # the child's copy: the parent's goes with result() or close()
            if prepare is not None:
                try:
                    prepare()
                except BaseException:
                    os.close(data_read)  # the parent's sends fail at once, not wait on us
                    raise
            with os.fdopen(data_read, "rb") as pipe:

                def receive():
                    header = pipe.read(8)
                    if len(header) < 8:
                        raise _MoreAskedThanSent(
                            f"internal error: {_name(fn)} asked for more data than was sent")
                    return pickle.loads(pipe.read(int.from_bytes(header, "little")))

                return fn(receive)

        step.__qualname__ = _name(fn)
        try:
            self._child = _Forked(step, (), {}, keep_in_child=(data_read,))
        except BaseException:
            os.close(data_read)
            os.close(data_write)
            raise
        os.close(data_read)
        self._data_write: int | None = data_write
        _parent_fds.add(data_write)
        self._asked = False  # result() was asked: no more data, the child is the result's
        self._unsent = bytearray()  # sent but not yet taken by the pipe

    def _close_data(self) -> None:
        if self._data_write is not None:
            _parent_fds.discard(self._data_write)
            with contextlib.suppress(OSError):
                os.close(self._data_write)
            self._data_write = None

    def send(self, data: Any, *, block: bool = True) -> None:
        """Send ``data`` to the child; with ``block`` false, what the pipe does not take at
        once waits here and goes with a later ``send`` or with :meth:`result` (the caller
        goes on while the child is busy and not reading)."""
        if self._asked:
            raise RuntimeError("internal error: data sent to a waiting step after its result")
        if self._data_write is None:
            return  # the child has ended already (its preparation failed): result() says why
        payload = pickle.dumps(data, protocol=5)
        self._unsent += len(payload).to_bytes(8, "little") + payload
        self._push(block=block)

    def _push(self, *, block: bool) -> None:
        fd = self._data_write
        if fd is None:
            return
        os.set_blocking(fd, block)
        try:
            while self._unsent:
                try:
                    written = os.write(fd, self._unsent)
                except BlockingIOError:
                    return  # the pipe is full: the child is busy
                del self._unsent[:written]
        except BrokenPipeError:  # as above: result() says why
            self._unsent.clear()
            self._close_data()

    def result(self) -> Any:
        if not self._asked:
            self._asked = True
            self._push(block=True)
            self._close_data()  # the end of the data: a child asking for more is told so
        return self._child.result()

    def close(self) -> None:
        """Stop a child whose result was not had (the build failed first, or was
        interrupted while waiting: it may wait for data that will not come), and reap it."""
        if os.getpid() != self._child._owner:
            return
        self._asked = True
        self._close_data()
        self._child.stop()  # nothing to do once its result has been read


@contextlib.contextmanager
def waiting_for_input(fn: Callable[[Callable[[], Any]], Any],
                      prepare: Callable[[], Any] | None = None):
    """A step ``fn(receive)`` whose ``prepare()`` (say, a slow import) starts now and whose
    data comes later: each ``send(data)`` is what the step's next ``receive()`` returns, so
    the step can start on the first part while the caller makes the next. ``result()``
    (after the last ``send``) gives ``fn``'s value. Forked when :func:`parallel`, else run
    here when the result is asked for; the child is stopped and reaped when the block ends
    without its result.
    """
    step = _WaitingForked(fn, prepare) if parallel() else _Waiting(fn, prepare)
    try:
        yield step
    finally:
        step.close()
