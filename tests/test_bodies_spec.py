"""BodySpec and its parts: validation naming the field, DOF names, the box helper, the parameter layout."""
from __future__ import annotations

import math

import pytest

from bodies import BodySpec, BodyState, Damper, Spring
from bodies.dynamics import parameter_names, parameter_values, split_parameters
from bodies.spec import parse_dofs


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"mass": -1.0}, "mass: must be positive and finite, got -1.0"),
        ({"mass": 0.0}, "mass: must be positive and finite, got 0.0"),
        ({"mass": math.inf}, "mass: must be positive and finite, got inf"),
        ({"mass": math.nan}, "mass: must be positive and finite, got nan"),
        ({"mass": "heavy"}, "mass: must be a number, got 'heavy'"),
        ({"inertia": 0.0}, "inertia: must be positive and finite, got 0.0"),
        ({"inertia": -2.0}, "inertia: must be positive and finite, got -2.0"),
        ({"centre_of_mass": (1.0,)}, "centre_of_mass: expected 2 numbers, got 1"),
        ({"centre_of_mass": (0.0, math.nan)}, r"centre_of_mass\[1\]: must be finite"),
        ({"theta": math.inf}, "theta: must be finite"),
        ({"velocity": (1.0, 0.0)}, "velocity: expected 3 numbers, got 2"),
        ({"gravity": math.nan}, "gravity: must be finite"),
        ({"gravity": -9.81}, "gravity: must be non-negative, got -9.81"),
        ({"dofs": "roll"}, r"dofs: unknown degree\(s\) of freedom \['roll'\]"),
        ({"dofs": ("surge", "yaw")}, r"dofs: unknown degree\(s\) of freedom \['yaw'\]"),
        ({"dofs": "heave", "velocity": (0.5, 0.0, 0.0)}, r"velocity: must be zero on locked .*\['surge'\]"),
        ({"springs": ("spring",)}, r"springs\[0\]: expected a Spring"),
        ({"damper": 3.0}, "damper: expected a Damper or None"),
    ],
)
def test_bad_fields_are_named(fields: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        BodySpec(**{"mass": 30.0, "inertia": 0.325, **fields})


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Spring((0.0, 1.0), -5.0), "Spring.stiffness: must be non-negative"),
        (lambda: Spring((0.0, 1.0), 5.0, rest_length=-0.1), "Spring.rest_length: must be non-negative"),
        (lambda: Spring((0.0,), 5.0), "Spring.anchor: expected 2 numbers"),
        (lambda: Spring((0.0, 1.0), 5.0, attachment=(0.0, math.inf)), r"Spring.attachment\[1\]: must be finite"),
        (lambda: Damper(heave=-1.0), "Damper.heave: must be non-negative"),
        (lambda: Damper(pitch=math.nan), "Damper.pitch: must be finite"),
        (lambda: BodySpec.box(0.3, -0.2, 500.0), "height: must be positive"),
        (lambda: BodySpec.box(1e300, 0.2, 500.0), r"box: 1e\+300 x 0.2 m of 500 kg/m3 gives mass 1e\+302 kg/m "
                                                  r"and inertia inf kg m2/m, out of floating-point range"),
        (lambda: BodySpec.box(1e5, 0.2, 1e300), r"box: .* gives mass 2e\+304 kg/m and inertia inf kg m2/m"),
        (lambda: BodySpec.box(1e-200, 1e-200, 500.0), "box: .* gives mass 0 kg/m and inertia 0 kg m2/m"),
    ],
)
def test_bad_parts_are_named(make, message: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        make()


@pytest.mark.parametrize(
    ("dofs", "free"),
    [
        ("fixed", ()),
        ("heave", ("heave",)),
        ("pitch", ("pitch",)),
        ("surge-heave", ("surge", "heave")),
        ("all", ("surge", "heave", "pitch")),
        ("pitch+surge", ("surge", "pitch")),
        (["pitch", "heave"], ("heave", "pitch")),
        ((), ()),
    ],
)
def test_dof_names(dofs, free: tuple) -> None:  # type: ignore[no-untyped-def]
    assert parse_dofs(dofs) == free
    spec = BodySpec(1.0, 1.0, dofs=dofs)
    assert spec.dofs == free
    assert spec.free == tuple(n in free for n in ("surge", "heave", "pitch"))


def test_paper_box_mass_and_inertia() -> None:
    box = BodySpec.box(0.3, 0.2, 500.0, centre_of_mass=(2.0, 0.1), dofs="all")
    assert box.mass == pytest.approx(30.0)
    assert box.inertia == pytest.approx(30.0 * (0.09 + 0.04) / 12)
    assert box.centre_of_mass == (2.0, 0.1)


def test_initial_state_and_defaults() -> None:
    spec = BodySpec(2.0, 0.5, centre_of_mass=(1, 2), theta=0.3, velocity=(0.1, 0.2, 0.3))
    assert spec.initial_state() == BodyState(1.0, 2.0, 0.3, 0.1, 0.2, 0.3)
    assert spec.gravity == 9.81 and spec.springs == () and spec.damper is None and spec.dofs == ("surge", "heave", "pitch")


def test_parameter_layout_round_trip() -> None:
    spec = BodySpec(30.0, 0.325, centre_of_mass=(1.0, 0.5), dofs="surge-heave", gravity=9.8,
                    springs=(Spring((0.0, 1.0), 100.0, (0.1, 0.2), 0.3), Spring((2.0, 1.0), 50.0)),
                    damper=Damper(1.0, 2.0, 3.0))
    names, values = parameter_names(2), parameter_values(spec)
    assert len(names) == len(values) == len(set(names))
    table = dict(zip(names, values))
    assert table["mass"] == 30.0 and table["free_pitch"] == 0.0 and table["damping_pitch"] == 3.0
    assert table["spring1_attachment_z"] == 0.2 and table["spring2_anchor_x"] == 2.0 and table["z0"] == 0.5
    initial, c = split_parameters(values, 2)
    assert initial == (1.0, 0.5, 0.0, 0.0, 0.0, 0.0)
    assert (c.mass, c.inertia, c.gravity, c.free, c.damping) == (30.0, 0.325, 9.8, (1.0, 1.0, 0.0), (1.0, 2.0, 3.0))
    assert c.springs == ((0.0, 1.0, 0.1, 0.2, 100.0, 0.3), (2.0, 1.0, 0.0, 0.0, 50.0, 0.0))
    with pytest.raises(ValueError, match="values: expected 33 parameters, got 27"):
        split_parameters(values, 3)
