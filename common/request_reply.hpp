#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/component.hpp"

namespace starfish {

// The answer to a Request (thesis Fig. 4.9a). A missing reply becomes Timeout, never a hang.
struct Reply {
  enum class Status { Ok, Timeout, UnknownTopic, Unavailable };
  Status status = Status::Timeout;
  std::vector<std::uint8_t> payload;

  template <class M>
  bool decode(M& out) const {
    return status == Status::Ok && out.decode(payload.data(), 0, static_cast<int>(payload.size())) >= 0;
  }
};

// Request side: asks a named component for a topic and calls back exactly once.
class Requester {
 public:
  // `declare`, when given, records the request and reply channels in a component's interface.
  Requester(std::string self, ComponentContext& context, ComponentInterface* declare = nullptr);
  ~Requester() { context_.inbox.forget(this); }
  Requester(const Requester&) = delete;
  Requester& operator=(const Requester&) = delete;
  void ask(const std::string& target, const std::string& topic, TimeUs now, TimeUs timeout,
           std::function<void(const Reply&)> done);
  // Fails every request whose deadline has passed; call on each tick.
  void expire(TimeUs now);
  std::size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    TimeUs deadline;
    std::function<void(const Reply&)> done;
  };
  std::string self_;
  ComponentContext& context_;
  std::int64_t next_id_ = 1;
  std::map<std::int64_t, Pending> pending_;
};

// Serving side: the thesis's GET method, answering requests by topic.
class Responder {
 public:
  Responder(std::string self, ComponentContext& context, ComponentInterface* declare = nullptr);
  ~Responder() { context_.inbox.forget(this); }
  Responder(const Responder&) = delete;
  Responder& operator=(const Responder&) = delete;

  template <class M>
  void serve(const std::string& topic, std::function<std::optional<M>()> get) {
    getters_[topic] = [get = std::move(get)]() -> std::optional<std::vector<std::uint8_t>> {
      std::optional<M> answer = get();
      if (!answer) return std::nullopt;
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(answer->getEncodedSize()));
      answer->encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      return bytes;
    };
  }

 private:
  std::string self_;
  ComponentContext& context_;
  std::map<std::string, std::function<std::optional<std::vector<std::uint8_t>>()>, std::less<>> getters_;
};

}  // namespace starfish
