"""The sources of a baseline commit, for benchmarks that run it side by side with this checkout.

``extract(commit)`` puts the commit's ``src/`` (``git archive``) once into <tmp>/tiltwing-baseline-<commit> and
returns that folder, to be used as PYTHONPATH of a child process; being a fixed folder, the baseline's Numba
cache (keyed by the folder and its sources, tiltwing._cache) is compiled once, not at every benchmark run.
"""

import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: the version before issue 15 (break times, the fast command, the install-time compile)
BASELINE = "0249002"


def extract(commit: str = BASELINE) -> str:
    dest = Path(tempfile.gettempdir()) / f"tiltwing-baseline-{commit}"
    if not (dest / "src").is_dir():
        dest.mkdir(parents=True, exist_ok=True)
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit, "src"], capture_output=True,
                                 check=True)
        subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
    return str(dest / "src")
