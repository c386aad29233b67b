#!/usr/bin/env python3
"""Probe what navground does with out-of-range values in an HL/Cross/Thymio experiment YAML.

Run under either venv:
  target/pyenv/navground022/bin/python scripts/navground_clamp_probe.py [CASE]
  target/pyenv/navground070/bin/python scripts/navground_clamp_probe.py [CASE]
For each case: load YAML (sim.load_experiment), build world of seed 0 (make_world / init_world),
read back properties, then run 3 world steps and read again. Prints one line per case.
"""
import importlib.metadata, os, sys, traceback, math
import navground.sim as sim

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from navground_common import initial_world  # noqa: E402

BASE = """steps: 3
time_step: {time_step}
record_collisions: true
record_pose: true
runs: 1
run_index: 0
scenario:
  type: Cross
  agent_margin: 0.1
  side: {side}
  target_margin: 0.1
  tolerance: 0.5
  groups:
    -
      type: thymio
      number: 4
      radius: {radius}
      control_period: 0.1
      speed_tolerance: 0.02
      kinematics:
        type: 2WDiff
        wheel_axis: 0.094
        max_speed: 0.166
      behavior:
        type: HL
        optimal_speed: 0.12
        horizon: {horizon}
{resolution_line}        tau:
          sampler: uniform
          from: 0.0
          to: 1.0
          once: true
        eta:
          sampler: uniform
          from: 0.0
          to: 1.0
          once: true
        safety_margin: {safety_margin}
      state_estimation:
        type: Bounded
        range_of_view: 5.0
"""
SM_SAMPLER = "\n          sampler: uniform\n          from: {a}\n          to: {b}\n          once: true"

DEF = dict(time_step='0.1', side='4', radius='0.08', horizon='5.0', resolution=None,
           safety_margin=SM_SAMPLER.format(a=0.0, b=0.1))

CASES = [
    ('baseline', {}),
    ('horizon=-5', dict(horizon='-5')),
    ('horizon=0', dict(horizon='0')),
    ('safety_margin=-0.5', dict(safety_margin='-0.5')),
    ('safety_margin~U(-0.5,0.1)', dict(safety_margin=SM_SAMPLER.format(a=-0.5, b=0.1))),
    ('resolution=-7', dict(resolution='-7')),
    ('resolution=0', dict(resolution='0')),
    ('resolution=1e30', dict(resolution='1e30')),
    ('resolution=1.5', dict(resolution='1.5')),
    ('resolution=7', dict(resolution='7')),
    ('radius=-1', dict(radius='-1')),
    ('side=0', dict(side='0')),
    ('time_step=0', dict(time_step='0')),
    ('time_step=-0.1', dict(time_step='-0.1')),
]


def yaml_for(over):
    p = dict(DEF, **over)
    res = p.pop('resolution')
    p['resolution_line'] = '' if res is None else f'        resolution: {res}\n'
    return BASE.format(**p)


def props(world):
    out = []
    for a in world.agents[:4]:
        b = a.behavior
        out.append('h=%g sm=%g res=%r r=%g bR=%g' % (b.horizon, b.safety_margin, b.resolution,
                                                     a.radius, b.radius))
    return out


def run_case(name, over):
    text = yaml_for(over)
    try:
        exp = sim.load_experiment(text)
    except Exception as e:
        return f'{name}: LOAD-EXC {type(e).__name__}: {e}'
    if exp.scenario is None:
        return f'{name}: load returned no scenario'
    sc = exp.scenario
    msg = [f'{name}: loaded; exp.time_step={exp.time_step}']
    try:
        msg.append(f'scenario.side={sc.get("side") if hasattr(sc,"get") else getattr(sc,"side",None)}')
    except Exception:
        msg.append('scenario.side=%r' % getattr(sc, 'side', None))
    try:
        w = initial_world(exp, 0)
    except Exception as e:
        return ' '.join(msg) + f' | INIT-EXC {type(e).__name__}: {e}'
    p0 = props(w)
    msg.append(f'n_agents={len(w.agents)} init: {p0[0]} ; agent1: {p0[1] if len(p0)>1 else "-"}')
    poses = [(round(float(a.pose.position[0]), 4), round(float(a.pose.position[1]), 4)) for a in w.agents[:2]]
    msg.append(f'pos0={poses}')
    try:
        dt = exp.time_step
        for _ in range(3):
            w.update(dt)
        a = w.agents[0]
        msg.append('after3steps: %s pos=(%.5f,%.5f) v=(%.5f,%.5f) t=%g' % (
            props(w)[0], a.pose.position[0], a.pose.position[1], a.twist.velocity[0],
            a.twist.velocity[1], w.time))
    except Exception as e:
        msg.append(f'STEP-EXC {type(e).__name__}: {e}')
    return ' | '.join(msg)


if __name__ == '__main__':
    print('navground', importlib.metadata.version('navground'))
    only = sys.argv[1:]
    for name, over in CASES:
        if only and name not in only:
            continue
        print(run_case(name, over), flush=True)
