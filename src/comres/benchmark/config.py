"""Experiment files: what to run, declared in YAML or TOML and validated with pydantic.

An experiment names map groups (generated scales with seeds, map files, or a directory in the
paper authors' layout), the robot team, the tasks (with optional natural-language priors), the
planners with their options, the number of start configurations per map, repeats, seeds and
per-scale horizons. Example (YAML)::

    name: my-study
    layout: table1            # report layout: table1 | table2 | table3
    seed: 0
    maps:
      - scale: small
        generated: {count: 10, seed: 0}
      - scale: medium
        files: [maps/office.yaml]
        robots: 4
      - scale: large
        paper_dir: data/large_map        # generated_large_map_<i>.npy + csv files
    scenarios: {starts_per_map: 10, repeats: 1, start_mode: entrance}
    horizon: {small: 1000, medium: 1500, large: 2000}
    tasks:
      - kind: explore
      - kind: search
        prior: the object is likely located deep in the corridor and within the bottom rooms
        target_region: prior
    planners:
      - racer
      - name: comres-offline
        planner: comres
        options: {backend: offline}
        task_options: {search: {view: vision+skeleton+prior}}

Every validation error names the offending field (pydantic's location path).
"""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

__all__ = [
    "DEFAULT_HORIZON",
    "PRESENTATION_FIELDS",
    "ExperimentConfig",
    "GeneratedMaps",
    "MapGroup",
    "PaperDir",
    "PlannerEntry",
    "ScenarioSettings",
    "TaskEntry",
    "TeamSpec",
    "load_experiment",
    "parse_experiment",
]

#: Default step limit per scale (the paper's earlier LLM-MCoX version: 1000 / 1500 / 2000).
DEFAULT_HORIZON: dict[str, int] = {"small": 1000, "medium": 1500, "large": 2000}
#: Experiment fields that change how results are shown, not what is run: they do not enter
#: :meth:`ExperimentConfig.config_hash` (nor does the order of the planners).
PRESENTATION_FIELDS = ("description", "layout", "baseline")
#: Team size per scale, as in the paper (mirrors ``comres.world.generator.SCALE_ROBOTS``).
DEFAULT_ROBOTS: dict[str, int] = {"small": 2, "medium": 4, "large": 6}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class GeneratedMaps(_Strict):
    """Buildings from :func:`comres.world.generator.generate_building`.

    Map ``i`` uses seed ``seeds[i]`` when given, else ``seed + i`` for ``i < count``.
    """

    count: int = Field(10, ge=1, le=10_000)
    seed: int = Field(0, ge=0)
    seeds: list[int] | None = None
    preset: Literal["reference", "paper"] = "reference"

    def map_seeds(self) -> list[int]:
        """The seed of every map in this group."""
        if self.seeds is not None:
            return list(self.seeds)
        return [self.seed + i for i in range(self.count)]


class PaperDir(_Strict):
    """A directory in the authors' layout: ``generated_<scale>_map_<i>.npy`` (0 free, 1 wall),
    ``initial_pos.csv`` and ``interested_points.csv`` (header ``y,x`` = row, col).

    ``starts="reference"`` uses the fixed ``initial_pos.csv`` for every start configuration
    (then ``starts_per_map`` only changes headings); ``targets="reference"`` draws search
    targets from ``interested_points.csv``, keeping only observable ones.
    """

    path: str
    indices: list[int] | None = None
    starts: Literal["sampled", "reference"] = "sampled"
    targets: Literal["sampled", "reference"] = "sampled"


class MapGroup(_Strict):
    """One group of maps sharing a label (a table column), a team size and a horizon.

    Exactly one of ``generated``, ``files`` and ``paper_dir`` must be given. ``label`` names
    the column (default: ``scale``); groups sharing a column must share team size and
    horizon, so a team-size study on one building size gives each team its own label.
    """

    scale: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.+-]+$")
    label: str | None = Field(None, min_length=1, pattern=r"^[A-Za-z0-9_.+-]+$")
    generated: GeneratedMaps | None = None
    files: list[str] | None = None
    paper_dir: PaperDir | str | None = None
    robots: int | None = Field(None, ge=1, le=64)
    horizon: int | None = Field(None, ge=1, le=1_000_000)
    cell_size: float | None = Field(None, gt=0)

    @model_validator(mode="after")
    def _one_source(self) -> MapGroup:
        given = [k for k in ("generated", "files", "paper_dir") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                "a map group needs exactly one of 'generated', 'files' or 'paper_dir'"
                + (f", got {', '.join(given)}" if given else "")
            )
        if self.generated is not None and self.scale not in DEFAULT_ROBOTS:
            raise ValueError(
                f"generated maps need scale small, medium or large, got {self.scale!r}"
            )
        if self.files is not None and not self.files:
            raise ValueError("'files' must list at least one map file")
        if self.robots is None and self.scale not in DEFAULT_ROBOTS:
            raise ValueError(f"scale {self.scale!r} has no default team size: set 'robots'")
        return self

    def paper(self) -> PaperDir | None:
        """``paper_dir`` as a :class:`PaperDir` (a bare string is its path)."""
        if isinstance(self.paper_dir, str):
            return PaperDir(path=self.paper_dir)
        return self.paper_dir

    @property
    def column(self) -> str:
        """The group's label in tables and map ids: ``label``, else ``scale``."""
        return self.label or self.scale

    def n_robots(self) -> int:
        """Team size (explicit, else the paper's 2 / 4 / 6)."""
        return self.robots if self.robots is not None else DEFAULT_ROBOTS[self.scale]


