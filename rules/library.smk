# The procedural furniture library: one job per kind writes all its shapes.


rule library:
    output:
        directory("results/library/{kind}"),
    params:
        n_shapes=config["library"]["count"],
        seed=config["library"]["seed"],
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/library/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/library.py"


rule library_sheet:
    input:
        "results/library/{kind}",
    output:
        report("results/library/{kind}.png", caption="../report/library.rst", category="Library",
               subcategory="{kind}"),
    params:
        shown=12,
    resources:
        mem_mb=1500,
        runtime=10,
    log:
        "logs/library_sheet/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/library_sheet.py"
