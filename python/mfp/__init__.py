"""mfp: metric finite points (anisotropic point clouds, the finite point method, adaptive
refinement). docs/python.md describes the functions; the extension module is mfp._mfp."""
try:
    import numpy  # noqa: F401 (the module's arrays are numpy arrays)
except ImportError:
    # An interpreter other than Debian's python3 (a pyenv build of the same version, say)
    # finds Debian's numpy where scripts/install-deps.sh installed it.
    import sys

    sys.path.append("/usr/lib/python3/dist-packages")
    import numpy  # noqa: F401

from ._mfp import *  # noqa: F401,F403
from ._mfp import __version__  # noqa: F401
