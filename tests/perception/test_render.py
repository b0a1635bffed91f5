"""The rendered map: convention (pixel-exact), determinism, switches, token estimate."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from perception_maps import building, make_input, partial
from PIL import Image

from comres.perception.render import (
    CONVENTION,
    PALETTES,
    ROBOT_COLOURS,
    _robot_px,
    compute_layout,
    estimate_image_tokens,
    render_map_png,
)
from comres.perception.view import ABLATIONS, ViewSwitches
from comres.planners.base import CoordinationInput, Plan, RobotSpec, RobotState
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _rgb(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def _robot_at(pos: tuple[int, int], shape: tuple[int, int] = (20, 30)) -> CoordinationInput:
    grid = np.full(shape, FREE, dtype=np.int8)
    return CoordinationInput(
        step=0,
        global_map=grid,
        robots=(RobotState(0, pos, heading=0.0, spec=RobotSpec()),),
    )


@pytest.mark.parametrize("pos", [(3, 17), (0, 0), (19, 29), (12, 2)])
@pytest.mark.parametrize("long_side", [768, 300, 91])
def test_robot_marker_lands_on_its_cell(pos: tuple[int, int], long_side: int) -> None:
    inp = _robot_at(pos)
    png = _rgb(render_map_png(inp, ABLATIONS["vision"], long_side_px=long_side))
    lay = compute_layout(inp.shape, long_side)
    assert png.shape[:2] == (lay.height, lay.width)
    x, y = lay.cell_center(*pos)
    assert tuple(png[y, x]) == ROBOT_COLOURS[0]
    # The transposed cell (col, row) shows no robot (rows go down, cols right).
    tr, tc = pos[1] % 20, pos[0]
    if (tr, tc) != pos and abs(tr - pos[0]) + abs(tc - pos[1]) > 3:
        x2, y2 = lay.cell_center(tr, tc)
        assert tuple(png[y2, x2]) != ROBOT_COLOURS[0]


def test_cell_block_is_exact() -> None:
    grid = np.full((20, 30), FREE, dtype=np.int8)
    grid[4, 25] = OCCUPIED
    grid[15, 2] = UNKNOWN
    inp = CoordinationInput(step=0, global_map=grid, robots=())
    lay = compute_layout(inp.shape, 300)
    png = _rgb(render_map_png(inp, ABLATIONS["vision"], long_side_px=300))
    pal = PALETTES["paper"]
    for (r, c), colour in (((4, 25), pal["occupied"]), ((15, 2), pal["unknown"])):
        x0, y0, x1, y1 = lay.cell_box(r, c)
        assert (png[y0:y1, x0:x1] == colour).all()
        # One pixel outside the block on every side is free grey.
        for yy, xx in ((y0 - 1, x0), (y1, x0), (y0, x0 - 1), (y0, x1)):
            assert tuple(png[yy, xx]) == pal["free"]
    # Map area: long side = cells * cell_px.
    assert lay.cell_px == 300 // 30
    assert (png[lay.y0, lay.x0] == pal["free"]).all()


def test_frontier_triangle_on_representative(house_input: CoordinationInput) -> None:
    png = _rgb(render_map_png(house_input, ABLATIONS["full"]))
    lay = compute_layout(house_input.shape)
    assert house_input.frontiers
    for fc in house_input.frontiers:
        x, y = lay.cell_center(*fc.representative)
        assert tuple(png[y, x]) == PALETTES["paper"]["frontier"]
    none = _rgb(render_map_png(house_input, ABLATIONS["vision+skeleton+prior"]))
    assert not (none == PALETTES["paper"]["frontier"]).all(axis=2).any()


def test_skeleton_switch(house_input: CoordinationInput) -> None:
    yellow = PALETTES["paper"]["skeleton"]
    on = _rgb(render_map_png(house_input, ABLATIONS["vision+skeleton"]))
    off = _rgb(render_map_png(house_input, ABLATIONS["vision"]))
    assert (on == yellow).all(axis=2).sum() > 50
    assert not (off == yellow).all(axis=2).any()
    lay = compute_layout(house_input.shape)
    rows, cols = np.nonzero(house_input.skeleton & (house_input.global_map == FREE))
    for r, c in list(zip(rows, cols, strict=True))[::7]:
        x, y = lay.cell_center(int(r), int(c))
        # a robot or a label may sit on top; otherwise the skeleton is drawn there
        if min(abs(int(r) - p[0]) + abs(int(c) - p[1]) for p in ((20, 3), (21, 6))) > 4:
            assert tuple(on[y, x]) in (yellow, PALETTES["paper"]["frontier"], (255, 255, 255))


def test_deterministic_bytes(house_input: CoordinationInput) -> None:
    plan = Plan({0: [(20, 30), (12, 24)], 1: [(30, 15)]})
    w = np.zeros(house_input.shape)
    w[25:35, 10:25] = 1.0
    a = render_map_png(house_input, plan=plan, prior_weights=w)
    b = render_map_png(house_input, plan=plan, prior_weights=w.copy())
    assert a == b
    assert a[:8] == b"\x89PNG\r\n\x1a\n"
    assert a != render_map_png(house_input)  # the plan and the overlay change the picture


def test_prior_overlay_needs_prior_switch(house_input: CoordinationInput) -> None:
    w = np.zeros(house_input.shape)
    w[25:35, 10:25] = 1.0
    with_prior = render_map_png(house_input, ABLATIONS["vision+skeleton+prior"], prior_weights=w)
    no_switch = render_map_png(house_input, ABLATIONS["vision+skeleton"], prior_weights=w)
    plain = render_map_png(house_input, ABLATIONS["vision+skeleton"])
    assert no_switch == plain
    assert with_prior != plain
    with pytest.raises(ValueError, match="prior_weights shape"):
        render_map_png(house_input, prior_weights=np.zeros((3, 3)))


def test_reference_palette_and_errors(house_input: CoordinationInput) -> None:
    png = _rgb(render_map_png(house_input, palette="reference"))
    assert (png == PALETTES["reference"]["unknown"]).all(axis=2).any()
    with pytest.raises(ValueError, match="palette"):
        render_map_png(house_input, palette="neon")
    with pytest.raises(ValueError, match="vision"):
        render_map_png(house_input, ViewSwitches(vision=False))
    with pytest.raises(ValueError, match="long_side_px"):
        render_map_png(house_input, long_side_px=0)


def test_heading_tick_points_along_heading() -> None:
    grid = np.full((30, 30), FREE, dtype=np.int8)
    for heading, (dr, dc) in ((0.0, (0, 1)), (math.pi / 2, (1, 0)), (math.pi, (0, -1))):
        inp = CoordinationInput(
            step=0,
            global_map=grid,
            robots=(RobotState(0, (15, 15), heading=heading, spec=RobotSpec()),),
        )
        lay = compute_layout(inp.shape, 300)
        png = _rgb(render_map_png(inp, ABLATIONS["vision"], long_side_px=300))
        rr = _robot_px(lay.cell_px)
        x, y = lay.cell_center(15, 15)
        tip = png[y + dr * (rr + 3), x + dc * (rr + 3)]
        assert tuple(tip) == PALETTES["paper"]["ink"]
        back = png[y - dr * (rr + 3), x - dc * (rr + 3)]
        assert tuple(back) != PALETTES["paper"]["ink"]


def test_title_states_convention() -> None:
    assert CONVENTION == (
        "row 0 at the top, rows increase downward, columns increase to the right; "
        "positions are (row, col)"
    )
    # The title is wide enough to fit even on a narrow map.
    lay = compute_layout((60, 5), 768)
    assert lay.width >= 500


@pytest.mark.parametrize(
    ("w", "h", "detail", "tokens"),
    [
        (768, 768, "high", 765),
        (1000, 1000, "high", 765),
        (512, 512, "high", 255),
        (2048, 4096, "high", 1105),
        (806, 820, "low", 85),
        (300, 200, "high", 255),
    ],
)
def test_image_tokens(w: int, h: int, detail: str, tokens: int) -> None:
    assert estimate_image_tokens(w, h, detail) == tokens


def test_image_tokens_errors() -> None:
    with pytest.raises(ValueError, match="detail"):
        estimate_image_tokens(10, 10, "ultra")
    with pytest.raises(ValueError, match="positive"):
        estimate_image_tokens(0, 10)


def test_realistic_building_renders() -> None:
    gt = building()
    inp = make_input(partial(gt, 25), [(20, 3)])
    png = _rgb(render_map_png(inp))
    assert png.ndim == 3


@pytest.mark.parametrize(
    ("shape", "long_side", "tick"),
    [((30, 30), 768, 5), ((150, 150), 768, 10), ((400, 300), 768, 50), ((100, 100), 100, 20)],
)
def test_tick_spacing_fits_labels(shape: tuple[int, int], long_side: int, tick: int) -> None:
    lay = compute_layout(shape, long_side)
    assert lay.tick_every == tick
    grid = np.full(shape, UNKNOWN, dtype=np.int8)
    inp = CoordinationInput(step=0, global_map=grid, robots=())
    png = _rgb(render_map_png(inp, ABLATIONS["vision"], long_side_px=long_side))
    assert png.shape[:2] == (lay.height, lay.width)


def test_robot_outside_grid_is_an_error() -> None:
    with pytest.raises(ValueError, match="outside the grid"):
        render_map_png(_robot_at((20, 3)))
