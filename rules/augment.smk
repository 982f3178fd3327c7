# Data augmentation (seed section 6.2): evolved shapes as labelled point clouds, PointNet part
# segmentation trained without and with them, label accuracy on partial test shapes.
#
# results/augment/CATEGORY/: evolution/ (the population's generations, as results/genN/),
# standard/evolved/test .npz + .h5 (the cloud sets), test/ (the partial test shapes),
# runs/fPCT_sSEED.pt + .json (one training each), baseline.pt and augmented.pt, and the
# figures; results/augment/summary.json and accuracy.png gather them. With
# augment.ceiling_copies, ceiling.npz (partial copies of the standard shapes) and
# runs/ceiling_f100_sSEED add the ceiling.


rule augment_evolution:
    input:
        models=lambda wc: augment_checked(EVOLUTION_MODELS),
    output:
        directory("results/augment/{acat}/evolution"),
    wildcard_constraints:
        acat=alternatives(AUGMENT_CATEGORIES),
    params:
        parents=lambda wc: AUGMENT_PARENTS[wc.acat],
        settings=lambda wc: augment_evolution_settings(wc.acat),
    resources:
        mem_mb=2000,
        runtime=60,
    log:
        "logs/augment/{acat}/evolution.log",
    benchmark:
        "benchmarks/augment/{acat}/evolution.tsv"
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_evolution.py"


rule augment_sets:
    input:
        library=lambda wc: augment_checked(f"results/library/{wc.acat}"),
        evolution="results/augment/{acat}/evolution",
    output:
        standard="results/augment/{acat}/standard.npz",
        evolved="results/augment/{acat}/evolved.npz",
        test="results/augment/{acat}/test.npz",
        h5=expand("results/augment/{{acat}}/{name}.h5", name=["standard", "evolved", "test"]),
        test_shapes=directory("results/augment/{acat}/test"),
        summary="results/augment/{acat}/sets.json",
    wildcard_constraints:
        acat=alternatives(AUGMENT_CATEGORIES),
    params:
        test_seed=AUGMENT["test_seed"],
        test_count=AUGMENT["test_count"],
        max_removed=AUGMENT["max_removed"],
        min_score=AUGMENT["evolved_min_score"],
        points=AUGMENT["points"],
        seed=config["seed"],
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/{acat}/sets.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_sets.py"


rule augment_train:
    input:
        standard="results/augment/{acat}/standard.npz",
        evolved="results/augment/{acat}/evolved.npz",
        test="results/augment/{acat}/test.npz",
    output:
        model="results/augment/{acat}/runs/f{pct}_s{tseed}.pt",
        result="results/augment/{acat}/runs/f{pct}_s{tseed}.json",
    wildcard_constraints:
        acat=alternatives(AUGMENT_CATEGORIES),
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
        "logs/augment/{acat}/f{pct}_s{tseed}.log",
    benchmark:
        "benchmarks/augment/{acat}/f{pct}_s{tseed}.tsv"
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_train.py"


rule augment_ceiling_set:
    input:
        library=lambda wc: augment_checked(f"results/library/{wc.acat}"),
    output:
        ceiling="results/augment/{acat}/ceiling.npz",
        h5="results/augment/{acat}/ceiling.h5",
        summary="results/augment/{acat}/ceiling.json",
    wildcard_constraints:
        acat=alternatives(AUGMENT_CATEGORIES),
    params:
        copies=AUGMENT["ceiling_copies"],
        max_removed=AUGMENT["max_removed"],
        points=AUGMENT["points"],
        seed=config["seed"],
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/{acat}/ceiling.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_ceiling_set.py"


# The ceiling's trainings: augment_train with the ceiling set in place of the evolved set, all of
# it added (pct is 100).
use rule augment_train as augment_ceiling_train with:
    input:
        standard="results/augment/{acat}/standard.npz",
        evolved="results/augment/{acat}/ceiling.npz",
        test="results/augment/{acat}/test.npz",
    output:
        model="results/augment/{acat}/runs/ceiling_f{pct}_s{tseed}.pt",
        result="results/augment/{acat}/runs/ceiling_f{pct}_s{tseed}.json",
    log:
        "logs/augment/{acat}/ceiling_f{pct}_s{tseed}.log",
    benchmark:
        "benchmarks/augment/{acat}/ceiling_f{pct}_s{tseed}.tsv"


rule augment_models:
    input:
        baseline=lambda wc: augment_run(wc.acat, AUGMENT["fractions"][0], AUGMENT["seeds"][0]),
        augmented=lambda wc: augment_run(wc.acat, AUGMENT["fractions"][-1], AUGMENT["seeds"][0]),
    output:
        baseline="results/augment/{acat}/baseline.pt",
        augmented="results/augment/{acat}/augmented.pt",
    wildcard_constraints:
        acat=alternatives(AUGMENT_CATEGORIES),
    localrule: True
    log:
        "logs/augment/{acat}/models.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_models.py"


rule augment_figures:
    input:
        baseline="results/augment/{acat}/baseline.pt",
        augmented="results/augment/{acat}/augmented.pt",
        evolved="results/augment/{acat}/evolved.npz",
        test="results/augment/{acat}/test.npz",
        test_shapes="results/augment/{acat}/test",
        evolution="results/augment/{acat}/evolution",
    output:
        segmentations=report("results/augment/{acat}/segmentations.png",
                             caption="../report/augment_segmentations.rst",
                             category="Augmentation", subcategory="{acat}"),
        shown="results/augment/{acat}/segmentations.json",
        evolved=report("results/augment/{acat}/evolved.png",
                       caption="../report/augment_sets.rst", category="Augmentation",
                       subcategory="{acat}"),
        test=report("results/augment/{acat}/test.png", caption="../report/augment_sets.rst",
                    category="Augmentation", subcategory="{acat}"),
    wildcard_constraints:
        acat=alternatives(AUGMENT_CATEGORIES),
    params:
        shown=48,
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "logs/augment/{acat}/figures.log",
    conda:
        "../envs/fame.yaml"
    script:
        "../scripts/augment_figures.py"


rule augment_summary:
    input:
        runs=[augment_run(c, f, s).replace(".pt", ".json") for c in AUGMENT_CATEGORIES
              for f in AUGMENT["fractions"] for s in AUGMENT["seeds"]],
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
