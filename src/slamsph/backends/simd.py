"""Helpers that keep the CPU pair loops vectorisable by LLVM.

A loop over a particle's neighbours vectorises only if each of its sums is a reduction LLVM
recognises. A floating-point maximum (the signal speed of the time step) is not one in numba
0.68 / LLVM 15 under any fast-math flags, but an integer maximum is. For non-negative finite
IEEE-754 doubles the order of the bit patterns read as int64 is the order of the values, so
``max_j mu_ij`` (mu_ij >= 0) is taken over ``as_bits(mu_ij)`` and converted back once with
``from_bits``: the same number, exactly. A NaN (abs() makes its sign bit 0) has a larger
pattern than every finite value and +inf, so a NaN still comes out as the maximum.
"""

from __future__ import annotations

from numba.core import types
from numba.extending import intrinsic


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
