#!/usr/bin/env python3
"""Hostile input to facet and facet_batch: each case must exit with its code, print a message
that names the file, the field and the value, and leave the files it aims at untouched.
usage: hostile_test.py FACET FACET_BATCH SCENES_DIR WORK_DIR CASE"""
import json
import os
import re
import shutil
import subprocess
import sys

facet, batch, scenes, work, case = sys.argv[1:6]
work = os.path.join(work, case)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, 'out')
os.makedirs(out)


def write(name, text):
    path = os.path.join(work, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)
    return path


def jobs_file(jobs, name='jobs.json'):
    return write(name, json.dumps({'jobs': jobs}))


def scene_copy(name='lecture_sphere.json', folder=''):
    """A scene beside the job file (scene paths are confined to the job file's folder)."""
    target = os.path.join(work, folder, name)
    os.makedirs(os.path.dirname(target), exist_ok=True)
    shutil.copy(os.path.join(scenes, name), target)
    return os.path.relpath(target, work)


def check(argv, want, pattern, timeout=60):
    p = subprocess.run(argv, capture_output=True, timeout=timeout)
    message = p.stderr.decode('utf-8', 'replace')
    if p.returncode != want:
        sys.exit(f'{argv}: exit {p.returncode}, expected {want}:\n{message}')
    if not re.search(pattern, message):
        sys.exit(f'{argv}: message does not match /{pattern}/:\n{message}')
    print(f'ok: exit {want}: {message.strip().splitlines()[0] if message.strip() else ""}')
    return p


def run_batch(jobs, want, pattern, extra=(), timeout=60):
    return check([batch, jobs, '-o', out, '--progress', 'none',
                  '--shader-cache', os.path.join(work, 'cache')] + list(extra), want, pattern,
                 timeout)


def victim(name='victim.txt'):
    path = write(name, 'precious\n')
    return path, lambda: open(path).read() == 'precious\n'


def nothing_written():
    found = [os.path.join(r, n) for r, _, names in os.walk(out) for n in names]
    assert not found, f'files written: {found}'


if case == 'nul_in_output':
    # The NUL ended the name the system saw ("../victim.txt") after the extension check read
    # ".png": it overwrote victim.txt with a PNG.
    path, intact = victim()
    scene = scene_copy()
    for template in ['../victim.txt\u0000.png', 'a\u0000/b.png', 'x\u001b[31m.png',
                     'line\nbreak.png']:
        jobs = jobs_file([{'scene': scene, 'output': template}])
        escaped = json.dumps(template)[1:-1].replace('\\', '\\\\').replace('[', '\\[')
        run_batch(jobs, 2, r'jobs\.json: jobs\[0\]\.output = "%s": (a NUL|control) character'
                  % escaped)
        assert intact(), 'victim.txt was overwritten'
        nothing_written()
    check([facet, '-s', '16x16', '-o', os.path.join(work, 'x\u001b.png')], 2,
          r'<command line>: (-o|--output) = .*control characters are not allowed')
elif case == 'output_outside':
    path, intact = victim()
    scene = scene_copy()
    for template, why in [(path, 'absolute paths are not allowed'),
                          ('../victim.txt', r'"\.\." is not allowed'),
                          ('a/../../victim.png', r'"\.\." is not allowed')]:
        jobs = jobs_file([{'scene': scene, 'output': template}])
        run_batch(jobs, 2, r'jobs\.json: jobs\[0\]\.output = .*%s: outputs lie under the output '
                  r'folder \(--allow-outside-output' % why)
        assert intact()
    # A folder inside the output folder that is a link to elsewhere.
    elsewhere = os.path.join(work, 'elsewhere')
    os.makedirs(elsewhere)
    os.symlink(elsewhere, os.path.join(out, 'link'))
    jobs = jobs_file([{'scene': scene, 'output': 'link/a.png', 'size': 16}])
    run_batch(jobs, 2, r'jobs\[0\]\.output = "link/a\.png": "link/a\.png" leads out of the output '
              r'folder .* through a symbolic link')
    assert os.listdir(elsewhere) == []
    # Allowed, the same job writes there.
    run_batch(jobs, 0, r'1 rendered', ['--allow-outside-output'], timeout=120)
    assert os.listdir(elsewhere) == ['a.png'], os.listdir(elsewhere)
