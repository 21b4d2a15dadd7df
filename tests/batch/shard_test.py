#!/usr/bin/env python3
"""Shards: N shards of one job file, chosen by --shard, by a Kubernetes Indexed Job's
JOB_COMPLETION_INDEX or by a Slurm array's SLURM_ARRAY_TASK_* variables, together render every
job exactly once; and their images are those of one unsharded run.
usage: shard_test.py FACET_BATCH SCENES_DIR WORK_DIR"""
import os
import shutil
import subprocess
import sys

tool, scenes, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
jobs = os.path.join(work, 'jobs.jsonl')
with open(jobs, 'w') as f:
    f.write('{"scene": "%s/lecture_sphere.json", "size": 48, "output": "a/{method}_{view}.png", '
            '"turntable": {"views": 5}, "sweep": {"method": ["flat", "gouraud", "phong"]}}\n' % scenes)
    f.write('\n')
    f.write('{"scene": "@default", "size": [64, 32], "output": "b/{index}.png", '
            '"sweep": {"method": ["flat", "phong"], "size": [[64, 32], [32, 16]]}}\n')
    f.write('{"scene": "%s/minimal.json", "size": 40, "output": "c/one.png"}\n' % scenes)
TOTAL = 15 + 4 + 1
cache = os.path.join(work, 'shader-cache')
clean = {k: v for k, v in os.environ.items()
         if not k.startswith('SLURM_') and k not in ('JOB_COMPLETION_INDEX', 'FACET_SHARD_COUNT')}


def run(args, env=None, check=True):
    p = subprocess.run([tool, jobs, '--allow-root', scenes, '--shader-cache', cache, '--progress', 'none'] + args,
                       env=dict(clean, **(env or {})), capture_output=True, text=True)
    if check and p.returncode != 0:
        sys.exit(f'{args} {env}: exit {p.returncode}\n{p.stderr}')
    return p


def listed(args, env=None):
    lines = run(args + ['--list'], env).stdout.splitlines()
    return [int(line.split('\t')[0]) for line in lines]


everything = listed([])
assert everything == list(range(TOTAL)), everything


def check_partition(name, parts):
    seen = sorted(i for part in parts for i in part)
    assert seen == everything, f'{name}: shards cover {seen}, expected each of 0..{TOTAL - 1} once'
    print(f'ok: {name}: {len(parts)} shards of sizes {[len(p) for p in parts]} cover every job once')


for n in (1, 2, 7):
    check_partition(f'--shard I/{n}', [listed(['--shard', f'{i}/{n}']) for i in range(n)])
for n in (3,):
    check_partition(f'JOB_COMPLETION_INDEX with --shard-count {n}',
                    [listed(['--shard-count', str(n)], {'JOB_COMPLETION_INDEX': str(i)}) for i in range(n)])
    check_partition(f'JOB_COMPLETION_INDEX with FACET_SHARD_COUNT={n}',
                    [listed([], {'JOB_COMPLETION_INDEX': str(i), 'FACET_SHARD_COUNT': str(n)}) for i in range(n)])
    # sbatch --array=1-n: task ids start at 1.
    check_partition(f'Slurm --array=1-{n}', [listed([], {
        'SLURM_ARRAY_TASK_ID': str(1 + i), 'SLURM_ARRAY_TASK_MIN': '1', 'SLURM_ARRAY_TASK_MAX': str(n),
        'SLURM_ARRAY_TASK_COUNT': str(n), 'SLURM_ARRAY_TASK_STEP': '1'}) for i in range(n)])
    # sbatch --array=10-(10+2(n-1)):2
    check_partition(f'Slurm --array=10-{10 + 2 * (n - 1)}:2', [listed([], {
        'SLURM_ARRAY_TASK_ID': str(10 + 2 * i), 'SLURM_ARRAY_TASK_MIN': '10',
        'SLURM_ARRAY_TASK_MAX': str(10 + 2 * (n - 1)), 'SLURM_ARRAY_TASK_COUNT': str(n),
        'SLURM_ARRAY_TASK_STEP': '2'}) for i in range(n)])

# --shard wins over the environment.
assert listed(['--shard', '1/2'], {'JOB_COMPLETION_INDEX': '0', 'FACET_SHARD_COUNT': '2'}) == everything[1::2]

# Bad shard settings are bad input (exit 2) naming the flag or variable.
for args, env, pattern in [
        (['--shard', '3/3'], None, '--shard = 3/3'),
        (['--shard', '1-3'], None, '--shard = 1-3'),
        ([], {'JOB_COMPLETION_INDEX': '2'}, 'JOB_COMPLETION_INDEX = 2: a Kubernetes Indexed Job'),
        ([], {'SLURM_ARRAY_TASK_ID': '5', 'SLURM_ARRAY_TASK_MIN': '1', 'SLURM_ARRAY_TASK_MAX': '9',
              'SLURM_ARRAY_TASK_COUNT': '3', 'SLURM_ARRAY_TASK_STEP': '1'}, 'SLURM_ARRAY_TASK_COUNT = 3')]:
    p = run(args + ['--list'], env, check=False)
    assert p.returncode == 2 and pattern in p.stderr, f'{args} {env}: exit {p.returncode}: {p.stderr}'
print('ok: bad shard settings exit 2 naming the flag or variable')

# Real renders: 3 shards into 3 folders hold disjoint parts whose union is the unsharded run.
def files(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            with open(path, 'rb') as f:
                out[os.path.relpath(path, folder)] = f.read()
    return out


run(['-o', os.path.join(work, 'all')])
whole = files(os.path.join(work, 'all'))
assert len(whole) == TOTAL, sorted(whole)
union = {}
for i in range(3):
    run(['-o', os.path.join(work, f'shard{i}'), '--shard', f'{i}/3', '--validation'])
    part = files(os.path.join(work, f'shard{i}'))
    assert part and not set(part) & set(union), f'shard {i} repeats {set(part) & set(union)}'
    union.update(part)
assert union == whole, 'the shards\' images differ from the unsharded run\'s'
print(f'ok: 3 shards rendered {len(union)} images, each once, identical to the unsharded run')
