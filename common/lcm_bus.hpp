#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/bus.hpp"

struct _lcm_recv_buf_t;
namespace lcm {
class LCM;
}

namespace starfish {

// The bus between processes: every publish goes out on LCM; a dispatch thread delivers what
// arrives (own messages included) into attached inboxes.
class LcmBus final : public MessageBus {
 public:
  // Throws std::runtime_error naming the URL when LCM cannot be opened.
  explicit LcmBus(const std::string& url);
  ~LcmBus() override;
  void publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) override;
  void attach(const std::string& channel, Inbox& inbox) override;
  void detach(Inbox& inbox) override;
  // Starts the dispatch thread; attach() everything first (LCM subscribes are not thread-safe).
  void start();
  void stop();
  // Handles what has arrived for up to timeout_ms, on the caller's thread (when not started).
  int handleFor(int timeout_ms);

 private:
  struct Route;
  static void onMessage(const ::_lcm_recv_buf_t* buffer, const char* channel, void* user);

  std::unique_ptr<lcm::LCM> lcm_;
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Route>> routes_;
  std::atomic<bool> running_{false};
  std::thread dispatcher_;
};

}  // namespace starfish
