"""Guards for solver objects that are not thread-safe.

FastAPI runs sync routes in a thread pool, so two requests can call the same object at once.
A CasADi ``nlpsol`` (IPOPT) object called from two threads concurrently crashes the whole
process, so any such object built once and reused (as architecture.md asks: one NLP per problem
structure) must be either

- serialised with :func:`solver_lock` (one lock per named object)::

      with solver_lock("mass_nlp"):
          sol = MASS_NLP(x0=..., p=...)

- or built once per thread with :class:`PerThread`::

      mass_nlp = PerThread(build_mass_nlp)
      sol = mass_nlp.get()(x0=..., p=...)

tests/test_app_concurrency.py checks both patterns under real thread-pool concurrency.
"""

from __future__ import annotations

import threading
from typing import Callable, Generic, TypeVar

T = TypeVar("T")

_registry_lock = threading.Lock()
_locks: dict[str, threading.Lock] = {}


def solver_lock(name: str) -> threading.Lock:
    """The process-wide lock guarding the shared solver object called ``name``."""
    with _registry_lock:
        return _locks.setdefault(name, threading.Lock())


class PerThread(Generic[T]):
    """Lazily build one instance of a non-thread-safe object per thread."""

    def __init__(self, factory: Callable[[], T]) -> None:
        self._factory = factory
        self._local = threading.local()

    def get(self) -> T:
        try:
            return self._local.value
        except AttributeError:
            self._local.value = self._factory()
            return self._local.value
