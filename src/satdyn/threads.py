"""BLAS threads where satdyn's own kernels run.

satdyn's numerical work is batches of small matrices: 6x6 frequency
responses and their singular values, 3x3 rotations, eigenvalues of small
state matrices, thousands at a time. A BLAS library splitting each of them
over threads costs more than it gives, the more so on a loaded machine (on 2
shared cores, OpenBLAS's default of 2 threads made a batched 1000 x 6 x 6
product 35 times slower than one thread), and a Dask worker's threads on top
of its tasks' oversubscribe the cores. numpy, scipy and slycot each bring
their own OpenBLAS, so one environment variable set after the start does not
reach all three; `threadpoolctl <https://github.com/joblib/threadpoolctl>`_
sets every BLAS library loaded in the process.

The kernels run with :func:`blas_threads` threads: 1 unless the environment
variable ``SATDYN_BLAS_THREADS`` says otherwise (an integer >= 1, or
``default`` to leave the libraries' own setting). The setting applies to the
Monte Carlo chunks (serial or on Dask workers, where the workers' processes
times their threads times this number should not exceed the cores:
:func:`satdyn.uncertain.monte_carlo` runs one thread per worker process),
building a model (``build_model``, its dense direct and inverse models), the
batched builds and their responses, singular values and poles, and a model's
structured frequency response. The library's setting is restored
when a kernel returns. :func:`limited_blas` applies it to any block of code.
"""

from __future__ import annotations

import functools
import os
from contextlib import contextmanager

from .errors import SettingError

__all__ = ["ENVIRONMENT_VARIABLE", "blas_threads", "limited_blas", "blas_kernel"]

#: The environment variable that overrides the BLAS threads of satdyn's kernels.
ENVIRONMENT_VARIABLE = "SATDYN_BLAS_THREADS"

_controller = None


def blas_threads() -> int | None:
    """The BLAS threads satdyn's kernels use: ``SATDYN_BLAS_THREADS``, default 1; ``None`` for ``default``.

    Raises
    ------
    SettingError
        If the variable is neither an integer >= 1 nor ``default``.

    Examples
    --------
    >>> blas_threads()  # doctest: +SKIP
    1
    """
    text = os.environ.get(ENVIRONMENT_VARIABLE, "").strip()
    if not text:
        return 1
    if text.lower() == "default":
        return None
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise SettingError(f"{ENVIRONMENT_VARIABLE} must be an integer >= 1 or 'default'; got {text!r}")
    return value


@contextmanager
def limited_blas(threads: int | None | str = "environment"):
    """Run a block with ``threads`` BLAS threads in every BLAS library loaded (default: :func:`blas_threads`).

    ``None`` leaves the libraries as they are. The previous setting is restored on exit.

    Examples
    --------
    >>> import numpy as np
    >>> with limited_blas(1):
    ...     x = np.ones((100, 6, 6)) @ np.ones((100, 6, 6))
    """
    n = blas_threads() if threads == "environment" else threads
    if n is None:
        yield
        return
    with _threadpools().limit(limits=int(n), user_api="blas"):
        yield


def blas_kernel(function):
    """Decorate a function to run under :func:`limited_blas`."""

    @functools.wraps(function)
    def run(*args, **kwargs):
        with limited_blas():
            return function(*args, **kwargs)

    return run


def _threadpools():
    """The BLAS libraries of this process, inspected once (inspecting them costs milliseconds)."""
    global _controller
    if _controller is None:
        import scipy.linalg  # noqa: F401 - scipy's OpenBLAS, loaded before the inspection
        from threadpoolctl import ThreadpoolController

        _controller = ThreadpoolController()
    return _controller
