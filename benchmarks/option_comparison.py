"""Two values of one option on the same study: run both (every other parameter the same),
tabulate each numeric figure of the two summaries, their difference and the cost of each.

    python benchmarks/option_comparison.py dam_break --vary scheme=two_pass,one_pass --dx 0.005 [--set ...]

Writes DIR/KEY=A, DIR/KEY=B (ordinary run folders; a completed one is reused) and
DIR/comparison.md (DIR: --out, default runs/option_comparison/STUDY_KEY).  Wall times are the
runs' own: compare them only where both ran on the same quiet machine (say so).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from dataclasses import asdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from studies.params import parse_overrides, resolve  # noqa: E402
from studies.registry import get_study  # noqa: E402
from studies.runner import run_study  # noqa: E402

COST_KEYS = ("n_particles", "n_fluid", "n_steps", "dt", "wall_s", "particle_steps_per_s")


def differing_parameters(study: str, values: dict, saved: dict) -> list[str]:
    """Each parameter given in ``values`` whose resolved value is not the one ``saved`` (a
    summary's "parameters"), as 'name: saved X, asked Y'."""
    with warnings.catch_warnings():  # the run's own warnings are said when it runs, not here
        warnings.simplefilter("ignore")
        asked = asdict(resolve(get_study(study).params, values))
    out = []
    for name in values:
        want = json.loads(json.dumps(asked[name]))  # as a summary stores it: tuples as lists
        if saved.get(name, "(absent)") != want:
            out.append(f"{name}: saved {saved.get(name, '(absent)')!r}, asked {want!r}")
    return out


def run_or_reuse(study: str, values: dict, folder: Path) -> dict:
    """The summary of a completed run in ``folder`` made with ``values``, or of a new run there;
    a completed run made with other values is refused (SystemExit naming them), not reused."""
    summary = folder / "summary.json"
    if summary.exists():
        s = json.loads(summary.read_text())
        if s.get("status") == "completed":
            differ = differing_parameters(study, values, s.get("parameters", {}))
            if differ:
                raise SystemExit(f"{folder} holds a completed run with other parameters ({'; '.join(differ)}): "
                                 "give another --out or remove it")
            print(f"reusing {folder}")
            return s
    return run_study(study, values, folder, progress=True, overwrite=True)


def numeric_figures(summary: dict) -> dict[str, float]:
    """The summary's scalar numbers, except the run's bookkeeping."""
    skip = set(COST_KEYS) | {"estimated_wall_s", "setup_s", "t_reached", "resumed_at", "checkpoint_every"}
    return {k: float(v) for k, v in summary.items()
            if isinstance(v, (int, float)) and not isinstance(v, bool) and k not in skip}


def table(a: dict, b: dict, names: tuple[str, str]) -> str:
    """Markdown: figure, run a, run b, b - a; then the cost rows and their ratio b / a."""
    fa, fb = numeric_figures(a), numeric_figures(b)
    rows = [f"| figure | {names[0]} | {names[1]} | difference |", "|---|---|---|---|",
            f"| status | {a.get('status')} | {b.get('status')} | |",
            f"| t_reached | {a.get('t_reached', math.nan):.4g} | {b.get('t_reached', math.nan):.4g} | |"]
    for s in (a, b):
        if s.get("error"):
            rows.append(f"| error ({s.get('parameters', {}).get(names[0].split('=')[0], '?')}) | {s['error']} | | |")
    for k in sorted(set(fa) & set(fb)):
        rows.append(f"| {k} | {fa[k]:.4g} | {fb[k]:.4g} | {fb[k] - fa[k]:+.3g} |")
    rows += ["", f"| cost | {names[0]} | {names[1]} | ratio |", "|---|---|---|---|"]
    for k in COST_KEYS:
        x, y = a.get(k), b.get(k)
        if isinstance(x, (int, float)) and isinstance(y, (int, float)):
            rows.append(f"| {k} | {x:.4g} | {y:.4g} | {(y / x if x else math.nan):.3g} |")
    return "\n".join(rows)


def compare(study: str, values: dict, key: str, options: tuple[str, str], out: Path, command: str) -> str:
    """Run ``study`` with key = each of ``options`` into out/KEY=VALUE; write and return the table."""
    out.mkdir(parents=True, exist_ok=True)
    runs = [run_or_reuse(study, values | {key: v}, out / f"{key}={v}") for v in options]
    # figures of a run that stopped early cover only the time it reached: the table says so
    names = (f"{key}={options[0]}", f"{key}={options[1]}")
    text = (f"# {study}: {names[0]} against {names[1]}\n\nParameters of both: {values}\n(`{command}`)\n\n"
            + table(runs[0], runs[1], names) + "\n")
    (out / "comparison.md").write_text(text)
    return text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--vary", required=True, metavar="KEY=A,B", help="the option and its two values")
    ap.add_argument("--dx", type=float, default=None, help="particle spacing (m)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a parameter of both runs")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    key, _, vals = args.vary.partition("=")
    options = tuple(v.strip() for v in vals.split(","))
    if not key or len(options) != 2:
        ap.error("--vary: give KEY=A,B (two values)")
    values: dict = dict(parse_overrides(args.set))
    if args.dx is not None:
        values["dx"] = args.dx
    if key in values:
        ap.error(f"--set {key}: it is the option varied")
    out = args.out or ROOT / "runs" / "option_comparison" / f"{args.study}_{key}"
    print(compare(args.study, values, key, options, out, "python benchmarks/option_comparison.py "
                  + " ".join(sys.argv[1:] if argv is None else argv)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
