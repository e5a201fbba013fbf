#pragma once
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <starfish/command_record_t.hpp>

#include "command_queue.hpp"

namespace starfish {

// A command queue entry as a command_record_t, the operator link's record of it on
// MOTHERSHIP_COMMAND_RECORD at `at` (when it changed), and back. So a recording of the mothership's
// network alone holds the operator's commands, for `starfish report` and a replay into the console.
command_record_t commandRecord(const CommandQueue::Entry& entry, TimeUs at);
// nullopt for a record the operator link does not write (an ID outside 1..255, an unknown outcome,
// waypoint arrays not of waypoint_count).
std::optional<CommandQueue::Entry> entryOf(const command_record_t& record);

// Reads records as they were published: each command is its latest record (by utime; of two at
// one time, the later read), one command per (message_id, queued_utime), since IDs wrap after
// 255. Commands are in the order their first record came, the order the operator queued them.
class CommandRecordReader {
 public:
  // False, and nothing changed, for a record entryOf() cannot read.
  bool take(const command_record_t& record);
  const std::vector<CommandQueue::Entry>& commands() const { return commands_; }

 private:
  struct Known {
    std::size_t index;  // in commands_
    TimeUs changed;     // the utime of the record it holds
  };
  std::vector<CommandQueue::Entry> commands_;
  std::map<std::pair<int, TimeUs>, Known> known_;  // by (message_id, queued)
};
// The commands a whole sequence of records describes.
std::vector<CommandQueue::Entry> commandsOf(const std::vector<command_record_t>& records);

}  // namespace starfish
