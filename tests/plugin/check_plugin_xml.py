"""The plugin's help as ParaView shows it: every proxy and every property in FlexNav.xml has its
<Documentation> (the Properties panel's "?" and tooltips show it), no property the panel shows has
one of the labels users found unclear, and the Refresh command is not shown. With the built help
folder (XML_DOCUMENTATION ON), every proxy has its help page and each page names its properties.

    python3 check_plugin_xml.py FlexNav.xml [HELP_DIR]
"""
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

UNCLEAR_LABELS = {"Every Milliseconds", "Cradle Seconds"}
PROPERTY_TAGS = {"InputProperty", "IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty",
                 "ProxyProperty", "IdTypeVectorProperty", "Property"}

failures = []


def check(name, condition):
    print(("ok   " if condition else "FAIL ") + name)
    if not condition:
        failures.append(name)


def shown_label(prop):
    """The label ParaView shows: label=, else the name split at its capitals (EveryMilliseconds: Every Milliseconds)."""
    return prop.get("label") or re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", " ", prop.get("name"))


def documented(element):
    doc = element.find("Documentation")
    return doc is not None and ((doc.text or "").strip() or doc.get("short_help", "").strip())


def check_proxy(group, proxy, help_dir):
    name = proxy.get("name")
    check("%s has its documentation" % name, documented(proxy))
    properties = [p for p in proxy if p.tag in PROPERTY_TAGS]
    for prop in properties:
        check("%s.%s has its documentation" % (name, prop.get("name")), documented(prop))
        shown = prop.get("panel_visibility") != "never" and prop.get("information_only") != "1"
        if shown:
            check("%s.%s's label '%s' says what it is" % (name, prop.get("name"), shown_label(prop)),
                  shown_label(prop) not in UNCLEAR_LABELS)
        if prop.get("name") == "Refresh":
            check("%s.Refresh is not shown (the source updates itself)" % name, not shown)
    if help_dir:
        page = os.path.join(help_dir, "%s.%s.html" % (group, name))
        text = open(page).read() if os.path.exists(page) else ""
        missing = [p.get("name") for p in properties if p.get("information_only") != "1"
                   and p.get("panel_visibility") != "never" and (p.get("label") or p.get("name")) not in text]
        check("%s's help page %s names every property (missing: %s)" % (name, os.path.basename(page), missing),
              text != "" and not missing)


def main(argv):
    root = ElementTree.parse(argv[0]).getroot()
    help_dir = argv[1] if len(argv) > 1 else ""
    proxies = [(group.get("name"), proxy) for group in root.iter("ProxyGroup") for proxy in group]
    check("FlexNav.xml has its 7 proxies (got %d)" % len(proxies), len(proxies) >= 7)
    for group, proxy in proxies:
        check_proxy(group, proxy, help_dir)
    print("all plugin XML checks passed" if not failures else "%d plugin XML check(s) failed" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
