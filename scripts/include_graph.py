#!/usr/bin/env python3
"""include_graph.py — the layer rule of docs/design.md §7, checked on #include.

    scripts/include_graph.py                 every C file of the layered trees
    scripts/include_graph.py FILE...         those files, at their own paths
    scripts/include_graph.py --as PATH FILE  FILE checked as if it were PATH
                                             (the lint self-test's fixtures)

Each `#include "x.h"` of a file is resolved to the project file it names: the
including file's folder first (what the compiler does for quoted includes),
then the -I folders of the file's layer, read from the Makefile's *_INC
variables, then the whole tree by path suffix, so that an include the layer's
flags cannot even see is still named with the layer it would reach. A name
that matches several files (on the include path, or in the tree) is refused:
which file it means would depend on flag order. Both ends are mapped to their
layer and the pair is looked up in ALLOWED below.

One line per problem, "file:line: <layer> may not include <path> (layer
<other>)" for a wrong-way include, then a summary line. Exit status 0 when
clean, 1 on any problem, 2 on a usage error (unreadable file, a Makefile
without the include variables, a file outside every layer).
Tests (tests/) are not checked: a test may include anything.
"""
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

# The trees whose C files are checked; tests/ is indexed (a layer including a
# test header is a violation) but never checked itself.
CHECKED_TREES = ("firmware", "can_db/generated", "hostlib", "plant_ode", "sil", "bench", "fmu")
INDEXED_TREES = CHECKED_TREES + ("tests",)

# Folder prefix -> layer, most specific first. The generated signal tables
# (*_meta.c) are host data of hostlib/can; the rest of can_db/generated is the
# cantools codecs the firmware links. firmware/include is the ADE's public
# interface and goes with the core it exposes.
LAYER_DIRS = (
    ("firmware/port/", "firmware/port"),
    ("firmware/core/", "firmware/core"),
    ("firmware/include/", "firmware/core"),
    ("firmware/locomotion/", "firmware/locomotion"),
    ("can_db/generated/", "can_db/generated"),
    ("hostlib/can/", "hostlib/can"),
    ("hostlib/config/", "hostlib/config"),
    ("hostlib/out/", "hostlib/out"),
    ("hostlib/cli/", "hostlib/cli"),
    ("plant_ode/bench/", "plant_ode/bench"),
    ("plant_ode/", "plant_ode"),
    ("sil/obc/", "sil/obc"),
    ("sil/scenario/", "sil/scenario"),
    ("sil/harness/", "sil/harness"),
    ("sil/campaign/", "sil/campaign"),
    ("sil/apps/", "sil/apps"),
    ("bench/", "bench"),
    ("fmu/", "fmu"),
    ("tests/", "tests"),
)

# docs/design.md §7: what each layer may include. The bottom has two sides
# that know nothing of each other: the firmware (the ADE core with its public
# headers, and the locomotion library of the OBC, each linking only the
# generated codecs) and the host libraries (each folder its own archive:
# the plant links libhostcfg alone, so config may not reach can or out).
# hostlib/can may use the generated codecs (its tests link libcandb); today it
# includes none of them, and config, out and cli never may: the plant is
# compiled without -Ican_db/generated.
FIRMWARE = {"firmware/core", "firmware/locomotion", "can_db/generated"}
HOSTLIB = {"hostlib/can", "hostlib/config", "hostlib/out", "hostlib/cli"}
PORTS = FIRMWARE | HOSTLIB | {"firmware/port"}
BELOW_SIL = PORTS | {"plant_ode"}
ALLOWED = {
    "can_db/generated": {"can_db/generated"},
    "firmware/core": {"firmware/core", "can_db/generated"},
    "firmware/locomotion": {"firmware/locomotion", "can_db/generated"},
    "hostlib/can": {"hostlib/can", "can_db/generated"},
    "hostlib/config": {"hostlib/config"},
    "hostlib/out": {"hostlib/out"},
    "hostlib/cli": {"hostlib/cli"},
    "firmware/port": PORTS,
    "plant_ode": {"plant_ode", "hostlib/config"},
    # The plant's benchmark is a program on the plant: it also takes the
    # command-line conventions of hostlib/cli.
    "plant_ode/bench": {"plant_ode/bench", "plant_ode", "hostlib/config", "hostlib/cli"},
    # sil: each folder may use everything below it in this chain.
    "sil/obc": BELOW_SIL | {"sil/obc"},
    "sil/scenario": BELOW_SIL | {"sil/obc", "sil/scenario"},
    "sil/harness": BELOW_SIL | {"sil/obc", "sil/scenario", "sil/harness"},
    "sil/campaign": BELOW_SIL | {"sil/obc", "sil/scenario", "sil/harness", "sil/campaign"},
    "sil/apps": BELOW_SIL | {"sil/obc", "sil/scenario", "sil/harness", "sil/campaign", "sil/apps"},
    # Benchmark programs stand on top of everything they measure.
    "bench": BELOW_SIL | {"sil/obc", "sil/scenario", "sil/harness", "sil/campaign", "sil/apps",
                          "bench"},
    # FMUs (issue 17): the plant, one ADE behind its port, the whole run
    # through the harness; beside the campaign and the apps, used by neither.
    "fmu": BELOW_SIL | {"sil/obc", "sil/scenario", "sil/harness", "fmu"},
}

