// HTTP JSON client for model servers (VLM chat completions, embeddings): POST a JSON body, get a
// JSON reply, with timeouts, retries with exponential backoff on 429/5xx/connection errors, a
// bounded response size, and an API key taken from an environment variable. The key is sent as a
// bearer token and never appears in errors, logs or files.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/bounds.h"

namespace lagea::net {

struct HttpConfig {
  double connect_timeout_s = 5.0;
  double read_timeout_s = 120.0;
  int max_attempts = 5;
  double backoff_initial_s = 0.5;
  double backoff_multiplier = 2.0;
  double backoff_max_s = 8.0;
  int64_t max_response_bytes = 16 << 20;
  std::string api_key_env;

  template <typename V>
  void visit(V& v) {
    v("connect_timeout_s", connect_timeout_s, "loopback/LAN servers accept in milliseconds",
      above(0));
    v("read_timeout_s", read_timeout_s, "a 3B VLM can need a minute for 2,048 tokens", above(0));
    v("max_attempts", max_attempts, "transport attempts on 429/5xx/connection errors", at_least(1));
    v("backoff_initial_s", backoff_initial_s, "first wait after a retryable failure", at_least(0));
    v("backoff_multiplier", backoff_multiplier, "exponential backoff factor", at_least(1));
    v("backoff_max_s", backoff_max_s, "cap per wait, also caps a server's Retry-After",
      at_least(0));
    v("max_response_bytes", max_response_bytes, "a reply is kB; stops a runaway body early",
      at_least(1));
    v("api_key_env", api_key_env, "env var holding the API key (the key itself is never stored)");
  }
};

// Why a request failed after all attempts.
enum class HttpFailure {
  none,        // success: status 2xx and a JSON body
  connection,  // refused, reset, DNS, TLS
  timeout,     // connect or read timed out
  status,      // non-2xx status (4xx other than 429 is not retried)
  too_large,   // body over max_response_bytes (not retried)
  bad_json,    // 2xx but the body is not JSON (not retried)
  cancelled,   // cancel() abandoned it (not retried)
};
const char* to_string(HttpFailure failure);

struct HttpResponse {
  HttpFailure failure = HttpFailure::none;
  int status = 0;        // last HTTP status, 0 if none arrived
  nlohmann::json body;   // parsed body when failure == none
  std::string error;     // one line for humans, empty on success; never contains the key
  int attempts = 0;      // requests sent
  double latency_s = 0;  // wall time of the whole call, waits included

  bool ok() const { return failure == HttpFailure::none; }
};

class HttpJsonClient {
 public:
  // base_url: "http://host:port[/prefix]" or https. Throws lagea::Error on a malformed URL, bad
  // config values, or when api_key_env names a variable that is not set.
  HttpJsonClient(const std::string& base_url, HttpConfig config);

  // POSTs `body` to prefix + path (e.g. "/v1/chat/completions"). Never throws for network or
  // server failures: they are reported in the response. Thread-safe (one connection per call).
  HttpResponse post_json(const std::string& path, const nlohmann::json& body) const;
  // Same with key order kept (JSON Schemas for constrained decoding are order-sensitive).
  HttpResponse post_json_ordered(const std::string& path, const nlohmann::ordered_json& body) const;

  // Same, but throws lagea::Error with the response's error line unless ok().
  nlohmann::json post_json_or_fail(const std::string& path, const nlohmann::json& body) const;

  // A reply's text (already valid UTF-8: the JSON parser checks) with the API key redacted, as
  // it may be printed or stored. Error texts in HttpResponse are redacted already.
  std::string redacted(std::string text) const;

  // Abandons every request in flight (their sockets are shut down, they fail as `cancelled` at
  // once, backoff waits included) and fails every later one: a stopping run must not wait for a
  // hung server. Thread-safe; shared by copies of this client.
  void cancel() const;

  const std::string& base_url() const { return base_url_; }
  const HttpConfig& config() const { return config_; }

 private:
  HttpResponse post_text(const std::string& path, std::string body) const;

  std::string base_url_;     // as given, for messages
  std::string scheme_host_;  // "http://host:port"
  std::string path_prefix_;  // "" or "/prefix"
  HttpConfig config_;
  std::string auth_header_;  // "Bearer <key>" or empty; only ever put on the wire
  std::string api_key_;      // redacted from server text
  struct Cancel;             // the flag and the requests in flight
  std::shared_ptr<Cancel> cancel_;
};

}  // namespace lagea::net
