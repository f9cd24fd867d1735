"""The interleave count of the pair loops (``backends.simd.compiled_with_interleave``): it takes
effect for the wrapped function only, and LLVM's default returns after its compilation."""
import re

import numpy as np
from numba import njit

from slamsph.backends import cpu, simd


def _sum(a):
    s = 0.0
    for k in range(a.shape[0]):
        s += a[k] * a[k]
    return s


def _fresh():
    return njit(fastmath={"reassoc", "nsz"})(_sum)


def _vector_ops(f):
    """Instructions of the compiled code that work on more than one double (packed SIMD)."""
    asm = "\n".join(f.inspect_asm().values())
    return len(re.findall(r"^\s+v?(?:add|fmadd\w*|mul)pd\b", asm, re.M))


def test_interleave_count_applies_to_the_wrapped_function_only():
    a = np.linspace(0.0, 1.0, 1001)
    before = _fresh()
    before(a)
    one = simd.compiled_with_interleave(_fresh(), 1)
    four = simd.compiled_with_interleave(_fresh(), 4)
    after = _fresh()
    for f in (before, one, four, after):
        assert np.isclose(f(a), float(a @ a), rtol=1e-13)
    # 4 vector iterations per loop iteration: more packed operations than with 1
    assert _vector_ops(four) > _vector_ops(one) > 0
    # and LLVM's own choice again for what is compiled later
    assert _vector_ops(after) == _vector_ops(before)


def test_the_pair_loops_compile_with_the_chosen_count():
    from slamsph.kernels import get_kernel

    k = get_kernel("cubic")
    loop = cpu.make_sps_loop(k.fw, k.support)
    assert loop.compile.__name__ == "compile_with_interleave"  # the wrapper, not numba's own
    assert simd.PAIR_INTERLEAVE >= 1
