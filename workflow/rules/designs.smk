# Design any cable robot (issue 24): the design files of config `designs:` (their files read and
# checked in common.smk), the reference designs that scale the costs measured once (rule
# design_reference), each searched in steps (fastcdpr.core.design.steps: one for a weighted
# objective, one per lexicographic stage, each after the one before, one per Pareto epsilon, side
# by side): a step's PSO restarts in one job per shard of shards.design_restarts restarts (rule
# design_restarts), its best polished and checked by a grid round it (rule design_step), the
# steps gathered with the stages, the Pareto front and the objective map (rule design_gather):
# results/designs/{design}/*.parquet; the figures (rule design_figures, through figures.smk).
from fastcdpr.workflow.designs import design_settings, design_source, design_steps, searched

DESIGNS = config.get("designs") or {}
DESIGN_SHARD = SHARDS["design_restarts"]
PARETO_DESIGNS = [n for n, p in LOADED_DESIGNS.items() if design_settings(p, DESIGNS[n]).pareto is not None]

if DESIGN_ERRORS:  # a bad design file, refused before any job naming file, line and key
    raise WorkflowError("\n".join(DESIGN_ERRORS))


wildcard_constraints:
    design="|".join(DESIGNS) or "no-design",
    step=r"\d+",
    front="|".join(PARETO_DESIGNS) or "no-front",


rule design_reference:
    """Design {design}: the reference designs that scale every step's cost, measured once."""
    input:
        unpack(lambda wc: design_inputs(wc.design)),
    output:
        out("design_reference"),
    log:
        "results/logs/design_reference_{design}.log",
    benchmark:
        "results/benchmarks/design_reference_{design}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        design=lambda wc: design_params(wc.design),
    script:
        "../scripts/design_reference.py"


rule design_restarts:
    """The PSO restarts of step {step} of design {design} from restart {start} (shards.design_restarts per job)."""
    input:
        unpack(lambda wc: design_step_inputs(wc.design, wc.step)),
    output:
        runs=temp(out("design_restarts_shard")),
        histories=temp(out("design_histories_shard")),
        broken=temp(out("design_broken_shard")),
    log:
        "results/logs/design_restarts_{design}_step{step}_from{start}.log",
    benchmark:
        "results/benchmarks/design_restarts_{design}_step{step}_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        design=lambda wc: design_params(wc.design),
        step=lambda wc: int(wc.step),
        shard=lambda wc: shard_key(wc.start, DESIGN_SHARD, design_restarts_count(wc.design)),
    script:
        "../scripts/design_restarts.py"


rule design_step:
    """Step {step} of design {design}: its restarts gathered, the best polished and checked by a
    grid round it; a lexicographic stage's row added to the stages before it."""
    input:
        unpack(lambda wc: design_step_inputs(wc.design, wc.step)),
        runs=lambda wc: design_shards(wc.design, wc.step, "restarts"),
        histories=lambda wc: design_shards(wc.design, wc.step, "histories"),
        broken=lambda wc: design_shards(wc.design, wc.step, "broken"),
    output:
        **{t: temp(out(f"design_{t}_step")) for t in ("restarts", "history", "optimum", "check", "broken", "stages")},
    log:
        "results/logs/design_step_{design}_step{step}.log",
    benchmark:
        "results/benchmarks/design_step_{design}_step{step}.tsv"
    threads: 1
    resources:
        mem_mb=4000,
        runtime=30,
    params:
        design=lambda wc: design_params(wc.design),
        step=lambda wc: int(wc.step),
    script:
        "../scripts/design_step.py"


rule design_gather:
    """Design {design}: its steps gathered (each table with its step), the stages and the Pareto
    front, and the objective map of the initial and the optimised design (over the task's poses,
    and each parameter swept)."""
    input:
        unpack(lambda wc: design_step_inputs(wc.design, 0)),
        **{
            t: (lambda wc, t=t: design_step_tables(wc.design, t))
            for t in ("restarts", "history", "optimum", "check", "broken", "stages")
        },
    output:
        **{
            t: out(f"design_{t}")
            for t in ("restarts", "history", "optimum", "check", "broken", "stages", "front", "sweeps", "pose_map")
        },
    log:
        "results/logs/design_gather_{design}.log",
    benchmark:
        "results/benchmarks/design_gather_{design}.tsv"
    threads: 1
    resources:
        mem_mb=4000,
        runtime=30,
    params:
        design=lambda wc: design_params(wc.design),
    script:
        "../scripts/design_gather.py"


localrules:
    design_figures,


rule design_figures:
    """Design {design}: the convergence of its restarts and its objective map."""
    input:
        input_paths(SECTIONS["design_figures"]),
    output:
        **products(SECTIONS["design_figures"]),
    log:
        "results/logs/design_figures_{design}.log",
    benchmark:
        "results/benchmarks/design_figures_{design}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


localrules:
    design_front_figures,


rule design_front_figures:
    """Design {front} (a Pareto sweep): its front."""
    input:
        input_paths(SECTIONS["design_front_figures"]),
    output:
        **products(SECTIONS["design_front_figures"]),
    log:
        "results/logs/design_front_figures_{front}.log",
    benchmark:
        "results/benchmarks/design_front_figures_{front}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"
