"""Shared reading of firmware sources for the build checks in tools/checks/:
which files are firmware sources, their #include lines, and their text with
comments and string/character literals blanked out (so a comment that names
a function is not a call). Python 3 standard library only."""

from __future__ import annotations

import re
from pathlib import Path

SOURCE_SUFFIXES = (".c", ".h")
_INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*([<"])([^>"]+)[>"]', re.M)


def sources(root: Path):
    """Every .c/.h file under root (the firmware/ folder), sorted."""
    return sorted(p for p in root.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())


def strip_comments_and_literals(text: str) -> str:
    """text with /* */ and // comments and "..." / '...' literals replaced by
    spaces (newlines kept, so line numbers still match)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + re.sub(r"[^\n]", " ", text[i + 1:j - 1]) + (c if j - 1 > i else ""))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def includes(path: Path):
    """[(line number, '<' or '"', header)] of path's #include lines (comments
    removed first, so a commented-out include does not count)."""
    text = path.read_text(encoding="utf-8", errors="replace")
    code = strip_comments_and_literals(text)
    res = []
    # Literals are blanked in `code`, so take the header name from the original line.
    lines = text.splitlines()
    for m in _INCLUDE.finditer(code):
        lineno = code.count("\n", 0, m.start()) + 1
        orig = _INCLUDE.search(lines[lineno - 1])
        if orig:
            res.append((lineno, orig.group(1), orig.group(2)))
    return res


def resolve(root: Path, including: Path, header: str):
    """The firmware file a quoted include names, or None when it lies outside
    firmware/ (swarmhh/... HAL and proto headers, generated LCM headers).
    Tried relative to the including file's folder first, then to firmware/,
    as the compiler's quoted-include search does with -I firmware."""
    for base in (including.parent, root):
        cand = (base / header).resolve()
        if cand.is_file() and root.resolve() in cand.parents:
            return cand
    return None
