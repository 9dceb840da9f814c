"""The state layout: docs/model.md's tables are the packaged model's layout, and the layout's blocks tile y."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tiltwing.config import load_scenario
from tiltwing.model import LAYOUT_DOC_BEGIN, LAYOUT_DOC_END, build_layout, layout_doc
from tiltwing.timeloop import Simulation

DOC = Path(__file__).resolve().parents[2] / "docs" / "model.md"


def test_docs_hold_the_generated_layout():
    text = DOC.read_text(encoding="utf-8")
    block = text.split(LAYOUT_DOC_BEGIN, 1)[1].split(LAYOUT_DOC_END, 1)[0]
    assert block.strip() == layout_doc().strip(), "regenerate with: python -m tiltwing.model docs/model.md"


def test_blocks_tile_the_state_vector(aircraft):
    lay = build_layout(aircraft, load_scenario())
    stops = [0] + [s.stop for s in lay.blocks.values()]
    assert [s.start for s in lay.blocks.values()] == stops[:-1] and stops[-1] == lay.n_y
    assert len(lay.state_names()) == lay.n_y
    # 16 coordinates, 4 x 8 x 8 section states (aero.section.N_SECTION_STATES), v0, U_c and its rate for the
    # reference aircraft, then the wing's 2 x 8 section states (aero.wing.wing_aero_states) and the brake anchor
    assert lay.n_y == 2 * 16 + 4 * 8 * 8 + 1 + 2 + 2 * 8 + 1


def test_aero_states_are_blade_major(aircraft):
    """Blade k, point j, state s sits at aero + 8 (n_p k + j) + s: the reshape the plant uses."""
    sim = Simulation(aircraft, load_scenario())
    lay = sim.layout
    y = np.arange(lay.n_y, dtype=float)
    assert lay.aero_states(y)[1, 2, 3] == lay.blocks["aero"].start + 8 * (lay.n_points * 1 + 2) + 3
    assert lay.aero_states(y)[1, 2, 7] == lay.blocks["aero"].start + 8 * (lay.n_points * 1 + 2) + 7


def test_wing_aero_states_are_part_major(aircraft):
    """Part p (0 free, 1 immersed), state s sits at wing_aero + 8 p + s, just before the gear's anchor."""
    lay = build_layout(aircraft, load_scenario())
    y = np.arange(lay.n_y, dtype=float)
    assert lay.wing_aero_states(y)[1, 5] == lay.addr.wing_aero + 8 + 5
    assert lay.blocks["wing_aero"].stop == lay.blocks["gear"].start == lay.n_y - 1
