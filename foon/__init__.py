"""Not the Python module: foon/ is the C++ library's folder. Python finds it as a package
when it is run from the repository's root, which would give an empty module. So this file
hands the import on to the built module (foon.*.so): one elsewhere on sys.path (PYTHONPATH,
or python3-foon installed), else the one make builds into build/python; and when there is
none, it says how to get one.
"""
import importlib.machinery
import importlib.util
import os
import sys

_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_real_root = os.path.realpath(_root)
_build_python = os.path.join(os.environ.get("FOON_BUILD", os.path.join(_root, "build")), "python")


def _elsewhere():
    # Every folder of sys.path but this repository's root, however it is named (a symbolic
    # link to it would find this file again), then make's build folder.
    paths = [p for p in sys.path if os.path.realpath(p or ".") != _real_root]
    paths.append(_build_python)
    return importlib.machinery.PathFinder.find_spec(__name__, paths)


_spec = _elsewhere()
if _spec is None or _spec.origin is None or not _spec.origin.endswith(tuple(importlib.machinery.EXTENSION_SUFFIXES)):
    raise ImportError(
        "foon: the Python module is not built: run `make` in " + _root + " (it builds build/python/foon*.so),"
        " then PYTHONPATH=" + _build_python + " python3; or install the package python3-foon"
    )
_module = importlib.util.module_from_spec(_spec)
sys.modules[__name__] = _module
_spec.loader.exec_module(_module)
