#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compile and run every C block of README.md and docs/*.md that is a
complete program (it defines main).

    tools/check-doc-snippets.py [BUILD_DIR]      (default build/test)

Each ```c block with a `main(` is written to a temporary folder, compiled
with -std=c11 -Wall -Wextra -Wpedantic -Werror against the source tree's
include/ and BUILD_DIR/libgyrowec.so (run-time path set), and run with a
30 s limit in that temporary folder (a program that writes files does so
there, never in the tree). A block that fails to compile or exits non-zero
fails the check. Blocks without main are fragments: they are counted and
listed, not built. Prints one line per program; exits 1 on any failure.
Standard library only.
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLAGS = ["-std=c11", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]


def blocks(path):
    """(line, text) of every ```c block of a Markdown file."""
    out, cur, start = [], None, 0
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if cur is None and s == "```c":
                cur, start = [], n + 1
            elif cur is not None and s == "```":
                out.append((start, "".join(cur)))
                cur = None
            elif cur is not None:
                cur.append(line)
    return out


def main():
    build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "test"))
    lib = os.path.join(build, "libgyrowec.so")
    if not os.path.exists(lib):
        print(f"check-doc-snippets: {lib} not found (build the library first)", file=sys.stderr)
        return 1
    files = [os.path.join(ROOT, "README.md")]
    docs = os.path.join(ROOT, "docs")
    files += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    bad = built = fragments = 0
    with tempfile.TemporaryDirectory(prefix="gw-doc-snippets-") as tmp:
        for path in files:
            rel = os.path.relpath(path, ROOT)
            for line, text in blocks(path):
                if not re.search(r"\bmain\s*\(", text):
                    fragments += 1
                    continue
                built += 1
                name = re.sub(r"[^A-Za-z0-9]+", "_", f"{rel}_{line}")
                src = os.path.join(tmp, name + ".c")
                exe = os.path.join(tmp, name)
                with open(src, "w", encoding="utf-8") as f:
                    f.write(text)
                cmd = ["cc", *FLAGS, "-I", os.path.join(ROOT, "include"), src, "-o", exe,
                       "-L", build, "-lgyrowec", "-lm", f"-Wl,-rpath,{build}"]
                c = subprocess.run(cmd, capture_output=True, text=True)
                if c.returncode != 0:
                    print(f"FAIL {rel}:{line}: does not compile\n{c.stderr}")
                    bad += 1
                    continue
                try:
                    r = subprocess.run([exe], capture_output=True, text=True, timeout=30, cwd=tmp)
                except subprocess.TimeoutExpired:
                    print(f"FAIL {rel}:{line}: still running after 30 s")
                    bad += 1
                    continue
                first = (r.stdout.strip().splitlines() or [""])[0]
                if r.returncode != 0:
                    print(f"FAIL {rel}:{line}: exit {r.returncode}\n{r.stdout}{r.stderr}")
                    bad += 1
                else:
                    print(f"ok   {rel}:{line}: {first}")
    print(f"check-doc-snippets: {built} complete programs built and run, {bad} failed; "
          f"{fragments} fragments (no main) not built")
    return 1 if bad or built == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
