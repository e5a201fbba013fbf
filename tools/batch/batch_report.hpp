#pragma once
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace starfish::batch {

// What `starfish batch report` says of a batch's case records (docs/batch.md, "The report"): the
// success rate with its 95 % Wilson interval, the outcomes by class and abort_cause, the
// distributions of cross-track error, mission time and energy, success against each parameter the
// cases varied, and the worst cases with the commands that reproduce them.
nlohmann::json batchStatistics(const std::vector<nlohmann::json>& records);
// The same as text, a line per figure.
void printStatistics(const nlohmann::json& statistics, std::ostream& out);

// Writes report.txt, report.json and the PNG plots into `dir` (batch_figures.hpp), and the text
// to `out`; false, with the reason on `err`, when a file cannot be written.
bool writeReport(const std::vector<nlohmann::json>& records, const std::string& dir, std::ostream& out, std::ostream& err);

// `starfish batch compare`: the cases of two batches paired by index, success against success,
// McNemar's exact test on the pairs that disagree, and the cases that changed class. False, with
// the reason on `err`, when no case pairs up.
bool writeComparison(const std::vector<nlohmann::json>& a, const std::vector<nlohmann::json>& b, const std::string& name_a,
                     const std::string& name_b, std::ostream& out, std::ostream& err);

}  // namespace starfish::batch
