#!/usr/bin/env python3
"""Fills choros_el.ts (and qualifies its contexts) with the Greek texts of greek.py (run after lupdate):
   /usr/lib/qt6/bin/lupdate -no-obsolete -locations none ui app core/project/settings.cpp -ts translations/choros_el.ts
   python3 translations/fill_ts.py
Exits non-zero and lists the sources that have no translation yet."""
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from greek import EL  # noqa: E402

path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "choros_el.ts")
tree = ET.parse(path)
root = tree.getroot()
root.set("language", "el_GR")
# lupdate 6.4 does not see C++17 nested namespaces ("namespace choros::ui {"), so it names the
# context of a Q_OBJECT class without its namespace, while tr() looks it up qualified. Contexts
# given literally (Q_DECLARE_TR_FUNCTIONS, QCoreApplication::translate) stay as they are.
LITERAL_CONTEXTS = {"EditOperations", "LanguageText", "QObject", "SettingTable"}
for context in root.iter("context"):
    name = context.find("name")
    if "::" not in name.text and name.text not in LITERAL_CONTEXTS:
        name.text = "choros::ui::" + name.text
# The settings table's texts (the inspector's labels, units and tooltips) come from lupdate over
# core/project/settings.cpp: without it they would silently stay English.
if not any(c.find("name").text == "SettingTable" for c in root.iter("context")):
    sys.exit("no SettingTable context: run lupdate with core/project/settings.cpp as shown above")
missing = []
for message in root.iter("message"):
    source = message.find("source").text or ""
    translation = message.find("translation")
    if source in EL:
        translation.text = EL[source]
        translation.attrib.pop("type", None)
    else:
        missing.append(source)
with open(path, "wb") as out:
    out.write(b'<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n')
    tree.write(out, encoding="utf-8")
for source in missing:
    print("missing:", repr(source))
sys.exit(1 if missing else 0)
