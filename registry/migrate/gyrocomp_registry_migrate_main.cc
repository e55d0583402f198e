// gyrocomp-registry-migrate: copies an SQLite registry into PostgreSQL
// (docs/SCALE_OUT.md).
//
//   gyrocomp-registry-migrate --from ./var/registry.db
//       --to postgresql://gyro@db.example:5432/gyrocomp
//
// Prints one line per table (rows and SHA-256 of source and target) and
// exits 0 when every checksum matched and the copy committed; 1 otherwise
// (nothing is written then); 2 for a usage error.

#include <cstdio>
#include <string>

#include "CLI/CLI.hpp"
#include "registry/migrate/sqlite_to_postgres.h"
#include "registry/postgres_registry.h"
#include "registry/registry_factory.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Copy every gyro, version, alias and history row of an SQLite "
      "registry into an empty PostgreSQL registry, verified by "
      "checksums."};
  std::string from;
  std::string to;
  app.add_option("--from", from, "SQLite registry file")->required();
  app.add_option("--to", to, "postgresql://user@host:port/dbname")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (!gyrocomp::IsPostgresLocation(to)) {
    std::fprintf(stderr, "--to must be a postgresql:// URI, got %s\n",
                 to.c_str());
    return 2;
  }
  absl::StatusOr<gyrocomp::registry_migrate::MigrationReport> report =
      gyrocomp::registry_migrate::MigrateSqliteToPostgres(from, to);
  if (!report.ok()) {
    std::fprintf(stderr, "migration failed, nothing was written: %s\n",
                 report.status().ToString().c_str());
    return 1;
  }
  std::printf("%-14s %8s  %-64s  %s\n", "table", "rows", "sha256 (source)",
              "target");
  for (const auto& t : report->tables) {
    std::printf("%-14s %8lld  %s  %s\n", t.table.c_str(),
                static_cast<long long>(t.rows), t.source_sha256.c_str(),
                t.target_sha256 == t.source_sha256 ? "match" : "DIFFERS");
  }
  std::printf("migrated %s -> %s\n", from.c_str(),
              gyrocomp::RedactRegistryLocation(to).c_str());
  return 0;
}
