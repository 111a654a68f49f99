# SPDX-License-Identifier: GPL-3.0-or-later
"""fragsim.Config: loading, reading keys, overrides, the resolved TOML, and ConfigError with the
CLI's one-line messages."""
import pytest

import fragsim
from conftest import SMALL, run_cli, set_args


def cli_error(*args):
    """The one-line message `fragsim` prints for a bad config (after 'error: '), and its exit code."""
    result = run_cli(*args, "--quiet", check=False)
    assert result.stderr.startswith("error: ") and result.stderr.endswith("\n"), result.stderr
    assert result.stderr.count("\n") == 1, result.stderr
    return result.stderr[len("error: "):-1], result.returncode


def test_load_by_name_reads_the_scene_file():
    cfg = fragsim.Config.load("explosion")
    # assets/scenes/explosion.toml: the paper's disc.
    assert cfg["solid.diameter"] == 40.0
    assert cfg["solid.cell"] == 1.07
    assert cfg["scene.kind"] == "explosion"
    assert cfg.name == "explosion"
    # Types follow the key table: bool, int, float, str.
    assert cfg["breaking.enabled"] is True
    assert type(cfg["solid.seed"]) is int and cfg["solid.seed"] == 1
    assert type(cfg["run.quiet_steps"]) is int
    assert type(cfg["material.E"]) is float


def test_load_by_path_equals_load_by_name(tmp_path):
    by_name = fragsim.Config.load("explosion")
    by_path = fragsim.Config.load(fragsim.scene_path("explosion"))
    assert by_path.to_toml() == by_name.to_toml()
    # A path-like object works too.
    import pathlib
    assert fragsim.Config.load(pathlib.Path(fragsim.scene_path("impact"))).name == "impact"


def test_overrides_in_set_syntax():
    cfg = fragsim.Config.load("explosion", set={"solid.seed": 3, "breaking.mode": "all", "damping.enabled": True,
                                                "run.t_max": 1e-3})
    assert cfg["solid.seed"] == 3
    assert cfg["breaking.mode"] == "all"
    assert cfg["damping.enabled"] is True
    assert cfg["run.t_max"] == 1e-3
    assert cfg.overrides == ["solid.seed=3", "breaking.mode=all", "damping.enabled=true", "run.t_max=0.001"]
    # A list of "key=value" strings is the same.
    assert fragsim.Config.load("explosion", set=cfg.overrides).to_toml() == cfg.to_toml()


def test_with_set_returns_a_changed_copy():
    cfg = fragsim.Config.load("explosion")
    changed = cfg.with_set({"breaking.t_eps": 0.05})
    assert changed["breaking.t_eps"] == 0.05
    assert cfg["breaking.t_eps"] == 0.03  # the original is unchanged
    assert changed.with_set({"solid.seed": 9})["breaking.t_eps"] == 0.05  # overrides accumulate
    assert changed.hash != cfg.hash


def test_to_toml_is_the_cli_config_toml(tmp_path):
    # The resolved config the CLI writes into config.toml, for the same file and overrides.
    overrides = dict(SMALL, **{"solid.seed": 4, "breaking.mode": "all"})
    run_cli("run", "explosion", *set_args(overrides), "--set", "run.t_max=1e-5", "--quiet", "--out", str(tmp_path))
    cfg = fragsim.Config.load("explosion", set=overrides).with_set({"run.t_max": 1e-5})
    assert cfg.to_toml() == (tmp_path / "config.toml").read_text()
    # ... and it reads back as the same config.
    assert fragsim.Config.from_toml(cfg.to_toml()).to_toml() == cfg.to_toml()


def test_keys_are_the_key_table():
    cfg = fragsim.Config.load("impact")
    names = [k["name"] for k in fragsim.keys()]
    assert cfg.keys() == names == list(cfg)
    assert len(cfg) == len(names)
    assert "run.t_max" in cfg and "run.nonsense" not in cfg
    assert set(cfg.to_dict()) == set(names)
    listed = run_cli("keys").stdout
    assert all(name in listed for name in names)


def test_bad_key_raises_config_error_with_the_cli_message(tmp_path):
    message, code = cli_error("run", "explosion", "--set", "solid.colour=3", "--out", str(tmp_path / "o"))
    assert code == 2
    with pytest.raises(fragsim.ConfigError) as e:
        fragsim.Config.load("explosion", set={"solid.colour": 3})
    assert str(e.value) == message
    assert "solid.colour" in message
    # The same from with_set, and from a file.
    with pytest.raises(fragsim.ConfigError) as e:
        fragsim.Config.load("explosion").with_set({"solid.colour": 3})
    assert str(e.value) == message
    bad = tmp_path / "unknown.toml"
    bad.write_text("[solid]\ncolour = 3\n")
    message, _ = cli_error("run", str(bad), "--out", str(tmp_path / "o"))
    with pytest.raises(fragsim.ConfigError) as e:
        fragsim.Config.load(bad)
    assert str(e.value) == message
    # Reading an unknown key.
    with pytest.raises(fragsim.ConfigError, match="unknown key 'solid.colour'"):
        fragsim.Config.load("explosion")["solid.colour"]
    assert issubclass(fragsim.ConfigError, ValueError)


def test_bad_value_raises_config_error_with_the_cli_message(tmp_path):
    for overrides in ({"solid.diameter": -1}, {"material.E": "abc"}, {"breaking.mode": "sideways"},
                      {"run.quiet_steps": -1}):
        message, code = cli_error("run", "explosion", *set_args(overrides), "--out", str(tmp_path / "o"))
        assert code == 2
        with pytest.raises(fragsim.ConfigError) as e:
            fragsim.Config.load("explosion", set=overrides)
        assert str(e.value) == message, overrides
        with pytest.raises(fragsim.ConfigError) as e:
            fragsim.Config.load("explosion").with_set(overrides)
        assert str(e.value) == message, overrides
    bad = tmp_path / "bad.toml"
    bad.write_text("[material]\nE = -1\n")
    message, _ = cli_error("run", str(bad), "--out", str(tmp_path / "o"))
    with pytest.raises(fragsim.ConfigError) as e:
        fragsim.Config.load(str(bad))
    assert str(e.value) == message and "material.E" in message
    # Checks across keys, and a missing file.
    message, _ = cli_error("run", "explosion", *set_args({"run.t_max": 1e-9}), "--out", str(tmp_path / "o"))
    with pytest.raises(fragsim.ConfigError) as e:
        fragsim.Config.load("explosion", set={"run.t_max": 1e-9})
    assert str(e.value) == message
    with pytest.raises(fragsim.ConfigError, match="missing.toml: cannot open"):
        fragsim.Config.load(str(tmp_path / "missing.toml"))


def test_values_of_the_wrong_python_type_raise_type_error():
    with pytest.raises(TypeError, match="solid.seed"):
        fragsim.Config.load("explosion", set={"solid.seed": [1, 2]})
    with pytest.raises(TypeError):
        fragsim.Config.load("explosion", set="solid.seed=3")
