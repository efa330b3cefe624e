"""satdyn's kernels run with the BLAS threads of SATDYN_BLAS_THREADS (default 1), in every BLAS library."""

from __future__ import annotations

import numpy as np
import pytest
import threadpoolctl

import satdyn
from satdyn.errors import SettingError
from satdyn.threads import ENVIRONMENT_VARIABLE, blas_kernel, blas_threads, limited_blas


def blas_counts() -> list[int]:
    return [lib["num_threads"] for lib in threadpoolctl.threadpool_info() if lib["user_api"] == "blas"]


@blas_kernel
def seen_by_a_kernel() -> list[int]:
    return blas_counts()


def test_kernels_use_one_thread_by_default_and_restore_the_setting(monkeypatch):
    monkeypatch.delenv(ENVIRONMENT_VARIABLE, raising=False)
    with threadpoolctl.threadpool_limits(2, user_api="blas"):
        before = blas_counts()
        assert seen_by_a_kernel() == [1] * len(before)
        assert blas_counts() == before


@pytest.mark.parametrize(("text", "expected"), [("", 1), ("3", 3), (" 2 ", 2), ("default", None), ("DEFAULT", None)])
def test_the_environment_variable_overrides(monkeypatch, text, expected):
    monkeypatch.setenv(ENVIRONMENT_VARIABLE, text)
    assert blas_threads() == expected


def test_default_leaves_the_libraries_alone(monkeypatch):
    monkeypatch.setenv(ENVIRONMENT_VARIABLE, "default")
    with threadpoolctl.threadpool_limits(2, user_api="blas"):
        assert seen_by_a_kernel() == blas_counts()


@pytest.mark.parametrize("text", ["0", "-1", "two", "1.5"])
def test_a_bad_value_is_refused_with_its_name(monkeypatch, text):
    monkeypatch.setenv(ENVIRONMENT_VARIABLE, text)
    with pytest.raises(SettingError, match=f"SATDYN_BLAS_THREADS must be an integer >= 1 or 'default'; got '{text}'"):
        blas_threads()


def test_limited_blas_takes_a_number():
    with limited_blas(1):
        assert set(blas_counts()) == {1}
    with limited_blas(None):
        pass


def test_the_models_kernels_run_limited(monkeypatch, examples):
    import satdyn.core.frequency as frequency

    seen = []
    original = frequency.direct_response

    def spy(*args, **kwargs):
        seen.append(blas_counts())
        return original(*args, **kwargs)

    monkeypatch.delenv(ENVIRONMENT_VARIABLE, raising=False)
    monkeypatch.setattr("satdyn.model.direct_response", spy)
    model = satdyn.build_model(satdyn.load(examples / "Spacecraft1.yaml"))
    with threadpoolctl.threadpool_limits(2, user_api="blas"):
        model.singular_values(np.logspace(-1, 2, 5))
    assert seen and all(set(counts) == {1} for counts in seen)
