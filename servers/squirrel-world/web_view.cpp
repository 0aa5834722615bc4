// web_view.cpp — WebView on Boost.Beast: HTTP sessions, WebSocket viewers, the state ticker.
#include "web_view.hpp"

#include <algorithm>
#include <optional>
#include <utility>  // before Asio, whose C++20 parts use std::exchange
#include <vector>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "listener.hpp"

namespace servers::squirrels {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using boost::system::error_code;

namespace {

constexpr auto kTick = std::chrono::milliseconds(50);     // at most 20 pushes a second
constexpr auto kIdle = std::chrono::seconds(30);          // an idle HTTP connection is closed

// One browser watching over a WebSocket. Invariants: at most one write is in
// flight; `pending_` holds only the newest state not yet written.
class Viewer : public std::enable_shared_from_this<Viewer> {
 public:
  explicit Viewer(beast::tcp_stream stream) : ws_(std::move(stream)) {}

  void start(http::request<http::string_body> request) {
    beast::get_lowest_layer(ws_).expires_never();   // the WebSocket keeps its own time-outs
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(4096);
    ws_.text(true);
    auto self = shared_from_this();
    ws_.async_accept(request, [this, self](error_code ec) {
      if (ec) return close();
      accepted_ = true;
      read();
      write_next();
    });
  }

  void send(std::shared_ptr<const std::string> state) {
    if (closed_) return;
    pending_ = std::move(state);
    if (accepted_ && !writing_) write_next();
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(ws_).close();
  }

  bool closed() const { return closed_; }

 private:
  void read() {   // what a viewer sends is read and dropped: only a close matters
    auto self = shared_from_this();
    ws_.async_read(buffer_, [this, self](error_code ec, std::size_t n) {
      if (ec) return close();
      buffer_.consume(n);
      read();
    });
  }

