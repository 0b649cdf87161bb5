#include "net/test_server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/error.h"

namespace lagea::net {

struct TestServer::Impl {
  httplib::Server server;
  std::thread thread;
  mutable std::mutex mutex;
  std::vector<TestRequest> requests;
};

TestServer::TestServer(Handler handler) : impl_(std::make_unique<Impl>()) {
  impl_->server.Post(".*", [this, handler](const httplib::Request& req, httplib::Response& res) {
    TestRequest seen{req.path, req.body, {}};
    for (const auto& [k, v] : req.headers) seen.headers[k] = v;
    int index = 0;
    {
      std::lock_guard lock(impl_->mutex);
      index = static_cast<int>(impl_->requests.size());
      impl_->requests.push_back(seen);
    }
    TestReply reply = handler(seen, index);
    if (reply.delay_s > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(reply.delay_s));
    }
    res.status = reply.status;
    for (const auto& [k, v] : reply.headers) res.set_header(k, v);
    res.set_content(reply.body, reply.content_type.c_str());
  });
  port_ = impl_->server.bind_to_any_port("127.0.0.1");
  if (port_ <= 0) fail("test server cannot bind a loopback port");
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
  while (!impl_->server.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

std::unique_ptr<TestServer> TestServer::sequence(std::vector<TestReply> replies) {
  if (replies.empty()) fail("TestServer::sequence needs at least one reply");
  return std::make_unique<TestServer>([replies](const TestRequest&, int index) {
    return replies[std::min<size_t>(index, replies.size() - 1)];
  });
}

TestServer::~TestServer() {
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::string TestServer::url() const { return "http://127.0.0.1:" + std::to_string(port_); }

std::vector<TestRequest> TestServer::requests() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->requests;
}

int TestServer::request_count() const {
  std::lock_guard lock(impl_->mutex);
  return static_cast<int>(impl_->requests.size());
}

int unused_port() {
  // bind port 0 without listening, read the port, close: nothing listens there afterwards
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) fail("cannot create a socket to find a free loopback port");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(addr);
  bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0 &&
            ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0;
  ::close(fd);
  if (!ok) fail("cannot find a free loopback port");
  return ntohs(addr.sin_port);
}

std::string chat_reply(const std::string& content) {
  nlohmann::json message = {{"role", "assistant"}, {"content", content}};
  return nlohmann::json{{"choices", {{{"index", 0}, {"message", message}}}}}.dump();
}

}  // namespace lagea::net
