// line_splitter.cpp — LineSplitter.
#include "line_splitter.hpp"

#include <cstring>
#include <utility>

namespace servers {

LineSplitter::Line LineSplitter::take() {
  Line line;
  if (!overlong_ && !current_.empty() && current_.back() == '\r') {
    current_.pop_back();
    --length_;
  }
  line.overlong = overlong_;
  line.length = length_;
  if (!overlong_) line.text = std::move(current_);
  current_.clear();
  length_ = 0;
  overlong_ = false;
  return line;
}

void LineSplitter::feed(const char* data, std::size_t size, std::vector<Line>& out) {
  while (size > 0) {
    const char* nl = static_cast<const char*>(std::memchr(data, '\n', size));
    std::size_t chunk = nl ? static_cast<std::size_t>(nl - data) : size;
    length_ += chunk;
    if (!overlong_) {
      if (current_.size() + chunk > max_line_) {
        overlong_ = true;
        current_.clear();
        current_.shrink_to_fit();
      } else {
        current_.append(data, chunk);
      }
    }
    if (!nl) return;
    out.push_back(take());
    data += chunk + 1;
    size -= chunk + 1;
  }
}

std::optional<LineSplitter::Line> LineSplitter::finish() {
  if (length_ == 0 && !overlong_) return std::nullopt;
  return take();
}

}  // namespace servers
