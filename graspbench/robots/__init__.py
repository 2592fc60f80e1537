"""Robot and hand models: pinocchio kinematics, IK, python-fcl collision, rendering.

``load(name)`` gives a :class:`Robot` for ``hdh``, ``allegro``, ``talos_hdh``, ``talos_allegro``
or ``floating_hdh``; see :mod:`graspbench.robots.model` for the frame conventions (palm frame
z = approach direction out of the palm).
"""

from __future__ import annotations

from graspbench.robots.model import Coupling, Robot, available, load

__all__ = ["Coupling", "Robot", "available", "load"]
