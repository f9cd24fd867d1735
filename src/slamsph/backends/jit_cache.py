"""Numba's on-disk cache for the loops the backend factories build (issue 23).

A factory (``backends.cpu.make_rates_loop`` and the others) returns an njit closure over the
physics terms the scheme chose. Numba caches a closure under a key that hashes its cell
contents with pickle, and a pickled dispatcher carries a random uuid, so the key differs in
every process and each run compiled its loops again: 12 s of a 22 s quick-start run (the
rates loop 6.6 s, the probe interpolation 4.2 s, the contact test 1.0 s, measured with
cProfile on the 2-core development machine).

``cached(dispatcher)`` gives the closure numba's cache with a key that is the same in every
process for the same code: a description of the closure (its qualified name, bytecode hash and,
recursively, the functions, dispatchers and values it closes over) and a hash of every source
file of the package, so that an edit anywhere in slamsph (a physics term lives in another file
than the loop that calls it) makes a new key. Numba's own index adds its version, the CPU and
the signature. A closure over anything this module cannot describe stays uncached (compiled per
process, as before).

Compiled code that is the same in every process, cached or not (``own_linked_copies``): numba
links a loop's callees (the pair sums, the parallel region's gufunc) into the loop's module as
copies that LLVM optimises again, and an object file holds those copies; in the process that
compiled them, though, the loop calls the callees' first definitions, each compiled in its own
module. Under the pair loops' fast-math flags the second optimisation reorders some sums, so a
loop loaded from the cache gave answers that differed from the 13th digit on (the density
rates and XSPH of a wedge at dx = 1 cm; measured on one state, issue 23). Every loop this module
wraps is therefore compiled with its linked copies private to its module: the process that
compiles it runs the code the cache stores.

On by default; ``SLAMSPH_JIT_CACHE=0`` turns the cache off (each process compiles its loops; the
answers are the same bit for bit). Where numba has no writable cache folder, the loop stays
uncached.
"""

from __future__ import annotations

import hashlib
import os
import types
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import llvmlite.binding as llvm
import numpy as np
from numba.core.caching import FunctionCache
from numba.core.codegen import CPUCodeLibrary
from numba.core.compiler_lock import global_compiler_lock
from numba.core.dispatcher import Dispatcher

_PACKAGE = Path(__file__).resolve().parent.parent


class _Undescribable(Exception):
    """A closure variable with no stable description: the closure is not cached."""


class StableKeyCache(FunctionCache):
    """Numba's function cache with a given key in place of the hash of pickled cell contents."""

    def __init__(self, py_func, token: str):
        self._token = token
        super().__init__(py_func)

    def _index_key(self, sig, codegen):
        return (sig, codegen.magic_tuple(), self._token)


@lru_cache(maxsize=1)
def package_source_hash() -> str:
    """SHA-256 of every ``.py`` file of the package (relative path and content)."""
    h = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*.py")):
        h.update(str(path.relative_to(_PACKAGE)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def describe(obj, depth: int = 0) -> str:
    """A text that is the same in every process for equal closure variables; raises
    ``_Undescribable`` for an object it cannot vouch for."""
    if depth > 40:
        raise _Undescribable("nested too deeply")
    if obj is None or isinstance(obj, (bool, int, float, complex, str, bytes, np.generic)):
        return f"{type(obj).__name__}:{obj!r}"
    if isinstance(obj, (tuple, list)):
        return "(" + ",".join(describe(o, depth + 1) for o in obj) + ")"
    if isinstance(obj, (set, frozenset)):
        return "{" + ",".join(sorted(describe(o, depth + 1) for o in obj)) + "}"
    if isinstance(obj, dict):
        return "{" + ",".join(sorted(f"{describe(k, depth + 1)}:{describe(v, depth + 1)}"
                                     for k, v in obj.items())) + "}"
    if isinstance(obj, np.ndarray):
        return f"array:{obj.dtype}:{obj.shape}:{hashlib.sha256(obj.tobytes()).hexdigest()}"
    if isinstance(obj, Dispatcher):
        return f"njit[{describe(obj.targetoptions, depth + 1)}]{describe(obj.py_func, depth + 1)}"
    if isinstance(obj, types.FunctionType):
        if not obj.__module__ or not obj.__module__.startswith("slamsph"):
            raise _Undescribable(f"function {obj.__qualname__} of {obj.__module__}")
        cells = tuple(c.cell_contents for c in (obj.__closure__ or ()))
        code = hashlib.sha256(obj.__code__.co_code).hexdigest()
        return f"fn:{obj.__module__}.{obj.__qualname__}:{code}:{describe(cells, depth + 1)}"
    raise _Undescribable(type(obj).__name__)


def cache_token(dispatcher: Dispatcher) -> str | None:
    """The cache key of ``dispatcher``: its options (one Python function compiled threaded and
    serial makes two keys) and its function (None: it closes over something without a
    description)."""
    try:
        text = describe(dispatcher)
    except _Undescribable:
        return None
    return hashlib.sha256((package_source_hash() + text).encode()).hexdigest()


def _private_linked_copies(library: CPUCodeLibrary) -> None:
    """Make the copies of other libraries' functions linked into ``library``'s module
    (linkonce_odr, numba's linkage for them) private to it, before its module is optimised."""
    for fn in library._final_module.functions:
        if not fn.is_declaration and fn.linkage == llvm.Linkage.linkonce_odr:
            fn.linkage = llvm.Linkage.internal


@contextmanager
def own_linked_copies():
    """While the block runs, each library numba finalises calls its own, linked copies of its
    callees, the code its object file holds (module docstring), not their first definitions in
    the process. Under numba's compiler lock: no other thread compiles meanwhile."""
    optimise = CPUCodeLibrary._optimize_final_module

    def private_then_optimise(library):
        _private_linked_copies(library)
        optimise(library)

    with global_compiler_lock:
        CPUCodeLibrary._optimize_final_module = private_then_optimise
        try:
            yield
        finally:
            CPUCodeLibrary._optimize_final_module = optimise


def compile_within(dispatcher: Dispatcher, context, *, name: str) -> Dispatcher:
    """``dispatcher``, made to compile every signature (and the njit functions compiled with it)
    inside ``context()``, a context manager: numba has no per-function compile options, so the
    ``compile`` method of this one object, which a call with new argument types goes through,
    is wrapped, by a function called ``name`` (which says, on the dispatcher, which wrapper is
    outermost)."""
    compile_signature = dispatcher.compile

    def compile_in_context(sig):
        with context():
            return compile_signature(sig)

    compile_in_context.__name__ = compile_in_context.__qualname__ = name
    dispatcher.compile = compile_in_context
    return dispatcher


def cache_enabled() -> bool:
    """Whether the factory-built loops use numba's disk cache (``SLAMSPH_JIT_CACHE``, default 1)."""
    return os.environ.get("SLAMSPH_JIT_CACHE", "1") != "0"


def cached(dispatcher: Dispatcher) -> Dispatcher:
    """``dispatcher``, compiled with its own linked copies (``own_linked_copies``) and with
    numba's on-disk cache under a process-independent key (see the module's docstring); no cache
    where no key can be made, numba finds no writable cache folder, or ``SLAMSPH_JIT_CACHE=0``."""
    compile_within(dispatcher, own_linked_copies, name="compile_with_own_linked_copies")
    if not cache_enabled():
        return dispatcher
    token = cache_token(dispatcher)
    if token is not None:
        try:
            dispatcher._cache = StableKeyCache(dispatcher.py_func, token)
        except RuntimeError:  # numba: no locator (no writable folder for this source file)
            pass
    return dispatcher
