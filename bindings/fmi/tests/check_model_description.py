# SPDX-License-Identifier: BSD-3-Clause
"""FMI 2.0 rules of modelDescription.xml that can be checked without the
schema (FMI 2.0 sections 2.2.1, 2.2.7, 2.2.8, 4.3.1): unique names, value
references unique per base type, allowed causality/variability pairs,
initial/start consistency, ModelStructure indices pointing at outputs and
listing every output, declared units. Usage: python3 check_model_description.py FILE
"""
import sys
import xml.etree.ElementTree as ET

ALLOWED = {  # causality -> variabilities (FMI 2.0 table in section 2.2.7)
    "parameter": {"fixed", "tunable"},
    "calculatedParameter": {"fixed", "tunable"},
    "input": {"discrete", "continuous"},
    "output": {"constant", "discrete", "continuous"},
    "local": {"constant", "fixed", "tunable", "discrete", "continuous"},
    "independent": {"continuous"},
}
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def check(path):
    errors = []
    root = ET.parse(path).getroot()
    if root.tag != "fmiModelDescription" or root.get("fmiVersion") != "2.0":
        errors.append("root must be fmiModelDescription with fmiVersion 2.0")
    for attr in ("modelName", "guid"):
        if not root.get(attr):
            errors.append("missing attribute " + attr)
    cs = root.find("CoSimulation")
    if cs is None or not cs.get("modelIdentifier"):
        errors.append("missing CoSimulation modelIdentifier")
    units = {u.get("name") for u in root.findall("UnitDefinitions/Unit")}
    names, refs, outputs = set(), {}, []
    svs = root.findall("ModelVariables/ScalarVariable")
    if not svs:
        errors.append("no ScalarVariable")
    for idx, sv in enumerate(svs, start=1):
        name = sv.get("name")
        caus = sv.get("causality", "local")
        var = sv.get("variability", "continuous")
        init = sv.get("initial")
        typ = [c for c in sv if c.tag in TYPES]
        where = "variable %d (%s)" % (idx, name)
        if not name or name in names:
            errors.append(where + ": missing or duplicate name")
        names.add(name)
        if len(typ) != 1:
            errors.append(where + ": needs exactly one type element")
            continue
        t = typ[0]
        vr = sv.get("valueReference")
        if vr is None or not vr.isdigit():
            errors.append(where + ": bad valueReference")
        else:
            key = ("Integer" if t.tag == "Enumeration" else t.tag, int(vr))
            if key in refs:
                errors.append(where + ": valueReference %s of type %s also used by %s" % (vr, key[0], refs[key]))
            refs[key] = name
        if caus not in ALLOWED:
            errors.append(where + ": unknown causality " + caus)
        elif var not in ALLOWED[caus]:
            errors.append(where + ": causality %s with variability %s is not allowed" % (caus, var))
        if var == "continuous" and t.tag != "Real":
            errors.append(where + ": only Real variables may be continuous")
        start = t.get("start")
        if caus in ("parameter", "input") or var == "constant":
            if start is None:
                errors.append(where + ": %s needs a start value" % caus)
        if caus == "parameter" and init not in (None, "exact"):
            errors.append(where + ": a parameter's initial must be exact")
        if caus == "input" and init is not None:
            errors.append(where + ": an input must not have initial")
        if init == "calculated" and start is not None:
            errors.append(where + ": initial calculated must not have a start value")
        if caus == "output" and var == "continuous" and init in (None, "calculated") and start is not None:
            errors.append(where + ": a calculated output must not have a start value")
        u = t.get("unit")
        if u is not None and u not in units:
            errors.append(where + ": unit %s not in UnitDefinitions" % u)
        if caus == "output":
            outputs.append(idx)
    listed = [int(u.get("index")) for u in root.findall("ModelStructure/Outputs/Unknown")]
    if sorted(listed) != sorted(outputs):
        errors.append("ModelStructure/Outputs must list every output exactly once: %s vs %s" % (listed, outputs))
    for u in root.findall("ModelStructure/InitialUnknowns/Unknown"):
        i = int(u.get("index"))
        if not 1 <= i <= len(svs):
            errors.append("InitialUnknowns index %d out of range" % i)
    return errors, len(svs), len(outputs)


def main():
    errors, n, nout = check(sys.argv[1])
    for e in errors:
        print("modelDescription: " + e, file=sys.stderr)
    if errors:
        return 1
    print("modelDescription: %d variables (%d outputs), FMI 2.0 rules hold" % (n, nout))
    return 0


if __name__ == "__main__":
    sys.exit(main())
