"""Small constants shared by the hot paths of the ellipsoid and socp checks (not a check)."""

from __future__ import annotations

import numpy as np

#: ``(r @ SKEW).reshape(..., 3, 3)`` is the cross-product matrix ``[r]x`` (one matmul instead of
#: six element assignments), so ``[r]x @ u = r x u``.
SKEW = np.zeros((3, 9))
SKEW[2, 1], SKEW[1, 2] = -1.0, 1.0
SKEW[2, 3], SKEW[0, 5] = 1.0, -1.0
SKEW[1, 6], SKEW[0, 7] = -1.0, 1.0
SKEW.setflags(write=False)
