"""The on-disk cache of the factory-built loops (``slamsph.backends.jit_cache``, issue 23)."""

import os
import subprocess
import sys

import numpy as np
from numba import njit

from slamsph.backends import cpu_cells
from slamsph.backends.jit_cache import cache_token, cached, describe
from slamsph.kernels import CUBIC_SUPPORT, cubic_fw, cubic_w


def _loop_keys(w_fn, support):
    """Keys of the threaded and the serial loop of one interpolation factory call."""
    interp = cpu_cells.make_interpolation_loop.__wrapped__(w_fn, support)
    return sorted(cache_token(c.cell_contents) for c in interp.__closure__
                  if hasattr(c.cell_contents, "py_func"))


def test_the_key_is_the_same_for_equal_closures_and_differs_otherwise():
    a = _loop_keys(cubic_w, CUBIC_SUPPORT)
    assert None not in a and len(set(a)) == 2  # one Python function compiled threaded and serial
    assert _loop_keys(cubic_w, CUBIC_SUPPORT) == a  # a new closure, equal: the same keys
    assert not set(_loop_keys(cubic_w, 2.5)) & set(a)  # another value closed over
    assert not set(_loop_keys(cubic_fw, CUBIC_SUPPORT)) & set(a)  # another kernel function
    # a set of strings (the fast-math flags) is described in one order whatever the hash seed
    assert describe({"reassoc", "nsz", "contract"}) == describe({"contract", "nsz", "reassoc"})


def test_a_closure_over_an_unknown_object_stays_uncached():
    class Opaque:
        pass

    thing = Opaque()

    def f(a):
        return a if thing else a

    d = njit(f)
    assert cache_token(d) is None  # and a function outside slamsph is not vouched for either
    assert cached(d)._cache.__class__.__name__ == "NullCache"


_SCRIPT = """
import numpy as np
from slamsph.backends import cpu_cells
from slamsph.kernels import CUBIC_SUPPORT, cubic_w
interp = cpu_cells.make_interpolation_loop.__wrapped__(cubic_w, CUBIC_SUPPORT)
serial = [c.cell_contents for c in interp.__closure__ if hasattr(c.cell_contents, "py_func")
          and not c.cell_contents.targetoptions.get("parallel")][0]
z = np.zeros(1)
i = np.zeros(1, np.int64)
k = np.zeros(1, np.int8)  # kind
serial(z, z, z, z, z, z, z, k, np.zeros(2, np.int64), i, 0.0, 0.0, 1.0, 1, 1, 1.0, z, z)
print(sum(serial.stats.cache_hits.values()))
"""


def test_a_second_process_loads_the_loop_from_the_cache(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"), SLAMSPH_JIT_CACHE="1")
    run = lambda: subprocess.run([sys.executable, "-c", _SCRIPT], env=env, capture_output=True,  # noqa: E731
                                 text=True, check=True).stdout.split()[-1]
    assert run() == "0"  # compiled
    assert run() == "1"  # loaded
    env["SLAMSPH_JIT_CACHE"] = "0"
    assert run() == "0"  # switched off: compiled again


_RATES_SCRIPT = """
import pickle, sys
import numpy as np
from slamsph.bench import case_simulation
from slamsph.cases import WedgeEntry
mode, folder = sys.argv[1], sys.argv[2]
# a wedge 150 steps into its entry: the water moves (the XSPH and density sums are not zero)
sim = case_simulation(WedgeEntry(dx=0.01).validate(), steps=150 if mode == "compile" else 0)
p, w = sim.particles, sim.work
if mode == "compile":
    state = [p.x, p.y, *sim._pair_velocity(), p.rho, w.pr, p.m, p.kind, w.txx, w.txy, w.tyy,
             w.grx, w.gry, *sim._wall_normals(), *sim._neighbour_args()]
    with open(folder + "/state.pkl", "wb") as f:
        pickle.dump(([np.array(a) for a in state], tuple(sim.params)), f)
with open(folder + "/state.pkl", "rb") as f:
    state, params = pickle.load(f)
outs = [np.zeros(state[0].size) for _ in range(12)]
sim.scheme.rates(*state, type(sim.params)(*params), *outs)
np.save(folder + "/rates_" + mode + ".npy", np.array(outs))
print(sum(sim.scheme.rates.stats.cache_hits.values()))
"""


def test_a_loaded_rates_loop_gives_the_compiled_loop_s_answers_bit_for_bit(tmp_path):
    """The process that compiles the rates loop and one that loads it from the cache compute
    the same rates of one state, bit for bit (``jit_cache.own_linked_copies``; before it the
    density rates and XSPH of this state differed from the 13th digit on)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"), SLAMSPH_JIT_CACHE="1")
    run = lambda mode: subprocess.run([sys.executable, "-c", _RATES_SCRIPT, mode, str(tmp_path)],  # noqa: E731
                                      env=env, capture_output=True, text=True, check=True).stdout.split()[-1]
    assert run("compile") == "0"  # compiled (and saved)
    assert run("load") == "1"  # loaded
    compiled = np.load(tmp_path / "rates_compile.npy")
    loaded = np.load(tmp_path / "rates_load.npy")
    assert np.abs(compiled[0]).max() > 0 and np.abs(compiled[3]).max() > 0  # drho, XSPH at work
    assert compiled.tobytes() == loaded.tobytes()
