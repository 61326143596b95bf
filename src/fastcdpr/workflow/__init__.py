"""Workflow support, used only by the Snakefile, its rules and scripts: config reading and
checks, work estimates, shards, logs, costs, the report, the uncertainty reruns, the
scorecard engine and the figures by rule."""
