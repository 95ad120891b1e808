# Publishing: what a workflow made goes into docs/, and the README's tables are written from
# what was published (docs/workflow.md, publishing). Neither rule is part of `all`:
#   snakemake --cores 2 publish --configfile config/validation.yaml   copy, then write the README
#   snakemake --cores 1 readme                                        the README from docs/validation/ alone
# readme's inputs are the published tables only (no rule makes them), so it never asks for a
# simulation.
PUBLISH = config.get("publish")
CONFIGFILE = str(workflow.configfiles[-1]) if workflow.configfiles else "config/config.yaml"


if PUBLISH:

    rule publish:
        """Copy this config's tables and figures to its publish folder, with MANIFEST.json."""
        input:
            all_targets(),
            expand("{res}/runs/{scene}/summary.json", res=RESULTS, scene=list(config["scenes"])),
        output:
            manifest=f"{PUBLISH}/MANIFEST.json",
        log:
            f"{RESULTS}/logs/publish.log",
        params:
            py=PY,
            config=CONFIGFILE,
            results=lambda wc, input: str(Path(input[-1]).parents[2]),
            dest=lambda wc, output: str(Path(output.manifest).parent),
        conda:
            "../envs/sph.yaml"
        shell:
            "({params.py} workflow/scripts/publish.py copy {params.results} {params.dest} "
            "--config {params.config} && {params.py} workflow/scripts/publish.py readme) "
            "> {log} 2>&1"


rule readme:
    """README.md's generated tables and docs/validation/README.md, from docs/validation/."""
    input:
        "workflow/scripts/publish.py",
        "config/criteria.yaml",
        [str(p) for p in Path("docs/validation").glob("*/tables/*.csv")],
    output:
        touch(f"{RESULTS}/.readme_written"),
    log:
        f"{RESULTS}/logs/readme.log",
    params:
        py=PY,
    conda:
        "../envs/sph.yaml"
    shell:
        "{params.py} workflow/scripts/publish.py readme > {log} 2>&1"
