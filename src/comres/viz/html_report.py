"""One self-contained HTML page from Markdown / HTML tables and PNG plots (``comres report``).

The page needs no server and no network: CSS is inline and every image is embedded as a
``data:`` URL. Markdown support is the subset reports use: ATX headings, pipe tables (with
``:---:`` alignment), bullet and numbered lists, paragraphs, fenced code, inline code, bold,
italic, links and images (local images are embedded; missing ones are named in the page).

    >>> write_report_page("report.html", [{"title": "Explore", "markdown": "| a |\\n|---|\\n| 1 |",
    ...                                    "images": ["curve.png"]}])   # doctest: +SKIP
"""

from __future__ import annotations

import base64
import html
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["markdown_to_html", "render_report_page", "write_report_page"]

_CSS = """
body{font-family:system-ui,Segoe UI,Helvetica,Arial,sans-serif;margin:2em auto;max-width:1100px;
color:#222;padding:0 1em;line-height:1.4}
h1{font-size:1.6em}h2{font-size:1.3em;border-bottom:1px solid #ddd;padding-bottom:.2em}
h3{font-size:1.1em}table{border-collapse:collapse;margin:1em 0;font-size:.92em}
td,th{border:1px solid #ccc;padding:3px 8px}th{background:#f2f2f2}
tr:nth-child(even) td{background:#fafafa}img{max-width:100%;display:block;margin:.8em 0}
figure{margin:1em 0}figcaption{font-size:.85em;color:#555}
code{background:#f3f3f3;padding:0 3px;border-radius:3px}pre{background:#f6f6f6;padding:.6em;
overflow:auto}nav a{margin-right:1em}.missing{color:#a00}
"""

_INLINE_CODE = re.compile(r"`([^`]+)`")
_IMAGE = re.compile(r"!\[([^\]]*)\]\(([^)\s]+)\)")
_LINK = re.compile(r"\[([^\]]+)\]\(([^)\s]+)\)")
_BOLD = re.compile(r"\*\*(.+?)\*\*")
_ITALIC = re.compile(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])")


def _data_url(path: Path) -> str | None:
    if not path.is_file():
        return None
    mime = {
        ".png": "image/png",
        ".jpg": "image/jpeg",
        ".jpeg": "image/jpeg",
        ".gif": "image/gif",
        ".svg": "image/svg+xml",
    }.get(path.suffix.lower(), "application/octet-stream")
    return f"data:{mime};base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _img_tag(src: str, alt: str, base: Path | None) -> str:
    if src.startswith("data:"):
        return f'<img alt="{html.escape(alt)}" src="{html.escape(src)}">'
    p = Path(src)
    if not p.is_absolute() and base is not None:
        p = base / p
    url = _data_url(p)
    if url is None:
        return f'<span class="missing">[missing image {html.escape(src)}]</span>'
    return f'<img alt="{html.escape(alt)}" src="{url}">'


def _inline(text: str, base: Path | None) -> str:
    """Inline Markdown to HTML; everything else is escaped."""
    slots: list[str] = []

    def keep(fragment: str) -> str:
        slots.append(fragment)
        return f"\x00{len(slots) - 1}\x00"

    text = _INLINE_CODE.sub(lambda m: keep(f"<code>{html.escape(m.group(1))}</code>"), text)
    text = _IMAGE.sub(lambda m: keep(_img_tag(m.group(2), m.group(1), base)), text)

    def link(m: re.Match[str]) -> str:
        href = m.group(2)
        if href.startswith(("http://", "https://", "#")):
            return keep(f'<a href="{html.escape(href)}">{html.escape(m.group(1))}</a>')
        return keep(html.escape(m.group(1)))  # local links would break in a single file

    text = _LINK.sub(link, text)
    text = html.escape(text, quote=False)
    text = _BOLD.sub(r"<strong>\1</strong>", text)
    text = _ITALIC.sub(r"<em>\1</em>", text)
    return re.sub("\x00(\\d+)\x00", lambda m: slots[int(m.group(1))], text)


def _split_row(line: str) -> list[str]:
    s = line.strip()
    if s.startswith("|"):
        s = s[1:]
    if s.endswith("|") and not s.endswith("\\|"):
        s = s[:-1]
    cells = re.split(r"(?<!\\)\|", s)
    return [c.strip().replace("\\|", "|") for c in cells]


def _is_separator(cells: list[str]) -> bool:
    return bool(cells) and all(re.fullmatch(r":?-{1,}:?", c) for c in cells)


def _table(rows: list[str], base: Path | None) -> str:
    header = _split_row(rows[0])
    align: list[str] = []
    body = rows[1:]
    if body and _is_separator(_split_row(body[0])):
        for c in _split_row(body[0]):
            left, right = c.startswith(":"), c.endswith(":")
            align.append(
                "center" if left and right else "right" if right else "left" if left else ""
            )
        body = body[1:]

    def cell(tag: str, i: int, c: str) -> str:
        style = f' style="text-align:{align[i]}"' if i < len(align) and align[i] else ""
        return f"<{tag}{style}>{_inline(c, base)}</{tag}>"

    out = ["<table>", "<thead><tr>"]
    out += [cell("th", i, c) for i, c in enumerate(header)]
    out.append("</tr></thead><tbody>")
    for r in body:
        out.append(
            "<tr>" + "".join(cell("td", i, c) for i, c in enumerate(_split_row(r))) + "</tr>"
        )
    out.append("</tbody></table>")
    return "".join(out)


