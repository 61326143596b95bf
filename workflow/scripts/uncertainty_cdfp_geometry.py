"""Rule uncertainty_cdfp_geometry: the adopted CDFP geometry refitted with each parameter at each
end of its profile range, as fit tables the CDFP rules read."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.study import adopted_geometry
from fastcdpr.workflow.uncertainty import fit_table, profile_end_geometry

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
adopted = adopted_geometry(p.geometry, read_parquet(fit)[0] if fit else None)
profiles = read_parquet(snakemake.input.profiles)[0]
log.info("adopted geometry: %s", adopted)
for (parameter, point), path in zip(p.runs, snakemake.output, strict=True):
    geometry = profile_end_geometry(adopted, profiles, parameter, point, p.cost_ratio)
    log.info("%s at the %s end of its range: %s", parameter, point, geometry)
    write_parquet(fit_table(geometry), path,
                  {"geometry": p.geometry, "cost_ratio": p.cost_ratio, "parameter": parameter, "point": point})
