#!/usr/bin/env bash
# Build the Dockerfile's base image (debian:<suite>-slim) locally, without a container registry:
# debootstrap a minimal Debian rootfs from the mirror this machine's apt already uses, then
# `docker import` it under the tag the Dockerfile's FROM line names. On a host that can pull
# images this script is not needed; if the tag already exists it does nothing.
#
#   bash docker/build-base.sh            # tag taken from the Dockerfile's FROM line
#   FATHOM_BASE_IMAGE=debian:bookworm-slim bash docker/build-base.sh
#   bash docker/build-base.sh --print-source   # only print "MIRROR SUITE TAG" (no Docker needed)
# FATHOM_BASE_MIRROR overrides the mirror; FATHOM_APT_ETC the apt folder read (default /etc/apt).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(dirname "$here")"
docker="${DOCKER:-docker}"

apt_etc="${FATHOM_APT_ETC:-/etc/apt}"
print_only=""
[ "${1:-}" = "--print-source" ] && print_only=1

# The base tag: the first FROM of the Dockerfile unless given.
tag="${FATHOM_BASE_IMAGE:-$(awk 'toupper($1)=="FROM"{print $2; exit}' "$repo/Dockerfile")}"
if [ -z "$tag" ]; then echo "build-base: no FROM line in $repo/Dockerfile" >&2; exit 2; fi
if [ -z "$print_only" ] && "$docker" image inspect "$tag" >/dev/null 2>&1; then
    echo "build-base: $tag already present"
    exit 0
fi

# The Debian suite is part of the tag (debian:bookworm-slim -> bookworm).
suite="${FATHOM_BASE_SUITE:-${tag#*:}}"
suite="${suite%%-*}"
case "$tag" in
    debian:*) ;;
    *) echo "build-base: can only build debian:<suite>[-slim] images, not $tag" >&2; exit 2 ;;
esac

# The mirror: the first Debian archive URI in this machine's apt sources (deb822 .sources files
# and one-line .list files), i.e. an entry of type deb whose suites include a plain codename.
find_mirror() {
    local f
    for f in "$apt_etc"/sources.list.d/*.sources; do
        [ -f "$f" ] || continue
        awk '
            function flush() { if (enabled !~ /no/ && types ~ /(^| )deb( |$)/ && suites ~ /(^| )[a-z]+( |$)/ && uris ~ /^(https?|file):/ && comps ~ /(^| )main( |$)/) { split(uris, u, " "); print u[1]; found=1; exit } types=uris=suites=comps=enabled="" }
            /^[ \t]*#/ { next }
            /^[ \t]*$/ { flush(); next }
            tolower($1)=="types:"      { $1=""; types=$0 }
            tolower($1)=="uris:"       { $1=""; uris=$0; sub(/^ +/, "", uris) }
            tolower($1)=="suites:"     { $1=""; suites=$0 }
            tolower($1)=="components:" { $1=""; comps=$0 }
            tolower($1)=="enabled:"    { $1=""; enabled=tolower($0) }
            END { if (!found) flush() }
        ' "$f"
    done
    for f in "$apt_etc"/sources.list "$apt_etc"/sources.list.d/*.list; do
        [ -f "$f" ] || continue
        # deb [options] URI suite components...
        awk '$1=="deb" { i=2; if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ } if ($i ~ /^(https?|file):/ && $(i+1) ~ /^[a-z]+$/ && $0 ~ / main( |$)/) { print $i; exit } }' "$f"
    done
}
mirror="${FATHOM_BASE_MIRROR:-$(find_mirror | head -n1)}"
if [ -z "$mirror" ]; then
    echo "build-base: no Debian mirror found in $apt_etc/sources.list{,.d/*}; set FATHOM_BASE_MIRROR" >&2
    exit 2
fi
if [ -n "$print_only" ]; then echo "$mirror $suite $tag"; exit 0; fi

if ! command -v debootstrap >/dev/null 2>&1; then
    echo "build-base: installing debootstrap"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q debootstrap >/dev/null
fi

work="$(mktemp -d /tmp/fathom-base.XXXXXX)"
trap 'rm -rf "$work"' EXIT
rootfs="$work/rootfs"
echo "build-base: debootstrap $suite from $mirror (minbase)"
t0=$SECONDS
debootstrap --variant=minbase "$suite" "$rootfs" "$mirror" >"$work/debootstrap.log" 2>&1 || {
    tail -n 30 "$work/debootstrap.log" >&2
    echo "build-base: debootstrap failed" >&2
    exit 1
}
# Slim it as the official -slim images are: no docs, man pages, locales, apt lists or caches.
rm -rf "$rootfs"/usr/share/doc/* "$rootfs"/usr/share/man/* "$rootfs"/usr/share/info/* \
       "$rootfs"/usr/share/locale/* "$rootfs"/var/lib/apt/lists/* "$rootfs"/var/cache/apt/*.bin \
       "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/log/*.log "$rootfs"/tmp/* || true
cat >"$rootfs/etc/dpkg/dpkg.cfg.d/docker-slim" <<'CFG'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/info/*
path-exclude /usr/share/locale/*
CFG
cat >"$rootfs/etc/apt/apt.conf.d/docker-clean" <<'CFG'
DPkg::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb || true"; };
APT::Install-Recommends "false";
CFG
: >"$rootfs/etc/hostname"
rm -f "$rootfs/etc/resolv.conf"

echo "build-base: importing as $tag"
tar -C "$rootfs" --numeric-owner -c . | "$docker" import \
    --change 'CMD ["bash"]' \
    --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
    --message "debootstrap $suite (minbase) from the local apt mirror" \
    - "$tag" >/dev/null
echo "build-base: $tag ready in $((SECONDS - t0)) s ($("$docker" image inspect -f '{{.Size}}' "$tag" | awk '{printf "%.0f MB", $1/1e6}'))"
