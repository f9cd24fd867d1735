"""Helpers that keep the CPU pair loops vectorisable by LLVM.

A loop over a particle's neighbours vectorises only if each of its sums is a reduction LLVM
recognises. A floating-point maximum (the signal speed of the time step) is not one in numba
0.68 / LLVM 15 under any fast-math flags, but an integer maximum is. For non-negative finite
IEEE-754 doubles the order of the bit patterns read as int64 is the order of the values, so
``max_j mu_ij`` (mu_ij >= 0) is taken over ``as_bits(mu_ij)`` and converted back once with
``from_bits``: the same number, exactly. A NaN (abs() makes its sign bit 0) has a larger
pattern than every finite value and +inf, so a NaN still comes out as the maximum.

A vectorised loop with many sums also needs few vector iterations per loop iteration (LLVM's
interleave count), or its accumulators spill: ``compiled_with_interleave``.
"""

from __future__ import annotations

from contextlib import contextmanager

import llvmlite.binding as llvm
from numba.core import types
from numba.extending import intrinsic

from .jit_cache import compile_within


def _bitcast_to(target):
    """Code generator of an LLVM bitcast of the one argument to ``target`` (same width)."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(target))

    return codegen


@intrinsic
def as_bits(typingctx, value):
    """The bit pattern of a float64 as int64 (an LLVM bitcast, no conversion)."""
    return types.int64(types.float64), _bitcast_to(types.int64)


@intrinsic
def from_bits(typingctx, bits):
    """The float64 whose bit pattern is the int64 ``bits`` (inverse of ``as_bits``)."""
    return types.float64(types.int64), _bitcast_to(types.float64)


#: LLVM's interleave count for the vectorised pair loops (vector iterations per loop
#: iteration). Left to itself LLVM picks 4 for the rates loop on AVX2 (16 pairs an iteration):
#: its 12 sums then need 48 vector accumulators, and the loop spills to the stack (on the
#: 2-core AMD Zen 3 of session 8: 337 vmovupd in the loop, 665 of its 1236 instructions touch
#: memory). With 1: the dam-break rates pass 18.0-18.6 ms on 2 threads against 22.4-24.5
#: (interleaved in one process, ``benchmarks/interleave.py``)
PAIR_INTERLEAVE = 1


@contextmanager
def vector_interleave(count: int):
    """LLVM's loop vectoriser with the interleave count ``count`` (its option
    -force-vector-interleave, process-wide) while the block runs; then back to 0, LLVM's
    default (its cost model chooses). Numba compiles under a global lock, so only the code
    compiled in the block is affected."""
    llvm.set_option("slamsph", f"-force-vector-interleave={int(count)}")
    try:
        yield
    finally:
        llvm.set_option("slamsph", "-force-vector-interleave=0")


def compiled_with_interleave(dispatcher, count: int = PAIR_INTERLEAVE):
    """``dispatcher`` (a numba njit function), made to compile every signature (and the njit
    functions it calls that are compiled with it) with the interleave count ``count``
    (``jit_cache.compile_within``: numba has no per-function setting)."""
    return compile_within(dispatcher, lambda: vector_interleave(count), name="compile_with_interleave")
