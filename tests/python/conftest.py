"""Shared fixtures: the repository's files, a scratch folder, and forward_ci's plan (planned once)."""

import os
import pathlib
import tempfile

import pytest

import tiltwing

SOURCE = pathlib.Path(os.environ.get("TILTWING_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
FORWARD_CI = SOURCE / "scenarios" / "forward_ci.yaml"


def pytest_configure(config):
    # ctest hands every test TEST_TMPDIR; keep pytest's temporaries there too
    root = os.environ.get("TEST_TMPDIR")
    if root and not config.option.basetemp:
        os.makedirs(root, exist_ok=True)
        config.option.basetemp = tempfile.mkdtemp(prefix="python_api_", dir=root)


@pytest.fixture(scope="session")
def scenario():
    return tiltwing.load_scenario(str(FORWARD_CI))


@pytest.fixture(scope="session")
def planned(scenario):
    return tiltwing.plan(scenario)


def scenario_text(*replace):
    """forward_ci.yaml with its model by absolute path and the given (old, new) text replacements."""
    text = FORWARD_CI.read_text()
    text = text.replace("aircraft: ../models/vahana.xml", f"aircraft: {SOURCE / 'models' / 'vahana.xml'}")
    for old, new in replace:
        assert old in text, old
        text = text.replace(old, new)
    return text
