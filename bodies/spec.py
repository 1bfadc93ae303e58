"""Parameters of a 2D rigid body: mass, inertia, degrees of freedom, restoring elements.

All quantities are per metre of span (2D): mass in kg/m, inertia in kg m2/m,
forces in N/m, moments in N m/m. Coordinates: x horizontal (surge), z vertical
up (heave), theta pitch (counter-clockwise in the x-z plane, +x towards +z).
Every dataclass checks its fields on construction and names the field that is
wrong, e.g. ``ValueError("mass: must be positive and finite, got -1.0")``.
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from bodies.state import BodyState

DOF_NAMES: tuple[str, str, str] = ("surge", "heave", "pitch")
"""The three degrees of freedom of a 2D body, in the order (x, z, theta)."""

DOF_PRESETS: dict[str, tuple[str, ...]] = {
    "fixed": (),
    "heave": ("heave",),
    "pitch": ("pitch",),
    "surge-heave": ("surge", "heave"),
    "all": DOF_NAMES,
}
"""Named sets of free degrees of freedom."""


def _number(name: str, value: object) -> float:
    try:
        return float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name}: must be a number, got {value!r}") from None


def _finite(name: str, value: object) -> float:
    number = _number(name, value)
    if not math.isfinite(number):
        raise ValueError(f"{name}: must be finite, got {number}")
    return number


def _positive(name: str, value: object) -> float:
    number = _number(name, value)
    if not (number > 0.0 and math.isfinite(number)):
        raise ValueError(f"{name}: must be positive and finite, got {number}")
    return number


def _nonnegative(name: str, value: object) -> float:
    number = _finite(name, value)
    if number < 0.0:
        raise ValueError(f"{name}: must be non-negative, got {number}")
    return number


def _vector(name: str, value: object, size: int) -> tuple[float, ...]:
    try:
        items = tuple(value)  # type: ignore[arg-type]
    except TypeError:
        raise ValueError(f"{name}: expected {size} numbers, got {value!r}") from None
    if len(items) != size:
        raise ValueError(f"{name}: expected {size} numbers, got {len(items)}")
    return tuple(_finite(f"{name}[{i}]", item) for i, item in enumerate(items))


def parse_dofs(dofs: str | Iterable[str]) -> tuple[str, ...]:
    """Free degrees of freedom, in the order of DOF_NAMES.

    Accepts a preset of DOF_PRESETS ("fixed", "heave", "pitch", "surge-heave",
    "all"), names of DOF_NAMES joined by "-" or "+" ("heave+pitch"), or an
    iterable of those names. Unknown names raise ValueError naming them.
    """
    if isinstance(dofs, str):
        if dofs in DOF_PRESETS:
            return DOF_PRESETS[dofs]
        names = dofs.replace("+", "-").split("-")
    else:
        names = list(dofs)
    unknown = [n for n in names if n not in DOF_NAMES]
    if unknown:
        raise ValueError(
            f"dofs: unknown degree(s) of freedom {unknown!r} in {dofs!r}; use a preset "
            f"({', '.join(DOF_PRESETS)}) or names from {', '.join(DOF_NAMES)}"
        )
    return tuple(n for n in DOF_NAMES if n in names)


@dataclass(frozen=True)
class Spring:
    """A linear spring from a fixed anchor to a point of the body (a mooring).

    anchor: (x, z) in m, in the world frame; stiffness: N/m per m of span;
    attachment: (x, z) in m, in the body frame (relative to the centre of
    mass, axes turning with theta); rest_length: m. The force is
    -stiffness * (L - rest_length) along the spring, L its current length; a
    spring pushes when compressed (unlike a slack line). With rest_length > 0
    a spring of zero length exerts no force (its direction is undefined).
    """

    anchor: tuple[float, float]
    stiffness: float
    attachment: tuple[float, float] = (0.0, 0.0)
    rest_length: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "anchor", _vector("Spring.anchor", self.anchor, 2))
        object.__setattr__(self, "attachment", _vector("Spring.attachment", self.attachment, 2))
        object.__setattr__(self, "stiffness", _nonnegative("Spring.stiffness", self.stiffness))
        object.__setattr__(self, "rest_length", _nonnegative("Spring.rest_length", self.rest_length))


@dataclass(frozen=True)
class Damper:
    """A linear damper on the centre-of-mass velocities: F = -c v per DOF.

    surge, heave: N s/m per m of span (force per velocity); pitch: N m s/m
    per m of span (moment per angular velocity).
    """

    surge: float = 0.0
    heave: float = 0.0
    pitch: float = 0.0

    def __post_init__(self) -> None:
        for name in DOF_NAMES:
            object.__setattr__(self, name, _nonnegative(f"Damper.{name}", getattr(self, name)))

    @property
    def coefficients(self) -> tuple[float, float, float]:
        """(surge, heave, pitch) coefficients."""
        return (self.surge, self.heave, self.pitch)


@dataclass(frozen=True)
class BodySpec:
    """A 2D rigid body and its initial state.

    mass: kg/m; inertia: kg m2/m about the centre of mass; centre_of_mass:
    initial (x, z) in m; theta: initial pitch in rad; velocity: initial
    (vx, vz, omega) in m/s, m/s, rad/s (zero on locked DOFs); dofs: the free
    degrees of freedom (see parse_dofs), locked ones keep their initial value;
    gravity: m/s2 along -z, non-negative (zero: weightless); springs and
    damper: restoring elements, absent unless given.
    """

    mass: float
    inertia: float
    centre_of_mass: tuple[float, float] = (0.0, 0.0)
    theta: float = 0.0
    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    dofs: str | Sequence[str] = "all"
    gravity: float = 9.81
    springs: tuple[Spring, ...] = field(default=())
    damper: Damper | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "mass", _positive("mass", self.mass))
        set_(self, "inertia", _positive("inertia", self.inertia))
        set_(self, "centre_of_mass", _vector("centre_of_mass", self.centre_of_mass, 2))
        set_(self, "theta", _finite("theta", self.theta))
        set_(self, "velocity", _vector("velocity", self.velocity, 3))
        set_(self, "dofs", parse_dofs(self.dofs))
        set_(self, "gravity", _nonnegative("gravity", self.gravity))
        springs = tuple(self.springs)
        for i, spring in enumerate(springs):
            if not isinstance(spring, Spring):
                raise ValueError(f"springs[{i}]: expected a Spring, got {spring!r}")
        set_(self, "springs", springs)
        if self.damper is not None and not isinstance(self.damper, Damper):
            raise ValueError(f"damper: expected a Damper or None, got {self.damper!r}")
        locked = [n for n, v, free in zip(DOF_NAMES, self.velocity, self.free) if v != 0.0 and not free]
        if locked:
            raise ValueError(f"velocity: must be zero on locked degrees of freedom, got nonzero {locked}")

    @classmethod
    def box(cls, length: float, height: float, density: float, **kwargs: object) -> BodySpec:
        """A rectangular box: mass = density*length*height, inertia = mass*(length^2+height^2)/12.

        length, height in m; density in kg/m3; other fields as for BodySpec.
        ValueError "box: ..." where mass or inertia overflows or underflows.
        """
        length = _positive("length", length)
        height = _positive("height", height)
        density = _positive("density", density)
        mass = density * length * height
        inertia = mass * (length * length + height * height) / 12.0
        if not (0.0 < mass < math.inf and 0.0 < inertia < math.inf):
            raise ValueError(
                f"box: {length:g} x {height:g} m of {density:g} kg/m3 gives mass {mass:g} kg/m and inertia "
                f"{inertia:g} kg m2/m, out of floating-point range"
            )
        return cls(mass=mass, inertia=inertia, **kwargs)  # type: ignore[arg-type]

    @property
    def free(self) -> tuple[bool, bool, bool]:
        """Whether (surge, heave, pitch) are free."""
        return tuple(n in self.dofs for n in DOF_NAMES)  # type: ignore[return-value]

    def initial_state(self) -> BodyState:
        """The state at t = 0 (accelerations zero)."""
        (x, z), (vx, vz, omega) = self.centre_of_mass, self.velocity
        return BodyState(x, z, self.theta, vx, vz, omega)