class TeamSpec(_Strict):
    """Robot parameters shared by the team (see :class:`comres.planners.base.RobotSpec`)."""

    sensor_range: float = Field(10.0, ge=1)
    fov: float = Field(math.pi / 3, gt=0, le=2 * math.pi)
    v_max: int = Field(1, ge=1)
    d_safe: float = Field(1.0, ge=0)


class TaskEntry(_Strict):
    """One task. ``target_region="prior"`` draws search targets from the prior's region.

    ``prior_regions`` is the structured prior (``box``, ``polygon``, ``heatmap`` file or
    ``text`` entries, see :mod:`comres.reasoning.prior_files`); a relative heat-map path is
    resolved against the experiment file's directory.
    """

    kind: Literal["explore", "search"]
    coverage_threshold: float = Field(0.95, gt=0, le=1)
    prior: str | None = None
    prior_regions: list[dict[str, Any]] = Field(default_factory=list)
    target_region: Literal["prior", "anywhere"] = "anywhere"
    coverage: Literal["paper", "reference"] = "paper"

    @field_validator("prior")
    @classmethod
    def _paper_names_the_papers_prior(cls, v: str | None) -> str | None:
        from comres.reasoning.prior import prior_alias

        return prior_alias(v)

    @field_validator("prior_regions")
    @classmethod
    def _regions_are_well_formed(cls, v: list[dict[str, Any]]) -> list[dict[str, Any]]:
        from comres.reasoning.prior_files import check_region_entry

        for k, e in enumerate(v):
            try:
                check_region_entry(e, files_only=True)
            except ValueError as exc:
                raise ValueError(f"entry {k}: {exc}") from None
        return v

    @model_validator(mode="after")
    def _region_needs_prior(self) -> TaskEntry:
        if self.target_region == "prior" and not (self.prior or self.prior_regions):
            raise ValueError("target_region 'prior' needs a 'prior' text or 'prior_regions'")
        if self.kind == "explore" and self.target_region == "prior":
            raise ValueError("target_region applies to search tasks only")
        return self


class PlannerEntry(_Strict):
    """A planner under a label. ``task_options`` override ``options`` per task kind."""

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.+\-\[\]]+$")
    planner: str | None = None
    options: dict[str, Any] = Field(default_factory=dict)
    task_options: dict[Literal["explore", "search"], dict[str, Any]] = Field(default_factory=dict)
    tasks: list[Literal["explore", "search"]] | None = None

    @property
    def registry_name(self) -> str:
        """The name passed to :func:`comres.planners.registry.make_planner`."""
        return self.planner or self.name

    def options_for(self, task: str) -> dict[str, Any]:
        """Options for one task kind."""
        out = dict(self.options)
        out.update(self.task_options.get(task, {}))  # type: ignore[call-overload]
        return out


class ScenarioSettings(_Strict):
    """How start configurations are drawn (see :mod:`comres.benchmark.scenarios`)."""

    starts_per_map: int = Field(10, ge=1, le=10_000)
    repeats: int = Field(1, ge=1, le=10_000)
    start_mode: Literal["entrance", "spread"] = "entrance"
    entrance_radius: int = Field(4, ge=0)
    #: Euclidean cells a target keeps from every start; None = sensor range + 1 (never seen at
    #: spawn).
    min_target_distance: float | None = Field(None, ge=0)


