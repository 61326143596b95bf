from pathlib import Path

import pytest
import yaml

from fastcdpr.mechanisms.ufm import UFM

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def config() -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="session")
def preliminary(config) -> UFM:
    """The preliminary design of the ufm paper with the config's load."""
    return UFM.from_config(config["ufm"]["model"], config["ufm"]["designs"]["preliminary"])


@pytest.fixture(scope="session")
def optimised(config) -> UFM:
    """The paper's optimised design with the config's load."""
    return UFM.from_config(config["ufm"]["model"], config["ufm"]["designs"]["optimised_paper"])
