"""Snakemake adapter: the segment stage, importing one real segmented shape."""
from fame.workflow import run


def job(smk, log):
    import shutil
    from pathlib import Path

    from fame.importer import import_shape

    entry = smk.params.entry
    out = Path(smk.output.shape)
    written = import_shape(entry["path"], out.parent, shape_id=entry["id"],
                           category=entry.get("category"), labels_file=entry.get("labels"),
                           up_axis=entry.get("up_axis"))
    if Path(written) != out:  # the importer names files by id; keep Snakemake's names
        shutil.move(written, out)
        shutil.move(Path(written).with_suffix(".ply"), smk.output.mesh)
    log(f"imported {entry['path']} as {entry['id']}")


run(snakemake, job)  # noqa: F821
