#!/usr/bin/env python3
"""The stationarity test of every job of a sweep, re-done in Python from a later start or
with another Sokal window constant (issue #37; BENCHMARKS.md, *Stationarity test*).

    python3 scripts/stationarity-window.py DIR FROM [C]

For each job file DIR/jobs/*.h5 (README layout): MSER-5's cut of `flux/q` as the engine
makes it, then the engine's drift test (sediment_core::stationarity: last third's mean
against the first's over the error from the long-run variance about the part's
least-squares line, Sokal window c = C, default 4, corrected for the fitted parameters) on
the samples after max(cut, FROM t0); and the error of the steady mean from tau_int. Per
(profile, u*): runs with |z| > 3 and > 2, the mean and sd of z, and the mean error over the
seed sd of q_sat. With FROM = 0 and C = 4 it also prints the largest difference from the
job files' own `stationarity/z` (a check of this re-implementation: 5e-13 on the
benchmark's jobs). Assumes run.sample_interval = 0.1 t0 and steady.mser_batch = 5 (the
defaults). Reads only; needs python3 with h5py and numpy.
"""
import glob, json, sys
import h5py, numpy as np

def mser(x, m=5):
    k = len(x)//m
    z = x[:k*m].reshape(k, m).mean(1)
    best=(np.inf,0)
    for d in range(0, k//2+1):
        r=z[d:]; n=len(r)
        sc=((r-r.mean())**2).sum()/(n*n)
        if sc<best[0]: best=(sc,d)
    return best[1]*m

def lrv(x, detrend, c):
    n=len(x); i=np.arange(n); cc=(n-1)/2
    m=x.mean()
    slope = ((i-cc)*(x-m)).sum()/(n*(n*n-1)/12) if detrend else 0.0
    r=x-m-slope*(i-cc)
    g0=np.dot(r,r)/n
    cap=max(n//4,1)
    s=g0; w=cap; found=False
    for t in range(1,cap+1):
        s+=2*np.dot(r[:n-t],r[t:])/(n-t)
        if t >= c*s/g0:
            w=t; found=True; break
    fitted = 2 if detrend else 1
    shrink=1-(2*w+1)*fitted/n
    S=max(s/max(shrink,0.25),0)
    return S, w, found

def test(x, c=4.0):
    n=len(x); th=n//3
    D=x[n-th:].mean()-x[:th].mean()
    S,_,_=lrv(x,True,c)
    Sw,w,_=lrv(x,False,c)
    return D/np.sqrt(S*2/th), np.sqrt(Sw/n)

if len(sys.argv) < 3:
    sys.exit(__doc__)
root=sys.argv[1]; t_from=float(sys.argv[2]); c=float(sys.argv[3]) if len(sys.argv)>3 else 4.0
by={}
for p in sorted(glob.glob(f"{root}/jobs/*.h5")):
    with h5py.File(p,'r') as f:
        q=f['flux/q'][:]; t=f['flux/t'][:]
        key=(f.attrs['profile'] if isinstance(f.attrs['profile'],str) else f.attrs['profile'].decode(), f.attrs['u_star'])
        z_file=f['stationarity'].attrs.get('z', np.nan) if 'stationarity' in f else np.nan
        cut=mser(q)
        start=max(cut, int(round(t_from/0.1)))
        z,e=test(q[start:], c)
        qs=q[cut:].mean()
        by.setdefault(key,[]).append((z,e,qs,z_file))
for k,v in by.items():
    a=np.array(v)
    n=len(a); sd=a[:,2].std(ddof=1)
    agree=np.nanmax(np.abs(a[:,0]-a[:,3])) if t_from==0 and c==4.0 and np.isfinite(a[:,3]).any() else float('nan')
    print(k, f"n={n} from {t_from} c={c}: |z|>3 {int((abs(a[:,0])>3).sum())}, |z|>2 {int((abs(a[:,0])>2).sum())}, mean z {a[:,0].mean():+.2f} sd z {a[:,0].std(ddof=1):.2f}; iat err/sd {a[:,1].mean()/sd:.2f}; max |z - file z| {agree:.2e}")
