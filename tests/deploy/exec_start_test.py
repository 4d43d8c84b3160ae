#!/usr/bin/env python3
"""Each systemd unit's ExecStart line, run as the unit would run it (issue 23, "Tests CI runs").

The line is read from the unit file in deploy/systemd, with %i the robot's id, the programs taken
from the build (not /usr/bin) and /etc/corca/ a scratch folder, and run with its conf missing,
malformed in several ways, and good. A bad conf must give exactly one line on stderr, naming the
conf's file (and line and key where there is one), nothing on stdout, and the documented exit
code (docs/deploy.md): 2 for a conf that cannot be read, 3 for one that does not parse, holds a
value its flag refuses, lacks a key the process needs, or sets radius or speed. A good conf must
reach the process: it then waits on the conf's DDS domain, for the conf's time, and says so.

usage: exec_start_test.py UNIT_DIR BIN_DIR WORK_DIR
"""

import os
import shlex
import shutil
import subprocess
import sys

UNIT_DIR, BIN_DIR, WORK_DIR = sys.argv[1:4]
# A domain no other test uses (tests/dds_integration take 150-230 and 232).
DOMAIN = 231
ROBOT = "7"
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data")

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL: " + what)


def exec_start(unit, conf_dir):
    """The unit's ExecStart as argv, with the unit's specifiers and paths mapped here."""
    with open(os.path.join(UNIT_DIR, unit)) as f:
        lines = [l.strip() for l in f if l.strip().startswith("ExecStart=")]
    check(len(lines) == 1, f"{unit}: one ExecStart line, found {len(lines)}")
    argv = shlex.split(lines[0][len("ExecStart="):])
    out = []
    for arg in argv:
        arg = arg.replace("%i", ROBOT)
        if arg.startswith("/usr/bin/"):
            arg = os.path.join(BIN_DIR, arg[len("/usr/bin/"):])
        if arg.startswith("/etc/corca/"):
            arg = os.path.join(conf_dir, arg[len("/etc/corca/"):])
        out.append(arg)
    conf = [a for a in out if a.startswith(conf_dir)]
    check(len(conf) == 1, f"{unit}: ExecStart names one conf under /etc/corca, got {conf}")
    return out, conf[0] if conf else None


def run(unit, argv, conf_text, conf_path, expect_code, expect_in):
    label = f"{unit} with {'no conf' if conf_text is None else repr(conf_text)}"
    if os.path.exists(conf_path):
        os.remove(conf_path)
    if conf_text is not None:
        with open(conf_path, "w") as f:
            f.write(conf_text)
    p = subprocess.run(argv, capture_output=True, text=True, timeout=60)
    err = p.stderr.rstrip("\n")
    check(p.returncode == expect_code,
          f"{label}: exit {p.returncode}, expected {expect_code} ({err!r})")
    check(p.stdout == "", f"{label}: stdout should be empty, got {p.stdout!r}")
    check(err != "" and "\n" not in err, f"{label}: one line on stderr, got {err!r}")
    for text in expect_in:
        check(text in err, f"{label}: stderr {err!r} should contain {text!r}")
    print(f"ok: {label}: exit {p.returncode}: {err}")


def bad_confs(conf):
    """(text, exit code, what the line must say) shared by every unit."""
    return [
        (None, 2, [conf, "cannot read"]),
        ("domain 5\n", 3, [conf + ":1:", "Expected \":\""]),
        ("log_level: \"info\"\ndomian: 5\n", 3, [conf + ":2:", "domian"]),
        ("wait_s: 1\ndomain: 300\n", 3, [conf + ":2:", "domain:", "300"]),
        ("log_level: \"loud\"\n", 3, [conf + ":1:", "log_level:"]),
        ("dds_profile: \"/nonexistent/profile.xml\"\n", 3, [conf + ":1:", "dds_profile:"]),
        ("domain: 5\nradius: 0.3\n", 3, [conf + ":2:", "radius:"]),
        ("max_speed: 2\n", 3, [conf + ":1:", "max_speed:"]),
        ("speed: 5\n", 3, [conf + ":1:", "speed:"]),
    ]


def main():
    shutil.rmtree(WORK_DIR, ignore_errors=True)
    conf_dir = os.path.join(WORK_DIR, "etc-corca")
    os.makedirs(conf_dir)
    bus = f"domain: {DOMAIN}\nwait_s: 0.3\n"
    instance = (f"map: \"{os.path.abspath(os.path.join(DATA, 'maps', 'room-32-32-4.map'))}\"\n"
                f"scen: \"{os.path.abspath(os.path.join(DATA, 'scens', 'room-32-32-4-random-1.scen'))}\"\n")
    units = {
        "corca-agent@.service": [
            ("clock: \"sometimes\"\n", 3, [":1:", "clock:"]),
            ("robot_ns: \"9robot\"\n", 3, [":1:", "robot_ns:"]),
            ("cmd_topic: \"cmd vel\"\n", 3, [":1:", "cmd_topic:"]),
            (bus, 4, ["no coordinator", f"domain {DOMAIN}", "0.3"]),
        ],
        "corca-simhost.service": [
            ("record_every: 0\n", 3, [":1:", "record_every:"]),
            ("external_bases: [1, -2]\n", 3, [":1:", "external_bases:"]),
            (bus + "tolerate_loss: true\n", 4, ["no coordinator", f"domain {DOMAIN}", "0.3"]),
        ],
        "corca-coordinator.service": [
            (bus, 3, ["map: missing"]),
            (instance + "agents: 0\n", 3, [":3:", "agents:"]),
            (bus + instance + "agents: 2\n", 4, ["did not acknowledge", f"domain {DOMAIN}"]),
        ],
    }
    for unit, own in units.items():
        argv, conf = exec_start(unit, conf_dir)
        if conf is None:
            continue
        for text, code, expect in bad_confs(conf) + own:
            run(unit, argv, text, conf, code, expect)
    print(f"exec_start_test: {0 if failures else 1} passed, {1 if failures else 0} failed")
    return 1 if failures else 0


sys.exit(main())
