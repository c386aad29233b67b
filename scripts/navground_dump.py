#!/usr/bin/env python3
"""Full-state dump of real navground runs, for step-by-step parity tests of crates/navsim.

Usage (under the navground022 or navground070 venv, see scripts/pyenv.sh):
  python scripts/navground_dump.py --version-tag v022 --config PATH --seeds 0-2 \
      [--steps 2000] [--name NAME] [--no-terminate] --out DIR

Writes DIR/<version_tag>_<name>_seed<S>/{meta.json,state.f32,world.f64,collisions.csv}; the
format is specified in docs/navground-dump-format.md. The world of each seed is built by the
config's scenario and stepped with World.update(time_step), reading every agent's state through
navground's Python API after each update (row 0 = initial state).
"""
import argparse
import csv
import hashlib
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import navground_common as common  # noqa: E402

FORMAT = 'navground-dump/1'

# (name, unit, frame, note) in the fixed order of docs/navground-dump-format.md.
FIELDS = [
    ('x', 'm', 'world', 'agent.pose.position[0], after collision correction'),
    ('y', 'm', 'world', 'agent.pose.position[1]'),
    ('theta', 'rad', 'world', 'agent.pose.orientation, not normalised'),
    ('twist_vx', 'm/s', 'see twist_frame', 'agent.twist.velocity[0]'),
    ('twist_vy', 'm/s', 'see twist_frame', 'agent.twist.velocity[1]'),
    ('twist_omega', 'rad/s', '', 'agent.twist.angular_speed'),
    ('twist_frame', 'flag', '', '0 world, 1 relative'),
    ('cmd_vx', 'm/s', 'see cmd_frame', 'agent.last_cmd.velocity[0]'),
    ('cmd_vy', 'm/s', 'see cmd_frame', 'agent.last_cmd.velocity[1]'),
    ('cmd_omega', 'rad/s', '', 'agent.last_cmd.angular_speed'),
    ('cmd_frame', 'flag', '', '0 world, 1 relative'),
    ('act_vx', 'm/s', 'relative', 'behavior.get_actuated_twist(Frame.relative).velocity[0]'),
    ('act_vy', 'm/s', 'relative', 'behavior.get_actuated_twist(Frame.relative).velocity[1]'),
    ('act_omega', 'rad/s', '', 'behavior.get_actuated_twist(Frame.relative).angular_speed'),
    ('act_frame', 'flag', '', 'always 1: the frame the getter converts to (raw frame not exposed)'),
    ('stuck_since', 's', 'world time', 'agent.time_since_stuck; -1 = not stuck'),
    ('last_collision_time', 's', 'world time', 'agent.last_collision_time; -1 = never'),
    ('wp_index', 'index', '', 'waypoint last assigned by the task (callback); -1 = none yet'),
    ('wp_count', 'count', '', 'number of waypoint assignments so far (callback)'),
    ('target_valid', 'flag', '', 'agent.behavior.target.valid'),
    ('target_x', 'm', 'world', 'behavior.target.position[0]; NaN = no position'),
    ('target_y', 'm', 'world', 'behavior.target.position[1]; NaN = no position'),
    ('target_tolerance', 'm', '', 'behavior.target.position_tolerance'),
    ('target_speed', 'm/s', '', 'behavior.target.speed; NaN = unset'),
    ('controller_state', 'enum', '', 'idle 0, running 1, failure 2, success 3'),
    ('desired_vx', 'm/s', 'world', 'behavior.desired_velocity[0]; undefined in row 0'),
    ('desired_vy', 'm/s', 'world', 'behavior.desired_velocity[1]; undefined in row 0'),
    ('behavior_is_stuck', 'flag', '', 'behavior.is_stuck at dump time (diagnostic)'),
]
K = len(FIELDS)
COL = {name: i for i, (name, *_rest) in enumerate(FIELDS)}

NOT_EXPOSED = [
    'agent control_deadline (exactly 0 after every update when control_period == time_step)',
    'waypoint task internal index / first flag / idle-moving state (reconstructed from task '
    'callback as wp_index, wp_count)',
    'controller action object (only controller.state / idle exposed)',
    'behavior neighbour cache (environment_state; rebuilt every sensing step)',
    'world STR-tree partner order',
    'behavior actuated_twist raw frame (getter converts; act_* is the relative-frame reading)',
    'behavior twist / pose copied at sensing (= previous row agent twist / pose)',
]


