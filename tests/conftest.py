"""Test-session settings: the FE disk cache in a temporary folder, never the user's."""

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_cache_dir(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("BLADESHAFT_CACHE_DIR", str(tmp_path_factory.mktemp("bladeshaft-cache")))
    yield
    mp.undo()
