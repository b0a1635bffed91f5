"""Prior grounding: turn the Key Initial Information into a spatial weight map over the grid.

The paper says only that the natural-language prior "is converted into spatial guidance". comres
grounds it with a small deterministic parser (no model) into an ``(H, W)`` weight map in
``[0, 1]`` (1 = the target is likely here), named regions and a short guidance text for VLM
prompts. A prior that cannot be understood gives a warning and a uniform map: nothing is lost.

Conventions (stated the same way in the guidance text): positions are ``(row, col)``, row 0 is
the top row, rows grow downward; **north = top = low rows**, south = bottom = high rows, west =
left = low columns, east = right = high columns.

Layout. The corridor is the long free band through the robots' starts: its axis is read from the
known map (the free run across the start that is closed by walls on both sides is the corridor's
width) or, while the map is still unknown, from geometry (the corridor runs towards the farther
grid border). *Depth* is the distance along that axis from the starts, scaled to ``[0, 1]`` by
the farthest grid border (both directions count, so starts in the middle make both ends deep);
a *far end* is that of the region named, where a target can still be (``Layout.possible``).
Rooms are everything off the band; sides across the axis mean "beyond the band on that side"
(half of the band for the corridor itself), sides along the axis mean that half of the grid;
"left" and "right" *of the corridor* are the walker's hands going down it from the starts
where the corridor runs left-right (``Layout.hand_side``).

Grammar (case-insensitive, punctuation ignored; a leading subject such as "the red mug is" is
skipped)::

    prior   := and_grp (("or" | "nor" | "then" | "maybe" | "but more likely" | ",") and_grp)*
    and_grp := item (("and" | "but" | "," | "." | "except" | "but not") item)*
    item    := ["not" | "outside" | "away from" | "far from" | "everywhere but"] term+
             | ("avoid" | "skip" | "stay out of" | "neither") item (("and" | "or") item)*
    term    := side | depth | type | "near"/"at" the entrance
    side    := top | upper | north | above | bottom | lower | south | below | left | west | right
               | east | northeast | ...
    depth   := deep | far | far end | end of | middle | center | halfway | near the entrance
    type    := corridor | hallway | rooms | offices | corners | dead ends

Alternatives rank by their order ("then", "if not there", "before": one place later; the
ordering words are :mod:`comres.reasoning.prior_order`'s, and lists that say their own order,
"in order: X, Y" or "first X, second Y", :mod:`comres.reasoning.prior_sequence`'s), then by
how likely each says it is ("maybe" below a plain one, "probably" above:
:mod:`comres.reasoning.prior_ranking`); one rank lower weighs ``RANK_WEIGHT`` (0.5) of the one
above; "or" ranks alike.

Inside one "and" group, terms of the same kind list alternatives (the top **and** bottom rooms:
both sides) and terms of different kinds restrict each other (bottom rooms deep along the
corridor). A corridor named only as the frame of a depth or relative phrase ("deep in the
corridor", "rooms along the corridor") does not restrict the region when the group names another
type: "deep in the corridor and within the bottom rooms" is the bottom rooms far from the starts.
Two items of one group that each name a type are alternatives ("the corridor and the bottom
rooms"). "The corridor near the top rooms" is the stretch of corridor alongside those rooms. An
item after a comma that no "and" / "or" follows refines the ones before it: a depth there that
leaves nothing of theirs ("deep in the corridor, close to the start") rejects the prior. A
ruling-out verb, and a "not" that opens the prior before an "or", rule out every item
they list; a trailing "but not ..." after an "or" list is every alternative's
(docs/offline-reasoner.md, *Prior grounding*, has the whole list).

Structured form: a sequence of dicts ``{"box": [r0, c0, r1, c1]}`` (rows ``r0..r1-1``, cols
``c0..c1-1``), ``{"polygon": [[r, c], ...]}``, ``{"heatmap": array or image/.npy path}`` or
``{"text": "..."}``, each with optional ``"weight"`` in ``[0, 1]`` (default 1) and ``"name"``;
combined by maximum (files and the heat-map rules: :mod:`comres.reasoning.prior_files`). Or a
heat map alone, as an ndarray.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any, Literal, cast

import numpy as np

from comres.reasoning.prior_files import check_region_entry, heatmap_field, heatmap_weights
from comres.reasoning.prior_grammar import Item, parse_ranked_groups, resolve_item
from comres.reasoning.prior_layout import Layout, infer_layout, pool_field, positive_field
from comres.reasoning.prior_names import depth_clash, describe, group_name
from comres.reasoning.prior_ranking import says_where
from comres.reasoning.prior_spelling import respell
from comres.world.cells import Position

__all__ = [
    "PAPER_PRIOR",
    "GroundedPrior",
    "Layout",
    "PriorRegion",
    "ground_prior",
    "ground_task_prior",
    "is_ranked",
    "prior_alias",
]

#: The paper's example prior (Key Initial Information); ``"paper"`` names it on the command
#: line and in experiment files.
PAPER_PRIOR = "the object is likely located deep in the corridor and within the bottom rooms"


def prior_alias(text: str | None) -> str | None:
    """``text``, or the paper's sentence when ``text`` is the alias ``"paper"``."""
    return PAPER_PRIOR if text is not None and text.strip().lower() == "paper" else text


