#!/usr/bin/env python3
"""docs/BATCH.md's Slurm array script on a real Slurm: a one-node cluster (munged, slurmctld,
slurmd) started in a scratch folder, the script taken from the page verbatim and submitted with
sbatch. Checks that the array renders every job exactly once, that its images are byte for byte
those of one unsharded facet_batch run, that no temporary is left and that every task exits 0;
then SIGKILLs one task's facet_batch in the middle of its shard, requeues the task with
scontrol and checks that it resumes (skips what it had written) to the same complete result.
Stops every daemon it started, by PID, and fails if anything it started is left running.

usage: slurm_array_test.py FACET_BATCH SCENES_DIR BATCH_MD WORK_DIR
Exit 77 (skipped) where Slurm is not installed or its daemons cannot be started here; any
failure once the cluster is up is a failure."""
import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batchdoc  # noqa: E402

SKIP = 77
tool, scenes, batch_md, work = (os.path.abspath(a) for a in sys.argv[1:5])
started = time.monotonic()
DEADLINE = started + 170  # the suite's budget for this test is 3 minutes


def skip(why):
    print(f'skipped: {why}')
    sys.exit(SKIP)


def remaining(what):
    left = DEADLINE - time.monotonic()
    if left <= 0:
        raise AssertionError(f'out of time while waiting for {what}')
    return left


# The script exactly as docs/BATCH.md shows it. The test gives it what a cluster user has: the
# tool on PATH, $SCRATCH and $TMPDIR, a working folder holding jobs/ and logs/; only --array
# (and --cpus-per-task, where the node has fewer CPUs than the script asks for) are given to
# sbatch on its command line, which overrides the script's #SBATCH lines.
SCRIPT = batchdoc.fenced_block(batch_md, 'A Slurm array of 16 tasks:', 'bash')
directives = dict(re.findall(r'^#SBATCH --([\w-]+)=(\S+)', SCRIPT, re.M))
for name in ('array', 'cpus-per-task', 'output', 'requeue'):
    assert name in directives or f'#SBATCH --{name}' in SCRIPT, f'the script lacks #SBATCH --{name}'
assert re.fullmatch(r'0-(\d+)', directives['array']), directives['array']
DOC_TASKS = int(directives['array'].split('-')[1]) + 1
assert DOC_TASKS == 16, f'the page says 16 tasks, its script says --array={directives["array"]}'
command = re.search(r'^srun facet_batch (\S+)', SCRIPT, re.M)
assert command, 'the script has no "srun facet_batch JOBS ..." line'
jobs_arg = command.group(1)
log_template = directives['output']

# --- What the cluster needs, or a skip ---------------------------------------------------------
programs = ['munged', 'mungekey', 'munge', 'unmunge', 'slurmctld', 'slurmd', 'sbatch', 'squeue', 'sinfo',
            'scontrol', 'scancel', 'srun']
missing = [p for p in programs if not (shutil.which(p) or os.path.exists(f'/usr/sbin/{p}'))]
if missing:
    skip(f'Slurm or munge is not installed (missing {", ".join(missing)}); scripts/setup.sh '
         'installs slurm-wlm and munge')
if os.geteuid() != 0:
    skip('a Slurm node runs jobs as root here (SlurmUser=root, SlurmdUser=root): run as root')


def program(name):
    return shutil.which(name) or f'/usr/sbin/{name}'


host = subprocess.run(['hostname', '-s'], capture_output=True, text=True).stdout.strip()
if not host:
    skip('hostname -s gives no name for the node')

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chmod(work, 0o755)
folders = {name: os.path.join(work, name) for name in ('state', 'spool', 'log', 'run', 'tmp', 'key')}
for path in folders.values():
    os.makedirs(path)
os.chmod(folders['key'], 0o700)
# munged wants its socket folder traversable by all; a Unix socket path is at most 107 bytes.
socket_dir = os.path.join(work, 'munge')
if len(socket_dir) > 90:
    import tempfile
    socket_dir = tempfile.mkdtemp(prefix='facet-munge-')
