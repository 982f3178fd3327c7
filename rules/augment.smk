# Data augmentation (seed section 6.2): evolved shapes as labelled point clouds, PointNet part
# segmentation trained without and with them, label accuracy on partial test shapes.
#
# results/augment/real_split/ (the real labelled shapes imported and split once: shapes/,
# split.json), results/augment/tests/CATEGORY/ (the partial test shapes and their cloud sets,
# tests.json, and test.png), and per standard set STD (augment.standard: library, real) and
# category: results/augment/STD/CATEGORY/ evolution/ (the population's generations, as
# results/genN/), standard/evolved .npz + .h5 and sets.json (the cloud sets), runs/fPCT_sSEED.pt
# + .json (one training each), baseline.pt and augmented.pt, the figures, and with
# augment.ceiling_copies ceiling.npz and runs/ceiling_f100_sSEED. results/augment/summary.json
# and accuracy.png gather them.


wildcard_constraints:
    std=alternatives(AUGMENT_STANDARDS),
    acat=alternatives(AUGMENT_CATEGORIES),


rule augment_real_split:
    input:
        source=lambda wc: augment_checked(augment_real_source()),
    output:
        directory("results/augment/real_split"),
    params:
        real=AUGMENT["real"],
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/real_split.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_real_split.py"


rule augment_tests:
    input:
        unpack(augment_tests_inputs),
    output:
        directory("results/augment/tests/{acat}"),
    params:
        test_seed=AUGMENT["test_seed"],
        test_count=AUGMENT["test_count"],
        max_removed=AUGMENT["max_removed"],
        points=AUGMENT["points"],
        seed=config["seed"],
        shown=48,
    resources:
        mem_mb=2000,
        runtime=30,
    log:
        "logs/augment/{acat}/tests.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_tests.py"


rule augment_evolution:
    input:
        unpack(augment_standard_inputs),
        models=lambda wc: augment_checked(EVOLUTION_MODELS),
    output:
        directory("results/augment/{std}/{acat}/evolution"),
    params:
        parents=lambda wc: AUGMENT_PARENTS[wc.acat],
        settings=lambda wc: augment_evolution_settings(wc.acat),
    resources:
        mem_mb=2000,
        runtime=60,
    log:
        "logs/augment/{std}/{acat}/evolution.log",
    benchmark:
        "benchmarks/augment/{std}/{acat}/evolution.tsv"
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_evolution.py"


rule augment_sets:
    input:
        unpack(augment_standard_inputs),
        evolution="results/augment/{std}/{acat}/evolution",
    output:
        standard="results/augment/{std}/{acat}/standard.npz",
        evolved="results/augment/{std}/{acat}/evolved.npz",
        h5=expand("results/augment/{{std}}/{{acat}}/{name}.h5", name=["standard", "evolved"]),
        summary="results/augment/{std}/{acat}/sets.json",
    params:
        min_score=AUGMENT["evolved_min_score"],
        points=AUGMENT["points"],
        seed=config["seed"],
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/{std}/{acat}/sets.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_sets.py"


rule augment_train:
    input:
        standard="results/augment/{std}/{acat}/standard.npz",
        evolved="results/augment/{std}/{acat}/evolved.npz",
        tests="results/augment/tests/{acat}",
    output:
        model="results/augment/{std}/{acat}/runs/f{pct}_s{tseed}.pt",
        result="results/augment/{std}/{acat}/runs/f{pct}_s{tseed}.json",
    wildcard_constraints:
        pct="[0-9]+",
        tseed="[0-9]+",
    params:
        settings=AUGMENT["pointnet"],
        device=AUGMENT["device"],
    threads: 1
    resources:
        mem_mb=3000,
        runtime=30,
    log:
        "logs/augment/{std}/{acat}/f{pct}_s{tseed}.log",
    benchmark:
        "benchmarks/augment/{std}/{acat}/f{pct}_s{tseed}.tsv"
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_train.py"


rule augment_ceiling_set:
    input:
        unpack(augment_standard_inputs),
        tests="results/augment/tests/{acat}",
    output:
        ceiling="results/augment/{std}/{acat}/ceiling.npz",
        h5="results/augment/{std}/{acat}/ceiling.h5",
        summary="results/augment/{std}/{acat}/ceiling.json",
    params:
        copies=AUGMENT["ceiling_copies"],
        max_removed=AUGMENT["max_removed"],
        points=AUGMENT["points"],
        seed=config["seed"],
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/{std}/{acat}/ceiling.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_ceiling_set.py"


# The ceiling's trainings: augment_train with the ceiling set in place of the evolved set, all of
# it added (pct is 100).
use rule augment_train as augment_ceiling_train with:
    input:
        standard="results/augment/{std}/{acat}/standard.npz",
        evolved="results/augment/{std}/{acat}/ceiling.npz",
        tests="results/augment/tests/{acat}",
    output:
        model="results/augment/{std}/{acat}/runs/ceiling_f{pct}_s{tseed}.pt",
        result="results/augment/{std}/{acat}/runs/ceiling_f{pct}_s{tseed}.json",
    log:
        "logs/augment/{std}/{acat}/ceiling_f{pct}_s{tseed}.log",
    benchmark:
        "benchmarks/augment/{std}/{acat}/ceiling_f{pct}_s{tseed}.tsv"


rule augment_models:
    input:
        baseline=lambda wc: augment_run(wc.std, wc.acat, AUGMENT["fractions"][0],
                                        AUGMENT["seeds"][0]),
        augmented=lambda wc: augment_run(wc.std, wc.acat, AUGMENT["fractions"][-1],
                                         AUGMENT["seeds"][0]),
    output:
        baseline="results/augment/{std}/{acat}/baseline.pt",
        augmented="results/augment/{std}/{acat}/augmented.pt",
    localrule: True
    log:
        "logs/augment/{std}/{acat}/models.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_models.py"


rule augment_figures:
    input:
        baseline="results/augment/{std}/{acat}/baseline.pt",
        augmented="results/augment/{std}/{acat}/augmented.pt",
        evolved="results/augment/{std}/{acat}/evolved.npz",
        tests="results/augment/tests/{acat}",
        evolution="results/augment/{std}/{acat}/evolution",
    output:
        segmentations=report("results/augment/{std}/{acat}/segmentations.png",
                             caption="../report/augment_segmentations.rst",
                             category="Augmentation", subcategory="{std} {acat}"),
        shown="results/augment/{std}/{acat}/segmentations.json",
        evolved=report("results/augment/{std}/{acat}/evolved.png",
                       caption="../report/augment_sets.rst", category="Augmentation",
                       subcategory="{std} {acat}"),
    params:
        shown=48,
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/{std}/{acat}/figures.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_figures.py"


rule augment_summary:
    input:
        runs=[augment_run(s, c, f, t).replace(".pt", ".json") for s, c in AUGMENT_PAIRS
              for f in AUGMENT["fractions"] for t in AUGMENT["seeds"]],
        ceiling=augment_ceiling_results(),
    output:
        summary="results/augment/summary.json",
        plot=report("results/augment/accuracy.png", caption="../report/augment_accuracy.rst",
                    category="Augmentation"),
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "logs/augment/summary.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_summary.py"


rule augment:
    input:
        augment_targets(),