def markdown_to_html(md: str, *, base_dir: str | Path | None = None) -> str:
    """Convert report Markdown to HTML (see the module docstring for the subset).

    ``base_dir`` resolves relative image paths, which are embedded as ``data:`` URLs.
    """
    base = Path(base_dir) if base_dir is not None else None
    lines = md.splitlines()
    out: list[str] = []
    i = 0
    para: list[str] = []

    def flush() -> None:
        if para:
            out.append("<p>" + _inline(" ".join(para), base) + "</p>")
            para.clear()

    while i < len(lines):
        line = lines[i]
        s = line.strip()
        if s.startswith("```"):
            flush()
            j = i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                j += 1
            out.append("<pre><code>" + html.escape("\n".join(lines[i + 1 : j])) + "</code></pre>")
            i = j + 1
            continue
        m = re.match(r"(#{1,6})\s+(.*)", s)
        if m:
            flush()
            level = len(m.group(1))
            out.append(f"<h{level}>{_inline(m.group(2).rstrip('#').strip(), base)}</h{level}>")
            i += 1
            continue
        if s.startswith("|"):
            flush()
            j = i
            while j < len(lines) and lines[j].strip().startswith("|"):
                j += 1
            out.append(_table(lines[i:j], base))
            i = j
            continue
        lm = re.match(r"([-*+]|\d+[.)])\s+(.*)", s)
        if lm:
            flush()
            ordered = lm.group(1)[0].isdigit()
            items = []
            while i < len(lines):
                lm = re.match(r"([-*+]|\d+[.)])\s+(.*)", lines[i].strip())
                if not lm:
                    break
                items.append(f"<li>{_inline(lm.group(2), base)}</li>")
                i += 1
            tag = "ol" if ordered else "ul"
            out.append(f"<{tag}>" + "".join(items) + f"</{tag}>")
            continue
        if s.startswith("<") and s.endswith(">"):
            flush()
            out.append(s)  # raw HTML line
            i += 1
            continue
        if not s:
            flush()
        else:
            para.append(s)
        i += 1
    flush()
    return "\n".join(out)


def _section_html(sec: Mapping[str, Any], base: Path | None, idx: int) -> str:
    title = str(sec.get("title", f"Section {idx + 1}"))
    parts = [f'<section id="s{idx}"><h2>{html.escape(title)}</h2>']
    if sec.get("markdown"):
        parts.append(markdown_to_html(str(sec["markdown"]), base_dir=base))
    if sec.get("html"):
        parts.append(str(sec["html"]))
    for img in sec.get("images", ()) or ():
        p = Path(str(img))
        if not p.is_absolute() and base is not None:
            p = base / p
        url = _data_url(p)
        if url is None:
            parts.append(f'<p class="missing">[missing image {html.escape(str(img))}]</p>')
        else:
            cap = html.escape(p.stem.replace("_", " "))
            parts.append(
                f'<figure><img alt="{cap}" src="{url}"><figcaption>{cap}</figcaption></figure>'
            )
    parts.append("</section>")
    return "\n".join(parts)


def render_report_page(
    sections: Sequence[Mapping[str, Any]],
    *,
    title: str = "comres report",
    intro: str | None = None,
    base_dir: str | Path | None = None,
) -> str:
    """Return the HTML text of a report page.

    Parameters
    ----------
    sections : sequence of mapping
        Each with ``title`` and any of ``markdown`` (str), ``html`` (str, inserted as is) and
        ``images`` (paths of PNG files, embedded in order).
    title : str
    intro : str, optional
        Markdown placed under the page title.
    base_dir : path, optional
        Resolves relative image paths.
    """
    base = Path(base_dir) if base_dir is not None else None
    for k, sec in enumerate(sections):
        if not isinstance(sec, Mapping):
            raise ValueError(f"report section {k} must be a mapping, got {type(sec).__name__}")
    nav = " ".join(
        f'<a href="#s{k}">{html.escape(str(s.get("title", f"Section {k + 1}")))}</a>'
        for k, s in enumerate(sections)
    )
    body = [f"<h1>{html.escape(title)}</h1>"]
    if intro:
        body.append(markdown_to_html(intro, base_dir=base))
    if len(sections) > 1:
        body.append(f"<nav>{nav}</nav>")
    body += [_section_html(s, base, k) for k, s in enumerate(sections)]
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(title)}</title><style>{_CSS}</style></head><body>\n"
        + "\n".join(body)
        + "\n</body></html>\n"
    )


def write_report_page(
    path: str | Path,
    sections: Sequence[Mapping[str, Any]],
    *,
    title: str = "comres report",
    intro: str | None = None,
    base_dir: str | Path | None = None,
) -> Path:
    """Write :func:`render_report_page` to ``path`` (images relative to ``path``'s folder)."""
    p = Path(path)
    base = Path(base_dir) if base_dir is not None else p.parent
    p.write_text(
        render_report_page(sections, title=title, intro=intro, base_dir=base), encoding="utf-8"
    )
    return p
