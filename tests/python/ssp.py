"""Writes the closed loop of test_force.py as an SSP 1.0 archive: SystemStructure.ssd (the
vehicle, the canopy and their six connections), both FMUs under resources/, and one parameter
set: "drop" (Table 2's first row: m = 100 kg for both) or "reefed" (the same masses, the canopy
opened through two reefed stages).

    python tests/python/ssp.py ParachuteForce.fmu PointMass.fmu ChuteOnVehicle.ssp [reefed]

Each component binds its own part of the set (resources/<component>.ssv, names relative to the
component), which every SSP reader applies: Ecos reads parameter bindings only on components
(a system-level binding is ignored there), and fmpy's SSP master applies the set that its caller
passes, with names qualified by the component (`qualified`).

The XML is written here from the two FMUs' modelDescriptions (the connectors are their
variables), and fmpy's SSP reader validates it against the SSP 1.0 schemas it bundles.
"""

import sys
import zipfile
from xml.sax.saxutils import quoteattr

from fmpy import read_model_description

NS = ('xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
      'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
      'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"')
AXES = ("x", "y", "z")
# (start element, start connector, end element, end connector)
CONNECTIONS = [c for a in AXES for c in (("body", f"v_{a}", "chute", f"v_{a}"),
                                          ("chute", f"F_{a}", "body", f"F_{a}"))]
PARAMETERS = {"chute.m": 100.0, "body.m": 100.0}
# two reefed stages (10 % and 30 % of the full drag area, cut 1 s and 2.5 s after line
# stretch), each with the canopy's n and beta
REEFED = {**PARAMETERS, "chute.reef_stages": 2, "chute.reef_ratio_1": 0.1,
          "chute.reef_ratio_2": 0.3, "chute.reef_time_1": 1.0, "chute.reef_time_2": 2.5}
PARAMETER_SETS = {"drop": PARAMETERS, "reefed": REEFED}


def part(name, component):
    """The parameters of set `name` that belong to `component`, by their names there."""
    prefix = component + "."
    return {n[len(prefix):]: v for n, v in PARAMETER_SETS[name].items() if n.startswith(prefix)}


def qualified(ps, component):
    """fmpy's ParameterSet `ps` of one component's .ssv with names qualified by it."""
    for p in ps.parameters:
        p.name = f"{component}.{p.name}"
    return ps


def binding(component):
    return (f'        <ssd:ParameterBindings>\n          <ssd:ParameterBinding '
            f'source="resources/{component}.ssv"/>\n        </ssd:ParameterBindings>')


def connectors(fmu, names):
    """The SSD connectors of the variables `names` of `fmu`, with their kinds."""
    kinds = {"input": "input", "output": "output", "parameter": "parameter"}
    out = []
    for v in read_model_description(fmu).modelVariables:
        if v.name in names:
            unit = f" unit={quoteattr(v.unit)}" if v.unit else ""
            out.append(f'          <ssd:Connector name={quoteattr(v.name)} '
                       f'kind="{kinds[v.causality]}"><ssc:{v.type}{unit}/></ssd:Connector>')
    assert len(out) == len(names), (fmu, names)
    return "\n".join(out)


def ssd(force_fmu, vehicle_fmu):
    reef = [p.split(".")[1] for p in REEFED if p.startswith("chute.reef")]
    stages = [f"{q}_{k}" for q in ("F_max", "t_O") for k in (1, 2, 3)]
    chute = ([f"v_{a}" for a in AXES] + [f"F_{a}" for a in AXES] + ["m", "F_max", "t_O", "t_f"]
             + reef + stages + ["stage"])
    body = [f"F_{a}" for a in AXES] + [f"v_{a}" for a in AXES] + ["z", "m"]
    links = "\n".join(f'      <ssd:Connection startElement="{a}" startConnector="{b}" '
                      f'endElement="{c}" endConnector="{d}"/>' for a, b, c, d in CONNECTIONS)
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="ChuteOnVehicle">
  <ssd:System name="ChuteOnVehicle" description="ParachuteForce pulling on a 3-DoF point mass">
    <ssd:Elements>
      <ssd:Component name="chute" type="application/x-fmu-sharedlibrary" source="resources/ParachuteForce.fmu">
        <ssd:Connectors>
{connectors(force_fmu, chute)}
        </ssd:Connectors>
{binding("chute")}
      </ssd:Component>
      <ssd:Component name="body" type="application/x-fmu-sharedlibrary" source="resources/PointMass.fmu">
        <ssd:Connectors>
{connectors(vehicle_fmu, body)}
        </ssd:Connectors>
{binding("body")}
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{links}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="8"/>
</ssd:SystemStructureDescription>
'''


def ssv(name, component):
    """`component`'s part of the parameter set `name` as an SSV document (ints as Integer)."""
    kind = {int: "Integer", float: "Real"}
    rows = "\n".join(f'    <ssv:Parameter name="{n}"><ssv:{kind[type(v)]} value="{v!r}"/>'
                     '</ssv:Parameter>' for n, v in part(name, component).items())
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet {NS} version="1.0" name="{name}">
  <ssv:Parameters>
{rows}
  </ssv:Parameters>
</ssv:ParameterSet>
'''


def write_ssp(force_fmu, vehicle_fmu, path, name="drop"):
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd(force_fmu, vehicle_fmu))
        for component in ("chute", "body"):
            z.writestr(f"resources/{component}.ssv", ssv(name, component))
        z.write(force_fmu, "resources/ParachuteForce.fmu")
        z.write(vehicle_fmu, "resources/PointMass.fmu")
    return path


if __name__ == "__main__":
    write_ssp(*sys.argv[1:5])
