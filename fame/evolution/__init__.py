"""Shape evolution (seed chapter 3): Algorithm 1 as resumable generations.

Modules, from the operators up:

* :mod:`.placement`, :mod:`.compose`: part group exchange and insertion (3.2.1).
* :mod:`.overlap`, :mod:`.clones`: how far parts of different origins sink into each other,
  and which shapes copy another.
* :mod:`.pool`: the part groups evolution exchanges, parts' sources, signatures.
* :mod:`.crossover`: one generation's candidates (Algorithm 1 under a budget).
* :mod:`.population`: the initial parents and the population a generation breeds from.
* :mod:`.offspring`: the offspring jobs (make, check, score, describe, record).
* :mod:`.generation`: candidates, diversity selection, ranking, the next parents.
* :mod:`.selections`, :mod:`.settings`: the user's picks, the constraints and the checks.
* :mod:`.audit`: ``fame audit``, every shown shape measured on its meshes.
* :mod:`.evolved`, :mod:`.lineage`: the union of the generations, its statistics and family tree.
* :mod:`.stages`: each workflow job on files (the scripts' one call).
* :mod:`.driver`: a whole evolution in one process, from the same stages (the
  augmentation experiment's populations).
* :mod:`.benchmark`, :mod:`.searches`: ``fame bench evolution`` and ``evolved-searches``.

The package never imports Snakemake; ``rules/evolve.smk`` is the workflow.
"""
