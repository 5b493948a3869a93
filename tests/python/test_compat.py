"""tools/compat without outside programs: the tiny matrix through fmpy (CS, ME), libcosim,
Ecos, the Rust fmi master and the CVODE master, and the commute system; the rows must pass and
the table must render them."""

from __future__ import annotations

import math

import pytest

from escooter_tools.compat import cli
from escooter_tools.compat.outcome import Outcome, short
from escooter_tools.compat.reference import judge, prediction_interval
from escooter_tools.compat.rows import Row, me_tolerance
from escooter_tools.compat.scenarios import Scenario, matrix, speed_at, speed_points
from escooter_tools.compat.table import render


@pytest.fixture(scope="module")
def tiny() -> tuple[list[Row], str]:
    return cli.run("tiny", {}, lambda _: None)


def test_tiny_matrix_rides_pass(tiny):
    rows, _ = tiny
    rides = [r for r in rows if r.target != "commute.ssp"]
    masters = {r.master.split(" ")[0] for r in rides}
    assert {"fmpy", "libcosimpy", "ecospy", "Rust", "cvode_master"} <= masters
    assert {r.interface for r in rides} == {"CS", "ME"}
    assert {r.target for r in rides} == {"escooter.fmu", "escooter-fmi3.fmu"}
    failing = [f"{r.master} {r.settings}: {r.outcome.message or r.deviation}"
               for r in rides if not r.passed]
    assert not failing, "\n".join(failing)


def test_commute_system_rows(tiny):
    rows, _ = tiny
    ssp = {r.master.split(" ")[0]: r for r in rows if r.target == "commute.ssp"}
    assert ssp["libcosimpy"].passed and ssp["libcosimpy"].deviation == 0.0
    assert ssp["ecospy"].passed
    # fmpy's runner starts every connection at 0 and rides one step on those: it finishes,
    # but the road unit's first height arrives as a kerb (a row that fails, by design of it)
    assert ssp["fmpy"].outcome.finished


def test_table_names_every_row_and_the_tools(tiny):
    rows, text = tiny
    body = [ln for ln in text.splitlines() if ln.startswith("| escooter") or
            ln.startswith("| commute")]
    assert len(body) == len(rows)
    assert f"**{sum(r.passed for r in rows)} of {len(rows)} rows pass.**" in text
    for tool in ["fmpy 0.3.32", "libcosimpy", "ecospy", "Rust fmi crate", "SUNDIALS"]:
        assert tool in text
    assert "Commit `" in text
    assert not any(f"/{d}/" in text for d in ["work", "home", "tmp"]), "a machine path"


def test_failing_rows_render_with_time_and_message():
    ok = Row("a.fmu", "ME", "m 1", "AB", Outcome(True, {}, "", None, 1.25), 2e-5, "≤ 1e-04",
             True)
    bad = Row("a.fmu", "ME", "m 1", "CD",
              Outcome(False, {}, "CVode failed in /home/x/cvode.c", 0.3665, 0.5), None,
              "finishes", False)
    text = render([ok, bad], "tiny", "abc", ["m 1"])
    assert "**1 of 2 rows pass.**" in text
    assert "| yes | 2.0e-05 | ≤ 1e-04 | 1.2 | pass |" in text
    assert "| **no** at t = 0.3665 s: CVode failed in cvode.c | — | finishes | 0.5 | **FAIL** |" \
        in text


def test_messages_lose_machine_paths():
    text = ("[ERROR][rank 0][/build/cvode-7.3.0/src/cvode/cvode.c:3735][cvHandleFailure] At "
            "t = 0.55, 1/2 m/s2 | ~/x/y.fmu")
    assert short(text) == ("[ERROR][rank 0][cvode.c:3735][cvHandleFailure] At t = 0.55, "
                           "1/2 m/s2 / y.fmu")
    assert short("x" * 300, 20) == "x" * 19 + "…"


def test_tolerances_and_horizons():
    assert me_tolerance(1e-10) == me_tolerance(1e-8) == 1e-4
    assert me_tolerance(1e-4) == pytest.approx(1e-2)
    assert Scenario("fmi2", "DE", 1.0).inside_horizon
    assert not Scenario("fmi2", "DE", 3.0).inside_horizon
    assert Scenario("fmi2", "AB", 30.0).inside_horizon
    assert not Scenario("fmi2", "AB", 3.0, varying=True).inside_horizon
    assert len(matrix("full")) == 2 * 4 * 2
    assert all(s.stop_time == 30.0 for s in matrix("full"))


def test_speed_table():
    points = speed_points(10.0)
    assert points == [(0.0, 20 / 3.6), (3.0, 25 / 3.6), (8.0, 0.0), (10.0, 0.0)]
    assert speed_at(points, 1.5) == pytest.approx(((20 + 2.5) / 3.6, 5 / 3.6 / 3.0))
    assert speed_at(points, 9.0) == (0.0, 0.0)


def test_prediction_interval_widens_with_the_spread():
    narrow = prediction_interval([1.0, 1.01, 0.99, 1.0])
    wide = prediction_interval([1.0, 1.1, 0.9, 1.0])
    assert 1.0 in narrow and 1.1 not in narrow and 1.1 in wide
    assert math.isclose((narrow.low + narrow.high) / 2, 1.0)


def test_judge_inside_the_horizon_against_one_ride():
    scenario = Scenario("fmi2", "AB", 0.5)
    from escooter_tools.compat.reference import reference

    ref = reference(scenario)
    assert judge(scenario, ref, 1e-4).passed
    off = {k: v * (1 + 2e-4) for k, v in ref.items()}
    j = judge(scenario, off, 1e-4)
    assert not j.passed and j.deviation == pytest.approx(2e-4, rel=1e-6)
