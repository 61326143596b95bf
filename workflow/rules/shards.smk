# Heavy studies run as many jobs (shards) of `shards.*` units each; a gather rule concatenates
# the shards, in order, into the table one job would write (the units are independent:
# per-parameter sweeps, per-seed random streams), so results do not depend on the shard size.
SHARDS = config["shards"]


def shard_starts(count, size):
    """First index of each shard of ``size`` units out of ``count`` (the last may be shorter)."""
    return list(range(0, count, size))


def shard(items, start, size):
    """The units of the shard that begins at ``start``."""
    return list(items)[int(start) : int(start) + size]
