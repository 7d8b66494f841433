"""Thread-safety guards of app/concurrency.py under real thread-pool concurrency.

One CasADi/IPOPT object called from two threads at once crashes the process. The stand-in
below detects overlapping calls instead of crashing, so each test proves the guard works: the
unguarded control overlaps, the guarded calls never do.
"""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor

from app.concurrency import PerThread, solver_lock


class NotThreadSafe:
    """Records whether two threads were ever inside __call__ at once."""

    def __init__(self):
        self.inside = 0
        self.overlapped = False
        self._count = threading.Lock()

    def __call__(self, x):
        with self._count:
            self.inside += 1
            self.overlapped |= self.inside > 1
        time.sleep(0.002)
        with self._count:
            self.inside -= 1
        return 2 * x


def _hammer(fn, n=64, workers=8):
    with ThreadPoolExecutor(workers) as pool:
        return list(pool.map(fn, range(n)))


def test_unguarded_shared_object_overlaps():
    obj = NotThreadSafe()
    _hammer(obj)
    assert obj.overlapped  # the control: without a guard, calls do overlap


def test_solver_lock_serialises_calls_to_one_shared_object():
    obj = NotThreadSafe()

    def guarded(x):
        with solver_lock("test-nlp"):
            return obj(x)

    assert _hammer(guarded) == [2 * x for x in range(64)]
    assert not obj.overlapped


def test_solver_lock_is_one_lock_per_name():
    assert solver_lock("a") is solver_lock("a")
    assert solver_lock("a") is not solver_lock("b")


def test_per_thread_builds_one_object_per_thread():
    built = []

    def factory():
        obj = NotThreadSafe()
        built.append(obj)
        return obj

    holder = PerThread(factory)
    assert _hammer(lambda x: holder.get()(x), workers=4) == [2 * x for x in range(64)]
    assert 1 <= len(built) <= 4 and not any(o.overlapped for o in built)


def test_concurrent_requests_through_the_thread_pool_agree(client, design, model):
    bodies = [{"design": design}, {"model": model}] * 16
    serial = [client.post("/v1/plc", json=b).json() for b in bodies[:2]]
    answers = _hammer(lambda i: client.post("/v1/plc", json=bodies[i]).json(), n=len(bodies))
    assert answers == [serial[i % 2] for i in range(len(bodies))]
