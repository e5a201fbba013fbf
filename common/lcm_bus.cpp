#include "common/lcm_bus.hpp"

#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

#include <algorithm>
#include <optional>
#include <lcm/lcm-cpp.hpp>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/channels.hpp"
#include "common/inbox.hpp"

namespace starfish {

namespace {
constexpr int kHandleBatch = 256;  // datagrams per lane per handleFor() call, at most
// What `run` writes to stderr (LCM's own complaints), taken instead of written.
std::string stderrOf(const std::function<void()>& run) {
  std::FILE* taken = std::tmpfile();
  const int saved = taken ? dup(STDERR_FILENO) : -1;
  if (saved < 0) {
    if (taken) std::fclose(taken);
    run();
    return "";
  }
  std::fflush(stderr);
  dup2(fileno(taken), STDERR_FILENO);
  run();
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  std::string text;
  std::rewind(taken);
  for (int c; (c = std::fgetc(taken)) != EOF && text.size() < 1000;) text += static_cast<char>(c == '\n' ? ' ' : c);
  std::fclose(taken);
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}
}  // namespace

std::unique_ptr<LcmBus> openLcmBus(const std::string& url, LcmBusOptions options, std::string& error) {
  std::unique_ptr<LcmBus> bus;
  const std::string said = stderrOf([&] {
    try {
      bus = std::make_unique<LcmBus>(url, std::move(options));
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
  if (!bus && !said.empty()) error += ": " + (said.starts_with("Error: ") ? said.substr(7) : said);
  return bus;
}

// ---- lanes -----------------------------------------------------------------------------------

LaneOf stackLanes(const std::string& prefix) {
  // Channel base name -> lane; everything not listed is on lane 0.
  static const std::vector<std::pair<std::string_view, int>> kLanes{
      {channel::kDepth.name, 1},     {channel::kAltimeter.name, 1},   {channel::kAttitude.name, 1},
      {channel::kImu.name, 1},       {channel::kDvl.name, 1},         {channel::kGps.name, 1},
      {channel::kSonar.name, 2},     {channel::kLeak.name, 2},        {channel::kTemperature.name, 2},
      {channel::kBattery.name, 2},   {channel::kActuators.name, 2},   {channel::kGroundTruth.name, 2},
      {channel::kSimClock.name, 3},
  };
  return [prefix](std::string_view channel) {
    if (!channel.starts_with(prefix)) return 0;
    channel.remove_prefix(prefix.size());
    for (const auto& [base, lane] : kLanes)
      if (channel == base) return lane;
    return 0;
  };
}

namespace {
constexpr std::string_view kUdpm = "udpm://";

// udpm://GROUP:PORT?OPTS with LCM's defaults for what it leaves out; nullopt for another
// provider or a port that does not parse.
struct UdpmAddress {
  std::string group;
  int port;
  std::string options;
};
std::optional<UdpmAddress> parseUdpm(const std::string& url) {
  if (!std::string_view(url).starts_with(kUdpm)) return std::nullopt;
  const std::string rest = url.substr(kUdpm.size());
  const auto query = rest.find('?');
  const std::string address = rest.substr(0, query);
  UdpmAddress a{address, 7667, query == std::string::npos ? "" : rest.substr(query)};
  if (const auto colon = address.rfind(':'); colon != std::string::npos) {
    a.group = address.substr(0, colon);
    try {
      a.port = std::stoi(address.substr(colon + 1));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (a.group.empty()) a.group = "239.255.76.67";
  return a;
}
}  // namespace

std::string laneUrl(const std::string& url, int lane) {
  const auto a = lane == 0 ? std::nullopt : parseUdpm(url);
  if (!a) return url;  // lane 0, another provider, or a URL for LCM to report
  return std::string(kUdpm) + a->group + ":" + std::to_string(a->port + lane) + a->options;
}

std::string networkOf(const std::string& url) {
  const auto a = parseUdpm(url);
  return a ? std::string(kUdpm) + a->group + ":" + std::to_string(a->port) : url.substr(0, url.find('?'));
}

// ---- echo filter -----------------------------------------------------------------------------

std::uint64_t EchoFilter::hashOf(std::string_view channel, const void* data, std::size_t size) {
  // libstdc++'s string hash is 64-bit MurmurHash2 on 64-bit targets; mixing in the channel's hash
  // keeps equal payloads on different channels apart.
  const std::uint64_t bytes = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), size));
  const std::uint64_t name = std::hash<std::string_view>{}(channel);
  return bytes ^ (name * 0x9E3779B97F4A7C15ull + 0x7F4A7C15ull + (bytes << 6) + (bytes >> 2));
}

void EchoFilter::expire(Clock::time_point now) {
  while (!order_.empty() && (order_.size() > capacity_ || now - order_.front().at > ttl_)) {
    const Entry& e = order_.front();
    if (!e.consumed) {
      auto it = pending_.find(e.hash);
      if (it != pending_.end() && --it->second == 0) pending_.erase(it);
      --outstanding_;
      ++expired_;
    }
    order_.pop_front();
  }
}

void EchoFilter::remember(std::uint64_t hash, Clock::time_point now) {
  order_.push_back({hash, now, false});
  ++pending_[hash];
  ++outstanding_;
  expire(now);
}

bool EchoFilter::consume(std::uint64_t hash, Clock::time_point now) {
  expire(now);
  auto it = pending_.find(hash);
  if (it == pending_.end()) return false;
  if (--it->second == 0) pending_.erase(it);
  --outstanding_;
  // Echoes come back in publish order, so the entry is almost always at the front.
  for (Entry& e : order_) {
    if (!e.consumed && e.hash == hash) {
      e.consumed = true;
      break;
    }
  }
  while (!order_.empty() && order_.front().consumed) order_.pop_front();
  return true;
}

// ---- the bus ---------------------------------------------------------------------------------

struct LcmBus::Lane {
  int index = 0;
  std::string url;
  std::unique_ptr<lcm::LCM> lcm;
  bool subscribed = false;  // only then does LCM open a receive socket for it
  std::atomic<std::uint64_t> published{0};
  std::atomic<std::uint64_t> received{0};
  std::atomic<std::uint64_t> echoes_dropped{0};
};

struct LcmBus::Route {
  LcmBus* bus;
  Lane* lane;
  std::string channel;
  std::vector<Inbox*> inboxes;
};

LcmBus::LcmBus(const std::string& url, LcmBusOptions options)
    : url_(url), options_(std::move(options)), echoes_(options_.echo_capacity, options_.echo_ttl) {
  std::lock_guard lock(mutex_);
  laneFor("");  // lane 0 now, so a bad URL is an error at once
}

LcmBus::~LcmBus() { stop(); }

LcmBus::Lane& LcmBus::laneFor(const std::string& channel) {
  int index = options_.lane_of && !channel.empty() ? std::clamp(options_.lane_of(channel), 0, kLaneCount - 1) : 0;
  std::string url = laneUrl(url_, index);
  if (url == url_) index = 0;  // a provider with one lane
  auto& lane = lanes_[static_cast<std::size_t>(index)];
  if (!lane) {
    auto opened = std::make_unique<Lane>();
    opened->index = index;
    opened->url = url;
    std::string open_url = url;
    if (options_.receive_buffer_bytes > 0 && open_url.starts_with("udpm://") &&
        open_url.find("recv_buf_size=") == std::string::npos)
    {
      open_url += open_url.find('?') == std::string::npos ? '?' : '&';
      open_url += "recv_buf_size=";
      open_url += std::to_string(options_.receive_buffer_bytes);
    }
    opened->lcm = std::make_unique<lcm::LCM>(open_url);
    if (!opened->lcm->good()) throw std::runtime_error("cannot open LCM at '" + url + "'");
    lane = std::move(opened);
  }
  return *lane;
}

void LcmBus::publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) {
  std::vector<std::uint8_t> bytes = message->encode();
  std::vector<Inbox*> local;
  Lane* lane = nullptr;
  bool subscribed = false;
  {
    std::lock_guard lock(mutex_);
    lane = &laneFor(channel);
    if (auto it = routes_.find(channel); it != routes_.end()) {
      subscribed = true;  // LCM will hand our own datagram back to onMessage
      local = it->second->inboxes;
    }
  }
  if (subscribed) {
    const std::uint64_t hash = EchoFilter::hashOf(channel, bytes.data(), bytes.size());
    std::lock_guard lock(echo_mutex_);
    echoes_.remember(hash, EchoFilter::Clock::now());  // before it can come back
  }
  for (Inbox* inbox : local) inbox->push(channel, message);
  delivered_in_process_.fetch_add(local.size(), std::memory_order_relaxed);
  lane->lcm->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  lane->published.fetch_add(1, std::memory_order_relaxed);
}

void LcmBus::onMessage(const ::_lcm_recv_buf_t* buffer, const char* channel, void* user) {
  auto* route = static_cast<Route*>(user);
  LcmBus& bus = *route->bus;
  route->lane->received.fetch_add(1, std::memory_order_relaxed);
  {
    std::lock_guard lock(bus.echo_mutex_);
    if (!bus.echoes_.empty() &&
        bus.echoes_.consume(EchoFilter::hashOf(channel, buffer->data, buffer->data_size), EchoFilter::Clock::now())) {
      route->lane->echoes_dropped.fetch_add(1, std::memory_order_relaxed);
      return;  // delivered in process when it was published
    }
  }
  auto message = AnyMessage::fromBytes(buffer->data, buffer->data_size, buffer->recv_utime);
  std::vector<Inbox*> inboxes;
  {
    std::lock_guard lock(bus.mutex_);
    inboxes = route->inboxes;
  }
  for (Inbox* inbox : inboxes) inbox->push(channel, message);
}

void LcmBus::attach(const std::string& channel, Inbox& inbox) {
  std::lock_guard lock(mutex_);
  auto& route = routes_[channel];
  if (!route) {
    Lane& lane = laneFor(channel);
    route = std::make_unique<Route>(Route{this, &lane, channel, {}});
    lane.subscribed = true;
    lcm_subscription_t* subscription =
        lcm_subscribe(lane.lcm->getUnderlyingLCM(), channel.c_str(), &LcmBus::onMessage, route.get());
    if (subscription != nullptr)
      lcm_subscription_set_queue_capacity(subscription, options_.queue_capacity[static_cast<std::size_t>(lane.index)]);
  }
  // An inbox with several handlers on one channel still gets each message once.
  if (std::find(route->inboxes.begin(), route->inboxes.end(), &inbox) == route->inboxes.end())
    route->inboxes.push_back(&inbox);
}

void LcmBus::detach(Inbox& inbox) {
  std::lock_guard lock(mutex_);
  for (auto& [channel, route] : routes_) std::erase(route->inboxes, &inbox);
}

void LcmBus::start() {
  if (running_.exchange(true)) return;
  dispatcher_ = std::thread([this] {
    while (running_.load()) handleFor(50);
  });
}

void LcmBus::stop() {
  if (!running_.exchange(false)) return;
  if (dispatcher_.joinable()) dispatcher_.join();
}

int LcmBus::handleFor(int timeout_ms) {
  std::array<pollfd, kLaneCount> fds{};
  std::array<Lane*, kLaneCount> polled{};
  nfds_t count = 0;
  {
    std::lock_guard lock(mutex_);
    for (auto& lane : lanes_) {
      // Asking LCM for the descriptor of a lane nobody subscribed to would open a receive
      // socket, and with it every datagram of that lane.
      if (!lane || !lane->subscribed) continue;
      fds[count] = {lane->lcm->getFileno(), POLLIN, 0};
      polled[count++] = lane.get();
    }
  }
  if (count == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return 0;
  }
  // -1 with EINTR when a signal arrives: the caller re-checks its stop flag.
  const int ready = poll(fds.data(), count, timeout_ms);
  if (ready <= 0) return ready;
  // Then drain what is queued, a bounded batch, without going back to the caller in between.
  int handled = 0;
  for (int round = 0; round < kHandleBatch; ++round) {
    if (round > 0 && poll(fds.data(), count, 0) <= 0) break;
    for (nfds_t i = 0; i < count; ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      if (polled[i]->lcm->handle() != 0) return -1;
      ++handled;
    }
  }
  return handled;
}

LcmBusStats LcmBus::stats() const {
  LcmBusStats s;
  std::lock_guard lock(mutex_);
  for (const auto& lane : lanes_) {
    if (!lane) continue;
    LcmLaneStats& l = s.lanes[static_cast<std::size_t>(lane->index)];
    l.open = true;
    l.published = lane->published.load();
    l.received = lane->received.load();
    l.echoes_dropped = lane->echoes_dropped.load();
  }
  s.delivered_in_process = delivered_in_process_.load();
  std::lock_guard echo_lock(echo_mutex_);
  s.echoes_expired = echoes_.expired();
  return s;
}

std::size_t LcmBus::echoTableSize() const {
  std::lock_guard lock(echo_mutex_);
  return echoes_.size();
}

std::string LcmBus::urlOf(int lane) const {
  std::string url = laneUrl(url_, lane);
  return url;
}

std::string LcmBusStats::str() const {
  std::ostringstream out;
  out << "in_process=" << delivered_in_process << " echoes_expired=" << echoes_expired;
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const LcmLaneStats& l = lanes[i];
    if (!l.open) continue;
    out << " lane" << i << "{published=" << l.published << " received=" << l.received
        << " echoes_dropped=" << l.echoes_dropped << "}";
  }
  return out.str();
}

}  // namespace starfish
