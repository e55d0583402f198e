# gyrocomp-server with its registry on a named volume, and the demo bench
# as a second service (docs/DOCKER.md). From the repository root:
#   docker compose -f docker/compose.yaml up -d server
#   GYROCOMP_TOKEN=<admin token> docker compose -f docker/compose.yaml \
#     --profile demo run --rm demo-bench
# With TLS add -f docker/compose.tls.yaml. podman-compose reads the same
# files. The "monitoring" profile adds Prometheus (Debian's package, with
# the alerting rules of docker/prometheus/rules.yml) scraping the server:
#   docker compose -f docker/compose.yaml --profile monitoring up -d
# (its UI and API on 127.0.0.1:9090 unless GYROCOMP_PROMETHEUS_PUBLISH says
# otherwise).
#
# Needs docker/tokens (lines "TOKEN ROLE NAME", readable by uid 10001; or
# GYROCOMP_TOKENS_FILE=FILE): the server refuses to listen beyond loopback
# without one.
name: gyrocomp

services:
  server:
    image: ${GYROCOMP_IMAGE:-localhost/gyrocomp-server:latest}
    build:
      context: ..
      dockerfile: docker/Dockerfile
    environment:
      GYROCOMP_TOKENS: /etc/gyrocomp/tokens
      # A tokens file others may read is refused unless this is true.
      GYROCOMP_ALLOW_READABLE_TOKENS_FILE: ${GYROCOMP_ALLOW_READABLE_TOKENS_FILE:-false}
      GYROCOMP_TRAINING_THREADS: ${GYROCOMP_TRAINING_THREADS:-2}
      GYROCOMP_LOG_LEVEL: ${GYROCOMP_LOG_LEVEL:-info}
      GYROCOMP_LOG_FORMAT: ${GYROCOMP_LOG_FORMAT:-text}
      # Prometheus metrics on the compose network only (not published).
      GYROCOMP_METRICS_LISTEN: 0.0.0.0:9464
      # On stop: 3 s of NOT_SERVING for load balancers, then the grace.
      GYROCOMP_DRAIN_S: ${GYROCOMP_DRAIN_S:-3}
    volumes:
      - registry:/var/lib/gyrocomp
      - ${GYROCOMP_TOKENS_FILE:-./tokens}:/etc/gyrocomp/tokens:ro
    ports:
      # Host side: loopback only unless told otherwise (e.g. 0.0.0.0:50051).
      - "${GYROCOMP_PUBLISH:-127.0.0.1:50051}:50051"
    restart: unless-stopped
    # The drain and in-flight calls' 10 s shutdown grace before SIGKILL.
    stop_grace_period: 20s

  # The "monitoring" profile: Prometheus scraping server:9464 with the
  # alerting rules (docker/prometheus/).
  prometheus:
    image: ${GYROCOMP_PROMETHEUS_IMAGE:-localhost/gyrocomp-prometheus:latest}
    profiles: ["monitoring"]
    build:
      context: prometheus
      dockerfile: Dockerfile
    depends_on:
      - server
    volumes:
      - prometheus:/var/lib/prometheus
    ports:
      - "${GYROCOMP_PROMETHEUS_PUBLISH:-127.0.0.1:9090}:9090"
    restart: unless-stopped

  # The demo bench (scripts/demo-bench): two simulated gyros trained,
  # evaluated and compensated through the server, over the compose network
  # in plaintext. GYROCOMP_TOKEN comes from the shell and needs the admin
  # role (the demo moves the alias production).
  demo-bench:
    image: ${GYROCOMP_IMAGE:-localhost/gyrocomp-server:latest}
    profiles: ["demo"]
    depends_on:
      server:
        condition: service_healthy
    entrypoint: ["gyrocomp-demo-bench", "gyrocomp", "server:50051"]
    environment:
      - GYROCOMP_TOKEN
    restart: "no"

  # The "fleet" profile (docs/SCALE_OUT.md): PostgreSQL plus three
  # replicas sharing it as their registry, each published on its own host
  # port (127.0.0.1:50061..50063 unless GYROCOMP_FLEET_PUBLISH_1..3 say
  # otherwise). From the host:
  #   gyrocomp ... --server 127.0.0.1:50061,127.0.0.1:50062,127.0.0.1:50063 --round-robin
  # From the compose network: --server replica-1:50051,replica-2:50051,replica-3:50051
  # (failover in that order; see docs/SCALE_OUT.md for round robin there).
  #   docker compose -f docker/compose.yaml --profile fleet up -d
  # Needs docker/registry-db-password (one line) and docker/registry-pgpass
  # ("registry-db:5432:gyrocomp:gyrocomp:PASSWORD", mode 0600, owned by uid 10001)
  # next to docker/tokens.
  registry-db:
    profiles: ["fleet"]
    image: ${GYROCOMP_DB_IMAGE:-localhost/gyrocomp-registry-db:latest}
    build:
      context: .
      dockerfile: registry-db.Dockerfile
    environment:
      GYROCOMP_DB_PASSWORD_FILE: /run/secrets/registry-db-password
    volumes:
      - registry-db:/var/lib/postgresql/data
      - ${GYROCOMP_DB_PASSWORD_FILE:-./registry-db-password}:/run/secrets/registry-db-password:ro
    restart: unless-stopped
    stop_grace_period: 15s

  replica-1: &replica
    image: ${GYROCOMP_IMAGE:-localhost/gyrocomp-server:latest}
    profiles: ["fleet"]
    depends_on:
      registry-db:
        condition: service_healthy
    environment:
      GYROCOMP_TOKENS: /etc/gyrocomp/tokens
      # A tokens file others may read is refused unless this is true.
      GYROCOMP_ALLOW_READABLE_TOKENS_FILE: ${GYROCOMP_ALLOW_READABLE_TOKENS_FILE:-false}
      GYROCOMP_REGISTRY: postgresql://gyrocomp@registry-db:5432/gyrocomp
      PGPASSFILE: /etc/gyrocomp/pgpass
      GYROCOMP_TRAINING_THREADS: ${GYROCOMP_TRAINING_THREADS:-2}
      GYROCOMP_LOG_LEVEL: ${GYROCOMP_LOG_LEVEL:-info}
      GYROCOMP_LOG_FORMAT: ${GYROCOMP_LOG_FORMAT:-text}
      GYROCOMP_METRICS_LISTEN: 0.0.0.0:9464
      GYROCOMP_DRAIN_S: ${GYROCOMP_DRAIN_S:-3}
    volumes:
      - ${GYROCOMP_TOKENS_FILE:-./tokens}:/etc/gyrocomp/tokens:ro
      - ${GYROCOMP_PGPASS_FILE:-./registry-pgpass}:/etc/gyrocomp/pgpass:ro
    ports:
      - "${GYROCOMP_FLEET_PUBLISH_1:-127.0.0.1:50061}:50051"
    # Until the registry answers a replica exits at start; it is restarted.
    restart: unless-stopped
    stop_grace_period: 15s
  replica-2:
    <<: *replica
    ports:
      - "${GYROCOMP_FLEET_PUBLISH_2:-127.0.0.1:50062}:50051"
  replica-3:
    <<: *replica
    ports:
      - "${GYROCOMP_FLEET_PUBLISH_3:-127.0.0.1:50063}:50051"

volumes:
  registry:
  registry-db:
  prometheus:
