# Functionality models (seed 4.1): simulated scenes of the library, one model per category.


rule scenes:
    input:
        shapes="results/library/{kind}",
        points="results/preprocess/library/{kind}",
    output:
        directory("results/scenes/{kind}"),
    resources:
        mem_mb=1500,
        runtime=10,
    log:
        "logs/scenes/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/scenes.py"


rule model:
    input:
        shapes=expand("results/library/{kind}", kind=config["library"]["kinds"]),
        points=expand("results/preprocess/library/{kind}", kind=config["library"]["kinds"]),
        scenes=expand("results/scenes/{kind}", kind=config["library"]["kinds"]),
    output:
        model="results/models/{category}.npz",
        summary="results/models/{category}.json",
    wildcard_constraints:
        category=alternatives(MODEL_CATEGORIES),
    params:
        relevance=config.get("models", {}).get("relevance", "fisher"),
        space=config.get("models", {}).get("space", "box"),
    resources:
        mem_mb=3000,
        runtime=30,
    log:
        "logs/model/{category}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/model.py"


rule normalization:
    input:
        expand("results/models/{category}.json", category=MODEL_CATEGORIES),
    output:
        "results/models/normalization.json",
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "logs/normalization.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/normalization.py"


rule evaluate_models:
    input:
        models=expand("results/models/{category}.npz", category=MODEL_CATEGORIES),
    output:
        report="results/models/evaluation.json",
        confusion=report("results/models/confusion.png", caption="../report/confusion.rst",
                         category="Functionality models"),
        distributions=report("results/models/distributions.png",
                             caption="../report/distributions.rst",
                             category="Functionality models"),
    params:
        settings=config.get("models", {}),
    resources:
        mem_mb=3000,
        runtime=30,
    log:
        "logs/evaluate_models.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/evaluate_models.py"


rule scene_sheet:
    input:
        shapes=expand("results/library/{kind}", kind=config["library"]["kinds"]),
        points=expand("results/preprocess/library/{kind}", kind=config["library"]["kinds"]),
        scenes=expand("results/scenes/{kind}", kind=config["library"]["kinds"]),
    output:
        report("results/scenes/sheet.png", caption="../report/scenes.rst",
               category="Functionality models"),
    resources:
        mem_mb=1500,
        runtime=10,
    log:
        "logs/scene_sheet.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/scene_sheet.py"