CONVENTION = (
    "(row, col) with row 0 at the top; north = top = low rows, south = bottom = high rows, "
    "west = left = low cols, east = right = high cols"
)


@dataclass(frozen=True, eq=False)
class PriorRegion:
    """One named part of a grounded prior.

    Attributes
    ----------
    name : str
    weight : float
        Peak weight of the part.
    mask : (H, W) ndarray of bool
        Cells where the part's weight is at least half its peak.
    box : (r0, c0, r1, c1) or None
        Bounding box of ``mask``, rows ``r0..r1-1``, cols ``c0..c1-1``; None when empty.
    excluded : bool
        A part the prior rules out ("not near the entrance"): ``mask`` is where the target is
        *unlikely*, and the likely regions already leave it out.
    """

    name: str
    weight: float
    mask: np.ndarray
    box: tuple[int, int, int, int] | None
    excluded: bool = False


@dataclass(frozen=True, eq=False)
class GroundedPrior:
    """A prior grounded on one grid.

    Attributes
    ----------
    weights : (H, W) ndarray of float32 in [0, 1]
        All ones when there is no prior or it could not be understood.
    regions : tuple of PriorRegion
    guidance_text : str
        Short text for a VLM prompt ("" when uniform).
    warnings : list of str
    source : {"none", "text", "structured", "heatmap", "rejected"}
    layout : Layout or None
    """

    weights: np.ndarray
    regions: tuple[PriorRegion, ...] = ()
    guidance_text: str = ""
    warnings: list[str] = field(default_factory=list)
    source: Literal["none", "text", "structured", "heatmap", "rejected"] = "none"
    layout: Layout | None = None

    @property
    def informative(self) -> bool:
        """Whether the weights are not uniform."""
        return bool(self.weights.min() < self.weights.max())