else:
    os.makedirs(socket_dir)
os.chmod(socket_dir, 0o755)
munge_socket = os.path.join(socket_dir, 'munge.socket')
munge_key = os.path.join(folders['key'], 'munge.key')
conf = os.path.join(work, 'slurm.conf')


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def node_cpus():
    p = subprocess.run([program('slurmd'), '-C'], capture_output=True, text=True)
    found = re.search(r'\bCPUs=(\d+)', p.stdout)
    return int(found.group(1)) if found else os.cpu_count() or 1


cpus = node_cpus()
ctld_port, slurmd_port = free_port(), free_port()
while slurmd_port == ctld_port:
    slurmd_port = free_port()
with open(conf, 'w') as f:
    f.write(f'''# A one-node cluster for slurm_array_test.py: everything in {work}
ClusterName=facet-test
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={folders['state']}
SlurmdSpoolDir={folders['spool']}
SlurmctldPidFile={folders['run']}/slurmctld.pid
SlurmdPidFile={folders['run']}/slurmd.pid
SlurmctldLogFile={folders['log']}/slurmctld.log
SlurmdLogFile={folders['log']}/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups, no systemd: processes are tracked through /proc.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
# Start batch jobs at once instead of gathering submissions for up to 3 s (the default).
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
# No accounting database: each job's state and exit code are written to a file instead.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc={folders['log']}/jobcomp.txt
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=facet Nodes={host} Default=YES MaxTime=INFINITE State=UP
''')

# The environment of everything this test runs: its own cluster, no shard settings of a cluster
# this test might itself be running in.
env = {k: v for k, v in os.environ.items()
       if not k.startswith(('SLURM_', 'SBATCH_', 'SRUN_', 'SALLOC_'))
       and k not in ('JOB_COMPLETION_INDEX', 'FACET_SHARD_COUNT', 'MESA_SHADER_CACHE_DIR')}
env.update(SLURM_CONF=conf, TMPDIR=folders['tmp'],
           PATH=os.path.dirname(tool) + os.pathsep + env.get('PATH', '/usr/bin:/bin'))

# --- Daemons -----------------------------------------------------------------------------------
daemons = []  # (name, Popen), in start order


def die_with_this_test():
    # PR_SET_PDEATHSIG: if this test is killed outright, the kernel stops the daemon too.
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)


def start(name, argv):
    log = open(os.path.join(folders['log'], f'{name}.out'), 'w')
    process = subprocess.Popen(argv, env=env, stdout=log, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL, preexec_fn=die_with_this_test)
    daemons.append((name, process))
    return process


def tail(name, lines=15):
    text = ''
    for path in (os.path.join(folders['log'], f'{name}.out'), os.path.join(folders['log'], f'{name}.log')):
        if os.path.exists(path):
            with open(path, errors='replace') as f:
                text += ''.join(f.readlines()[-lines:])
    return text


def slurm(*argv, check=True, cwd=None, extra_env=None):
    p = subprocess.run(list(argv), env=dict(env, **(extra_env or {})), cwd=cwd,
                       capture_output=True, text=True, timeout=60)
    if check and p.returncode != 0:
        raise AssertionError(f'{" ".join(argv)}: exit {p.returncode}\n{p.stdout}{p.stderr}')
    return p


def ours(pid):
    """Whether process pid was started by this test's cluster (its environment names our conf)."""
    try:
        with open(f'/proc/{pid}/environ', 'rb') as f:
            return f'SLURM_CONF={conf}'.encode() in f.read().split(b'\0')
    except OSError:
        return False


def leftovers():
    found = []
    for entry in os.listdir('/proc'):
        if entry.isdigit() and int(entry) != os.getpid() and ours(int(entry)):
            try:
                with open(f'/proc/{entry}/cmdline', 'rb') as f:
                    found.append((int(entry), f.read().replace(b'\0', b' ').decode(errors='replace')))
            except OSError:
                pass
    return found


