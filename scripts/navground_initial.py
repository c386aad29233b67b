#!/usr/bin/env python3
"""Initial state of navground runs (no stepping), as CSV on stdout, for initial-state parity tests.

Usage (under the navground022 or navground070 venv):
  python scripts/navground_initial.py --config PATH --seeds 0-199 [--format hex|repr]

One row per (seed, agent), agents in uid order:
  seed,agent,safety_margin,eta,tau,x,y,theta
safety_margin/eta/tau = the behaviour's sampled values; x, y, theta = the agent's pose after the
scenario's initialisation (space_agents_apart + orientation towards the first waypoint), i.e. the
world of run `seed` before the first update. Every value is a binary32 number (navground uses
ng_float_t = float), written as its bit pattern `0x%08x` (--format hex, default) or as the
shortest decimal that round-trips to the same binary32 (--format repr).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import navground_common as common  # noqa: E402

COLUMNS = ['seed', 'agent', 'safety_margin', 'eta', 'tau', 'x', 'y', 'theta']


def rows(exp, seed, fmt):
    world = common.initial_world(exp, seed)
    for i, agent in enumerate(world.agents):
        sm, eta, tau = common.sampled_parameters(agent)
        x, y = agent.pose.position
        values = [sm, eta, tau, float(x), float(y), float(agent.pose.orientation)]
        yield [str(seed), str(i)] + [fmt(v) for v in values]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--config', required=True, help='navground experiment YAML')
    ap.add_argument('--seeds', required=True, help='e.g. 0-199 or 0,5,7 (inclusive ranges)')
    ap.add_argument('--format', choices=['hex', 'repr'], default='hex')
    a = ap.parse_args(argv)
    try:
        seeds = common.parse_seeds(a.seeds)
    except ValueError as e:
        ap.error(f'--seeds: {e}')
    try:
        exp, _ = common.load_experiment(a.config)
    except OSError as e:
        ap.error(f'--config: cannot read {a.config}: {e.strerror}')
    fmt = common.f32_hex if a.format == 'hex' else common.f32_repr
    out = sys.stdout
    out.write(','.join(COLUMNS) + '\n')
    for seed in seeds:
        for r in rows(exp, seed, fmt):
            out.write(','.join(r) + '\n')


if __name__ == '__main__':
    main()
