"""Analysis of probe output: dam-break front, still-water checks, waves."""
