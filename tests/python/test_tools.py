"""The package's own pieces that need no FMU run: the ISO 2631-1 weighting magnitudes and the
model description read through the shared wrapper."""

import numpy as np
import pytest

from escooter_tools import ride
from escooter_tools.fmu import Model
from escooter_tools.iso2631 import COMFORT_BANDS, magnitude

# ISO 2631-1 Table 3 / ISO 8041-1 Annex B check values of |W| (docs/model.md#iso-weighting)
WK = {1.0: 0.482, 2.0: 0.531, 4.0: 0.967, 6.3: 1.054, 8.0: 1.036, 16.0: 0.768}
WD = {1.0: 1.011, 2.0: 0.890, 4.0: 0.512, 8.0: 0.253, 16.0: 0.125}


@pytest.mark.parametrize("kind,table", [("Wk", WK), ("Wd", WD)])
def test_weighting_magnitudes_match_the_standard(kind, table):
    f = np.array(list(table))
    got = magnitude(f, kind)
    np.testing.assert_allclose(got, list(table.values()), rtol=0.02)


def test_comfort_bands_are_annex_c():
    assert [lo for _, lo, _ in COMFORT_BANDS] == [0.0, 0.315, 0.5, 0.8, 1.25, 2.0]
    assert [hi for _, _, hi in COMFORT_BANDS][:-1] == [0.315, 0.63, 1.0, 1.6, 2.5]


def test_model_reads_typed_start_values(fmu):
    with Model(fmu) as model:
        assert model.start("tire.liftoff") is True
        assert isinstance(model.start("road.seed"), int)
        assert model.real_start("body.I_pitch") > 0
        params = model.starts("parameter")
        assert "suspension.d" not in params  # a calculated parameter has no start value
        assert set(model.names("input")) == {"road_height", "speed"}
        with model.instantiate() as inst:
            inst.initialize(stop_time=1.0, start_values={"speed": 4.0, "road.seed": 2})
            got = inst.get_values(["speed", "road.seed", "tire.liftoff"])
            assert got == {"speed": 4.0, "road.seed": 2, "tire.liftoff": True}
            inst.do_step(0.0, 0.5)
            assert inst.get(["distance"]) == [pytest.approx(2.0, rel=1e-12)]


def test_ride_verdict_format_is_stable():
    """tools/ride's printed verdict, character for character (users parse it)."""
    end = {"time": 180.0, "distance": 1000.0, "feet.awz_rms": 2.72, "feet.awx_rms": 1.159,
           "comfort.index": 2.956, "comfort.category": 5, "health.index": 2.72,
           "health.zone": 0, "feet.vdv_z": 12.785, "feet.mtvv_z": 4.583, "feet.crest_z": 3.947}
    res = {k: np.array([0.0, v]) for k, v in end.items()}
    assert ride.verdict(res, 20.0) == "\n".join([
        "e-scooter ride (ISO 2631-1 at the feet)",
        "  distance               1000.0 m in 180.0 s",
        "  speed                    20.0 km/h",
        "  feet.awz_rms            2.720 m/s2",
        "  feet.awx_rms            1.159 m/s2",
        "  comfort.index           2.956 m/s2  -> 5: extremely uncomfortable",
        "    ISO 2631-1 Annex C: the ride's own r.m.s., whatever its length",
        "  health.index            2.720 m/s2  -> 0: below the caution zone",
        "    ISO 2631-1 Annex B caution zone for 180.0 s of exposure (the ride's own length; "
        "the zone is guidance for 4-8 h)",
        "  feet.vdv_z             12.785 m/s1.75",
        "  feet.mtvv_z             4.583 m/s2",
        "  feet.crest_z            3.947",
    ])


def test_ride_daily_verdict_format_is_stable():
    """tools/ride's daily exposure lines, character for character."""
    end = {"exposure.wbv_a8": 0.6125, "exposure.wbv_vdv": 8.2, "exposure.wbv_zone": 1,
           "exposure.wbv_time_to_action": 4800.0, "exposure.wbv_time_to_limit": 25392.0,
           "exposure.hav_a8": 1.0, "exposure.hav_zone": 0,
           "exposure.hav_time_to_action": 45000.0, "exposure.hav_time_to_limit": 1e9}
    res = {k: np.array([0.0, v]) for k, v in end.items()} | {"time": np.array([0.0, 180.0])}
    assert ride.daily_verdict(res, 2.0) == "\n".join([
        "daily exposure (Directive 2002/44/EC), 2.00 h of such riding a day",
        "    every value for exposure.daily = 2.00 h a day of rides like this one (180.0 s)",
        "  whole body A(8)         0.613 m/s2, VDV 8.200 m/s1.75  -> 1: between the action and "
        "the limit value",
        "    riding time a day to the action value 1.33 h, to the limit value 7.05 h",
        "  hand-arm A(8)           1.000 m/s2  -> 0: below the action value",
        "    riding time a day to the action value 12.50 h, to the limit value never",
    ])


