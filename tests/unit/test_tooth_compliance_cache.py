"""The tooth-compliance cache: a truncated or altered entry is noticed, named and recomputed."""

import logging

import numpy as np
from test_tooth_compliance import prism


def test_truncated_and_altered_entries_are_recomputed(tmp_path, caplog):
    first = prism(2.0e-3, cache_dir=tmp_path)
    (path,) = tmp_path.glob("tooth_*.npz")
    good = path.read_bytes()
    path.write_bytes(good[: len(good) // 3])
    with caplog.at_level(logging.WARNING, logger="axlewhine.cache"):
        again = prism(2.0e-3, cache_dir=tmp_path)
    assert f"cache entry {path}: unreadable (BadZipFile" in caplog.text
    assert np.allclose(again.far_field, first.far_field, rtol=1e-10, atol=0.0)
    assert path.read_bytes() != good[: len(good) // 3]  # rewritten

    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    arrays["far_field"] = 1.5 * arrays["far_field"]
    np.savez(path, **arrays)
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="axlewhine.cache"):
        third = prism(2.0e-3, cache_dir=tmp_path)
    assert f"cache entry {path}: content does not match its digest" in caplog.text
    assert np.allclose(third.far_field, first.far_field, rtol=1e-10, atol=0.0)
