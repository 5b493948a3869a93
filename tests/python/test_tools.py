"""The package's own pieces that need no FMU run: the ISO 2631-1 weighting magnitudes and the
model description read through the shared wrapper."""

import numpy as np
import pytest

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
