"""Raster replay frames of a recorded episode and the GIF / MP4 writers.

Unknown is white, known free light grey, known walls black (the paper's palette); unseen
ground-truth walls faint blue-grey; frontiers blue, skeleton yellow; robots, their paths and
their plan waypoints in robot colours; a search target as a green ring. Cells are
``(row, col)``, row 0 at the top: the centre of cell ``(r, c)`` is pixel
``(r * scale + scale // 2, c * scale + scale // 2)``.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from comres.world.cells import FREE, OCCUPIED, UNKNOWN

if TYPE_CHECKING:
    from comres.viz.replay import EpisodeRecorder

__all__ = ["ROBOT_COLOURS", "mp4_available", "render_frame", "write_gif", "write_mp4"]

#: Robot colours (RGB), cycled for larger teams.
ROBOT_COLOURS = (
    (220, 40, 40),
    (40, 110, 230),
    (30, 160, 60),
    (230, 140, 20),
    (150, 60, 200),
    (20, 170, 170),
    (200, 60, 140),
    (120, 120, 20),
)
_PALETTE = (
    (255, 255, 255),
    (222, 226, 240),
    (190, 190, 190),
    (0, 0, 0),
    (240, 200, 0),
    (40, 90, 255),
    (0, 170, 0),
    (255, 190, 130),
    (255, 150, 60),
    *ROBOT_COLOURS,
)


# ----------------------------------------------------------------------------------------
def _cell_scale(shape: tuple[int, int], target_px: int = 640) -> int:
    return int(max(1, min(12, target_px // max(shape))))


def render_frame(
    rec: EpisodeRecorder,
    frame: int,
    *,
    scale: int | None = None,
    layers: Iterable[str] = ("ground_truth", "known", "frontiers", "skeleton", "paths", "plans"),
) -> np.ndarray:
    """Draw one frame as an ``(H*scale, W*scale, 3)`` uint8 RGB image.

    Unknown is white, known free light grey, known walls black (the paper's palette); the
    ground truth's unseen walls show faintly; frontiers blue, skeleton yellow, robot paths and
    positions in robot colours, the current plan's waypoints as rings joined to their robot,
    and a search target as a green ring.
    """
    from PIL import Image, ImageDraw

    from comres.perception.frontiers import frontier_mask

    if rec.ground_truth is None:
        raise ValueError("the recorder holds no episode (on_start was never called)")
    lay = set(layers)
    gt = rec.ground_truth
    h, w = gt.shape
    s = scale or _cell_scale((h, w))
    known = rec.known_map(frame) if "known" in lay else np.full_like(gt, UNKNOWN)
    img = np.full((h, w, 3), 255, np.uint8)
    if "ground_truth" in lay:
        img[gt == OCCUPIED] = (222, 226, 240)
    if rec.prior_weights is not None and "prior" in lay:
        wgt = rec.prior_weights.astype(np.float32) / 255.0
        img = img * (1 - 0.35 * wgt[..., None]) + np.array([255, 120, 0]) * 0.35 * wgt[..., None]
        img = img.astype(np.uint8)
    img[known == FREE] = (190, 190, 190)
    img[known == OCCUPIED] = (0, 0, 0)
    plan = rec.plan_at(frame)
    if "skeleton" in lay and plan is not None and plan.skeleton.size:
        img.reshape(-1, 3)[plan.skeleton] = (240, 200, 0)
    if "frontiers" in lay:
        img[frontier_mask(known)] = (40, 90, 255)
    pil = Image.fromarray(img).resize((w * s, h * s), Image.Resampling.NEAREST)
    draw = ImageDraw.Draw(pil)
    pos = rec.positions_array()
    frame = int(np.clip(frame, 0, len(pos) - 1))

    def centre(rc: Sequence[int]) -> tuple[float, float]:
        return ((rc[1] + 0.5) * s, (rc[0] + 0.5) * s)

    n = pos.shape[1]
    if "paths" in lay and frame > 0:
        for i in range(n):
            pts = [centre(p) for p in pos[: frame + 1, i]]
            draw.line(pts, fill=ROBOT_COLOURS[i % len(ROBOT_COLOURS)], width=max(1, s // 3))
    if "plans" in lay and plan is not None:
        for rid, wps in plan.waypoints.items():
            if not (0 <= rid < n) or not wps:
                continue
            col = ROBOT_COLOURS[rid % len(ROBOT_COLOURS)]
            pts = [centre(pos[frame, rid]), *(centre(p) for p in wps)]
            draw.line(pts, fill=col, width=1)
            for p in wps:
                x, y = centre(p)
                draw.ellipse((x - s, y - s, x + s, y + s), outline=col, width=max(1, s // 4))
    if rec.target is not None:
        x, y = centre(rec.target)
        draw.ellipse((x - 1.5 * s, y - 1.5 * s, x + 1.5 * s, y + 1.5 * s), outline=(0, 170, 0))
    for i in range(n):
        x, y = centre(pos[frame, i])
        r = max(2.0, 0.8 * s)
        col = ROBOT_COLOURS[i % len(ROBOT_COLOURS)]
        draw.ellipse((x - r, y - r, x + r, y + r), fill=col, outline=(0, 0, 0))
    return np.asarray(pil)


def _frame_indices(rec: EpisodeRecorder, max_frames: int) -> list[int]:
    n = rec.n_frames
    if n == 0:
        raise ValueError("the recorder holds no frames")
    if max_frames < 1:
        raise ValueError(f"max_frames must be >= 1, got {max_frames}")
    if n <= max_frames:
        return list(range(n))
    idx = np.unique(np.linspace(0, n - 1, max_frames).round().astype(int))
    return [int(i) for i in idx]


def write_gif(
    rec: EpisodeRecorder,
    path: str | Path,
    *,
    max_frames: int = 200,
    fps: float = 10.0,
    scale: int | None = None,
) -> Path:
    """Write an animated GIF (at most ``max_frames`` evenly spaced frames, last frame kept).

    Frames are mapped onto the fixed replay palette without dithering (Pillow), which is an
    order of magnitude faster than adaptive quantisation and keeps colours stable.
    """
    from PIL import Image

    if not fps > 0:
        raise ValueError(f"fps must be > 0, got {fps}")
    p = Path(path)
    flat = [v for c in _PALETTE for v in c]
    pal = Image.new("P", (1, 1))
    pal.putpalette(flat + [0] * (768 - len(flat)))
    frames = [
        Image.fromarray(render_frame(rec, k, scale=scale)).quantize(
            palette=pal, dither=Image.Dither.NONE
        )
        for k in _frame_indices(rec, max_frames)
    ]
    frames[0].save(
        p,
        format="GIF",
        save_all=True,
        append_images=frames[1:],
        duration=max(20, int(1000 / fps)),
        loop=0,
        optimize=False,
    )
    return p


def mp4_available() -> bool:
    """Whether imageio can write MP4 here (needs ``imageio-ffmpeg`` or ``av``)."""
    return any(importlib.util.find_spec(m) is not None for m in ("imageio_ffmpeg", "av"))


def write_mp4(
    rec: EpisodeRecorder,
    path: str | Path,
    *,
    max_frames: int = 600,
    fps: float = 15.0,
    scale: int | None = None,
) -> Path:
    """Write an MP4 video; raises ``ValueError`` with an install hint when no plugin exists."""
    if not mp4_available():
        raise ValueError(
            "MP4 output needs an ffmpeg plugin for imageio: pip install imageio-ffmpeg "
            "(or av); the GIF and HTML replays need nothing extra"
        )
    import imageio.v3 as iio

    p = Path(path)
    frames = []
    for k in _frame_indices(rec, max_frames):
        f = render_frame(rec, k, scale=scale)
        # pad to multiples of 16 (white) so encoders need not resize the frames
        ph, pw = -f.shape[0] % 16, -f.shape[1] % 16
        frames.append(np.pad(f, ((0, ph), (0, pw), (0, 0)), constant_values=255))
    plugin = "pyav" if importlib.util.find_spec("av") is not None else "FFMPEG"
    if plugin == "pyav":
        iio.imwrite(p, np.stack(frames), plugin="pyav", codec="libx264", fps=fps)
    else:
        iio.imwrite(p, np.stack(frames), plugin="FFMPEG", fps=fps)
    return p
