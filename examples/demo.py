"""A small demo: three classic grasps through every installed force-closure check."""

from __future__ import annotations

import numpy as np

import graspbench as gb


def grasps() -> dict[str, gb.ContactSet]:
    """Three textbook grasps on a 5 cm sphere and a 10 cm cube."""
    r = 0.05
    th = 2 * np.pi * np.arange(3) / 3
    ring = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * r
    antipodal = np.array([[r, 0, 0], [-r, 0, 0]])
    one_face = np.array([[0.02, 0.02, 0.05], [-0.02, 0.02, 0.05], [0.0, -0.02, 0.05]])
    return {
        "three fingers at 120 deg (mu 0.5)": gb.ContactSet(ring, -ring, friction=0.5),
        "two antipodal point contacts": gb.ContactSet(antipodal, -antipodal, friction=0.5),
        "two antipodal soft fingers": gb.ContactSet(
            antipodal, -antipodal, friction=0.5, model="soft", torsional_friction=0.01
        ),
        "cube held on its top face only": gb.ContactSet(
            one_face, np.tile([0.0, 0.0, -1.0], (3, 1)), friction=0.5
        ),
    }


def main() -> None:
    """Print each check's verdict and margin on each grasp."""
    methods = gb.available_methods()
    for name, cs in grasps().items():
        print(f"\n{name}: {cs}")
        for method in methods:
            q = gb.evaluate(cs, method=method)
            print(
                f"  {method:14s} force_closure={q.force_closure!s:5s} margin={q.margin:+.4f}"
                f"  status={q.status:15s} {q.solve_time * 1e6:8.1f} us"
            )


if __name__ == "__main__":
    main()