def _relative_frame():
    import navground.core as core
    return core.Frame.relative


RELATIVE = None


def frame_flag(twist):
    """0 = world (absolute), 1 = relative (body); navground's enum is the opposite."""
    import navground.core as core
    return 0.0 if twist.frame == core.Frame.absolute else 1.0


class WaypointTracker:
    """Follows a WaypointsTask's assignments through its event callback (index not exposed)."""

    def __init__(self, agent):
        self.waypoints = [tuple(float(v) for v in w) for w in agent.task.waypoints]
        self.index = -1
        self.count = 0
        self.kinds = set()
        agent.task.add_callback(self._on_event)

    def _on_event(self, data):
        data = list(data)
        x, y = float(data[2]), float(data[3])
        self.kinds.add(float(data[1]))
        hits = [k for k, (wx, wy) in enumerate(self.waypoints) if wx == x and wy == y]
        if not hits:
            raise RuntimeError(f'task event {data} matches no waypoint {self.waypoints}')
        # consecutive equal waypoints would be ambiguous; the cross scenario has two distinct ones
        self.index = hits[0] if len(hits) == 1 else (self.index + 1) % len(self.waypoints)
        self.count += 1


def agent_row(agent, tracker, out):
    """Write the K fields of one agent into out (float64 view, checked for f32 exactness later)."""
    pose = agent.pose
    out[0], out[1] = pose.position
    out[2] = pose.orientation
    tw = agent.twist
    out[3], out[4] = tw.velocity
    out[5] = tw.angular_speed
    out[6] = frame_flag(tw)
    cmd = agent.last_cmd
    out[7], out[8] = cmd.velocity
    out[9] = cmd.angular_speed
    out[10] = frame_flag(cmd)
    b = agent.behavior
    act = b.get_actuated_twist(RELATIVE)
    out[11], out[12] = act.velocity
    out[13] = act.angular_speed
    out[14] = frame_flag(act)
    out[15] = agent.time_since_stuck
    out[16] = agent.last_collision_time
    out[17] = tracker.index
    out[18] = tracker.count
    t = b.target
    out[19] = 1.0 if t.valid else 0.0
    if t.position is None:
        out[20] = out[21] = math.nan
    else:
        out[20], out[21] = t.position
    out[22] = t.position_tolerance
    out[23] = math.nan if t.speed is None else t.speed
    out[24] = int(agent.controller.state.value)
    out[25], out[26] = b.desired_velocity
    out[27] = 1.0 if b.is_stuck else 0.0


def check_f32_exact(state64, seed):
    s32 = state64.astype(np.float32)
    back = s32.astype(np.float64)
    bad = ~((back == state64) | (np.isnan(back) & np.isnan(state64)))
    if bad.any():
        r, a, k = np.argwhere(bad)[0]
        raise RuntimeError(f'seed {seed}: row {r} agent {a} field {FIELDS[k][0]} = '
                           f'{state64[r, a, k]!r} is not exactly representable in float32')
    return s32


def agent_constants(agent, uid):
    b, c, k = agent.behavior, agent.controller, agent.kinematics
    sm, eta, tau = common.sampled_parameters(agent)
    return {
        'uid': uid,
        'safety_margin': sm, 'eta': eta, 'tau': tau,
        'safety_margin_f32_hex': common.f32_hex(sm), 'eta_f32_hex': common.f32_hex(eta),
        'tau_f32_hex': common.f32_hex(tau),
        'radius': float(agent.radius), 'control_period': float(agent.control_period),
        'waypoints': [[float(v) for v in w] for w in agent.task.waypoints],
        'task_tolerance': float(agent.task.tolerance), 'loop': bool(agent.task.loop),
        'speed_tolerance': float(c.speed_tolerance),
        'angular_speed_tolerance': (float(c.angular_speed_tolerance)
                                    if hasattr(c, 'angular_speed_tolerance') else None),
        'optimal_speed': float(b.optimal_speed),
        'optimal_angular_speed': float(b.optimal_angular_speed),
        'horizon': float(b.horizon), 'rotation_tau': float(b.rotation_tau),
        'aperture': float(b.aperture), 'resolution': int(b.resolution),
        'epsilon': float(b.epsilon), 'barrier_angle': float(b.barrier_angle),
        'max_speed': float(k.max_speed), 'max_angular_speed': float(k.max_angular_speed),
        'max_forward_speed': float(k.max_forward_speed),
        'max_backward_speed': float(k.max_backward_speed),
        'wheel_axis': float(k.wheel_axis if hasattr(k, 'wheel_axis') else k.axis),
        'range': float(agent.state_estimation.range),
    }


