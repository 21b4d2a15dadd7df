#!/usr/bin/env python3
"""Kill and resume: SIGKILL a facet_batch run at random points (at least KILLS times), run it
again each time, and check that the final run completes every job and that every output decodes
and holds exactly the pixels of an uninterrupted run (and no temporary is left behind).
usage: kill_resume_test.py FACET_BATCH SCENES_DIR WORK_DIR [KILLS]
FACET_KILL_SEED=N repeats a run's random choices."""
import os
import random
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pngcheck  # noqa: E402

tool, scenes, work = sys.argv[1:4]
kills_wanted = int(sys.argv[4]) if len(sys.argv) > 4 else 20
seed = int(os.environ.get('FACET_KILL_SEED', random.randrange(1 << 30)))
rng = random.Random(seed)
print(f'seed {seed} (FACET_KILL_SEED={seed} repeats this run)')

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
jobs = os.path.join(work, 'jobs.json')
with open(jobs, 'w') as f:
    f.write('''{
  "defaults": {"scene": "%s/lecture_sphere.json", "size": [96, 96]},
  "jobs": [
    {"output": "{method}/{view:02}.png", "turntable": {"views": 12, "axis": [1, 1, 0]},
     "sweep": {"method": ["flat", "gouraud", "phong"]}},
    {"scene": "%s/spot_translucent.json", "size": [128, 80], "output": "spot/{view:02}.png",
     "turntable": {"views": 12}, "png_filter": "adaptive"}
  ]
}''' % (scenes, scenes))
cache = os.path.join(work, 'shader-cache')


def command(out):
    return [tool, jobs, '-o', out, '--allow-root', scenes, '--shader-cache', cache, '--progress', 'none', '-j', '2']


def outputs(folder):
    found = []
    for root, _, files in os.walk(folder):
        found += [os.path.relpath(os.path.join(root, name), folder) for name in files]
    return sorted(found)


# The uninterrupted run, timed to choose the kill points.
reference = os.path.join(work, 'reference')
t0 = time.monotonic()
subprocess.run(command(reference), check=True)
full = time.monotonic() - t0
expected = outputs(reference)
assert len(expected) == 48, expected
print(f'uninterrupted run: {len(expected)} images in {full:.2f} s')

resumed = os.path.join(work, 'resumed')
kills = 0
runs = 0
mid_write = 0
while True:
    runs += 1
    process = subprocess.Popen(command(resumed), stderr=subprocess.PIPE)
    if kills < kills_wanted:
        # Anywhere from start-up to a little after the images start to appear: the delay is
        # uniform over the whole uninterrupted run, so later (shorter) runs are often killed
        # before their first image, and earlier ones while images are being written.
        time.sleep(rng.uniform(0.0, full))
        if process.poll() is None:
            process.send_signal(signal.SIGKILL)
            process.wait()
            kills += 1
            if any(os.path.basename(p).startswith('.tmp-') for p in outputs(resumed)):
                mid_write += 1
            continue
    _, err = process.communicate()
    if process.returncode != 0:
        sys.exit(f'run {runs} failed with {process.returncode}: {err.decode()}')
    if kills >= kills_wanted:
        break
    # It finished before the kill: start again from nothing so that every kill has work to hit.
    shutil.rmtree(resumed)

print(f'{kills} kills ({mid_write} left a temporary behind), {runs} runs')
got = outputs(resumed)
assert got == expected, f'outputs differ:\nmissing {set(expected) - set(got)}\nextra {set(got) - set(expected)}'
for name in expected:
    a = pngcheck.decode(os.path.join(reference, name))
    b = pngcheck.decode(os.path.join(resumed, name))
    assert a == b, f'{name}: pixels differ from the uninterrupted run'
    with open(os.path.join(reference, name), 'rb') as fa, open(os.path.join(resumed, name), 'rb') as fb:
        assert fa.read() == fb.read(), f'{name}: file differs from the uninterrupted run'
print(f'ok: all {len(expected)} outputs decode and match the uninterrupted run byte for byte')