def test_ride_writes_csv_and_plot(fmu, tmp_path, capsys):
    assert ride.main(["--distance", "60", "--speed-kmh", "18", "--out", str(tmp_path),
                      "--fmu", str(fmu)]) == 0
    printed = capsys.readouterr().out
    assert "comfort.index" in printed and "->" in printed
    assert "hand-arm A(8)" in printed and "to the limit value" in printed
    table = np.genfromtxt(tmp_path / "ride.csv", delimiter=",", names=True)
    assert len(table) == 1201  # 12 s at 10 ms, both ends
    assert table["distance"][-1] == pytest.approx(60.0, rel=1e-9)
    png = (tmp_path / "ride.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000


def test_ensemble_interval_is_the_student_t_one():
    from escooter_tools.ensemble import estimate

    # n = 4, mean 2.5, s = sqrt(5/3); t(0.975, 3) = 3.182446305284263 (statistical tables).
    e = estimate([1.0, 2.0, 3.0, 4.0])
    assert e.mean == pytest.approx(2.5)
    assert e.half_width == pytest.approx(3.182446305284263 * np.sqrt(5 / 3) / 2, rel=1e-12)
    assert estimate([3.0]).half_width == np.inf


def test_ensemble_says_when_the_category_is_not_settled():
    from escooter_tools.ensemble import comfort_category, report

    assert [comfort_category(a) for a in (0.3, 0.315, 0.7, 1.0, 1.3, 2.0)] == [0, 1, 2, 3, 4, 5]
    common = {"feet.awz_rms": [1.0, 1.0], "feet.awx_rms": [0.5, 0.5], "health.index": [1.0, 1.0],
              "feet.vdv_z": [5.0, 5.0], "feet.mtvv_z": [1.5, 1.5], "feet.crest_z": [3.0, 3.0],
              "health.lower": [3.0, 3.0], "health.upper": [6.0, 6.0]}
    settled = report({**common, "comfort.index": [1.40, 1.41]}, 20.0, 1000.0)
    assert "4: very uncomfortable (settled at 95 %)" in settled
    assert "0: below the caution zone (settled at 95 %)" in settled
    # Mean 2.0, half-width 0.033: the interval straddles the edge 2.0 of band 5.
    many = {k: v * 4 for k, v in common.items()}
    straddling = report({**many, "comfort.index": [1.95, 2.05, 1.97, 2.03] * 2}, 20.0, 1000.0)
    assert "comfort category   not settled at 95 %: 4 (very uncomfortable) to 5" in straddling


def test_ride_ensemble_through_the_fmu(fmu, tmp_path, capsys):
    assert ride.main(["--ensemble", "3", "--distance", "50", "--phi0", "3.2e-5",
                      "--out", str(tmp_path), "--fmu", str(fmu)]) == 0
    printed = capsys.readouterr().out
    assert "ensemble of 3 road seeds" in printed and "comfort.index" in printed
    table = np.genfromtxt(tmp_path / "ensemble.csv", delimiter=",", names=True)
    assert list(table["roadseed"]) == [1, 2, 3]
    values = table["comfortindex"]
    assert len(set(values)) == 3, "each seed rides its own road"
    mean = float(np.mean(values))
    assert f"{mean:10.3f} ±" in printed


def test_the_verdicts_of_a_short_ride_say_which_duration_each_assumes(fmu, tmp_path, capsys):
    """200 m at 20 km/h (36 s): extremely uncomfortable, below the health caution zone for its
    own 36 s, above the whole-body daily limit value at 2 h a day; each line says which."""
    assert ride.main(["--distance", "200", "--out", str(tmp_path), "--fmu", str(fmu)]) == 0
    printed = capsys.readouterr().out
    assert "-> 5: extremely uncomfortable\n    ISO 2631-1 Annex C: the ride's own r.m.s." in printed
    assert ("-> 0: below the caution zone\n    ISO 2631-1 Annex B caution zone for 36.0 s of "
            "exposure (the ride's own length" in printed)
    assert ("every value for exposure.daily = 2.00 h a day of rides like this one (36.0 s)"
            in printed)
    assert "-> 2: above the limit value" in printed
    assert ("each verdict for its own duration: comfort for the ride as it is, health for 36.0 s "
            "of exposure, the daily values for 2.00 h a day") in printed
