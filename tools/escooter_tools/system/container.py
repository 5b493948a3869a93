"""The commute system as one FMU: fmpy's container FMU (fmpy.container_fmu) of the three.

The container steps its components at its own fixed step and passes the connections between
them; it exposes the parameter-set variables (as parameters, start values of the `commute`
set) and a choice of outputs, each named `<component>.<variable>`.
"""

from __future__ import annotations

import json
import tempfile
import uuid
import zipfile
from collections.abc import Mapping, Sequence
from pathlib import Path

from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component as CComponent
from fmpy.container_fmu.config import Connection as CConnection
from fmpy.model_description import (
    CoSimulation,
    DefaultExperiment,
    ModelDescription,
    ModelVariable,
    Unknown,
)

from .ssd import value_text
from .structure import COMPONENTS, CONNECTIONS, STEP, parameter_sets

OUTPUTS = [("drive", "speed"), ("scooter", "distance"), ("scooter", "speed"),
           ("scooter", "road_height"), ("road", "road_height"), ("scooter", "comfort.index"),
           ("scooter", "feet.awz_rms"), ("scooter", "feet.awx_rms"), ("scooter", "body.z")]


def write_container(path: Path, fmus: Mapping[str, Path],
                    outputs: Sequence[tuple[str, str]] = OUTPUTS, step: float = STEP) -> None:
    mds = {name: read_model_description(str(p)) for name, p in fmus.items()}
    comps = {c.name: CComponent(name=c.name, filename=fmus[c.name], modelDescription=mds[c.name])
             for c in COMPONENTS}
    variables = {name: {v.name: v for v in md.modelVariables} for name, md in mds.items()}
    md = ModelDescription(fmiVersion="2.0", modelName="commute",
                          instantiationToken="{" + str(uuid.uuid4()) + "}",
                          coSimulation=CoSimulation(modelIdentifier="container_fmu",
                                                    fixedInternalStepSize=step),
                          defaultExperiment=DefaultExperiment(startTime="0", stepSize=str(step)))
    md.guid = md.instantiationToken
    mappings: dict[ModelVariable, list[tuple[CComponent, ModelVariable]]] = {}
    for comp, values in parameter_sets()["commute"].values.items():
        for name, value in values.items():
            inner = variables[comp][name]
            v = ModelVariable(name=f"{comp}.{name}", type=inner.type, causality="parameter",
                              variability="fixed", initial="exact")
            v.start = value_text(str(inner.type), value)
            mappings[v] = [(comps[comp], inner)]
    for comp, name in outputs:
        inner = variables[comp][name]
        v = ModelVariable(name=f"{comp}.{name}", type=inner.type, causality="output",
                          variability="continuous", initial="calculated")
        mappings[v] = [(comps[comp], inner)]
    # the container binary keeps value reference 0 for time, as FMI 3 does
    time = ModelVariable(name="time", type="Real", causality="independent",
                         variability="continuous")
    md.modelVariables = [time, *mappings]
    # the container has no inputs: its outputs depend on none
    outs = [v for v in mappings if v.causality == "output"]
    md.outputs = [Unknown(variable=v, dependencies=[]) for v in outs]
    md.initialUnknowns = [Unknown(variable=v, dependencies=[]) for v in outs]
    connections = [CConnection(startElement=comps[c.start[0]],
                               startConnectors=[variables[c.start[0]][c.start[1]]],
                               endElement=comps[c.end[0]],
                               endConnectors=[variables[c.end[0]][c.end[1]]])
                   for c in CONNECTIONS]
    config = Configuration(parallelDoStep=False, modelDescription=md,
                           components=list(comps.values()), connections=connections,
                           variableMappings=mappings)
    with tempfile.TemporaryDirectory(prefix="commute-container-") as tmp:
        packed = Path(tmp) / "packed.fmu"
        (Path(tmp) / "unzipped").mkdir()  # create_container_fmu empties it first
        create_container_fmu(config, Path(tmp) / "unzipped", packed)
        fix_connection_types(packed, path)


def fix_connection_types(packed: Path, path: Path) -> None:
    """fmpy 0.3.32 writes a connection's FMI 2 type name (Real, Integer) into container.json,
    where the container binary expects its FMI 3 name (Float64, Int32): renamed here."""
    names = {"Real": "Float64", "Integer": "Int32"}
    with zipfile.ZipFile(packed) as src, \
            zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "resources/container.json":
                config = json.loads(data)
                for c in config["connections"]:
                    c["variableType"] = names.get(c["variableType"], c["variableType"])
                data = json.dumps(config, indent=2).encode()
            dst.writestr(item, data)
