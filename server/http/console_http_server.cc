#include "server/http/console_http_server.h"

#include <httplib.h>

#include <chrono>
#include <string_view>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"
#include "server/http/http_auth.h"
#include "spdlog/spdlog.h"
#include "web/embedded_files.h"

namespace gyrocomp {
namespace {

using nlohmann::json;

// Pages, API calls and a few Live streams at once; each Live viewer holds
// a thread while it watches.
constexpr std::size_t kHttpThreads = 8;
// Largest request body (Evaluate uploads of CSV text).
constexpr std::size_t kMaxBodyBytes = 256u << 20;
// Live updates go out this often, with the rolling std over this window.
constexpr auto kLivePeriod = std::chrono::milliseconds(500);
constexpr double kLiveWindowS = 10.0;

int HttpStatus(absl::StatusCode code) {
  switch (code) {
    case absl::StatusCode::kOk:
      return 200;
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kOutOfRange:
      return 400;
    case absl::StatusCode::kUnauthenticated:
      return 401;
    case absl::StatusCode::kPermissionDenied:
      return 403;
    case absl::StatusCode::kNotFound:
      return 404;
    case absl::StatusCode::kAlreadyExists:
    case absl::StatusCode::kFailedPrecondition:
    case absl::StatusCode::kAborted:
      return 409;
    case absl::StatusCode::kResourceExhausted:
      return 429;
    case absl::StatusCode::kUnavailable:
      return 503;
    case absl::StatusCode::kDeadlineExceeded:
      return 504;
    case absl::StatusCode::kUnimplemented:
      return 501;
    default:
      return 500;
  }
}

void SetJson(httplib::Response& response, const absl::StatusOr<json>& result) {
  response.set_header("Cache-Control", "no-store");
  if (result.ok()) {
    response.status = 200;
    response.set_content(result->dump(), "application/json");
    return;
  }
  const absl::Status& s = result.status();
  response.status = HttpStatus(s.code());
  response.set_content(
      json{{"error",
            {{"code", absl::StatusCodeToString(s.code())}, {"message", std::string(s.message())}}}}
          .dump(),
      "application/json");
}

std::optional<std::string> Header(const httplib::Request& request, const char* name) {
  if (!request.has_header(name)) return std::nullopt;
  return request.get_header_value(name);
}

std::string ContentType(const std::string& path) {
  if (absl::EndsWith(path, ".html")) return "text/html; charset=utf-8";
  if (absl::EndsWith(path, ".js")) return "text/javascript; charset=utf-8";
  if (absl::EndsWith(path, ".css")) return "text/css; charset=utf-8";
  if (absl::EndsWith(path, ".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

void SecurityHeaders(httplib::Response& response) {
  // Scripts and styles only from this server; the figures are inline SVG
  // markup (no script in them).
  response.set_header("Content-Security-Policy",
                      "default-src 'self'; img-src 'self' data:; object-src 'none'; "
                      "frame-ancestors 'none'; base-uri 'none'; form-action 'self'");
  response.set_header("X-Content-Type-Options", "nosniff");
  response.set_header("X-Frame-Options", "DENY");
  response.set_header("Referrer-Policy", "no-referrer");
}

absl::StatusOr<std::int64_t> IntParam(const httplib::Request& request, const char* name) {
  std::int64_t value = 0;
  if (!absl::SimpleAtoi(request.get_param_value(name), &value)) {
    return absl::InvalidArgumentError(absl::StrCat("parameter ", name, " must be an integer"));
  }
  return value;
}

absl::StatusOr<json> BodyJson(const httplib::Request& request) {
  json body = json::parse(request.body, nullptr, false);
  if (!body.is_object())
    return absl::InvalidArgumentError("the request body must be a JSON object");
  return body;
}

absl::StatusOr<std::pair<std::string, int>> SplitListen(const std::string& listen) {
  const std::size_t colon = listen.rfind(':');
  int port = 0;
  if (colon == std::string::npos || !absl::SimpleAtoi(listen.substr(colon + 1), &port) ||
      port < 0 || port > 65535) {
    return absl::InvalidArgumentError(
        absl::StrCat("http-listen \"", listen, "\" is not host:port"));
  }
  std::string host = listen.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  return std::make_pair(host, port);
}

}  // namespace

absl::StatusOr<std::unique_ptr<ConsoleHttpServer>> ConsoleHttpServer::Start(
    const ServerOptions& options, GyrocompServer& server) {
  absl::StatusOr<std::pair<std::string, int>> address = SplitListen(options.http_listen);
  if (!address.ok()) return address.status();
  if (server.authorizer().open() && !IsLoopbackAddress(options.http_listen)) {
    return absl::FailedPreconditionError(
        absl::StrCat("refusing to serve the console on ", options.http_listen,
                     " without a tokens file: every call would be allowed (give --tokens)"));
  }
  std::unique_ptr<ConsoleHttpServer> console(
      new ConsoleHttpServer(&server.engine(), &server.open_streams()));
  const bool tls = !options.tls_cert_path.empty();
  if (tls) {
    auto ssl = std::make_unique<httplib::SSLServer>(
        options.tls_cert_path.c_str(), options.tls_key_path.c_str(),
        options.tls_client_ca_path.empty() ? nullptr : options.tls_client_ca_path.c_str());
    if (!ssl->is_valid()) {
      return absl::InvalidArgumentError(absl::StrCat("cannot use the TLS certificate ",
                                                     options.tls_cert_path, " and key ",
                                                     options.tls_key_path, " for the console"));
    }
    console->http_ = std::move(ssl);
  } else {
    console->http_ = std::make_unique<httplib::Server>();
  }
  console->http_->new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  console->http_->set_payload_max_length(kMaxBodyBytes);
  // Headers and body go out in separate writes: without TCP_NODELAY, Nagle
  // holds the body until the client's delayed ACK, 40 ms per response.
  console->http_->set_tcp_nodelay(true);
  console->Route(server.authorizer(), tls);

  const auto& [host, port] = *address;
  const int bound = port == 0 ? console->http_->bind_to_any_port(host)
                              : (console->http_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot listen on ", options.http_listen, " for the console"));
  }
  console->port_ = bound;
  httplib::Server* http = console->http_.get();
  console->thread_ = std::thread([http] { http->listen_after_bind(); });
  for (int i = 0; i < 5000 && !http->is_running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  spdlog::info("console listening on {} (port {}, {})", options.http_listen, bound,
               tls ? "https" : "http");
  return console;
}

ConsoleHttpServer::ConsoleHttpServer(Engine* engine, OpenStreams* streams)
    : api_(engine, streams) {}

ConsoleHttpServer::~ConsoleHttpServer() { Stop(); }

void ConsoleHttpServer::Stop() {
  stopping_ = true;
  if (http_ != nullptr) http_->stop();
  if (thread_.joinable()) thread_.join();
}

void ConsoleHttpServer::Route(const Authorizer& authorizer, bool tls) {
  httplib::Server& http = *http_;
  const Authorizer* auth = &authorizer;
  ConsoleApi* api = &api_;

  // The call's caller, or the error already written to `response`.
  auto caller_of = [auth, tls](const httplib::Request& request, httplib::Response& response,
                               Permission permission, bool write) -> std::optional<Caller> {
    const HttpCallInfo call{.authorization = Header(request, "Authorization"),
                            .csrf = Header(request, "X-Gyrocomp-CSRF"),
                            .origin = Header(request, "Origin"),
                            .fetch_site = Header(request, "Sec-Fetch-Site"),
                            .host = request.get_header_value("Host"),
                            .tls = tls};
    absl::StatusOr<Caller> caller = AuthorizeHttp(*auth, call, permission, write);
    if (!caller.ok()) {
      SetJson(response, caller.status());
      return std::nullopt;
    }
    return *caller;
  };
  // A JSON endpoint: authorise, then answer with `handler`'s result.
  auto endpoint = [caller_of](Permission permission, bool write, auto handler) {
    return [caller_of, permission, write, handler](const httplib::Request& request,
                                                   httplib::Response& response) {
      std::optional<Caller> caller = caller_of(request, response, permission, write);
      if (caller) SetJson(response, handler(*caller, request));
    };
  };

  http.Get("/api/v1/session", endpoint(Permission::kReadRegistry, false,
                                       [api](const Caller& c, const httplib::Request&) {
                                         return absl::StatusOr<json>(api->Session(c));
                                       }));
  http.Get(
      "/api/v1/gyros",
      endpoint(Permission::kReadRegistry, false, [api](const Caller&, const httplib::Request& r) {
        int page_size = 0;
        if (r.has_param("page_size") &&
            !absl::SimpleAtoi(r.get_param_value("page_size"), &page_size)) {
          return absl::StatusOr<json>(absl::InvalidArgumentError("page_size must be an integer"));
        }
        return api->Gyros(r.get_param_value("prefix"), r.get_param_value("page_token"), page_size);
      }));
  http.Get("/api/v1/gyro", endpoint(Permission::kReadRegistry, false,
                                    [api](const Caller&, const httplib::Request& r) {
                                      return api->Gyro(r.get_param_value("serial"));
                                    }));
  http.Get("/api/v1/model", endpoint(Permission::kReadRegistry, false,
                                     [api](const Caller&, const httplib::Request& r) {
                                       absl::StatusOr<std::int64_t> v = IntParam(r, "version");
                                       if (!v.ok()) return absl::StatusOr<json>(v.status());
                                       return api->Model(r.get_param_value("serial"), *v);
                                     }));
  http.Post(
      "/api/v1/alias",
      endpoint(Permission::kSetAlias, true, [api](const Caller& c, const httplib::Request& r) {
        absl::StatusOr<json> body = BodyJson(r);
        if (!body.ok()) return body;
        std::optional<std::int64_t> expected;
        if (body->contains("expected_version") && (*body)["expected_version"].is_number_integer()) {
          expected = (*body)["expected_version"].get<std::int64_t>();
        }
        return api->SetAlias(c, body->value("serial", ""), body->value("alias", ""),
                             body->value("version", std::int64_t{0}), expected);
      }));
  http.Post("/api/v1/delete-version",
            endpoint(Permission::kDelete, true, [api](const Caller& c, const httplib::Request& r) {
              absl::StatusOr<json> body = BodyJson(r);
              if (!body.ok()) return body;
              return api->DeleteVersion(c, body->value("serial", ""),
                                        body->value("version", std::int64_t{0}));
            }));
  http.Post("/api/v1/evaluate",
            endpoint(Permission::kEvaluate, false, [api](const Caller&, const httplib::Request& r) {
              absl::StatusOr<json> body = BodyJson(r);
              if (!body.ok()) return body;
              return api->Evaluate(body->value("serial", ""), body->value("selector", "latest"),
                                   body->value("records", json::array()));
            }));
  http.Get("/api/v1/streams", endpoint(Permission::kReadRegistry, false,
                                       [api](const Caller&, const httplib::Request&) {
                                         return absl::StatusOr<json>(api->Streams());
                                       }));
  // Server-Sent Events: one "update" event per kLivePeriod with
  // LiveUpdate's object, then "closed" when the stream ends.
  std::atomic<bool>* stopping = &stopping_;
  http.Get("/api/v1/live", [caller_of, api, stopping](const httplib::Request& request,
                                                      httplib::Response& response) {
    if (!caller_of(request, response, Permission::kReadRegistry, false)) return;
    absl::StatusOr<std::int64_t> id = IntParam(request, "stream");
    if (!id.ok()) {
      SetJson(response, id.status());
      return;
    }
    if (absl::StatusOr<json> first = api->LiveUpdate(*id, kLiveWindowS); !first.ok()) {
      SetJson(response, first.status());
      return;
    }
    response.set_header("Cache-Control", "no-store");
    const std::int64_t stream = *id;
    response.set_chunked_content_provider(
        "text/event-stream", [api, stopping, stream](std::size_t, httplib::DataSink& sink) {
          absl::StatusOr<json> update = api->LiveUpdate(stream, kLiveWindowS);
          const std::string event =
              update.ok() ? absl::StrCat("event: update\ndata: ", update->dump(), "\n\n")
                          : std::string("event: closed\ndata: {}\n\n");
          if (!sink.write(event.data(), event.size()) || !update.ok() || *stopping) {
            sink.done();
            return true;
          }
          for (auto waited = std::chrono::milliseconds(0); waited < kLivePeriod && !*stopping;
               waited += std::chrono::milliseconds(50)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
          }
          return sink.is_writable();
        });
  });

  // Pages, scripts and styles from web/.
  http.Get(R"(/(.*))", [](const httplib::Request& request, httplib::Response& response) {
    std::string path = request.matches[1];
    if (path.empty()) path = "index.html";
    for (std::size_t i = 0; i < web::kNumFiles; ++i) {
      if (path == web::kFiles[i].path) {
        SecurityHeaders(response);
        response.set_header("Cache-Control", "no-cache");
        response.set_content(reinterpret_cast<const char*>(web::kFiles[i].data),
                             web::kFiles[i].size, ContentType(path));
        return;
      }
    }
    response.status = 404;
    response.set_content("not found", "text/plain");
  });
}

}  // namespace gyrocomp
