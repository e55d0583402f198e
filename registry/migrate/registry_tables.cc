#include "registry/migrate/registry_tables.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace gyrocomp::registry_migrate {

const std::vector<Table>& Tables() {
  static const auto* const tables = new std::vector<Table>{
      {"gyros",
       {{"serial", Kind::kText},
        {"created_at", Kind::kInt},
        {"next_version", Kind::kInt},
        {"scale_factor", Kind::kText}},
       "serial"},
      {"model_versions",
       {{"serial", Kind::kText},
        {"version", Kind::kInt},
        {"recipe", Kind::kBytes},
        {"report_json", Kind::kBytes},
        {"data_fingerprint", Kind::kBytes},
        {"station", Kind::kBytes},
        {"notes", Kind::kBytes},
        {"parent_version", Kind::kOptionalInt},
        {"created_at", Kind::kInt},
        {"size", Kind::kInt},
        {"model", Kind::kBytes}},
       "serial, version"},
      {"aliases",
       {{"serial", Kind::kText},
        {"alias", Kind::kText},
        {"version", Kind::kInt},
        {"updated_at", Kind::kInt}},
       "serial, alias"},
      {"alias_history",
       {{"id", Kind::kInt},
        {"serial", Kind::kText},
        {"alias", Kind::kText},
        {"from_version", Kind::kOptionalInt},
        {"to_version", Kind::kOptionalInt},
        {"actor", Kind::kBytes},
        {"at", Kind::kInt}},
       "id"},
      {"scale_factor_history",
       {{"id", Kind::kInt},
        {"serial", Kind::kText},
        {"from_scale_factor", Kind::kText},
        {"to_scale_factor", Kind::kText},
        {"actor", Kind::kBytes},
        {"at", Kind::kInt}},
       "id"},
      {"drift_alarms",
       {{"id", Kind::kInt},
        {"serial", Kind::kText},
        {"version", Kind::kInt},
        {"raised", Kind::kInt},
        {"peer", Kind::kBytes},
        {"at", Kind::kInt},
        {"evidence", Kind::kText}},
       "id"},
      {"shadow_comparisons",
       {{"serial", Kind::kText},
        {"primary_version", Kind::kInt},
        {"shadow_version", Kind::kInt},
        {"sample_period_s", Kind::kDouble},
        {"samples", Kind::kInt},
        {"primary_sum", Kind::kDouble},
        {"primary_sum_sq", Kind::kDouble},
        {"primary_flagged", Kind::kInt},
        {"shadow_sum", Kind::kDouble},
        {"shadow_sum_sq", Kind::kDouble},
        {"shadow_flagged", Kind::kInt},
        {"updated_at", Kind::kInt}},
       "serial, primary_version, shadow_version"},
      {"shadow_comparison_allan",
       {{"serial", Kind::kText},
        {"primary_version", Kind::kInt},
        {"shadow_version", Kind::kInt},
        {"octave", Kind::kInt},
        {"num_diffs", Kind::kInt},
        {"primary_sum_sq_diff", Kind::kDouble},
        {"shadow_sum_sq_diff", Kind::kDouble}},
       "serial, primary_version, shadow_version, octave"},
  };
  return *tables;
}

std::string ColumnList(const Table& t) {
  std::vector<std::string> names;
  for (const Column& c : t.columns) names.push_back(c.name);
  return absl::StrJoin(names, ", ");
}

std::string SelectSql(const Table& t) {
  return absl::StrCat("SELECT ", ColumnList(t), " FROM ", t.name, " ORDER BY ", t.order_by);
}

std::string InsertSql(const Table& t,
                      const std::function<std::string(std::size_t index, Kind kind)>& placeholder) {
  std::vector<std::string> values;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    values.push_back(placeholder(i, t.columns[i].kind));
  }
  return absl::StrCat("INSERT INTO ", t.name, " (", ColumnList(t), ") VALUES (",
                      absl::StrJoin(values, ", "), ")");
}

absl::Status CheckTargetEmpty(std::int64_t gyros) {
  if (gyros == 0) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrCat("the target registry already holds ", gyros,
                                                    " gyros; migrate into an empty registry"));
}

}  // namespace gyrocomp::registry_migrate