elif case == 'two_jobs_one_file':
    scene = scene_copy()
    os.makedirs(os.path.join(out, 'a'))
    os.symlink('a', os.path.join(out, 'b'))
    jobs = jobs_file([{'scene': scene, 'output': 'a/x.png', 'size': 16},
                      {'scene': scene, 'output': 'b/x.png', 'size': 16}])
    run_batch(jobs, 2, r'jobs\[1\]\.output = "b/x\.png": "b/x\.png" is also the output of jobs\[0\]')
    assert os.listdir(os.path.join(out, 'a')) == []
elif case == 'scene_outside':
    # The job file's folder is work/jobs; scenes elsewhere are refused unless allowed.
    jobs = os.path.join(work, 'jobs', 'jobs.json')
    os.makedirs(os.path.dirname(jobs))
    with open(jobs, 'w') as f:
        json.dump({'jobs': [{'scene': '/etc/passwd', 'output': 'a.png'}]}, f)
    p = run_batch(jobs, 2, r'jobs\.json: jobs\[0\]\.scene = "/etc/passwd": absolute paths are not '
                  r'allowed')
    with open(jobs, 'w') as f:
        json.dump({'jobs': [{'scene': '../lecture_sphere.json', 'output': 'a.png'}]}, f)
    scene_copy()
    run_batch(jobs, 2, r'jobs\[0\]\.scene = "\.\./lecture_sphere\.json": "\.\." is not allowed')
    # Allowed to read /etc/passwd, the message still does not show what is in it.
    with open(jobs, 'w') as f:
        json.dump({'jobs': [{'scene': '/etc/passwd', 'output': 'a.png'}]}, f)
    p = run_batch(jobs, 2, r'cannot load the scene: /etc/passwd: line 1 = \(not shown\): not JSON',
                  ['--allow-root', '/'])
    assert b'root:' not in p.stderr, p.stderr
    # With the scene's folder allowed, ".." resolves and the job renders.
    with open(jobs, 'w') as f:
        json.dump({'jobs': [{'scene': '../lecture_sphere.json', 'output': 'a.png', 'size': 16}]}, f)
    run_batch(jobs, 0, r'1 rendered', ['--allow-root', work], timeout=120)
elif case == 'escaped_messages':
    # An escape sequence in a field name must not reach the terminal, nor bytes that are not
    # UTF-8; a 5,000-character value is cut to its first 200 characters.
    scene = write('esc.json', json.dumps({'objects': [{'\u001b[2J\u001b]0;owned\u0007': 1}]}))
    p = check([facet, scene, '-o', os.path.join(out, 'x.png')], 2,
              r'esc\.json: objects\[0\]\.\\u001b\[2J\\u001b\]0;owned\\u0007 = 1: unknown field')
    assert b'\x1b' not in p.stderr and b'\x07' not in p.stderr, p.stderr
    with open(os.path.join(work.encode(), b'bad\xff\x1bname.json'), 'w') as f:
        f.write('{"objects": 1}')
    p = check([facet, os.path.join(work.encode(), b'bad\xff\x1bname.json'), '-o',
               os.path.join(out, 'x.png')], 2, r'bad\\xff\\u001bname\.json: objects = 1')
    assert b'\x1b' not in p.stderr and b'\xff' not in p.stderr, p.stderr
    long_uri = 'a' * 5000 + '.bin'
    model = write('long.gltf', json.dumps({'asset': {'version': '2.0'},
                                           'buffers': [{'uri': long_uri, 'byteLength': 4}]}))
    p = check([facet, model, '-o', os.path.join(out, 'x.png')], 2, r'long\.gltf: ')
    line = p.stderr.decode().strip()
    assert long_uri not in line and len(line) < 1500, line
    jobs = jobs_file([{'scene': scene_copy(), 'output': 'a.png', '\u001b[31mred': 1}])
    p = run_batch(jobs, 2, r'jobs\[0\]\.\\u001b\[31mred = 1: unknown field')
    assert b'\x1b' not in p.stderr
