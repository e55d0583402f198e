# The console's HTTP edge without a browser: authorisation and cross-site
# rules, the JSON API over a real SQLite registry, the open-streams tap.
gyrocomp_test(http_tests DEPS gyrocomp_http gyrocomp_server_testutil gyrocomp_engine
              nlohmann_json::nlohmann_json)
