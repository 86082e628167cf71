"""Arrays as the Rust side reads them in place: C order, aligned, of the
dtype it takes. An array that already is one is passed as it is (no copy);
any other is converted once, here."""

import numpy as np


def c_array(a, dtype):
    """``a`` as a C-contiguous, aligned array of ``dtype`` (itself when it
    already is one)."""
    return np.require(a, dtype=dtype, requirements=["C_CONTIGUOUS", "ALIGNED"])
