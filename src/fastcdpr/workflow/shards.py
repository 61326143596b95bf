"""Heavy studies split into independent jobs ("shards") of a fixed number of units (parameters,
seeds, rows); concatenating the shards' tables in order gives the table of one job, because
every unit is computed on its own (one parameter's sweep, one seed's random stream).

A shard job gets the WHOLE study's settings plus a shard key (``SHARD_KEY``: which units are
its own), so its config differs from the one job's only by that key; the gather drops it
(``gathered_config``) and the gathered table's provenance does not depend on the shard size."""

from dataclasses import replace

from fastcdpr.papers.ufm.settings import Disturbance

SHARD_KEY = "shard"


def shard_starts(count: int, size: int) -> list[int]:
    """First index of each shard of ``size`` units out of ``count`` (the last may be shorter)."""
    if size < 1:
        raise ValueError(f"shard size must be at least 1, got {size}")
    return list(range(0, count, size))


def shard_key(start: int | str, size: int, count: int) -> dict:
    """The units [first, stop) of ``count`` of the shard that begins at ``start`` (a wildcard
    string is fine): a shard job's params[SHARD_KEY]."""
    return {"first": int(start), "stop": min(int(start) + size, count), "count": count}


def shard_units(items, key: dict) -> list:
    """The units of ``items`` (all ``key['count']`` of the study) that the shard ``key`` owns."""
    items = list(items)
    if len(items) != key["count"]:
        raise ValueError(f"shard of {key['count']} units applied to {len(items)}")
    return items[key["first"] : key["stop"]]


def seed_study_shard(settings: Disturbance, key: dict) -> Disturbance:
    """``ufm.disturbance`` settings whose seed study runs only the seeds of shard ``key``: the
    study's seeds are ``seed`` .. ``seed + seed_study_seeds - 1``."""
    seeds = shard_units(range(settings.seed, settings.seed + settings.seed_study_seeds), key)
    return replace(settings, seed=seeds[0], seed_study_seeds=len(seeds))


def gathered_config(configs: list[dict], one_study: bool = False) -> dict:
    """The provenance config of a table gathered from parts with these configs (in order): each
    part's shard key dropped and each study once, in order of first appearance, as
    {"parts": [...]}; with ``one_study`` (the parts are shards of one study) that study's config.
    Raises ValueError unless the shards of each study cover its units once, in order."""
    studies, spans = [], []
    for config in configs:
        study = {k: v for k, v in config.items() if k != SHARD_KEY}
        if study not in studies:
            studies.append(study)
            spans.append([])
        if SHARD_KEY in config:
            spans[studies.index(study)].append(config[SHARD_KEY])
    if one_study and len(studies) != 1:
        raise ValueError(f"parts of one study differ by more than their shard key: {len(studies)} configs")
    for keys in spans:
        stops = [0] + [k["stop"] for k in keys]
        if keys and ([k["first"] for k in keys] != stops[:-1] or stops[-1] != keys[0]["count"]):
            raise ValueError(f"shards {keys} do not cover the study's units once, in order")
    return studies[0] if one_study else {"parts": studies}
