# Config validation (before any job) and helpers shared by the rules.
from snakemake.utils import validate

from fastcdpr.config import check_config

validate(config, schema="../schemas/config.schema.yaml")
check_config(config)

# Every final product that `rule all` builds (figures, reports); the rules files register theirs.
TARGETS = []


def target(path):
    """Register ``path`` for `rule all` and return it."""
    TARGETS.append(path)
    return path


def figure(name):
    """Path of a regenerated paper figure, registered for `rule all`."""
    return target(f"results/figures/{name}.png")
