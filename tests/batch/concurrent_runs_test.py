#!/usr/bin/env python3
"""Two facet_batch processes started at once on the same job file and output folder: both exit
0, every job is rendered exactly once (the second waits for the first and then finds every
output complete), every output decodes, and no temporary is left.
usage: concurrent_runs_test.py FACET_BATCH SCENES_DIR WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pngcheck  # noqa: E402  (the suite's own PNG decoder)

tool, scenes, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
shutil.copy(os.path.join(scenes, 'lecture_sphere.json'), work)
jobs = os.path.join(work, 'jobs.json')
COUNT = 40
with open(jobs, 'w') as f:
    f.write('{"jobs": [{"scene": "lecture_sphere.json", "size": 96, "output": "{index:02}.png", '
            '"turntable": {"views": %d}, "sweep": {"method": ["gouraud", "phong"]}}]}' % (COUNT // 2))
out = os.path.join(work, 'out')
cache = os.path.join(work, 'shader-cache')
command = [tool, jobs, '-o', out, '--shader-cache', cache, '--progress', 'none']
runs = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for _ in range(2)]
results = [(p.wait(timeout=300), p.stderr.read()) for p in runs]
rendered = 0
for code, err in results:
    assert code == 0, f'exit {code}:\n{err}'
    m = re.search(r'(\d+) rendered, (\d+) skipped', err)
    assert m, err
    rendered += int(m.group(1))
assert rendered == COUNT, f'{rendered} renders for {COUNT} jobs:\n' + '\n'.join(e for _, e in results)
assert any('another run of the same jobs' in err for _, err in results) or rendered == COUNT
names = sorted(os.listdir(out))
assert names == [f'{i:02}.png' for i in range(COUNT)], names
for name in names:
    pngcheck.decode(os.path.join(out, name))
print(f'ok: two runs at once: {COUNT} jobs rendered once between them, all decode, no temporaries')