# Layer -> the Makefile variables whose -I folders it is compiled with (the
# per-tree CFLAGS_X rules of the Makefile and mk/*.mk), plus extra folders.
INCLUDE_VARS = {
    "can_db/generated": ((), ("can_db/generated",)),
    "firmware/core": (("FW_INC",), ()),
    "firmware/locomotion": (("FW_INC",), ()),
    "hostlib/can": (("HOSTLIB_INC",), ("can_db/generated",)),
    "hostlib/config": (("HOSTLIB_INC",), ("can_db/generated",)),
    "hostlib/out": (("HOSTLIB_INC",), ("can_db/generated",)),
    "hostlib/cli": (("HOSTLIB_INC",), ("can_db/generated",)),
    "firmware/port": (("PORT_INC",), ()),
    "plant_ode": (("PLANT_INC",), ()),
    "plant_ode/bench": (("PLANT_INC",), ("hostlib/cli",)),
    "sil/obc": (("SIL_INC",), ()),
    "sil/scenario": (("SIL_INC",), ()),
    "sil/harness": (("SIL_INC",), ()),
    "sil/campaign": (("SIL_INC",), ()),
    "sil/apps": (("SIL_INC",), ()),
    "bench": (("SIL_INC",), ("bench",)),
    "fmu": (("SIL_INC",), ("fmu",)),
}

INCLUDE_RE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
MAKE_VAR_RE = re.compile(r"^([A-Z_]+)\s*:?=\s*(.*)$")


class UsageError(Exception):
    pass


def layer_of(path):
    """Layer of a repository-relative path, None outside every layer."""
    if path.startswith("can_db/generated/") and path.endswith("_meta.c"):
        return "hostlib/can"
    for prefix, layer in LAYER_DIRS:
        if path.startswith(prefix):
            return layer
    return None


def make_variables(makefile):
    """The simple `NAME := value` variables of a Makefile, $(NAME) expanded."""
    try:
        with open(makefile, encoding="utf-8") as f:
            text = f.read().replace("\\\n", " ")
    except OSError as e:
        raise UsageError(f"{makefile}: {e.strerror}") from e
    values = {}
    for line in text.splitlines():
        m = MAKE_VAR_RE.match(line)
        if not m:
            continue
        value = re.sub(r"\$\(([A-Z_]+)\)", lambda r: values.get(r.group(1), ""), m.group(2))
        values[m.group(1)] = value.split("#", 1)[0].strip()
    return values


def include_dirs(makefile):
    """Layer -> its -I folders, in the order the compiler searches them."""
    values = make_variables(makefile)
    dirs = {}
    for layer, (names, extra) in INCLUDE_VARS.items():
        found = []
        for name in names:
            if name not in values:
                raise UsageError(f"{makefile}: no variable {name} (the include path of {layer})")
            found += re.findall(r"-I\s*(\S+)", values[name])
        dirs[layer] = found + list(extra)
    return dirs