def _box(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return None
    return (int(rows.min()), int(cols.min()), int(rows.max()) + 1, int(cols.max()) + 1)


def _region(name: str, w: np.ndarray, excluded: bool = False) -> PriorRegion:
    peak = float(w.max()) if w.size else 0.0
    mask = w >= max(0.5 * peak, 1e-6)
    return PriorRegion(name=name, weight=peak, mask=mask, box=_box(mask), excluded=excluded)


def _uniform(
    shape: tuple[int, int], source: Any, warnings: list[str], lay: Layout | None
) -> GroundedPrior:
    return GroundedPrior(np.ones(shape, np.float32), (), "", warnings, source, lay)


@lru_cache(maxsize=256)
def _parsed(text: str) -> tuple[tuple[str, ...], tuple[tuple[Item, ...], ...], tuple[int, ...]]:
    """``text`` respelled and parsed: the notes of what was respelled, the "or" groups and
    their ranks. The same prior is grounded anew on every coordination step's map, so its
    words are read once (the items are shared: read them, never change them)."""
    read, notes = respell(text)
    groups, ranks = parse_ranked_groups(read)
    return tuple(notes), tuple(tuple(g) for g in groups), tuple(ranks)


def _ground_text(text: str, lay: Layout) -> tuple[np.ndarray | None, list[PriorRegion], list[str]]:
    notes, groups, ranks = _parsed(text)
    warnings = list(notes)  # ("read 'probly' as 'probably'")
    unknown: list[str] = []  # the words of the items that could not be grounded
    fields: list[np.ndarray] = []
    regions: list[PriorRegion] = []
    field_ranks: list[int] = []
    ruled_out: list[tuple[str, np.ndarray]] = []
    for group, rank in zip(groups, ranks, strict=True):
        pos_items: list[list[str]] = []
        # terms, the words the prior used, and the terms of what "except" spares of them
        negs: list[tuple[list[str], str, list[list[str]]]] = []
        names: list[str] = []
        ruled: list[str] = []  # the names of the group's negated items
        resolved: list[tuple[Item, list[str]]] = []  # the items understood, with their terms
        resolutions = [resolve_item(it) for it in group]  # (terms, problems) of each item
        understood = sum(not problems for _, problems in resolutions)
        for item, (terms, problems) in zip(group, resolutions, strict=True):
            if problems:
                what = ", ".join(dict.fromkeys(problems))
                # "or maybe not": a "not" of nothing
                cannot = (
                    "a part names no place"
                    if problems == ["no spatial term"]
                    else f"cannot ground {what!r}"
                )
                # a part with no place word at all beside an understood one ("Bottom rooms
                # first. Top rooms next. Thanks!") is no alternative's place: it is dropped,
                # as in a prior without alternatives
                aside = understood and not says_where(item.symbols)
                if len(groups) > 1 and not aside:
                    return (
                        None,
                        [],
                        [
                            f"prior not understood: {cannot} in an 'or' alternative, so no "
                            "region can be trusted"
                        ],
                    )
                if problems != ["no spatial term"]:
                    unknown.append(what)
                # (no "wider" or "narrower": a dropped "bottm rooms" may have been an alternative)
                warnings.append(f"{cannot}; that part is ignored")
                continue
            described = describe(terms)
            # "on the left of the corridor": the side on that hand, walking down it
            hands = {t: lay.hand_side(t[2:]) for t in terms if t.startswith("H:")}
            if None in hands.values():
                return (
                    None,
                    [],
                    [
                        f"prior not understood: the {next(iter(hands))[2:]} of the corridor is "
                        "not defined with the robots starting in its middle third (either way "
                        "is 'down the corridor'); name a side "
                        f"({' or '.join(lay.perpendicular_sides)}) instead; using uniform weights"
                    ],
                )
            terms = [f"S:{hands[t]}" if t in hands else t for t in terms]
            # "the west end of the hallway": the entrance's end or the far one
            terms = [x for t in terms for x in (lay.end_terms(t[2:]) if t[:2] == "E:" else (t,))]
            if item.spares and negs:  # "searched all the rooms except the top ones"
                out_terms, out_name, spared = negs[-1]
                negs[-1] = (out_terms, f"{out_name} except {described}", [*spared, terms])
                ruled[-1] += f" except {described}"
                continue
            (ruled if item.negated else names).append(described)
            if item.negated:
                negs.append((terms, described, []))
            else:
                pos_items.append(terms)
            resolved.append((item, terms))
        if not pos_items and not negs:
            continue
        clash = depth_clash(resolved, lay)
        if clash:
            return None, [], [f"prior not understood: {clash}; using uniform weights"]
        f = positive_field(pos_items, lay)
        typed = any(t.startswith("T:") for terms in pos_items for t in terms)
        for nt, described, spared in negs:
            # "the bottom rooms but not the last one", "..., but not deep in the corridor": a
            # depth of the region named (its corridor, if any, only the frame of the depth)
            if any("D:mid" in terms for terms in pos_items):
                # "the middle of the corridor, not so deep", "the rooms in the middle, not the
                # far ones": the middle is no deep place already, so its "not deep" is the far
                # end (deep would cut the middle's farther half)
                nt = ["D:far" if t == "D:deep" else t for t in nt]
            depths = [t for t in nt if t != "F:depth" or not typed]
            depth_only = all(t.startswith("D:") for t in depths)
            out = pool_field(depths, lay, f > 0) if depth_only else pool_field(nt, lay)
            for st in spared:  # (of the ruled-out region: "except the last one")
                out = out * (1.0 - pool_field(st, lay, out > 0))
            f = f * (1.0 - out)
            ruled_out.append((described, out))
        fields.append(f)
        regions.append(_region(group_name(names, ruled), f))
        field_ranks.append(rank)
    if len(set(field_ranks)) > 1:
        fields, regions = _rank_weights(fields, regions, field_ranks)
    if not fields:
        why = f"cannot ground {', '.join(map(repr, unknown))}" if unknown else "no spatial term"
        return None, [], [f"prior {text!r} not understood ({why}); using uniform weights"]
    weights = np.maximum.reduce(fields).astype(np.float32)
    if float(weights.max()) < 0.5:
        return None, [], [f"prior describes an empty region on this map: {text!r}; uniform"]
    # a ruled-out part is reported where the combined weights really leave it out (a "not"
    # of one alternative may be covered by another), once per name
    excluded: dict[str, PriorRegion] = {}
    for name, out in ruled_out:
        left_out = np.where(weights < 0.5, out, 0.0)
        if name not in excluded and float(left_out.max()) >= 0.5:
            excluded[name] = _region(name, left_out, excluded=True)
    # (an aside shared by every alternative is said once)
    return weights, regions + list(excluded.values()), list(dict.fromkeys(warnings))


#: The weight of an alternative ranked one below another ("the bottom rooms, then the top
#: rooms": the top rooms at 0.5); every rank below halves it again.
RANK_WEIGHT = 0.5


def _rank_weights(
    fields: list[np.ndarray], regions: list[PriorRegion], ranks: list[int]
) -> tuple[list[np.ndarray], list[PriorRegion]]:
    """Scale each alternative's field by ``RANK_WEIGHT ** k``, ``k`` its place among the ranks
    of the alternatives that name a region on this map (one that names none is dropped and
    holds no place); the regions come back most likely first."""
    keep = [i for i, f in enumerate(fields) if float(f.max()) >= 0.5]
    if not keep:  # an empty region on this map, said as such by the caller
        return fields, regions
    place = {r: k for k, r in enumerate(sorted({ranks[i] for i in keep}))}
    out_f, out_r = [], []
    for i in sorted(keep, key=lambda i: ranks[i]):
        f = (fields[i] * RANK_WEIGHT ** place[ranks[i]]).astype(np.float32)
        out_f.append(f)
        out_r.append(_region(regions[i].name, f))
    return out_f, out_r


def is_ranked(regions: Sequence[PriorRegion]) -> bool:
    """Whether the likely (not ruled-out, non-empty) regions weigh differently: a ranking
    ("the bottom rooms, then the top rooms") or weighted parts of a structured prior."""
    return len({r.weight for r in regions if not r.excluded and r.box is not None}) > 1


def _ground_structured(
    entries: Sequence[Mapping[str, Any]], lay: Layout
) -> tuple[np.ndarray | None, list[PriorRegion], list[str]]:
    from skimage.draw import polygon as draw_polygon

    h, w = lay.shape
    warnings: list[str] = []
    fields, regions = [], []
    for k, e in enumerate(entries):
        if not isinstance(e, Mapping):
            warnings.append(f"prior region {k} is not a mapping; skipped")
            continue
        name = str(e.get("name", f"region {k}"))
        try:
            check_region_entry(e)
        except ValueError as exc:
            warnings.append(f"prior region {name!r} malformed ({exc}); skipped")
            continue
        weight = float(e.get("weight", 1.0))
        f = np.zeros((h, w), np.float32)
        try:
            if "box" in e:
                r0, c0, r1, c1 = (int(v) for v in e["box"])
                f[max(r0, 0) : max(r1, 0), max(c0, 0) : max(c1, 0)] = weight
            elif "polygon" in e:
                pts = np.asarray(e["polygon"], dtype=float)
                rr, cc = draw_polygon(pts[:, 0], pts[:, 1], shape=(h, w))
                f[rr, cc] = weight
            elif "heatmap" in e:
                hw, hm_warn = heatmap_field(e["heatmap"], (h, w))
                warnings += [f"prior region {name!r}: {m}" for m in hm_warn]
                if hw is None:
                    continue
                f = (hw * weight).astype(np.float32)
            else:
                tw, text_regions, tw_warn = _ground_text(str(e["text"]), lay)
                warnings += [f"prior region {name!r}: {m}" for m in tw_warn]
                if tw is None:
                    continue
                f = (tw * weight).astype(np.float32)
                if is_ranked(text_regions) and f.any():  # a ranking: each place a region
                    fields.append(f)
                    regions += [
                        replace(r, name=f"{name}: {r.name}", weight=r.weight * weight)
                        for r in text_regions
                        if not r.excluded
                    ]
                    continue
        except (TypeError, ValueError) as exc:
            warnings.append(f"prior region {name!r} malformed ({exc}); skipped")
            continue
        if not f.any():
            why = "has weight 0" if weight == 0 else f"lies outside the {h}x{w} grid or is empty"
            warnings.append(f"prior region {name!r} {why}")
            continue
        fields.append(f)
        regions.append(_region(name, f))
    if not fields:
        return None, [], [*warnings, "no usable prior region; using uniform weights"]
    return np.maximum.reduce(fields).astype(np.float32), regions, warnings


def _guidance(lay: Layout, regions: Sequence[PriorRegion]) -> str:
    lines = [f"Grounded prior (coordinates {CONVENTION}): {lay.describe()}."]
    for reg in regions:
        if reg.box is None:
            continue
        r0, c0, r1, c1 = reg.box
        if reg.excluded:
            lines.append(
                f"Unlikely region '{reg.name}': rows {r0}-{r1 - 1}, cols {c0}-{c1 - 1} "
                "(ruled out by the prior; the likely regions leave it out)."
            )
        else:
            lines.append(
                f"Likely region '{reg.name}': rows {r0}-{r1 - 1}, cols {c0}-{c1 - 1} "
                f"(weight up to {reg.weight:.2f})."
            )
    if is_ranked(regions):
        lines.append(
            "Send robots to the unknown space of the likely regions first, the highest weight "
            "before the lower ones, then sweep outward."
        )
    else:
        lines.append(
            "Send robots to the unknown space of the likely region first, then sweep outward."
        )
    return "\n".join(lines)


def ground_prior(
    prior: str | Sequence[Mapping[str, Any]] | np.ndarray | None,
    grid: np.ndarray,
    start_positions: Sequence[Position],
    *,
    corridor_hint: Any = None,
) -> GroundedPrior:
    """Ground a prior on a (partially known) belief grid.

    Parameters
    ----------
    prior : str, sequence of dict, (h, w[, c]) ndarray or None
        Natural-language Key Initial Information, structured regions, or a heat map.
    grid : (H, W) ndarray of int8
        Belief map with ROS codes (the ground truth works too: it has no unknown cells).
    start_positions : sequence of (row, col)
        Where the robots started (the origin of "deep" and "near the entrance").
    corridor_hint : (row0, row1), or (axis, lo, hi) with axis "horizontal"/"vertical", or None
        A known corridor band (e.g. ``World.corridor_rows``) instead of inferring it.

    Returns
    -------
    GroundedPrior
        Uniform weights with a warning when the prior cannot be understood.
    """
    grid = np.asarray(grid)
    if grid.ndim != 2 or grid.size == 0:
        raise ValueError(f"grid must be a non-empty 2-D array, got shape {grid.shape}")
    shape = (int(grid.shape[0]), int(grid.shape[1]))
    starts = [(int(r), int(c)) for r, c in start_positions]
    lay = infer_layout(grid, starts, corridor_hint)
    warnings = list(lay.notes)
    if prior is None or (isinstance(prior, str) and not prior.strip()):
        return _uniform(shape, "none", [], lay)
    if isinstance(prior, np.ndarray):
        w, hw = heatmap_weights(prior, shape)
        warnings += hw
        if w is None:
            return _uniform(shape, "rejected", warnings, lay)
        regions = (_region("heat map", w),)
        return GroundedPrior(w, regions, _guidance(lay, regions), warnings, "heatmap", lay)
    if isinstance(prior, str):
        wt, regs, tw = _ground_text(prior, lay)
        source: Literal["text", "structured"] = "text"
    elif isinstance(prior, Sequence):
        wt, regs, tw = _ground_structured(cast(Sequence[Mapping[str, Any]], prior), lay)
        source = "structured"
    else:
        raise ValueError(
            f"prior must be a string, a sequence of region dicts, an ndarray or None, "
            f"got {type(prior).__name__}"
        )
    warnings += tw
    if wt is None:
        return _uniform(shape, "rejected", warnings, lay)
    weights = np.clip(wt, 0.0, 1.0).astype(np.float32)
    return GroundedPrior(weights, tuple(regs), _guidance(lay, regs), warnings, source, lay)


def ground_task_prior(
    task: Any, grid: np.ndarray, start_positions: Sequence[Position], *, corridor_hint: Any = None
) -> GroundedPrior:
    """Ground a :class:`~comres.planners.base.TaskSpec`'s prior (text and/or regions).

    Both forms together are one structured prior: the regions plus ``{"text": task.prior}``.
    """
    entries: list[Mapping[str, Any]] = list(getattr(task, "prior_regions", ()) or ())
    text = getattr(task, "prior", None)
    if entries:
        if text and text.strip():
            entries.append({"text": text, "name": "text prior"})
        return ground_prior(entries, grid, start_positions, corridor_hint=corridor_hint)
    return ground_prior(text, grid, start_positions, corridor_hint=corridor_hint)
