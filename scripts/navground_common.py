"""Shared helpers for the navground reference scripts (navground_dump.py, navground_initial.py,
navground_ref.py, navground_clamp_probe.py).

Runs under the `navground022` or `navground070` venv (scripts/pyenv.sh); both navground APIs are
handled here. See docs/navground-dump-format.md and docs/navground-reference.md.
"""
import importlib.metadata
import os
import re
import struct


def navground_version():
    return importlib.metadata.version('navground')


def parse_seeds(text):
    """'0-2' -> [0, 1, 2]; '0,5,7' -> [0, 5, 7]; '3' -> [3]; ranges are inclusive."""
    seeds = []
    for part in text.split(','):
        part = part.strip()
        m = re.fullmatch(r'(\d+)-(\d+)', part)
        if m:
            a, b = int(m.group(1)), int(m.group(2))
            if b < a:
                raise ValueError(f'seed range {part!r}: end before start')
            seeds.extend(range(a, b + 1))
        elif re.fullmatch(r'\d+', part):
            seeds.append(int(part))
        else:
            raise ValueError(f'bad seed list element {part!r} (expected N or A-B)')
    return seeds


def load_experiment(config_path, steps=None):
    """navground Experiment from a YAML file; `steps` overrides the file's `steps`."""
    import navground.sim as sim
    with open(config_path) as f:
        text = f.read()
    exp = sim.load_experiment(text)
    if steps is not None:
        exp.steps = steps
    return exp, text


def config_name(config_path, name=None):
    """--name, else the directory holding the config (the paper's two configs share a file name)."""
    if name:
        return name
    parent = os.path.basename(os.path.dirname(os.path.abspath(config_path)))
    return parent or os.path.splitext(os.path.basename(config_path))[0]


def initial_world(exp, seed):
    """World of run `seed` before the first update (0.7.0 has make_world; 0.2.2 only init_world)."""
    import navground.sim as sim
    if hasattr(exp.scenario, 'make_world'):
        return exp.scenario.make_world(seed)
    world = sim.World()
    exp.scenario.init_world(world, seed=seed)
    return world


def f32_hex(x):
    """Bit pattern of x rounded to binary32, as 0x%08x."""
    return '0x%08x' % struct.unpack('<I', struct.pack('<f', x))[0]


def f32_repr(x):
    """Shortest decimal that round-trips the binary32 value of x (numpy's float32 repr)."""
    import numpy as np
    return np.format_float_positional(np.float32(x), unique=True, trim='-')


def sampled_parameters(agent):
    b = agent.behavior
    return float(b.safety_margin), float(b.eta), float(b.tau)
