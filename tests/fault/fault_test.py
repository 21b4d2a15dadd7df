#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Device faults: runs a tool with VK_LAYER_FACET_fault (fault_layer.cpp) failing chosen Vulkan
calls, and checks what the user is left with: the exit status, a message that names the failed
call and its result, and the files (docs/TESTING.md, "Device faults").
usage: fault_test.py facet|batch|view CASE TOOL SCENES_DIR WORK_DIR [XVFB_SH]
The layer's share/ folder (share/vulkan/implicit_layer.d/) comes from $FACET_FAULT_LAYER_SHARE."""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'batch'))
import pngcheck  # noqa: E402

EXIT_OK, EXIT_DEVICE = 0, 1  # README.md, "Exit status"

tool_kind, case, tool, scenes, work = sys.argv[1:6]
xvfb = sys.argv[6] if len(sys.argv) > 6 else None
source_dir = os.path.normpath(os.path.join(scenes, '..'))
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, what, output=''):
    """Records a failure unless condition holds."""
    if not condition:
        failures.append(what)
        print(f'FAIL: {what}')
        if output:
            print('  output:\n    ' + '\n    '.join(output.splitlines()[-25:]))


def run(args, fault=None, cwd=None, timeout=240):
    """Runs args with the fault layer enabled (and FACET_FAULT=fault); returns (code, output)."""
    env = dict(os.environ)
    env['XDG_DATA_DIRS'] = os.pathsep.join(
        [os.environ['FACET_FAULT_LAYER_SHARE'], env.get('XDG_DATA_DIRS') or '/usr/local/share:/usr/share'])
    env['FACET_FAULT_LAYER'] = '1'
    env.pop('FACET_FAULT', None)
    if fault:
        env['FACET_FAULT'] = fault
    p = subprocess.run(args, cwd=cwd or work, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=timeout, text=True, errors='replace')
    # Whatever failed, the program destroyed its device and instance (the layer reports those
    # still alive at exit, which a leak checker cannot see: the loader keeps them reachable).
    check('not destroyed' not in p.stdout, f'{" ".join(args[-3:])}: {fault}: Vulkan objects '
          'left alive', p.stdout)
    return p.returncode, p.stdout


def fired(output, call):
    """The calls the layer failed, as the (call, n, result) it announced."""
    return [m for m in re.findall(r'facet_fault: (\w+) call (\d+) -> (\w+)', output)
            if m[0] == call]


def names_the_failure(output, prefix, call, result):
    """The tool's own error line names the failed call (unless call is None) and its result."""
    return any(line.startswith(prefix) and (call is None or call in line) and result in line
               for line in output.splitlines())




def leftovers(folder):
    return sorted(os.listdir(folder))


# ---------------------------------------------------------------------------------- facet
def facet_case(call, nth, result, scene, out_name='out.png', size='48x48', named=''):
    """One run of facet with `call`'s nth call failing: True when the fault fired."""
    out_dir = os.path.join(work, f'{os.path.basename(scene)}-{call}-{nth}-{result}')
    os.makedirs(out_dir)
    code, output = run([tool, '--validation', '-s', size, '-o', os.path.join(out_dir, out_name),
                        scene], fault=f'{call}:{nth}:{result}')
    label = f'facet with {call}:{nth}:{result}'
    if not fired(output, call):
        check(code == EXIT_OK, f'{label}: not reached, yet exit {code}', output)
        check(leftovers(out_dir) == [out_name], f'{label}: not reached: {leftovers(out_dir)}')
        return False
    check(code == EXIT_DEVICE, f'{label}: exit {code}, expected {EXIT_DEVICE}', output)
    named = call if named == '' else named
    check(names_the_failure(output, 'facet: ', named, result),
          f'{label}: no error line names {named} and {result}', output)
    check('validation:' not in output, f'{label}: validation messages', output)
    check(leftovers(out_dir) == [], f'{label}: files left: {leftovers(out_dir)}')
    return True


def sweep(call, result, scene, limit=80):
    """Fails each call of the kind in turn until a run no longer reaches one."""
    n = 1
    while facet_case(call, n, result, scene):
        n += 1
        if n > limit:
            check(False, f'{call}: still failing after {limit} calls')
            break
    check(n > 1, f'{call}: no call reached')
    print(f'{call} -> {result}: {n - 1} call(s) failed in turn')


