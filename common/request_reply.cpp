#include "common/request_reply.hpp"

#include <starfish/reply_t.hpp>
#include <starfish/request_t.hpp>

namespace starfish {

Requester::Requester(std::string self, ComponentContext& context, ComponentInterface* declare)
    : self_(std::move(self)), context_(context) {
  if (declare) {
    declare->subscribe({channel::kReply.info(), self_});
    declare->publish({channel::kRequest.info(), "the asked component"});
  }
  context_.inbox.on<reply_t>(context_.channels.of(channel::kReply, self_), [this](const reply_t& reply) {
    auto it = pending_.find(reply.correlation_id);
    if (it == pending_.end()) return;  // late reply to a request that already timed out
    Reply result;
    switch (reply.status) {
      case reply_t::OK: result.status = Reply::Status::Ok; break;
      case reply_t::UNKNOWN_TOPIC: result.status = Reply::Status::UnknownTopic; break;
      default: result.status = Reply::Status::Unavailable; break;
    }
    result.payload = reply.payload;
    auto done = std::move(it->second.done);
    pending_.erase(it);
    done(result);
  }, channel::kReply.delivery, this);
}

void Requester::ask(const std::string& target, const std::string& topic, TimeUs now, TimeUs timeout,
                    std::function<void(const Reply&)> done) {
  request_t request;
  request.utime = now;
  request.correlation_id = next_id_++;
  request.requester = self_;
  request.target = target;
  request.topic = topic;
  pending_[request.correlation_id] = Pending{now + timeout, std::move(done)};
  context_.bus.send(context_.channels.of(channel::kRequest, target), request);
}

void Requester::expire(TimeUs now) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.deadline > now) {
      ++it;
      continue;
    }
    auto done = std::move(it->second.done);
    it = pending_.erase(it);
    done(Reply{Reply::Status::Timeout, {}});
  }
}

Responder::Responder(std::string self, ComponentContext& context, ComponentInterface* declare)
    : self_(std::move(self)), context_(context) {
  if (declare) {
    declare->subscribe({channel::kRequest.info(), self_});
    declare->publish({channel::kReply.info(), "the requester"});
  }
  context_.inbox.on<request_t>(context_.channels.of(channel::kRequest, self_), [this](const request_t& request) {
    reply_t reply;
    reply.utime = request.utime;
    reply.correlation_id = request.correlation_id;
    reply.requester = request.requester;
    reply.server = self_;
    auto it = getters_.find(request.topic);
    if (it == getters_.end()) {
      reply.status = reply_t::UNKNOWN_TOPIC;
    } else if (auto bytes = it->second()) {
      reply.status = reply_t::OK;
      reply.payload = std::move(*bytes);
    } else {
      reply.status = reply_t::UNAVAILABLE;
    }
    reply.size = static_cast<std::int32_t>(reply.payload.size());
    context_.bus.send(context_.channels.of(channel::kReply, request.requester), reply);
  }, channel::kRequest.delivery, this);
}

}  // namespace starfish