def dump_run(exp, seed, steps, terminate):
    """Step one run; returns (state f32 (rows, n, K), world f64 (rows, 2), collisions, info)."""
    global RELATIVE
    RELATIVE = _relative_frame()
    world = common.initial_world(exp, seed)
    agents = list(world.agents)
    n = len(agents)
    uid = {id(a): i for i, a in enumerate(agents)}
    trackers = [WaypointTracker(a) for a in agents]
    constants = [agent_constants(a, i) for i, a in enumerate(agents)]
    dt = float(exp.time_step)
    state = np.empty((steps + 1, n, K), dtype=np.float64)
    wrow = np.empty((steps + 1, 2), dtype=np.float64)
    collisions = []

    def record(r):
        for i, a in enumerate(agents):
            agent_row(a, trackers[i], state[r, i])
        wrow[r] = (world.step, world.time)

    record(0)
    done = 0
    for k in range(1, steps + 1):
        world.update(dt)
        done = k
        record(k)
        pairs = sorted(tuple(sorted((uid[id(p)], uid[id(q)]))) for p, q in world.collisions)
        collisions.extend((world.step, i, j) for i, j in pairs)
        if terminate and world.agents_are_idle_or_stuck():
            break
    state = check_f32_exact(state[:done + 1], seed)
    kinds = sorted(set().union(*(t.kinds for t in trackers)))
    info = {'steps': done, 'constants': constants, 'event_kinds': kinds,
            'deadlocks': [float(a.time_since_stuck) for a in agents]}
    return state, wrow[:done + 1], collisions, info


