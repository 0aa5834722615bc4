// web_view.hpp — the live view in a browser: one page over HTTP, the game's state over WebSocket.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>

#include "log.hpp"

namespace servers::squirrels {

// An HTTP server on its own port (Boost.Beast) with three resources:
//   GET /       the page, which draws the world on a canvas;
//   GET /state  the state of the game now, as JSON (snapshot_json);
//   GET /ws     a WebSocket on which the state is pushed whenever it changes,
//               at most 20 times a second.
// Any number of browsers may watch (up to kMaxViewers at once); a viewer
// that reads slowly gets the newest state when it is ready, never a backlog.
class WebView {
 public:
  static constexpr int kMaxViewers = 64;

  WebView(boost::asio::io_context& io, std::string host, std::uint16_t port,
          std::function<std::string()> state_json, Logger& log);
  ~WebView();
  WebView(const WebView&) = delete;
  WebView& operator=(const WebView&) = delete;

  // Binds; logs "the browser view is at http://HOST:PORT/" (a notice), or why not.
  bool listen();
  std::uint16_t port() const;
  // Sends the state now to every viewer (the last picture of a game).
  void publish();
  // Stops accepting and closes every connection.
  void close();

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

// The page the view serves (page/index.html, compiled in).
const char* web_page();

}  // namespace servers::squirrels
