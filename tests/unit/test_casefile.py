"""Case files: templates and config.toml load back to equal case objects; bad files give
ConfigError naming the field, the value and what is allowed."""

import dataclasses

import pytest

from slamsph.casefile import field_docs, load_case_file, loads_case, template
from slamsph.cases import CASES, DamBreak, make_case
from slamsph.config import ConfigError, OutputConfig, SchemeConfig
from slamsph.runner import case_config_text


@pytest.mark.parametrize("name", list(CASES))
def test_template_loads_to_the_default_case(name):
    text = template(name)
    assert f'case = "{name}"' in text and "[scheme]" in text and "[output]" in text
    assert loads_case(text) == make_case(name)


@pytest.mark.parametrize("case", [
    make_case("still-water"),
    DamBreak.from_preset("buchner", dx=0.0123, gauges_x=(1.0, 2.5)),
    DamBreak.from_preset("martin-moyce", scheme=SchemeConfig(kernel="wendland", c0=33.3, sps=False),
                         output=OutputConfig(frame_dt=0.01, plots=False, checkpoint_every_steps=7)),
])
def test_config_toml_round_trips(case, tmp_path):
    path = tmp_path / "config.toml"
    path.write_text(case_config_text(case))
    assert load_case_file(path) == case


def test_file_fields_override_the_preset():
    c = loads_case('case = "dam-break"\npreset = "buchner"\ncolumn_height = 0.5\n')
    ref = DamBreak.from_preset("buchner")
    assert c.column_height == 0.5 and c.tank_height == ref.tank_height and c.probes_y == ref.probes_y
    # a preset given separately (the --preset flag) replaces the file's
    c2 = loads_case('case = "dam-break"\npreset = "buchner"\ndx = 0.02\n', preset="martin-moyce")
    assert c2.preset == "martin-moyce" and c2.dx == 0.02
    assert c2.column_width == DamBreak.from_preset("martin-moyce").column_width


def test_ints_become_floats():
    c = loads_case('case = "still-water"\ntank_length = 2\n[scheme]\nc0 = 30\n')
    assert c.tank_length == 2.0 and isinstance(c.tank_length, float) and c.scheme.c0 == 30.0


@pytest.mark.parametrize("text, match", [
    ('dx = 0.01', "missing the top-level key case"),
    ('case = 3', "case = 3 must be a string"),
    ('case = "dam-brake"', "did you mean 'dam-break'"),
    ('case = "dam-break"\ndepht = 1', "unknown key 'depht'"),
    ('case = "still-water"\ndepht = 1', "did you mean 'depth'"),
    ('case = "dam-break"\n[schem]\nkernel = "cubic"', "did you mean 'scheme'"),
    ('case = "dam-break"\n[scheme]\nkernal = "cubic"', "scheme.kernal'; did you mean 'scheme.kernel'"),
    ('case = "dam-break"\n[output]\nframe_dtt = 0.1', "output.frame_dtt'; did you mean 'output.frame_dt'"),
    ('case = "dam-break"\nscheme = 1', "scheme = 1 must be a table"),
    ('case = "dam-break"\n[dx]\na = 1', r"\[dx\] is a table"),
    ('case = "dam-break"\ndx = "fine"', 'dx = "fine" has the wrong type: expected a number'),
    ('case = "dam-break"\ndx = true', "dx = true has the wrong type"),
    ('case = "dam-break"\ngauges_x = 1.0', "gauges_x = 1.0 has the wrong type: expected a list"),
    ('case = "dam-break"\ngauges_x = [1.0, "a"]', r'gauges_x\[1\] = "a"'),
    ('case = "dam-break"\ngauges_x = [5.0]', r"gauges_x contains 5.0 m, outside the tank \(0, 3.22\)"),
    ('case = "dam-break"\n[scheme]\nsps = 1', "scheme.sps = 1 has the wrong type: expected true or false"),
    ('case = "dam-break"\n[scheme]\nfilter_every = 2.5', "scheme.filter_every = 2.5 has the wrong type: expected an integer"),
    ('case = "dam-break"\n[scheme]\nkernel = "gauss"', r'scheme.kernel = "gauss" is not allowed; choose one of \["cubic", "wendland"\]'),
    ('case = "dam-break"\n[scheme]\nc0 = "fast"', 'scheme.c0 = "fast" has the wrong type: expected a number'),
    ('case = "dam-break"\ndx = -0.01', r"dx = -0.01 must be a finite number in \(0, inf\)"),
    ('case = "dam-break"\nt_end = 0', r"t_end = 0.0 must be a finite number in \(0, inf\)"),
    ('case = "dam-break"\ndx = nan', "dx = nan must be a finite number"),
    ('case = "dam-break"\npreset = "nowhere"', 'preset = "nowhere" is not a dam-break preset'),
    ('case = "still-water"\ndx = 0.2', "fewer than 4 particles across depth"),
    ('case = "still-water"\n[output]\ncheckpoint_every_steps = -1', "output.checkpoint_every_steps = -1"),
    ('case = "still-water"\n[output]\nplots = "yes"', 'output.plots = "yes" has the wrong type'),
    ('case = "still-water"\ndx = 1979-05-27', "dx = datetime.date"),
    ('case = "still-water"\ndx = = 1', "not valid TOML"),
    ('case = "still-water"\ndx = 0.01\ndx = 0.02', "not valid TOML"),
])
def test_bad_files_name_the_field(text, match):
    with pytest.raises(ConfigError, match=match):
        loads_case(text)


def test_missing_and_unreadable_files(tmp_path):
    with pytest.raises(ConfigError, match="does not exist"):
        load_case_file(tmp_path / "none.toml")
    bad = tmp_path / "bin.toml"
    bad.write_bytes(b"\xff\xfe\x00case")
    with pytest.raises(ConfigError, match="cannot be read"):
        load_case_file(bad)


def test_every_field_is_documented_with_its_meaning():
    for cls in [*CASES.values(), SchemeConfig, OutputConfig]:
        docs = field_docs(cls)
        missing = [f.name for f in dataclasses.fields(cls) if f.name not in docs]
        assert not missing, f"{cls.__name__}: fields without a docstring line: {missing}"


def test_a_saved_configuration_without_a_field_whose_default_changed_reads_as_its_former_default():
    """A run folder written before ``pressure_readout`` existed read the fluid's pressure next to
    the face: its config.toml must not pass for a run of today's default (the reaction read-out),
    or validate and sweeps would reuse it as one, and --resume would continue it with another
    read-out (``casefile.loads_saved_case``, ``WedgeEntry.FORMER_DEFAULTS``)."""
    from slamsph.cases import SectionEntry, WedgeEntry
    from slamsph.casefile import loads_saved_case
    from slamsph.runner import case_config_text, same_configuration

    for case in (WedgeEntry(dx=0.005), SectionEntry()):
        assert case.pressure_readout == "reaction"
        text = case_config_text(case)
        old = "\n".join(line for line in text.splitlines() if not line.startswith("pressure_readout"))
        assert old != text
        assert loads_saved_case(old).pressure_readout == "fluid"
        assert loads_case(old).pressure_readout == "reaction"  # a user's case file: today's default
        assert not same_configuration(old, case)
        assert same_configuration(old, dataclasses.replace(case, pressure_readout="fluid"))
        assert same_configuration(text, case)
