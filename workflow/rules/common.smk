# Config validation (before any job) and helpers shared by the rules.
from snakemake.utils import validate

from fastcdpr.config import check_config

validate(config, schema="../schemas/config.schema.yaml")
check_config(config)

# Every figure that `rule all` builds; each study's rules file appends its own.
FIGURES = []


def figure(name):
    """Path of a regenerated paper figure, registered for `rule all`."""
    path = f"results/figures/{name}.png"
    FIGURES.append(path)
    return path
