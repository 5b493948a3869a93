"""The commute system as SSP 1.0: SystemStructure.ssd, SSV parameter sets, the FMUs, zipped.

One archive per parameter set (`commute`, the default, and one per road class): its SSD binds
that set, one SSV file per component, the only binding of each component. SSP applies every
binding of a component in turn, later ones overriding earlier ones (OMSimulator does), while
libcosim and ecos read bindings as alternative named sets; with one binding per component all
of them apply the same values. The archive also carries the set as one system-level SSV with
component-prefixed names (`resources/system.ssv`) for runners that take a parameter set
instead of reading bindings (fmpy's simulate_ssp).

String parameters (the units' `cycle.file`, `profile.file`) are left out of the connectors and
the sets: SSP 1.0 engines need not carry strings (OMSimulator refuses a String connector); the
FMUs keep their defaults. The system and its DefaultExperiment carry OMSimulator's vendor
annotations (a fixed-step master at the system's step; the result settings), which other tools
ignore.
"""

from __future__ import annotations

import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from fmpy import read_model_description
from lxml import etree

from .structure import (
    AT_REST,
    COMPONENTS,
    CONNECTIONS,
    STEP,
    SYSTEM,
    ParameterSet,
    parameter_sets,
)

SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OMS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
FMU_TYPE = "application/x-fmu-sharedlibrary"
KINDS = {"input": "input", "output": "output", "parameter": "parameter"}
TYPES = {"Real": "Real", "Integer": "Integer", "Boolean": "Boolean", "Enumeration": "Integer"}
"""FMI type -> SSP connector type; no String (see the module's docs)."""
SYSTEM_SSV = "resources/system.ssv"


def q(ns: str, tag: str) -> str:
    return f"{{{ns}}}{tag}"


def value_text(kind: str, value: object) -> str:
    """A start value as the XML schemas write it: shortest round-trip real, integer, or
    true/false."""
    if kind == "Real":
        return repr(float(value))  # type: ignore[arg-type]
    if kind == "Boolean":
        return "true" if value else "false"
    return str(int(value))  # type: ignore[call-overload]


def ssv_path(set_name: str, component: str) -> str:
    return f"resources/sets/{set_name}/{component}.ssv"


def connectors(parent: Any, fmu: Path) -> None:
    """One connector per input, output and parameter of the FMU that SSP engines can carry,
    in model-description order."""
    box = etree.SubElement(parent, q(SSD, "Connectors"))
    for var in read_model_description(str(fmu)).modelVariables:
        if var.causality not in KINDS or var.type not in TYPES:
            continue
        c = etree.SubElement(box, q(SSD, "Connector"), name=var.name,
                             kind=KINDS[var.causality])
        etree.SubElement(c, q(SSC, TYPES[var.type]))


def oms_annotations(parent: Any) -> Any:
    """parent/ssd:Annotations/ssc:Annotation[org.openmodelica]/oms:Annotations, returned."""
    annotations = etree.SubElement(parent, q(SSD, "Annotations"))
    annotation = etree.SubElement(annotations, q(SSC, "Annotation"), type="org.openmodelica")
    return etree.SubElement(annotation, q(OMS, "Annotations"))


def system_structure(fmus: Mapping[str, Path], stop_time: float, set_name: str = "commute",
                     step: float = STEP) -> bytes:
    """The SystemStructure.ssd document, binding `set_name`."""
    nsmap = {"ssc": SSC, "ssd": SSD, "ssv": SSV, "oms": OMS}
    root = etree.Element(q(SSD, "SystemStructureDescription"), nsmap=nsmap, name=SYSTEM,
                         version="1.0")
    system = etree.SubElement(root, q(SSD, "System"), name=SYSTEM,
                              description="e-scooter commute: drive cycle, scooter, road")
    elements = etree.SubElement(system, q(SSD, "Elements"))
    for comp in COMPONENTS:
        el = etree.SubElement(elements, q(SSD, "Component"), name=comp.name, type=FMU_TYPE,
                              source=f"resources/{comp.fmu}")
        connectors(el, fmus[comp.name])
        bindings = etree.SubElement(el, q(SSD, "ParameterBindings"))
        etree.SubElement(bindings, q(SSD, "ParameterBinding"),
                         source=ssv_path(set_name, comp.name))
    links = etree.SubElement(system, q(SSD, "Connections"))
    for c in CONNECTIONS:
        etree.SubElement(links, q(SSD, "Connection"), startElement=c.start[0],
                         startConnector=c.start[1], endElement=c.end[0], endConnector=c.end[1])
    info = etree.SubElement(oms_annotations(system), q(OMS, "SimulationInformation"))
    etree.SubElement(info, q(OMS, "FixedStepMaster"), description="oms-ma",
                     stepSize=repr(step), absoluteTolerance="1e-4", relativeTolerance="1e-4")
    experiment = etree.SubElement(root, q(SSD, "DefaultExperiment"), startTime="0.0",
                                  stopTime=repr(stop_time))
    # without it OMSimulator warns of deprecated content; an empty resultFile leaves the
    # choice to the caller, loggingInterval 0 logs every step, bufferSize is its default
    etree.SubElement(oms_annotations(experiment), q(OMS, "SimulationInformation"),
                     resultFile="", loggingInterval="0", bufferSize="10", signalFilter="")
    return bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8",
                                pretty_print=True))


