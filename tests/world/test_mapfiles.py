"""Map file loading: map_server modes, thresholds, the row flip, resampling, real maps."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from comres.world.cells import FREE, OCCUPIED, UNKNOWN
from comres.world.mapfiles import (
    cell_at_xy,
    cell_center_xy,
    from_occupancy_grid_data,
    load_map,
    load_map_server,
    pixels_to_occupancy,
    read_image_grey,
    read_map_yaml,
    resample_blocked,
    save_map_server,
    to_occupancy_grid_data,
)

MAPS = Path("/work/shared/maps")
REAL_MAPS = [
    "aws_small_house/map.yaml",
    "navigation2/depot.yaml",
    "navigation2/warehouse.yaml",
    "bwi_common/real_1/1.yaml",
    "bwi_common/real_2/2.yaml",
]


def _write_pair(tmp: Path, img: np.ndarray | None, **fields: object) -> Path:
    """Write ``img`` (8-bit; None: the image exists already) and a YAML naming it."""
    name = fields.pop("image", "m.png")
    if img is not None:
        mode = "LA" if img.ndim == 3 else "L"
        Image.fromarray(img.astype(np.uint8), mode=mode).save(tmp / str(name))
    doc = {
        "image": name,
        "resolution": 0.05,
        "origin": [0.0, 0.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    doc.update(fields)
    yp = tmp / "m.yaml"
    yp.write_text("\n".join(f"{k}: {json.dumps(v)}" for k, v in doc.items()), encoding="utf-8")
    return yp


def test_trinary_standard_values_and_flip_orientation(tmp_path: Path) -> None:
    img = np.full((4, 3), 254, np.uint8)
    img[0, 0] = 0  # top-left wall
    img[3, 2] = 205  # bottom-right unknown
    grid, info = load_map_server(_write_pair(tmp_path, img))
    assert info.mode == "trinary"
    assert grid[0, 0] == OCCUPIED  # row 0 = the image's top row
    assert grid[3, 2] == UNKNOWN
    assert (grid[1:3] == FREE).all()
    # OccupancyGrid.data starts at the lower-left: the image's bottom row comes first
    data = to_occupancy_grid_data(grid)
    assert data[2] == UNKNOWN and data[3 * 3] == OCCUPIED
    assert np.array_equal(from_occupancy_grid_data(data, 3, 4), grid)


def test_strict_versus_inclusive_thresholds() -> None:
    # p = (255 - x) / 255; x = 204 gives p = 0.2 exactly at free_thresh 0.2
    grey = np.array([[204.0, 89.25]])  # second: p = 0.65 exactly
    strict = pixels_to_occupancy(grey, occupied_thresh=0.65, free_thresh=0.2)
    incl = pixels_to_occupancy(grey, occupied_thresh=0.65, free_thresh=0.2, inclusive=True)
    assert strict.tolist() == [[UNKNOWN, UNKNOWN]]
    assert incl.tolist() == [[FREE, OCCUPIED]]


def test_depot_pitfall_free_thresh_turns_unknown_grey_free() -> None:
    grey = np.array([[205.0, 254.0, 0.0]])
    usual = pixels_to_occupancy(grey, free_thresh=0.196)
    depot = pixels_to_occupancy(grey, free_thresh=0.25)
    assert usual.tolist() == [[UNKNOWN, FREE, OCCUPIED]]
    assert depot.tolist() == [[FREE, FREE, OCCUPIED]]


def test_negate_swaps_black_and_white() -> None:
    grey = np.array([[0.0, 255.0]])
    assert pixels_to_occupancy(grey, negate=True).tolist() == [[FREE, OCCUPIED]]


def test_scale_mode_intermediate_values_and_alpha() -> None:
    # p halfway between free 0.2 and occ 0.6 -> 50 (nav2) / 50 (99 * 0.5 rounds to 50)
    x = 255.0 * (1 - 0.4)
    grey = np.array([[x, x, 255.0, 0.0]])
    alpha = np.array([[255, 0, 255, 255]], np.uint8)
    ros1 = pixels_to_occupancy(
        grey, alpha=alpha, mode="scale", occupied_thresh=0.6, free_thresh=0.2
    )
    nav2 = pixels_to_occupancy(
        grey, alpha=alpha, mode="scale", occupied_thresh=0.6, free_thresh=0.2, inclusive=True
    )
    assert ros1.tolist() == [[50, UNKNOWN, FREE, OCCUPIED]]
    assert nav2.tolist() == [[50, UNKNOWN, FREE, OCCUPIED]]
    quarter = 255.0 * (1 - 0.3)
    assert pixels_to_occupancy(
        np.array([[quarter]]), mode="scale", occupied_thresh=0.6, free_thresh=0.2
    ).tolist() == [[25]]  # rint(99 * 0.25) = 25


def test_raw_mode_passes_values_through() -> None:
    grey = np.array([[0.0, 37.0, 100.0, 101.0, 255.0]])
    assert pixels_to_occupancy(grey, mode="raw").tolist() == [[0, 37, 100, -1, -1]]


def test_yaml_errors_are_one_line_and_named(tmp_path: Path) -> None:
    img = np.full((4, 4), 254, np.uint8)
    with pytest.raises(ValueError, match="unknown mode 'fancy'"):
        read_map_yaml(_write_pair(tmp_path, img, mode="fancy"))
    with pytest.raises(ValueError, match="origin must be"):
        read_map_yaml(_write_pair(tmp_path, img, origin=[0, 0]))
    (tmp_path / "bad.yaml").write_text("image: [unclosed", encoding="utf-8")
    with pytest.raises(ValueError, match="cannot read map YAML") as info:
        read_map_yaml(tmp_path / "bad.yaml")
    assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match="does not exist"):
        load_map_server(_missing(tmp_path))
    with pytest.raises(ValueError, match="no such file"):
        load_map(tmp_path / "nope.yaml")
    (tmp_path / "junk.png").write_bytes(b"not a png")
    with pytest.raises(ValueError, match="cannot read map image"):
        load_map(tmp_path / "junk.png")
    with pytest.raises(ValueError, match="unknown file type"):
        load_map(_touch(tmp_path / "m.xyz"))


def _missing(tmp: Path) -> Path:
    yp = tmp / "missing.yaml"
    yp.write_text("image: gone.pgm\nresolution: 0.05\n", encoding="utf-8")
    return yp


@pytest.mark.parametrize("suffix", [".png", ".pgm", ".tif"])
def test_sixteen_bit_depth_comes_from_the_mode_not_the_values(tmp_path: Path, suffix: str) -> None:
    # a dark 16-bit map: every value <= 255, i.e. at most 255/65535 of white, so all walls;
    # it used to be read as 8-bit, turning 255 into free space
    dark = np.array([[0, 100], [205, 255]], np.uint16)
    Image.fromarray(dark).save(tmp_path / f"dark{suffix}")
    with Image.open(tmp_path / f"dark{suffix}") as im:
        assert im.mode in ("I;16", "I")  # Pillow opens 16-bit PGM as I, PNG/TIFF as I;16
    grey, alpha = read_image_grey(tmp_path / f"dark{suffix}")
    assert alpha is None and grey.max() < 1.0
    yp = _write_pair(tmp_path, None, image=f"dark{suffix}")
    grid, _ = load_map_server(yp)
    assert (grid == OCCUPIED).all()
    # full-range 16-bit values read like their 8-bit counterparts (v * 257)
    full = np.array([[0, 205 * 257], [254 * 257, 65535]], np.uint16)
    Image.fromarray(full).save(tmp_path / f"full{suffix}")
    grey, _ = read_image_grey(tmp_path / f"full{suffix}")
    assert grey.tolist() == [[0.0, 205.0], [254.0, 255.0]]
    grid, _ = load_map_server(_write_pair(tmp_path, None, image=f"full{suffix}"))
    assert grid.tolist() == [[OCCUPIED, UNKNOWN], [FREE, FREE]]


def test_float_images_are_refused(tmp_path: Path) -> None:
    Image.fromarray(np.full((3, 3), 200.0, np.float32)).save(tmp_path / "f.tif")
    with pytest.raises(ValueError, match="floating-point pixels"):
        read_image_grey(tmp_path / "f.tif")


def _touch(p: Path) -> Path:
    p.write_text("x", encoding="utf-8")
    return p


def test_save_load_round_trip(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    grid = rng.choice(np.array([UNKNOWN, FREE, OCCUPIED], np.int8), size=(13, 17))
    yp = save_map_server(grid, tmp_path / "rt.yaml", resolution=0.1, origin=(1.0, -2.0, 0.0))
    back, info = load_map_server(yp)
    assert np.array_equal(back, grid)
    assert info.resolution == 0.1 and info.origin == (1.0, -2.0, 0.0)
    back_incl, _ = load_map_server(yp, inclusive=True)
    assert np.array_equal(back_incl, grid)


def test_thin_wall_survives_resampling() -> None:
    occ = np.zeros((40, 40), bool)
    occ[:, 21] = True  # a 1-pixel wall at 0.05 m, cells of 8 pixels
    coarse = resample_blocked(occ, 8.0)
    assert coarse.shape == (5, 5)
    assert coarse[:, 2].all() and not coarse[:, [0, 1, 3, 4]].any()
    # a few noise pixels do not block a cell
    noise = np.zeros((40, 40), bool)
    noise[3, 3] = noise[30, 12] = True
    assert not resample_blocked(noise, 8.0).any()
    assert resample_blocked(noise, 8.0, blocked_fraction=0.0).sum() == 2


def test_diagonal_wall_stays_a_barrier() -> None:
    occ = np.zeros((32, 32), bool)
    idx = np.arange(32)
    occ[idx, idx] = True  # 1-px diagonal wall
    coarse = resample_blocked(occ, 4.0, close_diagonals=True)
    free = ~coarse
    from scipy import ndimage

    _, n = ndimage.label(free, structure=np.ones((3, 3), bool))
    assert n == 2  # the two triangles stay apart under 8-connected motion


def test_non_integer_factor_and_unknown_majority() -> None:
    free = np.ones((30, 30), bool)
    free[:, 20:] = False  # unknown (neither free nor occupied): the outside
    occ = np.zeros_like(free)
    coarse = resample_blocked(occ, 30 / 4, free=free)
    assert coarse.shape == (4, 4)
    assert not coarse[:, :2].any() and coarse[:, 3].all()


def test_resampled_world_meta_and_coordinates(tmp_path: Path) -> None:
    img = np.full((80, 120), 205, np.uint8)  # unknown outside
    img[8:64, 8:104] = 254
    img[8:64, 60] = 0  # 1-px interior wall with a door
    img[36:52, 60] = 254
    img[72:80, 112:120] = 254  # a separate cell of free space that will be dropped
    yp = _write_pair(tmp_path, img, origin=[-1.0, 2.0, 0.0])
    w = load_map(yp, cell_size=0.4)
    assert w.resolution == 0.4
    assert w.meta["format"] == "map_server" and w.meta["dropped_free_cells"] >= 0
    assert w.meta["free_components"] >= 1
    # crop leaves a one-cell wall frame
    assert not w.free[0].any() and not w.free[-1].any()
    assert not w.free[:, 0].any() and not w.free[:, -1].any()
    # the interior wall (pixel column 60 -> cell column 7) survives except at its door (row 5)
    assert w.meta["crop_offset"] == [0, 0]
    wall = ~w.free[1:-1, 7]
    assert wall.tolist() == [True, True, True, True, False, True, True]
    assert w.meta["dropped_free_cells"] == 1 and w.meta["free_components"] == 2
    x, y = cell_center_xy(w, (1, 1))
    assert x == pytest.approx(-1.0 + 0.4 + 0.2)  # first free cell starts 8 px = 0.4 m in
    assert y == pytest.approx(2.0 + 4.0 - 0.4 - 0.2)
    assert cell_at_xy(w, (x, y)) == (1, 1)
    with pytest.raises(ValueError, match="too large for the cell size"):
        load_map(yp, cell_size=0.05, max_side=50)
    with pytest.raises(ValueError, match="finer than the resolution"):
        load_map(yp, cell_size=0.01)


def test_largest_region_kept_and_drop_reported(tmp_path: Path) -> None:
    arr = np.ones((20, 20), np.int64)
    arr[2:10, 2:10] = 0  # 64 cells
    arr[14:17, 14:17] = 0  # 9 cells, separate
    np.save(tmp_path / "a.npy", arr)
    w = load_map(tmp_path / "a.npy")
    assert w.shape == (20, 20)  # npy at its own cell size: coordinates kept
    assert w.meta["free_cells"] == 64 and w.meta["dropped_free_cells"] == 9
    assert w.meta["dropped_fraction"] == pytest.approx(9 / 73)
    assert not w.free[15, 15] and w.free[5, 5]
    np.save(tmp_path / "walls.npy", np.ones((5, 5)))
    with pytest.raises(ValueError, match="no free cells"):
        load_map(tmp_path / "walls.npy")


def test_plain_image_black_walls(tmp_path: Path) -> None:
    img = np.full((40, 40, 3), 255, np.uint8)
    img[:, 19:21] = 0
    img[10:14, 19:21] = 255
    Image.fromarray(img).save(tmp_path / "plan.png")
    w = load_map(tmp_path / "plan.png", resolution=0.1, cell_size=0.2)
    assert w.meta["format"] == "image"
    assert w.meta["dropped_free_cells"] == 0  # the door keeps both halves connected
    assert (~w.free).sum() > 2 * w.shape[0]


def test_houseexpo_contour_and_rooms(tmp_path: Path) -> None:
    doc = {
        "id": "0" * 32,
        "room_num": 2,
        "bbox": {"min": [0, 0], "max": [8, 4]},
        # an 8 x 4 m house with a folded-back interior wall at x = 4 leaving a 1 m door
        "verts": [[0, 0], [4, 0], [4, 3], [4, 0], [8, 0], [8, 4], [0, 4]],
        "room_category": {"Kitchen": [[0, 0, 4, 4]], "bedroom": [[4, 0, 8, 4]]},
    }
    (tmp_path / "h.json").write_text(json.dumps(doc), encoding="utf-8")
    w = load_map(tmp_path / "h.json", cell_size=0.25)
    assert w.meta["format"] == "houseexpo"
    cats = sorted(b["category"] for b in w.meta["room_boxes"])  # type: ignore[union-attr]
    assert cats == ["bedroom", "kitchen"]
    # x = 4 m is pixel column 64 + 1 (border), coarse column 65 // 4 = 16
    col = 65 // 4 - int(w.meta["crop_offset"][1])  # type: ignore[index]
    wall = ~w.free[:, col]
    # rows are flipped (row 0 = largest y): the door (y = 3..4 m) is at the top
    assert wall[4:-1].all()  # the folded contour (y = 0..3 m) became a wall
    assert not wall[1:4].any()  # the last metre is the door
    assert w.meta["dropped_free_cells"] == 0
    (tmp_path / "bad.json").write_text('{"verts": [[0, 0]]}', encoding="utf-8")
    with pytest.raises(ValueError, match="verts must hold"):
        load_map(tmp_path / "bad.json")


def _in_l_house(x: float, y: float) -> bool:
    """Inside the L-shaped house of the frame test: a wide part 8 x 2 m plus an arm 2 x 8 m."""
    return (0 <= x <= 8 and 0 <= y <= 2) or (0 <= x <= 2 and 0 <= y <= 8)


def test_houseexpo_frame_round_trip(tmp_path: Path) -> None:
    # an L whose wide part lies at y in [0, 2] m and whose arm rises along x in [0, 2] m:
    # asymmetric under both flips, so a mirrored frame cannot pass
    doc = {
        "verts": [[0, 0], [8, 0], [8, 2], [2, 2], [2, 8], [0, 8]],
        "room_category": {"kitchen": [[2, 0, 8, 2]], "hall": [[0, 2, 2, 8]]},
    }
    (tmp_path / "l.json").write_text(json.dumps(doc), encoding="utf-8")
    w = load_map(tmp_path / "l.json", cell_size=0.4)
    h, wd = w.shape
    # every cell maps to its centre and back
    for r in range(h):
        for c in range(wd):
            assert cell_at_xy(w, cell_center_xy(w, (r, c))) == (r, c)
    # free cells lie inside the house (their centres in HouseExpo metres); walls outside it
    for r, c in np.argwhere(w.free):
        assert _in_l_house(*cell_center_xy(w, (int(r), int(c))))
    for xy in [(6.0, 1.0), (1.0, 7.0), (1.0, 1.0)]:
        assert w.free[cell_at_xy(w, xy)], xy
    for xy in [(6.0, 6.0), (4.0, 5.0)]:
        assert not w.free[cell_at_xy(w, xy)], xy
    # row 0 is the top (largest y), as for map_server images: the arm is above the wide part
    assert cell_at_xy(w, (1.0, 7.0))[0] < cell_at_xy(w, (1.0, 1.0))[0]
    # room boxes are in the same frame
    boxes = {b["category"]: b["box"] for b in w.meta["room_boxes"]}  # type: ignore[union-attr]
    for cat, xy in [("kitchen", (6.0, 1.0)), ("hall", (1.0, 6.0))]:
        r0, c0, r1, c1 = boxes[cat]
        r, c = cell_at_xy(w, xy)
        assert r0 <= r < r1 and c0 <= c < c1, (cat, boxes[cat], (r, c))
    with pytest.raises(ValueError, match="outside"):
        cell_at_xy(w, (50.0, 1.0))


@pytest.mark.parametrize("rel", [*REAL_MAPS, "bwi_common/real_2/2_no_furniture.pgm"])
def test_every_real_map_loads_at_default_cell_size(rel: str) -> None:
    path = MAPS / rel
    if not path.is_file():
        pytest.skip(f"{path} is not present in this checkout")
    if path.suffix == ".pgm":  # the furniture-free variant shares 2.yaml's parameters
        text = (path.parent / "2.yaml").read_text(encoding="utf-8")
        assert "free_thresh" in text
        w = load_map(path, resolution=0.05)
    else:
        w = load_map(path)
    assert w.resolution == 0.4
    assert 20 <= max(w.shape) <= 300
    assert w.meta["free_cells"] > 200
    assert 0.0 <= w.meta["dropped_fraction"] < 0.5  # type: ignore[operator]
    assert w.reachable.sum() == w.meta["free_cells"]  # exactly one free region is kept
