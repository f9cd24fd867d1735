"""Property (issue 21 item 7): every subcommand, driven with random bad values of its flags (and
random valid ones beside them), exits 2 with one line on stderr and no traceback, and changes
nothing in a folder that existed before -- in the style of the case-file fuzz test.

Every value drawn for a flag here is invalid for it (or the command gets at least one invalid
one), so no example may run a simulation; a flag added to the command line without an entry in
``BAD`` fails ``test_every_flag_is_fuzzed``.
"""

import contextlib
import io
import math
import os
import tempfile
from pathlib import Path

import numba
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from slamsph.backends.cuda import available as cuda_available
from slamsph.cli import build_parser, main

TEXT = st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=126), min_size=1, max_size=12)
NOT_A_NUMBER = st.sampled_from(["abc", "1,5", "0x", "one", "1e", "--", "true", "[1]"])


def _floats(bad):
    """floats for which ``bad(x)`` holds, as argv text, and text that is no number."""
    return st.one_of(st.floats(allow_nan=True).filter(bad).map(repr), NOT_A_NUMBER)


def _ints(bad):
    return st.one_of(st.integers(-10**6, 10**6).filter(bad).map(str), NOT_A_NUMBER,
                     st.sampled_from(["1.5", "nan"]))


def _not_in(*allowed):
    return TEXT.filter(lambda s: s not in allowed)


NONPOS = _floats(lambda x: not (math.isfinite(x) and x > 0))
MAX_THREADS = numba.config.NUMBA_NUM_THREADS
BAD_SET = st.one_of(
    TEXT.filter(lambda s: "=" not in s),                                       # no NAME=VALUE
    TEXT.map(lambda s: f"zz_{s.replace('=', '')}=1"),                           # no such field
    st.sampled_from(["dx=abc", "dx=-1", "dx=true", "t_end=0", "scheme.kernel=gauss",
                     "scheme.kernal=cubic", "scheme.cfl=-1", "scheme.gamma=40", "output.plots=2",
                     "output.probe_dt=-1", "scheme=1", "scheme.sps=yes", "max_out_fraction=2"]),
)
BACKENDS = ("cpu",) if cuda_available() else ("cpu", "cuda")

#: command -> flag -> strategy of bad values (None: a switch, drawn or not, never bad alone)
BAD = {
    "run": {
        "--preset": _not_in("marin", "buchner", "martin-moyce"),
        "--dx": NONPOS, "--t-end": NONPOS,
        "--deadrise": _floats(lambda x: not 0 < x < 90),
        "--velocity": NONPOS, "--v0": NONPOS,
        "--motion": _not_in("imposed", "free"),
        "--mass": _floats(lambda x: x != 0),
        # |heel| >= 30: the wedge's deadrise (30 deg); the section (a cylinder of 0.1 m, keel
        # 1 cm above the water) dips 0.1 (1 - cos 30 deg) = 1.3 cm below its keel: in the water;
        # |heel| >= 90 refused outright
        "--heel": _floats(lambda x: not abs(x) < 30),
        # |U| >= 20 m/s: the wedge or section reaches a side wall before t_end
        "--horizontal-velocity": _floats(lambda x: not (math.isfinite(x) and abs(x) < 20)),
        "--set": BAD_SET,
        "--resume": st.sampled_from(["{pre}", "{pre}/nope"]),
        "--max-steps": _ints(lambda x: x < 0),
        "--backend": _not_in(*BACKENDS),
        "--scheme": _not_in("default", "seed", "fourtakas"),
        "--out": None, "--force": None, "--quiet": None, "--no-plots": None,
    },
    "init": {"--preset": _not_in("marin", "buchner", "martin-moyce")},
    "plot": {},
    "animate": {"--out": st.sampled_from(["{pre}/a.png", "{pre}/a", "{pre}/a.gif.txt"]),
                "--fps": _ints(lambda x: x < 1), "--every": _ints(lambda x: x < 1)},
    "bench": {
        "--case": _not_in("dam-break", "still-water", "wedge"),
        "--steps": _ints(lambda x: x < 1), "--dx": NONPOS,
        "--threads": _ints(lambda x: not 1 <= x <= MAX_THREADS),
        "--set": BAD_SET, "--probe-every": _ints(lambda x: x < 1),
        "--backend": _not_in(*BACKENDS),
        "--json": None, "--scaling": None, "--large": None, "--out": None,
    },
    "theory": {"--deadrise": _floats(lambda x: not 7.5 <= x <= 80),
               "--resolution": _floats(lambda x: not 0.5 <= x <= 4), "--out": None, "--no-plot": None},
    "validate": {"--threads": _ints(lambda x: not 1 <= x <= MAX_THREADS), "--workers": _ints(lambda x: x < 1),
                 "--only": TEXT.map(lambda s: "zz" + s),
                 "--report-only": st.just(""), "--out": None, "--quick": None, "--verbose": None},
    "sweep": {"--workers": _ints(lambda x: x < 1), "--numba-threads": _ints(lambda x: x < 1),
              "--connect-timeout": NONPOS, "--scheduler": TEXT.filter(lambda s: "://" not in s),
              "--out": None, "--no-plots": None, "--quiet": None},
}
#: flags that do something other than take a value to check: not fuzzed
NOT_FUZZED = {"validate": {"--list"}}
POSITIONAL = {
    "run": st.one_of(st.sampled_from(["wedge", "still-water", "dam-break", "section"]),
                     _not_in("wedge", "still-water", "dam-break", "section", "sweep"),
                     st.just("{pre}/nope.toml")),
    "init": _not_in("wedge", "still-water", "dam-break", "section", "sweep"),
    "plot": st.sampled_from(["{pre}", "{pre}/nope", "{pre}/notes.txt"]),
    "animate": st.sampled_from(["{pre}", "{pre}/nope"]),
    "sweep": st.sampled_from(["{sweep}", "{pre}/nope.toml", "{bad_sweep}"]),
}


