# The procedural furniture library: one job per kind writes all its shapes.


rule library:
    output:
        directory("results/library/{kind}"),
    params:
        n_shapes=config["library"]["count"],
        seed=config["library"]["seed"],
    log:
        "logs/library/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/library.py"
