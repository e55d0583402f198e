# Prometheus for the compose "monitoring" profile (docker/compose.yaml,
# docs/DOCKER.md): scrapes gyrocomp-server's metrics endpoint
# (GYROCOMP_METRICS_LISTEN=0.0.0.0:9464 in the compose file) and evaluates
# the alerting rules of rules.yml. Add the fleet's replicas
# (replica-1:9464, ...) to the targets when that profile runs too.
global:
  scrape_interval: 15s
  evaluation_interval: 15s

rule_files:
  - rules.yml  # next to this file

scrape_configs:
  - job_name: gyrocomp
    static_configs:
      - targets: ["server:9464"]
