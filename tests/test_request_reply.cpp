#include <doctest/doctest.h>

#include <starfish/depth_t.hpp>

#include "common/request_reply.hpp"

using namespace starfish;

namespace {

// A requester and a server, each with its own inbox, on one in-memory bus.
struct Link {
  InMemoryBus bus;
  Inbox client_inbox{bus}, server_inbox{bus};
  ComponentContext client{bus, client_inbox, Channels()}, server{bus, server_inbox, Channels()};
  Requester requester;
  Responder responder;
  Link(const std::string& requester_name, const std::string& server_name)
      : requester(requester_name, client), responder(server_name, server) {}
  void deliver() {
    server_inbox.drain();
    client_inbox.drain();
  }
};

}  // namespace

TEST_SUITE("test_request_reply") {
  TEST_CASE("request gets the server's GET answer, decoded, exactly once") {
    Link wire("Safety_Officer", "Depth_Server");
    auto& requester = wire.requester;
    auto& responder = wire.responder;
    responder.serve<depth_t>("depth", [] {
      depth_t d{};
      d.depth_m = 7.5;
      return std::optional(d);
    });
    int calls = 0;
    depth_t answer{};
    requester.ask("Depth_Server", "depth", 0, kMicrosPerSecond, [&](const Reply& r) {
      ++calls;
      CHECK(r.status == Reply::Status::Ok);
      CHECK(r.decode(answer));
    });
    wire.deliver();
    requester.expire(2 * kMicrosPerSecond);
    CHECK(calls == 1);
    CHECK(answer.depth_m == 7.5);
    CHECK(requester.pending() == 0);
  }

  TEST_CASE("no reply before the deadline gives a timeout result, and a late reply is ignored") {
    Link wire("Captain", "Slow");
    auto& requester = wire.requester;
    auto& responder = wire.responder;
    responder.serve<depth_t>("depth", [] { return std::optional(depth_t{}); });
    std::vector<Reply::Status> results;
    requester.ask("Slow", "depth", 0, 500'000, [&](const Reply& r) { results.push_back(r.status); });
    requester.expire(499'999);
    CHECK(results.empty());
    requester.expire(500'000);
    REQUIRE(results.size() == 1);
    CHECK(results[0] == Reply::Status::Timeout);
    wire.deliver();  // the server answers late
    CHECK(results.size() == 1);
  }

  TEST_CASE("unknown topics and unavailable answers are reported as such") {
    Link wire("Captain", "Server");
    auto& requester = wire.requester;
    auto& responder = wire.responder;
    responder.serve<depth_t>("empty", [] { return std::optional<depth_t>(); });
    std::vector<Reply::Status> results;
    requester.ask("Server", "nope", 0, kMicrosPerSecond, [&](const Reply& r) { results.push_back(r.status); });
    requester.ask("Server", "empty", 0, kMicrosPerSecond, [&](const Reply& r) { results.push_back(r.status); });
    wire.deliver();
    CHECK(results == std::vector{Reply::Status::UnknownTopic, Reply::Status::Unavailable});
  }
}
