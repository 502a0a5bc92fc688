#!/usr/bin/env python3
"""Checks that every project include follows the layers of docs/architecture.md.

Each top-level folder may include headers of the folders listed for it below (its
own always). An include line "#include "X/..."" in folder F with X not allowed
for F is a violation, printed as file:line; the script also checks that the
allowed graph itself has no cycle. Exit status 1 on any violation.

usage: check-layering.py [ROOT]          (ROOT: the checkout, default ..)
       check-layering.py --self-test     (a bad include is caught)
"""
import os
import re
import sys
import tempfile

# folder -> the folders it may include (runtime's headers are "slrt/...").
ALLOWED = {
    "ir": set(),
    "frontend": {"ir"},
    "passes": {"ir"},
    "codegen": {"ir"},
    "driver": {"frontend", "ir", "passes", "codegen"},
    "runtime": {"slrt"},
    "sampler": {"driver", "slrt"},
    "tools": {"driver", "sampler", "frontend", "ir", "passes", "codegen", "slrt"},
}
# The folder an include's first path component names.
NAME_OF = {"slrt": "runtime"}
# Folders whose includes are not checked (tests and benchmarks may use any layer).
UNCHECKED = {"testsuite", "bench", "examples", "build", "docs", "scripts"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z_]+)/')
SOURCES = (".h", ".cpp", ".c", ".def", ".inc")


def has_cycle(graph):
    state = {}

    def visit(n):
        state[n] = 1
        for m in graph.get(n, ()):
            m = NAME_OF.get(m, m)
            if m == n:
                continue  # a folder's own headers
            if state.get(m) == 1 or (m not in state and visit(m)):
                return True
        state[n] = 2
        return False

    return any(n not in state and visit(n) for n in graph)


def violations(root):
    out = []
    for top in sorted(os.listdir(root)):
        path = os.path.join(root, top)
        if not os.path.isdir(path) or top.startswith(".") or top in UNCHECKED:
            continue
        allowed = ALLOWED.get(top)
        for dirpath, _, files in os.walk(path):
            for f in sorted(files):
                if not f.endswith(SOURCES):
                    continue
                p = os.path.join(dirpath, f)
                with open(p, encoding="utf-8", errors="replace") as fh:
                    for n, line in enumerate(fh, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        inc = m.group(1)
                        if inc not in ALLOWED and inc not in NAME_OF:
                            continue  # not a project folder (e.g. "llvm/...")
                        if NAME_OF.get(inc, inc) == top:
                            continue
                        if allowed is None or inc not in allowed:
                            rel = os.path.relpath(p, root)
                            out.append(f"{rel}:{n}: '{top}' may not include '{inc}/' "
                                       f"(allowed: {', '.join(sorted(allowed or [])) or 'none'})")
    return out


def self_test():
    with tempfile.TemporaryDirectory() as d:
        for folder, text in (("ir", '#include "ir/IR.h"\n'),
                             ("codegen", '#include "ir/IR.h"\n#include "passes/X.h"\n')):
            os.makedirs(os.path.join(d, folder))
            with open(os.path.join(d, folder, "a.cpp"), "w") as fh:
                fh.write(text)
        v = violations(d)
        ok = len(v) == 1 and "codegen/a.cpp:2" in v[0] and not has_cycle(ALLOWED)
        ok = ok and has_cycle({"a": {"b"}, "b": {"a"}})
        print("self-test:", "1 passed, 0 failed" if ok else "0 passed, 1 failed")
        return 0 if ok else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    v = violations(root)
    if has_cycle(ALLOWED):
        v.append("the allowed layers have a cycle")
    for line in v:
        print(line)
    print(f"layering: {len(v)} violation(s)")
    return 1 if v else 0


if __name__ == "__main__":
    sys.exit(main())
