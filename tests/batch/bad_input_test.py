#!/usr/bin/env python3
"""Bad input to facet_batch: each case must exit with its code, print a message that names the
job file, the job and the field, and leave no half-written image (nor any temporary) behind.
usage: bad_input_test.py FACET_BATCH SCENES_DIR WORK_DIR CASE"""
import os
import re
import resource
import shutil
import signal
import subprocess
import sys

tool, scenes, work, case = sys.argv[1:5]
work = os.path.join(work, case)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, 'out')
sphere = os.path.join(scenes, 'lecture_sphere.json')


def job_file(text, name='jobs.json'):
    path = os.path.join(work, name)
    with open(path, 'w') as f:
        f.write(text)
    return path


def run(jobs, want, pattern, extra=(), preexec=None):
    p = subprocess.run([tool, jobs, '-o', out, '--progress', 'none', '--allow-root', scenes,
                        '--shader-cache', os.path.join(work, 'cache')] + list(extra),
                       capture_output=True, text=True, preexec_fn=preexec)
    message = p.stderr
    if p.returncode != want:
        sys.exit(f'exit {p.returncode}, expected {want}:\n{message}')
    if not re.search(pattern, message):
        sys.exit(f'message does not match /{pattern}/:\n{message}')
    print(f'ok: exit {want}: {message.strip().splitlines()[0]}')
    return message


def written():
    found = []
    for root, _, names in os.walk(out):
        found += [os.path.relpath(os.path.join(root, n), out) for n in names]
    return sorted(found)


def nothing_written():
    assert written() == [], f'files left behind: {written()}'


if case == 'malformed':
    jobs = job_file('{"jobs": [\n  {"scene": "%s", "output": "a.png"},,\n]}\n' % sphere)
    run(jobs, 2, r'jobs\.json: line 2 = .*invalid JSON')
    nothing_written()
    lines = job_file('{"scene": "%s", "output": "a.png"}\n{"scene": "%s", "output": "b.png"\n' % (sphere, sphere),
                     'jobs.jsonl')
    run(lines, 2, r'jobs\.jsonl: line 2 = .*invalid JSON')
    nothing_written()
elif case == 'unknown_field':
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "a.png"},\n'
                    ' {"scene": "%s", "output": "b.png", "metod": "flat"}]}' % (sphere, sphere))
    run(jobs, 2, r'jobs\.json: jobs\[1\]\.metod = "flat": unknown field \(allowed here: scene, output')
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "a.png", "camera": {"fov": 30}}]}' % sphere)
    run(jobs, 2, r'jobs\.json: jobs\[0\]\.camera\.fov = 30: unknown field')
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "a.png", "size": [64, "64"]}]}' % sphere)
    run(jobs, 2, r'jobs\.json: jobs\[0\]\.size = "64": expected an integer')
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "{view}.png", "sweep": {"method": ["flat", "wireframe"]}}]}'
                    % sphere)
    run(jobs, 2, r'jobs\.json: jobs\[0\]\.sweep\.method\[1\] = "wireframe": expected one of: flat, gouraud, phong')
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "x.png", "lights": [{"type": "point", "attenuation": [0, 0, 0]}]}]}'
                    % sphere)
    run(jobs, 2, r'jobs\.json: jobs\[0\]\.lights\[0\]\.attenuation = \[0, 0, 0\]: a, b and c must not all be zero')
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "out.png", "turntable": {"views": 3}}]}' % sphere)
    run(jobs, 2, r'jobs\.json: jobs\[0\]\.output = "out\.png": "out\.png" is also the output of jobs\[0\] #0')
    nothing_written()
elif case == 'missing_scene':
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "a.png"}, {"scene": "nope.json", "output": "b.png"}]}'
                    % sphere)
    run(jobs, 2, r'jobs\.json: jobs\[1\]\.scene = "nope\.json": cannot load the scene: .*nope\.json.*no such file')
    nothing_written()
elif case == 'unwritable_folder':
    blocker = os.path.join(work, 'a-file')
    with open(blocker, 'w') as f:
        f.write('not a folder\n')
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "fine/a.png"}, {"scene": "%s", "output": "%s/sub/b.png"}]}'
                    % (sphere, sphere, blocker))
    run(jobs, 2, r'jobs\.json: jobs\[1\]: output = .*a-file/sub/b\.png: cannot create the folder',
        ['--allow-outside-output'])
    assert not [f for f in written() if f.endswith('.png')], written()
    if os.geteuid() != 0:  # root writes anywhere
        locked = os.path.join(work, 'locked')
        os.makedirs(locked)
        os.chmod(locked, 0o555)
        jobs = job_file('{"jobs": [{"scene": "%s", "output": "%s/b.png"}]}' % (sphere, locked))
        run(jobs, 2, r'jobs\.json: jobs\[0\]: output = .*locked/b\.png: cannot write in the folder',
            ['--allow-outside-output'])
        assert os.listdir(locked) == []
elif case == 'size_over_device_limit':
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "a.png", "size": 32},'
                    ' {"scene": "%s", "output": "b.png", "size": [60000, 8]}]}' % (sphere, sphere))
    run(jobs, 2, r'jobs\.json: jobs\[1\]: size = 60000x8: larger than this device allows \([0-9]+ pixels a side')
    nothing_written()
elif case == 'full_disk':
    # A file size limit stands in for a full disk: writes past it fail with EFBIG (SIGXFSZ is
    # ignored, as a process whose disk fills would see ENOSPC rather than a signal).
    jobs = job_file('{"jobs": [{"scene": "%s", "output": "small.png", "size": 32},'
                    ' {"scene": "@default", "output": "big.png", "size": [1024, 512], "png_level": 0},'
                    ' {"scene": "%s", "output": "small2.png", "size": 40}]}' % (sphere, sphere))
    limit = 256 * 1024  # the big image is 1.5 MiB at level 0; the small ones a few KiB

    def limited():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    run(jobs, 3, r'failed: .*jobs\.json: jobs\[1\]: output = .*big\.png: .*(write failed|too large)', preexec=limited)
    assert written() == ['small.png', 'small2.png'], f'expected the two small images alone, got {written()}'
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import pngcheck
    for name in ('small.png', 'small2.png'):
        pngcheck.decode(os.path.join(out, name))
    # The same command without the limit resumes: the two are skipped, the big one is made.
    message = run(jobs, 0, r'1 rendered, 2 skipped')
    assert written() == ['big.png', 'small.png', 'small2.png'], written()
else:
    sys.exit(f'unknown case {case}')
