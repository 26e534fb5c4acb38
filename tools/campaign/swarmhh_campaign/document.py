"""A tiny document model that renders the same report to Markdown and to a
static HTML page (no scripts): headings, paragraphs, tables, pictures,
picture grids and preformatted text."""

from __future__ import annotations

import html
import re

_CODE = re.compile(r"`([^`]+)`")

_CSS = """
body { font-family: sans-serif; max-width: 76em; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.92em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: right; vertical-align: top; }
th { background: #eee; }
td:first-child, th:first-child, td.l { text-align: left; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.3em; }
img { max-width: 100%; }
figure { margin: 0.8em 0 1.4em; }
figcaption { font-size: 0.9em; color: #444; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
.note { background: #fff6dd; border-left: 4px solid #e0a800; padding: 0.4em 0.8em; }
.grid td { text-align: center; border: none; }
.grid img { width: 14em; }
nav ul { columns: 2; }
"""


def _md_inline(text: str) -> str:
    return text


def _html_inline(text: str) -> str:
    out, last = [], 0
    for m in _CODE.finditer(text):
        out.append(html.escape(text[last:m.start()]))
        out.append(f"<code>{html.escape(m.group(1))}</code>")
        last = m.end()
    out.append(html.escape(text[last:]))
    return "".join(out)


def _anchor(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


class Document:
    def __init__(self, title: str):
        self.title = title
        self.blocks = []

    def heading(self, level: int, text: str):
        self.blocks.append(("h", level, text))

    def para(self, text: str):
        self.blocks.append(("p", text))

    def note(self, text: str):
        self.blocks.append(("note", text))

    def table(self, header, rows, caption=None, align_left_cols=1):
        self.blocks.append(("table", list(header), [list(r) for r in rows], caption, align_left_cols))

    def image(self, src: str, caption: str):
        self.blocks.append(("img", src, caption))

    def grid(self, header, rows, caption=None):
        """rows: [(row label, [(src or None, caption)])]"""
        self.blocks.append(("grid", list(header), rows, caption))

    def pre(self, text: str):
        self.blocks.append(("pre", text))

    def bullets(self, items):
        self.blocks.append(("ul", list(items)))

    def links(self, rows):
        """rows: [(label, [(text, href)])]: a list of labelled links."""
        self.blocks.append(("links", [(label, list(ls)) for label, ls in rows]))

    # --- Markdown
    def markdown(self) -> str:
        out = [f"# {self.title}", ""]
        for b in self.blocks:
            kind = b[0]
            if kind == "h":
                out += ["#" * (b[1] + 1) + " " + b[2], ""]
            elif kind == "p":
                out += [_md_inline(b[1]), ""]
            elif kind == "note":
                out += ["> **Note.** " + _md_inline(b[1]), ""]
            elif kind == "table":
                _, header, rows, caption, _left = b
                if caption:
                    out += [f"*{caption}*", ""]
                out.append("| " + " | ".join(str(h) for h in header) + " |")
                out.append("|" + "|".join(" --- " if i < _left else " ---: " for i in range(len(header))) + "|")
                for r in rows:
                    out.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
                out.append("")
            elif kind == "img":
                out += [f"![{b[2]}]({b[1]})", "", f"*{b[2]}*", ""]
            elif kind == "grid":
                _, header, rows, caption = b
                if caption:
                    out += [f"*{caption}*", ""]
                out.append("| " + " | ".join(header) + " |")
                out.append("|" + "|".join(" --- " for _ in header) + "|")
                for label, cells in rows:
                    md = [f"![{c}]({s})" if s else "—" for s, c in cells]
                    out.append("| " + " | ".join([label] + md) + " |")
                out.append("")
            elif kind == "pre":
                out += ["```", b[1].rstrip("\n"), "```", ""]
            elif kind == "ul":
                out += [f"- {_md_inline(i)}" for i in b[1]] + [""]
            elif kind == "links":
                out += [f"- {label}: " + ", ".join(f"[{t}]({h})" for t, h in ls) for label, ls in b[1]] + [""]
        return "\n".join(out).rstrip("\n") + "\n"

    # --- HTML
    def html(self) -> str:
        toc = [(b[2], _anchor(b[2])) for b in self.blocks if b[0] == "h" and b[1] == 1]
        out = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
               f"<title>{html.escape(self.title)}</title>", f"<style>{_CSS}</style></head><body>",
               f"<h1>{html.escape(self.title)}</h1>"]
        if toc:
            out.append("<nav><ul>" + "".join(f'<li><a href="#{a}">{html.escape(t)}</a></li>' for t, a in toc)
                       + "</ul></nav>")
        for b in self.blocks:
            kind = b[0]
            if kind == "h":
                lvl = b[1] + 1
                out.append(f'<h{lvl} id="{_anchor(b[2])}">{html.escape(b[2])}</h{lvl}>')
            elif kind == "p":
                out.append(f"<p>{_html_inline(b[1])}</p>")
            elif kind == "note":
                out.append(f'<p class="note">{_html_inline(b[1])}</p>')
            elif kind == "table":
                _, header, rows, caption, left = b
                t = ["<table>"]
                if caption:
                    t.append(f"<caption>{html.escape(caption)}</caption>")
                t.append("<tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in header) + "</tr>")
                for r in rows:
                    t.append("<tr>" + "".join(
                        f'<td{" class=l" if i < left else ""}>{html.escape(str(c))}</td>'
                        for i, c in enumerate(r)) + "</tr>")
                t.append("</table>")
                out.append("".join(t))
            elif kind == "img":
                out.append(f'<figure><a href="{html.escape(b[1])}"><img src="{html.escape(b[1])}" '
                           f'alt="{html.escape(b[2])}"></a><figcaption>{html.escape(b[2])}</figcaption></figure>')
            elif kind == "grid":
                _, header, rows, caption = b
                t = ['<table class="grid">']
                if caption:
                    t.append(f"<caption>{html.escape(caption)}</caption>")
                t.append("<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>")
                for label, cells in rows:
                    tds = [f'<td class="l">{html.escape(label)}</td>']
                    for s, c in cells:
                        if s:
                            tds.append(f'<td><a href="{html.escape(s)}"><img src="{html.escape(s)}" '
                                       f'alt="{html.escape(c)}"></a><br>{html.escape(c)}</td>')
                        else:
                            tds.append("<td>—</td>")
                    t.append("<tr>" + "".join(tds) + "</tr>")
                t.append("</table>")
                out.append("".join(t))
            elif kind == "pre":
                out.append(f"<pre>{html.escape(b[1])}</pre>")
            elif kind == "ul":
                out.append("<ul>" + "".join(f"<li>{_html_inline(i)}</li>" for i in b[1]) + "</ul>")
            elif kind == "links":
                out.append("<ul>" + "".join(
                    f"<li>{html.escape(label)}: "
                    + ", ".join(f'<a href="{html.escape(h)}">{html.escape(t)}</a>' for t, h in ls) + "</li>"
                    for label, ls in b[1]) + "</ul>")
        out.append("</body></html>")
        return "\n".join(out) + "\n"
