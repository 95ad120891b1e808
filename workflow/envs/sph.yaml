# Conda environment for every rule (used with `snakemake --sdm conda`); the default is the
# project's own .venv (bash .ci/install), which pins the same packages through pyproject.toml.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..