def json_safe(v):
    """Strict JSON: non-finite floats become the strings "inf", "-inf", "nan"."""
    if isinstance(v, float) and not math.isfinite(v):
        return 'nan' if math.isnan(v) else ('inf' if v > 0 else '-inf')
    if isinstance(v, dict):
        return {k: json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [json_safe(x) for x in v]
    return v


def write_run(out_dir, state, world64, collisions, meta):
    os.makedirs(out_dir, exist_ok=True)
    tmp = lambda name: os.path.join(out_dir, name + '.tmp')  # noqa: E731
    with open(tmp('state.f32'), 'wb') as f:
        f.write(state.astype('<f4').tobytes(order='C'))
    with open(tmp('world.f64'), 'wb') as f:
        f.write(world64.astype('<f8').tobytes(order='C'))
    with open(tmp('collisions.csv'), 'w', newline='') as f:
        w = csv.writer(f, lineterminator='\n')
        w.writerow(['step', 'i', 'j'])
        w.writerows(collisions)
    with open(tmp('meta.json'), 'w') as f:
        json.dump(json_safe(meta), f, indent=1, allow_nan=False)
        f.write('\n')
    for name in ('state.f32', 'world.f64', 'collisions.csv', 'meta.json'):
        os.replace(tmp(name), os.path.join(out_dir, name))


def verify_against_reference(ref_dir, seed, state, collisions, info):
    """Compare one dump with a navground_ref.py output folder (made by navground's own experiment
    runner): poses/twists/commands bit for bit, initial poses, collision records, deadlocks,
    recorded steps. Returns a list of mismatch descriptions (empty = identical)."""
    problems = []
    npz = np.load(os.path.join(ref_dir, 'poses', f'run_{seed}.npz'))
    rec = None
    with open(os.path.join(ref_dir, 'runs.jsonl')) as f:
        for line in f:
            r = json.loads(line)
            if r['seed'] == seed:
                rec = r
    if rec is None:
        return [f'seed {seed} not in {ref_dir}/runs.jsonl']
    if rec['steps'] != info['steps']:
        problems.append(f'steps {info["steps"]} != reference {rec["steps"]}')
    checks = [('init_pose_f32', state[:1, :, 0:3][0]), ('pose_f32', state[1:, :, 0:3]),
              ('twist_f32', state[1:, :, 3:6]), ('cmd_f32', state[1:, :, 7:10])]
    for key, ours in checks:
        if key not in npz:
            continue
        ref = npz[key]
        if ref.shape != ours.shape:
            problems.append(f'{key}: shape {ours.shape} != reference {ref.shape}')
        elif not np.array_equal(ours.view(np.uint32), ref.astype(np.float32).view(np.uint32)):
            diff = np.abs(ours.astype(np.float64) - ref).max()
            problems.append(f'{key}: not bit-identical (max |diff| {diff:g})')
    ref_coll = sorted((s, min(i, j), max(i, j)) for s, i, j in rec['collisions'])
    if ref_coll != sorted(collisions):
        problems.append(f'collisions: {len(collisions)} records != reference {len(ref_coll)}')
    if rec['deadlock_times'] != info['deadlocks']:
        problems.append('deadlock (stuck-since) times differ from run.deadlocks')
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--version-tag', required=True, help='directory prefix, e.g. v022 or v070')
    ap.add_argument('--config', required=True, help='navground experiment YAML')
    ap.add_argument('--seeds', required=True, help='e.g. 0-2 or 0,5,7 (inclusive ranges)')
    ap.add_argument('--steps', type=int, default=None,
                    help='maximal number of updates (default: the config\'s steps)')
    ap.add_argument('--name', default=None,
                    help='config name in the directory name (default: the config\'s directory)')
    ap.add_argument('--no-terminate', action='store_true',
                    help='ignore terminate_when_all_idle_or_stuck (always run --steps updates)')
    ap.add_argument('--out', required=True)
    ap.add_argument('--verify', metavar='REF_DIR', default=None,
                    help='also compare each run with a navground_ref.py folder (e.g. '
                         'reference/navground/v0.2.2_sm0.1_seeds0-2); exit 1 on '
                         'any difference')
    a = ap.parse_args(argv)

    try:
        seeds = common.parse_seeds(a.seeds)
    except ValueError as e:
        ap.error(f'--seeds: {e}')
    if a.steps is not None and a.steps < 0:
        ap.error('--steps: expected a non-negative integer')
    try:
        exp, text = common.load_experiment(a.config, a.steps)
    except OSError as e:
        ap.error(f'--config: cannot read {a.config}: {e.strerror}')
    steps = int(exp.steps)
    terminate = bool(exp.terminate_when_all_idle_or_stuck) and not a.no_terminate
    name = common.config_name(a.config, a.name)
    version = common.navground_version()
    sha = hashlib.sha256(text.encode()).hexdigest()
    failed = False
    for seed in seeds:
        state, world64, collisions, info = dump_run(exp, seed, steps, terminate)
        meta = {
            'format': FORMAT,
            'navground_version': version, 'version_tag': a.version_tag,
            'config': name, 'config_path': os.path.abspath(a.config), 'config_sha256': sha,
            'seed': seed, 'steps_requested': steps, 'steps': info['steps'],
            'rows': info['steps'] + 1, 'terminated_early': info['steps'] < steps,
            'terminate_when_all_idle_or_stuck': terminate,
            'n_agents': state.shape[1], 'time_step': float(exp.time_step),
            'time_step_f32_hex': common.f32_hex(float(exp.time_step)),
            'K': K,
            'fields': [{'index': i, 'name': f[0], 'unit': f[1], 'frame': f[2], 'note': f[3]}
                       for i, f in enumerate(FIELDS)],
            'frame_flag': {'0': 'world/absolute', '1': 'relative/body'},
            'stuck_sentinel': -1.0,
            'agents': info['constants'],
            'deadlocks': info['deadlocks'],
            'n_collision_records': len(collisions),
            'task_event_kinds': info['event_kinds'],
            'not_exposed': NOT_EXPOSED,
        }
        d = os.path.join(a.out, f'{a.version_tag}_{name}_seed{seed}')
        write_run(d, state, world64, collisions, meta)
        print(f'{d}: {info["steps"]} steps, {len(collisions)} collision records', file=sys.stderr)
        if a.verify:
            problems = verify_against_reference(a.verify, seed, state, collisions, info)
            failed |= bool(problems)
            verdict = 'IDENTICAL to' if not problems else 'DIFFERS from'
            print(f'  seed {seed}: {verdict} {a.verify}' + ''.join(f'\n    {p}' for p in problems),
                  file=sys.stderr)
    if failed:
        sys.exit(1)


if __name__ == '__main__':
    main()
