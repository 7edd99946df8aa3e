"""What a user sees before simulating (issue 6): `fmpy info` gives a complete, readable
description, and the FMU carries documentation/index.html that matches its variables."""

import html.parser
import subprocess
import sys
import zipfile

from fmpy import read_model_description


def test_fmpy_info_is_complete(fmu_path):
    out = subprocess.run([sys.executable, "-m", "fmpy", "info", fmu_path], check=True,
                         capture_output=True, text=True).stdout
    md = read_model_description(fmu_path)
    field = {}
    for line in out.splitlines():
        parts = line.strip().split("  ", 1)
        if len(parts) == 2:
            field[parts[0].strip()] = parts[1].strip()
    assert field["FMI Type"] == "Model Exchange, Co-Simulation"
    assert field["Platforms"] == "linux64, win64"
    assert field["Continuous States"] == "2" and field["Event Indicators"] == "2"
    assert field["Generation Tool"] == "parachute (Rust)"
    assert field["Generation Date"] not in ("", "None")
    assert "t_f = n*D0/V0" in field["Description"]
    assert field["Stop Time"] == "10" and field["Step Size"] == "0.01"
    # every output is listed with its unit (where it has one) and a description
    for v in md.modelVariables:
        if v.causality != "output":
            continue
        row = next(line for line in out.splitlines() if line.split()[:2] == [v.name, "output"])
        assert v.description in row, v.name
        if v.unit:
            assert f" {v.unit} " in row, v.name
    assert "None" not in out.replace("Generation Date    None", "")


class _Text(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.codes, self.tags = [], []
        self._in_code = False

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        self._in_code = tag == "code"

    def handle_endtag(self, tag):
        self._in_code = False

    def handle_data(self, data):
        if self._in_code:
            self.codes.append(data)


def test_the_documentation_lists_every_variable(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        page = z.read("documentation/index.html").decode("utf-8")
    p = _Text()
    p.feed(page)
    md = read_model_description(fmu_path)
    for v in md.modelVariables:
        if v.causality in ("parameter", "calculatedParameter", "output"):
            assert v.name in p.codes, f"{v.name} is not documented"
    for words in ("Model Exchange", "canopy_no", "win64", "Table 1"):
        assert words in page
    assert "not provided yet" not in page
