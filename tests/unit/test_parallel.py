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


def _square(x, *, plus=0):
    return x * x + plus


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


@pytest.mark.parametrize("jobs", [1, 2])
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
def test_an_exception_that_cannot_be_pickled_comes_back_as_its_traceback():
    with parallel.lanes(2):
        step = parallel.in_background(_raise_unpicklable)
        with pytest.raises(AerorepError, match="_Unpicklable: 1 and 2"):
            step.result()


@needs_fork
def test_a_worker_that_dies_gives_an_internal_error_not_a_hang():
    with parallel.lanes(2):
        step = parallel.in_background(_die)
        with pytest.raises(AerorepError, match="ended without a result"):
            step.result()


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_waiting_step_prepares_first_and_computes_on_send(jobs):
    with parallel.lanes(jobs), parallel.waiting_for_input(_square, prepare=lambda: None) as step:
        step.send(12)
        assert step.result() == 144


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_failed_preparation_is_raised_by_result(jobs):
    def prepare():
        raise AerorepError("cannot make the PDF: WeasyPrint could not load")

    with parallel.lanes(jobs), parallel.waiting_for_input(_square, prepare=prepare) as step:
        step.send(3)
        with pytest.raises(AerorepError, match="WeasyPrint could not load"):
            step.result()


@needs_fork
def test_a_waiting_step_that_is_never_sent_anything_is_stopped_not_waited_for():
    with parallel.lanes(2), parallel.waiting_for_input(
            _square, prepare=lambda: time.sleep(600)) as step:
        pass  # the build failed before it had anything to send
    status = step._child.status
    assert os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGTERM


@needs_fork
def test_data_reaches_a_waiting_step_while_later_workers_hold_copies_of_its_pipe():
    with parallel.lanes(2), parallel.waiting_for_input(len) as step:
        other = parallel.in_background(time.sleep, 0.5)  # forked later: inherits the pipe
        step.send("x" * 1_000_000)  # more than a pipe holds
        assert step.result() == 1_000_000
        other.result()


def test_aerorep_jobs_is_read_and_checked(monkeypatch):
    monkeypatch.setenv("AEROREP_JOBS", "1")
    assert parallel.available_jobs() == 1
    monkeypatch.setenv("AEROREP_JOBS", "two")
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
