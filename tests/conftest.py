"""Shared fixtures: models built once per session from rotorsim's example factories."""

from __future__ import annotations

import pytest

from rotorsim import build_model
from rotorsim.examples import princeton_blade, princeton_rotor


@pytest.fixture(scope="session")
def blade_model():
    """The 32-body Princeton blade model."""
    return build_model(princeton_blade())


@pytest.fixture(scope="session")
def rotor4_model():
    """The 4 x 32-body Princeton rotor on the stiff hub."""
    return build_model(princeton_rotor())
