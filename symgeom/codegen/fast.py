"""The optional numba fast path.

Every generated function ``f`` comes with ``f_fast``: the *same* CSE lines as ``f``, printed by the
same printer, inside an elementwise loop ``_f_loop``; the shared runtime compiles it lazily with
``numba.njit(error_model='numpy')`` on first use (``symgeom.generated.runtime.jit``, once per loop;
single-threaded, no ``fastmath``, so results agree with the NumPy function to rounding) and runs
it (``runtime.elementwise``).  numba is an optional dependency (extra ``fast``); without it
``f_fast`` simply calls ``f``.  The loop is plain Python, so it can also be run uncompiled on small
arrays, which the tests do to check it without numba.

This module holds the generator-side pieces: the loop's variable naming and the availability probe.

Examples
--------
>>> loop_names(['h_x', 'kappa'], ['f'], params=['kappa'])['params']
['kappa']
>>> isinstance(numba_available(), bool)
True
"""

from __future__ import annotations

import importlib.util

__all__ = ["numba_available", "loop_names", "fast_function"]


def numba_available() -> bool:
    """True when numba can be imported (checked without importing it).

    Returns
    -------
    bool
    """
    return importlib.util.find_spec("numba") is not None


def loop_names(inputs, outputs, params=()) -> dict:
    """Names of the arguments of a generated loop: ``_a_<input>`` and ``_o_<output>``, the input
    positions (``index``) and the parameters that a second loop ``_<name>_loop_p`` takes as
    scalars (hoisted out of the loop, so that the loop vectorises when they are single values).

    Parameters
    ----------
    inputs : iterable of str
        The function's input names, in order.
    outputs : iterable of str
        Its output names.
    params : iterable of str, optional
        The inputs that may be passed as scalars.

    Returns
    -------
    dict
        ``arrays``, ``outs``, ``index`` and ``params``.

    Examples
    --------
    >>> loop_names(["x", "k"], ["f"], params=["k"])["params"]
    ['k']
    """
    inputs = list(inputs)
    return {"arrays": [f"_a_{n}" for n in inputs], "outs": [f"_o_{n}" for n in outputs],
            "index": {n: k for k, n in enumerate(inputs)}, "params": [p for p in params if p in inputs]}


def fast_function(module, name: str):
    """The fast variant of generated function ``name`` in ``module`` (``name + '_fast'``).

    Parameters
    ----------
    module : module
        A generated module.
    name : str
        One of its functions.

    Returns
    -------
    callable

    Raises
    ------
    AttributeError
        If the module was generated without the fast path.
    """
    return getattr(module, f"{name}_fast")