  void write_next() {
    if (closed_ || !pending_) return;
    std::shared_ptr<const std::string> state = std::move(pending_);
    pending_.reset();
    writing_ = true;
    auto self = shared_from_this();
    ws_.async_write(asio::buffer(*state), [this, self, state](error_code ec, std::size_t) {
      writing_ = false;
      if (ec) return close();
      write_next();
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::shared_ptr<const std::string> pending_;
  bool accepted_ = false, writing_ = false, closed_ = false;
};

}  // namespace

struct WebView::Impl : std::enable_shared_from_this<WebView::Impl> {
  Impl(asio::io_context& io, std::string host, std::uint16_t port, std::function<std::string()> state,
       Logger& log)
      : io(io), host(std::move(host)), port(port), state(std::move(state)), log(log), listener(io, log),
        ticker(io) {}

  void accept();
  void tick();
  int live_viewers();

  asio::io_context& io;
  std::string host;
  std::uint16_t port;
  std::function<std::string()> state;
  Logger& log;
  Listener listener;
  asio::steady_timer ticker;
  std::vector<std::weak_ptr<Viewer>> viewers;
  std::vector<std::weak_ptr<beast::tcp_stream>> connections;   // HTTP ones, to close at the end
  std::string last_sent;
  bool closed = false;
};

namespace {

// One HTTP connection: requests answered one after another (keep-alive),
// until the client closes, is idle too long, or asks for the WebSocket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, std::shared_ptr<WebView::Impl> view)
      : stream_(std::make_shared<beast::tcp_stream>(std::move(socket))), view_(std::move(view)) {}

  void start() {
    view_->connections.push_back(stream_);
    read();
  }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(8192);
    parser_->body_limit(4096);
    stream_->expires_after(kIdle);
    auto self = shared_from_this();
    http::async_read(*stream_, buffer_, *parser_, [this, self](error_code ec, std::size_t) {
      if (ec) return close();
      serve(parser_->release());
    });
  }

  void serve(http::request<http::string_body> req) {
    std::string target(req.target().data(), req.target().size());
    target = target.substr(0, target.find('?'));
    if (websocket::is_upgrade(req)) {
      if (target != "/ws") return reply(req, http::status::not_found, "text/plain", "no such WebSocket\n");
      if (view_->live_viewers() >= WebView::kMaxViewers)
        return reply(req, http::status::service_unavailable, "text/plain", "too many viewers\n");
      auto viewer = std::make_shared<Viewer>(std::move(*stream_));
      view_->viewers.push_back(viewer);
      viewer->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return reply(req, http::status::method_not_allowed, "text/plain", "only GET is served\n");
    if (target == "/" || target == "/index.html")
      return reply(req, http::status::ok, "text/html; charset=utf-8", web_page());
    if (target == "/state") return reply(req, http::status::ok, "application/json", view_->state());
    reply(req, http::status::not_found, "text/plain", "not found\n");
  }

  void reply(const http::request<http::string_body>& req, http::status status, const char* type,
             std::string body) {
    auto res = std::make_shared<http::response<http::string_body>>(status, req.version());
    res->set(http::field::server, "squirrel-world");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(req.keep_alive());
    res->body() = req.method() == http::verb::head ? std::string() : std::move(body);
    res->prepare_payload();
    auto self = shared_from_this();
    http::async_write(*stream_, *res, [this, self, res](error_code ec, std::size_t) {
      if (ec || !res->keep_alive()) return close();
      read();
    });
  }

  void close() {
    error_code ignored;
    stream_->socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_->close();
  }

  std::shared_ptr<beast::tcp_stream> stream_;
  std::shared_ptr<WebView::Impl> view_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

int WebView::Impl::live_viewers() {
  viewers.erase(std::remove_if(viewers.begin(), viewers.end(),
                               [](const std::weak_ptr<Viewer>& w) {
                                 auto v = w.lock();
                                 return !v || v->closed();
                               }),
                viewers.end());
  connections.erase(std::remove_if(connections.begin(), connections.end(),
                                   [](const std::weak_ptr<beast::tcp_stream>& w) { return w.expired(); }),
                    connections.end());
  return static_cast<int>(viewers.size());
}

void WebView::Impl::accept() {
  auto self = shared_from_this();
  listener.start([](const std::string&) { return std::optional<std::string>(); },
                 [this, self](tcp::socket socket, std::string peer) {
                   if (closed) return;
                   log.info("a browser connected from {}", peer);
                   std::make_shared<HttpSession>(std::move(socket), self)->start();
                 });
}

void WebView::Impl::tick() {
  if (closed) return;
  if (live_viewers() > 0) {
    std::string now = state();
    if (now != last_sent) {
      last_sent = now;
      auto shared = std::make_shared<const std::string>(std::move(now));
      for (auto& w : viewers)
        if (auto v = w.lock()) v->send(shared);
    }
  }
  auto self = shared_from_this();
  ticker.expires_after(kTick);
  ticker.async_wait([this, self](error_code ec) {
    if (!ec) tick();
  });
}

WebView::WebView(asio::io_context& io, std::string host, std::uint16_t port,
                 std::function<std::string()> state_json, Logger& log)
    : impl_(std::make_shared<Impl>(io, std::move(host), port, std::move(state_json), log)) {}

WebView::~WebView() { close(); }

bool WebView::listen() {
  Impl& m = *impl_;
  ServerConfig where;
  where.host = m.host;
  where.port = m.port;
  if (!m.listener.open(where, "server", /*announce=*/false)) return false;
  m.log.notice("the browser view is at http://{}/", m.listener.where());
  m.accept();
  m.tick();
  return true;
}

std::uint16_t WebView::port() const { return impl_->listener.port(); }

void WebView::publish() {
  Impl& m = *impl_;
  if (m.closed || m.live_viewers() == 0) return;
  m.last_sent = m.state();
  auto shared = std::make_shared<const std::string>(m.last_sent);
  for (auto& w : m.viewers)
    if (auto v = w.lock()) v->send(shared);
}

void WebView::close() {
  Impl& m = *impl_;
  if (m.closed) return;
  m.closed = true;
  error_code ignored;
  m.listener.close();
  m.ticker.cancel();
  for (auto& w : m.viewers)
    if (auto v = w.lock()) v->close();
  for (auto& w : m.connections)
    if (auto c = w.lock()) {
      c->socket().shutdown(tcp::socket::shutdown_both, ignored);
      c->close();
    }
}

}  // namespace servers::squirrels
