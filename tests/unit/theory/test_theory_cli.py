import argparse

import numpy as np
import pytest

from slamsph.theory import cli


def _parser():
    p = argparse.ArgumentParser(prog="slamsph")
    sub = p.add_subparsers(dest="command", required=True)
    cli.register(sub)
    return p


def test_wedge_writes_plot(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("SLAMSPH_CACHE_DIR", str(tmp_path / "cache"))
    args = _parser().parse_args(["theory", "wedge", "--deadrise", "30", "--out", str(tmp_path)])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert "cp_max" in out and "force_coefficient" in out and "pi/2" in out
    assert (tmp_path / "theory_wedge_30.png").stat().st_size > 1000


def test_wedge_no_plot(tmp_path, monkeypatch):
    monkeypatch.setenv("SLAMSPH_CACHE_DIR", str(tmp_path / "cache"))
    args = _parser().parse_args(["theory", "wedge", "--deadrise", "45", "--out", str(tmp_path), "--no-plot"])
    assert args.func(args) == 0
    assert not list(tmp_path.glob("*.png"))


@pytest.mark.parametrize("bad", ["5", "85", "95", "0"])
def test_bad_deadrise(bad, tmp_path):
    args = _parser().parse_args(["theory", "wedge", "--deadrise", bad, "--out", str(tmp_path)])
    with pytest.raises(ValueError, match="deadrise"):
        args.func(args)


def test_cylinder_table_and_csv(tmp_path, capsys):
    from slamsph.io.files import read_csv
    from slamsph.theory import cylinder as cyl

    args = _parser().parse_args(["theory", "cylinder", "--s-over-d", "0.05", "0.1", "0.3", "--out", str(tmp_path)])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert "campbell_weynberg" in out and "mlm" in out and "wrote" in out
    t = read_csv(tmp_path / "cylinder_cs.csv")
    assert list(t["s_over_D"]) == [0.05, 0.1, 0.3]
    assert t["mlm"][1] == pytest.approx(cyl.mlm(0.1), rel=1e-9)
    assert np.isnan(t["mlm"][2])   # past the model's end
    assert t["buoyancy"][2] == pytest.approx(float(cyl.buoyancy_cs(0.3, diameter=0.2, speed=2.0)), rel=1e-9)
    assert args.func(args) == 0    # its own earlier file is replaced


@pytest.mark.parametrize("flags", [["--s-over-d", "1.5"], ["--s-over-d", "nan"], ["--diameter", "0"],
                                   ["--speed", "-2"], ["--gravity", "-1"]])
def test_cylinder_bad_input(flags, tmp_path):
    from slamsph.config import ConfigError

    args = _parser().parse_args(["theory", "cylinder", *flags, "--out", str(tmp_path)])
    with pytest.raises(ConfigError):
        args.func(args)
    assert not (tmp_path / "cylinder_cs.csv").exists()


@pytest.mark.parametrize("command", [["cylinder"], ["table", "--angles", "30"]])
def test_theory_tables_keep_a_file_slamsph_did_not_write(command, tmp_path):
    from slamsph.config import ConfigError

    name = "cylinder_cs.csv" if command[0] == "cylinder" else "similarity_table.csv"
    (tmp_path / name).write_text("x,y\n1,2\n")
    args = _parser().parse_args(["theory", *command, "--out", str(tmp_path)])
    with pytest.raises(ConfigError, match="did not write"):
        args.func(args)
    assert (tmp_path / name).read_text() == "x,y\n1,2\n"
