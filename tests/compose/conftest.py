import pytest

from composetestlib import ROOT


def pytest_configure(config):
    config.addinivalue_line("markers", "docker: needs a reachable Docker engine (skipped without one)")


@pytest.fixture(scope="session")
def compose_doc() -> dict:
    import yaml

    return yaml.safe_load((ROOT / "compose.yaml").read_text())
