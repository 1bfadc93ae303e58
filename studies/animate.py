"""``oceansph animate FOLDER``: a run folder's snapshots as a movie (or one frame as a PNG).

Matplotlib draws each snapshot: walls grey, moving solids dark grey with each solid group
(piston, structure, floating body) outlined by the convex hull of its particles, the fluid
coloured by one field on a colour scale fixed over all frames (the 1st and 99th percentiles
of the fluid's values over the run), the time on each frame, equal aspect.  The movie is an
MP4 through ffmpeg where ffmpeg is on PATH and the file ends in .mp4, else a GIF (Pillow).
"""
from __future__ import annotations

import itertools
import shutil
import sys
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from scipy.spatial import ConvexHull, QhullError  # noqa: E402

from coupling.output import iter_snapshots  # noqa: E402
from fluid.particles import KIND_BUFFER, KIND_FLUID, KIND_MOVING, KIND_WALL, PHASE_AIR, PHASE_WATER  # noqa: E402

FIELDS = {"p": "p (Pa)", "rho": "rho (kg/m^3)", "speed": "|u| (m/s)", "kind": "kind", "phase": "phase"}
CATEGORIES = {  # field -> (codes, names, colours) of a categorical field
    "kind": ((KIND_FLUID, KIND_BUFFER), ("fluid", "open-boundary buffer"), ("tab:blue", "tab:orange")),
    "phase": ((PHASE_WATER, PHASE_AIR), ("water", "air"), ("tab:blue", "lightskyblue")),
}
WALL_GREY, MOVING_GREY = "0.65", "0.35"
SAMPLE = 20000  # values per frame that enter the colour scale's percentiles
READ = ("pos", "kind", "group")


def field_values(snap: dict, field: str) -> np.ndarray:
    """The values of ``field`` (p Pa, rho kg/m^3, speed m/s, kind or phase codes) of every particle."""
    if field == "speed":
        return np.hypot(snap["vel"][:, 0], snap["vel"][:, 1])
    return snap[field]


def _source(field: str) -> str:
    return "vel" if field == "speed" else field


def _is_fluid(kind: np.ndarray) -> np.ndarray:
    return (kind == KIND_FLUID) | (kind == KIND_BUFFER)


