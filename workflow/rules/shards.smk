# Heavy studies run as many jobs (shards) of `shards.*` units each; a gather rule concatenates
# the shards, in order, into the table one job would write (fastcdpr.workflow.shards), so results do
# not depend on the shard size. Each shard job's params are the whole study's plus its
# `shard` key (shard_key: its units), which the gather drops from the provenance.
from fastcdpr.workflow.shards import shard_key, shard_starts
from fastcdpr.core.work_limits import n_arange

SHARDS = config["shards"]
