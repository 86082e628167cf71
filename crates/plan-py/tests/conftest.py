"""Shared fixtures: the data sets and the `plan` CLI (built by
`cargo xtask test-python`, which sets PLAN_CLI and PLAN_ENE_NO_SKIP so
that nothing skips in CI)."""

import os
import shutil

import pytest
from sklearn.datasets import load_iris


@pytest.fixture(scope="session")
def iris():
    return load_iris(return_X_y=True)


@pytest.fixture(scope="session")
def plan_cli():
    path = os.environ.get("PLAN_CLI") or shutil.which("plan")
    if not path:
        reason = "no `plan` CLI: set PLAN_CLI (cargo xtask test-python does) or put `plan` on PATH"
        if os.environ.get("PLAN_ENE_NO_SKIP"):
            pytest.fail(reason)
        pytest.skip(reason)
    return path


@pytest.fixture
def mujoco():
    """Skips (fails under PLAN_ENE_NO_SKIP) where the MuJoCo build of the
    module cannot load: without ``mujoco==3.17.0``, or a wheel without it."""
    from plan_ene import _native

    if _native.mujoco_missing:
        if os.environ.get("PLAN_ENE_NO_SKIP"):
            pytest.fail(_native.mujoco_missing)
        pytest.skip(_native.mujoco_missing)