def index_tree():
    """Every C source and header of the indexed trees, repository-relative."""
    files = []
    for tree in INDEXED_TREES:
        for top, subdirs, names in os.walk(os.path.join(ROOT, tree)):
            subdirs.sort()
            for name in sorted(names):
                if name.endswith((".c", ".h")):
                    files.append(os.path.relpath(os.path.join(top, name), ROOT))
    return files


def quoted_includes(path):
    """(line number, name) of every #include "name" outside block comments."""
    try:
        with open(os.path.join(ROOT, path), encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise UsageError(f"{path}: {e.strerror}") from e
    in_comment = False
    for n, line in enumerate(lines, 1):
        code = line
        if in_comment:
            end = code.find("*/")
            if end < 0:
                continue
            code = code[end + 2:]
            in_comment = False
        m = INCLUDE_RE.match(code)
        if m:
            yield n, m.group(1)
        # A block comment opened on this line and not closed runs on.
        start = code.rfind("/*")
        if start >= 0 and code.find("*/", start) < 0:
            in_comment = True


class Resolver:
    def __init__(self, makefile):
        self.dirs = include_dirs(makefile)
        self.files = index_tree()
        self.known = set(self.files)

    def resolve(self, as_path, layer, name):
        """(target, None) or (None, problem text) for `#include "name"` in as_path."""
        here = os.path.normpath(os.path.join(os.path.dirname(as_path), name))
        if here in self.known:
            return here, None
        on_path = []
        for d in self.dirs.get(layer, []):
            p = os.path.normpath(os.path.join(d, name))
            if p in self.known and p not in on_path:
                on_path.append(p)
        if len(on_path) == 1:
            return on_path[0], None
        if len(on_path) > 1:
            return None, f'"{name}" is ambiguous on the include path of {layer}: {", ".join(on_path)}'
        suffix = "/" + os.path.normpath(name)
        anywhere = [p for p in self.files if ("/" + p).endswith(suffix)]
        if len(anywhere) == 1:
            return anywhere[0], None
        if len(anywhere) > 1:
            return None, f'"{name}" is ambiguous: {", ".join(anywhere)} (include it by a path)'
        return None, f'"{name}" names no file of the project (system headers take <>)'


def check_file(resolver, real_path, as_path, problems):
    """Appends the problems of one file; returns how many includes it has."""
    layer = layer_of(as_path)
    if layer is None or layer == "tests":
        raise UsageError(f"{as_path}: not in any layer of docs/design.md §7")
    count = 0
    for line, name in quoted_includes(real_path):
        count += 1
        target, why = resolver.resolve(as_path, layer, name)
        if target is None:
            problems.append(f"{real_path}:{line}: {why}")
            continue
        other = layer_of(target)
        if other not in ALLOWED[layer]:
            problems.append(f"{real_path}:{line}: {layer} may not include {target} (layer {other})")
    return count


def default_files(resolver):
    return [p for p in resolver.files if layer_of(p) not in (None, "tests")]


def parse_args(argv):
    """[(real path, as path)] from the command line; [] means the whole tree."""
    pairs = []
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg == "--as":
            if i + 2 >= len(argv):
                raise UsageError("--as needs a path and a file")
            pairs.append((argv[i + 2], argv[i + 1]))
            i += 3
        elif arg in ("-h", "--help"):
            print(__doc__.strip())
            sys.exit(0)
        else:
            pairs.append((arg, arg))
            i += 1
    # Paths are taken from the caller's folder and reported from the root.
    return [(os.path.relpath(os.path.abspath(r), ROOT), os.path.relpath(os.path.abspath(a), ROOT))
            for r, a in pairs]


def main(argv):
    try:
        pairs = parse_args(argv)
        os.chdir(ROOT)
        resolver = Resolver(os.path.join(ROOT, "Makefile"))
        if not pairs:
            pairs = [(p, p) for p in default_files(resolver)]
        problems = []
        n_includes = 0
        for real, as_path in pairs:
            n_includes += check_file(resolver, real, as_path, problems)
    except UsageError as e:
        print(f"include_graph: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    print(f"include_graph: {len(pairs)} files, {n_includes} includes, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
