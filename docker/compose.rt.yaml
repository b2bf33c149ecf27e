# The arm's 1 kHz loop under SCHED_FIFO in its container (an overlay of compose.yaml):
#
#   docker compose -f compose.yaml -f docker/compose.rt.yaml up --exit-code-from watch
#
# Needs a daemon that hands containers a real-time budget where the kernel has RT group
# scheduling (cgroup v1 with /sys/fs/cgroup/cpu/cpu.rt_runtime_us): dockerd --cpu-rt-runtime=950000,
# or "cpu-rt-runtime": 950000 in /etc/docker/daemon.json. Without that budget a container that
# asks for one is refused at start, so this is not part of compose.yaml; docker/ci-compose.sh
# adds it when the daemon has the budget (it starts its own dockerd with it). Without it the
# loop falls back to nice -10 (see docs/compose.md).
services:
  arm:
    # microseconds per second the arm's FIFO threads may run: the loop and, one priority below
    # it, the publisher, the target reader, the recording and Zenoh's threads. The whole arm
    # process uses ~40 % of a core with its recording on; a budget it could reach would throttle
    # the loop with the rest, so it gets most of the daemon's (the camera renders in a process of
    # its own at normal priority, outside the budget)
    cpu_rt_runtime: 800000
    cpu_rt_period: 1000000
    # the service runs as the unprivileged user fathom (docker/scenario_exec.py), which keeps
    # CAP_SYS_NICE (compose.yaml's cap_add) as its one ambient capability, so the loop may ask
    # for SCHED_FIFO
    environment:
      FATHOM_EXEC_KEEP_SYS_NICE: "1"
