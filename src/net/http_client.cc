#include "net/http_client.h"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.h"
#include "net/server_text.h"

namespace lagea::net {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void validate(const HttpConfig& c) {
  if (!(c.connect_timeout_s > 0) || !(c.read_timeout_s > 0)) {
    fail("http timeouts must be > 0 (got connect {} s, read {} s)", c.connect_timeout_s,
         c.read_timeout_s);
  }
  if (c.max_attempts < 1) fail("http max_attempts = {} (expected >= 1)", c.max_attempts);
  if (c.backoff_initial_s < 0 || c.backoff_multiplier < 1 || c.backoff_max_s < 0) {
    fail("http backoff {} s x{} max {} s (expected >= 0, multiplier >= 1)", c.backoff_initial_s,
         c.backoff_multiplier, c.backoff_max_s);
  }
  if (c.max_response_bytes < 1)
    fail("http max_response_bytes = {} (expected >= 1)", c.max_response_bytes);
}

template <typename Set>
void set_timeout(Set set, double seconds) {
  auto whole = static_cast<time_t>(seconds);
  set(whole, static_cast<time_t>((seconds - static_cast<double>(whole)) * 1e6));
}

bool retryable_status(int status) { return status == 429 || status >= 500; }

// Server's Retry-After in seconds (integer form only; the date form is ignored), or -1.
double retry_after_s(const httplib::Response& res) {
  if (!res.has_header("Retry-After")) return -1;
  const std::string v = res.get_header_value("Retry-After");
  char* end = nullptr;
  double s = std::strtod(v.c_str(), &end);
  return (end != v.c_str() && *end == '\0' && s >= 0) ? s : -1;
}

// What one failed attempt says about trying again.
struct AttemptResult {
  bool retry = false;
  double retry_after = -1;
};

}  // namespace

const char* to_string(HttpFailure failure) {
  switch (failure) {
    case HttpFailure::none:
      return "none";
    case HttpFailure::connection:
      return "connection";
    case HttpFailure::timeout:
      return "timeout";
    case HttpFailure::status:
      return "status";
    case HttpFailure::too_large:
      return "too_large";
    case HttpFailure::cancelled:
      return "cancelled";
    case HttpFailure::bad_json:
      return "bad_json";
  }
  return "?";
}

struct HttpJsonClient::Cancel {
  std::mutex mutex;
  std::condition_variable woken;
  bool cancelled = false;
  std::set<httplib::Client*> in_flight;

  // Registers `client` for the call's lifetime; false if cancelled already.
  bool enter(httplib::Client* client) {
    std::lock_guard lock(mutex);
    if (cancelled) return false;
    in_flight.insert(client);
    return true;
  }
  void leave(httplib::Client* client) {
    std::lock_guard lock(mutex);
    in_flight.erase(client);
  }
  // Sleeps `seconds` unless cancelled first; true if cancelled.
  bool sleep(double seconds) {
    std::unique_lock lock(mutex);
    return woken.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return cancelled; });
  }
};

HttpJsonClient::HttpJsonClient(const std::string& base_url, HttpConfig config)
    : base_url_(base_url), config_(std::move(config)), cancel_(std::make_shared<Cancel>()) {
  validate(config_);
  auto scheme_end = base_url.find("://");
  std::string scheme = scheme_end == std::string::npos ? "" : base_url.substr(0, scheme_end);
  if (scheme != "http" && scheme != "https") {
    fail("server URL '{}' must start with http:// or https://", base_url);
  }
  auto path_start = base_url.find('/', scheme_end + 3);
  scheme_host_ = base_url.substr(0, path_start);
  if (scheme_host_.size() == scheme_end + 3) fail("server URL '{}' has no host", base_url);
  if (path_start != std::string::npos) path_prefix_ = base_url.substr(path_start);
  while (!path_prefix_.empty() && path_prefix_.back() == '/') path_prefix_.pop_back();
  if (!config_.api_key_env.empty()) {
    const char* key = std::getenv(config_.api_key_env.c_str());
    if (key == nullptr || *key == '\0') {
      fail("environment variable '{}' (http api_key_env) is not set", config_.api_key_env);
    }
    api_key_ = key;
    auth_header_ = std::string("Bearer ") + key;
  }
}

