#ifndef GYROCOMP_TESTS_TESTUTIL_POSTGRES_CLUSTER_H_
#define GYROCOMP_TESTS_TESTUTIL_POSTGRES_CLUSTER_H_

// A throwaway PostgreSQL cluster for tests, started by hand: initdb + pg_ctl
// (as user postgres when running as root) in a temp dir, listening on
// 127.0.0.1 at a free port, with durability switched off for speed (fsync,
// synchronous_commit, full_page_writes): a test cluster never survives a
// crash anyway. One cluster serves a whole test binary (Shared()); each test
// takes a fresh database with NewDatabase().
//
// initdb is the slow part (seconds), so its output is kept once per user in
// the temp dir as a template and copied for each cluster (tenths of a second).

#include <libpq-fe.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp::testing {

class PostgresCluster {
 public:
  // Starts a cluster. UNAVAILABLE (with the log) when PostgreSQL is missing
  // or does not come up.
  static absl::StatusOr<std::unique_ptr<PostgresCluster>> Start() {
    std::unique_ptr<PostgresCluster> cluster(new PostgresCluster());
    if (absl::Status s = cluster->DoStart(); !s.ok()) return s;
    return cluster;
  }
  // The process-wide cluster, started on first use and stopped at exit.
  // Aborts the test binary when it cannot start (no silent skip).
  static PostgresCluster& Shared() {
    static PostgresCluster* const shared = [] {
      absl::StatusOr<std::unique_ptr<PostgresCluster>> started = Start();
      if (!started.ok()) {
        std::fprintf(stderr, "cannot start PostgreSQL: %s\n", started.status().ToString().c_str());
        std::abort();
      }
      static std::unique_ptr<PostgresCluster> owner = *std::move(started);
      return owner.get();
    }();
    return *shared;
  }

  ~PostgresCluster() { Stop(); }
  PostgresCluster(const PostgresCluster&) = delete;
  PostgresCluster& operator=(const PostgresCluster&) = delete;

  int port() const { return port_; }
  // postgresql://postgres@127.0.0.1:PORT/DBNAME
  std::string Uri(const std::string& dbname) const {
    return absl::StrCat("postgresql://postgres@127.0.0.1:", port_, "/", dbname);
  }
  // Creates an empty database and returns its URI.
  absl::StatusOr<std::string> NewDatabase() {
    static std::atomic<int> counter{0};
    const std::string name = absl::StrCat("test_", ::getpid(), "_", counter.fetch_add(1));
    if (absl::Status s = Exec(Uri("postgres"), absl::StrCat("CREATE DATABASE ", name)); !s.ok()) {
      return s;
    }
    return Uri(name);
  }
  // Stops the server at once (as a crash would), then removes its files.
  void Stop() {
    if (dir_.empty()) return;
    RunCommand(absl::StrCat(AsPostgres(), Bin("pg_ctl"), " -D ", dir_,
                            "/data -m immediate -w stop >/dev/null 2>&1"));
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    dir_.clear();
  }

