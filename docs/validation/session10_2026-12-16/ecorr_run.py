# Scratch experiment of session 10 (tried, not kept; README in this folder). Run from the repository root.
# scratch: remove the smooth part of the sum form's zeroth-order error, +2 (p_i/rho_i) Ebar_i, in the interior
import sys, math, time, numpy as np
sys.path.insert(0,".")
from pathlib import Path
from sph._numba import set_threads, njit
from sph.config import load_scene
from sph.solver import Simulation, Recorder, run
from sph.output import write_all
from sph.core.neighbours import cell_window
from sph.core.kernel import wendland_f, wendland_w
out=sys.argv[1]; t_end=float(sys.argv[2]); scene=sys.argv[3]; lo,hi=float(sys.argv[4]),float(sys.argv[5]); sets=sys.argv[6:]
set_threads(1)

@njit(cache=False)
def e_phi(x,z,rho,kind,cell,cell_start,nx,nz,h,mass,alpha_d,E,phi):
    n=x.shape[0]; r2max=4*h*h
    for i in range(n):
        E[0,i]=0.0; E[1,i]=0.0; phi[i]=0.0
        if kind[i]!=0: continue
        xa,xb,za,zb=cell_window(cell[i],nx,nz)
        for rx in range(xa, xb + 1):
            for j in range(cell_start[rx * nz + za], cell_start[rx * nz + zb]):
                dx=x[i]-x[j]; dz=z[i]-z[j]; r2=dx*dx+dz*dz
                if r2>=r2max: continue
                q=math.sqrt(r2)/h; v=mass/rho[j]
                f=wendland_f(q,alpha_d,h)
                E[0,i]+=v*f*dx; E[1,i]+=v*f*dz
                phi[i]+=v*wendland_w(q,alpha_d)

@njit(cache=False)
def smooth(x,z,rho,kind,cell,cell_start,nx,nz,h,mass,alpha_d,E,phi,lo,hi,out):
    n=x.shape[0]; r2max=4*h*h
    for i in range(n):
        out[0,i]=0.0; out[1,i]=0.0
        if kind[i]!=0: continue
        xa,xb,za,zb=cell_window(cell[i],nx,nz)
        sx=0.0; sz=0.0; sw=0.0; pmin=phi[i]
        for rx in range(xa, xb + 1):
            for j in range(cell_start[rx * nz + za], cell_start[rx * nz + zb]):
                if kind[j]!=0 or phi[j]<hi: continue
                dx=x[i]-x[j]; dz=z[i]-z[j]; r2=dx*dx+dz*dz
                if r2>=r2max: continue
                wk=mass/rho[j]*wendland_w(math.sqrt(r2)/h,alpha_d)
                sx+=wk*E[0,j]; sz+=wk*E[1,j]; sw+=wk
        s=min(max((phi[i]-lo)/(hi-lo),0.0),1.0)   # 0 near the free surface, 1 inside
        if sw>0:
            out[0,i]=s*sx/sw; out[1,i]=s*sz/sw

cfg=load_scene(scene,["resolution.dp=0.02",f"run.t_end={t_end}","run.snapshot_every=1.0"]+sets)
sim=Simulation(cfg); k=sim.k
orig=sim.rates
E=np.zeros((2,sim.n)); phi=np.zeros(sim.n); Eb=np.zeros((2,sim.n))
def rates2():
    orig()
    g=sim.grid; S=sim.S
    e_phi(S[0],S[1],S[4],sim.kind,sim.cell,g.cell_start,g.nx,g.nz,k.h,k.mass,sim.alpha_d,E,phi)
    smooth(S[0],S[1],S[4],sim.kind,sim.cell,g.cell_start,g.nx,g.nz,k.h,k.mass,sim.alpha_d,E,phi,lo,hi,Eb)
    c=2.0*sim.p/S[4]
    sim.ax[:]+=c*Eb[0]; sim.az[:]+=c*Eb[1]
sim.rates=rates2
rec=Recorder(sim, t_end, cfg['run']['probe_every'], cfg['run']['snapshot_every'])
run(sim, t_end, rec, progress_every=30.0)
write_all(Path(out), rec, sim, 1)
print('done', out)
