"""The learning example runs as a user runs it, and learns: its current policy's score falls."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "train_allocation.py"


def test_the_example_trains_a_policy_that_improves_and_compares_it():
    out = subprocess.run([sys.executable, str(EXAMPLE), "--iterations", "6", "--population", "6", "--episodes", "12",
                          "--test-episodes", "16", "--seed", "0"], capture_output=True, text=True, timeout=600, check=True).stdout
    scores = [float(m.group(1)) for m in re.finditer(r"^\s+\d+\s+([\d.]+)\s+\d+%", out, re.M)]
    assert len(scores) == 6, out
    # it learns: from seed 0 the random policy it starts from completes nothing; the same validation
    # missions, a lower score at the end
    assert scores[-1] < scores[0], out
    for name in ("learned linear policy (ES)", "immune, intuitive weights", "immune, paper-ga weights", "greedy"):
        assert re.search(rf"^{re.escape(name)}\s+[\d.]+\s+\d+\s+\d+%$", out, re.M), (name, out)
