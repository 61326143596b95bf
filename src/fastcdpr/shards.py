"""Heavy studies split into independent jobs ("shards") of a fixed number of units (parameters,
seeds); concatenating the shards' tables in order gives the table of one job, because every unit
is computed on its own (one parameter's sweep, one seed's random stream)."""


def shard_starts(count: int, size: int) -> list[int]:
    """First index of each shard of ``size`` units out of ``count`` (the last may be shorter)."""
    if size < 1:
        raise ValueError(f"shard size must be at least 1, got {size}")
    return list(range(0, count, size))


def shard(items, start: int | str, size: int) -> list:
    """The units of the shard that begins at index ``start`` (a wildcard string is fine)."""
    return list(items)[int(start) : int(start) + size]


def seed_study_shard(settings: dict, start: int | str, size: int) -> dict:
    """``ufm.disturbance`` settings whose seed study runs only the seeds of one shard: the
    study's seeds are ``seed`` .. ``seed + seed_study.seeds - 1``."""
    study = settings["seed_study"]
    seeds = shard(range(settings["seed"], settings["seed"] + study["seeds"]), start, size)
    return settings | {"seed": seeds[0], "seed_study": study | {"seeds": len(seeds)}}


def shard_rows(start: int | str, size: int, count: int) -> list[int]:
    """[first, stop) of the shard that begins at row ``start`` of ``count`` rows (a range's arguments)."""
    return [int(start), min(int(start) + size, count)]
