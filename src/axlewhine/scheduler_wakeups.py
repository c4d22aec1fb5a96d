"""One pending wake-up of Snakemake's job scheduler at a time.

Snakemake 9's ``JobScheduler`` ends every scheduling pass that finds jobs ready to run with
``_schedule_reevalutation(timespan)``: a ``threading.Timer`` of the job-rate limiter's timespan
(1 s by default, always on) that wakes the scheduling loop again. The pass that timer wakes, if
jobs are still waiting (for cores, say), starts another timer. Every job that finishes wakes a
pass, so every finished job starts one such chain, and the chains end only when no job is ready.
A run that keeps jobs waiting for its cores, as the full reproduction does with 593 jobs on 2
cores, piles up one chain per finished job: the loop then runs hundreds of passes a second, each
re-evaluating the params, resources and input sizes of every ready job (Snakemake 9.27.2's main
process took 1066 s of CPU, 40 % of a core, in a 2636 s run; 300 jobs of 0.3 s: 249 threads).
Upstream: snakemake/snakemake PR 3744 (the loop re-run before the rate limiter's wait time) and
issue 3804 (a run forking itself out of threads).

:func:`coalesce` keeps at most the earliest pending wake-up: a request starts a timer only when
none is pending that fires no later than it would. The loop is still woken at least as early as
every request asked, so no scheduling decision is lost or delayed; the rate limiter, which a
cluster run needs, is unchanged.
"""

from __future__ import annotations

import threading
import time

#: The scheduler method that starts a wake-up timer (its name as Snakemake 9 spells it).
METHOD = "_schedule_reevalutation"


class Wakeups:
    """The pending wake-up of one scheduler: its due time on the monotonic clock [s]."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.due: float | None = None

    def request(self, delay: float, wake) -> bool:
        """Call ``wake()`` in ``delay`` [s] unless a pending wake-up comes no later.

        Returns
        -------
        bool
            Whether a timer was started.
        """
        due = time.monotonic() + delay
        with self.lock:
            if self.due is not None and self.due <= due:
                return False
            self.due = due

        def fire():
            with self.lock:
                if self.due == due:
                    self.due = None
            wake()

        threading.Timer(delay, fire).start()
        return True


def coalesce(scheduler_class=None) -> bool:
    """Make ``scheduler_class`` (by default Snakemake's ``JobScheduler``) keep one pending wake-up.

    Returns
    -------
    bool
        Whether the class was changed now (False when it has no such method, as a Snakemake
        that schedules differently would not, or when it was changed before).
    """
    if scheduler_class is None:
        from snakemake.scheduling.job_scheduler import JobScheduler as scheduler_class
    original = getattr(scheduler_class, METHOD, None)
    if original is None or getattr(original, "coalesced", False):
        return False

    def schedule(self, delay):
        wakeups = self.__dict__.get("_wakeups")
        if wakeups is None:
            wakeups = self.__dict__.setdefault("_wakeups", Wakeups())
        wakeups.request(delay, self._open_jobs.release)

    schedule.coalesced = True
    schedule.__doc__ = original.__doc__
    setattr(scheduler_class, METHOD, schedule)
    return True
