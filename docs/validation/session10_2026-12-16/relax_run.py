# Scratch experiment of session 10 (tried, not kept; README in this folder). Run from the repository root.
# scratch: jitter + pack the initial fluid at fixed hydrostatic density (damped dynamics), then run the scene
import sys, json, time, numpy as np
sys.path.insert(0,".")
from sph._numba import set_threads
from sph.config import load_scene
from sph.solver import Simulation, Recorder, run
from sph.output import write_all
from sph.scene import hydrostatic_density
out=sys.argv[1]; jit=float(sys.argv[2]); nrelax=int(sys.argv[3]); damp=float(sys.argv[4]); t_end=float(sys.argv[5])
sets=sys.argv[6:]
set_threads(1)
cfg=load_scene('config/scenes/current_alone.yaml',["resolution.dp=0.02",f"run.t_end={t_end}","run.snapshot_every=1.0"]+sets)
sim=Simulation(cfg); k=sim.k
rng=np.random.default_rng(1)
S=sim.S; fl=sim.kind==0
a=jit*k.dp
S[0][fl]+=rng.uniform(-a,a,fl.sum()); S[1][fl]+=rng.uniform(-a,a,fl.sum())
d=cfg['fluid']['depth']
t0=time.time()
for it in range(nrelax):
    sim.sort(); S=sim.S; fl=sim.kind==0
    S[4][fl]=hydrostatic_density(S[1][fl], d, k); S[7][fl]=S[4][fl]
    sim.eos(); sim.rates()
    dt=sim.time_step()
    axt=sim.ax[fl]; azt=sim.az[fl]+sim.gz
    S[2][fl]=damp*S[2][fl]+axt*dt; S[3][fl]=damp*S[3][fl]+azt*dt
    S[0][fl]+=S[2][fl]*dt; S[1][fl]+=S[3][fl]*dt
    if it%500==0: print('relax',it,'rms a %.3f'%np.sqrt((axt**2+azt**2).mean()),'max|u| %.4f'%np.abs(S[2][fl]).max(), 'top z %.4f'%S[1][fl].max(), flush=True)
sim.sort(); S=sim.S; fl=sim.kind==0
S[4][fl]=hydrostatic_density(S[1][fl], d, k); S[7][fl]=S[4][fl]
for r in (2,3,5,6): S[r][fl]=0.0
print('relaxed in %.0f s'%(time.time()-t0), flush=True)
rec=Recorder(sim, t_end, cfg['run']['probe_every'], cfg['run']['snapshot_every'])
run(sim, t_end, rec, progress_every=30.0)
write_all(__import__('pathlib').Path(out), rec, sim, 1)
print('done', out)
