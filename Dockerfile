# One image for every fathom service; compose.yaml gives each its own command.
# Builds unchanged on any Docker host with BuildKit (the default builder). A host behind a TLS
# proxy passes its CA bundle as a build secret, which never lands in a layer:
#   docker build --secret id=ca,src=/etc/ssl/certs/ca-certificates.crt -t fathom:latest .
FROM debian:bookworm-slim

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
RUN python3 -m venv "$VIRTUAL_ENV"

# Dependencies first, from pyproject.toml alone, so a code change does not reinstall them.
# The optional secret "ca" is an extra CA bundle for pip; without it pip uses the system's.
WORKDIR /opt/fathom
COPY pyproject.toml ./
RUN --mount=type=secret,id=ca,required=false \
    if [ -s /run/secrets/ca ]; then export PIP_CERT=/run/secrets/ca; fi \
 && python -c "import tomllib; print('\n'.join(tomllib.load(open('pyproject.toml', 'rb'))['project']['dependencies']))" > /tmp/requirements.txt \
 && pip install -r /tmp/requirements.txt 'setuptools>=68' wheel \
 && rm /tmp/requirements.txt

# The project (no network needed from here on). Installed editable: scenarios, link profiles and models are looked up next to
# the package (fathom.scenario.ROOT), so the source tree is the installation.
COPY . .
# One arm step compiles the arm's control law (Numba) into NUMBA_CACHE_DIR, so no container pays
# for it at start-up; the service user owns that cache (Numba only uses a writable one).
RUN pip install --no-deps --no-build-isolation -e . \
 && python -c "import fathom, zenoh, mujoco, pinocchio; from fathom.services.arm.core import ArmCore; ArmCore().step(0.0); print('fathom image ok')"

# Services run unprivileged; what they write goes to /data. The folders exist in the image,
# owned by the service user, so fresh named volumes mounted there (compose.yaml) inherit that.
RUN useradd --create-home --uid 10001 --user-group fathom \
 && mkdir -p /data/keys /data/registry /data/cache /data/run \
 && chown -R fathom:fathom /data /opt/numba-cache && chmod 700 /data/keys
USER fathom
WORKDIR /data
ENTRYPOINT ["fathom"]
CMD ["--help"]
