"""Structured priors from files and heat-map entries: :mod:`comres.reasoning.prior_files`."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from comres.planners.base import TaskSpec
from comres.reasoning.prior import ground_prior, ground_task_prior
from comres.reasoning.prior_files import load_prior_regions, read_heatmap
from comres.world.cells import FREE, OCCUPIED

H, W = 40, 60
STARTS = [(20, 2)]


def corridor() -> np.ndarray:
    g = np.full((H, W), OCCUPIED, np.int8)
    g[18:23, :] = FREE
    return g


GT = corridor()


def test_heatmap_entry_holds_an_array_scaled_by_its_weight_and_combined_by_max() -> None:
    heat = np.zeros((H, W))
    heat[30:35, 40:50] = 4.0  # scaled to 1 by its maximum, then by the weight
    g = ground_prior(
        [{"heatmap": heat, "weight": 0.5, "name": "h"}, {"box": [0, 0, 5, 5], "weight": 0.8}],
        GT,
        STARTS,
    )
    assert g.source == "structured" and not g.warnings
    assert g.weights[32, 45] == pytest.approx(0.5) and g.weights[2, 2] == pytest.approx(0.8)
    assert g.weights[20, 30] == 0.0
    assert [r.name for r in g.regions] == ["h", "region 1"]
    assert g.regions[0].box == (30, 40, 35, 50)


def test_heatmap_image_is_resized_to_the_grid_and_opaque_alpha_changes_nothing(
    tmp_path: Path,
) -> None:
    img = np.zeros((H // 2, W // 2, 4), np.uint8)
    img[..., 3] = 255  # opaque everywhere: an alpha channel averaged in would flatten the map
    img[15:, 20:, :3] = 200  # bottom right quarter
    Image.fromarray(img, "RGBA").save(tmp_path / "heat.png")
    g = ground_prior([{"heatmap": str(tmp_path / "heat.png")}], GT, STARTS)
    assert g.weights.shape == (H, W) and not g.warnings
    assert g.weights[36, 50] == pytest.approx(1.0) and g.weights[5, 5] == 0.0


def test_heatmap_from_npy_file(tmp_path: Path) -> None:
    heat = np.zeros((H, W), np.float32)
    heat[:, 50:] = 1.0
    np.save(tmp_path / "h.npy", heat)
    g = ground_prior([{"heatmap": tmp_path / "h.npy"}], GT, STARTS)
    assert np.array_equal(g.weights, heat)


def test_a_missing_or_bad_heatmap_is_a_warning_and_the_rest_is_kept(tmp_path: Path) -> None:
    (tmp_path / "not.png").write_text("no image here")
    g = ground_prior(
        [
            {"heatmap": str(tmp_path / "missing.png"), "name": "gone"},
            {"heatmap": str(tmp_path / "not.png"), "name": "junk"},
            {"heatmap": np.full((H, W), np.nan), "name": "nan"},
            {"box": [0, 0, 5, 5]},
        ],
        GT,
        STARTS,
    )
    text = " ".join(g.warnings)
    assert "'gone'" in text and "does not exist" in text and "'junk'" in text
    assert "'nan'" in text and "NaN" in text
    assert g.source == "structured" and g.weights[2, 2] == 1.0 and g.weights[30, 30] == 0.0
    only_bad = ground_prior([{"heatmap": str(tmp_path / "missing.png")}], GT, STARTS)
    assert only_bad.source == "rejected" and (only_bad.weights == 1.0).all()


def test_read_heatmap_errors_name_the_file(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"missing\.png does not exist"):
        read_heatmap(tmp_path / "missing.png")
    (tmp_path / "bad.npy").write_text("x")
    with pytest.raises(ValueError, match=r"bad\.npy"):
        read_heatmap(tmp_path / "bad.npy")
    with pytest.raises(ValueError, match="not numeric"):
        read_heatmap([["a", "b"]])


def test_region_file_yaml_mapping_resolves_heatmaps_next_to_it(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    np.save(tmp_path / "sub" / "h.npy", np.r_[np.zeros((2, 4)), np.ones((2, 4))])  # bottom half
    (tmp_path / "sub" / "r.yaml").write_text(
        "regions:\n  - {name: far, heatmap: h.npy, weight: 0.7}\n  - {box: [0, 0, 5, 5]}\n"
    )
    regions = load_prior_regions(tmp_path / "sub" / "r.yaml")
    assert regions[0]["heatmap"] == str((tmp_path / "sub" / "h.npy").resolve())
    assert regions[1] == {"box": [0, 0, 5, 5]}
    g = ground_task_prior(TaskSpec(kind="search", prior_regions=regions), GT, STARTS)
    assert g.weights[30, 30] == pytest.approx(0.7) and g.weights[2, 2] == 1.0


def test_region_file_json_list(tmp_path: Path) -> None:
    (tmp_path / "r.json").write_text(json.dumps([{"polygon": [[0, 0], [0, 9], [9, 0]]}]))
    assert load_prior_regions(tmp_path / "r.json") == ({"polygon": [[0, 0], [0, 9], [9, 0]]},)


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("r.yaml", None, "does not exist"),
        ("r.txt", "[]", "must end in"),
        ("r.json", "{nope", "cannot parse"),
        ("r.yaml", "{colour: red}", "needs a 'regions' list"),
        ("r.yaml", "[]", "non-empty list"),
        ("r.yaml", "- 3\n", "entry 0: not a mapping"),
        ("r.yaml", "- {box: [1, 2, 3]}\n", "entry 0: box must be"),
        ("r.yaml", "- {box: [0, 0, 5, 5], wieght: 0.2}\n", r"unknown key\(s\) \['wieght'\]"),
        ("r.yaml", "- {box: [0, 0, 5, 5], weight: 3}\n", r"weight must be a number in \[0, 1\]"),
        ("r.yaml", "- {box: [0, 0, 5, 5], heatmap: h.png}\n", "exactly one of"),
        ("r.yaml", "- {polygon: [[0, 0], [1, 1]]}\n", "at least 3"),
        ("r.yaml", "- {text: '  '}\n", "non-empty string"),
        ("r.yaml", "- {heatmap: [[1, 2]]}\n", "must be a file path"),
        ("r.yaml", "- {heatmap: nosuch.png}\n", "nosuch.png does not exist"),
    ],
)
def test_region_file_errors_name_the_file(
    tmp_path: Path, name: str, text: str | None, message: str
) -> None:
    if text is not None:
        (tmp_path / name).write_text(text)
    with pytest.raises(ValueError, match=message) as err:
        load_prior_regions(tmp_path / name)
    assert name in str(err.value)


def test_the_shipped_example_grounds_on_the_small_building() -> None:
    from comres.world.generator import generate_building

    example = Path(__file__).parents[2] / "examples" / "priors" / "small_far_bottom.yaml"
    world = generate_building("small", 0)
    g = ground_task_prior(
        TaskSpec(kind="search", prior_regions=load_prior_regions(example)),
        world.ground_truth,
        [(30, 2)],
    )
    assert g.source == "structured" and not g.warnings
    assert g.weights[40, 55] == pytest.approx(1.0) and g.weights[40, 5] == 0.0
    assert g.weights[30, 55] == pytest.approx(0.5)  # the corridor's far end, weight 0.5


def heat_of(tmp_path: Path, img: Image.Image, name: str = "h.png") -> tuple[np.ndarray, list[str]]:
    img.save(tmp_path / name)
    g = ground_prior([{"heatmap": str(tmp_path / name)}], GT, STARTS)
    return g.weights, g.warnings


def test_alpha_multiplies_the_brightness(tmp_path: Path) -> None:
    img = np.zeros((H, W, 4), np.uint8)
    img[..., 0] = 255  # red everywhere: the heat is in the alpha channel
    img[30:35, 40:50, 3] = 255
    w, warn = heat_of(tmp_path, Image.fromarray(img, "RGBA"))
    assert w[32, 45] == pytest.approx(1.0) and w[5, 5] == 0.0
    assert any("in colour" in m for m in warn)


def test_a_colour_map_is_read_as_brightness_with_a_warning(tmp_path: Path) -> None:
    img = np.zeros((H, W, 3), np.uint8)
    img[..., 2] = 255  # blue background, a red peak: as brightness both are 85
    img[30:35, 40:50] = (255, 0, 0)
    _, warn = heat_of(tmp_path, Image.fromarray(img, "RGB"))
    assert any("in colour" in m and "grey" in m for m in warn)
    grey = np.zeros((H, W), np.uint8)
    grey[30:35, 40:50] = 255
    assert heat_of(tmp_path, Image.fromarray(grey, "L"), "g.png")[1] == []


def test_sixteen_bit_big_endian_images_keep_their_levels(tmp_path: Path) -> None:
    a = np.zeros((H, W))
    a[30:35, 40:50] = 60000
    a[0, 0] = 6000
    img = Image.frombytes("I;16B", (W, H), a.astype(">u2").tobytes())
    w, _ = heat_of(tmp_path, img, "h.tif")
    assert w[32, 45] == pytest.approx(1.0) and w[0, 0] == pytest.approx(0.1) and w[5, 5] == 0.0


def test_a_large_image_keeps_thin_strokes(tmp_path: Path) -> None:
    big = np.zeros((H * 10, W * 10), np.uint8)
    for r in range(50, 400, 50):
        big[r : r + 2, :] = 255  # 2-pixel strokes, a fifth of a grid cell
    w, warn = heat_of(tmp_path, Image.fromarray(big, "L"))
    assert not warn
    assert all(w[r // 10, 30] == pytest.approx(1.0) for r in range(50, 400, 50))
    assert w[2, 30] == 0.0


def test_a_stretched_or_flat_heat_map_is_said(tmp_path: Path) -> None:
    wide = np.zeros((H, 2 * W), np.uint8)
    wide[30:35, 80:100] = 255
    w, warn = heat_of(tmp_path, Image.fromarray(wide, "L"))
    assert w[32, 45] == pytest.approx(1.0) and any("stretched" in m for m in warn)
    g = ground_prior([{"heatmap": np.full((H, W), 0.3)}], GT, STARTS)
    assert g.source == "rejected" and any("same everywhere" in m for m in g.warnings)
