"""JournalBearing / ThrustBearing against `bullgear journal` / `bullgear thrust` (same digits)."""
import json

import numpy as np
import pytest

import bullgear
from conftest import BEARINGS, cli, cli_json

PINION = BEARINGS / "igc_pinion_journal.json"


def bullgear_hash(path):
    """FNV-1a 64 of the file's bytes, as provenance.inputs holds it (common/hash.hpp)."""
    h = 0xcbf29ce484222325
    for b in path.read_bytes():
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


THRUST = BEARINGS / "igc_pinion_thrust.json"


@pytest.mark.parametrize("speed,load,angle,grid", [(9000.0, 1500.0, 0.0, None), (4000.0, 800.0, 30.0, (48, 12))])
def test_journal_equals_cli(speed, load, angle, grid):
    args = ["journal", "--bearing", PINION, "--speed-rpm", speed, "--load-n", load, "--load-angle-deg", angle]
    if grid:
        args += ["--grid", f"{grid[0]}x{grid[1]}"]
    expected = cli_json(*args)
    assert expected.pop("provenance")["inputs"] == {str(PINION): bullgear_hash(PINION)}  # the CLI's only
    r = bullgear.JournalBearing.from_json(PINION).solve(speed, load, load_angle_deg=angle, grid=grid)
    assert r.to_dict() == expected  # every key, every digit
    assert isinstance(r.stiffness_n_per_m, np.ndarray) and r.stiffness_n_per_m.shape == (2, 2)
    assert r.stiffness_n_per_m[0, 1] == expected["stiffness_n_per_m"][0][1]
    assert r.load_frame["K_bar"].shape == (2, 2)
    assert r.eccentricity_ratio == expected["eccentricity_ratio"]


def test_journal_cholmod_equals_cli_cholmod_and_umfpack():
    expected = cli_json("journal", "--bearing", PINION, "--speed-rpm", 9000, "--load-n", 1500,
                        "--factorization", "cholmod")
    expected.pop("provenance")
    b = bullgear.JournalBearing.from_json(PINION)
    r = b.solve(9000, 1500, factorization="cholmod")
    assert r.to_dict() == expected  # the CLI's CHOLMOD point, every digit
    u = b.solve(9000, 1500)  # UMFPACK: the same point to round-off (the factorisations differ)
    assert r.eccentricity_ratio == pytest.approx(u.eccentricity_ratio, rel=1e-9)
    np.testing.assert_allclose(r.stiffness_n_per_m, u.stiffness_n_per_m, rtol=1e-8, atol=1e-8 * abs(u.stiffness_n_per_m).max())
    np.testing.assert_allclose(r.damping_ns_per_m, u.damping_ns_per_m, rtol=1e-8, atol=1e-8 * abs(u.damping_ns_per_m).max())
    with pytest.raises(bullgear.InputError) as e:
        b.solve(9000, 1500, factorization="lu")
    assert e.value.field == "factorization" and '"umfpack", "cholmod"' in str(e.value)


def test_journal_from_dict_equals_from_file():
    spec = json.loads(PINION.read_text())
    a = bullgear.JournalBearing.from_json(spec).solve(9000, 1500)
    b = bullgear.JournalBearing.from_json(str(PINION)).solve(9000, 1500)
    assert a.to_dict() == b.to_dict()


def test_thrust_equals_cli():
    expected = cli_json("thrust", "--bearing", THRUST, "--speed-rpm", 9000, "--load-n", 600)
    assert expected.pop("provenance")["inputs"] == {str(THRUST): bullgear_hash(THRUST)}  # the CLI's only
    r = bullgear.ThrustBearing.from_json(THRUST).solve(9000, 600)
    assert r.to_dict() == expected
    assert r.stiffness_n_per_m == expected["stiffness_n_per_m"]


def test_bad_bearing_field_names_the_field_as_the_cli(tmp_path):
    spec = json.loads(PINION.read_text())
    spec["radial_clearance_m"] = -1e-5
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(spec))
    code, _, err = cli("journal", "--bearing", bad, "--speed-rpm", 9000, "--load-n", 1500, check=False)
    assert code == 2
    with pytest.raises(bullgear.InputError) as e:
        bullgear.JournalBearing.from_json(bad)
    assert isinstance(e.value, ValueError)
    assert e.value.field.endswith("radial_clearance_m")
    assert str(e.value) in err  # the CLI prints the same message


def test_operating_point_errors():
    b = bullgear.JournalBearing.from_json(PINION)
    with pytest.raises(bullgear.InputError) as e:
        b.solve(-5, 1500)
    assert e.value.field == "speed_rpm" and "outside the allowed range (0, inf)" in str(e.value)
    with pytest.raises(bullgear.InputError) as e:
        b.solve(9000, 1500, grid=(4, 12))
    assert e.value.field == "grid (circumferential)"


