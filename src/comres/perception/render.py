"""The rendered map the planner (a VLM, a person, a test) reads: one deterministic PNG.

Layout and convention
---------------------
Cell ``(row, col)`` covers the pixel block ``x in [x0 + col*s, x0 + (col+1)*s)``,
``y in [y0 + row*s, y0 + (row+1)*s)`` where ``s`` is :attr:`MapLayout.cell_px` and
``(x0, y0)`` the map's top-left pixel; :meth:`MapLayout.cell_center` gives the pixel every
marker of that cell is centred on. Row 0 is at the top, rows increase downward, columns increase
to the right (the title states :data:`CONVENTION`, the prompt uses the same words). The map area's
long side is ``long_side_px // max(H, W) * max(H, W)`` pixels (about ``long_side_px``); the
border adds row / column tick labels (every 10 cells, or 5 on maps below 40 cells, spaced wider
when cells are too small for the labels to fit) and the title.

Drawing is palette-mode Pillow plus numpy (no matplotlib), all sizes derived from the layout and
one bundled font, so identical inputs give identical bytes for a given Pillow version (no PNG
metadata is written).

Layers, bottom to top: cells (``paper`` palette: unknown white, free grey, occupied black, as the
paper's figure; ``reference`` palette: the reference code's colours), the prior weight overlay
(red tint on non-occupied cells, 7 levels), the skeleton (yellow lines through cell centres,
known-free cells only), the last plan's waypoints (robot-coloured polylines and squares),
frontier clusters (blue triangles at the representative, labelled with the cluster id), robots
(coloured discs with a white rim, a heading tick and the label ``R<id>``).
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from comres.perception.view import ViewSwitches
from comres.planners.base import CoordinationInput, Plan
from comres.world.cells import FREE, OCCUPIED, UNKNOWN

__all__ = [
    "CONVENTION",
    "MAX_LONG_SIDE",
    "MIN_LONG_SIDE",
    "PALETTES",
    "MapLayout",
    "check_long_side",
    "compute_layout",
    "estimate_image_tokens",
    "render_map_png",
]

#: The coordinate convention, stated with exactly these words in the image title and the prompt.
CONVENTION = (
    "row 0 at the top, rows increase downward, columns increase to the right; "
    "positions are (row, col)"
)

#: Bounds of the map area's long side in pixels (8192 px is a 64-megapixel image).
MIN_LONG_SIDE, MAX_LONG_SIDE = 16, 8192

# Palette indices (P-mode image).
_I_UNKNOWN, _I_FREE, _I_OCC, _I_SKEL, _I_FRONT, _I_INK, _I_BG, _I_HALO, _I_FRAME = range(9)
_I_ROBOT0 = 10  # 10 robot colours: 10..19
_I_PRIOR_UNK0 = 20  # 7 tint levels over unknown cells: 20..26
_I_PRIOR_FREE0 = 30  # 7 tint levels over free cells: 30..36
_N_PRIOR_LEVELS = 7

#: Fixed robot colours (the reference's 10-colour palette), cycled by robot id.
ROBOT_COLOURS: tuple[tuple[int, int, int], ...] = (
    (230, 25, 75),
    (60, 180, 75),
    (67, 99, 216),
    (245, 130, 49),
    (145, 30, 180),
    (70, 240, 240),
    (240, 50, 230),
    (188, 246, 12),
    (250, 190, 190),
    (0, 128, 128),
)

#: Base colours per palette: unknown, free, occupied, skeleton, frontier, ink, background.
PALETTES: dict[str, dict[str, tuple[int, int, int]]] = {
    "paper": {
        "unknown": (255, 255, 255),
        "free": (170, 170, 170),
        "occupied": (0, 0, 0),
        "skeleton": (255, 217, 0),
        "frontier": (0, 70, 255),
        "ink": (0, 0, 0),
        "background": (255, 255, 255),
    },
    "reference": {
        "unknown": (89, 89, 89),
        "free": (255, 255, 255),
        "occupied": (26, 26, 26),
        "skeleton": (255, 217, 0),
        "frontier": (0, 255, 255),
        "ink": (0, 0, 0),
        "background": (255, 255, 255),
    },
}

_PRIOR_TINT = (230, 0, 0)
_TICK_STEPS = (5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000)
_FONT_PX = 11
_TITLE_PX = 12


def _mix(a: tuple[int, int, int], b: tuple[int, int, int], t: float) -> tuple[int, int, int]:
    return (
        round(a[0] + (b[0] - a[0]) * t),
        round(a[1] + (b[1] - a[1]) * t),
        round(a[2] + (b[2] - a[2]) * t),
    )


@lru_cache(maxsize=4)
def _palette_bytes(palette: str) -> bytes:
    try:
        p = PALETTES[palette]
    except KeyError:
        raise ValueError(
            f"unknown palette {palette!r}; choose one of {', '.join(PALETTES)}"
        ) from None
    colours: list[tuple[int, int, int]] = [(0, 0, 0)] * 256
    colours[_I_UNKNOWN] = p["unknown"]
    colours[_I_FREE] = p["free"]
    colours[_I_OCC] = p["occupied"]
    colours[_I_SKEL] = p["skeleton"]
    colours[_I_FRONT] = p["frontier"]
    colours[_I_INK] = p["ink"]
    colours[_I_BG] = p["background"]
    colours[_I_HALO] = (255, 255, 255)
    colours[_I_FRAME] = (0, 0, 0)
    for k, rgb in enumerate(ROBOT_COLOURS):
        colours[_I_ROBOT0 + k] = rgb
    for k in range(_N_PRIOR_LEVELS):
        t = 0.15 + 0.6 * k / (_N_PRIOR_LEVELS - 1)
        colours[_I_PRIOR_UNK0 + k] = _mix(p["unknown"], _PRIOR_TINT, t)
        colours[_I_PRIOR_FREE0 + k] = _mix(p["free"], _PRIOR_TINT, t)
    return bytes(v for rgb in colours for v in rgb)


@lru_cache(maxsize=4)
def _font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    return ImageFont.load_default(size=size)


@dataclass(frozen=True, slots=True)
class MapLayout:
    """Pixel geometry of a rendered map.

    Attributes
    ----------
    shape : (H, W)
        Grid shape in cells.
    cell_px : int
        Side of one cell in pixels.
    x0, y0 : int
        Pixel of the top-left corner of cell ``(0, 0)``.
    width, height : int
        Image size in pixels.
    tick_every : int
        Spacing of the border tick labels, in cells.
    """

    shape: tuple[int, int]
    cell_px: int
    x0: int
    y0: int
    width: int
    height: int
    tick_every: int

    def cell_center(self, row: float, col: float) -> tuple[int, int]:
        """Pixel ``(x, y)`` on which markers of cell ``(row, col)`` are centred.

        For an integer cell this is ``(x0 + col*s + s//2, y0 + row*s + s//2)``: the exact centre
        for odd ``s``, the lower-right of the four central pixels for even ``s``.
        """
        s = self.cell_px
        return (self.x0 + round(col * s) + s // 2, self.y0 + round(row * s) + s // 2)

    def cell_box(self, row: int, col: int) -> tuple[int, int, int, int]:
        """Pixel block ``(x_min, y_min, x_max_excl, y_max_excl)`` of cell ``(row, col)``."""
        s = self.cell_px
        x, y = self.x0 + col * s, self.y0 + row * s
        return (x, y, x + s, y + s)


def check_long_side(px: int, name: str) -> None:
    """Raise ``ValueError`` naming ``name`` unless ``MIN_LONG_SIDE <= px <= MAX_LONG_SIDE``."""
    if not MIN_LONG_SIDE <= px <= MAX_LONG_SIDE:
        raise ValueError(f"{name} must be {MIN_LONG_SIDE} to {MAX_LONG_SIDE} pixels, got {px}")


def compute_layout(shape: tuple[int, int], long_side_px: int = 768) -> MapLayout:
    """The layout :func:`render_map_png` uses for a grid of ``shape`` (see the module notes)."""
    h, w = int(shape[0]), int(shape[1])
    if h < 1 or w < 1:
        raise ValueError(f"grid shape must be positive, got {shape}")
    if not 1 <= long_side_px <= MAX_LONG_SIDE:
        raise ValueError(f"long_side_px must be 1 to {MAX_LONG_SIDE}, got {long_side_px}")
    s = max(1, long_side_px // max(h, w))
    label_w = _text_size(str(max(h, w) - 1))[0]
    # Tick spacing: 5 cells on small maps, else 10, widened until column labels cannot touch.
    tick = 5 if max(h, w) < 40 else 10
    for step in _TICK_STEPS:
        if step >= tick and step * s >= label_w + 6:
            tick = step
            break
    left = label_w + 8
    top = 2 * (_TITLE_PX + 4) + _FONT_PX + 8
    right = label_w + 8
    bottom = _FONT_PX + 8
    title_w = _text_size(CONVENTION, _TITLE_PX)[0] + 8
    width = max(left + w * s + right, title_w)
    x0 = left + (width - (left + w * s + right)) // 2
    return MapLayout(
        shape=(h, w),
        cell_px=s,
        x0=x0,
        y0=top,
        width=width,
        height=top + h * s + bottom,
        tick_every=tick,
    )


@lru_cache(maxsize=512)
def _text_masks(text: str, size: int) -> tuple[Image.Image, Image.Image, int, int]:
    """Cached ``(glyph mask, halo mask, width, height)`` of ``text`` (mode "1" masks)."""
    font = _font(size)
    x0, y0, x1, y1 = font.getbbox(text, mode="1")  # the mode the mask is drawn in
    tw, th = int(x1 - x0) + 2, int(y1 - y0) + 2
    glyph = Image.new("1", (tw, th), 0)
    ImageDraw.Draw(glyph).text((1 - x0, 1 - y0), text, fill=1, font=font)
    g = np.asarray(glyph, dtype=bool)
    halo = g.copy()
    halo[1:, :] |= g[:-1, :]
    halo[:-1, :] |= g[1:, :]
    halo[:, 1:] |= g[:, :-1]
    halo[:, :-1] |= g[:, 1:]
    return glyph, Image.fromarray(halo), tw, th


def _stamp_text(
    img: Image.Image, text: str, x: int, y: int, fill: int, *, size: int = _FONT_PX, halo: bool
) -> None:
    """Draw ``text`` with its top-left at pixel ``(x, y)`` (optionally on a white halo)."""
    glyph, halo_mask, _, _ = _text_masks(text, size)
    if halo:
        img.paste(_I_HALO, (x, y), halo_mask)
    img.paste(fill, (x, y), glyph)


def _text_size(text: str, size: int = _FONT_PX) -> tuple[int, int]:
    _, _, tw, th = _text_masks(text, size)
    return tw, th


@lru_cache(maxsize=8)
def _frame(layout: MapLayout) -> np.ndarray:
    """Background, frame and tick labels for a layout, as a uint8 index array (cached)."""
    img = Image.new("P", (layout.width, layout.height), _I_BG)
    h, w = layout.shape
    s = layout.cell_px
    draw = ImageDraw.Draw(img)
    x_end, y_end = layout.x0 + w * s, layout.y0 + h * s
    draw.rectangle((layout.x0 - 1, layout.y0 - 1, x_end, y_end), outline=_I_FRAME)
    for r in range(0, h, layout.tick_every):
        _, cy = layout.cell_center(r, 0)
        label = str(r)
        tw, th = _text_size(label)
        draw.line((layout.x0 - 4, cy, layout.x0 - 2, cy), fill=_I_INK)
        draw.line((x_end + 1, cy, x_end + 3, cy), fill=_I_INK)
        _stamp_text(img, label, layout.x0 - 5 - tw, cy - th // 2, _I_INK, halo=False)
        _stamp_text(img, label, x_end + 4, cy - th // 2, _I_INK, halo=False)
    for c in range(0, w, layout.tick_every):
        cx, _ = layout.cell_center(0, c)
        label = str(c)
        tw, th = _text_size(label)
        draw.line((cx, layout.y0 - 4, cx, layout.y0 - 2), fill=_I_INK)
        draw.line((cx, y_end + 1, cx, y_end + 3), fill=_I_INK)
        _stamp_text(img, label, cx - tw // 2, layout.y0 - 5 - th, _I_INK, halo=False)
        _stamp_text(img, label, cx - tw // 2, y_end + 4, _I_INK, halo=False)
    arr = np.array(img, dtype=np.uint8)
    arr.setflags(write=False)
    return arr


def _skeleton_pixels(skel: np.ndarray, layout: MapLayout) -> tuple[np.ndarray, np.ndarray]:
    """Pixel ``(ys, xs)`` of the skeleton drawn as lines between 8-adjacent cell centres."""
    s = layout.cell_px
    t = _line_px(s)
    rows, cols = np.nonzero(skel)
    if rows.size == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    cy = layout.y0 + rows * s + s // 2
    cx = layout.x0 + cols * s + s // 2
    lo = -(t // 2)
    th = np.arange(lo, lo + t)
    ys_parts = [(cy[:, None, None] + th[None, :, None] + 0 * th[None, None, :]).ravel()]
    xs_parts = [(cx[:, None, None] + 0 * th[None, :, None] + th[None, None, :]).ravel()]
    h, w = skel.shape
    k = np.arange(1, s)
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        r2, c2 = rows + dr, cols + dc
        ok = (r2 < h) & (c2 >= 0) & (c2 < w)
        ok[ok] = skel[r2[ok], c2[ok]]
        if dr == 1 and dc != 0 and ok.any():
            # Skip a diagonal step when an orthogonal path already joins the two cells.
            a = skel[rows[ok] + 1, cols[ok]] | skel[rows[ok], cols[ok] + dc]
            idx = np.flatnonzero(ok)
            ok[idx[a]] = False
        if not ok.any() or k.size == 0:
            continue
        by = cy[ok][:, None, None] + dr * k[None, :, None] + th[None, None, :] * (dc != 0)
        bx = cx[ok][:, None, None] + dc * k[None, :, None] + th[None, None, :] * (dc == 0)
        ys_parts.append(by.ravel())
        xs_parts.append(bx.ravel())
    return np.concatenate(ys_parts), np.concatenate(xs_parts)


def _cells_layer(
    inp: CoordinationInput,
    switches: ViewSwitches,
    layout: MapLayout,
    prior_weights: np.ndarray | None,
) -> np.ndarray:
    grid = inp.global_map
    h, w = grid.shape
    s = layout.cell_px
    idx = np.full(grid.shape, _I_OCC, dtype=np.uint8)
    unknown = grid == UNKNOWN
    free = grid == FREE
    idx[unknown] = _I_UNKNOWN
    idx[free] = _I_FREE
    odd = ~(unknown | free | (grid == OCCUPIED))
    if odd.any():
        raise ValueError("global_map may hold only UNKNOWN (-1), FREE (0) and OCCUPIED (100)")
    if switches.prior and prior_weights is not None:
        pw = np.asarray(prior_weights, dtype=float)
        if pw.shape != grid.shape:
            raise ValueError(f"prior_weights shape {pw.shape} does not match the map {grid.shape}")
        if not np.isfinite(pw).all():
            raise ValueError("prior_weights must be finite")
        top = float(pw.max())
        if top > 0:
            level = np.floor(np.clip(pw / top, 0, 1) * _N_PRIOR_LEVELS).astype(np.int64)
            level = np.minimum(level, _N_PRIOR_LEVELS) - 1  # -1 = no tint
            tint = level >= 0
            lu = tint & unknown
            lf = tint & free
            idx[lu] = (_I_PRIOR_UNK0 + level[lu]).astype(np.uint8)
            idx[lf] = (_I_PRIOR_FREE0 + level[lf]).astype(np.uint8)
    canvas = _frame(layout).copy()
    area = canvas[layout.y0 : layout.y0 + h * s, layout.x0 : layout.x0 + w * s]
    # (h*s, w*s) -> (h, s, w, s) is a view of the canvas: one broadcast write fills every block
    blocks = area.reshape(h, s, w, s)
    if np.may_share_memory(blocks, canvas):
        blocks[...] = idx[:, None, :, None]
    else:  # pragma: no cover - numpy always returns a view for this split of axes
        area[...] = np.repeat(np.repeat(idx, s, axis=0), s, axis=1)
    if switches.skeleton:
        skel = inp.skeleton & free
        ys, xs = _skeleton_pixels(skel, layout)
        canvas[ys, xs] = _I_SKEL
    return canvas


def _line_px(s: int) -> int:
    """Width of skeleton and plan lines for cells of ``s`` pixels."""
    return min(max(1, s // 3), 3)


def _triangle_px(s: int) -> int:
    """Half-size of a frontier triangle."""
    return min(max(3, round(0.9 * s)), 7)


def _robot_px(s: int) -> int:
    """Radius of a robot disc."""
    return min(max(3, round(1.2 * s)), 8)


def _robot_index(robot_id: int) -> int:
    return _I_ROBOT0 + robot_id % len(ROBOT_COLOURS)


def render_map_png(
    inp: CoordinationInput,
    switches: ViewSwitches = ViewSwitches(),  # noqa: B008 (frozen, immutable default)
    *,
    long_side_px: int = 768,
    plan: Plan | None = None,
    prior_weights: np.ndarray | None = None,
    palette: str = "paper",
) -> bytes:
    """Render the planner's view of ``inp`` as PNG bytes.

    Parameters
    ----------
    inp : CoordinationInput
        Fused map, robots, task; its cached ``frontiers`` and ``skeleton`` are used.
    switches : ViewSwitches
        ``skeleton`` draws the skeleton, ``frontiers`` the cluster markers, ``prior`` enables
        the ``prior_weights`` overlay. ``vision`` must be on (there is no image otherwise).
    long_side_px : int
        Target long side of the map area in pixels (cells are ``long_side_px // max(H, W)``
        pixels, at least 1).
    plan : Plan, optional
        The last plan; its waypoints are drawn as robot-coloured polylines.
    prior_weights : (H, W) ndarray of float, optional
        Non-negative prior weights; drawn as a 7-level red tint relative to the maximum.
    palette : {"paper", "reference"}
        Cell colours (see :data:`PALETTES`).

    Returns
    -------
    bytes
        A palette-mode PNG, deterministic for identical inputs.
    """
    if not switches.vision:
        raise ValueError("switches.vision is off: this view has no image")
    pal = _palette_bytes(palette)
    layout = compute_layout(inp.shape, long_side_px)
    for robot in inp.robots:
        r, c = robot.position
        if not (0 <= r < inp.shape[0] and 0 <= c < inp.shape[1]):
            raise ValueError(f"robot {robot.id} at {robot.position} lies outside the grid")
    s = layout.cell_px
    canvas = _cells_layer(inp, switches, layout, prior_weights)
    img = Image.fromarray(canvas, "P")
    img.putpalette(pal)
    draw = ImageDraw.Draw(img)
    h, w = inp.shape

    # Title: what, when, and the convention.
    what = "search" if inp.task.kind == "search" else "explore"
    line1 = f"{what} | step {inp.step} | grid {h} rows x {w} cols | {len(inp.robots)} robots"
    _stamp_text(img, line1, 4, 3, _I_INK, size=_TITLE_PX, halo=False)
    _stamp_text(img, CONVENTION, 4, 3 + _TITLE_PX + 4, _I_INK, size=_TITLE_PX, halo=False)

    # Waypoints of the last plan.
    if plan is not None:
        by_id = {r.id: r for r in inp.robots}
        half = min(max(1, s // 2), 4)
        for rid in sorted(plan.waypoints):
            wps = [p for p in plan.waypoints[rid] if 0 <= p[0] < h and 0 <= p[1] < w]
            if not wps:
                continue
            colour = _robot_index(rid)
            pts = [layout.cell_center(*p) for p in wps]
            if rid in by_id:
                pts.insert(0, layout.cell_center(*by_id[rid].position))
            if len(pts) > 1:
                draw.line(pts, fill=colour, width=_line_px(s))
            for x, y in pts[1 if rid in by_id else 0 :]:
                draw.rectangle(
                    (x - half, y - half, x + half, y + half), fill=colour, outline=_I_INK
                )

    # Frontier clusters: triangles at the representative, labelled with the id.
    if switches.frontiers:
        rt = _triangle_px(s)
        for fc in inp.frontiers:
            x, y = layout.cell_center(*fc.representative)
            draw.polygon(((x, y - rt), (x - rt, y + rt), (x + rt, y + rt)), fill=_I_FRONT)
            draw.polygon(((x, y - rt), (x - rt, y + rt), (x + rt, y + rt)), outline=_I_HALO)
            _stamp_text(img, str(fc.id), x + rt, y - rt - _FONT_PX + 2, _I_FRONT, halo=True)

    # Robots: disc, heading tick, label.
    rr = _robot_px(s)
    for robot in inp.robots:
        x, y = layout.cell_center(*robot.position)
        hx = x + round(2 * rr * math.cos(robot.heading))
        hy = y + round(2 * rr * math.sin(robot.heading))
        draw.line((x, y, hx, hy), fill=_I_INK, width=_line_px(s))
    for robot in inp.robots:
        x, y = layout.cell_center(*robot.position)
        _stamp_text(img, f"R{robot.id}", x + rr + 1, y + 1, _I_INK, halo=True)
    for robot in inp.robots:  # discs last: no label hides where a robot is
        x, y = layout.cell_center(*robot.position)
        draw.ellipse((x - rr, y - rr, x + rr, y + rr), fill=_robot_index(robot.id), outline=_I_HALO)

    buf = io.BytesIO()
    img.save(buf, format="PNG", compress_level=3)
    return buf.getvalue()


def estimate_image_tokens(width: int, height: int, detail: str = "high") -> int:
    """GPT-4o image input tokens by OpenAI's published tile rule.

    ``low``: 85. ``high`` (and ``auto``, treated as high): fit into 2048 x 2048, then scale so
    the short side is at most 768 px (images are only ever scaled down), count 512-px tiles;
    ``85 + 170 * tiles``. Other models use other constants: read ``usage`` when available.
    """
    if width < 1 or height < 1:
        raise ValueError(f"image size must be positive, got {width} x {height}")
    if detail == "low":
        return 85
    if detail not in ("high", "auto"):
        raise ValueError(f"detail must be 'low', 'high' or 'auto', got {detail!r}")
    w, h = float(width), float(height)
    f = min(1.0, 2048.0 / max(w, h))
    w, h = w * f, h * f
    f = min(1.0, 768.0 / min(w, h))
    w, h = w * f, h * f
    tiles = math.ceil(w / 512) * math.ceil(h / 512)
    return 85 + 170 * tiles
