#pragma once
#include <unistd.h>

#include <sstream>
#include <string>

namespace starfish::cli {

// One line (or more) to stderr in a single write(2), when the object goes at the end of its full
// expression: `StderrLine() << "starfish launch: " << name << "\n";`. launch and its containers,
// modem and its logger share one stderr, and a line written in pieces by `std::cerr <<` (which is
// unbuffered) can get another process's line in its middle; one write of a regular file or a
// pipe (under PIPE_BUF) is never split.
class StderrLine {
 public:
  StderrLine() = default;
  StderrLine(const StderrLine&) = delete;
  StderrLine& operator=(const StderrLine&) = delete;
  ~StderrLine() {
    const std::string text = text_.str();
    for (std::size_t written = 0; written < text.size();) {
      const ssize_t n = write(STDERR_FILENO, text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
  }
  template <class T>
  StderrLine& operator<<(const T& value) {
    text_ << value;
    return *this;
  }

 private:
  std::ostringstream text_;
};

}  // namespace starfish::cli
