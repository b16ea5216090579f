#!/usr/bin/env bash
# Starts two `sil ros --ros2` nodes at once, each beside a Cyclone DDS base
# with a Nav2 navigator (crates/sil-ros/tests/fixtures/ros2_dds.py), ROUNDS
# times, and counts the starts that printed no "sil ros: node" within 25 s:
# the RustDDS start-up deadlock that `ros2::paced` avoids (3 of 16 before
# it, 0 of 20 after, 2026-12-22). Needs a debug build and the cyclonedds
# venv: SIL_CYCLONEDDS_PYTHON=… bash bench/ros/start_hang.sh [ROUNDS]
set -u
cd "$(dirname "$0")/../.."
rounds=${1:-10}
py=${SIL_CYCLONEDDS_PYTHON:-python3}
fixture=crates/sil-ros/tests/fixtures/ros2_dds.py
out=$(mktemp -d)
hung=0
for r in $(seq "$rounds"); do
  for d in 150 151; do
    ROS_DOMAIN_ID=$d timeout 40 "$py" "$fixture" base --nav2 >"$out/base$d" 2>&1 &
    ROS_DOMAIN_ID=$d timeout 40 ./target/debug/sil --threads 1 ros --ros2 --ephemeral >"$out/sil$d" 2>&1 &
  done
  sleep 25
  for d in 150 151; do
    grep -q "sil ros: node" "$out/sil$d" || hung=$((hung + 1))
  done
  pkill -f "ros --ros2 --ephemeral"; pkill -f "ros2_dds.py base"; sleep 2
done
echo "$hung of $((2 * rounds)) starts hung"