def scan(folder: Path, field: str) -> tuple[tuple[float, float], float]:
    """Over every snapshot: the 1st and 99th percentiles of the fluid's ``field`` (from at most
    SAMPLE values per snapshot), so that one splash or a wall spike does not set the colour
    scale; and the highest z (m) the fluid reaches, which bounds the view."""
    samples, top = [], -np.inf
    for snap in iter_snapshots(folder, ("pos", "kind", _source(field))):
        fluid = _is_fluid(snap["kind"])
        v = field_values(snap, field)[fluid]
        samples.append(v[:: max(1, v.size // SAMPLE)])
        if fluid.any():
            top = max(top, float(snap["pos"][fluid, 1].max()))
    pooled = np.concatenate(samples) if samples else np.zeros(0)
    lo, hi = np.percentile(pooled, [1.0, 99.0]) if pooled.size else (0.0, 1.0)
    return (float(lo), float(hi if hi > lo else lo + 1.0)), top


def _snapshot_count(folder: Path) -> int:
    with h5py.File(Path(folder) / "run.h5", "r", locking=False) as f:
        return len(f["snapshots"])


def _spacing(folder: Path) -> float | None:
    with h5py.File(Path(folder) / "run.h5", "r", locking=False) as f:
        dx = f.attrs.get("dx")
    return float(dx) if dx is not None else None


class Frames:
    """A figure that draws one snapshot at a time: ``draw(snap)`` updates it in place."""

    def __init__(self, first: dict, field: str, vmin: float, vmax: float, dx: float | None, title: str,
                 fluid_top: float, zmax: float | None = None) -> None:
        pos = first["pos"]
        lo, hi = pos[:, :2].min(axis=0), pos[:, :2].max(axis=0)
        hi[1] = zmax if zmax is not None else min(hi[1], fluid_top + 0.05 * (fluid_top - lo[1]))
        pad = 0.02 * max(hi - lo)
        self.xlim, self.zlim = (lo[0] - pad, hi[0] + pad), (lo[1] - pad, hi[1] + pad)
        span_x, span_z = self.xlim[1] - self.xlim[0], self.zlim[1] - self.zlim[0]
        wide = span_z < span_x / 3  # a long tank: wider figure, colour bar below
        width = 12.0 if wide else 10.0
        height = (0.9 if wide else 0.78) * width * span_z / span_x + (1.9 if wide else 1.1)
        self.fig, self.ax = plt.subplots(figsize=(width, height), dpi=100)
        bar_options = {"location": "bottom", "shrink": 0.5, "aspect": 40, "pad": 0.25} if wide else {"shrink": 0.8}
        ax = self.ax
        ax.set_xlim(*self.xlim)
        ax.set_ylim(*self.zlim)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(title, fontsize=10, loc="left")
        empty = np.zeros((0, 2))
        size = 1.0  # set below, once the axes' size is known
        self.walls = ax.scatter(empty[:, 0], empty[:, 1], s=size, c=WALL_GREY, marker="s", linewidths=0, snap=False)
        self.moving = ax.scatter(empty[:, 0], empty[:, 1], s=size, c=MOVING_GREY, marker="s", linewidths=0, snap=False)
        if field in CATEGORIES:
            codes, names, colours = CATEGORIES[field]
            cmap = ListedColormap(list(colours))
            bounds = np.arange(len(codes) + 1) - 0.5
            self.fluid = ax.scatter(empty[:, 0], empty[:, 1], s=size, c=np.zeros(0), cmap=cmap,
                                    norm=BoundaryNorm(bounds, cmap.N), linewidths=0)
            self._codes = np.asarray(codes)
            bar = self.fig.colorbar(self.fluid, ax=ax, ticks=np.arange(len(codes)), **bar_options)
            bar.set_ticklabels(names)
        else:
            self.fluid = ax.scatter(empty[:, 0], empty[:, 1], s=size, c=np.zeros(0), cmap="viridis",
                                    vmin=vmin, vmax=vmax, linewidths=0)
            self._codes = None
            self.fig.colorbar(self.fluid, ax=ax, label=FIELDS[field], **bar_options)
        self.outlines: list = []
        self.field = field
        self.fig.tight_layout()
        self.fig.canvas.draw()  # applies the equal aspect: the axes' width in points is now final
        step = dx if dx is not None else np.sqrt(span_x * span_z / max(pos.shape[0], 1))
        points_per_m = ax.get_window_extent().width * 72.0 / self.fig.dpi / span_x
        for sc, fill in ((self.walls, 1.2), (self.moving, 1.2), (self.fluid, 0.9)):  # solids overlap: solid grey
            sc.set_sizes([(fill * points_per_m * step) ** 2])  # marker area (pt^2)

    def draw(self, snap: dict) -> None:
        pos, kind, group = snap["pos"][:, :2], snap["kind"], snap["group"]
        fluid = _is_fluid(kind)
        values = field_values(snap, self.field)[fluid]
        if self._codes is not None:  # categorical: colour index of each code
            values = np.searchsorted(self._codes, values)
        self.walls.set_offsets(pos[kind == KIND_WALL])
        self.moving.set_offsets(pos[kind == KIND_MOVING])
        self.fluid.set_offsets(pos[fluid])
        self.fluid.set_array(values)
        for line in self.outlines:
            line.remove()
        self.outlines = [self.ax.plot(*outline.T, color="k", lw=1.2)[0] for outline in group_outlines(pos, group)]
        self.ax.set_title(f"t = {snap['time']:.3f} s", fontsize=10, loc="right")


def group_outlines(pos: np.ndarray, group: np.ndarray) -> list[np.ndarray]:
    """A closed outline (m, (k, 2)) around the particles of each solid group: their convex hull,
    or the segment between their extremes where they lie on a line."""
    out = []
    for g in np.unique(group[group >= 0]):
        pts = pos[group == g]
        try:
            hull = ConvexHull(pts)
            ring = pts[hull.vertices]
        except (QhullError, ValueError):  # fewer than 3 points, or all on one line
            along = pts[:, int(np.argmax(np.ptp(pts, axis=0)))]
            ring = pts[[np.argmin(along), np.argmax(along)]]
        out.append(np.vstack([ring, ring[:1]]))
    return out


def movie_path(folder: Path, field: str, out: Path | None) -> Path:
    """``out``, or FOLDER/movie_FIELD.mp4 where ffmpeg is on PATH, else .gif; an .mp4 asked for
    without ffmpeg becomes a .gif beside it."""
    has_ffmpeg = shutil.which("ffmpeg") is not None
    if out is None:
        return Path(folder) / f"movie_{field}.{'mp4' if has_ffmpeg else 'gif'}"
    if out.suffix == ".mp4" and not has_ffmpeg:
        return out.with_suffix(".gif")
    return out


def animate(folder: Path, field: str = "p", out: Path | None = None, fps: float = 10.0,
            time: float | None = None, zmax: float | None = None, progress: bool = True) -> Path:
    """Write the run's snapshots as a movie (``out`` .mp4 or .gif) or, where ``out`` ends in
    .png, the one snapshot nearest ``time`` (s; default the last).  The view spans the solids
    in x and, in z, up to ``zmax`` (m; default a little above the highest fluid of the run).
    Returns the file written."""
    folder = Path(folder)
    if field not in FIELDS:
        raise ValueError(f"field: one of {', '.join(FIELDS)}, got {field!r}")
    total = _snapshot_count(folder)
    if total == 0:
        raise ValueError(f"{folder}: run.h5 holds no snapshot")
    (vmin, vmax), top = scan(folder, field)
    fields = READ + (_source(field),) if _source(field) not in READ else READ
    snaps = iter_snapshots(folder, fields)
    first = next(snaps)
    frames = Frames(first, field, vmin, vmax, _spacing(folder), f"{folder.name}: {FIELDS[field]}", top, zmax)
    path = movie_path(folder, field, out)
    if path.suffix == ".png":
        best = first
        for snap in snaps:
            if time is None or abs(snap["time"] - time) < abs(best["time"] - time):
                best = snap
        frames.draw(best)
        frames.fig.savefig(path)
        plt.close(frames.fig)
        return path
    writer = animation.FFMpegWriter(fps=fps, bitrate=1800) if path.suffix == ".mp4" else animation.PillowWriter(fps=fps)
    with writer.saving(frames.fig, str(path), dpi=frames.fig.dpi):
        for k, snap in enumerate(itertools.chain([first], snaps), start=1):
            frames.draw(snap)
            writer.grab_frame()
            if progress:
                print(f"\rframe {k}/{total}  t = {snap['time']:.3f} s", end="", file=sys.stderr, flush=True)
    if progress:
        print(file=sys.stderr)
    plt.close(frames.fig)
    return path
