#include "distribution.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "common/hash.hpp"
#include "common/numbers.hpp"

namespace starfish::batch {
namespace {

std::uint64_t splitMix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A double in [0, 1) from the top 53 bits of a draw.
double unit(std::uint64_t draw) { return static_cast<double>(draw >> 11) * 0x1.0p-53; }

std::vector<std::string> argumentsOf(const std::string& inside) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : inside) {
    if (c == ',') {
      parts.push_back(part);
      part.clear();
    } else if (c != ' ') {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

bool isWord(const std::string& text) {
  if (text.empty() || text.size() > 64) return false;
  for (char c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.')) return false;
  return true;
}

}  // namespace

std::optional<Distribution> Distribution::parse(const std::string& text, std::string& error) {
  Distribution d;
  d.text_ = text;
  const auto open = text.find('('), close = text.rfind(')');
  if (open == std::string::npos) {
    if (const auto number = parseReal(text)) {
      d.a_ = d.b_ = *number;
      d.choices_ = {*number};
      return d;
    }
    if (isWord(text)) {
      d.choices_ = {text};
      return d;
    }
    error = "expected a number, a word, uniform(A,B), normal(MEAN,SD), int(A,B) or choice(X,Y,...), got " + text;
    return std::nullopt;
  }
  const std::string name = text.substr(0, open);
  if (close == std::string::npos || close != text.size() - 1 || close < open) {
    (error = "'") += name + "(' is not closed by ')' at the end";  // appended: GCC 12's false -Wrestrict
    return std::nullopt;
  }
  const std::vector<std::string> args = argumentsOf(text.substr(open + 1, close - open - 1));
  const auto two_numbers = [&](const char* form) -> bool {
    const auto a = args.size() == 2 ? parseReal(args[0]) : std::nullopt, b = args.size() == 2 ? parseReal(args[1]) : std::nullopt;
    if (!a || !b) {
      error = std::string("expected ") + form + " with two finite numbers, got " + text;
      return false;
    }
    d.a_ = *a, d.b_ = *b;
    return true;
  };
  if (name == "uniform" || name == "int") {
    d.kind_ = name == "uniform" ? Kind::Uniform : Kind::Integer;
    if (!two_numbers(name == "uniform" ? "uniform(A,B)" : "int(A,B)")) return std::nullopt;
    if (d.b_ < d.a_) {
      error = text + ": B must not be below A";
      return std::nullopt;
    }
    if (d.kind_ == Kind::Integer && (d.a_ != std::floor(d.a_) || d.b_ != std::floor(d.b_) || d.b_ - d.a_ > 1e9)) {
      error = text + ": A and B must be whole numbers at most 10^9 apart";
      return std::nullopt;
    }
    return d;
  }
  if (name == "normal") {
    d.kind_ = Kind::Normal;
    if (!two_numbers("normal(MEAN,SD)")) return std::nullopt;
    if (d.b_ < 0) {
      error = text + ": the standard deviation must not be negative";
      return std::nullopt;
    }
    return d;
  }
  if (name == "choice") {
    d.kind_ = Kind::Choice;
    for (const std::string& arg : args) {
      if (const auto number = parseReal(arg)) d.choices_.emplace_back(*number);
      else if (isWord(arg)) d.choices_.emplace_back(arg);
      else {
        error = text + ": '" + arg + "' is neither a number nor a word";
        return std::nullopt;
      }
    }
    if (d.choices_.size() > 1000) {
      error = text + ": at most 1000 choices";
      return std::nullopt;
    }
    return d;
  }
  error = "unknown distribution '" + name + "' (uniform, normal, int or choice)";
  return std::nullopt;
}

bool Distribution::numeric() const {
  if (kind_ != Kind::Choice && kind_ != Kind::Fixed) return true;
  for (const Value& v : choices_)
    if (!std::holds_alternative<double>(v)) return false;
  return true;
}

double Distribution::minimum() const {
  if (kind_ == Kind::Normal) return a_ - 6 * b_;
  if (kind_ == Kind::Choice) {
    double m = INFINITY;
    for (const Value& v : choices_) m = std::min(m, std::get<double>(v));
    return m;
  }
  return a_;
}

double Distribution::maximum() const {
  if (kind_ == Kind::Normal) return a_ + 6 * b_;
  if (kind_ == Kind::Choice) {
    double m = -INFINITY;
    for (const Value& v : choices_) m = std::max(m, std::get<double>(v));
    return m;
  }
  return b_;
}

Distribution::Value Distribution::sample(std::uint64_t draw_a, std::uint64_t draw_b) const {
  switch (kind_) {
    case Kind::Fixed: return choices_.front();
    case Kind::Uniform: return a_ + (b_ - a_) * unit(draw_a);
    case Kind::Integer: return a_ + static_cast<double>(draw_a % static_cast<std::uint64_t>(b_ - a_ + 1));
    case Kind::Normal: {
      // Box-Muller, from (0, 1] so that the logarithm is finite, and held within the six deviations
      // the spec's ranges are checked against (Box-Muller alone reaches about 8.6).
      const double u = 1.0 - unit(draw_a), v = unit(draw_b);
      const double z = std::clamp(std::sqrt(-2.0 * std::log(u)) * std::cos(2 * std::numbers::pi * v), -6.0, 6.0);
      return a_ + b_ * z;
    }
    case Kind::Choice: return choices_[draw_a % choices_.size()];
  }
  return 0.0;
}

Stream::Stream(std::uint64_t batch_seed, std::uint64_t case_index, const std::string& parameter) {
  Fnv1a hash;
  hash.add(&batch_seed, sizeof batch_seed).add(&case_index, sizeof case_index).add(parameter.data(), parameter.size());
  state_ = hash.value();
}

std::uint64_t Stream::next() { return splitMix(state_); }

std::uint64_t caseSeed(std::uint64_t batch_seed, std::uint64_t index) {
  std::uint64_t state = batch_seed ^ (index * 0xd1b54a32d192ed03ULL);
  return splitMix(state) >> 1;
}

}  // namespace starfish::batch
