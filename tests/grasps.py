"""Reference grasps shared by several test files."""

from __future__ import annotations

import numpy as np

#: seven frictionless contacts on the unit box [-0.5, 0.5]^3 in form closure (inward normals)
FORM_CLOSURE_BOX_P = np.array(
    [
        [0.5, -0.4, 0.4],
        [-0.5, -0.1, -0.2],
        [-0.3, 0.5, -0.2],
        [0.0, -0.5, 0.4],
        [0.2, -0.1, 0.5],
        [-0.1, 0.3, -0.5],
        [-0.1, 0.1, -0.5],
    ]
)
FORM_CLOSURE_BOX_N = np.array(
    [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1], [0, 0, 1]], dtype=float
)
