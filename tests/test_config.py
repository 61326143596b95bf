"""Config validation: the schema and the cross-key checks name the offending key."""

import copy
import pytest
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from fastcdpr.config import ConfigError, check_config
from tests.conftest import SCHEMA, edited



def test_default_config_is_valid(config):
    c = copy.deepcopy(config)
    validate(c, SCHEMA)
    check_config(c)


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("ufm", "model", "mass_kg"), -3000.0, "mass_kg"),
        (("ufm", "model", "mass_kg"), "heavy", "mass_kg"),
        (("ufm", "model", "gravity"), KeyError, "gravity"),
        (("ufm", "model", "masss_kg"), 1.0, "masss_kg"),
        (("ufm", "phimax", "pso", "n_particles"), 2.5, "n_particles"),
        (("ufm", "designs", "preliminary", "z_p"), 1.0, "z_p"),
    ],
)
def test_schema_rejects_and_names_the_key(config, path, value, named):
    with pytest.raises(WorkflowError, match=named):
        validate(edited(config, path, value), SCHEMA)


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("ufm", "bounds", "r"), [3.5, 2.5], r"ufm\.bounds\.r: lower bound"),
        (("ufm", "model", "tension_min_N"), 20000.0, r"ufm\.model\.tension_min_N"),
        (("ufm", "phimax", "tolerance_deg"), 1.0, r"ufm\.phimax\.tolerance_deg"),
    ],
)
def test_cross_key_checks_name_the_key(config, path, value, named):
    with pytest.raises(ConfigError, match=named):
        check_config(edited(config, path, value))
