# Conda environment for `snakemake --sdm conda`; the main path is `pip install -e .`.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e "..[augment]"
