"""Steps per second of plan_ene.make_vec against gymnasium's SyncVectorEnv
and AsyncVectorEnv over gymnasium's own tasks, 8 environments each, the
sides alternating in one run (the best of two rounds each), for
docs/PERFORMANCE.md and the plan_ene README:

    target/py-venv/bin/python benches/peers/bench_vector.py

(in the test venv of `cargo xtask test-python`, which has the wheel and
gymnasium).
"""
import time, numpy as np, gymnasium, plan_ene
from gymnasium.vector import SyncVectorEnv, AsyncVectorEnv, AutoresetMode
def sps(envs, steps):
    envs.reset(seed=0); rng=np.random.default_rng(0)
    sp=envs.single_action_space
    acts=[rng.integers(0, sp.n, size=envs.num_envs) if hasattr(sp,'n') else rng.uniform(sp.low,sp.high,size=(envs.num_envs,*sp.shape)).astype(np.float32) for _ in range(64)]
    t=time.perf_counter()
    for i in range(steps): envs.step(acts[i%64])
    return steps*envs.num_envs/(time.perf_counter()-t)
n=8
for env_id, steps in [("CartPole-v1", 4000), ("Pendulum-v1", 2000)]:
    ours=plan_ene.make_vec(env_id, n)
    sync=SyncVectorEnv([lambda: gymnasium.make(env_id) for _ in range(n)], autoreset_mode=AutoresetMode.NEXT_STEP)
    asy=AsyncVectorEnv([lambda: gymnasium.make(env_id) for _ in range(n)], autoreset_mode=AutoresetMode.NEXT_STEP)
    r=[]
    for rep in range(2):
        r.append((sps(ours,steps), sps(sync,steps//4), sps(asy,steps//4)))
    o,s,a=[max(x[i] for x in r) for i in range(3)]
    print(f"{env_id}: make_vec {o:,.0f} steps/s, SyncVectorEnv {s:,.0f}, AsyncVectorEnv {a:,.0f}; {o/s:.1f}x sync, {o/a:.1f}x async")
    asy.close()
