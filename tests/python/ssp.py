"""Writes the closed loop of test_force.py as an SSP 1.0 archive: SystemStructure.ssd (the
vehicle, the canopy and their six connections), both FMUs under resources/, and the parameter
set resources/drop.ssv (Table 2's first row: m = 100 kg for both).

    python tests/python/ssp.py ParachuteForce.fmu PointMass.fmu ChuteOnVehicle.ssp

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


def connectors(fmu, names):
    """The SSD connectors of the variables `names` of `fmu`, with their kinds."""
    kinds = {"input": "input", "output": "output", "parameter": "parameter"}
    out = []
    for v in read_model_description(fmu).modelVariables:
        if v.name in names:
            unit = f" unit={quoteattr(v.unit)}" if v.unit else ""
            out.append(f'          <ssd:Connector name={quoteattr(v.name)} '
                       f'kind="{kinds[v.causality]}"><ssc:Real{unit}/></ssd:Connector>')
    assert len(out) == len(names), (fmu, names)
    return "\n".join(out)


def ssd(force_fmu, vehicle_fmu):
    chute = [f"v_{a}" for a in AXES] + [f"F_{a}" for a in AXES] + ["m", "F_max", "t_O", "t_f"]
    body = [f"F_{a}" for a in AXES] + [f"v_{a}" for a in AXES] + ["z", "m"]
    links = "\n".join(f'      <ssd:Connection startElement="{a}" startConnector="{b}" '
                      f'endElement="{c}" endConnector="{d}"/>' for a, b, c, d in CONNECTIONS)
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="ChuteOnVehicle">
  <ssd:System name="ChuteOnVehicle" description="ParachuteForce pulling on a 3-DoF point mass">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="resources/drop.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="chute" type="application/x-fmu-sharedlibrary" source="resources/ParachuteForce.fmu">
        <ssd:Connectors>
{connectors(force_fmu, chute)}
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="body" type="application/x-fmu-sharedlibrary" source="resources/PointMass.fmu">
        <ssd:Connectors>
{connectors(vehicle_fmu, body)}
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{links}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="8"/>
</ssd:SystemStructureDescription>
'''


def ssv():
    rows = "\n".join(f'    <ssv:Parameter name="{n}"><ssv:Real value="{v!r}"/></ssv:Parameter>'
                     for n, v in PARAMETERS.items())
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet {NS} version="1.0" name="drop">
  <ssv:Parameters>
{rows}
  </ssv:Parameters>
</ssv:ParameterSet>
'''


def write_ssp(force_fmu, vehicle_fmu, path):
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd(force_fmu, vehicle_fmu))
        z.writestr("resources/drop.ssv", ssv())
        z.write(force_fmu, "resources/ParachuteForce.fmu")
        z.write(vehicle_fmu, "resources/PointMass.fmu")
    return path


if __name__ == "__main__":
    write_ssp(*sys.argv[1:4])