  // Runs SQL (several statements allowed) on the database at `uri`.
  static absl::Status Exec(const std::string& uri, const std::string& sql) {
    PGconn* conn = PQconnectdb(uri.c_str());
    absl::Status status = absl::OkStatus();
    if (PQstatus(conn) != CONNECTION_OK) {
      status = absl::UnavailableError(PQerrorMessage(conn));
    } else {
      PGresult* r = PQexec(conn, sql.c_str());
      const ExecStatusType st = PQresultStatus(r);
      if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) {
        status = absl::InternalError(absl::StrCat(sql, ": ", PQresultErrorMessage(r)));
      }
      PQclear(r);
    }
    PQfinish(conn);
    return status;
  }
  // The first column of the first row of a query, as text.
  static absl::StatusOr<std::string> QueryText(const std::string& uri, const std::string& sql) {
    PGconn* conn = PQconnectdb(uri.c_str());
    absl::StatusOr<std::string> out = absl::UnavailableError(PQerrorMessage(conn));
    if (PQstatus(conn) == CONNECTION_OK) {
      PGresult* r = PQexec(conn, sql.c_str());
      if (PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) > 0) {
        out = std::string(PQgetvalue(r, 0, 0));
      } else {
        out = absl::InternalError(absl::StrCat(sql, ": ", PQresultErrorMessage(r)));
      }
      PQclear(r);
    }
    PQfinish(conn);
    return out;
  }

  // A port on 127.0.0.1 nobody listens on right now.
  static int FreePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    socklen_t len = sizeof(addr);
    int port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
      port = ntohs(addr.sin_port);
    }
    ::close(fd);
    return port;
  }

 private:
  PostgresCluster() = default;

  static std::string Bin(const std::string& tool) {
    return absl::StrCat("/usr/lib/postgresql/15/bin/", tool);
  }
  static bool IsRoot() { return ::geteuid() == 0; }
  // initdb and postgres refuse to run as root.
  static std::string AsPostgres() { return IsRoot() ? "runuser -u postgres -- " : ""; }
  static int RunCommand(const std::string& command) { return std::system(command.c_str()); }
  // The initdb output shared by this user's clusters, made once.
  static absl::StatusOr<std::string> Template() {
    const std::string path = (std::filesystem::temp_directory_path() /
                              absl::StrCat("gyrocomp-pg15-template-", ::geteuid()))
                                 .string();
    if (std::filesystem::exists(path + "/PG_VERSION")) return path;
    std::string staging = path + ".XXXXXX";
    if (::mkdtemp(staging.data()) == nullptr) {
      return absl::UnavailableError("mkdtemp failed for the template");
    }
    if (IsRoot()) RunCommand(absl::StrCat("chown postgres ", staging));
    const int rc = RunCommand(absl::StrCat(AsPostgres(), Bin("initdb"), " -D ", staging,
                                           " -A trust -U postgres --no-sync -E UTF8 --locale=C >",
                                           staging, ".log 2>&1"));
    if (rc != 0) {
      return absl::UnavailableError(
          absl::StrCat("initdb failed (exit ", rc, "), see ", staging, ".log"));
    }
    std::error_code ec;
    std::filesystem::rename(staging, path, ec);  // loses a race harmlessly
    if (ec) std::filesystem::remove_all(staging, ec);
    std::filesystem::remove(staging + ".log", ec);
    return path;
  }

  absl::Status DoStart() {
    absl::StatusOr<std::string> templ = Template();
    if (!templ.ok()) return templ.status();
    std::string dir = (std::filesystem::temp_directory_path() / "gyrocomp-pg-XXXXXX").string();
    if (::mkdtemp(dir.data()) == nullptr) {
      return absl::UnavailableError("mkdtemp failed");
    }
    dir_ = dir;
    if (RunCommand(absl::StrCat("cp -a ", *templ, " ", dir_, "/data")) != 0) {
      return absl::UnavailableError("cannot copy the initdb template");
    }
    if (IsRoot()) RunCommand(absl::StrCat("chown -R postgres ", dir_));
    for (int attempt = 0; attempt < 3; ++attempt) {
      port_ = FreePort();
      const int rc = RunCommand(absl::StrCat(AsPostgres(), Bin("pg_ctl"), " -D ", dir_, "/data -l ",
                                             dir_, "/log -w -t 30 -o \"-p ", port_, " -k ", dir_,
                                             " -c listen_addresses=127.0.0.1 -c fsync=off"
                                             " -c synchronous_commit=off -c full_page_writes=off"
                                             " -c max_connections=200\" start >/dev/null 2>&1"));
      if (rc == 0) return absl::OkStatus();
    }
    return absl::UnavailableError(absl::StrCat("pg_ctl start failed; see ", dir_, "/log"));
  }

  std::string dir_;
  int port_ = 0;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_POSTGRES_CLUSTER_H_