def parameter_set_document(pset: ParameterSet, values: Mapping[str, tuple[str, object]]
                           ) -> bytes:
    """An SSV document named after `pset`: values is name -> (SSP type, value)."""
    root = etree.Element(q(SSV, "ParameterSet"), nsmap={"ssv": SSV, "ssc": SSC},
                         version="1.0", name=pset.name, description=pset.description)
    params = etree.SubElement(root, q(SSV, "Parameters"))
    for name, (kind, value) in values.items():
        p = etree.SubElement(params, q(SSV, "Parameter"), name=name)
        etree.SubElement(p, q(SSV, kind), value=value_text(kind, value))
    return bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8",
                                pretty_print=True))


def parameter_values(pset: ParameterSet, component: str, types: Mapping[str, str]) -> bytes:
    """The SSV file of one component's values in `pset` (types: variable -> FMI type)."""
    return parameter_set_document(pset, {name: (TYPES[types[name]], value)
                                         for name, value in pset.values[component].items()})


def system_values(pset: ParameterSet, fmus: Mapping[str, Path]) -> bytes:
    """The set as one system-level SSV, names `<component>.<variable>`, with every connected
    input at its value at t = 0 (AT_REST), so that a runner which starts its connections at 0
    and applies no binding (fmpy's simulate_ssp) starts where libcosim and ecos do. No
    Boolean: fmpy sets a Boolean from its text, true whatever it says; every Boolean of the
    sets equals its FMU's start value, so leaving it out changes nothing."""
    starts = {name: start_values(path) for name, path in fmus.items()}
    types = {name: variable_types(path) for name, path in fmus.items()}
    out: dict[str, tuple[str, object]] = {}
    for comp, vals in pset.values.items():
        for name, value in vals.items():
            kind = TYPES[types[comp][name]]
            if kind == "Boolean":
                if bool(value) != (starts[comp][name] == "true"):
                    raise ValueError(f"{pset.name}: {comp}.{name} differs from the FMU's start "
                                     "value, which fmpy could not set")
                continue
            out[f"{comp}.{name}"] = (kind, value)
    for c in CONNECTIONS:
        out[".".join(c.end)] = ("Real", AT_REST[c.start])
    return parameter_set_document(pset, out)


def variable_types(fmu: Path) -> dict[str, str]:
    return {v.name: str(v.type) for v in read_model_description(str(fmu)).modelVariables}


def start_values(fmu: Path) -> dict[str, str]:
    """variable -> start value as written in the model description (lower case)."""
    return {v.name: str(v.start).lower() for v in read_model_description(str(fmu)).modelVariables
            if v.start is not None}


def ssv_files(fmus: Mapping[str, Path], set_name: str) -> dict[str, bytes]:
    """archive path -> SSV document: the set's file per component and its system-level file."""
    pset = parameter_sets()[set_name]
    out = {ssv_path(set_name, comp.name): parameter_values(pset, comp.name,
                                                           variable_types(fmus[comp.name]))
           for comp in COMPONENTS}
    out[SYSTEM_SSV] = system_values(pset, fmus)
    return out


def write_ssp(path: Path, fmus: Mapping[str, Path], stop_time: float,
              set_name: str = "commute") -> None:
    """The .ssp archive binding `set_name`: SystemStructure.ssd, the SSV files and the FMUs
    under resources/."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".ssp.part")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", system_structure(fmus, stop_time, set_name))
        for name, doc in ssv_files(fmus, set_name).items():
            z.writestr(name, doc)
        for comp in COMPONENTS:
            z.write(fmus[comp.name], f"resources/{comp.fmu}")
    tmp.replace(path)
