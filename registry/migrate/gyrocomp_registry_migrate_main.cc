// gyrocomp-registry-migrate: copies an SQLite registry into PostgreSQL, or
// back (docs/SCALE_OUT.md).
//
//   gyrocomp-registry-migrate --from ./var/registry.db
//       --to postgresql://gyro@db.example:5432/gyrocomp
//   gyrocomp-registry-migrate --from postgresql://gyro@db.example:5432/gyrocomp
//       --to ./var/registry.db
//
// Prints one line per table (rows and SHA-256 of source and target) and
// exits 0 when every checksum matched and the copy committed; 1 otherwise
// (nothing is written then: the source cannot be read, the target is not
// empty or cannot be reached, a checksum differs); 2 for a usage error
// (missing flag, both or neither side a postgresql:// URI).

#include <cstdio>
#include <string>

#include "CLI/CLI.hpp"
#include "registry/migrate/postgres_to_sqlite.h"
#include "registry/migrate/sqlite_to_postgres.h"
#include "registry/postgres_registry.h"
#include "registry/registry_factory.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Copy every gyro, version, alias and history row of an SQLite "
      "registry into an empty PostgreSQL registry, or back, verified by "
      "checksums."};
  std::string from;
  std::string to;
  app.add_option("--from", from, "SQLite registry file or postgresql://user@host:port/dbname")
      ->required();
  app.add_option("--to", to, "postgresql://user@host:port/dbname or SQLite registry file")
      ->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  const bool to_postgres = gyrocomp::IsPostgresLocation(to);
  if (to_postgres == gyrocomp::IsPostgresLocation(from)) {
    std::fprintf(stderr,
                 "exactly one of --from and --to must be a postgresql:// URI, the other an "
                 "SQLite registry file; got --from %s --to %s\n",
                 gyrocomp::RedactRegistryLocation(from).c_str(),
                 gyrocomp::RedactRegistryLocation(to).c_str());
    return 2;
  }
  absl::StatusOr<gyrocomp::registry_migrate::MigrationReport> report =
      to_postgres ? gyrocomp::registry_migrate::MigrateSqliteToPostgres(from, to)
                  : gyrocomp::registry_migrate::MigratePostgresToSqlite(from, to);
  if (!report.ok()) {
    std::fprintf(stderr, "migration failed, nothing was written: %s\n",
                 report.status().ToString().c_str());
    return 1;
  }
  std::printf("%-24s %8s  %-64s  %s\n", "table", "rows", "sha256 (source)", "target");
  for (const auto& t : report->tables) {
    std::printf("%-24s %8lld  %s  %s\n", t.table.c_str(), static_cast<long long>(t.rows),
                t.source_sha256.c_str(), t.target_sha256 == t.source_sha256 ? "match" : "DIFFERS");
  }
  std::printf("migrated %s -> %s\n", gyrocomp::RedactRegistryLocation(from).c_str(),
              gyrocomp::RedactRegistryLocation(to).c_str());
  return 0;
}
