# fastcdpr: reproduce the three FAST cable-mechanism papers. `snakemake -c2` builds everything.
from snakemake.utils import min_version

min_version("9.0")


# Snakemake reports a YAML syntax error in its config file without file or line: check first.
from fastcdpr.config_files import check_syntax

check_syntax(["config/config.yaml"])


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/ufm.smk"
include: "workflow/rules/aas.smk"
include: "workflow/rules/cdfp.smk"
include: "workflow/rules/cdfp_aux.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        rules.scorecard.output,
        TARGETS,
