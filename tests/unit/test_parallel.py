"""aerorep.parallel: steps in forked workers give what the same steps give in-process."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

from aerorep import parallel
from aerorep.errors import AerorepError, InputError

needs_fork = pytest.mark.skipif(not hasattr(os, "fork"), reason="no os.fork on this platform")


@pytest.fixture(autouse=True)
def _fork_even_with_other_threads(request, monkeypatch):
    """Other tests (the browser's) leave threads running, so aerorep would not fork; these
    tests are about the forking itself (but those on threads and on no fork)."""
    name = request.node.name
    if hasattr(os, "fork") and "threads" not in name and "without_fork" not in name:
        monkeypatch.setattr(parallel, "fork_is_safe", lambda: True)


def _square(x, *, plus=0):
    return x * x + plus


def _square_of_sent(receive):
    return receive() ** 2


def _pid():
    return os.getpid()


def _bad_input():
    raise InputError("must be positive, got -1 m", file="v.yaml", key="fins[0].span", line=7,
                     expected="a length such as 0.1 m")


class _Unpicklable(Exception):
    def __init__(self, a, b):
        super().__init__(f"{a} and {b}")

    def __reduce__(self):  # as an exception holding a lock or an open file
        raise TypeError("cannot pickle _Unpicklable")


def _raise_unpicklable():
    raise _Unpicklable(1, 2)


def _die():
    os._exit(3)


@pytest.mark.parametrize("jobs", [1, pytest.param(2, marks=needs_fork)])
def test_a_step_gives_its_value_whether_forked_or_not(jobs):
    with parallel.lanes(jobs):
        step = parallel.in_background(_square, 7, plus=1)
        assert step.result() == 50
        assert step.result() == 50  # asked twice: the same value


@needs_fork
def test_inside_lanes_the_step_runs_in_another_process_and_outside_in_this_one():
    assert parallel.in_background(_pid).result() == os.getpid()
    with parallel.lanes(2):
        assert parallel.in_background(_pid).result() != os.getpid()
    assert not parallel.parallel()


@pytest.mark.parametrize("jobs", [1, 2])
def test_an_input_error_comes_back_whole(jobs):
    with parallel.lanes(jobs):
        step = parallel.in_background(_bad_input)
        with pytest.raises(InputError) as info:
            step.result()
    assert info.value.key == "fins[0].span" and info.value.line == 7
    assert str(info.value) == ("v.yaml:7: fins[0].span: must be positive, got -1 m "
                               "(expected a length such as 0.1 m)")


@needs_fork
def test_a_bug_in_a_worker_is_an_internal_error_with_the_workers_traceback():
    with parallel.lanes(2):
        step = parallel.in_background(_raise_unpicklable)
        with pytest.raises(parallel.WorkerError, match="_raise_unpicklable: .*_Unpicklable: "
                                                       "1 and 2") as info:
            step.result()
    assert not isinstance(info.value, AerorepError)  # the CLI's exit code 1, not 2
    assert "Traceback" in info.value.__notes__[0] and "_raise_unpicklable" in \
        info.value.__notes__[0]


@needs_fork
def test_a_worker_that_dies_gives_an_internal_error_not_a_hang():
    with parallel.lanes(2):
        step = parallel.in_background(_die)
        with pytest.raises(parallel.WorkerError, match="_die ended without a result "
                                                       r"\(exit code 3\)"):
            step.result()


def _raise_value_error():
    raise ValueError("a bug")


def test_a_bug_is_an_internal_error_in_one_process_too():
    step = parallel.in_background(_raise_value_error)
    with pytest.raises(ValueError, match="a bug"):
        step.result()


def test_in_one_process_a_step_runs_when_its_result_is_asked_for():
    calls = []
    step = parallel.in_background(calls.append, 1)
    assert calls == []  # the order of the one-process build: nothing ran yet
    step.result()
    assert calls == [1]


@needs_fork
def test_a_failed_preparation_is_reported_even_after_the_worker_has_ended():
    def prepare():
        raise AerorepError("cannot make the PDF: WeasyPrint could not load")

    with parallel.lanes(2), parallel.waiting_for_input(_square_of_sent, prepare=prepare) as step:
        time.sleep(0.5)  # the worker has failed and closed its end of the data pipe
        step.send(3)  # no BrokenPipeError
        with pytest.raises(AerorepError, match="WeasyPrint could not load"):
            step.result()


@needs_fork
def test_leaving_lanes_by_an_exception_stops_the_running_workers():
    with pytest.raises(KeyError), parallel.lanes(2):
        slow = parallel.in_background(time.sleep, 600)
        raise KeyError("the build failed")
    assert os.WIFSIGNALED(slow.status) and os.WTERMSIG(slow.status) == signal.SIGKILL


@needs_fork
def test_a_worker_given_up_on_does_not_close_other_files():
    with parallel.lanes(2):
        step = parallel.in_background(_die)
        with pytest.raises(parallel.WorkerError):
            step.result()
    read_end, write_end = os.pipe()  # may reuse the numbers of the worker's pipe
    try:
        del step
        import gc

        gc.collect()
        os.write(write_end, b"x")  # still open
        assert os.read(read_end, 1) == b"x"
    finally:
        os.close(read_end)
        os.close(write_end)


def test_without_fork_an_explicit_jobs_still_runs_in_one_process(monkeypatch):
    monkeypatch.delattr(os, "fork", raising=False)
    with parallel.lanes(2) as jobs:
        assert jobs == 1
        assert parallel.in_background(_square, 3).result() == 9


@pytest.mark.parametrize("jobs", [1, pytest.param(2, marks=needs_fork)])
def test_a_waiting_step_receives_what_was_sent_in_order_and_no_more_after_its_result(jobs):
    with parallel.lanes(jobs), parallel.waiting_for_input(
            lambda receive: [receive(), receive()]) as step:
        step.send("first")
        step.send({"second": 2})
        assert step.result() == ["first", {"second": 2}]
        with pytest.raises(RuntimeError, match="after its result"):
            step.send(3)


@needs_fork
def test_a_forked_waiting_step_starts_on_the_first_part_before_the_second_is_sent(tmp_path):
    marker = tmp_path / "started"

    def step_fn(receive):
        first = receive()
        marker.write_text(first)  # the parent waits for this before it sends the rest
        return first + receive()

    with parallel.lanes(2), parallel.waiting_for_input(step_fn) as step:
        step.send("lay out; ")
        deadline = time.monotonic() + 60
        while not marker.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        assert marker.read_text() == "lay out; "
        step.send("then draw")
        assert step.result() == "lay out; then draw"


@pytest.mark.parametrize("jobs", [1, pytest.param(2, marks=needs_fork)])
def test_a_waiting_step_asking_for_more_than_was_sent_is_an_internal_error(jobs):
    with parallel.lanes(jobs), parallel.waiting_for_input(
            lambda receive: [receive(), receive()]) as step:
        step.send("only one")
        with pytest.raises(RuntimeError, match="asked for more data than was sent"):
            step.result()


@needs_fork
def test_a_waiting_steps_pipe_holds_a_reports_figures_where_linux_allows():
    fcntl = pytest.importorskip("fcntl")
    if not hasattr(fcntl, "F_GETPIPE_SZ"):
        pytest.skip("pipe sizes are set only on Linux")
    with parallel.lanes(2), parallel.waiting_for_input(lambda receive: receive()) as step:
        size = fcntl.fcntl(step._data_write, fcntl.F_GETPIPE_SZ)
        step.send(None)
        assert step.result() is None
    with open("/proc/sys/fs/pipe-max-size") as f:
        limit = int(f.read())
    assert size >= min(parallel._PIPE_BYTES, limit) > 65536  # a report's figures: ~0.5 MB


@needs_fork
def test_a_waiting_step_given_up_on_halfway_is_stopped_not_waited_for():
    with pytest.raises(KeyError), parallel.lanes(2), parallel.waiting_for_input(
            lambda receive: [receive(), receive()]) as step:
        step.send("the layout")
        raise KeyError("a figure failed to draw")
    status = step._child.status
    assert os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGKILL


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_waiting_step_prepares_first_and_computes_on_send(jobs):
    with parallel.lanes(jobs), parallel.waiting_for_input(_square_of_sent, prepare=lambda: None) as step:
        step.send(12)
        assert step.result() == 144


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_failed_preparation_is_raised_by_result(jobs):
    def prepare():
        raise AerorepError("cannot make the PDF: WeasyPrint could not load")

    with parallel.lanes(jobs), parallel.waiting_for_input(_square_of_sent, prepare=prepare) as step:
        step.send(3)
        with pytest.raises(AerorepError, match="WeasyPrint could not load"):
            step.result()


@needs_fork
def test_a_waiting_step_that_is_never_sent_anything_is_stopped_not_waited_for():
    with parallel.lanes(2), parallel.waiting_for_input(
            _square_of_sent, prepare=lambda: time.sleep(600)) as step:
        pass  # the build failed before it had anything to send
    status = step._child.status
    assert os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGKILL


@needs_fork
def test_data_reaches_a_waiting_step_while_later_workers_hold_copies_of_its_pipe():
    with parallel.lanes(2), parallel.waiting_for_input(lambda receive: len(receive())) as step:
        other = parallel.in_background(time.sleep, 0.5)  # forked later: inherits the pipe
        step.send("x" * 1_000_000)  # more than a pipe holds
        assert step.result() == 1_000_000
        other.result()


def test_aerorep_jobs_is_read_and_checked(monkeypatch):
    monkeypatch.setenv("AEROREP_JOBS", "1")
    assert parallel.available_jobs() == 1
    for text in ("two", "0", "²"):
        monkeypatch.setenv("AEROREP_JOBS", text)
        with pytest.raises(AerorepError, match="AEROREP_JOBS must be a whole number"):
            parallel.available_jobs()


@needs_fork
def test_no_fork_by_default_while_other_threads_run(monkeypatch):
    monkeypatch.delenv("AEROREP_JOBS", raising=False)
    stop = threading.Event()
    thread = threading.Thread(target=stop.wait)
    thread.start()
    try:
        assert parallel.available_jobs() == 1
    finally:
        stop.set()
        thread.join()


def test_an_inner_default_keeps_the_outer_choice():
    with parallel.lanes(1), parallel.lanes() as jobs:  # build_report(jobs=None) in -j 1
        assert jobs == 1 and not parallel.parallel()
    with parallel.lanes(2), parallel.lanes(1):
        assert not parallel.parallel()


@needs_fork
def test_a_send_that_does_not_block_returns_while_the_child_is_busy_not_reading(tmp_path):
    go = tmp_path / "go"

    def step_fn(receive):
        first = receive()
        deadline = time.monotonic() + 60  # the parent sends the rest, then says go
        while not go.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        return first, go.exists(), len(receive()), receive()

    with parallel.lanes(2), parallel.waiting_for_input(step_fn) as step:
        step.send("layout")
        step.send("x" * 3_000_000, block=False)  # more than a pipe holds: the rest waits here
        step.send("last", block=False)
        go.write_text("")  # reached only if the sends did not wait for the busy child
        assert step.result() == ("layout", True, 3_000_000, "last")
