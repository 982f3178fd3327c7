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


rule library_sheet:
    input:
        "results/library/{kind}",
    output:
        report("results/library/{kind}.png", caption="../report/library.rst", category="Library",
               subcategory="{kind}"),
    params:
        shown=12,
    log:
        "logs/library_sheet/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/library_sheet.py"
