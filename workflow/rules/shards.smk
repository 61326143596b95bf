# Heavy studies run as many jobs (shards) of `shards.*` units each; a gather rule concatenates
# the shards, in order, into the table one job would write (fastcdpr.shards), so results do
# not depend on the shard size.
from fastcdpr.shards import seed_study_shard, shard, shard_rows, shard_starts
from fastcdpr.work_estimate import n_arange

SHARDS = config["shards"]
