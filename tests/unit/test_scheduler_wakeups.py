"""One pending scheduler wake-up: a request no earlier than the pending one starts no timer, an
earlier one does, and every request's time is kept (the loop is never woken later than asked)."""

import threading
import time

from axlewhine.scheduler_wakeups import METHOD, Wakeups, coalesce


class Recorder:
    """Times [s] at which ``wake`` was called, on the monotonic clock."""

    def __init__(self):
        self.times = []
        self.event = threading.Event()

    def wake(self):
        self.times.append(time.monotonic())
        self.event.set()


def test_requests_no_earlier_than_the_pending_one_start_no_timer():
    wakeups, rec = Wakeups(), Recorder()
    t0 = time.monotonic()
    started = [wakeups.request(0.2, rec.wake) for _ in range(50)]
    assert started == [True] + [False] * 49
    assert rec.event.wait(2.0)
    time.sleep(0.1)
    assert len(rec.times) == 1 and rec.times[0] - t0 >= 0.2
    # the wake-up has fired: the next request starts a timer again
    assert wakeups.request(0.05, rec.wake)
    time.sleep(0.3)
    assert len(rec.times) == 2


def test_an_earlier_request_starts_its_own_timer():
    wakeups, rec = Wakeups(), Recorder()
    t0 = time.monotonic()
    assert wakeups.request(1.0, rec.wake)
    assert wakeups.request(0.05, rec.wake)          # earlier than the pending one: kept
    assert rec.event.wait(2.0)
    assert rec.times[0] - t0 < 0.5
    time.sleep(1.2)                                 # the first timer still fires in its time
    assert len(rec.times) == 2 and rec.times[1] - t0 >= 1.0


class Scheduler:
    """The part of Snakemake's JobScheduler the wake-up uses: the semaphore its loop waits on."""

    def __init__(self):
        self._open_jobs = threading.Semaphore(0)

    def _schedule_reevalutation(self, delay):
        threading.Timer(delay, self._open_jobs.release).start()


def test_coalesce_replaces_the_method_once_and_wakes_the_loop():
    class Mine(Scheduler):
        pass

    assert coalesce(Mine) and not coalesce(Mine)
    assert getattr(Mine, METHOD).coalesced
    scheduler = Mine()
    before = threading.active_count()
    for _ in range(30):
        scheduler._schedule_reevalutation(0.1)
    assert threading.active_count() - before <= 1
    assert scheduler._open_jobs.acquire(timeout=2.0)
    assert not scheduler._open_jobs.acquire(timeout=0.3)    # one wake-up for the 30 requests


def test_a_scheduler_without_the_method_is_left_alone():
    class Other:
        pass

    assert not coalesce(Other) and not hasattr(Other, METHOD)


def test_snakemakes_scheduler_has_the_method():
    """The installed Snakemake still schedules its wake-ups through METHOD, so coalesce changes it
    (if this fails, check whether its scheduler still piles up timers before adapting)."""
    from snakemake.scheduling.job_scheduler import JobScheduler

    assert callable(getattr(JobScheduler, METHOD, None))
