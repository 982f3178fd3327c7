# FAME workflow configuration. Every key is described in schemas/config.schema.yaml.
seed: 0

library:
  # Categories of the procedural library, and objects of no category.
  kinds: [chair, stool, bench, sofa, bed, crib, table, desk, tv_bench, shelf, cabinet,
          basket, cart, stroller, coat_stand, rocking_horse]
  count: 30
  seed: 0

# The parent set: shapes in FAME's format (ID.json + ID.ply), one folder.
parents: data/parents

# Real segmented shapes to import (the segment stage). Each entry becomes
# results/shapes/ID.json; see the docs' Shapes page.
inputs:
  - id: stool_parts
    path: data/examples/stool_parts

preprocess:
  points: 2048
  min_points_per_part: 16
  contact_threshold: 0.01
  contact_spread: 0.05
  contact_samples: 20000
  group_max_added: 4
  group_max_per_base: 12

models:
  heldout_seed: 1
  heldout_count: 10
  real_data: true

# The partial-matching experiment (seed chapter 5): hybrids of the parents, every search.
matching:
  hybrids: data/hybrids.yaml
  repeats: 3

# Diversity: farthest point sampling on light-field-descriptor distances.
diversity:
  fraction: 0.5
  shown: 24

# Galleries: which search's scores rank the hybrids, and by which score.
gallery:
  scores: exact
  rank_by: s_p

# Evolution (seed chapter 3): generations under results/genN/, their union under
# results/evolved/. Pick a generation's parents by writing ids into selections/genN.txt
# (or `fame select N ID ...`); without a file the best `keep` ranked are taken.
evolution:
  # Library ids drawn with library_seed (2: neither the training library's seed 0 nor the
  # held-out evaluation's seed 1), like the thesis's chair, desk, cart and shelf.
  parents: [chair_0000, desk_0007, cart_0000, shelf_0004]
  library_seed: 2
  generations: 3
  constraints: []
  crossovers: 64
  keep: 4
  shard_size: 16
  method: combinatorial
  max_units: 12
  seed: 0
