# Preprocessing (seed 3.1.2-3.1.4): parents and imports per shape, the library in batches.


rule parent:
    input:
        shape="{parents}/{{id}}.json".format(parents=config["parents"]),
        mesh="{parents}/{{id}}.ply".format(parents=config["parents"]),
    output:
        shape="results/shapes/{id}.json",
        mesh="results/shapes/{id}.ply",
    wildcard_constraints:
        id=alternatives(PARENT_IDS),
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "logs/parent/{id}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/parent.py"


rule import_shape:
    input:
        unpack(import_inputs),
    output:
        shape="results/shapes/{id}.json",
        mesh="results/shapes/{id}.ply",
    wildcard_constraints:
        id=alternatives(sorted(INPUTS)),
    params:
        entry=lambda wc: INPUTS[wc.id],
    resources:
        mem_mb=2000,
        runtime=10,
    log:
        "logs/import/{id}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/import_shape.py"


rule sample:
    input:
        shape="results/shapes/{id}.json",
        mesh="results/shapes/{id}.ply",
    output:
        "results/shapes/{id}.points.ply",
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "logs/sample/{id}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/sample.py"


rule contacts:
    input:
        shape="results/shapes/{id}.json",
        mesh="results/shapes/{id}.ply",
    output:
        "results/shapes/{id}.contacts.json",
    resources:
        mem_mb=1500,
        runtime=10,
    log:
        "logs/contacts/{id}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/contacts.py"


rule label:
    input:
        shape="results/shapes/{id}.json",
        mesh="results/shapes/{id}.ply",
        points="results/shapes/{id}.points.ply",
        models=expand("results/models/{category}.npz", category=MODEL_CATEGORIES),
    output:
        "results/shapes/{id}.labels.json",
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "logs/label/{id}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/label.py"


rule groups:
    input:
        shape="results/shapes/{id}.json",
        mesh="results/shapes/{id}.ply",
        contacts="results/shapes/{id}.contacts.json",
        labels="results/shapes/{id}.labels.json",
    output:
        "results/shapes/{id}.groups.json",
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "logs/groups/{id}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/groups.py"


rule preprocess_library:
    input:
        "results/library/{kind}",
    output:
        directory("results/preprocess/library/{kind}"),
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/preprocess_library/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/preprocess_library.py"
