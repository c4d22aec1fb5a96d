"""How every benchmark times a call and where it records its result: benchmarks/results/<name>.json."""

import json
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"


def write_result(name: str, result, echo: bool = True) -> Path:
    """Write ``result`` as indented JSON to benchmarks/results/<name>.json, print it when ``echo``,
    and return the path."""
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"{name}.json"
    text = json.dumps(result, indent=2)
    path.write_text(text + "\n")
    if echo:
        print(text)
    return path


def timed(fn):
    """``fn()`` and its wall time [s]."""
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start
