"""The plain-Python twins of the compiled simulator: readable, slow, and the specification
the kernel is tested against. Nothing that ``gym.make`` runs imports them.

- :func:`hydro_env.reference.run_reference` (:mod:`hydro_env.reference.loop`): the closed
  loop one tick at a time (sensors, impedance rule, EDOBC, plant RK4 substeps);
- :class:`hydro_env.reference.edobc.Edobc`: the EDOBC observer and backstepping law of the
  paper's Eqs. 27-49.

``tests/test_kernel.py`` and ``tests/test_edobc.py`` hold the compiled paths to them.
"""

from .loop import run_reference

__all__ = ["run_reference"]