elif case == 'names_the_file_system_cannot_take':
    scene = scene_copy()
    long_name = 'n' * 250 + '.png'
    jobs = jobs_file([{'scene': scene, 'output': 'fine.png', 'size': 16},
                      {'scene': scene, 'output': long_name, 'size': 16}])
    run_batch(jobs, 2, r'jobs\[1\]\.output = .*is 254 bytes; an output\'s name may have at most 242')
    nothing_written()
    jobs = jobs_file([{'scene': scene, 'output': 'f' * 300 + '/a.png', 'size': 16}])
    run_batch(jobs, 2, r'jobs\[0\]\.output = .*is 300 bytes; the file system takes at most 255')
    check([facet, '-s', '16x16', '-o', os.path.join(out, long_name)], 2,
          r'<command line>: (-o|--output) = .*an output\'s name may have at most 242')
    # A float image in a PNG would silently be 8-bit: an error in both tools.
    check([facet, '-s', '16x16', '-f', 'float', '-o', os.path.join(out, 'f.png')], 2,
          r'--output = .*f\.png: a float image needs \.exr or \.tif')
    jobs = jobs_file([{'scene': scene, 'output': 'f.png', 'format': 'float', 'size': 16}])
    run_batch(jobs, 2, r'jobs\[0\]\.format = "float": float images need \.exr or \.tif')
    nothing_written()
elif case == 'special_files':
    # A FIFO with no writer would block the reader forever; each is refused at once.
    fifo = os.path.join(work, 'pipe.json')
    os.mkfifo(fifo)
    check([facet, fifo, '-o', os.path.join(out, 'x.png')], 2,
          r'pipe\.json: file = .*pipe\.json: is a FIFO \(named pipe\), not a scene or glTF file',
          timeout=20)
    gltf_fifo = os.path.join(work, 'pipe.gltf')
    os.mkfifo(gltf_fifo)
    check([facet, gltf_fifo, '-o', os.path.join(out, 'x.png')], 2, r'is a FIFO', timeout=20)
    model_scene = write('models.json', json.dumps({'models': [{'file': 'pipe.gltf'}]}))
    check([facet, model_scene, '-o', os.path.join(out, 'x.png')], 2,
          r'models\.json: models\[0\]\.file = "pipe\.gltf": is a FIFO \(named pipe\), not a glTF file',
          timeout=20)
    check([facet, '/dev/zero', '-o', os.path.join(out, 'x.png')], 2,
          r'/dev/zero: file = /dev/zero: is a character device', timeout=20)
    check([facet, work, '-o', os.path.join(out, 'x.png')], 2, r'is a directory', timeout=20)
    jobs_fifo = os.path.join(work, 'jobs-pipe.json')
    os.mkfifo(jobs_fifo)
    check([batch, jobs_fifo, '-o', out, '--progress', 'none'], 2,
          r'jobs-pipe\.json: file = .*: is a FIFO \(named pipe\), not a job file', timeout=20)
    jobs = jobs_file([{'scene': 'pipe.json', 'output': 'a.png'}])
    run_batch(jobs, 2, r'jobs\[0\]\.scene = "pipe\.json": cannot load the scene: .*is a FIFO', timeout=20)
    nothing_written()
elif case == 'memory_budget':
    # Refused before anything is allocated, with the figure (docs/LIMITS.md, "Memory budgets").
    check([facet, '-s', '16384x16384', '-o', os.path.join(out, 'big.png')], 2,
          r'<command line>: --size = 16384x16384: needs about 5[0-9]+ MiB .*one image may use at '
          r'most 4096 MiB')
    jobs = jobs_file([{'scene': '@default', 'output': 'big.png', 'size': 16384}])
    run_batch(jobs, 2, r'jobs\[0\]\.size = 16384x16384: needs about 5[0-9]+ MiB')
    nothing_written()
else:
    sys.exit(f'unknown case {case}')
