"""Figure rules (workflow/rules/figures.smk): each named output, a figure or Markdown table of
fastcdpr.workflow.figures, made from the rule's inputs."""

from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.figures import make

log = log_to(snakemake.log[0])
inputs = set(snakemake.input)


def locate(path: str) -> str:
    if path not in inputs:
        raise KeyError(f"{path} is not an input of rule {snakemake.rule}")
    return path


for name, out in snakemake.output.items():  # names as the rule writes them: {phi}, {robot} of its job
    make(name.format(**dict(snakemake.wildcards.items())), out, locate)
    log.info("wrote %s", out)
