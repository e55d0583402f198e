# Prometheus from Debian bookworm's package, with gyrocomp's scrape config
# and alerting rules, for the compose "monitoring" profile. Build with this
# folder as the context:
#   podman build --format docker -t gyrocomp-prometheus docker/prometheus
FROM debian:bookworm
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends prometheus \
 && rm -rf /var/lib/apt/lists/*
COPY prometheus.yml rules.yml /etc/prometheus/
# Fails the build on a broken config or rule file.
RUN promtool check config /etc/prometheus/prometheus.yml
USER prometheus
EXPOSE 9090
VOLUME ["/var/lib/prometheus"]
ENTRYPOINT ["/usr/bin/prometheus", "--config.file=/etc/prometheus/prometheus.yml", \
            "--storage.tsdb.path=/var/lib/prometheus/metrics2", "--web.listen-address=:9090"]
LABEL org.gyrocomp.image=prometheus
