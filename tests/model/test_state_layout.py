"""The state layout of docs/model.md ("State layout") is the one the compiled model uses (ModelInfo)."""

from __future__ import annotations

import re
from pathlib import Path

from tiltwing.assembly import state_size
from tiltwing.config import load_scenario
from tiltwing.model import build_model

DOC = Path(__file__).resolve().parents[2] / "docs" / "model.md"


def section(text: str, title: str) -> str:
    return text.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def table_rows(block: str) -> list[list[str]]:
    rows = []
    for line in block.splitlines():
        if line.startswith("| `"):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows


def parse_index(s: str):
    s = s.strip("`")
    if ":" in s:
        a, b = s.split(":")
        return slice(int(a), int(b))
    return int(s)


def test_state_table_matches_model_info(aircraft):
    _, info = build_model(aircraft, load_scenario())
    text = DOC.read_text(encoding="utf-8")
    block = section(text, "State layout")
    rows = table_rows(block)
    doc = {r[0].strip("`"): (parse_index(r[1]), int(r[2])) for r in rows if r[0].strip("`") in info.slices}
    assert set(doc) == set(info.slices), (set(doc), set(info.slices))
    total = 0
    for key, (index, size) in doc.items():
        assert info.slices[key] == index, key
        n = index.stop - index.start if isinstance(index, slice) else 1
        assert n == size, key
        total += size
    # n_y = 2 K + 4 n_b n_p + 1 + 2 = 2 * 16 + 128 + 1 + 2 = 163 for the reference aircraft
    assert info.n_y == total == 2 * 16 + 128 + 1 + 2 == state_size(4, 8)
    m = re.search(r"n_y = 2 \* 16 \+ 128 \+ 1 \+ 2 = (\d+)", block)
    assert m and int(m.group(1)) == info.n_y


def test_coordinate_table_matches_model_info(aircraft):
    _, info = build_model(aircraft, load_scenario())
    block = section(DOC.read_text(encoding="utf-8"), "State layout")
    coords = [r for r in table_rows(block) if re.fullmatch(r"`\d+`", r[0])]
    assert [int(r[0].strip("`")) for r in coords] == list(range(info.n_q))
    assert [r[1].strip("`") for r in coords] == info.coordinates


def test_aero_states_are_blade_major(aircraft):
    """x_aero reshapes to (n_blades, n_points, 4) in C order (assembly.rhs): blade k, point j, state s sits at
    2 K + 4 (n_p k + j) + s, as the table says."""
    import numpy as np

    from tiltwing.timeloop import Simulation

    sim = Simulation(aircraft, load_scenario())
    s = sim.info.slices["aero"]
    y = np.arange(sim.info.n_y, dtype=float)
    xa = y[s].reshape((4, 8, 4))
    assert xa[1, 2, 3] == s.start + 4 * (8 * 1 + 2) + 3
