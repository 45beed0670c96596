"""evonav: mazes, a Khepera-like robot in Box2D, CPNC and FFNC controllers, episodes and batch evaluation.

The installed package re-exports the compiled module (evonav/evonav.*.so) under the name evonav, as the build tree's
module is imported (PYTHONPATH=BUILD/python).
"""
from .evonav import *  # noqa: F401,F403
from .evonav import __doc__, __version__  # noqa: F401
