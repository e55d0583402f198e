# gyrocomp-server image (docs/DOCKER.md). Build from the repository root:
#   docker build -f docker/Dockerfile -t gyrocomp-server .
#   podman build --format docker -f docker/Dockerfile -t gyrocomp-server .

# ---------------------------------------------------------------- build
FROM debian:bookworm AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      g++ make cmake ninja-build ccache pkg-config \
      libgrpc++-dev libgrpc-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler \
      libabsl-dev libeigen3-dev libsqlite3-dev libsqlitecpp-dev \
      libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libssl-dev libpq-dev libcpp-httplib-dev \
      prometheus-cpp-dev libmatio-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
# Only the two programs the image ships; no tests, no benchmarks; the
# build tree is dropped so the layer holds only /out. The
# compiler cache lives in a build cache mount, or with --build-arg
# CCACHE_DIR=DIR in a directory the builder mounts there, e.g. the host's
# cache: paths are relative to /src, so a checkout built in ./build by
# scripts/build hits it when LANG and LC_ALL match too (ccache hashes them;
# an empty value means unset).
ARG CCACHE_DIR=/ccache
ARG LANG=C.UTF-8
ARG LC_ALL=
# .git stays out of the build context: the revision comes in as an argument
# (docker/test passes `git describe --tags --always --dirty`).
ARG GYROCOMP_GIT_DESCRIBE=unknown
RUN --mount=type=cache,target=/ccache \
    if [ -z "${LANG}" ]; then unset LANG; fi \
 && if [ -z "${LC_ALL}" ]; then unset LC_ALL; fi \
 && export CCACHE_DIR="${CCACHE_DIR}" CCACHE_BASEDIR=/src CCACHE_NOHASHDIR=1 \
      CCACHE_STATSLOG=/tmp/ccache-stats.log \
 && cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DGYROCOMP_BUILD_TESTS=OFF -DGYROCOMP_BUILD_BENCH=OFF \
      "-DGYROCOMP_GIT_DESCRIBE=${GYROCOMP_GIT_DESCRIBE}" \
 && cmake --build build --target gyrocomp-server gyrocomp \
 && { ccache --show-log-stats | grep -E 'Hits|Misses' || true; } \
 && install -D -m 0755 build/server/gyrocomp-server /out/usr/local/bin/gyrocomp-server \
 && install -D -m 0755 build/client/gyrocomp /out/usr/local/bin/gyrocomp \
 && install -D -m 0755 docker/healthcheck /out/usr/local/bin/gyrocomp-healthcheck \
 && install -D -m 0755 scripts/demo-bench /out/usr/local/bin/gyrocomp-demo-bench \
 && strip /out/usr/local/bin/gyrocomp-server /out/usr/local/bin/gyrocomp \
 && rm -rf build
# Last in each stage, so only the stages' own images carry it (docker/test
# prunes the ones a newer build replaced).
LABEL org.gyrocomp.image=build

# -------------------------------------------------------------- runtime
FROM debian:bookworm
# Shared libraries of the two programs (the rest come as dependencies).
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libspdlog1.10 libsqlite3-0 libpq5 libcpp-httplib0.11 \
      libprometheus-cpp-core1.0 libmatio11 \
 && rm -rf /var/lib/apt/lists/*
RUN groupadd --system --gid 10001 gyrocomp \
 && useradd --system --uid 10001 --gid gyrocomp --home-dir /var/lib/gyrocomp \
      --no-create-home --shell /usr/sbin/nologin gyrocomp \
 && install -d -m 0750 -o gyrocomp -g gyrocomp /var/lib/gyrocomp \
 && install -d -m 0755 /etc/gyrocomp
COPY --from=build /out/ /

# Settings come from GYROCOMP_* variables (one per server flag, e.g.
# GYROCOMP_TOKENS, GYROCOMP_TLS_CERT); flags win over them, and they win
# over a --config file.
ENV GYROCOMP_LISTEN=0.0.0.0:50051 \
    GYROCOMP_REGISTRY=/var/lib/gyrocomp/registry.db
VOLUME ["/var/lib/gyrocomp"]
EXPOSE 50051
USER gyrocomp
WORKDIR /var/lib/gyrocomp
# grpc.health.v1 Check on the listening port (docker/healthcheck).
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 \
  CMD ["gyrocomp-healthcheck"]
STOPSIGNAL SIGTERM
ENTRYPOINT ["gyrocomp-server"]
# The version `gyrocomp-server --version` reports (docker/test checks that
# they agree).
ARG GYROCOMP_VERSION=unknown
ARG GYROCOMP_GIT_DESCRIBE=unknown
LABEL org.opencontainers.image.title=gyrocomp-server \
      org.opencontainers.image.version=${GYROCOMP_VERSION} \
      org.opencontainers.image.revision=${GYROCOMP_GIT_DESCRIBE}
LABEL org.gyrocomp.image=gyrocomp-server
