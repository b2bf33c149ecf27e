# fathom as containers: two Zenoh islands on two networks, the link (and the judge) on both.
#
#   docker compose build                         # or docker-compose build, or docker build -t fathom:latest .
#   docker compose up --exit-code-from watch     # runs $FATHOM_SCENARIO (default mixed-geo)
#   docker compose down -v                       # -v: also the volumes (key, registry, cache, run)
#   docker compose --profile console up -d       # a person at the console instead of the scripted operator:
#   docker compose logs console                  #   its URL (with the token) on http://127.0.0.1:8765
#   FATHOM_ARM_BACKEND=ros2 docker compose --profile script --profile ros2 up --exit-code-from watch
#                                                # the engine drives the arm through ROS 2 (docs/ros2.md)
#
# Profiles: "script" (the default, from .env's COMPOSE_PROFILES) runs the scripted operator and
# its judge; "console" (--profile console, which replaces the default) runs the browser console
# and a judge that waits for the person instead; "ros2" adds the MuJoCo arm as a ROS 2 node
# ("robot"), which the arm service drives as its ROS 2 backend when FATHOM_ARM_BACKEND=ros2.
#
# Same services, flags and settings (FATHOM_* env) as `fathom up`; docs/compose.md has the
# chaos commands (cut the link through its control API, or unplug the link container).

x-fathom: &fathom
  image: ${FATHOM_IMAGE:-fathom:latest}
  build:
    context: .
  init: true
  environment: &env
    FATHOM_AUTH_KEY_FILE: /data/keys/link.key
    # the deployment's Zenoh users (docker/prepare.py): routers admit only them; each service
    # logs in as FATHOM_ZENOH_USER (fathom.bus.access)
    FATHOM_ZENOH_CREDENTIALS: /data/keys/zenoh-users.txt
    FATHOM_RUN_DIR: /data/runs/current
    FATHOM_SCENARIO: ${FATHOM_SCENARIO:-mixed-geo}
    # the arm the engine drives (docker/scenario_exec.py): mujoco, ros2 (with the "ros2"
    # profile's robot), or unset: the scenario's arm.backend
    FATHOM_ARM_BACKEND: ${FATHOM_ARM_BACKEND:-}
    # One Rerun recording for the run (fathom.telemetry): every service's part shares the id
    # and the start instant (unset: the first service to start writes it into the run folder).
    FATHOM_RECORDING_ID: ${FATHOM_RECORDING_ID:-fathom-compose}
    FATHOM_RUN_START: ${FATHOM_RUN_START:-}
  volumes: &volumes  # the key, read-only, and the runs volume: this run is /data/runs/current
    - keys:/data/keys:ro
    - runs:/data/runs

# Healthchecks ask each service a real question (docker/healthcheck.py); after a success they
# re-ask every 30 s and pass on the marker in between, so checking costs next to nothing. The
# marker belongs to one container start: a restarted container is asked again from its first check.
x-health: &health
  interval: 2s
  timeout: 15s
  retries: 60
  start_period: 5s

# Supervision: a service that dies is restarted by Docker (its back-off doubles from 100 ms).
# The routers, registry, link, arm and engine resume (docs/security.md); the operator and the
# judge are the run itself. NOTE: `--exit-code-from watch` implies --abort-on-container-exit,
# which in compose v1 (Debian's docker-compose 1.29, read from its source: the log printer
# ends the run when any attached container's log stream ends) stops every container at the
# first death, restart policy or not. To let Docker restart a killed service and the judge
# decide, run detached and wait for the judge: `docker compose up -d`, then
# `docker wait $(docker compose ps -q watch)` (its exit code is the verdict), then `down`
# (docs/security.md, Supervision; docker/ci-compose.sh runs its kill runs this way).
x-restart: &restart on-failure

x-scenario: &scenario_exec ["python", "/opt/fathom/docker/scenario_exec.py"]

