"""Tabulate the figures of floating_box and submerged_structure run folders (their
summary.json) as markdown: `python benchmarks/structure_runs.py runs/fb_* runs/sub_*`."""
from __future__ import annotations

import json
import sys
from pathlib import Path

FB = ("surge_rms_err", "heave_rms_err", "pitch_rms_err", "surge_rms_err_offset_removed",
      "pitch_rms_err_offset_removed", "heave_amplitude_err", "pitch_amplitude_err", "pitch_mean", "pitch_mean_exp", "surge_drift_velocity", "surge_drift_velocity_exp", "heave_best_shift_s",
      "pitch_best_shift_s", "heave_rms_err_best_shift", "front_arrival_heave_s", "front_arrival_linear_s")
SUB = ("pstar_mean", "pstar_amplitude", "pstar_period", "pstar_mean_from3s", "pstar_amplitude_from3s",
       "pstar_period_from3s", "pstar_lee_mean", "pstar_lee_amplitude", "beam_fx_amplitude", "beam_fz_amplitude",
       "beam_my_amplitude", "wave_height_wg3", "wave_height_x2")


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return "" if v is None else str(v)


def table(folders: list[Path]) -> str:
    """A markdown table per study of the given run folders."""
    rows: dict[str, list[str]] = {}
    for folder in folders:
        s = json.loads((folder / "summary.json").read_text())
        keys = FB if s["study"] == "floating_box" else SUB
        par = s.get("parameters", {})
        what = (f"{par.get('body_solver', '')} + {par.get('coupling', '')}" if s["study"] == "floating_box"
                else f"h {par.get('beam_height')} m, s {par.get('beam_thickness')} m")
        head = ["run", "dx", "what", "status", "t reached (s)", "particles", "steps", "wall (s)"] + list(keys)
        line = [folder.name, _fmt(s.get("dx")), what, s.get("status", ""), _fmt(s.get("t_reached")),
                _fmt(s.get("n_particles")), _fmt(s.get("n_steps")), _fmt(s.get("wall_s"))]
        line += [_fmt(s.get(k)) for k in keys]
        rows.setdefault(s["study"], ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]).append(
            "| " + " | ".join(line) + " |")
    return "\n\n".join(f"### {study}\n\n" + "\n".join(lines) for study, lines in rows.items())


def differences(a: Path, b: Path) -> str:
    """Largest and rms differences of surge, heave (m) and pitch (deg) between two floating_box
    runs over the times both reached (b read at a's probe times by linear interpolation)."""
    import numpy as np

    from coupling.output import read_series

    sa, sb = read_series(a), read_series(b)
    ta, tb = sa["time"], sb["time"]
    m = ta <= tb[-1]
    out = [f"{a.name} vs {b.name}, 0-{ta[m][-1]:.3g} s:"]
    for key, name, scale in (("box_x", "surge (m)", 1.0), ("box_z", "heave (m)", 1.0),
                             ("box_theta", "pitch (deg)", 180 / np.pi)):
        d = (sa[key][m] - np.interp(ta[m], tb, sb[key])) * scale
        out.append(f"{name}: max |diff| {np.abs(d).max():.3g}, rms {np.sqrt(np.mean(d ** 2)):.3g}")
    return " ".join(out)


if __name__ == "__main__":
    if sys.argv[1] == "--compare":
        print(differences(Path(sys.argv[2]), Path(sys.argv[3])))
    else:
        print(table([Path(a) for a in sys.argv[1:]]))
