"""The commute system (target/ssp/commute.ssp, its default parameter set) under the SSP engines:
libcosim is the reference (the project's own commute runner), Ecos and fmpy's SSP runner ride
it too, and OMSimulator when given. Each at the system's 10 ms step, judged on the scooter's
ISO results at the end."""

from __future__ import annotations

from collections.abc import Mapping

from ..system.engines import run_ecos, run_libcosim
from ..system.structure import COMPONENTS, STEP, parameter_sets
from .checkers import run_omsimulator
from .outcome import Outcome
from .scenarios import ISO_RESULTS, SSP, Scenario

PORTS = [("scooter", n) for n in ISO_RESULTS]


def at_end(values: Mapping[tuple[str, str], object]) -> dict[str, float]:
    out = {}
    for (_, name), series in values.items():
        out[name] = float(series[-1])  # type: ignore[index]
    return out


def libcosim_ssp(stop_time: float) -> Outcome:
    run = run_libcosim(SSP, PORTS, stop_time, STEP)
    return Outcome(True, at_end(run.values))


def ecos_ssp(stop_time: float) -> Outcome:
    run = run_ecos(SSP, PORTS, stop_time, STEP)
    return Outcome(True, at_end(run.values))


def fmpy_ssp(stop_time: float) -> Outcome:
    """fmpy.ssp.simulation.simulate_ssp with the default set: fmpy applies no SSD binding by
    itself, so the set's values go in as one parameter set named component.variable."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    pset = parameter_sets()["commute"]
    params = [Parameter(name=f"{comp.name}.{var}", value=value)
              for comp in COMPONENTS for var, value in pset.values[comp.name].items()]
    res = simulate_ssp(str(SSP), stop_time=stop_time, step_size=STEP,
                       parameter_set=ParameterSet(name="commute", parameters=params))
    reached = float(res["time"][-1]) + STEP  # fmpy records the step's start time
    values = {n: float(res[f"scooter.{n}"][-1]) for n in ISO_RESULTS}
    if reached < stop_time - 1e-9:
        return Outcome(False, values, "stopped early", reached)
    # its clock is a running sum: it may take one step more than asked
    extra = round((reached - stop_time) / STEP)
    return Outcome(True, values, f"rode {extra} step(s) past the stop time" if extra else "")


def omsimulator_ssp(binary: str, stop_time: float) -> Outcome:
    names = tuple(f"scooter.{n}" for n in ISO_RESULTS)
    out = run_omsimulator(binary, SSP, Scenario("fmi2", "AB", stop_time), "cs", names=names)
    out.values = {k.split(".", 1)[1]: v for k, v in out.values.items()}
    return out
