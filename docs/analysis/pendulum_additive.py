"""Can an additively separable policy solve Pendulum-v1? (docs/CONTROL.md)

    pip install numpy cma
    python docs/analysis/pendulum_additive.py additive 1500
    python docs/analysis/pendulum_additive.py mlp 300

A PLAN policy acts with tanh(sum_j W_j A(obs_j)): a sum of one function
per observation value. This script gives that family more freedom than
PLAN has (9 Gaussian bumps per observation value, each with its own
coefficient, 28 parameters) and optimises it with CMA-ES on 32 fixed start
states, then scores the best policy on 100 others. `mlp` runs the same
search over a 3-16-1 tanh MLP. Pendulum-v1's dynamics are re-implemented in
numpy here (vectorised over episodes).
"""
import numpy as np, cma, sys
def starts(n, seed):
    r = np.random.default_rng(seed); return r.uniform(-np.pi, np.pi, n), r.uniform(-1, 1, n)
def run(policy, th, thd):
    th = th.copy(); thd = thd.copy(); total = np.zeros_like(th)
    for _ in range(200):
        obs = np.stack([np.cos(th), np.sin(th), thd], 1)
        u = np.clip(policy(obs), -2, 2)
        an = ((th + np.pi) % (2*np.pi)) - np.pi
        total -= an**2 + .1*thd**2 + .001*u**2
        thd = np.clip(thd + (15*np.sin(th) + 3*u)*.05, -8, 8); th = th + thd*.05
    return total.mean()
C = np.linspace(-1, 1, 9)
def additive(p):
    c = p[:27].reshape(3, 9); b = p[27]
    def pol(obs):
        o = obs / np.array([1, 1, 8])
        phi = np.exp(-((o[:, :, None] - C) / .25)**2)  # n,3,9
        return 2*np.tanh((phi*c).sum((1, 2)) + b)
    return pol
H = 16
def mlp(p):
    W1 = p[:3*H].reshape(H, 3); b1 = p[3*H:4*H]; W2 = p[4*H:5*H]
    def pol(obs): return 2*np.tanh(np.tanh((obs/np.array([1,1,8])) @ W1.T + b1) @ W2)
    return pol
kind = sys.argv[1]; make, n = (additive, 28) if kind == 'additive' else (mlp, 5*H)
tr = starts(32, 1); te = starts(100, 2)
es = cma.CMAEvolutionStrategy(np.zeros(n), 1.0, {'popsize': 32, 'seed': 1, 'verbose': -9})
best = None
for it in range(int(sys.argv[2])):
    xs = es.ask(); f = [-run(make(x), *tr) for x in xs]; es.tell(xs, f)
    if it % 50 == 0: print(it, -min(f), run(make(es.result.xbest), *te), flush=True)
print(kind, 'train', -es.result.fbest, 'test', run(make(es.result.xbest), *te))
