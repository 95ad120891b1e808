import sys

from sph.analysis import open_dataset

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.still_water import metrics  # noqa: E402

df = metrics(open_dataset(snakemake.input.probes))  # noqa: F821
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
print(df.to_string(), file=sys.stderr)