class ExperimentConfig(_Strict):
    """A whole experiment. ``layout`` picks the report's table layout."""

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.+-]+$")
    layout: Literal["table1", "table2", "table3"] = "table1"
    description: str = ""
    seed: int = Field(0, ge=0)
    t_h: int = Field(50, ge=1)
    c_max: int = Field(10, ge=1)
    #: The reference's extra A* costs near other robots (EpisodeConfig.soft_penalties).
    soft_penalties: bool = True
    maps: list[MapGroup] = Field(min_length=1)
    #: One spec for every robot, or a list (a heterogeneous team; its length is the team size).
    team: TeamSpec | list[TeamSpec] = Field(default_factory=lambda: TeamSpec.model_validate({}))
    scenarios: ScenarioSettings = Field(default_factory=lambda: ScenarioSettings.model_validate({}))
    tasks: list[TaskEntry] = Field(min_length=1)
    planners: list[PlannerEntry | str] | Literal["all"] = Field(min_length=1)
    horizon: dict[str, int] = Field(default_factory=dict)
    baseline: str | None = None
    skip_missing_planners: bool = False

    @field_validator("planners")
    @classmethod
    def _entries(cls, v: Any) -> Any:
        if v == "all":
            return v
        entries = [PlannerEntry(name=e) if isinstance(e, str) else e for e in v]
        names = [e.name for e in entries]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"planner labels must be unique, repeated: {', '.join(dup)}")
        return entries

    @field_validator("horizon")
    @classmethod
    def _horizon_positive(cls, v: dict[str, int]) -> dict[str, int]:
        bad = [k for k, h in v.items() if h < 1]
        if bad:
            raise ValueError(f"horizon must be >= 1 steps for {', '.join(bad)}")
        return v

    @field_validator("team")
    @classmethod
    def _team_nonempty(cls, v: Any) -> Any:
        if isinstance(v, list) and not v:
            raise ValueError("a team list needs at least one robot spec")
        return v

    @model_validator(mode="after")
    def _unique(self) -> ExperimentConfig:
        kinds = [t.kind for t in self.tasks]
        if len(set(kinds)) != len(kinds):
            raise ValueError("each task kind may appear once per experiment")
        seen: dict[str, tuple[int, int, int]] = {}
        for k, g in enumerate(self.maps):
            team = len(self.team) if isinstance(self.team, list) else g.n_robots()
            j, n, h = seen.setdefault(g.column, (k, team, self.horizon_for(g)))
            if (n, h) != (team, self.horizon_for(g)):
                raise ValueError(
                    f"maps.{j} and maps.{k} share the column {g.column!r} but not the team size "
                    f"and horizon ({n} robots, {h} steps against {team}, {self.horizon_for(g)}):"
                    " their episodes would be averaged together; give one a 'label'"
                )
        return self

    def planner_entries(self) -> list[PlannerEntry]:
        """Planner entries, with ``"all"`` expanded to every registered planner."""
        if self.planners == "all":
            from comres.planners.registry import available_planners

            return [PlannerEntry(name=n) for n in available_planners()]
        return [e if isinstance(e, PlannerEntry) else PlannerEntry(name=e) for e in self.planners]

    def team_specs(self, n: int) -> list[TeamSpec]:
        """Specs of an ``n``-robot team (a heterogeneous list must have length ``n``)."""
        if isinstance(self.team, list):
            if len(self.team) != n:
                raise ValueError(f"team lists {len(self.team)} robot specs but the maps need {n}")
            return list(self.team)
        return [self.team] * n

    @property
    def max_sensor_range(self) -> float:
        """Largest sensor range of the team (cells)."""
        team = self.team if isinstance(self.team, list) else [self.team]
        return max(t.sensor_range for t in team)

    @property
    def max_d_safe(self) -> float:
        """Largest safety distance of the team (cells)."""
        team = self.team if isinstance(self.team, list) else [self.team]
        return max(t.d_safe for t in team)

    def horizon_for(self, group: MapGroup) -> int:
        """Step limit for a map group: its own, else the experiment's per scale, else default."""
        if group.horizon is not None:
            return group.horizon
        if group.column in self.horizon:
            return self.horizon[group.column]
        if group.scale in self.horizon:
            return self.horizon[group.scale]
        return DEFAULT_HORIZON.get(group.scale, 1000)

    def config_hash(self) -> str:
        """SHA-256 (first 16 hex) of the canonical JSON form: identifies what was run.

        Map files, paper directories and heat-map files enter by name and content, not by
        path, so an experiment folder moved (or checked out elsewhere) with its maps still
        resumes, and a map file changed in place does not. What only changes how the results
        are shown (:data:`PRESENTATION_FIELDS` and the order of the planners) does not enter:
        editing it keeps ``--resume`` working.
        """
        from comres.benchmark.identity import canonical_config, digest

        data = canonical_config(self.model_dump(mode="json"))
        for key in PRESENTATION_FIELDS:
            data.pop(key, None)
        if isinstance(data["planners"], list):
            data["planners"] = sorted(data["planners"], key=lambda e: json.dumps(e))
        return digest(data)

    def legacy_config_hash(self) -> str:
        """The hash as written before 2026-12-16, presentation fields and planner order
        included: a database registered with it still resumes."""
        from comres.benchmark.identity import canonical_config, digest

        return digest(canonical_config(self.model_dump(mode="json")))

    def with_planners(self, names: list[str]) -> ExperimentConfig:
        """A copy keeping only the planner labels in ``names`` (in the experiment's order)."""
        entries = self.planner_entries()
        known = {e.name for e in entries} | {e.registry_name for e in entries}
        missing = [n for n in names if n not in known]
        if missing:
            raise ValueError(
                f"--planners names {', '.join(missing)} not in experiment {self.name!r} "
                f"(it has {', '.join(e.name for e in entries)})"
            )
        keep = [e for e in entries if e.name in names or e.registry_name in names]
        return self.model_copy(update={"planners": keep})


