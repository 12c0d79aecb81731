"""Shared set-up of the module's tests: the clusterlab command (CLUSTERLAB,
set by ctest) and the shared scenes (../shared/scenes, skipped when absent)."""

import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("CLUSTERLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SHARED_SCENES = os.path.join(SOURCE_DIR, "..", "shared", "scenes")


@pytest.fixture(scope="session")
def command():
    path = os.environ.get("CLUSTERLAB")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("CLUSTERLAB does not name the clusterlab command (ctest sets it)")
    return path


def run(command, *arguments):
    """Runs the command; its output is shown when it fails."""
    done = subprocess.run([command, *arguments], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"{' '.join([command, *arguments])}\n{done.stdout}\n{done.stderr}"
    return done


def shared_scene(name):
    path = os.path.join(SHARED_SCENES, name + ".glb")
    if not os.path.isfile(path):
        pytest.skip(f"shared scene {path} is absent")
    return path


# Small images: the tests check tables and clusters, not timings.
SMALL = ["--width", "64", "--height", "48", "--no-images", "--repeat", "1"]
