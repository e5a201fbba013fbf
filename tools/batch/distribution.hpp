#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace starfish::batch {

// A value a batch spec may vary from case to case (docs/batch.md, "Distributions"):
//   2.5                a fixed number
//   uniform(A,B)       any number from A to B, every one as likely
//   normal(M,S)        Gaussian of mean M and standard deviation S
//   int(A,B)           a whole number from A to B inclusive, each as likely
//   choice(X,Y,...)    one of the listed words or numbers, each as likely
//   WORD               a fixed word (for attributes that take words, such as an avoidance mode)
class Distribution {
 public:
  // Nullopt, with `error` saying what was expected, for text none of the forms above.
  static std::optional<Distribution> parse(const std::string& text, std::string& error);

  // Whether every value it can give is a number (all but choice and a word), and its range then.
  bool numeric() const;
  double minimum() const;  // for numeric(); normal's is its mean minus 6 deviations
  double maximum() const;
  // Whether it varies at all: a fixed number or word does not, and is not a "varied parameter".
  bool varies() const { return kind_ != Kind::Fixed; }
  const std::string& text() const { return text_; }

  using Value = std::variant<double, std::string>;
  // Every value a fixed value or a choice can give; empty for a range (uniform, normal, int).
  const std::vector<Value>& values() const { return choices_; }

  // The value for two draws of a Stream (below): a number, or the word chosen.
  Value sample(std::uint64_t draw_a, std::uint64_t draw_b) const;

 private:
  enum class Kind { Fixed, Uniform, Normal, Integer, Choice };
  Kind kind_ = Kind::Fixed;
  double a_ = 0, b_ = 0;
  std::vector<Value> choices_;  // Choice; Fixed holds its one value here
  std::string text_;
};

// The random numbers of one parameter of one case: SplitMix64 seeded from the batch's seed, the
// case's index and the parameter's name, so that a case's values are its own whatever else the
// spec varies, and two specs that share a parameter give their cases the same value of it (this
// is what pairs the cases of `starfish batch compare`). Portable: no standard-library
// distribution, whose algorithm each library chooses.
class Stream {
 public:
  Stream(std::uint64_t batch_seed, std::uint64_t case_index, const std::string& parameter);
  std::uint64_t next();

 private:
  std::uint64_t state_;
};

// The seed of case `index` of a batch: what `starfish sim --seed` gets (0 .. 2^63 - 1).
std::uint64_t caseSeed(std::uint64_t batch_seed, std::uint64_t index);

}  // namespace starfish::batch
