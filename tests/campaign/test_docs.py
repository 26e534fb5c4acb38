"""The tracked Markdown shows only pictures that exist: every image link in
README.md and docs/**/*.md (Markdown ![..](..) and HTML <img src>) names a
file in the tree. Reports regenerated into docs/ without --snapshots keep
this true; a removed or renamed picture fails here."""

import re
from pathlib import Path
from urllib.parse import unquote

from conftest import ROOT

# ![alt](path) or ![alt](path "title") or ![alt](<path>), alt without nested brackets; <img src="...">.
_MD_IMAGE = re.compile(r'!\[[^\]]*\]\(\s*(<[^>]+>|[^)\s]+)(?:\s+"[^"]*")?\s*\)')
_HTML_IMAGE = re.compile(r'<img\b[^>]*\bsrc\s*=\s*["\']([^"\']+)["\']', re.I)


def image_links(markdown: str):
    """Local image paths a Markdown text shows (URLs and in-page anchors left out)."""
    text = re.sub(r"```.*?```", "", markdown, flags=re.S)  # code blocks show no pictures
    links = [m.group(1).strip("<>") for m in _MD_IMAGE.finditer(text)]
    links += [m.group(1) for m in _HTML_IMAGE.finditer(text)]
    return [unquote(x.split("#", 1)[0]) for x in links
            if not re.match(r"^[a-z][a-z0-9+.-]*:", x, re.I) and not x.startswith("#")]


def markdown_files():
    return [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))


def test_image_links_reads_every_form():
    md = ('![a](figures/x.png) ![b](<snapshots/c d/final.png>) ![c](y.png "title")\n'
          '<img src="z.png" width=3> ![ext](https://example.org/p.png) ![anchor](#top)\n'
          '```\n![in code](nope.png)\n```\n| ![t = 1 s](snapshots/a%3D1/s.png) |')
    assert image_links(md) == ["figures/x.png", "snapshots/c d/final.png", "y.png",
                               "snapshots/a=1/s.png", "z.png"]


def test_every_picture_the_tracked_markdown_shows_exists():
    files = markdown_files()
    assert len(files) > 5
    checked, missing = 0, []
    for md in files:
        for link in image_links(md.read_text(encoding="utf-8")):
            checked += 1
            target = (ROOT / link.lstrip("/")) if link.startswith("/") else (md.parent / link)
            if not target.is_file():
                missing.append(f"{md.relative_to(ROOT)}: {link}")
    assert checked > 50, "the scan found almost no pictures: is the link pattern still right?"
    assert not missing, "pictures shown but not in the tree:\n  " + "\n  ".join(missing)
