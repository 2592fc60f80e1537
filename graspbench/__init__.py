"""graspbench: force-closure checks compared honestly, and an HRP-style humanoid grasp planner.

>>> import graspbench as gb
>>> cs = gb.ContactSet(positions, normals, friction=0.5)
>>> q = gb.evaluate(cs, method="socp")
>>> q.force_closure, q.margin
"""

from __future__ import annotations

from graspbench.contacts import ContactBatch, ContactSet
from graspbench.exceptions import (
    ConfigError,
    ContactSetError,
    GraspbenchError,
    MethodNotFound,
    ModelError,
    OptionError,
    PlanningError,
    ProblemTooLarge,
    SolverError,
)
from graspbench.methods import (
    BatchQuality,
    available_methods,
    describe_methods,
    evaluate,
    evaluate_batch,
)
from graspbench.quality import Quality, Residual

__version__ = "0.1.0"

__all__ = [
    "BatchQuality",
    "ConfigError",
    "ContactBatch",
    "ContactSet",
    "ContactSetError",
    "GraspbenchError",
    "MethodNotFound",
    "ModelError",
    "OptionError",
    "PlanningError",
    "ProblemTooLarge",
    "Quality",
    "Residual",
    "SolverError",
    "SolverError",
    "available_methods",
    "describe_methods",
    "evaluate",
    "evaluate_batch",
]
