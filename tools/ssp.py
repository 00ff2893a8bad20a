"""SSP 1.0 parameter-value files (SystemStructureParameterValues, `.ssv`): the presets of
presets/ (presets/README.md), read and written with the standard library's ElementTree.

    python tools/ssp.py paper [--check]

writes presets/paper.ssv: the paper's parameter values ([P], with the calibrations recorded in
modelDescription/variables), one `ssv:Parameter` per algorithm parameter of the FMU. Values
already in presets/paper.ssv are kept (they are the record of the paper's values, whatever the
defaults of the FMU become); a parameter the file does not have yet gets its start value from
modelDescription/variables/*.xml; one the FMU no longer has is dropped. `--check` writes
nothing and fails if the file is not what this command would write (tests/python/
test_presets.py runs it).

A value is in the FMU's unit of the variable (SI; the `unit` attribute names it), an
Enumeration by its item name.
"""

import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parents[1]
PRESETS = ROOT / "presets"
VARIABLES = ROOT / "modelDescription" / "variables"

SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
ET.register_namespace("ssv", SSV)
ET.register_namespace("ssc", SSC)

#: The files of modelDescription/variables whose parameters are the algorithms' (all of them),
#: and the parameters of other files that belong to the algorithms too. The envelope
#: (50-platform, 60-fd301), the interface choices (algorithm, frame, acceleration kind,
#: fd301.enabled, solver.maxStep) and the head position on the platform (cns.headOffset.*)
#: are the user's, not a preset's.
ALGORITHM_FILES = ("10-classical.xml", "20-cns.xml", "30-adaptive.xml", "40-optimal.xml")
ALGORITHM_EXTRA = (
    "tilt.rateLimit",
    "cns.targetDistance",
    # how the algorithm meets the output stage: [P]'s filters run open loop (no anti-windup)
    # and its stage rejoins a limited demand at its full rates
    "platform.antiWindup",
    "platform.planning.acceleration.translation",
    "platform.planning.acceleration.rotation",
    "platform.planning.speed.translation",
    "platform.planning.speed.rotation",
)
EXCLUDED_PREFIXES = ("cns.headOffset.",)

TYPES = ("Real", "Integer", "Boolean", "Enumeration", "String")


def model_parameters(variables=VARIABLES):
    """name -> (type, start as text, unit, declaredType) of every parameter declared in
    modelDescription/variables/*.xml, with the file it is in."""
    params = {}
    for path in sorted(pathlib.Path(variables).glob("*.xml")):
        for el in ET.parse(path).getroot():
            if el.tag in TYPES and el.get("causality") == "parameter":
                params[el.get("name")] = {
                    "type": el.tag,
                    "start": el.get("start"),
                    "unit": el.get("unit"),
                    "declaredType": el.get("declaredType"),
                    "file": path.name,
                }
    return params


def enumeration_items(model_xml=ROOT / "modelDescription" / "model.xml"):
    """declaredType -> {value (int): item name} of the Enumerations of model.xml."""
    out = {}
    for st in ET.parse(model_xml).getroot().iter("SimpleType"):
        enum = st.find("Enumeration")
        if enum is not None:
            out[st.get("name")] = {int(i.get("value")): i.get("name") for i in enum.findall("Item")}
    return out


def algorithm_parameters(params):
    """The names of the algorithm parameters (ALGORITHM_FILES, ALGORITHM_EXTRA), in file order."""
    return [
        n for n, p in params.items()
        if (p["file"] in ALGORITHM_FILES or n in ALGORITHM_EXTRA) and not n.startswith(EXCLUDED_PREFIXES)
    ]


def unit_definitions(model_xml=ROOT / "modelDescription" / "model.xml"):
    """unit name -> BaseUnit attributes (kg, m, s, rad, ...) of model.xml's UnitDefinitions."""
    out = {}
    for u in ET.parse(model_xml).getroot().iter("Unit"):
        base = u.find("BaseUnit")
        out[u.get("name")] = dict(base.attrib) if base is not None else {}
    return out


def typed(kind, text):
    if kind == "Real":
        return float(text)
    if kind == "Boolean":
        return text in ("true", "1")
    if kind == "Integer":
        return int(text)
    return text  # Enumeration item name, String


