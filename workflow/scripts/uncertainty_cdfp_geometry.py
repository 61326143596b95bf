"""Rule uncertainty_cdfp_geometry: the adopted CDFP geometry refitted with one parameter at an
end of its profile range, as a fit table the CDFP rules read."""

from fastcdpr.io import read_parquet, write_parquet
from fastcdpr.logs import log_to
from fastcdpr.studies.cdfp import adopted_geometry
from fastcdpr.uncertainty import fit_table, profile_end_geometry

log = log_to(snakemake.log[0])
p = snakemake.params
w = snakemake.wildcards
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
adopted = adopted_geometry(p.geometry, read_parquet(fit)[0] if fit else None)
geometry = profile_end_geometry(adopted, read_parquet(snakemake.input.profiles)[0], w.parameter, w.point, p.cost_ratio)
log.info("adopted geometry: %s\n%s at the %s end of its range: %s", adopted, w.parameter, w.point, geometry)
write_parquet(fit_table(geometry), snakemake.output[0], dict(p.items()) | {"parameter": w.parameter, "point": w.point})
