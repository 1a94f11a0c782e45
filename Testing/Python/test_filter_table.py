# SPDX-License-Identifier: BSD-3-Clause
"""The table of ParaView filters and readers in Documentation/usage.md
agrees with the plugin's Server Manager XML (Plugin/*.xml, one file per stage,
read as one tree by cmtest.plugin_xml()): one row per proxy (by its label),
and every property a row names is a property of that proxy (by name or label,
spaces ignored), listed after "advanced:" exactly when the XML marks it
advanced (for rows that split the two)."""
import os
import re

import cmtest
from cmtest import check

xml = cmtest.plugin_xml()
proxies = {}
for proxy in xml.iter("SourceProxy"):
    props = {}
    for prop in proxy:
        name = prop.get("name")
        if name and prop.tag.endswith("Property") and prop.tag != "InputProperty":
            advanced = prop.get("panel_visibility") == "advanced"
            for key in (name, prop.get("label") or ""):
                if key:
                    props[key.replace(" ", "").lower()] = (name, advanced)
    proxies[proxy.get("label")] = props

with open(os.path.join(cmtest.SOURCE, "Documentation", "usage.md")) as f:
    usage = f.read()
table = usage[usage.index("| filter / reader | input | output | main properties |"):]
rows = [line for line in table.split("\n\n")[0].splitlines()[2:]]
check(len(rows) > 0, "Documentation/usage.md has the filter table")
seen = set()
for row in rows:
    cells = [c.strip() for c in row.strip().strip("|").split("|")]
    label = re.sub(r"\s*\(File > Open.*\)$", "", cells[0])
    seen.add(label)
    if not check(label in proxies, f"usage.md row '{label}' is a proxy of the XML"):
        continue
    props = proxies[label]
    main, _, advanced = cells[3].partition("advanced:")
    for part, is_advanced in ((main, False), (advanced, True)):
        for entry in part.replace(";", ",").split(","):
            entry = re.sub(r"\(.*?\)", "", entry).strip()
            entry = re.sub(r"\s+array$", "", entry)
            if not entry or entry == "—":
                continue
            key = entry.replace(" ", "").lower()
            found = props.get(key)
            if check(found is not None, f"{label}: usage.md's property '{entry}' is in the XML"):
                if "advanced:" in cells[3]:
                    check(found[1] == is_advanced,
                          f"{label}: '{entry}' is {'advanced' if found[1] else 'not advanced'} in "
                          f"the XML but listed {'after' if is_advanced else 'before'} 'advanced:'")
for label in proxies:
    check(label in seen, f"the XML's proxy '{label}' has a row in usage.md's table")
print(f"{len(rows)} usage.md rows checked against {len(proxies)} XML proxies")
cmtest.finish()
