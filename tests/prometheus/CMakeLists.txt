# The Prometheus alerting rules and scrape config of docker/prometheus/:
# `promtool check config` (which checks the rules too) and the rules' unit
# tests (`promtool test rules`). promtool comes with Debian's prometheus
# package (scripts/setup); without it the test is skipped and says so.
add_test(NAME prometheus_rules
  COMMAND sh -c "command -v promtool >/dev/null || { echo 'promtool missing (Debian package prometheus, scripts/setup): skipped'; exit 77; }; promtool check config prometheus.yml && promtool test rules rules_test.yml"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/docker/prometheus)
set_tests_properties(prometheus_rules PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
