#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs every ```python block of a Markdown file, in order, in one namespace
(ctest python_doc_blocks on docs/python.md). Usage: run_doc_blocks.py FILE.md
[WORKDIR]: the blocks run with WORKDIR (default: the file's repository root,
its parent's parent) as the current directory. Exit status 1 naming the block
and its first line on the first failure; 77 (skip) when the shared data the
guide reads are absent."""
import os
import re
import sys
import traceback


def main():
    md = os.path.abspath(sys.argv[1])
    work = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.dirname(md))
    text = open(md).read()
    blocks = re.findall(r"^```python\n(.*?)^```", text, re.S | re.M)
    if not blocks:
        print("no python blocks in %s" % md)
        return 1
    data = os.environ.get("GW_DATA_DIR", os.path.join(work, "..", "shared", "data"))
    if not os.path.isdir(os.path.join(data, "hydro")):
        print("shared data not found (%s): skipped" % data)
        return 77
    os.chdir(work)
    ns = {"__name__": "__doc_blocks__"}
    for i, code in enumerate(blocks, 1):
        line = text[:text.index(code)].count("\n") + 1
        print("---- block %d (%s:%d)" % (i, os.path.basename(md), line), flush=True)
        try:
            exec(compile(code, "%s:block%d" % (md, i), "exec"), ns)
        except Exception as e:
            if getattr(e, "status", None) == "GW_EUNSUP":  # gyrowec.Error: an optional part is off
                print("block %d needs an optional part this build lacks (%s): skipped" % (i, e))
                return 77
            traceback.print_exc()
            print("FAILED: block %d at %s:%d" % (i, md, line))
            return 1
    print("%d blocks ran" % len(blocks))
    return 0


if __name__ == "__main__":
    sys.exit(main())
