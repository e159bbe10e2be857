#!/usr/bin/env python3
"""Keeps docker/ honest where no Docker engine, cluster or Slurm runs.

- compose.yaml and k8s/antsar.yaml parse as YAML; every `antsar run` they
  hold (each indexed pod's too, its shell arithmetic done by sh) is accepted
  by this build's `antsar run --dry-run`;
- slurm/antsar.sbatch runs end to end with stand-ins for srun and scontrol,
  each of its tasks' `antsar run` checked the same way;
- in each file the launchers share their scenario flags, domain and run id,
  and together start the world and the relay once and every agent once;
- the Dockerfile builds with scripts/setup (what CI runs) and copies
  binaries this build has; its runtime packages are real Debian packages.

usage: check_docker_files.py SOURCE_DIR BIN_DIR
"""
import os
import re
import shlex
import stat
import subprocess
import sys
import tempfile

import yaml

SRC, BIN = sys.argv[1], sys.argv[2]
ANTSAR = os.path.join(BIN, "antsar")
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def dry_run(args, where):
    """args: what follows `antsar` (starting with "run"). Returns the plan line."""
    p = subprocess.run([ANTSAR] + args + ["--dry-run"], capture_output=True, text=True)
    if p.returncode != 0 or "would start" not in p.stdout:
        fail(f"{where}: antsar {' '.join(args)} --dry-run: exit {p.returncode}: {p.stdout.strip()} {p.stderr.strip()}")
    return p.stdout


def split(args):
    """(roles, everything but the per-launcher flags) of one antsar run."""
    roles, shared, skip = None, [], False
    for i, a in enumerate(args):
        if skip:
            skip = False
            continue
        if a == "--roles":
            roles, skip = args[i + 1], True
        elif a in ("--json", "--peers"):
            skip = True
        elif a != "--quiet":
            shared.append(a)
    return roles, shared


def check_team(launchers, where):
    """launchers: list of antsar run argument lists of one run."""
    shared = {tuple(split(a)[1]) for a in launchers}
    if len(shared) != 1:
        fail(f"{where}: the launchers differ in scenario flags, domain or run id: {shared}")
    args = launchers[0]
    agents = int(args[args.index("--agents") + 1])
    world = relay = 0
    hosted = []
    for a in launchers:
        for part in split(a)[0].split(","):
            if part == "world":
                world += 1
            elif part == "relay":
                relay += 1
            elif part == "agents":
                hosted += range(agents)
            else:
                m = re.fullmatch(r"agents=(\d+)-(\d+)", part)
                if not m:
                    fail(f"{where}: role {part!r} not understood here")
                    continue
                hosted += range(int(m.group(1)), int(m.group(2)) + 1)
    if world != 1 or relay != 1:
        fail(f"{where}: world x{world}, relay x{relay} (want once each)")
    if sorted(hosted) != list(range(agents)):
        fail(f"{where}: agents started {sorted(hosted)}, want 0..{agents - 1} once each")


def compose():
    where = "docker/compose.yaml"
    doc = yaml.safe_load(open(os.path.join(SRC, where)))
    launchers = []
    for name, svc in doc["services"].items():
        cmd = svc["command"]
        dry_run(cmd, f"{where} service {name}")
        launchers.append(cmd[1:])
    check_team(launchers, where)


def kubernetes():
    where = "docker/k8s/antsar.yaml"
    docs = [d for d in yaml.safe_load_all(open(os.path.join(SRC, where))) if d]
    launchers = []
    for d in docs:
        if d["kind"] != "Job":
            continue
        spec = d["spec"]
        c = spec["template"]["spec"]["containers"][0]
        if c.get("command") == ["sh", "-c"]:
            script = c["args"][0]
            for k in range(spec.get("completions", 1)):
                # The pod's own shell does the arithmetic of its index.
                line = subprocess.run(["sh", "-c", "echo " + script.replace("exec antsar", "antsar")],
                                      env={"JOB_COMPLETION_INDEX": str(k), "PATH": "/usr/bin:/bin"},
                                      capture_output=True, text=True).stdout
                args = shlex.split(line)[1:]
                dry_run(args, f"{where} {d['metadata']['name']} index {k}")
                launchers.append(args[1:])
        else:
            dry_run(c["args"], f"{where} {d['metadata']['name']}")
            launchers.append(c["args"][1:])
    check_team(launchers, where)


def slurm():
    where = "docker/slurm/antsar.sbatch"
    with tempfile.TemporaryDirectory() as fake:
        log = os.path.join(fake, "launchers")

        def tool(name, body):
            path = os.path.join(fake, name)
            with open(path, "w") as f:
                f.write("#!/bin/bash\n" + body)
            os.chmod(path, os.stat(path).st_mode | stat.S_IEXEC)

        tool("scontrol", "echo node-a; echo node-b; echo node-c\n")
        tool("srun", 'n=3; for i in $(seq 0 $((n - 1))); do SLURM_PROCID=$i "${@:2}" || exit 1; done\n')
        # `antsar` on the path: records its arguments, then dry-runs them.
        tool("antsar", f'printf "%s\\n" "$*" >> {log}; exec {ANTSAR} "$@" --dry-run\n')
        env = dict(os.environ, PATH=fake + ":" + os.environ["PATH"], SLURM_JOB_NODELIST="node-[a-c]",
                   SLURM_JOB_ID="99")
        p = subprocess.run(["bash", os.path.join(SRC, where)], env=env, capture_output=True, text=True)
        if p.returncode != 0 or p.stdout.count("would start") != 3:
            fail(f"{where}: exit {p.returncode}: {p.stdout} {p.stderr}")
        launchers = [shlex.split(l)[1:] for l in open(log).read().splitlines()] if os.path.exists(log) else []
        if len(launchers) == 3:
            check_team(launchers, where)
        if any("--peers" not in a or a[a.index("--peers") + 1] != "node-a" for a in launchers):
            fail(f"{where}: the agents must ask the first node for the world and the relay")


def dockerfile():
    where = "docker/Dockerfile"
    text = open(os.path.join(SRC, where)).read()
    if not re.search(r"^RUN scripts/setup\s*$", text, re.M):
        fail(f"{where}: the build stage must run scripts/setup (the steps CI runs)")
    for b in re.findall(r"/src/build/bin/([\w-]+)", text):
        if not os.path.exists(os.path.join(BIN, b)):
            fail(f"{where}: copies build/bin/{b}, which this build does not make")
    m = re.search(r"apt-get install -y --no-install-recommends ([^&]+)&&", text)
    pkgs = m.group(1).replace("\\", " ").split() if m else []
    if not pkgs:
        fail(f"{where}: no runtime packages found")
    for pkg in pkgs:
        if subprocess.run(["dpkg-query", "-W", pkg], capture_output=True).returncode != 0 and \
           subprocess.run(["apt-cache", "show", pkg], capture_output=True).returncode != 0:
            fail(f"{where}: runtime package {pkg} is not a Debian package here")


for check in (compose, kubernetes, slurm, dockerfile):
    try:
        check()
    except Exception as e:  # a file that does not parse, a key that is missing
        fail(f"{check.__name__}: {type(e).__name__}: {e}")
print("docker files:", "ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
