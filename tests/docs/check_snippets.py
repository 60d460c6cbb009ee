#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Compiles every ```cpp block of README.md and docs/*.md, so no snippet a user copies is stale.

A block that defines main() is compiled as it stands. Any other block is a fragment: its #include and
`using namespace` lines are moved to the top, everything else becomes the body of a function, behind
#include <cfddem/cfddem.hpp> and `using namespace cfddem;`. The names a fragment uses without
declaring them are given by an HTML comment on the line before the fence, which the rendered page
does not show:

    <!-- snippet: fluid::Piso& fluid, dem::Engine<>& dem -->     (the function's parameters)
    <!-- snippet: skip: <reason> -->                              (not C++ to compile, say why)

Usage: check_snippets.py <compiler> <source dir> [-I... -isystem ... flags]
Exit status 1 names every block that does not compile, with the compiler's first lines.
"""
import pathlib
import re
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```cpp[ \t]*\n(.*?)^```[ \t]*$", re.S | re.M)
CONTEXT = re.compile(r"<!--\s*snippet:\s*(.*?)\s*-->\s*$")


def blocks(path):
    text = path.read_text()
    for m in FENCE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        before = text[: m.start()].rstrip("\n").rsplit("\n", 1)[-1]
        ctx = CONTEXT.search(before)
        yield line, m.group(1), (ctx.group(1) if ctx else "")


def translation_unit(code, context):
    if re.search(r"\bint\s+main\s*\(", code):
        return code
    head, body = [], []
    for ln in code.splitlines():
        (head if re.match(r"\s*(#include|using\s+namespace)\b", ln) else body).append(ln)
    return ("#include <cfddem/cfddem.hpp>\n" + "\n".join(head) + "\nusing namespace cfddem;\n"
            "[[maybe_unused]] static void snippet(" + context + ") {\n" + "\n".join(body) + "\n}\n")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cxx, root, flags = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3:]
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    failed, checked, skipped = [], 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for page in pages:
            for line, code, context in blocks(page):
                where = f"{page.relative_to(root)}:{line}"
                if context.startswith("skip"):
                    if not context[4:].strip(" :"):
                        failed.append((where, "a skipped snippet must say why (<!-- snippet: skip: reason -->)"))
                    skipped += 1
                    continue
                src = pathlib.Path(tmp) / f"snippet_{checked}.cpp"
                src.write_text(translation_unit(code, context))
                r = subprocess.run([cxx, "-std=c++20", "-fsyntax-only", *flags, str(src)],
                                   capture_output=True, text=True)
                checked += 1
                if r.returncode != 0:
                    failed.append((where, "\n".join(r.stderr.splitlines()[:12])))
                print(f"{'ok  ' if r.returncode == 0 else 'FAIL'} {where}", flush=True)
    print(f"{checked} snippets compiled, {skipped} skipped with a reason, {len(failed)} failed")
    for where, msg in failed:
        print(f"\n{where} does not compile:\n{msg}")
    if checked == 0:
        print("no ```cpp block found: the checker is looking in the wrong place")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
