#!/usr/bin/env python3
"""The folder layering, checked on every `#include "..."` of the product's sources.

    python3 tests/tools/check_layers.py ROOT              # exit 1, one line per include out of order
    python3 tests/tools/check_layers.py --table           # the table as docs/architecture.md shows it
    python3 tests/tools/check_layers.py --self-test ROOT  # proves the check catches a bad include

A folder may use (include) only folders of lower levels; folders of one level do not use each
other. The simulator and the simulated rig are, besides, for the few folders named in SIM_USERS.
docs/architecture.md shows this table between its `layers:begin` and `layers:end` marks, and the
check fails when the two differ.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Lowest first. The intended order of docs/architecture.md, "The layering rule".
LAYERS = [
    ["resources/firmware"],
    ["core/common"],
    ["core/geometry"],
    ["core/calibration"],
    ["core/orientation"],
    ["core/registration", "core/shape"],
    ["core/sim"],
    ["io/process"],
    ["io/files"],
    ["io/transport"],
    ["io/protocol"],
    ["io/recording"],
    ["io/igtl"],
    ["io/live"],
    ["io/offline"],
    ["io/devices", "io/vision"],
    ["io/sim"],
    ["plugin/module", "ui/common"],
    ["plugin/paraview", "ui/render"],
    ["ui/demo"],
    ["ui/cli"],
]
# No estimator uses the simulator: only these folders may (besides tests/, which is not checked).
SIM_USERS = {
    "core/sim": ["io/sim", "ui/common", "ui/demo", "ui/cli"],
    "io/sim": ["ui/demo", "ui/cli"],
}

SOURCE_TOPS = ["core", "io", "plugin", "ui", "resources"]
SOURCE_ENDINGS = (".h", ".cpp", ".cxx", ".c")
# Folders whose headers are included by their bare name (CMake puts them on the include path).
BARE_NAME_FOLDERS = ["resources/firmware", "plugin/module"]
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
DOC = os.path.join("docs", "architecture.md")
DOC_BEGIN, DOC_END = "<!-- layers:begin -->", "<!-- layers:end -->"

LEVEL = {folder: level for level, folders in enumerate(LAYERS) for folder in folders}


def folder_of(path):
    """core/shape/x.h -> core/shape; None for a path outside any folder of two parts."""
    parts = path.replace(os.sep, "/").split("/")
    return parts[0] + "/" + parts[1] if len(parts) >= 3 and parts[0] in SOURCE_TOPS else None


def resolve(root, including, name):
    """The repository path an include names, or None for an outside header (VTK, generated)."""
    if name.split("/")[0] in SOURCE_TOPS:
        return name
    beside = os.path.join(os.path.dirname(including), name)
    if os.path.exists(os.path.join(root, beside)):
        return os.path.normpath(beside).replace(os.sep, "/")
    for folder in BARE_NAME_FOLDERS:
        if os.path.exists(os.path.join(root, folder, name)):
            return folder + "/" + name
    return None


def source_files(root):
    for top in SOURCE_TOPS:
        for directory, _, names in sorted(os.walk(os.path.join(root, top))):
            for name in sorted(names):
                if name.endswith(SOURCE_ENDINGS):
                    yield os.path.relpath(os.path.join(directory, name), root).replace(os.sep, "/")


def includes(root, path):
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            match = INCLUDE.match(line)
            if match:
                yield number, match.group(1)


def refusal(user, used):
    """Why folder `user` may not use folder `used`, or None when it may."""
    for folder in (user, used):
        if folder not in LEVEL:
            return "folder %s is not in the layer table (tests/tools/check_layers.py)" % folder
    if used in SIM_USERS and user not in SIM_USERS[used]:
        return "folder %s may not use folder %s (only %s may)" % (user, used, ", ".join(SIM_USERS[used]))
    if LEVEL[used] >= LEVEL[user]:
        return "folder %s may not use folder %s" % (user, used)
    return None


def violations(root):
    lines, uses = [], {}
    for path in source_files(root):
        user = folder_of(path)
        for number, name in includes(root, path):
            target = resolve(root, path, name)
            used = folder_of(target) if target else None
            if not target or used == user:
                continue
            if used is None or user is None:
                lines.append("%s:%d includes %s, which lies in no folder of the layer table" % (path, number, name))
                continue
            uses.setdefault((user, used), "%s:%d" % (path, number))
            why = refusal(user, used)
            if why:
                lines.append("%s:%d includes %s, %s" % (path, number, name, why))
    for (a, b), where in sorted(uses.items()):
        if a < b and (b, a) in uses:
            lines.append("folders %s and %s include each other (%s, %s)" % (a, b, where, uses[(b, a)]))
    return lines


def table():
    rows = ["| level | folders (each may use only the rows above it) |", "|---|---|"]
    for level, folders in enumerate(LAYERS):
        rows.append("| %d | %s |" % (level, ", ".join("`%s`" % f for f in folders)))
    rows.append("")
    for used, users in SIM_USERS.items():
        rows.append("`%s` is used only by %s (and tests)." % (used, ", ".join("`%s`" % u for u in users)))
    return "\n".join(rows)


def doc_difference(root):
    """A line when docs/architecture.md's table is not this script's; None when it is (or no doc)."""
    path = os.path.join(root, DOC)
    if not os.path.exists(path):
        return None
    text = open(path, encoding="utf-8").read()
    if DOC_BEGIN not in text or DOC_END not in text:
        return "%s: no layer table between %s and %s" % (DOC, DOC_BEGIN, DOC_END)
    shown = text.split(DOC_BEGIN, 1)[1].split(DOC_END, 1)[0].strip()
    if shown != table():
        return "%s: its layer table differs from tests/tools/check_layers.py's (print it with --table)" % DOC
    return None


def check(root):
    if not all(os.path.isdir(os.path.join(root, top)) for top in ("core", "io")):
        print("check_layers: %s: not a FlexNav source tree (no core/ and io/)" % root, file=sys.stderr)
        return 2
    lines = violations(root)
    doc = doc_difference(root)
    if doc:
        lines.append(doc)
    for line in lines:
        print(line)
    if not lines:
        print("layers: %d source files, every include in order" % len(list(source_files(root))))
    return 1 if lines else 0


def write(root, path, text):
    full = os.path.join(root, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "a", encoding="utf-8") as f:
        f.write(text)


def self_test(root):
    """The check run on copies of the tree with bad includes added: each must be caught."""
    failures = []
    with tempfile.TemporaryDirectory() as temp:
        copy = os.path.join(temp, "tree")
        for top in SOURCE_TOPS:
            shutil.copytree(os.path.join(root, top), os.path.join(copy, top),
                            ignore=lambda d, names: [n for n in names if os.path.isfile(os.path.join(d, n))
                                                     and not n.endswith(SOURCE_ENDINGS)])
        before = set(violations(copy))
        write(copy, "core/common/units.h", '\n#include "io/live/stream_processor.h"\n')
        run = subprocess.run([sys.executable, os.path.abspath(__file__), copy], capture_output=True, text=True)
        added = set(run.stdout.splitlines()) - before
        bad = [a for a in added if a.startswith("core/common/units.h:")]  # besides: "... include each other"
        if run.returncode != 1 or len(bad) != 1 or "folder core/common may not use folder io/live" not in bad[0]:
            failures.append("a core header including io/live: exit %d, new lines %s" % (run.returncode, sorted(added)))

        cases = [  # (files to add, a piece of the line expected)
            ({"io/files/a.h": '#include "core/sim/scenarios.h"\n'}, "folder io/files may not use folder core/sim (only"),
            ({"ui/render/a.h": '#include "ui/demo/b.h"\n', "ui/demo/b.h": '#include "ui/render/a.h"\n'},
             "folders ui/demo and ui/render include each other"),
            ({"ui/render/a.h": '#include "ui/demo/b.h"\n', "ui/demo/b.h": "\n"}, "folder ui/render may not use folder ui/demo"),
            ({"io/vision/a.h": '#include "io/devices/b.h"\n', "io/devices/b.h": "\n"},
             "folder io/vision may not use folder io/devices"),
            ({"io/newthing/a.h": '#include "io/files/b.h"\n', "io/files/b.h": "\n"}, "folder io/newthing is not in the layer table"),
            ({"io/protocol/a.c": '#include "flexnav_frame.h"\n', "resources/firmware/flexnav_frame.h": "\n",
              "resources/firmware/b.c": '#include "io/protocol/a.h"\n', "io/protocol/a.h": "\n"},
             "folder resources/firmware may not use folder io/protocol"),
        ]
        for n, (files, expected) in enumerate(cases):
            tree = os.path.join(temp, "case%d" % n)
            for path, text in files.items():
                write(tree, path, text)
            found = violations(tree)
            if not any(expected in line for line in found):
                failures.append("expected '%s', found %s" % (expected, found))
        clean = os.path.join(temp, "clean")
        write(clean, "io/live/a.h", '#include "io/protocol/b.h"\n#include "core/shape/c.h"\n')
        write(clean, "ui/render/d.h", '#include "vtkPolyData.h"\n#include "FlexNavMeshPolyData.h"\n')
        write(clean, "plugin/module/FlexNavMeshPolyData.h", "\n")
        if violations(clean):
            failures.append("includes in order were refused: %s" % violations(clean))
    for line in failures:
        print("self-test: " + line)
    if not failures:
        print("self-test: every bad include caught (%d cases), includes in order passed" % (len(cases) + 1))
    return 1 if failures else 0


def main(argv):
    if argv == ["--table"]:
        print(table())
        return 0
    if len(argv) == 2 and argv[0] == "--self-test":
        return self_test(argv[1])
    if len(argv) == 1 and not argv[0].startswith("-"):
        return check(argv[0])
    print("usage: check_layers.py ROOT | --self-test ROOT | --table", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