def facet_tests():
    sphere = os.path.join(scenes, 'lecture_sphere.json')
    duck = os.path.join(source_dir, 'tests', 'data', 'gltf', 'sample-models', 'Duck', 'Duck.glb')
    if case == 'alloc_sweep':
        sweep('vkAllocateMemory', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', sphere)
        sweep('vkAllocateMemory', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', duck)  # and its texture
    elif case == 'image_sweep':
        sweep('vkCreateImage', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', sphere)
        sweep('vkCreateImage', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', duck)
    elif case == 'buffer_sweep':
        sweep('vkCreateBuffer', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', sphere)
    elif case == 'host_memory':
        for call in ('vkAllocateMemory', 'vkCreateImage', 'vkCreateBuffer'):
            for nth in (1, 2):
                check(facet_case(call, nth, 'VK_ERROR_OUT_OF_HOST_MEMORY', sphere),
                      f'{call}:{nth} not reached')
    elif case == 'context':
        # A throw in the middle of building the context (after the instance and the debug
        # messenger): no device matches, or creating the device fails.
        code, output = run([tool, '--validation', '--device', 'no such gpu', '-s', '16x16', '-o',
                            os.path.join(work, 'never.png')])
        check(code == EXIT_DEVICE and 'no device name contains' in output,
              f'unknown device: exit {code}', output)
        for result in ('VK_ERROR_INITIALIZATION_FAILED', 'VK_ERROR_OUT_OF_HOST_MEMORY'):
            code, output = run([tool, '--validation', '-s', '16x16', '-o',
                                os.path.join(work, 'never.png')],
                               fault=f'vkCreateDevice:1:{result}')
            check(bool(fired(output, 'vkCreateDevice')), f'vkCreateDevice: not reached', output)
            check(code == EXIT_DEVICE and names_the_failure(output, 'facet: ', 'vkCreateDevice',
                                                            result),
                  f'vkCreateDevice -> {result}: exit {code}', output)
        check(leftovers(work) == [], f'files left: {leftovers(work)}')
    elif case == 'device_lost_submit':
        check(facet_case('vkQueueSubmit2', 1, 'VK_ERROR_DEVICE_LOST', sphere), 'frame submit')
        check(facet_case('vkQueueSubmit', 1, 'VK_ERROR_DEVICE_LOST', duck), 'texture upload')
    elif case == 'device_lost_wait':
        check(facet_case('vkWaitForFences', 1, 'VK_ERROR_DEVICE_LOST', sphere), 'frame wait')
        check(facet_case('vkWaitForFences', 1, 'VK_ERROR_DEVICE_LOST', duck), 'upload wait')
    else:
        sys.exit(f'unknown case {case}')


# ---------------------------------------------------------------------------------- batch
def batch_tests():
    views = 10
    jobs = os.path.join(work, 'jobs.json')
    # Each job a size of its own, so that each one allocates its own render targets.
    sizes = ', '.join(f'[{40 + 4 * i}, 40]' for i in range(views))
    with open(jobs, 'w') as f:
        f.write('{"defaults": {"scene": "%s/lecture_sphere.json"},\n'
                ' "jobs": [{"output": "img/{width}.png", "sweep": {"size": [%s]}}]}\n'
                % (scenes, sizes))
    out = os.path.join(work, 'out')

    def command(folder):
        return [tool, jobs, '-o', folder, '--validation', '--allow-root', scenes,
                '--frames-in-flight', '2', '--progress', 'none',
                '--shader-cache', os.path.join(work, 'cache')]

    code, output = run(command(os.path.join(work, 'clean')))
    check(code == EXIT_OK, f'clean run: exit {code}', output)
    img = os.path.join(out, 'img')
    call, result, nth = {
        'device_lost_submit': ('vkQueueSubmit2', 'VK_ERROR_DEVICE_LOST', 6),
        'device_lost_wait': ('vkWaitForFences', 'VK_ERROR_DEVICE_LOST', 5),
        'out_of_device_memory': ('vkAllocateMemory', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', None),
        'image_out_of_host_memory': ('vkCreateImage', 'VK_ERROR_OUT_OF_HOST_MEMORY', None),
        'buffer_out_of_device_memory': ('vkCreateBuffer', 'VK_ERROR_OUT_OF_DEVICE_MEMORY', None),
    }[case]
    named = call
    if nth is None:
        # The first such call that falls after the first image and before the last.
        for n in range(2, 300, 2):
            shutil.rmtree(out, ignore_errors=True)
            code, output = run(command(out), fault=f'{call}:{n}:{result}')
            if not fired(output, call):
                break
            if 0 < (len(os.listdir(img)) if os.path.isdir(img) else 0) < views:
                nth = n
                break
        check(nth is not None, 'no allocation falls between the first and the last image')
        if nth is None:
            return
    else:
        code, output = run(command(out), fault=f'{call}:{nth}:{result}')
    label = f'facet_batch with {call}:{nth}:{result}'
    check(bool(fired(output, call)), f'{label}: fault not reached', output)
    check(code == EXIT_DEVICE, f'{label}: exit {code}, expected {EXIT_DEVICE}', output)
    check(names_the_failure(output, 'facet_batch: ', named, result),
          f'{label}: no error line names {named} and {result}', output)
    check('validation:' not in output, f'{label}: validation messages', output)
    finished = sorted(os.listdir(img)) if os.path.isdir(img) else []
    check(all(name.endswith('.png') and not name.startswith('.tmp-') for name in finished),
          f'{label}: temporaries left: {finished}')
    check(0 < len(finished) < views, f'{label}: {len(finished)} of {views} images finished; '
          'the fault should fall part-way', output)
    before = {}
    for name in finished:
        path = os.path.join(img, name)
        try:
            width, height, _ = pngcheck.decode(path)
            check((width, height) == (int(name[:-4]), 40), f'{name}: {width}x{height}')
        except pngcheck.PngError as e:
            check(False, f'{label}: {name} does not decode: {e}')
        with open(path, 'rb') as f:
            before[name] = f.read()
    # Run again without the fault: the finished images are skipped, the rest rendered.
    code, output = run(command(out))
    check(code == EXIT_OK, f'resume: exit {code}', output)
    check(f'{views - len(finished)} rendered, {len(finished)} skipped' in output,
          f'resume: expected {views - len(finished)} rendered, {len(finished)} skipped', output)
    final = sorted(os.listdir(img))
    check(len(final) == views and all(not n.startswith('.tmp-') for n in final),
          f'resume: {final}')
    for name in final:
        path = os.path.join(img, name)
        with open(path, 'rb') as f:
            data = f.read()
        if name in before:
            check(data == before[name], f'resume: {name} was rewritten')
        with open(os.path.join(work, 'clean', 'img', name), 'rb') as f:
            check(pngcheck.decode(path)[2] == pngcheck.decode(f.name)[2],
                  f'resume: {name} differs from the clean run')
    print(f'{label}: {len(finished)} of {views} finished before the fault; resumed')


# ---------------------------------------------------------------------------------- view
def view_tests():
    frames = 8
    command = [xvfb, tool, '--validation', '--size', '64x48', '--frames', str(frames)]
    cases = {
        # call, n, result, expected exit, swapchains created (None: a failure)
        'acquire_out_of_date': ('vkAcquireNextImageKHR', 3, 'VK_ERROR_OUT_OF_DATE_KHR', EXIT_OK),
        'present_out_of_date': ('vkQueuePresentKHR', 3, 'VK_ERROR_OUT_OF_DATE_KHR', EXIT_OK),
        'acquire_surface_lost': ('vkAcquireNextImageKHR', 3, 'VK_ERROR_SURFACE_LOST_KHR',
                                 EXIT_DEVICE),
        'present_surface_lost': ('vkQueuePresentKHR', 3, 'VK_ERROR_SURFACE_LOST_KHR', EXIT_DEVICE),
        'device_lost_submit': ('vkQueueSubmit2', 3, 'VK_ERROR_DEVICE_LOST', EXIT_DEVICE),
        'device_lost_present': ('vkQueuePresentKHR', 3, 'VK_ERROR_DEVICE_LOST', EXIT_DEVICE),
    }
    call, nth, result, want = cases[case]
    code, output = run(command, fault=f'{call}:{nth}:{result}')
    label = f'facet_view with {call}:{nth}:{result}'
    check(bool(fired(output, call)), f'{label}: fault not reached', output)
    check(code == want, f'{label}: exit {code}, expected {want}', output)
    check('validation:' not in output, f'{label}: validation messages', output)
    if want == EXIT_OK:
        # The swapchain was made again and every frame presented.
        m = re.search(r'(\d+) frames presented, \d+ skipped while minimised, (\d+) swapchain',
                      output)
        check(m is not None and int(m.group(1)) == frames, f'{label}: frames', output)
        check(m is not None and int(m.group(2)) >= 2, f'{label}: swapchain not re-created',
              output)
    else:
        check(names_the_failure(output, 'facet_view: ', call, result),
              f'{label}: no error line names {call} and {result}', output)
    print(f'{label}: exit {code}')


{'facet': facet_tests, 'batch': batch_tests, 'view': view_tests}[tool_kind]()
if failures:
    print(f'{len(failures)} failure(s)')
    sys.exit(1)
print('ok')
