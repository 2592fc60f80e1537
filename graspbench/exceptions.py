"""Exceptions of graspbench: one base class, one subclass per kind of failure.

Library errors (qhull, solvers, pinocchio) never leak: they are re-raised as one of these,
``raise SolverError(...) from error``, so the caller sees graspbench's vocabulary.
"""

from __future__ import annotations


class GraspbenchError(Exception):
    """Base class of every error raised by graspbench."""


class ContactSetError(GraspbenchError, ValueError):
    """A contact set was built from bad input: the message names the field, index and value."""


class MethodNotFound(GraspbenchError, LookupError):
    """An unknown force-closure check was asked for: the message lists the installed ones."""


class OptionError(GraspbenchError, TypeError):
    """A check was given an unknown option or an option value out of range."""


class SolverError(GraspbenchError, RuntimeError):
    """A solver (Clarabel, HiGHS, qhull, ...) raised unexpectedly; the original is ``__cause__``."""


class ProblemTooLarge(GraspbenchError, ValueError):
    """A check refuses an input whose size would exhaust time or memory (names the count)."""


class ConfigError(GraspbenchError, ValueError):
    """An experiment or scenario file is invalid: names the file, key path and accepted values."""


class ResultsError(GraspbenchError, ValueError):
    """A results folder or table is missing, unreadable or lacks columns: names the file."""


class OutputLocked(GraspbenchError, RuntimeError):
    """Another run holds the output folder: the message names its pid and start time."""


class ModelError(GraspbenchError, ValueError):
    """A robot, hand, object or mesh could not be loaded or is invalid."""


class PlanningError(GraspbenchError, RuntimeError):
    """The grasp planner was misused (a planner that merely finds no grasp returns a result)."""


__all__ = [
    "ConfigError",
    "ContactSetError",
    "GraspbenchError",
    "MethodNotFound",
    "ModelError",
    "OptionError",
    "OutputLocked",
    "PlanningError",
    "ProblemTooLarge",
    "ResultsError",
    "SolverError",
]
