#!/usr/bin/python3
"""Latency of `sil ros` (ROS 1) beside the same turns in the simulator.

Starts a roscore of its own, the project's rospy base
(crates/sil-ros/tests/fixtures/ros1_base.py, no move_base: turns are driven
on /cmd_vel), `sil ros --ephemeral`, and the probe
(crates/sil-ros/tests/fixtures/ros1_probe.py turns), which publishes N
utterances on /llm_input (questions and 10° turns, alternately) and times
the first /llm_output (questions) and the first non-zero /cmd_vel (turns);
a turn the agent asks about is answered with its first option and left out
of the timings (counted as "asked").
Then it feeds the same utterances to `sil chat --json --ephemeral` and
times the first reply event (questions) and the belief event (turns: the
decision, after which the simulator executes at once). Then it times
emergency stops: /emergency_stop published -> first zero /cmd_vel, during
a drive.

    python3 bench/ros/latency.py --sil target/release/sil --n 200 --stops 30 --out bench/results/ros.json
    SIL_CYCLONEDDS_PYTHON=~/.cache/sil-cyclonedds/bin/python \
      python3 bench/ros/latency.py --ros2 --sil target/release/sil --n 200 --stops 30 --out bench/results/ros2.json

With --ros2 the base, the probe and the stops are Cyclone DDS peers
(crates/sil-ros/tests/fixtures/ros2_dds.py) and `sil ros --ros2` joins
their domain.
"""

import argparse
import json
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, "..", "..", "crates", "sil-ros", "tests", "fixtures")
UTTERANCES = [("where are you?", False), ("turn left 10 degrees", True),
              ("what is your orientation?", False), ("turn right 10 degrees", True)]


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100.0 * (len(xs) - 1))))]


def summary(xs):
    return {"n": len(xs), "p50_ms": round(pct(xs, 50), 2), "p99_ms": round(pct(xs, 99), 2),
            "mean_ms": round(statistics.mean(xs), 2)}


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def start(cmd, env, log):
    return subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


def stop(p):
    try:
        os.killpg(p.pid, signal.SIGINT)
        p.wait(10)
    except Exception:
        os.killpg(p.pid, signal.SIGKILL)


def ros_side(args, env, tmp):
    procs = []
    try:
        port = free_port()
        env = dict(env, ROS_MASTER_URI="http://localhost:%d/" % port, ROS_HOSTNAME="localhost", ROS_HOME=tmp)
        procs.append(start(["roscore", "-p", str(port)], env, open(os.path.join(tmp, "roscore.log"), "w")))
        for _ in range(100):
            if subprocess.run(["rostopic", "list"], env=env, capture_output=True).returncode == 0:
                break
            time.sleep(0.3)
        procs.append(start(["/usr/bin/python3", os.path.join(FIXTURES, "ros1_base.py"), "--no-move-base"],
                           env, open(os.path.join(tmp, "base.log"), "w")))
        silog = os.path.join(tmp, "sil.log")
        procs.append(start([args.sil, "--threads", "1", "ros", "--ephemeral"], env, open(silog, "w")))
        for _ in range(600):
            if "sil ros: node" in open(silog).read():
                break
            time.sleep(0.2)
        out = os.path.join(tmp, "ros.jsonl")
        subprocess.run(["/usr/bin/python3", os.path.join(FIXTURES, "ros1_probe.py"), "turns", "--n", str(args.n),
                        "--out", out], env=env, check=True)
        rows = [json.loads(l) for l in open(out)]
        stops = []
        for i in range(args.stops):
            subprocess.run(["rostopic", "pub", "-1", "/llm_input", "std_msgs/String", "data: 'go forward 5 meters'"],
                           env=env, check=True, capture_output=True)
            r = subprocess.run(["/usr/bin/python3", os.path.join(FIXTURES, "ros1_probe.py"), "stop"],
                               env=env, check=True, capture_output=True, text=True)
            t = json.loads(r.stdout.strip().splitlines()[-1])
            if t["zero_ms"] is None:
                sys.exit("stop %d: no zero velocity within 2 s" % i)
            stops.append(t["zero_ms"])
            time.sleep(0.5)
        return rows, stops
    finally:
        for p in reversed(procs):
            stop(p)