def test_every_flag_is_fuzzed():
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    for name, parser in sub.choices.items():
        if name == "cases":
            continue
        if name == "theory":
            parser = next(a for a in parser._actions if a.dest == "theory_command").choices["wedge"]
        flags = {s for a in parser._actions for s in a.option_strings if s.startswith("--") and s != "--help"}
        assert flags - NOT_FUZZED.get(name, set()) == set(BAD[name]), name


@st.composite
def commands(draw):
    """(argv with {pre}, {sweep}, {bad_sweep} placeholders)."""
    name = draw(st.sampled_from(sorted(BAD)))
    flags = BAD[name]
    argv = [name] if name != "theory" else ["theory", "wedge"]
    if name in POSITIONAL:
        argv.append(draw(POSITIONAL[name]))
    valued = [f for f, s in flags.items() if s is not None]
    chosen = draw(st.lists(st.sampled_from(valued), min_size=1, max_size=3, unique=True)) if valued else []
    if name == "theory" and "--deadrise" not in chosen:
        argv += ["--deadrise", "30"]  # required; then a bad value comes from the other flags
        if "--resolution" not in chosen:
            chosen.append("--resolution")
    for flag in chosen:
        value = draw(flags[flag])
        argv += [flag] if value == "" else [flag, value]
    for flag in (f for f, s in flags.items() if s is None and f != "--out"):
        if draw(st.booleans()):
            argv.append(flag)
    if "--out" in flags and flags["--out"] is None:
        argv += ["--out", "{pre}/new"]
    return argv


def _state(root: Path) -> dict:
    return {str(p.relative_to(root)): (p.stat().st_mtime_ns, p.read_bytes() if p.is_file() else None)
            for p in sorted(root.rglob("*"))}


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(argv=commands())
def test_bad_flags_exit_2_with_one_line_and_change_nothing(argv):
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        pre = tmp / "pre"
        pre.mkdir()
        (pre / "notes.txt").write_text("the user's notes\n")
        (pre / "data").mkdir()
        (pre / "data" / "exp.csv").write_text("t,p\n0,1\n")
        sweep = tmp / "sweep.toml"
        sweep.write_text('[base]\ncase = "wedge"\ndx = 0.012\n[vary]\ndeadrise = [30, 45]\n')
        bad_sweep = tmp / "bad.toml"
        bad_sweep.write_text('[base]\ncase = "wedge"\n[vary]\ndeadrsie = [30]\n')
        args = [a.replace("{pre}", str(pre)).replace("{sweep}", str(sweep)).replace("{bad_sweep}", str(bad_sweep))
                for a in argv]
        before = _state(pre)
        err, out = io.StringIO(), io.StringIO()
        cwd = os.getcwd()
        os.chdir(pre)  # anything written to a default place lands in the pre-existing folder
        try:
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
                try:
                    rc = main(args)
                except SystemExit as exc:
                    rc = exc.code
        finally:
            os.chdir(cwd)
        text = err.getvalue()
        assert rc == 2, (args, rc, text, out.getvalue()[-500:])
        assert "Traceback" not in text and text.count("\n") == 1 and text.endswith("\n"), (args, text)
        assert _state(pre) == before, args
