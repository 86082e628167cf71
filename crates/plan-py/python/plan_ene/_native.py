"""Which build of the native module ``plan_ene._plan_ene`` this package runs.

The wheel carries two builds of one Rust crate: ``_plan_ene`` beside this
file (the classic tasks and LunarLander, Box2D built in) and
``_with_mujoco/_plan_ene`` (the same, plus the MuJoCo tasks), which links
MuJoCo's library from the ``mujoco`` wheel beside the package. The second
is loaded, under the first one's name, when ``mujoco==3.17.0`` is
installed (``pip install 'plan-ene[mujoco]'``); otherwise the first, and
:data:`mujoco_missing` says why the MuJoCo tasks are not here. Either way
the rest of the package imports ``plan_ene._plan_ene`` as usual.
"""

from __future__ import annotations

import importlib.machinery
import importlib.metadata
import importlib.util
import sys
from pathlib import Path

#: The MuJoCo release the MuJoCo build links.
MUJOCO_VERSION = "3.17.0"
_NAME = "plan_ene._plan_ene"
_EXTRA = f"pip install 'plan-ene[mujoco]' (MuJoCo {MUJOCO_VERSION}'s wheel)"


def _mujoco_build():
    """The path of the MuJoCo build, or why it cannot load here."""
    try:
        found = importlib.metadata.version("mujoco")
    except importlib.metadata.PackageNotFoundError:
        return None, f"the MuJoCo tasks need MuJoCo's library: {_EXTRA}"
    if found != MUJOCO_VERSION:
        return None, f"the MuJoCo tasks need mujoco=={MUJOCO_VERSION}, and mujoco {found} is installed: {_EXTRA}"
    builds = sorted((Path(__file__).parent / "_with_mujoco").glob("_plan_ene*.so"))
    if not builds:
        return None, (
            "this build of plan_ene has no MuJoCo module: build the wheel with "
            "`cargo xtask wheel` (crates/plan-py/README.md)"
        )
    return builds[0], None


def _load():
    path, why = _mujoco_build()
    if path is not None:
        loader = importlib.machinery.ExtensionFileLoader(_NAME, str(path))
        spec = importlib.util.spec_from_file_location(_NAME, path, loader=loader)
        try:
            module = importlib.util.module_from_spec(spec)
        except ImportError as e:
            why = f"the MuJoCo build of plan_ene did not load ({e}): {_EXTRA}"
        else:
            # What the import system does for a submodule it loads.
            sys.modules[_NAME] = module
            spec.loader.exec_module(module)
            setattr(sys.modules[__package__], "_plan_ene", module)
            _models_from_gymnasium(module)
            return module, None
    return importlib.import_module(_NAME), why


def _models_from_gymnasium(module):
    """The MuJoCo tasks read gymnasium's own model files, when it is
    installed (its ``envs/mujoco/assets``)."""
    spec = importlib.util.find_spec("gymnasium")
    if spec is not None and spec.origin is not None:
        module.set_mujoco_dir(str(Path(spec.origin).parent / "envs" / "mujoco"))


native, mujoco_missing = _load()
#: Every task's engine and whether this build has it, by id.
ENGINES = {task: (engine, built_in) for task, engine, built_in in native.TASKS}


def require(env_id):
    """Raises what keeps task ``env_id`` from this build: ``PlanError`` (a
    ``ValueError``) for an unknown id, ``ImportError`` naming what to install for a task
    whose engine is missing."""
    if env_id not in ENGINES:
        raise native.PlanError(f"unknown environment {env_id!r}; native ones: {', '.join(ENGINES)}")
    engine, built_in = ENGINES[env_id]
    if built_in:
        return
    if engine == "MuJoCo":
        raise ImportError(f"plan_ene/{env_id}: {mujoco_missing}")
    raise ImportError(f"plan_ene/{env_id} runs on {engine}, which this build of plan_ene was made without")
