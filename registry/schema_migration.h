#ifndef GYROCOMP_REGISTRY_SCHEMA_MIGRATION_H_
#define GYROCOMP_REGISTRY_SCHEMA_MIGRATION_H_

namespace gyrocomp::registry_internal {

// One step of a backend's schema history: the SQL that takes the schema
// from version to_version - 1 to to_version. Each backend keeps its steps
// in an append-only array (released steps never change; a schema change is
// a new step) and records the version reached in the database itself.
struct SchemaMigration {
  int to_version;
  const char* sql;
};

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SCHEMA_MIGRATION_H_
