# TLS for docker/compose.yaml: docker compose -f docker/compose.yaml
# -f docker/compose.tls.yaml up -d server. Put server.pem (certificate
# chain) and server.key (owned by uid 10001, mode 0400; or any readable
# key with GYROCOMP_ALLOW_READABLE_TLS_KEY=true) in docker/tls/ or in
# GYROCOMP_TLS_DIR. For mutual TLS also ca.pem and
# GYROCOMP_TLS_CLIENT_CA=/etc/gyrocomp/tls/ca.pem (docs/DOCKER.md).
services:
  server:
    environment:
      GYROCOMP_TLS_CERT: /etc/gyrocomp/tls/server.pem
      GYROCOMP_TLS_KEY: /etc/gyrocomp/tls/server.key
      GYROCOMP_ALLOW_READABLE_TLS_KEY: ${GYROCOMP_ALLOW_READABLE_TLS_KEY:-false}
      # The healthcheck verifies the certificate against this CA under
      # this name (the defaults suit a self-signed one for localhost).
      GYROCOMP_HEALTHCHECK_CA: ${GYROCOMP_HEALTHCHECK_CA:-/etc/gyrocomp/tls/server.pem}
      GYROCOMP_HEALTHCHECK_NAME: ${GYROCOMP_HEALTHCHECK_NAME:-localhost}
    volumes:
      - ${GYROCOMP_TLS_DIR:-./tls}:/etc/gyrocomp/tls:ro
