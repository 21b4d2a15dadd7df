#!/usr/bin/env python3
"""docs/BATCH.md's Kubernetes Indexed Job, as far as a machine without a cluster can check it:
the manifest is taken from the page verbatim and parsed as YAML; it must be an Indexed Job whose
completions, parallelism and --shard-count agree, whose pods are not restarted in place (so a
failed index is retried as a new pod, up to backoffLimitPerIndex) and whose volumes are mounted.
Then its container's command line is run here once per completion index, with
JOB_COMPLETION_INDEX set as Kubernetes sets it and each volume's mountPath mapped to a local
folder: every index exits 0 and renders its own part, the parts are disjoint and their union is
byte for byte one unsharded run, and a retried index finds its part complete.

usage: kubernetes_manifest_test.py FACET_BATCH SCENES_DIR BATCH_MD WORK_DIR
Exit 77 (skipped) without PyYAML (python3-yaml; scripts/setup.sh installs it)."""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batchdoc  # noqa: E402

try:
    import yaml
except ImportError:
    print('skipped: PyYAML is not installed (python3-yaml; scripts/setup.sh installs it)')
    sys.exit(77)

tool, scenes, batch_md, work = (os.path.abspath(a) for a in sys.argv[1:5])
INTRO = 'A Kubernetes Indexed Job of 8 pods'
documents = list(yaml.safe_load_all(batchdoc.fenced_block(batch_md, INTRO, 'yaml')))
assert len(documents) == 1, f'{len(documents)} YAML documents in the manifest'
job = documents[0]
assert (job.get('apiVersion'), job.get('kind')) == ('batch/v1', 'Job'), (job.get('apiVersion'), job.get('kind'))
spec = job['spec']
assert spec.get('completionMode') == 'Indexed', f'completionMode = {spec.get("completionMode")}'
completions, parallelism = spec.get('completions'), spec.get('parallelism')
pod = spec['template']['spec']
assert pod.get('restartPolicy') == 'Never', \
    f'restartPolicy = {pod.get("restartPolicy")}: backoffLimitPerIndex needs Never'
assert isinstance(spec.get('backoffLimitPerIndex'), int) and spec['backoffLimitPerIndex'] >= 1, \
    'a killed pod should be retried: backoffLimitPerIndex >= 1'
containers = pod['containers']
assert len(containers) == 1, f'{len(containers)} containers'
container = containers[0]
command = container['command']
assert command[0] == 'facet_batch', command
container_env = {e['name']: str(e['value']) for e in container.get('env', [])}


def option(name):
    return command[command.index(name) + 1] if name in command else None


shard_count = option('--shard-count') or container_env.get('FACET_SHARD_COUNT')
assert shard_count is not None, 'neither --shard-count nor FACET_SHARD_COUNT in the container'
assert completions == parallelism == int(shard_count), \
    f'completions {completions}, parallelism {parallelism}, shard count {shard_count} differ'
pods_in_intro = int(re.search(r'of (\d+) pods', INTRO).group(1))
assert completions == pods_in_intro, f'the page says {pods_in_intro} pods, the manifest {completions}'
assert '--shard' not in command, 'the index must come from JOB_COMPLETION_INDEX, not --shard'
print(f'ok: the manifest is an Indexed Job of {completions} completions, parallelism '
      f'{parallelism}, --shard-count {shard_count}, restartPolicy Never, '
      f'backoffLimitPerIndex {spec["backoffLimitPerIndex"]}')

# Each volume mount becomes a local folder; the command's paths under a mountPath follow it.
volumes = {v['name'] for v in pod.get('volumes', [])}
mounts = {}
for mount in container.get('volumeMounts', []):
    assert mount['name'] in volumes, f'volumeMount {mount["name"]} names no volume'
    mounts[mount['mountPath'].rstrip('/')] = os.path.join(work, 'volumes', mount['name'])


def local(arg):
    for mount_path, folder in mounts.items():
        if arg == mount_path or arg.startswith(mount_path + '/'):
            return folder + arg[len(mount_path):]
    return arg


for name in ('--output-dir', '--shader-cache'):
    assert option(name) and local(option(name)) != option(name), \
        f'{name} {option(name)} is on no mounted volume: it would not outlive the pod'
jobs_path = command[1]
assert local(jobs_path) != jobs_path, f'the job file {jobs_path} is on no mounted volume'

shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.dirname(local(jobs_path)))
# The scene goes next to the job file, where facet_batch looks for scenes by default.
shutil.copy(os.path.join(scenes, 'lecture_sphere.json'), os.path.dirname(local(jobs_path)))
with open(local(jobs_path), 'w') as f:
    f.write('{"jobs": [{"scene": "lecture_sphere.json", "size": [64, 64], '
            '"output": "turntable/{view:02}.png", "turntable": {"views": 36}}]}\n')

clean = {k: v for k, v in os.environ.items()
         if not k.startswith('SLURM_') and k not in ('JOB_COMPLETION_INDEX', 'FACET_SHARD_COUNT')}
argv = [tool] + [local(a) for a in command[1:]] + ['--progress', 'none']
out = local(option('--output-dir'))


def files(folder):
    found = {}
    for root, _, names in os.walk(folder):
        for name in names:
            with open(os.path.join(root, name), 'rb') as f:
                found[os.path.relpath(os.path.join(root, name), folder)] = f.read()
    return found


def pod_run(index):
    p = subprocess.run(argv, env=dict(clean, **container_env, JOB_COMPLETION_INDEX=str(index)),
                       capture_output=True, text=True)
    assert p.returncode == 0, f'index {index}: exit {p.returncode}\n{p.stderr}'
    found = re.findall(r'shard (\d+)/(\d+): (\d+) of (\d+) jobs: (\d+) rendered, (\d+) skipped', p.stderr)
    assert found, f'index {index}: no summary\n{p.stderr}'
    return tuple(int(x) for x in found[-1])


reference = os.path.join(work, 'unsharded')
subprocess.run([tool, local(jobs_path), '--output-dir', reference, '--progress', 'none',
                '--shader-cache', os.path.join(work, 'unsharded-cache')], env=clean, check=True,
               capture_output=True)
whole = files(reference)
union = {}
for index in range(completions):
    before = set(files(out))
    shard, count, size, total, rendered, skipped = pod_run(index)
    assert (shard, count, total) == (index, completions, len(whole)), (index, shard, count, total)
    assert rendered == size and skipped == 0, f'index {index}: {rendered} of {size} rendered, {skipped} skipped'
    part = {p: d for p, d in files(out).items() if p not in before}
    assert len(part) == size and not set(part) & set(union), f'index {index} wrote {sorted(part)}'
    union.update(part)
temporaries = [p for p in union if os.path.basename(p).startswith('.tmp-')]
assert not temporaries, f'temporaries left: {temporaries}'
assert union == whole, 'the indices\' images differ from the unsharded run\'s'
print(f'ok: the command line, run for JOB_COMPLETION_INDEX 0..{completions - 1}, rendered '
      f'{len(union)} images, each once, identical to the unsharded run')

# A retried pod (backoffLimitPerIndex) of an index that had finished does nothing again.
_, _, size, _, rendered, skipped = pod_run(completions - 1)
assert rendered == 0 and skipped == size, f'retried index: {rendered} rendered, {skipped} skipped'
assert os.path.isdir(os.path.join(local(option('--shader-cache')), 'mesa_shader_cache')), \
    'the pods left no Mesa shader cache on the cache volume'
print(f'ok: a retried index {completions - 1} skipped its {size} complete images; the shader cache '
      'is on its volume')
