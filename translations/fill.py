#!/usr/bin/env python3
"""Fills translations/arbib_{fr,de}.ts from a table {source: (fr, de)}; reports sources the
table lacks. Usage: fill.py TABLE.py (a Python file defining T)."""
import sys
import xml.etree.ElementTree as ET

table = {}
exec(open(sys.argv[1], encoding="utf-8").read(), table)
T = table["T"]
missing = set()
for index, lang in enumerate(("fr", "de")):
    path = f"translations/arbib_{lang}.ts"
    tree = ET.parse(path)
    for message in tree.getroot().iter("message"):
        source = message.find("source").text
        tr = message.find("translation")
        if source in T:
            tr.text = T[source][index]
            tr.attrib.pop("type", None)
        else:
            missing.add(source)
    tree.write(path, encoding="utf-8", xml_declaration=True)
for m in sorted(missing):
    print("missing:", repr(m))