def read(path):
    """name -> value of an .ssv file: float (Real), int (Integer), bool (Boolean), str (the
    item name of an Enumeration, or a String)."""
    root = ET.parse(path).getroot()
    if root.tag != f"{{{SSV}}}ParameterSet":
        raise ValueError(f"{path}: not an SSP ParameterSet (root {root.tag})")
    values = {}
    for p in root.iter(f"{{{SSV}}}Parameter"):
        (v,) = list(p)
        kind = v.tag.split("}")[1]
        if kind not in TYPES:
            raise ValueError(f"{path}: parameter {p.get('name')}: unsupported type {kind}")
        values[p.get("name")] = typed(kind, v.get("value"))
    return values


def read_with_types(path):
    root = ET.parse(path).getroot()
    return {p.get("name"): (list(p)[0].tag.split("}")[1], list(p)[0].get("value")) for p in root.iter(f"{{{SSV}}}Parameter")}


def fmi_values(values, enum_items_by_name):
    """SSV values as FMI start values (fmpy's start_values): Enumeration item names become
    their integers. `enum_items_by_name`: parameter name -> {item name: value}."""
    out = {}
    for k, v in values.items():
        if isinstance(v, str) and k in enum_items_by_name:
            out[k] = enum_items_by_name[k][v]
        else:
            out[k] = v
    return out


def format_real(x):
    return repr(float(x))


def write(path, name, description, entries):
    """entries: list of (parameter name, type, value text, unit or None)."""
    root = ET.Element(f"{{{SSV}}}ParameterSet", {"version": "1.0", "name": name})
    ps = ET.SubElement(root, f"{{{SSV}}}Parameters")
    for pname, kind, text, unit in entries:
        p = ET.SubElement(ps, f"{{{SSV}}}Parameter", {"name": pname})
        attrs = {"value": text}
        if kind == "Real" and unit:
            attrs["unit"] = unit
        ET.SubElement(p, f"{{{SSV}}}{kind}", attrs)
    units = sorted({u for _, k, _, u in entries if k == "Real" and u})
    if units:
        defs = unit_definitions()
        us = ET.SubElement(root, f"{{{SSV}}}Units")
        for u in units:
            unit = ET.SubElement(us, f"{{{SSC}}}Unit", {"name": u})
            ET.SubElement(unit, f"{{{SSC}}}BaseUnit", defs.get(u, {}))
    ann = ET.SubElement(root, f"{{{SSC}}}Annotations")
    a = ET.SubElement(ann, f"{{{SSC}}}Annotation", {"type": "org.motioncueing.description"})
    a.text = description
    ET.indent(root, space="  ")
    data = ET.tostring(root, encoding="unicode", xml_declaration=False)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + data + "\n"


PAPER_DESCRIPTION = (
    "The parameter values of the paper 'Central Nervous System (CNS) Based Motion Control' [P], "
    "with the calibrations of modelDescription/variables where the paper gives none: the FMU's "
    "start values when this preset was made. Apply it to reproduce [P] (Table 5, the VOR "
    "experiment); it sets no envelope. Written by tools/ssp.py paper."
)


def paper(path=PRESETS / "paper.ssv"):
    """The text of presets/paper.ssv (module docstring)."""
    params = model_parameters()
    enums = enumeration_items()
    kept = read_with_types(path) if pathlib.Path(path).exists() else {}
    entries = []
    for n in algorithm_parameters(params):
        p = params[n]
        kind = p["type"]
        if n in kept and kept[n][0] == kind:
            text = kept[n][1]
        elif kind == "Enumeration":
            text = enums[p["declaredType"]][int(p["start"])]
        elif kind == "Real":
            text = format_real(p["start"])
        else:
            text = p["start"]
        entries.append((n, kind, text, p["unit"]))
    return write(path, "paper", PAPER_DESCRIPTION, entries)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("preset", choices=["paper"])
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    path = PRESETS / "paper.ssv"
    text = paper(path)
    if args.check:
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            print(f"{path} is not what `python tools/ssp.py paper` writes: run it", file=sys.stderr)
            return 1
        return 0
    PRESETS.mkdir(exist_ok=True)
    path.write_text(text, encoding="utf-8")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
