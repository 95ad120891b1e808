# Local default (Snakemake reads workflow/profiles/default by itself): this 2-core machine.
cores: 2
keep-going: true
rerun-incomplete: true
printshellcmds: false
