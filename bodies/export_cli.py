"""The ``oceansph export-fmu`` command: write a body model as an FMI 2.0 co-simulation FMU.

CasADi and fmpy are imported by ``run`` only, so that adding the options to
a command-line parser stays cheap.
"""
from __future__ import annotations

import argparse
import sys

from bodies.spec import DOF_NAMES, DOF_PRESETS, BodySpec, Damper, Spring


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the export-fmu options to parser."""
    body = parser.add_argument_group("body (per metre of span)")
    body.add_argument("--mass", type=float, help="mass, kg/m")
    body.add_argument("--inertia", type=float, help="moment of inertia about the centre of mass, kg m2/m")
    body.add_argument("--box", type=float, nargs=3, metavar=("L", "H", "RHO"),
                      help="rectangular box of length L (m), height H (m), density RHO (kg/m3): "
                           "gives mass and inertia")
    body.add_argument("--com", type=float, nargs=2, metavar=("X", "Z"), default=(0.0, 0.0),
                      help="initial centre of mass, m (default 0 0)")
    body.add_argument("--theta", type=float, default=0.0, help="initial pitch angle, rad (default 0)")
    body.add_argument("--dofs", default="all",
                      help=f"free degrees of freedom: {', '.join(DOF_PRESETS)}, or names from "
                           f"{', '.join(DOF_NAMES)} joined by '+' (default all)")
    body.add_argument("--gravity", type=float, default=9.81, help="gravity along -z, m/s2 (default 9.81)")
    body.add_argument("--spring", type=float, nargs=6, action="append", default=[],
                      metavar=("AX", "AZ", "BX", "BZ", "K", "L0"),
                      help="linear spring from anchor (AX, AZ) in m to body point (BX, BZ) in m (body frame, "
                           "from the centre of mass), stiffness K in N/m per m, rest length L0 in m; repeatable")
    body.add_argument("--damper", type=float, nargs=3, metavar=("CX", "CZ", "CTHETA"),
                      help="linear damper: surge and heave in N s/m per m, pitch in N m s/m per m")
    fmu = parser.add_argument_group("FMU")
    fmu.add_argument("--out", required=True, help="path of the .fmu to write")
    fmu.add_argument("--dt-internal", type=float, default=None,
                     help="largest internal step, s (default: one internal step per communication step)")
    fmu.add_argument("--model-identifier", default="oceansph_body",
                     help="model identifier, the shared library's name (default oceansph_body)")


OPTIONS: dict[str, tuple[str, bool]] = {
    "mass": ("--mass", False), "inertia": ("--inertia", False), "box": ("--box", False),
    "length": ("--box", True), "height": ("--box", True), "density": ("--box", True),
    "centre_of_mass": ("--com", True), "theta": ("--theta", False), "dofs": ("--dofs", False),
    "gravity": ("--gravity", False), "Spring": ("--spring", True), "Damper": ("--damper", True),
    "dt_internal": ("--dt-internal", False), "model_identifier": ("--model-identifier", False),
    "path": ("--out", False),
}
"""The field or argument a ValueError of BodySpec, its parts or export_fmu names (its message
"field: reason"): the option that sets it, and whether the message keeps the field's name."""


def option_message(err: ValueError) -> str:
    """'--option: reason' for a ValueError 'field: reason' of BodySpec, its parts or export_fmu."""
    field, _, reason = str(err).partition(": ")
    option, keep_field = OPTIONS[field.split("[")[0].split(".")[0]]
    return f"{option}: {field}: {reason}" if keep_field else f"{option}: {reason}"


def spec_from_args(args: argparse.Namespace) -> BodySpec:
    """The BodySpec the options describe; ValueError '--option: reason' naming the option that is wrong."""
    given = [args.mass is not None, args.inertia is not None]
    if args.box is not None and any(given):
        raise ValueError("--box: gives mass and inertia, so do not also give --mass or --inertia")
    if args.box is None and not all(given):
        missing = "--inertia" if given[0] else "--mass"
        raise ValueError(f"{missing}: is needed: give --mass and --inertia, or --box L H RHO")
    try:
        springs = tuple(Spring(anchor=(ax, az), stiffness=k, attachment=(bx, bz), rest_length=l0)
                        for ax, az, bx, bz, k, l0 in args.spring)
        common = dict(centre_of_mass=tuple(args.com), theta=args.theta, dofs=args.dofs, gravity=args.gravity,
                      springs=springs, damper=Damper(*args.damper) if args.damper is not None else None)
        if args.box is not None:
            length, height, density = args.box
            return BodySpec.box(length, height, density, **common)
        return BodySpec(mass=args.mass, inertia=args.inertia, **common)  # type: ignore[arg-type]
    except ValueError as err:
        raise ValueError(option_message(err)) from None


def _refuse(message: str) -> int:
    print(f"error: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    """Export the FMU and validate it with fmpy.

    0 on success, 1 if fmpy's validation finds problems, 2 on a bad option
    (one line 'error: --option: reason' on stderr, refused before any CasADi
    work) or a failed build; a refused or failed export leaves nothing behind.
    """
    try:
        spec = spec_from_args(args)
    except ValueError as err:
        return _refuse(str(err))
    from fmpy.validation import validate_fmu

    from bodies.fmu_export import FMUExportError, export_fmu

    try:
        path = export_fmu(spec, args.out, dt_internal=args.dt_internal, model_identifier=args.model_identifier)
    except ValueError as err:
        return _refuse(option_message(err))
    except FMUExportError as err:
        return _refuse(str(err))
    problems = validate_fmu(str(path))
    for problem in problems:
        print(f"export-fmu: fmpy validate: {problem}", file=sys.stderr)
    print(f"wrote {path} (mass {spec.mass:g} kg/m, inertia {spec.inertia:g} kg m2/m, dofs {'+'.join(spec.dofs) or 'fixed'})")
    return 1 if problems else 0
