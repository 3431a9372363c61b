"""The C++ core's layers (docs/architecture.md, "Layers and who may use
whom"): a folder includes only the folders below it, so a lower layer never
reaches up (issue 13: problem/ProblemIO.h used to include solve/Result.h)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

CPP = Path(__file__).resolve().parents[2] / "cpp"

# Each folder and the folders of ours it may include (besides itself).
MAY_INCLUDE = {
    "common": set(),
    "mission": {"common"},
    "problem": {"common", "mission"},
    "solve": {"common", "mission", "problem"},
    "geometry": {"common"},
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z_]+)/', re.MULTILINE)


@pytest.mark.parametrize("folder", sorted(MAY_INCLUDE))
def test_a_layer_includes_only_the_layers_below_it(folder):
    bad = []
    for path in sorted((CPP / folder).glob("*")):
        if path.suffix not in (".h", ".cpp"):
            continue
        for used in INCLUDE.findall(path.read_text(encoding="utf-8")):
            if used != folder and used not in MAY_INCLUDE[folder]:
                bad.append(f"{path.relative_to(CPP)} includes {used}/")
    assert not bad, bad
