#!/usr/bin/env python3
"""prove_check.py — the gate of `make prove` on one Eva analysis (scripts/prove.sh).

    prove_check.py --target T --csv T.csv --log T.log --justified FILE
                   [--seconds N] LIBFILE...

Reads the Report plug-in's CSV of every property Eva looked at and checks:
  1. alarms: every Eva alarm (an `assert` Eva emitted, status not Valid) is
     listed in the justified-alarms file; an alarm not listed fails the gate.
     An alarm is named by target, file, function, alarm kind and predicate
     (not by line, so that an edit above it does not invalidate the review).
  2. reached: the driver's unbounded loop (its `loop invariant reached`) was
     reached (status Valid), so the analysis did not stop before the loop.
  3. coverage: every function defined in LIBFILE... (the library under
     analysis) was analysed by Eva; one that was not is dead code for the
     driver and fails the gate.
  4. Eva's own "sure alarm" (status Invalid) or a degeneration always fails.

Prints one summary line "prove T: N alarms (J justified, O listed as OPEN, U
unlisted), loop reached, F/F functions analysed, S s" and, above it, each
unlisted alarm. An OPEN entry (reason starting with OPEN) is a known alarm not
yet fixed or shown false: it passes the gate but is counted apart.
Exit status 0 when the gate passes, 1 when it fails, 2 on a usage error.

Justified-alarms file: one alarm per line,
    target<TAB>file<TAB>function<TAB>kind<TAB>predicate<TAB>reason
blank lines and lines starting with # are ignored; the reason is required.
"""
import argparse
import csv
import re
import sys

# Statuses that discharge a property (the Report plug-in's words); "Dead" is
# code no input reaches (the coverage check looks at functions, not at these).
PROVEN = {"Valid", "Considered valid", "Valid under hypotheses", "Dead"}
# Clauses of the library specifications Eva uses as given, not checks.
NOT_CHECKED = {"assigns clause", "from clause"}
# The drivers (and the self-test fixture), whose loop invariant marks the loop.
DRIVER_RE = re.compile(r"(^|/)(prove_[a-z_]+|broken_rx)\.c$")
FUNC_DEF_RE = re.compile(r"^(?:static\s+)?(?:const\s+)?[A-Za-z_][\w\s\*]*?\b([A-Za-z_]\w*)\s*\([^;]*$")


def norm(s):
    """One line, single spaces: the predicate as the key of an alarm."""
    return " ".join(s.split())


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f, delimiter="\t"))
    if not rows:
        return []
    head = [h.strip().lower() for h in rows[0]]
    out = []
    for r in rows[1:]:
        if len(r) < len(head):
            continue
        out.append(dict(zip(head, r)))
    return out


def read_justified(path, target):
    entries = {}
    bad = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = line.split("\t")
            if len(parts) != 6 or not parts[5].strip():
                bad.append(f"{path}:{n}: needs 6 tab-separated fields, the last the reason")
                continue
            if parts[0] != target:
                continue
            entries[tuple(norm(p) for p in parts[1:5])] = parts[5]
    return entries, bad


def defined_functions(files):
    """Names of the functions the C files define (a definition starts at the
    line's first column and its opening brace is on a line of its own)."""
    names = set()
    for path in files:
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.read().split("\n")
        for i, line in enumerate(lines):
            if not line or line[0] in " \t#/*}{" or line.startswith("typedef"):
                continue
            m = FUNC_DEF_RE.match(line)
            if not m:
                continue
            j = i
            while j < len(lines) and "{" not in lines[j] and ";" not in lines[j]:
                j += 1
            if j < len(lines) and lines[j].strip().startswith("{") or (j == i and line.rstrip().endswith("{")):
                names.add(m.group(1))
    return names


def analysed_functions(log):
    """Functions Eva analysed: Metrics' "Statements analyzed by Eva" lists
    each with its statements reached ("f: 12 stmts out of 14")."""
    with open(log, encoding="utf-8", errors="replace") as f:
        text = f.read()
    part = text.split("Statements analyzed by Eva", 1)
    found = {}
    if len(part) == 2:
        for m in re.finditer(r"^\s+([A-Za-z_]\w*): (\d+) stmts out of (\d+)", part[1], re.M):
            found[m.group(1)] = (int(m.group(2)), int(m.group(3)))
    return found, text


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--target", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--log", required=True)
    ap.add_argument("--justified", required=True)
    ap.add_argument("--seconds", default="?")
    ap.add_argument("lib", nargs="+")
    a = ap.parse_args()

    rows = read_csv(a.csv)
    if not rows:
        print(f"prove {a.target}: no properties in {a.csv}", file=sys.stderr)
        return 2
    justified, bad = read_justified(a.justified, a.target)
    for b in bad:
        print(b, file=sys.stderr)

    alarms, unjust, invalid = [], [], []
    seen = set()
    reached = False
    for r in rows:
        kind = r.get("property kind", "")
        status = r.get("status", "")
        prop = norm(r.get("property", ""))
        if kind == "loop invariant" and DRIVER_RE.search(r.get("file", "")):
            reached = reached or status == "Valid"
            continue
        if kind in NOT_CHECKED or status in PROVEN:
            continue
        path = r.get("directory", "") + "/" + r.get("file", "")
        key = (norm(path), norm(r.get("function", "")), norm(kind), prop)
        alarms.append(key)
        if status.lower().startswith("invalid"):
            invalid.append((r.get("line", "?"), key))
        if key in justified:
            seen.add(key)
        else:
            unjust.append((r.get("line", "?"), key))

    analysed, text = analysed_functions(a.log)
    lib_fns = defined_functions(a.lib)
    dead = sorted(lib_fns - set(analysed))
    if not analysed:
        print(f"prove {a.target}: no Metrics coverage in {a.log}", file=sys.stderr)
        return 2
    degenerated = "degeneration occurred" in text or "analysis degenerated" in text.lower()

    for line, (file, fn, kind, prop) in unjust:
        print(f"  unjustified: {file}:{line}: {fn}: {kind}: {prop}")
    for line, (file, fn, kind, prop) in invalid:
        print(f"  SURE ALARM (invalid): {file}:{line}: {fn}: {kind}: {prop}")
    for fn in dead:
        print(f"  not analysed (dead for the driver): {fn}")
    stale = [k for k in justified if k not in seen]
    for k in stale:
        print(f"  note: justified alarm no longer raised: {a.target}\t" + "\t".join(k))
    if not reached:
        print("  the driver's loop (loop invariant reached) was not reached")
    if degenerated:
        print("  the analysis degenerated")
    listed = [justified[k] for k in alarms if k in justified]
    n_open = sum(1 for reason in listed if reason.startswith("OPEN"))
    print(f"prove {a.target}: {len(alarms)} alarms ({len(listed) - n_open} justified, {n_open} listed as OPEN, "
          f"{len(unjust)} unlisted), loop {'reached' if reached else 'NOT reached'}, "
          f"{len(lib_fns) - len(dead)}/{len(lib_fns)} functions analysed, {a.seconds} s")
    ok = bad == [] and not unjust and not invalid and not dead and reached and not degenerated
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
