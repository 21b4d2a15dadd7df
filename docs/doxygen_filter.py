#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Doxygen input filter (docs/Doxyfile): Facet's headers document with plain // comments, so
that they read the same in an editor; this turns them into Doxygen's without editing them.

- the comment that opens a header documents the file (@file);
- a comment on the lines above a declaration documents it (///);
- a comment after code on the same line documents that member (///<).
Lines are never added or removed, so Doxygen's warnings name the header's own line numbers.
"""
import re
import sys

TRAILING = re.compile(r"^(?P<code>.*?\S)(?P<gap>\s+)//(?!/)\s?(?P<text>.*)$")
LEADING = re.compile(r"^(?P<indent>\s*)//(?!/)\s?(?P<text>.*)$")


def escaped(text: str) -> str:
    """The comment's own text: a backslash or @ in it is never a Doxygen command."""
    return text.replace("\\", "\\\\").replace("@", "\\@")


def outside_string(code: str) -> bool:
    return code.count('"') % 2 == 0 and code.count("'") % 2 == 0


def main() -> None:
    with open(sys.argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    out = []
    opening = True  # still in the header's opening comment
    for i, line in enumerate(lines):
        if line.startswith("// SPDX-License-Identifier"):
            out.append(line)
            continue
        leading = LEADING.match(line)
        if opening and leading:
            text = leading["text"]
            last = i + 1 >= len(lines) or not LEADING.match(lines[i + 1])
            out.append("/// " + escaped(text) + (" @file" if last else ""))
            if last:
                opening = False
            continue
        opening = False
        if leading:
            out.append(f"{leading['indent']}/// {escaped(leading['text'])}")
            continue
        trailing = TRAILING.match(line)
        if trailing and outside_string(trailing["code"]):
            out.append(f"{trailing['code']}{trailing['gap']}///< {escaped(trailing['text'])}")
            continue
        out.append(line)
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main()