def test_load_beyond_capacity_is_an_input_error_with_the_cli_message():
    code, _, err = cli("journal", "--bearing", PINION, "--speed-rpm", 300, "--load-n", 1e7, check=False)
    assert code == 2
    with pytest.raises(bullgear.InputError) as e:
        bullgear.JournalBearing.from_json(PINION).solve(300, 1e7)
    assert e.value.field == "load_n"
    problem = str(e.value).split("load_n: ", 1)[1]
    assert problem in err


FILLON = BEARINGS / "fillon_1992_4pad.json"  # tilting-pad journal, oil, thermal model thd
JOURNAL_THD_KEYS = ("max_temperature_c", "max_temperature_theta_deg", "max_temperature_axial_m", "max_temperature_land",
                    "max_temperature_pad", "heat_carried_w", "picard_iterations", "inlet_temperature_c",
                    "effective_temperature_c", "outlet_temperature_c", "film_solves")
PAD_THD_KEYS = ("inlet_temperature_c", "trailing_temperature_c", "max_temperature_c", "max_temperature_theta_deg",
                "max_temperature_axial_m", "power_loss_w", "heat_carried_w")


def test_tilting_pad_thd_fields_as_attributes_equal_cli():
    expected = cli_json("journal", "--bearing", FILLON, "--speed-rpm", 3000, "--load-n", 10000)
    expected.pop("provenance")
    r = bullgear.JournalBearing.from_json(FILLON).solve(3000, 10000)
    assert r.to_dict() == expected  # every key, every digit
    assert r.thermal.model == "thd"
    for key in JOURNAL_THD_KEYS:
        assert getattr(r.thermal, key) == expected["thermal"][key], key
        assert r.thermal[key] == expected["thermal"][key]  # still a dict
    pads = expected["tilting_pad"]["pads"]
    assert len(r.tilting_pad.pads) == len(pads) == 4
    for k, pad in enumerate(pads):
        for key in PAD_THD_KEYS:
            assert getattr(r.tilting_pad.pads[k], key) == pad[key], (k, key)
    assert r.tilting_pad.full_coefficients["stiffness_n_per_m"].shape == (6, 6)  # numpy, as before
    assert sum(p.power_loss_w for p in r.tilting_pad.pads) == pytest.approx(r.power_loss_w, rel=1e-12)
    with pytest.raises(AttributeError):
        r.thermal.no_such_field
    with pytest.raises(AttributeError):
        r.thermal.max_temperature_c = 0.0  # read-only


def test_tilting_pad_effective_temperature_equals_cli(tmp_path):
    spec = json.loads(FILLON.read_text())
    spec["thermal"]["model"] = "effective_temperature"
    path = tmp_path / "fillon_effective.json"
    path.write_text(json.dumps(spec))
    expected = cli_json("journal", "--bearing", path, "--speed-rpm", 2000, "--load-n", 10000)
    expected.pop("provenance")
    r = bullgear.JournalBearing.from_json(spec).solve(2000, 10000)
    assert r.to_dict() == expected
    assert r.thermal.model == "effective_temperature"
    assert r.thermal.supply_temperature_c < r.thermal.inlet_temperature_c < r.thermal.effective_temperature_c
    assert r.thermal.effective_temperature_c < r.thermal.outlet_temperature_c == r.thermal.max_temperature_c
    assert "picard_iterations" not in r.thermal and "power_loss_w" not in r.tilting_pad.pads[0]  # thd keys only


def test_thrust_thd_fields_as_attributes_equal_cli(tmp_path):
    spec = json.loads(THRUST.read_text())
    spec.pop("viscosity_pa_s")
    spec.update({"oil": "ISO VG32", "supply_temperature_c": 40, "thermal": {"model": "thd", "hot_oil_carry_over": 0.5}})
    path = tmp_path / "thrust_thd.json"
    path.write_text(json.dumps(spec))
    expected = cli_json("thrust", "--bearing", path, "--speed-rpm", 13000, "--load-n", 2000)
    expected.pop("provenance")
    r = bullgear.ThrustBearing.from_json(spec).solve(13000, 2000)
    assert r.to_dict() == expected
    t = expected["thermal"]
    for key in ("max_temperature_c", "max_temperature_pad", "max_temperature_radius_m", "max_temperature_theta_deg",
                "trailing_edge_temperature_c", "heat_carried_w", "picard_iterations", "inlet_temperature_c",
                "effective_temperature_c", "outlet_temperature_c", "film_solves"):
        assert getattr(r.thermal, key) == t[key], key
    for key in ("power_loss_w", "inlet_flow_m3_per_s", "side_leakage_m3_per_s", "trailing_edge_flow_m3_per_s"):
        assert getattr(r.per_pad, key) == expected["per_pad"][key], key
    assert r.thermal.heat_carried_w == pytest.approx(r.power_loss_w, rel=1e-9)  # adiabatic: heat out = power loss
