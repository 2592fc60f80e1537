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


def support_from_scratch(cs, u):
    """h_i(u) = v.n + sqrt(mu^2 |v_t|^2 + (gamma mu_t u_t.n)^2), v = u_f + gamma u_t x r.

    Each contact cone's support function at the wrench direction ``u``, written out once and
    apart from the checks' code: the independent re-check of separating-direction certificates.
    """
    u = np.asarray(u, dtype=float)
    out = []
    for i in range(cs.m):
        n = cs.normals[i]
        r = cs.positions[i] - cs.center
        v = u[:3] + cs.torque_scale * np.cross(u[3:], r)
        vt = v - (v @ n) * n
        quad = cs.friction[i] ** 2 * (vt @ vt)
        if cs.torsional_friction is not None:
            quad += (cs.torque_scale * cs.torsional_friction[i] * (u[3:] @ n)) ** 2
        out.append(v @ n + np.sqrt(quad))
    return np.array(out)