namespace {

// The start of an error body, as it may be printed and stored.
constexpr size_t kErrorExcerptBytes = 200;

// One request/response exchange; fills `out` except attempts and latency. `key` is redacted
// from the server's text.
AttemptResult attempt(httplib::Client& client, const httplib::Request& base, int64_t limit,
                      const std::string& key, HttpResponse& out) {
  auto excerpt = [&](const std::string& body) {
    return printable(redact(body, key), kErrorExcerptBytes);
  };
  std::string body;
  bool too_large = false;
  httplib::Request req = base;
  req.content_receiver = [&](const char* data, size_t n, uint64_t, uint64_t) {
    if (static_cast<int64_t>(body.size() + n) > limit) {
      too_large = true;
      return false;
    }
    body.append(data, n);
    return true;
  };
  httplib::Result res = client.send(req);
  out.status = res ? res->status : 0;
  if (too_large) {
    out.failure = HttpFailure::too_large;
    out.error = fmt::format("response body exceeds {} bytes", limit);
    return {};
  }
  if (!res) {
    auto err = res.error();
    bool timed_out = err == httplib::Error::ConnectionTimeout || err == httplib::Error::Read;
    out.failure = timed_out ? HttpFailure::timeout : HttpFailure::connection;
    out.error = fmt::format("no response ({})", httplib::to_string(err));
    return {.retry = true};
  }
  if (res->status < 200 || res->status >= 300) {
    out.failure = HttpFailure::status;
    out.error = fmt::format("HTTP {}: {}", res->status, excerpt(body));
    return {.retry = retryable_status(res->status), .retry_after = retry_after_s(*res)};
  }
  try {
    out.body = nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception&) {
    out.failure = HttpFailure::bad_json;
    out.error = fmt::format("HTTP {} body is not JSON: {}", res->status, excerpt(body));
    return {};
  }
  out.failure = HttpFailure::none;
  out.error.clear();
  return {};
}

}  // namespace

HttpResponse HttpJsonClient::post_json(const std::string& path, const nlohmann::json& body) const {
  return post_text(path, body.dump());
}

HttpResponse HttpJsonClient::post_json_ordered(const std::string& path,
                                               const nlohmann::ordered_json& body) const {
  return post_text(path, body.dump());
}

HttpResponse HttpJsonClient::post_text(const std::string& path, std::string body) const {
  auto start = Clock::now();
  httplib::Client client(scheme_host_);
  set_timeout([&](time_t s, time_t us) { client.set_connection_timeout(s, us); },
              config_.connect_timeout_s);
  set_timeout([&](time_t s, time_t us) { client.set_read_timeout(s, us); }, config_.read_timeout_s);
  set_timeout([&](time_t s, time_t us) { client.set_write_timeout(s, us); },
              config_.read_timeout_s);
  httplib::Request req;
  req.method = "POST";
  req.path = path_prefix_ + path;
  req.body = std::move(body);
  req.set_header("Content-Type", "application/json");
  req.set_header("Accept", "application/json");
  if (!auth_header_.empty()) req.set_header("Authorization", auth_header_);

  HttpResponse out;
  const auto cancelled = [&] {
    out.failure = HttpFailure::cancelled;
    out.error = "cancelled: the run is stopping";
  };
  double wait = config_.backoff_initial_s;
  for (out.attempts = 1;; ++out.attempts) {
    if (!cancel_->enter(&client)) {
      cancelled();
      break;
    }
    AttemptResult r = attempt(client, req, config_.max_response_bytes, api_key_, out);
    cancel_->leave(&client);
    if (out.ok() || !r.retry || out.attempts >= config_.max_attempts) break;
    double pause = std::min(r.retry_after >= 0 ? r.retry_after : wait, config_.backoff_max_s);
    if (cancel_->sleep(pause)) {
      cancelled();
      break;
    }
    wait = std::min(wait * config_.backoff_multiplier, config_.backoff_max_s);
  }
  if (!out.ok()) {
    out.error = fmt::format("POST {}{} failed after {} attempt(s): {}", base_url_, path,
                            out.attempts, out.error);
  }
  out.latency_s = seconds_since(start);
  return out;
}

void HttpJsonClient::cancel() const {
  std::lock_guard lock(cancel_->mutex);
  cancel_->cancelled = true;
  for (httplib::Client* client : cancel_->in_flight) client->stop();
  cancel_->woken.notify_all();
}

std::string HttpJsonClient::redacted(std::string text) const {
  return redact(std::move(text), api_key_);
}

nlohmann::json HttpJsonClient::post_json_or_fail(const std::string& path,
                                                 const nlohmann::json& body) const {
  HttpResponse r = post_json(path, body);
  if (!r.ok()) fail("{}", r.error);
  return std::move(r.body);
}

}  // namespace lagea::net
