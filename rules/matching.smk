# Functionality partial matching (seed 4.3, chapter 5): the experiment on two-parent hybrids.


rule matching_experiment:
    input:
        models=expand("results/models/{category}.npz", category=MODEL_CATEGORIES),
        recipes=config["matching"]["hybrids"] or [],
        parents=expand(f"{config['parents']}/{{id}}.json", id=PARENT_IDS),
    output:
        report="results/matching/experiment.json",
        timings="benchmarks/matching/experiment.json",
        tables="results/matching/tables.md",
        hybrids=directory("results/matching/hybrids"),
        scores=directory("results/matching/scores"),
    params:
        repeats=config["matching"]["repeats"],
    resources:
        mem_mb=3000,
        runtime=30,
    log:
        "logs/matching/experiment.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/matching_experiment.py"


rule matching_sheets:
    input:
        report="results/matching/experiment.json",
        hybrids="results/matching/hybrids",
    output:
        report(directory("results/matching/sheets"), patterns=["{name}.png"],
               caption="../report/matching.rst", category="Partial matching"),
    resources:
        mem_mb=1500,
        runtime=10,
    log:
        "logs/matching/sheets.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/matching_sheets.py"