services:
  # First, before any service: the link's pre-shared key (kept if the volume has one, else a new
  # random one) and a fresh run folder /data/runs/current (an earlier run moves to
  # /data/runs/previous-<stamp>, the newest 5 kept); see docker/prepare.py. Then it idles,
  # healthy, with no network: it must not exit, because --exit-code-from stops everything at the
  # first exit, an init container's included. When the stack stops it merges the services'
  # recording parts into current/recording.rrd.
  prepare:
    <<: *fathom
    network_mode: none
    volumes:
      - keys:/data/keys
      - runs:/data/runs
    entrypoint: ["python", "/opt/fathom/docker/prepare.py"]
    command: ["--serve", "--keep", "${FATHOM_KEEP_RUNS:-5}"]
    stop_grace_period: 30s  # at the stop: wait for the services' parts, then merge the recording
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "prepared"]

  router-onshore:
    <<: *fathom
    command: ["router", "--listen", "tcp/0.0.0.0:7447", "--island", "onshore"]
    environment: {<<: *env, FATHOM_ZENOH_USER: router}
    restart: *restart
    networks: [onshore]
    depends_on:  # the Zenoh users it admits are written by prepare
      prepare: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "tcp", "127.0.0.1:7447"]

  router-offshore:
    <<: *fathom
    command: ["router", "--listen", "tcp/0.0.0.0:7447", "--island", "offshore"]
    environment: {<<: *env, FATHOM_ZENOH_USER: router}
    restart: *restart
    networks: [offshore]
    depends_on:  # the Zenoh users it admits are written by prepare
      prepare: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "tcp", "127.0.0.1:7447"]

  registry:
    <<: *fathom
    entrypoint: *scenario_exec
    command: ["registry", "--router", "tcp/router-onshore:7447", "--store", "/data/registry"]
    environment: {<<: *env, FATHOM_ZENOH_USER: registry}
    restart: *restart
    networks: [onshore]
    volumes:
      - keys:/data/keys:ro
      - runs:/data/runs
      - registry:/data/registry
    depends_on:
      prepare: {condition: service_healthy}
      router-onshore: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "registry", "tcp/router-onshore:7447", "valve"]

  link:
    <<: *fathom
    entrypoint: *scenario_exec
    command: ["link", "--onshore", "tcp/router-onshore:7447", "--offshore", "tcp/router-offshore:7447",
              "--run-dir", "/data/runs/current", "--stats-file", "/data/runs/current/link_stats.json"]
    environment: {<<: *env, FATHOM_ZENOH_USER: link}
    restart: *restart
    networks: [onshore, offshore]
    depends_on:
      prepare: {condition: service_healthy}
      router-onshore: {condition: service_healthy}
      router-offshore: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "link", "tcp/router-onshore:7447"]

  arm:
    <<: *fathom
    entrypoint: *scenario_exec
    command: ["arm", "--router", "tcp/router-offshore:7447", "--stats-file", "/data/runs/current/arm_stats.json",
              "--state-file", "/data/runs/current/arm_world.npz"]
    environment:
      <<: *env
      FATHOM_ZENOH_USER: arm
      FATHOM_EXEC_NICE: "-10"
    restart: *restart
    networks: [offshore]
    # The 1 kHz loop's priority: scenario_exec.py starts as root with CAP_SYS_NICE only to lower
    # the nice value (every thread of the arm inherits it), then drops to the user fathom before
    # the exec. (SCHED_FIFO in a container needs an RT budget for its cgroup; the loop tries it
    # and falls back to this.)
    user: "0"
    cap_add: [SYS_NICE]
    depends_on:
      prepare: {condition: service_healthy}
      router-offshore: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "sample", "tcp/router-offshore:7447", "fathom/arm/state"]

  # With FATHOM_ARM_BACKEND=ros2 (profile "ros2"): the arm behind ros2_control, here the MuJoCo
  # arm as a ROS 2 node. It takes the controller's commands and publishes /joint_states on the
  # offshore island with rmw_zenoh's conventions; the arm service above is then the ROS 2
  # backend that turns the engine's targets into those commands. None of it crosses the link.
  robot:
    <<: *fathom
    profiles: [ros2]
    entrypoint: *scenario_exec
    command: ["ros2", "arm-node", "--router", "tcp/router-offshore:7447"]
    environment:
      <<: *env
      FATHOM_ZENOH_USER: robot
      FATHOM_EXEC_NICE: "-10"
    restart: *restart
    networks: [offshore]
    user: "0"  # as the arm's: the 1 kHz loop's nice value, then the service user (scenario_exec.py)
    cap_add: [SYS_NICE]
    depends_on:
      prepare: {condition: service_healthy}
      router-offshore: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "sample", "tcp/router-offshore:7447", "*/**/joint_states/**"]

  engine:
    <<: *fathom
    entrypoint: *scenario_exec
    command: ["engine", "--router", "tcp/router-offshore:7447", "--cache-dir", "/data/cache"]
    environment: {<<: *env, FATHOM_ZENOH_USER: engine}
    restart: *restart
    networks: [offshore]
    volumes:
      - keys:/data/keys:ro
      - runs:/data/runs
      - engine-cache:/data/cache
    depends_on:
      registry: {condition: service_healthy}
      link: {condition: service_healthy}
      arm: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "sample", "tcp/router-offshore:7447", "fathom/engine/status"]

  # The judge: fathom up's supervisor on its own. Applies the scenario's cuts through the link's
  # control API, prints progress, names a service that falls silent, writes the verdict into
  # /data/runs/current/result.json at once, then ends the link's accounting ("finish": the link
  # writes link_stats.json with its timeline) and completes result.json and the bandwidth report
  # from it; exits 0 only on success.
  watch:
    <<: *fathom
    profiles: [script]
    entrypoint: ["fathom"]
    command: ["watch", "${FATHOM_SCENARIO:-mixed-geo}", "--onshore", "tcp/router-onshore:7447",
              "--offshore", "tcp/router-offshore:7447", "--out", "/data/runs/current"]
    environment: {<<: *env, FATHOM_ZENOH_USER: watch}
    networks: [onshore, offshore]
    volumes: *volumes
    depends_on:
      link: {condition: service_healthy}
      engine: {condition: service_healthy}
    healthcheck:  # attached: sessions open to both islands' routers
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "connected", "2", "7447"]

  # run.mcap: the run's ROS 2 messages, written while it runs by a watcher on both islands
  # (docs/ros2.md); it puts nothing. SIGTERM at the stack's stop closes the file.
  mcap:
    <<: *fathom
    entrypoint: *scenario_exec
    command: ["ros2", "record", "--onshore", "tcp/router-onshore:7447", "--router", "tcp/router-offshore:7447",
              "--out", "/data/runs/current/run.mcap"]
    environment: {<<: *env, FATHOM_ZENOH_USER: watch}
    networks: [onshore, offshore]
    volumes: *volumes
    depends_on:
      link: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "connected", "2", "7447"]

  operator:
    <<: *fathom
    profiles: [script]
    entrypoint: *scenario_exec
    command: ["operator", "--router", "tcp/router-onshore:7447"]
    environment: {<<: *env, FATHOM_ZENOH_USER: operator}
    networks: [onshore]
    depends_on:
      registry: {condition: service_healthy}
      engine: {condition: service_healthy}
      watch: {condition: service_healthy}
      mcap: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "sample", "tcp/router-onshore:7447", "fathom/operator/state"]

  # With a person at the controls (--profile console): the judge without a time limit ...
  watch-person:
    <<: *fathom
    profiles: [console]
    entrypoint: ["fathom"]
    command: ["watch", "${FATHOM_SCENARIO:-mixed-geo}", "--person", "--onshore", "tcp/router-onshore:7447",
              "--offshore", "tcp/router-offshore:7447", "--out", "/data/runs/current"]
    environment: {<<: *env, FATHOM_ZENOH_USER: watch}
    networks: [onshore, offshore]
    volumes: *volumes
    depends_on:
      link: {condition: service_healthy}
      engine: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "connected", "2", "7447"]

  # ... and the console in place of the operator: on the onshore island (it publishes what the
  # operator would, as the operator's Zenoh user), its page published on the host's loopback
  # only. Docker publishes no port of a container that is only on internal networks, so it
  # also has console-host, a network of its own with no other member. Its token is new at each
  # start and goes only to its log on the host (`docker compose logs console`), never into a
  # volume another container mounts.
  console:
    <<: *fathom
    profiles: [console]
    entrypoint: *scenario_exec
    command: ["console", "--router", "tcp/router-onshore:7447", "--host", "0.0.0.0", "--allow-remote", "--port", "8765",
              "--origin", "http://127.0.0.1:${FATHOM_CONSOLE_PORT:-8765}", "--origin", "http://localhost:${FATHOM_CONSOLE_PORT:-8765}",
              "--stats-file", "/data/runs/current/console_stats.json"]
    environment: {<<: *env, FATHOM_ZENOH_USER: operator}
    restart: *restart
    networks: [onshore, console-host]
    ports: ["127.0.0.1:${FATHOM_CONSOLE_PORT:-8765}:8765"]
    depends_on:
      registry: {condition: service_healthy}
      engine: {condition: service_healthy}
      watch-person: {condition: service_healthy}
      mcap: {condition: service_healthy}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "tcp", "127.0.0.1:8765"]

networks:
  console-host: {}  # the console's published port only (see the console service)
  onshore:
    internal: true
  offshore:
    internal: true

volumes:
  keys:
  registry:
  engine-cache:
  runs:
