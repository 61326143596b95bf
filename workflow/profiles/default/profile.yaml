# Execution settings (not analysis parameters): used by `snakemake` from the repository root.
cores: 2
default-resources:
  mem_mb: 2048  # every rule is designed to stay under 2 GiB (see benchmarks/)
printshellcmds: true