def stop_everything():
    """Cancel our jobs, stop the daemons (newest first) by PID, then make sure that no process
    of this cluster is left; returns what had to be killed."""
    if any(p.poll() is None for name, p in daemons if name == 'slurmctld'):
        slurm('scancel', '--full', '--partition=facet', check=False)
        until = time.monotonic() + 15
        while time.monotonic() < until and slurm('squeue', '-h', check=False).stdout.strip():
            time.sleep(0.2)
    for name, process in reversed(daemons):
        if process.poll() is None:
            process.send_signal(signal.SIGTERM)
            try:
                process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
    killed = []
    for pid, cmdline in leftovers():
        try:
            os.kill(pid, signal.SIGKILL)
            killed.append(f'{pid} {cmdline}')
        except ProcessLookupError:
            pass
    return killed


def on_signal(number, _frame):
    raise SystemExit(f'stopped by signal {number}')


signal.signal(signal.SIGTERM, on_signal)
signal.signal(signal.SIGINT, on_signal)
signal.signal(signal.SIGHUP, on_signal)


def start_cluster():
    """Starts munged, slurmctld and slurmd; returns why not, or None once the node is idle."""
    key = subprocess.run([program('mungekey'), '--create', f'--keyfile={munge_key}'],
                         capture_output=True, text=True)
    if key.returncode != 0:
        return f'mungekey could not create a key: {key.stderr.strip()}'
    start('munged', [program('munged'), '--foreground', f'--key-file={munge_key}',
                     f'--socket={munge_socket}', f'--pid-file={folders["run"]}/munged.pid',
                     f'--seed-file={folders["key"]}/munged.seed',
                     f'--log-file={folders["log"]}/munged.log'])
    until = time.monotonic() + 15
    while True:
        cred = subprocess.run([program('munge'), '-n', '-S', munge_socket], capture_output=True)
        if cred.returncode == 0 and subprocess.run(
                [program('unmunge'), '-S', munge_socket], input=cred.stdout,
                capture_output=True).returncode == 0:
            break
        if daemons[-1][1].poll() is not None or time.monotonic() > until:
            return f'munged did not start:\n{tail("munged")}'
        time.sleep(0.1)
    start('slurmctld', [program('slurmctld'), '-D'])
    start('slurmd', [program('slurmd'), '-D'])
    until = time.monotonic() + 40
    state = ''
    while time.monotonic() < until:
        for name, process in daemons:
            if process.poll() is not None:
                return f'{name} exited with {process.returncode}:\n{tail(name)}'
        state = slurm('sinfo', '-h', '-n', host, '-o', '%T', check=False).stdout.strip()
        if state == 'idle':
            return None
        time.sleep(0.2)
    return (f'the node did not become idle (sinfo: "{state}"):\n{tail("slurmctld")}\n'
            f'{tail("slurmd")}')


# --- The work ----------------------------------------------------------------------------------
def write_jobs(folder, size, views):
    os.makedirs(os.path.join(folder, os.path.dirname(jobs_arg)), exist_ok=True)
    os.makedirs(os.path.join(folder, os.path.dirname(log_template)), exist_ok=True)
    with open(os.path.join(folder, 'array.sh'), 'w') as f:
        f.write(SCRIPT)
    # The scene goes next to the job file, where facet_batch looks for scenes by default.
    shutil.copy(os.path.join(scenes, 'lecture_sphere.json'),
                os.path.join(folder, os.path.dirname(jobs_arg)))
    with open(os.path.join(folder, jobs_arg), 'w') as f:
        f.write('{"jobs": [{"scene": "lecture_sphere.json", "size": [%d, %d], '
                '"output": "turntable/{view:03}.png", "turntable": {"views": %d}}]}\n'
                % (size, size, views))
    return os.path.join(folder, jobs_arg)


