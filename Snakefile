# FAME: functionality-aware model evolution of part-segmented 3D shapes.
# Run `snakemake --cores 2`; every key of config.yaml is described in
# schemas/config.schema.yaml.
from snakemake.utils import min_version, validate

from fame.schemas import coerce_strings
from fame.schemas import validate as check


report: "report/workflow.rst"

min_version("9.0")


configfile: "config.yaml"


# Numbers and booleans given in a nested --config mapping arrive as strings;
# then one clear line for a bad config (file, field, expectation), then
# Snakemake's own validation, which also fills in the schema's defaults.
coerce_strings(config, "config")
check(config, "config", "config.yaml")
validate(config, "schemas/config.schema.yaml")


include: "rules/common.smk"
include: "rules/library.smk"
include: "rules/preprocess.smk"
include: "rules/models.smk"
include: "rules/matching.smk"
include: "rules/gallery.smk"
include: "rules/evolve.smk"
include: "rules/augment.smk"


rule all:
    default_target: True
    input:
        library_targets(),
        shape_targets(),
        model_targets(),
        matching_targets(),
        gallery_targets(),
        evolution_targets(),
