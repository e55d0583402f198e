# promtool test rules docker/prometheus/rules_test.yml (ctest prometheus_rules).
rule_files:
  - rules.yml
evaluation_interval: 15s

tests:
  - name: server down after a minute without a scrape, not before
    interval: 15s
    input_series:
      - series: 'up{job="gyrocomp",instance="a:9464"}'
        values: '1 1 0 0 0 0 0 0 0'
      - series: 'up{job="gyrocomp",instance="b:9464"}'
        values: '1x8'
    alert_rule_test:
      - eval_time: 45s
        alertname: GyrocompServerDown
        exp_alerts: []
      - eval_time: 2m
        alertname: GyrocompServerDown
        exp_alerts:
          - exp_labels: {severity: critical, job: gyrocomp, instance: "a:9464"}
            exp_annotations:
              summary: "gyrocomp-server a:9464 is down"
              description: "Prometheus has not been able to scrape a:9464 for 1 minute."

  - name: error ratio above 5 % for 10 minutes; caller errors do not count
    interval: 1m
    input_series:
      # 100 calls a minute: 10 Unavailable, 30 NotFound (the caller's).
      - series: 'grpc_server_handled_total{job="gyrocomp",instance="a:9464",grpc_code="OK",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary"}'
        values: '0+60x30'
      - series: 'grpc_server_handled_total{job="gyrocomp",instance="a:9464",grpc_code="Unavailable",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary"}'
        values: '0+10x30'
      - series: 'grpc_server_handled_total{job="gyrocomp",instance="a:9464",grpc_code="NotFound",grpc_method="GetModel",grpc_service="gyrocomp.v1.Registry",grpc_type="unary"}'
        values: '0+30x30'
      # Only caller errors here: no alert.
      - series: 'grpc_server_handled_total{job="gyrocomp",instance="b:9464",grpc_code="OK",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary"}'
        values: '0+50x30'
      - series: 'grpc_server_handled_total{job="gyrocomp",instance="b:9464",grpc_code="InvalidArgument",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary"}'
        values: '0+50x30'
    alert_rule_test:
      - eval_time: 8m
        alertname: GyrocompHighErrorRatio
        exp_alerts: []
      - eval_time: 20m
        alertname: GyrocompHighErrorRatio
        exp_alerts:
          - exp_labels: {severity: warning, instance: "a:9464"}
            exp_annotations:
              summary: "gyrocomp-server a:9464: 10% of calls fail"
              description: "More than 5 % of the calls finished with a server-side error code for 10 minutes."

  - name: p99 latency of a unary method above 1 s; streams ignored
    interval: 1m
    input_series:
      # Every ListGyros call takes 2.5..5 s.
      - series: 'grpc_server_handling_seconds_bucket{job="gyrocomp",instance="a:9464",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary",le="1"}'
        values: '0x30'
      - series: 'grpc_server_handling_seconds_bucket{job="gyrocomp",instance="a:9464",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary",le="2.5"}'
        values: '0x30'
      - series: 'grpc_server_handling_seconds_bucket{job="gyrocomp",instance="a:9464",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary",le="5"}'
        values: '0+10x30'
      - series: 'grpc_server_handling_seconds_bucket{job="gyrocomp",instance="a:9464",grpc_method="ListGyros",grpc_service="gyrocomp.v1.Registry",grpc_type="unary",le="+Inf"}'
        values: '0+10x30'
      # An hour-long stream is no latency problem.
      - series: 'grpc_server_handling_seconds_bucket{job="gyrocomp",instance="a:9464",grpc_method="Compensate",grpc_service="gyrocomp.v1.Compensation",grpc_type="bidi_stream",le="60"}'
        values: '0x30'
      - series: 'grpc_server_handling_seconds_bucket{job="gyrocomp",instance="a:9464",grpc_method="Compensate",grpc_service="gyrocomp.v1.Compensation",grpc_type="bidi_stream",le="+Inf"}'
        values: '0+1x30'
    alert_rule_test:
      - eval_time: 20m
        alertname: GyrocompHighLatencyP99
        exp_alerts:
          - exp_labels: {severity: warning, instance: "a:9464", grpc_method: ListGyros, grpc_service: gyrocomp.v1.Registry}
            exp_annotations:
              summary: "gyrocomp-server a:9464: p99 of ListGyros is 4.975s"
              description: "The 99th percentile of unary call latency has been above 1 s for 10 minutes."

  - name: training queue full for 5 minutes
    interval: 1m
    input_series:
      - series: 'gyrocomp_training_queue_depth{job="gyrocomp",instance="a:9464"}'
        values: '3 16 16 16 16 16 16 16 16'
      - series: 'gyrocomp_training_queue_capacity{job="gyrocomp",instance="a:9464"}'
        values: '16x8'
      - series: 'gyrocomp_training_queue_depth{job="gyrocomp",instance="b:9464"}'
        values: '15x8'
      - series: 'gyrocomp_training_queue_capacity{job="gyrocomp",instance="b:9464"}'
        values: '16x8'
    alert_rule_test:
      - eval_time: 3m
        alertname: GyrocompTrainingQueueFull
        exp_alerts: []
      - eval_time: 7m
        alertname: GyrocompTrainingQueueFull
        exp_alerts:
          - exp_labels: {severity: warning, job: gyrocomp, instance: "a:9464"}
            exp_annotations:
              summary: "gyrocomp-server a:9464: the training queue is full"
              description: "New trainings are refused with RESOURCE_EXHAUSTED; add training threads or replicas."

  - name: registry unreachable for a minute, and back
    interval: 15s
    input_series:
      - series: 'gyrocomp_registry_up{job="gyrocomp",instance="a:9464"}'
        values: '1 0 0 0 0 0 0 1 1 1 1 1 1'
    alert_rule_test:
      - eval_time: 1m30s
        alertname: GyrocompRegistryUnreachable
        exp_alerts:
          - exp_labels: {severity: critical, job: gyrocomp, instance: "a:9464"}
            exp_annotations:
              summary: "gyrocomp-server a:9464 cannot reach its registry"
              description: "The health probe of the registry (PostgreSQL or the SQLite file) has failed for 1 minute; the server reports NOT_SERVING."
      - eval_time: 3m
        alertname: GyrocompRegistryUnreachable
        exp_alerts: []