def files(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            with open(path, 'rb') as f:
                out[os.path.relpath(path, folder)] = f.read()
    return out


def unsharded(jobs, out):
    """One facet_batch process over the whole file, as on a laptop; its wall time."""
    t0 = time.monotonic()
    p = subprocess.run([tool, jobs, '--output-dir', out, '--progress', 'none',
                        '--shader-cache', os.path.join(folders['tmp'], 'facet-shader-cache')],
                       env=env, capture_output=True, text=True)
    wall = time.monotonic() - t0
    assert p.returncode == 0, f'unsharded run: exit {p.returncode}\n{p.stderr}'
    return wall


def shard_lists(jobs, tasks):
    """The output paths (relative to the output folder) of each of `tasks` shards."""
    base = os.path.join(work, 'listed')
    lists = []
    for i in range(tasks):
        p = subprocess.run([tool, jobs, '--list', '--shard', f'{i}/{tasks}', '--output-dir', base],
                           env=env, capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        lists.append([os.path.relpath(line.split('\t')[1], base) for line in p.stdout.splitlines()])
    return lists


def submit(folder, scratch, array=None):
    args = ['sbatch', '--parsable']
    if array:
        args.append(f'--array={array}')
    if cpus < int(directives['cpus-per-task']):
        args.append(f'--cpus-per-task={cpus // 2 or 1}')  # two tasks at a time on this node
    args.append('array.sh')
    job = slurm(*args, cwd=folder, extra_env={'SCRATCH': scratch}).stdout.strip().split(';')[0]
    assert job.isdigit(), f'sbatch printed "{job}"'
    return job


def wait_queue(job, what):
    while slurm('squeue', '-h', '-j', job, '-o', '%i', check=False).stdout.strip():
        remaining(what)
        time.sleep(0.1)


def records(job):
    """The jobcomp records of each task of array job `job`, oldest first: Slurm writes one each
    time a task ends, and one when it is requeued. {task: [(state, exit code), ...]}"""
    found = {}
    path = os.path.join(folders['log'], 'jobcomp.txt')
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                fields = dict(re.findall(r'(\w+)=(\S*)', line))
                if fields.get('ArrayJobId') == job:
                    found.setdefault(int(fields['ArrayTaskId']), []).append(
                        (fields['JobState'], fields['ExitCode']))
    return found


def completions(job):
    """The last record of each task: {task: (state, exit code)}."""
    return {task: history[-1] for task, history in records(job).items()}


def wait_completions(job, tasks):
    while True:
        final = completions(job)
        if len(final) == tasks and all(state not in ('PENDING', 'RUNNING') for state, _ in final.values()):
            return final
        remaining(f'the completion records of job {job}')
        time.sleep(0.1)


SUMMARY = re.compile(r'^facet_batch: shard (\d+)/(\d+): (\d+) of (\d+) jobs: (\d+) rendered, '
                     r'(\d+) skipped \(complete\), (\d+) failed', re.M)


def task_summary(folder, job, task):
    path = os.path.join(folder, log_template.replace('%A', job).replace('%a', str(task)))
    with open(path) as f:
        text = f.read()
    found = SUMMARY.findall(text)
    assert found, f'{path}: no summary line:\n{text}'
    return tuple(int(x) for x in found[-1]), text


def check_result(name, scratch, reference):
    out = files(os.path.join(scratch, 'out'))
    temporaries = [p for p in out if os.path.basename(p).startswith('.tmp-')]
    assert not temporaries, f'{name}: temporaries left: {temporaries}'
    assert set(out) == set(reference), (f'{name}: missing {sorted(set(reference) - set(out))}, '
                                        f'extra {sorted(set(out) - set(reference))}')
    differ = [p for p in reference if out[p] != reference[p]]
    assert not differ, f'{name}: differ from the unsharded run: {differ}'


def run_array(name, folder, scratch, tasks, reference, lists, array=None):
    """Submits the doc's script, waits, checks; returns the wall time from sbatch to the end."""
    t0 = time.monotonic()
    job = submit(folder, scratch, array)
    wait_queue(job, f'{name} (job {job})')
    wall = time.monotonic() - t0
    final = wait_completions(job, tasks)
    bad = {t: s for t, s in final.items() if s != ('COMPLETED', '0:0')}
    assert not bad, f'{name}: tasks not COMPLETED with exit code 0:0: {bad}'
    total = len(reference)
    for task in range(tasks):
        (shard, count, size, whole, rendered, skipped, failed), text = task_summary(folder, job, task)
        assert (shard, count, whole) == (task, tasks, total), f'{name}: task {task}:\n{text}'
        assert size == len(lists[task]) == rendered and skipped == failed == 0, \
            f'{name}: task {task} should render its {len(lists[task])} jobs, each once:\n{text}'
    assert sum(len(part) for part in lists) == total
    check_result(name, scratch, reference)
    print(f'ok: {name}: job {job}, {tasks} tasks rendered {total} images, each once, identical '
          f'to the unsharded run, every task COMPLETED 0:0, in {wall:.2f} s')
    return wall


def facet_batch_pid(job, task):
    """The facet_batch process of task `task` of array job `job`, found through its environment
    (scontrol listpids of an array's own id also lists its other tasks' processes)."""
    wanted = {f'SLURM_ARRAY_JOB_ID={job}'.encode(), f'SLURM_ARRAY_TASK_ID={task}'.encode(),
              f'SLURM_CONF={conf}'.encode()}
    for entry in os.listdir('/proc'):
        try:
            if not entry.isdigit() or os.path.basename(os.readlink(f'/proc/{entry}/exe')) != \
                    os.path.basename(tool):
                continue
            with open(f'/proc/{entry}/environ', 'rb') as f:
                if wanted <= set(f.read().split(b'\0')):
                    return int(entry)
        except OSError:
            pass
    return None


def kill_and_requeue(folder, scratch, tasks, reference, lists, array):
    victim = tasks - 1
    victim_outputs = lists[victim]
    out = os.path.join(scratch, 'out')
    job = submit(folder, scratch, array)
    element = f'{job}_{victim}'
    # In the middle of its shard: at least a quarter of its images written, and not all.
    wanted = max(1, len(victim_outputs) // 4)
    pid = None
    while True:
        remaining(f'task {element} to be under way')
        pid = pid or facet_batch_pid(job, victim)
        if pid and sum(os.path.exists(os.path.join(out, p)) for p in victim_outputs) >= wanted:
            break
        time.sleep(0.005)
    os.kill(pid, signal.SIGKILL)
    wait_queue(job, f'job {job} after the kill')
    done_before = [p for p in victim_outputs if os.path.exists(os.path.join(out, p))]
    assert len(done_before) < len(victim_outputs), \
        f'the kill came after task {element} had finished its shard'
    final = wait_completions(job, tasks)
    state, code = final[victim]
    assert state == 'FAILED' and code != '0:0', f'{element} after SIGKILL: {state} {code}'
    others = {t: s for t, s in final.items() if t != victim and s != ('COMPLETED', '0:0')}
    assert not others, f'tasks other than {victim} did not complete: {others}'
    print(f'ok: SIGKILLed facet_batch (pid {pid}) of task {element} with {len(done_before)} of '
          f'its {len(victim_outputs)} images written: the task ended {state}, exit code {code}')

    revoked = 'Job credential revoked'
    for attempt in range(1, 4):
        seen = len(records(job)[victim])
        ctld_log = os.path.join(folders['log'], 'slurmctld.log')
        with open(ctld_log, errors='replace') as f:
            refusals = f.read().count(revoked)
        slurm('scontrol', 'requeue', element)
        # Slurm holds a requeued job for two minutes, so that its new launch does not meet the
        # credential of its last run, which the node revoked (dated to the second); two seconds
        # are enough. Setting the start time (rather than waiting for it) also has the
        # scheduler look at the job at once instead of at its next backfill pass.
        time.sleep(2)
        slurm('scontrol', 'update', f'JobId={element}', 'StartTime=now')
        wait_queue(job, f'the requeued task {element}')
        while True:
            ended = [r for r in records(job)[victim][seen:] if r[0] not in ('PENDING', 'RUNNING')]
            if ended:
                break
            remaining(f'the completion record of the requeued {element}')
            time.sleep(0.1)
        if ended[0] == ('COMPLETED', '0:0'):
            break
        with open(ctld_log, errors='replace') as f:
            refused = f.read().count(revoked) > refusals
        assert refused and attempt < 3, f'requeued {element} ended {ended[0]}:\n{tail("slurmctld")}'
        print(f'note: the node refused the requeued {element} ({revoked}); requeued it again')
    (_, _, size, _, rendered, skipped, failed), text = task_summary(folder, job, victim)
    assert failed == 0 and rendered + skipped == size == len(victim_outputs), text
    assert skipped >= len(done_before) and rendered >= 1, \
        f'the requeued task should skip the {len(done_before)} images written before the kill:\n{text}'
    check_result('requeued array', scratch, reference)
    print(f'ok: requeued {element}: {skipped} images skipped (complete), {rendered} rendered, '
          f'COMPLETED 0:0; the union is identical to the unsharded run, no temporary left')


def main():
    why = start_cluster()
    if why:
        skip(f'Slurm could not be started on this machine: {why}')
    print(f'cluster up: node {host}, {cpus} CPUs, conf {conf} '
          f'({time.monotonic() - started:.1f} s)')
    figures = []

    # 1. The page's array as written (16 tasks) over a small 36-view turntable.
    small = os.path.join(work, 'small')
    jobs = write_jobs(small, 96, 36)
    unsharded(jobs, os.path.join(work, 'warm-up'))  # fills the shader cache the tasks share
    laptop = unsharded(jobs, os.path.join(small, 'reference'))
    reference = files(os.path.join(small, 'reference'))
    lists = shard_lists(jobs, DOC_TASKS)
    wall = run_array(f'--array={directives["array"]} as written', small,
                     os.path.join(small, 'scratch'), DOC_TASKS, reference, lists)
    figures.append(('36 x 96x96', DOC_TASKS, len(reference) / DOC_TASKS, laptop, wall))

    # 2. Longer tasks (sbatch --array=0-1 and 0-7), then 0-1 again with one task killed mid-run.
    large = os.path.join(work, 'large')
    jobs = write_jobs(large, 512, 200)
    laptop = unsharded(jobs, os.path.join(large, 'reference'))
    reference = files(os.path.join(large, 'reference'))
    lists = shard_lists(jobs, 2)
    wall = run_array('--array=0-1', large, os.path.join(large, 'scratch'), 2, reference, lists,
                     array='0-1')
    figures.append(('200 x 512x512', 2, len(reference) / 2, laptop, wall))
    wall = run_array('--array=0-7', large, os.path.join(large, 'scratch-8'), 8, reference,
                     shard_lists(jobs, 8), array='0-7')
    figures.append(('200 x 512x512', 8, len(reference) / 8, laptop, wall))
    kill_and_requeue(large, os.path.join(large, 'scratch-killed'), 2, reference, lists, '0-1')

    print('\n| job file | tasks | images per task | one process (s) | Slurm array, sbatch to last task done (s) |')
    print('|---|---|---|---|---|')
    for name, tasks, per_task, one, array in figures:
        print(f'| {name} | {tasks} | {per_task:.2f} | {one:.2f} | {array:.2f} |')


status = 0
try:
    main()
except AssertionError as e:
    print(f'FAILED: {e}', file=sys.stderr)
    status = 1
finally:
    killed = stop_everything()
    if killed:
        print('FAILED: left running after the daemons stopped, killed:\n  ' + '\n  '.join(killed),
              file=sys.stderr)
        status = status or 1
    if socket_dir != os.path.join(work, 'munge'):
        shutil.rmtree(socket_dir, ignore_errors=True)
print(f'test time {time.monotonic() - started:.1f} s')
sys.exit(status)
