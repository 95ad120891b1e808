"""Every refusal the engine makes before a run, with the message it gives.
Each case is a scene plus overrides; the message is what `python -m sph run` prints."""
import sys

import pandas as pd

from sph.config import ConfigError, load_scene
from sph.solver import Simulation

W, C, O = ("config/scenes/wave_alone.yaml", "config/scenes/current_alone.yaml",
           "config/scenes/wave_opposing_current.yaml")
CASES = [
    ("a key that does not exist", W, ["physics.kapa=10"]),
    ("a value out of its range (negative depth)", W, ["fluid.depth=-0.3"]),
    ("a time step that cannot be stable (CFL above the bound)", W, ["physics.cfl=0.6"]),
    ("resolution out of range", W, ["resolution.dp=0.5"]),
    ("too few particles over the depth", "config/scenes/still_water.yaml",
     ["resolution.dp=0.09"]),
    ("water deeper than the tank", W, ["tank.height=0.2"]),
    ("a gauge outside the tank", W, ["probes.gauges=[{id: a, x: 9.0}]"]),
    ("a wave that breaks (Miche)", W, ["parts.piston.H=0.2"]),
    ("resolution too coarse for the wave height", W, ["resolution.dp=0.05"]),
    ("a sponge shorter than a wavelength", W, ["parts.sponge.length=1.0"]),
    ("a sponge past the end of the tank", W, ["parts.sponge.x_start=6.0"]),
    ("an opposing current past blocking", O, ["parts.current.U=-0.45"]),
    ("a wave that breaks on the current", O, ["parts.current.U=-0.35", "parts.piston.H=0.1"]),
    ("openings that overlap each other", C, ["parts.current.x_downstream=1.0"]),
    ("an opening that overlaps the sponge", C, ["parts.current.x_downstream=7.4"]),
    ("a channel inside the paddle's travel", C, ["parts.current.x_upstream=0.1"]),
    ("a channel that reaches the right wall", C, ["parts.sponge.x_start=9.6",
                                                   "parts.sponge.length=0.1",
                                                   "parts.current.x_downstream=9.3"]),
    ("an opening under two lattice columns", C, ["parts.current.D=0.02"]),
    ("a buffer shallower than the kernel", C, ["parts.current.n_b=2"]),
    ("H on the current without a current", W, ["parts.piston.H_at=current"]),
]


def main(out_csv, out_md, dp=0.02):
    rows = []
    for what, scene, sets in CASES:
        try:
            Simulation(load_scene(scene, sets, **{"resolution.dp": None if any(
                s.startswith("resolution.dp") for s in sets) else dp}))
            msg, refused = "(not refused)", False
        except ConfigError as e:
            msg, refused = str(e), True
        rows.append({"refusal": what, "scene": scene.split("/")[-1], "overrides": "; ".join(sets),
                     "refused": refused, "message": msg})
    df = pd.DataFrame(rows)
    df.to_csv(out_csv, index=False)
    with open(out_md, "w") as fh:
        fh.write("Refusals before a run (`python -m sph run SCENE --set KEY=VALUE` prints "
                 "`error: <message>` and exits with status 2)\n\n")
        for r in rows:
            fh.write(f"- **{r['refusal']}** (`{r['scene']}`, `{r['overrides']}`): "
                     f"{r['message']}\n")
    return df


if "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
    main(snakemake.output.csv, snakemake.output.md)  # noqa: F821
elif __name__ == "__main__":
    print(main(sys.argv[1], sys.argv[2]).to_string())