def ros2_side(args, env, tmp):
    """The same over ROS 2: Cyclone DDS peers (ros2_dds.py) in a domain of their own."""
    py = os.environ.get("SIL_CYCLONEDDS_PYTHON", "python3")
    dds = os.path.join(FIXTURES, "ros2_dds.py")
    env = dict(env, ROS_DOMAIN_ID=str(args.domain))
    procs = []
    try:
        procs.append(start([py, dds, "base"], env, open(os.path.join(tmp, "base.log"), "w")))
        silog = os.path.join(tmp, "sil.log")
        procs.append(start([args.sil, "--threads", "1", "ros", "--ros2", "--ephemeral"], env, open(silog, "w")))
        for _ in range(600):
            if "sil ros: node" in open(silog).read():
                break
            time.sleep(0.2)
        out = os.path.join(tmp, "ros2.jsonl")
        subprocess.run([py, dds, "turns", "--n", str(args.n), "--out", out], env=env, check=True)
        rows = [json.loads(l) for l in open(out)]
        stops = []
        for i in range(args.stops):
            subprocess.run([py, dds, "say", "/llm_input", "go forward 5 meters"], env=env, check=True,
                           capture_output=True)
            r = subprocess.run([py, dds, "stop"], env=env, check=True, capture_output=True, text=True)
            t = json.loads(r.stdout.strip().splitlines()[-1])
            if t["zero_ms"] is None:
                sys.exit("stop %d: no zero velocity within 2 s" % i)
            stops.append(t["zero_ms"])
            time.sleep(0.5)
        return rows, stops
    finally:
        for p in reversed(procs):
            stop(p)


def sim_side(args, env, n):
    p = subprocess.Popen([args.sil, "--threads", "1", "chat", "--json", "--ephemeral"], env=env,
                         stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
    rows = []
    try:
        # One turn first: the models load before the clock runs.
        p.stdin.write("where are you?\n")
        while json.loads(p.stdout.readline())["type"] != "done":
            pass
        for i in range(n):
            text, moves = UTTERANCES[i % len(UTTERANCES)]
            t0 = time.time()
            p.stdin.write(text + "\n")
            first = {}
            while True:
                ev = json.loads(p.stdout.readline())
                k = ev["type"]
                if k not in first:
                    first[k] = (time.time() - t0) * 1000.0
                if k == "done":
                    break
            rows.append({"turn": i, "text": text, "reply_ms": first.get("reply"),
                         "decided_ms": first.get("belief"), "moves": moves,
                         "asked": "clarification" in first})
            if "clarification" in first:
                p.stdin.write("1\n")
                while json.loads(p.stdout.readline())["type"] != "done":
                    pass
    finally:
        p.stdin.close()
        p.wait(30)
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sil", required=True)
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--stops", type=int, default=50)
    ap.add_argument("--out", required=True)
    ap.add_argument("--ros2", action="store_true", help="ROS 2 over DDS (Cyclone DDS peers) instead of ROS 1")
    ap.add_argument("--domain", type=int, default=123, help="the DDS domain of --ros2")
    args = ap.parse_args()
    env = dict(os.environ)
    with tempfile.TemporaryDirectory() as tmp:
        ros, stops = (ros2_side if args.ros2 else ros_side)(args, env, tmp)
    sim = sim_side(args, env, args.n)
    moves = {t for t, m in UTTERANCES if m}
    timed = lambda rows: [r for r in rows if not r["asked"]]
    result = {
        "turns": args.n,
        "middleware": "ROS 2 (Cyclone DDS peers)" if args.ros2 else "ROS 1 (roscore, rospy)",
        "ros": {
            "asked": sum(r["asked"] for r in ros),
            "question_first_reply": summary([r["reply_ms"] for r in timed(ros) if r["text"] not in moves]),
            "turn_first_cmd_vel": summary([r["cmd_vel_ms"] for r in timed(ros) if r["text"] in moves]),
        },
        "simulator": {
            "asked": sum(r["asked"] for r in sim),
            "question_first_reply": summary([r["reply_ms"] for r in timed(sim) if not r["moves"]]),
            "turn_decided": summary([r["decided_ms"] for r in timed(sim) if r["moves"]]),
        },
        "emergency_stop_to_zero_velocity": summary(stops),
    }
    json.dump(result, open(args.out, "w"), indent=2)
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
