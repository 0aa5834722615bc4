// line_splitter.hpp — cuts a byte stream into lines of bounded length.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace servers {

// Splits bytes at '\n' (a '\r' before it is dropped). A line longer than
// max_line bytes is not kept: its bytes are counted and discarded as they come,
// so memory stays bounded whatever a peer sends, and it is reported once, at
// its end, as an overlong Line. Invariant: current_.size() <= max_line.
class LineSplitter {
 public:
  struct Line {
    std::string text;         // empty when overlong
    bool overlong = false;
    std::size_t length = 0;   // bytes in the line, without the newline
  };

  explicit LineSplitter(std::size_t max_line) : max_line_(max_line) {}

  void feed(const char* data, std::size_t size, std::vector<Line>& out);
  // At the end of the stream: the last line if it had no newline.
  std::optional<Line> finish();

  std::size_t max_line() const { return max_line_; }
  // Whether the line being read is already longer than max_line.
  bool overlong() const { return overlong_; }

 private:
  Line take();

  std::size_t max_line_;
  std::string current_;
  std::size_t length_ = 0;
  bool overlong_ = false;
};

}  // namespace servers
