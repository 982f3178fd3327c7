# Diversity (light field descriptors, farthest point sampling) and ranked galleries.


rule lfd_library:
    input:
        "results/library/{kind}",
    output:
        directory("results/lfd/library/{kind}"),
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/lfd_library/{kind}.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/lfd.py"


rule library_diversity:
    input:
        shapes=expand("results/library/{kind}", kind=config["library"]["kinds"]),
        lfd=expand("results/lfd/library/{kind}", kind=config["library"]["kinds"]),
    output:
        diverse="results/lfd/library/diverse.json",
        retrieval="results/lfd/library/retrieval.json",
        sheet=report("results/lfd/library/diverse.png", caption="../report/diverse.rst",
                     category="Diversity"),
    params:
        fraction=config["diversity"]["fraction"],
        seed=config["seed"],
        shown=config["diversity"]["shown"],
    resources:
        mem_mb=3000,
        runtime=20,
    log:
        "logs/library_diversity.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/library_diversity.py"


rule matching_gallery:
    input:
        report="results/matching/experiment.json",
        hybrids="results/matching/hybrids",
        scores="results/matching/scores",
    output:
        ranked="results/matching/ranked.json",
        diverse="results/matching/diverse.json",
        gallery=report("results/matching/gallery.png", caption="../report/gallery.rst",
                       category="Gallery"),
    params:
        run=config["gallery"]["scores"],
        rank_by=config["gallery"]["rank_by"],
        fraction=config["diversity"]["fraction"],
        seed=config["seed"],
    resources:
        mem_mb=1500,
        runtime=10,
    log:
        "logs/matching_gallery.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/matching_gallery.py"
