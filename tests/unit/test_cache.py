"""cache: an entry is used only when it reads, its key and code digest match and its arrays hash
to the recorded digest; otherwise a warning names the file and it is recomputed in place; jobs
asking for one entry at once compute it once."""

import logging
import multiprocessing
import time

import numpy as np
import pytest

from axlewhine import cache
from axlewhine.sources import source_digest

KEY = "a" * 64


@pytest.fixture
def calls():
    return []


@pytest.fixture
def compute(calls):
    def make():
        calls.append(1)
        return {"k": np.arange(6.0).reshape(2, 3), "n": np.array(7)}
    return make


def entry(tmp_path, compute, code="c1", key=KEY):
    return cache.cached(tmp_path / "e.npz", key, code, compute)


def test_second_read_comes_from_the_cache(tmp_path, compute, calls):
    first = entry(tmp_path, compute)
    again = entry(tmp_path, compute)
    assert len(calls) == 1
    assert np.array_equal(first["k"], again["k"]) and int(again["n"]) == 7


def test_truncated_entry_is_recomputed_with_a_warning_naming_it(tmp_path, compute, calls, caplog):
    entry(tmp_path, compute)
    data = (tmp_path / "e.npz").read_bytes()
    (tmp_path / "e.npz").write_bytes(data[: len(data) // 2])
    with caplog.at_level(logging.WARNING, logger="axlewhine.cache"):
        out = entry(tmp_path, compute)
    assert len(calls) == 2 and out["k"].shape == (2, 3)
    assert f"{tmp_path / 'e.npz'}: unreadable (BadZipFile" in caplog.text
    entry(tmp_path, compute)  # rewritten: read back without a third compute
    assert len(calls) == 2


def test_altered_content_is_detected(tmp_path, compute, calls, caplog):
    entry(tmp_path, compute)
    with np.load(tmp_path / "e.npz") as data:
        arrays = {k: data[k] for k in data.files}
    arrays["k"] = arrays["k"] * 2.0  # a valid NPZ, the manifest left as it was
    np.savez(tmp_path / "e.npz", **arrays)
    with caplog.at_level(logging.WARNING, logger="axlewhine.cache"):
        out = entry(tmp_path, compute)
    assert "content does not match its digest" in caplog.text and str(tmp_path / "e.npz") in caplog.text
    assert len(calls) == 2 and out["k"][1, 2] == 5.0


@pytest.mark.parametrize("change, message", [
    ({"code": "c2"}, "stale code digest"),
    ({"key": "b" * 64}, "made for key"),
])
def test_stale_code_or_other_key_is_recomputed(tmp_path, compute, calls, caplog, change, message):
    entry(tmp_path, compute)
    with caplog.at_level(logging.WARNING, logger="axlewhine.cache"):
        entry(tmp_path, compute, **change)
    assert message in caplog.text and len(calls) == 2


def test_an_entry_without_manifest_is_recomputed(tmp_path, compute, calls, caplog):
    np.savez(tmp_path / "e.npz", k=np.zeros((2, 3)), n=np.array(7))  # the old cache format
    with caplog.at_level(logging.WARNING, logger="axlewhine.cache"):
        out = entry(tmp_path, compute)
    assert "no manifest" in caplog.text and len(calls) == 1 and out["k"][0, 1] == 1.0


def test_digests():
    a = {"x": np.arange(3.0)}
    assert cache.content_digest(a) == cache.content_digest({"x": np.arange(3.0)})
    assert cache.content_digest(a) != cache.content_digest({"x": np.arange(3.0).reshape(3, 1)})
    assert cache.content_digest(a) != cache.content_digest({"y": np.arange(3.0)})
    assert source_digest([cache.__file__]) != source_digest([__file__])


def _slow_entry(folder: str, started) -> None:
    """Read the entry of ``folder``, computing it slowly (1 s) and counting each computation
    in ``computed.txt``; ``started`` is set once this process asks for the entry."""
    def compute():
        with open(f"{folder}/computed.txt", "a") as f:
            f.write("1\n")
        time.sleep(1.0)
        return {"k": np.arange(4.0)}
    started.set()
    np.testing.assert_array_equal(cache.cached(f"{folder}/e.npz", KEY, "c1", compute)["k"], np.arange(4.0))


def test_concurrent_jobs_compute_a_shared_entry_once(tmp_path):
    """Two processes asking for one missing entry: the second waits on the first's lock and
    reads its entry (one computation, both get the arrays)."""
    ctx = multiprocessing.get_context("fork")
    first_started = ctx.Event()
    first = ctx.Process(target=_slow_entry, args=(str(tmp_path), first_started))
    first.start()
    assert first_started.wait(10)
    time.sleep(0.2)   # the first holds the lock and computes for 1 s
    second = ctx.Process(target=_slow_entry, args=(str(tmp_path), ctx.Event()))
    second.start()
    for p in (first, second):
        p.join(30)
        assert p.exitcode == 0
    assert (tmp_path / "computed.txt").read_text() == "1\n"
