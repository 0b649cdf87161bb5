// A loopback HTTP server for tests of any layer: answers every POST with scripted replies
// (status, body, delay, headers) and records what it received. Binds 127.0.0.1 on a free port.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lagea::net {

struct TestRequest {
  std::string path;
  std::string body;
  std::map<std::string, std::string> headers;  // last value per name, as sent
};

struct TestReply {
  int status = 200;
  std::string body = "{}";
  double delay_s = 0;  // sleep before answering, to exercise client timeouts
  std::map<std::string, std::string> headers;
  std::string content_type = "application/json";
};

class TestServer {
 public:
  // `handler` gets each request and its 0-based arrival index.
  using Handler = std::function<TestReply(const TestRequest&, int index)>;

  explicit TestServer(Handler handler);
  // Replies in order; the last one repeats once the list is exhausted.
  static std::unique_ptr<TestServer> sequence(std::vector<TestReply> replies);
  ~TestServer();  // stops the server and joins its thread
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  int port() const { return port_; }
  std::string url() const;  // "http://127.0.0.1:<port>"
  std::vector<TestRequest> requests() const;
  int request_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

// A loopback port with nothing listening on it (connection refused), for failure tests.
int unused_port();

// The body of an OpenAI-compatible chat completion whose one choice's message says `content`
// (what a VLM server answers), for scripted replies.
std::string chat_reply(const std::string& content);

}  // namespace lagea::net
