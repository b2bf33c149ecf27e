# One image for every fathom service; compose.yaml gives each its own command.
# Builds with the classic builder and with BuildKit alike (no RUN --mount, no buildx needed):
#   docker build -t fathom:latest .          (any client; or: docker compose build / docker-compose build)
# A host behind a TLS-intercepting proxy puts its CA bundle into docker/ca/ as *.crt (git ignores
# it): only the dependency stage reads it, and the final image copies nothing from that stage
# but the virtual environment, so the bundle is in none of its layers.
FROM debian:bookworm-slim AS base

# Python 3.11 and the libraries MuJoCo's offscreen renderer loads: EGL with Mesa's software
# driver (MUJOCO_GL=egl, headless, no GPU needed) and OSMesa as the fallback (MUJOCO_GL=osmesa).
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      python3 python3-venv ca-certificates \
      libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libosmesa6 libgomp1 \
 && rm -rf /var/lib/apt/lists/*

ENV VIRTUAL_ENV=/opt/venv \
    PATH=/opt/venv/bin:$PATH \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PIP_NO_CACHE_DIR=1 \
    PYTHONUNBUFFERED=1 \
    PYTHONDONTWRITEBYTECODE=1 \
    MUJOCO_GL=egl \
    MPLBACKEND=Agg \
    NUMBA_CACHE_DIR=/opt/numba-cache

# Dependencies, from pyproject.toml alone, so a code change does not reinstall them.
FROM base AS deps
COPY pyproject.toml /tmp/build/
COPY docker/ca/ /tmp/build/ca/
RUN cat /tmp/build/ca/*.crt > /tmp/build/extra-ca.pem 2>/dev/null || true \
 && if [ -s /tmp/build/extra-ca.pem ]; then export PIP_CERT=/tmp/build/extra-ca.pem; fi \
 && python3 -m venv "$VIRTUAL_ENV" \
 && python -c "import tomllib; print('\n'.join(tomllib.load(open('/tmp/build/pyproject.toml', 'rb'))['project']['dependencies']))" > /tmp/build/requirements.txt \
 && pip install -r /tmp/build/requirements.txt 'setuptools>=68' wheel \
 && rm -rf /tmp/build

# The source tree, less any CA bundle that came with the build context.
FROM base AS src
COPY . /src
RUN rm -f /src/docker/ca/*.crt

FROM base
COPY --from=deps /opt/venv /opt/venv
# The project (no network needed from here on). Installed editable: scenarios, link profiles and
# models are looked up next to the package (fathom.scenario.ROOT), so the source tree is the installation.
WORKDIR /opt/fathom
COPY --from=src /src /opt/fathom
# One arm step compiles the arm's control law (Numba) into NUMBA_CACHE_DIR, and one short
# in-process run of the scenario compiles the operator's and the engine's kernels (the frame
# mapping, the LQT), so no container pays for them at start-up (on a busy machine that took
# minutes); the service user owns that cache (Numba only uses a writable one).
RUN pip install --no-deps --no-build-isolation -e . \
 && python -c "import fathom, zenoh, mujoco, pinocchio; from fathom.services.arm.core import ArmCore; ArmCore().step(0.0); print('fathom image ok')" \
 && fathom sim mixed-geo --quiet --out /tmp/warm.json && rm -f /tmp/warm.json

# Services run unprivileged; what they write goes to /data. The folders exist in the image,
# owned by the service user, so fresh named volumes mounted there (compose.yaml) inherit that.
RUN useradd --create-home --uid 10001 --user-group fathom \
 && mkdir -p /data/keys /data/registry /data/cache /data/runs \
 && chown -R fathom:fathom /data /opt/numba-cache && chmod 700 /data/keys
USER fathom
WORKDIR /data
ENTRYPOINT ["fathom"]
CMD ["--help"]
