"""The single-page HTML report: Markdown tables, embedded plots, escaping."""

from __future__ import annotations

import base64
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from comres.viz.html_report import markdown_to_html, render_report_page, write_report_page

TABLE = """### Explore

| method | steps | success |
|:---|---:|:---:|
| greedy | 120 ± 4 | 10/10 |
| comres \\| offline | **98** ± 3 | 10/10 |

- N = 10 episodes; ± is one standard deviation
- `t_h` = 50
"""


def _png(path: Path) -> Path:
    Image.fromarray(np.full((4, 6, 3), (10, 200, 30), np.uint8)).save(path)
    return path


def test_markdown_table_alignment_and_inline() -> None:
    out = markdown_to_html(TABLE)
    assert "<h3>Explore</h3>" in out
    assert '<th style="text-align:left">method</th>' in out
    assert '<td style="text-align:right">120 ± 4</td>' in out
    assert '<td style="text-align:center">10/10</td>' in out
    assert "comres | offline" in out and "<strong>98</strong>" in out
    assert out.count("<tr>") == 3 and "<ul><li>" in out and "<code>t_h</code>" in out


def test_images_are_embedded_and_missing_ones_named(tmp_path: Path) -> None:
    png = _png(tmp_path / "coverage_curve.png")
    path = write_report_page(
        tmp_path / "report.html",
        [
            {
                "title": "Explore",
                "markdown": TABLE + "\n![curve](coverage_curve.png)\n",
                "images": [str(png), "gone.png"],
            },
            {"title": "Raw", "html": "<table><tr><td>raw</td></tr></table>"},
        ],
        title="bench <report>",
    )
    page = path.read_text(encoding="utf-8")
    b64 = base64.b64encode(png.read_bytes()).decode()
    assert page.count(f"data:image/png;base64,{b64}") == 2
    assert "[missing image gone.png]" in page
    assert "<td>raw</td>" in page
    assert "<title>bench &lt;report&gt;</title>" in page
    assert not re.search(r"(src|href)=\"https?://", page)
    assert '<a href="#s0">Explore</a>' in page


def test_text_is_escaped_and_bad_sections_rejected() -> None:
    page = render_report_page([{"title": "<b>x</b>", "markdown": "a <script>alert(1)</script>"}])
    assert "<script>" not in page and "&lt;script&gt;" in page
    assert "<h2>&lt;b&gt;x&lt;/b&gt;</h2>" in page
    with pytest.raises(ValueError, match="section 0 must be a mapping"):
        render_report_page(["not a section"])  # type: ignore[list-item]


def test_benchmark_report_hook_signature(tmp_path: Path) -> None:
    # comres.benchmark.report calls write_report_page(target, sections, title=...)
    target = tmp_path / "report.html"
    sections = [{"title": "t", "markdown": "| a |\n|---|\n| 1 |", "images": []}]
    assert write_report_page(target, sections, title="comres benchmark report") == target
    assert "<td>1</td>" in target.read_text(encoding="utf-8")
