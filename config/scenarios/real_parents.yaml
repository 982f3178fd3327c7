# Evolution from real furniture: two COSEG chairs and two IKEA tables, imported from the
# real data beside the project (../shared/realdata, not part of it), one generation. Their
# labels are predicted by the category models, as for any import without labels.
#   snakemake --cores 2 --configfile config/scenarios/real_parents.yaml
inputs:
  - id: stool_parts
    path: data/examples/stool_parts
  - id: coseg_chair_0002
    path: ../shared/realdata/coseg_chairs/coseg_chair_0002
  - id: coseg_chair_0003
    path: ../shared/realdata/coseg_chairs/coseg_chair_0003
  - id: table_lack
    path: ../shared/realdata/ikea_manuals/table_lack
  - id: table_gladom
    path: ../shared/realdata/ikea_manuals/table_gladom
evolution:
  results: results/scenarios/real_parents
  parents: [coseg_chair_0002, coseg_chair_0003, table_lack, table_gladom]
  generations: 1