def _format_error(exc: ValidationError, source: str) -> str:
    parts = []
    for err in exc.errors():
        loc = ".".join(str(x) for x in err["loc"]) or "(top level)"
        parts.append(f"{loc}: {err['msg']}")
    return f"invalid experiment {source}: " + "; ".join(parts)


def parse_experiment(data: Any, *, source: str = "config") -> ExperimentConfig:
    """Validate a mapping; raises ``ValueError`` naming every bad field."""
    if not isinstance(data, dict):
        raise ValueError(f"invalid experiment {source}: expected a mapping at the top level")
    try:
        return ExperimentConfig.model_validate(data)
    except ValidationError as exc:
        raise ValueError(_format_error(exc, source)) from None


def load_experiment(path: str | Path) -> ExperimentConfig:
    """Read a ``.yaml``/``.yml`` or ``.toml`` experiment file.

    Relative map paths are resolved against the file's directory.
    """
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"experiment file {p} does not exist")
    text = p.read_text(encoding="utf-8")
    suffix = p.suffix.lower()
    try:
        if suffix in (".yaml", ".yml"):
            data = yaml.safe_load(text)
        elif suffix == ".toml":
            data = tomllib.loads(text)
        else:
            raise ValueError(f"experiment file {p} must end in .yaml, .yml or .toml")
    except yaml.YAMLError as exc:
        from comres.reasoning.prior_files import yaml_problem

        raise ValueError(f"cannot parse {p}: {yaml_problem(exc)}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"cannot parse {p}: {exc}") from None
    cfg = parse_experiment(data, source=str(p))
    return _resolve_paths(cfg, p.parent)


def _resolve_paths(cfg: ExperimentConfig, base: Path) -> ExperimentConfig:
    groups = []
    for g in cfg.maps:
        upd: dict[str, Any] = {}
        if g.files is not None:
            upd["files"] = [str(_abs(f, base)) for f in g.files]
        pd = g.paper()
        if pd is not None:
            upd["paper_dir"] = pd.model_copy(update={"path": str(_abs(pd.path, base))})
        groups.append(g.model_copy(update=upd))
    from comres.reasoning.prior_files import read_heatmap

    tasks = []
    for k, t in enumerate(cfg.tasks):
        regions = [
            {**e, "heatmap": str(_abs(e["heatmap"], base))} if "heatmap" in e else e
            for e in t.prior_regions
        ]
        for j, e in enumerate(regions):
            if "heatmap" in e:  # a heat map that cannot be read is an error now, not a prior lost
                try:
                    read_heatmap(e["heatmap"])
                except ValueError as exc:
                    raise ValueError(f"tasks.{k}.prior_regions.{j}: {exc}") from None
        tasks.append(t.model_copy(update={"prior_regions": regions}))
    planners = (
        cfg.planners
        if isinstance(cfg.planners, str)
        else [_resolve_cassettes(e, base) for e in cfg.planners]
    )
    return cfg.model_copy(update={"maps": groups, "tasks": tasks, "planners": planners})


def _resolve_cassettes(entry: Any, base: Path) -> Any:
    """A planner entry whose ``cassette`` options are resolved against ``base``."""
    if not isinstance(entry, PlannerEntry):
        return entry

    def fix(opts: dict[str, Any]) -> dict[str, Any]:
        if isinstance(opts.get("cassette"), str):
            return {**opts, "cassette": str(_abs(opts["cassette"], base))}
        return opts

    return entry.model_copy(
        update={
            "options": fix(entry.options),
            "task_options": {k: fix(v) for k, v in entry.task_options.items()},
        }
    )


def _abs(path: str, base: Path) -> Path:
    p = Path(path).expanduser()
    return p if p.is_absolute() else (base / p).resolve()
