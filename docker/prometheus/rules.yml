# Prometheus alerting rules for gyrocomp-server (docs/RELIABILITY.md#alerts).
# Checked and unit-tested by promtool (rules_test.yml; ctest
# prometheus_rules). The job label is the scrape job's name: "gyrocomp" in
# docker/prometheus/prometheus.yml; change it here if yours differs.
# Compensation-quality alarms join this file once the server exports them.
groups:
  - name: gyrocomp
    rules:
      - alert: GyrocompServerDown
        expr: up{job="gyrocomp"} == 0
        for: 1m
        labels:
          severity: critical
        annotations:
          summary: "gyrocomp-server {{ $labels.instance }} is down"
          description: "Prometheus has not been able to scrape {{ $labels.instance }} for 1 minute."

      - alert: GyrocompHighErrorRatio
        # Codes that mean the server failed, not the caller (bad input,
        # unknown serial, denied, queue full are the caller's or capacity's).
        expr: |
          sum by (instance) (rate(grpc_server_handled_total{job="gyrocomp",grpc_code=~"Unknown|DeadlineExceeded|Unimplemented|Internal|Unavailable|DataLoss"}[5m]))
            /
          sum by (instance) (rate(grpc_server_handled_total{job="gyrocomp"}[5m]))
            > 0.05
        for: 10m
        labels:
          severity: warning
        annotations:
          summary: "gyrocomp-server {{ $labels.instance }}: {{ $value | humanizePercentage }} of calls fail"
          description: "More than 5 % of the calls finished with a server-side error code for 10 minutes."

      - alert: GyrocompHighLatencyP99
        # Unary calls only: Train, Compensate and Evaluate streams last as
        # long as their data.
        expr: |
          histogram_quantile(0.99,
            sum by (instance, grpc_service, grpc_method, le) (
              rate(grpc_server_handling_seconds_bucket{job="gyrocomp",grpc_type="unary"}[5m])))
            > 1
        for: 10m
        labels:
          severity: warning
        annotations:
          summary: "gyrocomp-server {{ $labels.instance }}: p99 of {{ $labels.grpc_method }} is {{ $value | humanizeDuration }}"
          description: "The 99th percentile of unary call latency has been above 1 s for 10 minutes."

      - alert: GyrocompTrainingQueueFull
        expr: gyrocomp_training_queue_depth{job="gyrocomp"} >= gyrocomp_training_queue_capacity{job="gyrocomp"}
        for: 5m
        labels:
          severity: warning
        annotations:
          summary: "gyrocomp-server {{ $labels.instance }}: the training queue is full"
          description: "New trainings are refused with RESOURCE_EXHAUSTED; add training threads or replicas."

      - alert: GyrocompRegistryUnreachable
        expr: gyrocomp_registry_up{job="gyrocomp"} == 0
        for: 1m
        labels:
          severity: critical
        annotations:
          summary: "gyrocomp-server {{ $labels.instance }} cannot reach its registry"
          description: "The health probe of the registry (PostgreSQL or the SQLite file) has failed for 1 minute; the server reports NOT_SERVING."
