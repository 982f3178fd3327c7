what: a config file that is not YAML (Snakemake reads it, and says so)
workflow:
  configfile: config.yaml
error: not valid JSON or YAML
